lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 304
generation: 304
evaluations: 45600
generation_rows: 304
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896, 64.45554545585536, 64.3648057604749, 63.30371374422939, 64.51338986752953, 63.803182832565966, 64.71568337466095, 64.48908529110517, 64.89909858318327, 64.07454145366516, 63.8938730928146, 63.195940177683596, 63.10575727218396, 63.62838482416201, 64.36060769163542, 64.70733291905566, 63.75966038579428, 65.38207601646126, 65.30852182598326, 65.03387137512254, 63.71561058688898, 64.4058822282398, 66.23948792948488, 65.74895539001281, 65.27623168179502, 65.54364192972652, 65.1803150299179, 65.03978060913379, 65.70397871526927, 65.2626346184303, 65.73527268689261, 66.38818303086033, 66.48565788949234, 65.88505818614081, 65.59588303413763, 64.97240093389308, 66.65345494724724, 65.70586000299787, 66.51142873829183, 66.71990823568923, 65.93692571678694, 66.25029250686818, 66.26564058123404, 65.56173202601856, 66.3697120963943, 65.45662417262845, 65.36656693161598, 67.68783223550501, 66.2099332935683, 66.89354844823717, 66.83736704612424, 67.25590380801384, 66.4413112184341, 66.72896663977187, 67.03380522860999, 67.69748232688978, 67.38888830253185, 66.32290577819803, 67.0822453547168, 67.35852641862724, 68.4386798744712, 68.55258633970531, 66.54120162376344, 67.12515910627779, 68.66154874266773, 66.54180166347058, 66.51413723701232, 69.09451946584899, 66.38468042079396, 67.9733412351354, 66.4928299794996, 66.93165508992143]
previous_elite_fitness: []
elite_generation: [254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267, 268, 269, 270, 271, 272, 273, 274, 275, 276, 277, 278, 279, 280, 281, 282, 283, 284, 285, 286, 287, 288, 289, 290, 291, 292, 293, 294, 295, 296, 297, 298, 299, 300, 301, 302, 303]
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
    learning_rates: {upper_body: 0.9320434141468289, inter_leg: 1.0188779287936798, stance_knee: 1.044656735879263, swing_knee: 0.8467955731712709, stance_ankle: 1.0367028500754698, swing_ankle: 0.9565977822587842, hip_adduction: 0.9710162326526997}
    pd_gains:
      upper_body: {kp: 36.90187839084346, kd: 1.1063227707369219}
      inter_leg: {kp: 28.059360948211005, kd: 0.21604959432639567}
      stance_knee: {kp: 39.666332768641794, kd: 1.2874503916928381}
      swing_knee: {kp: 2.740232739354079, kd: 0.08928239232965703}
      stance_ankle: {kp: 34.45870841755147, kd: 0.3434382462149462}
      swing_ankle: {kp: 6.826871370963331, kd: 0.4580220047553324}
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
      upper_body: {phi_b: 0.03660460848956489, phi_a_st: -0.21895760126139846, dphi_b: -0.027598413040556616, dphi_k_st: 0.05444036431808944, dphi_k_sw: -0.039219726813848804, dphi_a_st: 0.0013629318104095688, bias: -0.48107549490161355}
      inter_leg: {phi_t_st: -0.021490756669549454, phi_il: 0.0395944459971751, phi_k_st: 0.06966316165477435, phi_k_sw: -0.1996075827285972, phi_a_st: 0.05272885394082596, dphi_il: -0.2095113286521593, bias: 0.5430944787533112}
      stance_knee: {phi_k_st: -0.012999031140124077, dphi_k_st: 0.08742053527543736, bias: 0.07713900527823736}
      swing_knee: {phi_k_sw: 0.045164319010467635, dphi_k_sw: 0.0315036546916441, bias: -0.16144647975219403}
      stance_ankle: {phi_b: -0.0290893971662047, phi_k_st: 0.01500402782003067, phi_a_st: 0.05401204041934659, phi_a_sw: 0.12177785874382223, dphi_t_st: -0.07730185512246734, dphi_il: -0.009827275752558377, dphi_k_st: 0.022964610015046835, dphi_a_st: 0.017651856541687896, dphi_a_sw: 0.0036134915410271995, bias: -0.5754212197625209}
      swing_ankle: {phi_a_sw: 0.04291178774267671, dphi_a_sw: -0.07196005475255825, bias: 0.07524173980322242}
      hip_adduction: {phi_a_st: 0.1947780573424336, dphi_a_st: 0.0340573026818466, phi_roll: -0.013794131320518805, phi_yaw: -0.10038737576279025, phi_add: 0.1093083722863433, dphi_roll: 0.15457544781162047, dphi_yaw: 0.024071909707661765, dphi_add: -0.11756296288561303, bias: 0.23552095097515552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443601755508099, inter_leg: 0.9805584085477276, stance_knee: 1.0348410645992285, swing_knee: 0.8508147404076686, stance_ankle: 1.0626613185442477, swing_ankle: 0.9833968004117494, hip_adduction: 0.9752483438212703}
    pd_gains:
      upper_body: {kp: 36.86208138973608, kd: 1.1275088502362016}
      inter_leg: {kp: 28.066272847606594, kd: 0.21373115851810676}
      stance_knee: {kp: 39.668414995183056, kd: 1.292307576159339}
      swing_knee: {kp: 2.7521982772926874, kd: 0.08653009597196387}
      stance_ankle: {kp: 34.44760666021577, kd: 0.36291938579219407}
      swing_ankle: {kp: 6.806974011336786, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.505804125901644, kd: 1.0323323850763562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04342784721740267, phi_a_st: -0.19951767149160285, dphi_b: -0.02984112010145095, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.02602930386572628, dphi_a_st: 0.020211703983765966, bias: -0.4692301416832705}
      inter_leg: {phi_t_st: -0.03926991816869508, phi_il: -0.015329065466882178, phi_k_st: 0.06622293649315321, phi_k_sw: -0.203837212997365, phi_a_st: 0.05091527972266914, dphi_il: -0.18851170235662834, bias: 0.5430237290673691}
      stance_knee: {phi_k_st: -0.013135230774716322, dphi_k_st: 0.08321358544965506, bias: 0.07703481473446863}
      swing_knee: {phi_k_sw: 0.04551427134528432, dphi_k_sw: 0.03466357639564005, bias: -0.12695398358801732}
      stance_ankle: {phi_b: -0.05363805740996641, phi_k_st: 0.002909156649465578, phi_a_st: 0.044104045603775364, phi_a_sw: 0.11223915210153936, dphi_t_st: -0.0765458941669543, dphi_il: -0.01546193927798312, dphi_k_st: 0.022141325715578017, dphi_a_st: 0.009920265540811983, dphi_a_sw: 0.005367361748945141, bias: -0.5612608542980614}
      swing_ankle: {phi_a_sw: 0.01041313635347841, dphi_a_sw: -0.07419840656886365, bias: 0.06431979684660236}
      hip_adduction: {phi_a_st: 0.20642626184637913, dphi_a_st: 0.04266078653162653, phi_roll: -0.006073298539873447, phi_yaw: -0.10572562042145243, phi_add: 0.08715517198751964, dphi_roll: 0.15002597545969815, dphi_yaw: 0.06744237944931872, dphi_add: -0.12022712046299257, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9484973960378934, inter_leg: 0.9626124208433897, stance_knee: 1.0412385811735547, swing_knee: 0.839840791834638, stance_ankle: 1.0180571969042305, swing_ankle: 0.9688117700266232, hip_adduction: 1.0204338144252532}
    pd_gains:
      upper_body: {kp: 36.87781135780174, kd: 1.137743436174465}
      inter_leg: {kp: 28.034996648388216, kd: 0.21896334582485422}
      stance_knee: {kp: 39.639587578895, kd: 1.2915538151051251}
      swing_knee: {kp: 2.738631464394008, kd: 0.07961533713043618}
      stance_ankle: {kp: 34.46493679733755, kd: 0.36586899101747766}
      swing_ankle: {kp: 6.827417657456209, kd: 0.46234275779353795}
      hip_adduction: {kp: 15.504170238482539, kd: 1.0458491728318395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04211130694362865, phi_a_st: -0.1834139071598843, dphi_b: -0.02558739716612598, dphi_k_st: 0.05547226705641937, dphi_k_sw: -0.026261822973224914, dphi_a_st: 0.003167528454452405, bias: -0.4576630945653472}
      inter_leg: {phi_t_st: -0.04347708380943479, phi_il: 0.003664343294497642, phi_k_st: 0.07729935999127116, phi_k_sw: -0.19444340641326105, phi_a_st: 0.04477316556499299, dphi_il: -0.18548657854114642, bias: 0.5395773218838525}
      stance_knee: {phi_k_st: -0.019996505429043514, dphi_k_st: 0.08069578474026104, bias: 0.07929774547659474}
      swing_knee: {phi_k_sw: 0.07578901199664602, dphi_k_sw: 0.03421543964859217, bias: -0.10021045848099763}
      stance_ankle: {phi_b: -0.019278138152716756, phi_k_st: 0.025885510481422645, phi_a_st: 0.06430060314838898, phi_a_sw: 0.08091760089279963, dphi_t_st: -0.053784901120728985, dphi_il: -0.01518891043575243, dphi_k_st: 0.01894868998593027, dphi_a_st: -0.005031035575314232, dphi_a_sw: -0.0041444752126522455, bias: -0.5451194245982515}
      swing_ankle: {phi_a_sw: -0.05582722101479921, dphi_a_sw: -0.07750429496524192, bias: 0.09363814129434933}
      hip_adduction: {phi_a_st: 0.16961257785061615, dphi_a_st: 0.03594847385693807, phi_roll: 0.0543521500356319, phi_yaw: -0.08136530869535206, phi_add: 0.09229427280028622, dphi_roll: 0.1551778803219911, dphi_yaw: 0.0687336277383179, dphi_add: -0.14151025414173474, bias: 0.23965090547288706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932131342260536, inter_leg: 0.9752169174131038, stance_knee: 1.0508456885821953, swing_knee: 0.8472819140599354, stance_ankle: 1.0773990746825286, swing_ankle: 0.9613906955454499, hip_adduction: 0.9639588643029615}
    pd_gains:
      upper_body: {kp: 36.87097631910351, kd: 1.1079875359696092}
      inter_leg: {kp: 28.061998838752203, kd: 0.1943911838237144}
      stance_knee: {kp: 39.65878958063661, kd: 1.27422652845336}
      swing_knee: {kp: 2.7191122840534736, kd: 0.07072297673772222}
      stance_ankle: {kp: 34.45079373226628, kd: 0.3618813671200368}
      swing_ankle: {kp: 6.809540227202495, kd: 0.4409657160778825}
      hip_adduction: {kp: 15.496255881678533, kd: 1.0491883723815876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03274963092882631, phi_a_st: -0.19213554753697032, dphi_b: -0.029489803776080143, dphi_k_st: 0.05058048164175879, dphi_k_sw: -0.025829939094093708, dphi_a_st: 0.013728292197095251, bias: -0.4786828035103999}
      inter_leg: {phi_t_st: -0.02034917958595152, phi_il: -0.007199606920871273, phi_k_st: 0.06636199435168012, phi_k_sw: -0.19834643833060972, phi_a_st: 0.042781601995801055, dphi_il: -0.20383181374300738, bias: 0.5406518542548774}
      stance_knee: {phi_k_st: -0.007998634113892412, dphi_k_st: 0.09768484721806676, bias: 0.07424368999842286}
      swing_knee: {phi_k_sw: 0.08311225138084, dphi_k_sw: 0.02469177817221579, bias: -0.11198055478472939}
      stance_ankle: {phi_b: -0.04235223510154991, phi_k_st: 0.01924375800992544, phi_a_st: 0.08252263727311486, phi_a_sw: 0.1345900496199896, dphi_t_st: -0.07886501617587093, dphi_il: -0.005815453113077421, dphi_k_st: 0.0067268782811203695, dphi_a_st: 0.015904565188407743, dphi_a_sw: 0.0035017661338736317, bias: -0.5600242209644847}
      swing_ankle: {phi_a_sw: 0.05973437406108992, dphi_a_sw: -0.08614823203123743, bias: 0.089492848615063}
      hip_adduction: {phi_a_st: 0.17272114466879027, dphi_a_st: 0.021688348199023127, phi_roll: -0.0002587354998290813, phi_yaw: -0.09785638395765768, phi_add: 0.08850770565946042, dphi_roll: 0.14841753523712214, dphi_yaw: 0.07614050517076165, dphi_add: -0.12109122057845824, bias: 0.22724320237314147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163497774001456, inter_leg: 0.9810017082980932, stance_knee: 0.9823878314015648, swing_knee: 0.8459697847200535, stance_ankle: 1.0594318567672556, swing_ankle: 0.9932888917022259, hip_adduction: 0.9940823629406187}
    pd_gains:
      upper_body: {kp: 36.882003971445855, kd: 1.1190083624457532}
      inter_leg: {kp: 28.060562405545884, kd: 0.20774136936740564}
      stance_knee: {kp: 39.65690872833353, kd: 1.3228645918403747}
      swing_knee: {kp: 2.7287846325158003, kd: 0.08431590359909967}
      stance_ankle: {kp: 34.44715803655118, kd: 0.35483674330642634}
      swing_ankle: {kp: 6.8092028590519424, kd: 0.44331220992376036}
      hip_adduction: {kp: 15.52151327448813, kd: 1.0263287711735376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049686904579812396, phi_a_st: -0.2192494548324308, dphi_b: -0.031886329629181635, dphi_k_st: 0.06395370292330571, dphi_k_sw: -0.022005925247704512, dphi_a_st: -0.0013478645757381306, bias: -0.4689477753054275}
      inter_leg: {phi_t_st: -0.02190124573857323, phi_il: 0.0019338623660290967, phi_k_st: 0.05645746197633365, phi_k_sw: -0.18719746430817547, phi_a_st: 0.04986956408752416, dphi_il: -0.21389313690448805, bias: 0.5598079034189424}
      stance_knee: {phi_k_st: -0.023189619614479406, dphi_k_st: 0.10847229983675002, bias: 0.0912895500281178}
      swing_knee: {phi_k_sw: 0.05220948724679749, dphi_k_sw: 0.018013186649959385, bias: -0.12973030840965133}
      stance_ankle: {phi_b: -0.05161935561623428, phi_k_st: 0.002980425500067812, phi_a_st: 0.038407356220593936, phi_a_sw: 0.1039979851605496, dphi_t_st: -0.06650695921490324, dphi_il: -0.01746983802616326, dphi_k_st: 0.028917794807665157, dphi_a_st: -0.006522796737023251, dphi_a_sw: 0.017330861210028366, bias: -0.5794100040435646}
      swing_ankle: {phi_a_sw: 0.06073119461717414, dphi_a_sw: -0.07328835914619214, bias: 0.08613749772668083}
      hip_adduction: {phi_a_st: 0.15058558536453454, dphi_a_st: 0.057689424170513454, phi_roll: 0.05111157212476654, phi_yaw: -0.10011257370179369, phi_add: 0.08918078206898694, dphi_roll: 0.15063700062198243, dphi_yaw: 0.038455715941385825, dphi_add: -0.1340825526054273, bias: 0.23660833172780496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413046438823275, inter_leg: 0.9709053166949161, stance_knee: 1.0383109191311821, swing_knee: 0.80837459585944, stance_ankle: 1.0518659877400887, swing_ankle: 0.9561682928345409, hip_adduction: 0.934283162948607}
    pd_gains:
      upper_body: {kp: 36.877455966027995, kd: 1.12582992937851}
      inter_leg: {kp: 28.05968630536641, kd: 0.21619639502732638}
      stance_knee: {kp: 39.655673060220295, kd: 1.2751391524658242}
      swing_knee: {kp: 2.7204963494112206, kd: 0.08330423973068674}
      stance_ankle: {kp: 34.446381186391285, kd: 0.3807308381555854}
      swing_ankle: {kp: 6.828045459892083, kd: 0.4534978536082642}
      hip_adduction: {kp: 15.495188646740022, kd: 1.031399534930531}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042692877246526685, phi_a_st: -0.18930946080570962, dphi_b: -0.019092130463340823, dphi_k_st: 0.058709908915131635, dphi_k_sw: -0.03740742087552679, dphi_a_st: 0.00017703919207797281, bias: -0.469944358845822}
      inter_leg: {phi_t_st: -0.03881572195243124, phi_il: -0.01074629599152733, phi_k_st: 0.07017267505281628, phi_k_sw: -0.1966378532141849, phi_a_st: 0.051886959039149756, dphi_il: -0.20749045994107035, bias: 0.5391065505375777}
      stance_knee: {phi_k_st: -0.0028252873596033854, dphi_k_st: 0.1097354220269016, bias: 0.07396406394596733}
      swing_knee: {phi_k_sw: 0.0591404355751864, dphi_k_sw: 0.021675069676136475, bias: -0.11582319016193554}
      stance_ankle: {phi_b: -0.042953425669466416, phi_k_st: -0.013078627426652705, phi_a_st: 0.03400074189483668, phi_a_sw: 0.09202373144457705, dphi_t_st: -0.06848328418311958, dphi_il: 0.0005038305928838597, dphi_k_st: 0.017106250924392954, dphi_a_st: 0.005121722427638389, dphi_a_sw: 0.004423158117346863, bias: -0.560258620345928}
      swing_ankle: {phi_a_sw: 0.055114688955985654, dphi_a_sw: -0.10490303338522129, bias: 0.08358653727564465}
      hip_adduction: {phi_a_st: 0.16581206304994295, dphi_a_st: 0.013864353885570155, phi_roll: 0.005564342337685193, phi_yaw: -0.1096532290655326, phi_add: 0.08992572752694529, dphi_roll: 0.15961757506728722, dphi_yaw: 0.07981514642376746, dphi_add: -0.11373512384901613, bias: 0.22003659461969755}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9498727006939236, inter_leg: 0.9660690619574391, stance_knee: 1.0736575677660862, swing_knee: 0.8664700924184925, stance_ankle: 1.021910367938422, swing_ankle: 0.9829172012305344, hip_adduction: 0.9750993715997677}
    pd_gains:
      upper_body: {kp: 36.906791188313285, kd: 1.1007659317944702}
      inter_leg: {kp: 28.045498843003283, kd: 0.21015118574454636}
      stance_knee: {kp: 39.67036345904388, kd: 1.2549692764917308}
      swing_knee: {kp: 2.7370298432451987, kd: 0.07377518696670884}
      stance_ankle: {kp: 34.471091783856636, kd: 0.3531443081120404}
      swing_ankle: {kp: 6.803994982988131, kd: 0.44919535565562}
      hip_adduction: {kp: 15.533530322627914, kd: 1.0283019268673068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053096552978122366, phi_a_st: -0.22680383363979753, dphi_b: -0.03155498562315198, dphi_k_st: 0.057662944413055965, dphi_k_sw: -0.04799517893542934, dphi_a_st: -0.002611336282311385, bias: -0.47607321070487896}
      inter_leg: {phi_t_st: -0.03654167733402565, phi_il: 0.01553760686956885, phi_k_st: 0.09246463009141868, phi_k_sw: -0.20987619126035914, phi_a_st: 0.061518830921149376, dphi_il: -0.2223725807634689, bias: 0.5329593230374841}
      stance_knee: {phi_k_st: -0.03746055985974606, dphi_k_st: 0.09760085103637524, bias: 0.07451631794167958}
      swing_knee: {phi_k_sw: 0.1036630468113322, dphi_k_sw: 0.024838207389683974, bias: -0.13646834135296482}
      stance_ankle: {phi_b: -0.052927901495674286, phi_k_st: -0.0010617687016355182, phi_a_st: 0.07099946469105589, phi_a_sw: 0.10825026034524805, dphi_t_st: -0.07096850137315813, dphi_il: -0.024727617021601672, dphi_k_st: 0.019656852951720143, dphi_a_st: 0.007901588949210265, dphi_a_sw: 0.00923981191887493, bias: -0.5566958511133103}
      swing_ankle: {phi_a_sw: -0.0860872395707211, dphi_a_sw: -0.10373109846173625, bias: 0.0824367386551836}
      hip_adduction: {phi_a_st: 0.18041821757615126, dphi_a_st: 0.05556384524230251, phi_roll: -0.01654440256898015, phi_yaw: -0.09569456218624245, phi_add: 0.09469138203795814, dphi_roll: 0.14199191848100784, dphi_yaw: 0.028218842536346253, dphi_add: -0.0892772829956262, bias: 0.237220486137665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295370009255525, inter_leg: 1.0072953346820566, stance_knee: 0.9882436633628231, swing_knee: 0.8601859029219573, stance_ankle: 1.0407279914766645, swing_ankle: 1.0027549740913277, hip_adduction: 0.9628503007919554}
    pd_gains:
      upper_body: {kp: 36.85592701263926, kd: 1.1133841610567476}
      inter_leg: {kp: 28.066822249709436, kd: 0.181681704723933}
      stance_knee: {kp: 39.6533711185506, kd: 1.26622114538711}
      swing_knee: {kp: 2.706290988257699, kd: 0.07303777590731139}
      stance_ankle: {kp: 34.46138431972626, kd: 0.36936825486593655}
      swing_ankle: {kp: 6.8338638488503, kd: 0.4630402205451436}
      hip_adduction: {kp: 15.551345154481576, kd: 1.0277691848673451}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034458102962345784, phi_a_st: -0.21717877073607889, dphi_b: -0.04403790686526357, dphi_k_st: 0.0622856099091029, dphi_k_sw: -0.03241370727048731, dphi_a_st: -0.015816002552958296, bias: -0.4900417951949957}
      inter_leg: {phi_t_st: -0.04969459777984239, phi_il: -0.006741341295337605, phi_k_st: 0.07223659592806764, phi_k_sw: -0.18792924465705507, phi_a_st: 0.05630443717318945, dphi_il: -0.21046366968468158, bias: 0.5364908823424911}
      stance_knee: {phi_k_st: 0.003897610839904709, dphi_k_st: 0.10084232194866977, bias: 0.07557599037455331}
      swing_knee: {phi_k_sw: 0.06175991146053167, dphi_k_sw: 0.008253898913278268, bias: -0.13643318129097198}
      stance_ankle: {phi_b: -0.04379186955146158, phi_k_st: 0.02529220815267083, phi_a_st: 0.042111030002645176, phi_a_sw: 0.09465086022973282, dphi_t_st: -0.06329932465795056, dphi_il: 0.0052197328566087765, dphi_k_st: 0.019298938931062062, dphi_a_st: 0.02114271947717898, dphi_a_sw: -0.0029657384013856355, bias: -0.5817496169042627}
      swing_ankle: {phi_a_sw: 0.04122872036774675, dphi_a_sw: -0.12517855746681844, bias: 0.0821569640453055}
      hip_adduction: {phi_a_st: 0.14541592006501355, dphi_a_st: 0.01896077201345154, phi_roll: -0.012724976025386005, phi_yaw: -0.11633334366101505, phi_add: 0.09114568511958708, dphi_roll: 0.16325109101017765, dphi_yaw: 0.06841349973674295, dphi_add: -0.1176610053275164, bias: 0.23867093783332322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295503371969721, inter_leg: 0.9716755243170045, stance_knee: 1.0290741834160744, swing_knee: 0.8163797660967159, stance_ankle: 1.027817767183087, swing_ankle: 0.9885391644095413, hip_adduction: 0.9556821044445447}
    pd_gains:
      upper_body: {kp: 36.878029283995, kd: 1.1210067035607925}
      inter_leg: {kp: 28.04169617598761, kd: 0.19041656352234493}
      stance_knee: {kp: 39.67030349871413, kd: 1.3213679330638255}
      swing_knee: {kp: 2.739469389533645, kd: 0.07708697318560734}
      stance_ankle: {kp: 34.472120217643514, kd: 0.362629809425766}
      swing_ankle: {kp: 6.833023705497448, kd: 0.44342286737728553}
      hip_adduction: {kp: 15.507632275811511, kd: 1.0458636210621655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04305679954019141, phi_a_st: -0.21943111526685252, dphi_b: -0.041121533153623935, dphi_k_st: 0.05805445439099879, dphi_k_sw: -0.023321327543253043, dphi_a_st: 0.01166449224808854, bias: -0.4627471369720471}
      inter_leg: {phi_t_st: -0.06506953970236594, phi_il: -0.013669555022949352, phi_k_st: 0.05921432446772256, phi_k_sw: -0.1868775228472761, phi_a_st: 0.04770959480792286, dphi_il: -0.19502590480294218, bias: 0.5298676340530041}
      stance_knee: {phi_k_st: -0.01509837099979556, dphi_k_st: 0.10187572408986398, bias: 0.07230258380125572}
      swing_knee: {phi_k_sw: 0.09171843626298135, dphi_k_sw: 0.033522936580356925, bias: -0.17773869878857343}
      stance_ankle: {phi_b: -0.0427854126926994, phi_k_st: 0.012580896741337012, phi_a_st: 0.0959443414729518, phi_a_sw: 0.11535933300616921, dphi_t_st: -0.10036155658141895, dphi_il: -0.007817203439073876, dphi_k_st: -0.013373140392846034, dphi_a_st: -0.00870833271363206, dphi_a_sw: 0.006104269465038909, bias: -0.5639419744367998}
      swing_ankle: {phi_a_sw: 0.06138037597176811, dphi_a_sw: -0.05014982825981629, bias: 0.07573038950674742}
      hip_adduction: {phi_a_st: 0.15001759650198204, dphi_a_st: 0.027856868146633535, phi_roll: -0.0005976041600674019, phi_yaw: -0.09980302839676032, phi_add: 0.09633611930899089, dphi_roll: 0.14657252239809546, dphi_yaw: 0.007220736158110091, dphi_add: -0.13340812945874259, bias: 0.22495295573720828}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248680433211566, inter_leg: 0.959309112612776, stance_knee: 1.0442077144113169, swing_knee: 0.811376708567993, stance_ankle: 1.0354976032131706, swing_ankle: 0.9826669474438754, hip_adduction: 0.9711395294114583}
    pd_gains:
      upper_body: {kp: 36.87298996600322, kd: 1.1326596014092767}
      inter_leg: {kp: 28.060139976938718, kd: 0.1884290742696284}
      stance_knee: {kp: 39.636257933090846, kd: 1.2796782011119168}
      swing_knee: {kp: 2.7346170406061083, kd: 0.08681994419134542}
      stance_ankle: {kp: 34.44362226926664, kd: 0.3488794850803283}
      swing_ankle: {kp: 6.823658410883678, kd: 0.4467794613235849}
      hip_adduction: {kp: 15.528543037291788, kd: 1.0383542057868287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043205913127007826, phi_a_st: -0.23666537012644842, dphi_b: -0.01646039163271433, dphi_k_st: 0.06170887499762288, dphi_k_sw: -0.053346987066042593, dphi_a_st: 0.010700602343568177, bias: -0.47614033900456887}
      inter_leg: {phi_t_st: -0.04069546726713863, phi_il: -0.007553788201501847, phi_k_st: 0.07191623850335943, phi_k_sw: -0.19496811359727595, phi_a_st: 0.04237626790635722, dphi_il: -0.19355049202343155, bias: 0.5378076584034989}
      stance_knee: {phi_k_st: -0.0333329414188944, dphi_k_st: 0.11462760948719251, bias: 0.09002895817835407}
      swing_knee: {phi_k_sw: 0.029277110951372892, dphi_k_sw: 0.06027418150347416, bias: -0.16413974337439774}
      stance_ankle: {phi_b: -0.051788322527317264, phi_k_st: -0.0003878576425439841, phi_a_st: 0.034422405254181145, phi_a_sw: 0.1083572076202929, dphi_t_st: -0.05329939958121004, dphi_il: -0.004530539416102987, dphi_k_st: 0.020720141370166482, dphi_a_st: -0.015312876727431497, dphi_a_sw: 0.004124254451610157, bias: -0.5625604332466998}
      swing_ankle: {phi_a_sw: 0.03983639992895992, dphi_a_sw: -0.09905991602213378, bias: 0.06370049926685561}
      hip_adduction: {phi_a_st: 0.1592038761806176, dphi_a_st: 0.010137880210906149, phi_roll: -0.018443488387757244, phi_yaw: -0.11235641912775084, phi_add: 0.09562684493539046, dphi_roll: 0.13057972829621145, dphi_yaw: 0.09051960210362367, dphi_add: -0.1135995062133728, bias: 0.2155002519236849}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207890389788291, inter_leg: 0.9834199970046854, stance_knee: 1.0415218909387816, swing_knee: 0.8097123972308045, stance_ankle: 1.0578051008154783, swing_ankle: 0.9622193747861307, hip_adduction: 0.9115630901504123}
    pd_gains:
      upper_body: {kp: 36.87155010241323, kd: 1.1120830906774635}
      inter_leg: {kp: 28.051583544917097, kd: 0.18952748298078673}
      stance_knee: {kp: 39.649868270050256, kd: 1.2721546035558944}
      swing_knee: {kp: 2.7167329707190033, kd: 0.0829651634359846}
      stance_ankle: {kp: 34.445769710488584, kd: 0.36523319729675485}
      swing_ankle: {kp: 6.8011487369712444, kd: 0.43912124465459856}
      hip_adduction: {kp: 15.527142769679063, kd: 1.0336050742030274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06835115016226116, phi_a_st: -0.22164491691266003, dphi_b: -0.03791651815644974, dphi_k_st: 0.04978676849300247, dphi_k_sw: -0.028192002213233997, dphi_a_st: -0.014078370908230511, bias: -0.4721318910395031}
      inter_leg: {phi_t_st: -0.03991739060598761, phi_il: -0.013380474146133546, phi_k_st: 0.06320884996218241, phi_k_sw: -0.19405711357084116, phi_a_st: 0.04445196186139529, dphi_il: -0.22629552870345754, bias: 0.5347360018245025}
      stance_knee: {phi_k_st: -0.026107996055909168, dphi_k_st: 0.11073768442363137, bias: 0.08722037707421597}
      swing_knee: {phi_k_sw: 0.0526835932485109, dphi_k_sw: -0.012997064930121623, bias: -0.13546873441245663}
      stance_ankle: {phi_b: -0.055870853828291454, phi_k_st: -0.0001869363359790939, phi_a_st: 0.07644045980212624, phi_a_sw: 0.14758084492357698, dphi_t_st: -0.06968672391477389, dphi_il: -0.011182635346546128, dphi_k_st: -0.0034118851943869596, dphi_a_st: -0.011906264373304417, dphi_a_sw: -0.0010171228822968355, bias: -0.5747843841417283}
      swing_ankle: {phi_a_sw: 0.044530934610646396, dphi_a_sw: -0.12355988463918895, bias: 0.058375336512316495}
      hip_adduction: {phi_a_st: 0.17958543729820867, dphi_a_st: 0.0318653171193436, phi_roll: -0.01743471309356434, phi_yaw: -0.08743417711972631, phi_add: 0.09640136554168444, dphi_roll: 0.15115214000748356, dphi_yaw: 0.06464687064014395, dphi_add: -0.09347422284671873, bias: 0.23238518447959886}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9399637275385754, inter_leg: 0.978263702075267, stance_knee: 1.0481352115862295, swing_knee: 0.8070346832377148, stance_ankle: 1.060168938627784, swing_ankle: 0.9550226906680516, hip_adduction: 0.922459981497129}
    pd_gains:
      upper_body: {kp: 36.86237215441714, kd: 1.1156674607843142}
      inter_leg: {kp: 28.0553470749069, kd: 0.19538590277519566}
      stance_knee: {kp: 39.66628836135899, kd: 1.2843471299088778}
      swing_knee: {kp: 2.7237410791601118, kd: 0.08550698945975513}
      stance_ankle: {kp: 34.44166421433222, kd: 0.3702981239409562}
      swing_ankle: {kp: 6.80909933641734, kd: 0.44687050114214844}
      hip_adduction: {kp: 15.529371513567837, kd: 1.0429873165503354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07542206296798204, phi_a_st: -0.23914299495489258, dphi_b: -0.03723678666534953, dphi_k_st: 0.05257457377686014, dphi_k_sw: -0.03660624128329382, dphi_a_st: -0.01949218230979974, bias: -0.4676543201576633}
      inter_leg: {phi_t_st: -0.0359469847644924, phi_il: -0.0161651464239828, phi_k_st: 0.07165404494602293, phi_k_sw: -0.20348910378911317, phi_a_st: 0.043527392507234246, dphi_il: -0.23229960999795146, bias: 0.5338394579608586}
      stance_knee: {phi_k_st: -0.036488630276336864, dphi_k_st: 0.10533915293306287, bias: 0.09038638680896291}
      swing_knee: {phi_k_sw: 0.05712965047167818, dphi_k_sw: -0.006800584433341816, bias: -0.13357676729406529}
      stance_ankle: {phi_b: -0.04641716930168122, phi_k_st: 0.01871693193596318, phi_a_st: 0.07803153528040448, phi_a_sw: 0.15379043266662284, dphi_t_st: -0.06050033683903313, dphi_il: -0.02409255406294582, dphi_k_st: -0.009730952053607335, dphi_a_st: 0.0048950327007044585, dphi_a_sw: 0.00046481026360577216, bias: -0.571193866418432}
      swing_ankle: {phi_a_sw: 0.043080992316495675, dphi_a_sw: -0.11612887760299516, bias: 0.05423933911756945}
      hip_adduction: {phi_a_st: 0.17720454490806412, dphi_a_st: 0.03681462417922527, phi_roll: -0.016848963410356497, phi_yaw: -0.08215079958146171, phi_add: 0.10576677922412794, dphi_roll: 0.1498207134953118, dphi_yaw: 0.0691224230017422, dphi_add: -0.09075487046786189, bias: 0.2276062886118314}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9474649185157882, inter_leg: 0.9576794282716257, stance_knee: 1.011613412516736, swing_knee: 0.8050262270165325, stance_ankle: 1.0372502404922856, swing_ankle: 0.9859312088315149, hip_adduction: 0.945663915282733}
    pd_gains:
      upper_body: {kp: 36.9066568750364, kd: 1.0842333162516453}
      inter_leg: {kp: 28.056591257058326, kd: 0.21477722189700318}
      stance_knee: {kp: 39.67595457772534, kd: 1.2919214778220658}
      swing_knee: {kp: 2.7419147550089025, kd: 0.07371040084349428}
      stance_ankle: {kp: 34.44324502499237, kd: 0.35056659072738006}
      swing_ankle: {kp: 6.835714568679814, kd: 0.4172707340738148}
      hip_adduction: {kp: 15.538314788030887, kd: 1.0515936568017838}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05259798278652244, phi_a_st: -0.2427751529259454, dphi_b: -0.03906138188106137, dphi_k_st: 0.06162496027527747, dphi_k_sw: -0.04617994758728371, dphi_a_st: -0.019799013478250638, bias: -0.4936924174066804}
      inter_leg: {phi_t_st: -0.036683135423991105, phi_il: -0.0015789491773807898, phi_k_st: 0.05321469352732618, phi_k_sw: -0.2105446631662727, phi_a_st: 0.02712568216211549, dphi_il: -0.20330204994768353, bias: 0.5354357087826933}
      stance_knee: {phi_k_st: -0.025339327087730203, dphi_k_st: 0.08643760476594614, bias: 0.08484713316413227}
      swing_knee: {phi_k_sw: 0.09040718208371791, dphi_k_sw: 0.0044567253935693905, bias: -0.1272423710282467}
      stance_ankle: {phi_b: -0.053730817531497756, phi_k_st: -0.011072050284954935, phi_a_st: 0.05617007540640445, phi_a_sw: 0.1304700946576008, dphi_t_st: -0.08075979174719271, dphi_il: -0.02990908753802798, dphi_k_st: 0.00667558745926968, dphi_a_st: -0.0013428868358075956, dphi_a_sw: -0.008356676187082822, bias: -0.5721365493014055}
      swing_ankle: {phi_a_sw: 0.03425003195698473, dphi_a_sw: -0.045678734086010635, bias: 0.09197030821869744}
      hip_adduction: {phi_a_st: 0.15667237423273042, dphi_a_st: 0.009095379049857492, phi_roll: -0.015272584727032749, phi_yaw: -0.09797712694703223, phi_add: 0.09705187403313242, dphi_roll: 0.1411908182965995, dphi_yaw: 0.07251643221381626, dphi_add: -0.10800979176806584, bias: 0.21444636019305166}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341049419449169, inter_leg: 0.9679305815711465, stance_knee: 1.0770674511504421, swing_knee: 0.8165866461261303, stance_ankle: 1.0262160475858026, swing_ankle: 0.9699562691093436, hip_adduction: 0.9582875890531126}
    pd_gains:
      upper_body: {kp: 36.88816890554984, kd: 1.1041697750814208}
      inter_leg: {kp: 28.063567419695612, kd: 0.22172668860770173}
      stance_knee: {kp: 39.64314263494919, kd: 1.2867692229252063}
      swing_knee: {kp: 2.7371050643529227, kd: 0.06737874780176706}
      stance_ankle: {kp: 34.45349155783723, kd: 0.341373492518693}
      swing_ankle: {kp: 6.823921384773862, kd: 0.47978712499240467}
      hip_adduction: {kp: 15.491510160082166, kd: 1.0367086399247059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04205120363351524, phi_a_st: -0.23246010454901597, dphi_b: -0.04327006559284025, dphi_k_st: 0.0589630176634521, dphi_k_sw: -0.028687886110623832, dphi_a_st: 0.005008960026103045, bias: -0.4708057314188333}
      inter_leg: {phi_t_st: -0.03049454146867622, phi_il: -0.012457591764442328, phi_k_st: 0.07198441358985432, phi_k_sw: -0.19339688239165903, phi_a_st: 0.044092768205046394, dphi_il: -0.18139484041953974, bias: 0.5361683489985007}
      stance_knee: {phi_k_st: -0.01989479379464764, dphi_k_st: 0.10483935455317044, bias: 0.08810618356802866}
      swing_knee: {phi_k_sw: 0.05144440944651732, dphi_k_sw: 0.010750272074750128, bias: -0.13760934862155097}
      stance_ankle: {phi_b: -0.0486109649359687, phi_k_st: -0.0062162787547827445, phi_a_st: 0.027973275078706613, phi_a_sw: 0.11109554819497003, dphi_t_st: -0.07493184971136609, dphi_il: -0.008688120639178206, dphi_k_st: 0.029861543548294074, dphi_a_st: 0.0008349287987084323, dphi_a_sw: -0.0007502207854680441, bias: -0.5650898284834619}
      swing_ankle: {phi_a_sw: 0.04173960408931529, dphi_a_sw: -0.0998810201481049, bias: 0.07193401103074135}
      hip_adduction: {phi_a_st: 0.17164555095780795, dphi_a_st: 0.027077657554686684, phi_roll: -0.008324513843157293, phi_yaw: -0.08776952104625856, phi_add: 0.07822787324410412, dphi_roll: 0.151017350424041, dphi_yaw: 0.07149061368890723, dphi_add: -0.11944536966151187, bias: 0.21870479067502147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341049419449169, inter_leg: 0.9679305815711465, stance_knee: 1.0770674511504421, swing_knee: 0.8215790523751721, stance_ankle: 1.0262160475858026, swing_ankle: 0.9700387867758352, hip_adduction: 0.9582875890531126}
    pd_gains:
      upper_body: {kp: 36.88048937017672, kd: 1.1041697750814208}
      inter_leg: {kp: 28.063567419695612, kd: 0.22172668860770173}
      stance_knee: {kp: 39.64314263494919, kd: 1.2867692229252063}
      swing_knee: {kp: 2.7371050643529227, kd: 0.06320096049416085}
      stance_ankle: {kp: 34.45349155783723, kd: 0.341373492518693}
      swing_ankle: {kp: 6.79875171458106, kd: 0.4210093956456995}
      hip_adduction: {kp: 15.560082374774328, kd: 1.0365547937157817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04205120363351524, phi_a_st: -0.23246010454901597, dphi_b: -0.04327006559284025, dphi_k_st: 0.05398835851271137, dphi_k_sw: -0.03656438215725846, dphi_a_st: -0.02597478311915759, bias: -0.4568045751245467}
      inter_leg: {phi_t_st: -0.03049454146867622, phi_il: -0.03719781505711805, phi_k_st: 0.07198441358985432, phi_k_sw: -0.19339688239165903, phi_a_st: 0.04377475335873688, dphi_il: -0.18139484041953974, bias: 0.5751050287462306}
      stance_knee: {phi_k_st: -0.021655426017086934, dphi_k_st: 0.0750565980008875, bias: 0.08810618356802866}
      swing_knee: {phi_k_sw: 0.09388596339921874, dphi_k_sw: 0.010750272074750128, bias: -0.1316468408988913}
      stance_ankle: {phi_b: -0.04301020566428865, phi_k_st: -0.0062162787547827445, phi_a_st: 0.07117609828609993, phi_a_sw: 0.11109554819497003, dphi_t_st: -0.07493184971136609, dphi_il: 0.015536210516430355, dphi_k_st: -0.002843473519432902, dphi_a_st: -0.00020708799069831516, dphi_a_sw: -0.002766693885407433, bias: -0.5650898284834619}
      swing_ankle: {phi_a_sw: 0.03330376470004299, dphi_a_sw: -0.11328496460164936, bias: 0.07193401103074135}
      hip_adduction: {phi_a_st: 0.17164555095780795, dphi_a_st: 0.027077657554686684, phi_roll: -0.010775362513472667, phi_yaw: -0.09652529527139736, phi_add: 0.07822787324410412, dphi_roll: 0.13466362035280474, dphi_yaw: 0.10617230906874182, dphi_add: -0.11944536966151187, bias: 0.22260281191609943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327205231783762, inter_leg: 0.9820009339648378, stance_knee: 1.0770674511504421, swing_knee: 0.8561266374769946, stance_ankle: 1.0703984715014516, swing_ankle: 0.9699562691093436, hip_adduction: 0.9624548914826998}
    pd_gains:
      upper_body: {kp: 36.90152911576033, kd: 1.0918852478612315}
      inter_leg: {kp: 28.063567419695612, kd: 0.22172668860770173}
      stance_knee: {kp: 39.64314263494919, kd: 1.2404669479874362}
      swing_knee: {kp: 2.724199244578107, kd: 0.07541016275491635}
      stance_ankle: {kp: 34.42890705430149, kd: 0.3658022395000745}
      swing_ankle: {kp: 6.836024143592725, kd: 0.4385031105475489}
      hip_adduction: {kp: 15.491510160082166, kd: 1.0394207040642534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05033917082279285, phi_a_st: -0.22585159184015274, dphi_b: -0.02666325112288029, dphi_k_st: 0.0798403622263477, dphi_k_sw: -0.055007726991358585, dphi_a_st: 0.005008960026103045, bias: -0.48699772218728643}
      inter_leg: {phi_t_st: -0.03739358346055629, phi_il: -0.02237535328687105, phi_k_st: 0.0743968339389652, phi_k_sw: -0.20818475663345315, phi_a_st: 0.044092768205046394, dphi_il: -0.21391145211631396, bias: 0.5388430545467222}
      stance_knee: {phi_k_st: -0.013627426048609868, dphi_k_st: 0.10483935455317044, bias: 0.07438126682364427}
      swing_knee: {phi_k_sw: 0.10033245999920591, dphi_k_sw: 0.010750272074750128, bias: -0.16508377145296071}
      stance_ankle: {phi_b: -0.05318231638367865, phi_k_st: -0.0062162787547827445, phi_a_st: 0.06071462212264285, phi_a_sw: 0.11109554819497003, dphi_t_st: -0.07493184971136609, dphi_il: -0.035532463838231526, dphi_k_st: 0.029861543548294074, dphi_a_st: 0.012305081339520026, dphi_a_sw: -0.004552243448655404, bias: -0.5536327465207505}
      swing_ankle: {phi_a_sw: 0.04287742783486822, dphi_a_sw: -0.0998810201481049, bias: 0.08789687471942306}
      hip_adduction: {phi_a_st: 0.15646810444003714, dphi_a_st: 0.03901816516508358, phi_roll: -0.010728408557332762, phi_yaw: -0.09096939572766542, phi_add: 0.07811789338143439, dphi_roll: 0.15221275957200242, dphi_yaw: 0.09932366959611152, dphi_add: -0.11944536966151187, bias: 0.21304691018227723}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432345474975035, inter_leg: 0.9789735696489991, stance_knee: 1.05663012970342, swing_knee: 0.8062071882729656, stance_ankle: 1.0540171806905445, swing_ankle: 0.9984703486905611, hip_adduction: 0.9923312617646582}
    pd_gains:
      upper_body: {kp: 36.88860401826602, kd: 1.1008711876125052}
      inter_leg: {kp: 28.048026941075573, kd: 0.2404021528334238}
      stance_knee: {kp: 39.652895986584205, kd: 1.2655714512716798}
      swing_knee: {kp: 2.7184936233534014, kd: 0.07810886489027034}
      stance_ankle: {kp: 34.45043760599682, kd: 0.36569350568802944}
      swing_ankle: {kp: 6.828471960278517, kd: 0.4763655355281824}
      hip_adduction: {kp: 15.485395961455072, kd: 1.0604380332699852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05051653216921268, phi_a_st: -0.23581614559143202, dphi_b: -0.04187307033561595, dphi_k_st: 0.06543496280334388, dphi_k_sw: -0.027750917566029473, dphi_a_st: -0.012146093770137194, bias: -0.48945143318929574}
      inter_leg: {phi_t_st: -0.021819799227189594, phi_il: -0.013375269106069176, phi_k_st: 0.06076799449857169, phi_k_sw: -0.18937584357630294, phi_a_st: 0.05075168618740987, dphi_il: -0.1953907845762115, bias: 0.5418198801298159}
      stance_knee: {phi_k_st: -0.011200173447572247, dphi_k_st: 0.10295374446384602, bias: 0.08044311721888235}
      swing_knee: {phi_k_sw: 0.04692816480034767, dphi_k_sw: 0.01743386223202667, bias: -0.11517846938483076}
      stance_ankle: {phi_b: -0.04942773652524381, phi_k_st: -0.010081755574021902, phi_a_st: 0.04806312895987438, phi_a_sw: 0.14272659587456096, dphi_t_st: -0.08059375897183425, dphi_il: -0.023388877342418426, dphi_k_st: -0.006595359508285275, dphi_a_st: 0.004963005820446053, dphi_a_sw: -0.0007718467428878646, bias: -0.5663238892470517}
      swing_ankle: {phi_a_sw: 0.025783174300657286, dphi_a_sw: -0.1232981572471189, bias: 0.07762152694608858}
      hip_adduction: {phi_a_st: 0.16833136265413232, dphi_a_st: 0.026372113753965608, phi_roll: -0.01007678021448091, phi_yaw: -0.09518358998215327, phi_add: 0.082858039830932, dphi_roll: 0.1411121993874882, dphi_yaw: 0.07013765909844835, dphi_add: -0.0907951824882566, bias: 0.21748157055885614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9084027174553869, inter_leg: 0.9487866647824389, stance_knee: 1.069404350741123, swing_knee: 0.8163105648933384, stance_ankle: 1.0608333013483922, swing_ankle: 0.9868137853100948, hip_adduction: 0.9706173294869755}
    pd_gains:
      upper_body: {kp: 36.85344447440805, kd: 1.0849461190164504}
      inter_leg: {kp: 28.05996050958893, kd: 0.22236685925085706}
      stance_knee: {kp: 39.676756284999016, kd: 1.261906719825317}
      swing_knee: {kp: 2.7214748693905384, kd: 0.07586912494387368}
      stance_ankle: {kp: 34.4625318085293, kd: 0.3518021363183597}
      swing_ankle: {kp: 6.841546189859662, kd: 0.44172807074048726}
      hip_adduction: {kp: 15.51604623322495, kd: 1.0430417500254128}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059587419505466296, phi_a_st: -0.23435459363271102, dphi_b: -0.035251394465496196, dphi_k_st: 0.08431797828922781, dphi_k_sw: -0.04446174565214414, dphi_a_st: -0.0021511135082016956, bias: -0.46389937637651457}
      inter_leg: {phi_t_st: -0.04109360217601129, phi_il: -0.009539438387835166, phi_k_st: 0.060805920332566085, phi_k_sw: -0.18852902347199124, phi_a_st: 0.05951638425032148, dphi_il: -0.2120625629248239, bias: 0.5607684723874662}
      stance_knee: {phi_k_st: -0.02353869249294541, dphi_k_st: 0.11149625903943705, bias: 0.06974248947324731}
      swing_knee: {phi_k_sw: 0.05606101453244721, dphi_k_sw: 0.0350063263590536, bias: -0.1316515670723494}
      stance_ankle: {phi_b: -0.054302228774824636, phi_k_st: 0.006831200767275353, phi_a_st: 0.07648694384894741, phi_a_sw: 0.09332742264750372, dphi_t_st: -0.04742441283265812, dphi_il: -0.02748085279422123, dphi_k_st: 0.02448219475218365, dphi_a_st: 0.011498590654592028, dphi_a_sw: 0.014897999942871594, bias: -0.5554206055143602}
      swing_ankle: {phi_a_sw: 0.054670864869937386, dphi_a_sw: -0.10180927994512036, bias: 0.10054288852300498}
      hip_adduction: {phi_a_st: 0.15938737854709967, dphi_a_st: 0.035831153480944004, phi_roll: -0.015825438070898028, phi_yaw: -0.10439682376958098, phi_add: 0.08701254137739359, dphi_roll: 0.13458558100488746, dphi_yaw: 0.05537623221342007, dphi_add: -0.09874522309379502, bias: 0.21806471306981468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247019082344615, inter_leg: 0.9678013518680422, stance_knee: 1.0811308529986519, swing_knee: 0.8289848155858071, stance_ankle: 1.0562478414193865, swing_ankle: 0.9942690106492984, hip_adduction: 0.9668605248351531}
    pd_gains:
      upper_body: {kp: 36.90597692266156, kd: 1.1227426825717923}
      inter_leg: {kp: 28.042457503141122, kd: 0.220693726234138}
      stance_knee: {kp: 39.688203731080726, kd: 1.244972885833087}
      swing_knee: {kp: 2.7296458237515253, kd: 0.07497886911767486}
      stance_ankle: {kp: 34.51509816403709, kd: 0.33497106668247706}
      swing_ankle: {kp: 6.82716215506734, kd: 0.44665582456956465}
      hip_adduction: {kp: 15.512352067325848, kd: 1.0453462812476746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06565321952353283, phi_a_st: -0.20993170714718173, dphi_b: -0.010058806383038564, dphi_k_st: 0.08894570451334925, dphi_k_sw: -0.045066367874907136, dphi_a_st: -0.0028724762547786267, bias: -0.45703861544105995}
      inter_leg: {phi_t_st: -0.021223596991207187, phi_il: -0.00199131687432945, phi_k_st: 0.08622650076676558, phi_k_sw: -0.2204269639523184, phi_a_st: 0.04689428855537924, dphi_il: -0.2119606934317259, bias: 0.5350656020114931}
      stance_knee: {phi_k_st: -0.006092851038490869, dphi_k_st: 0.09273259944569391, bias: 0.07941918221928956}
      swing_knee: {phi_k_sw: 0.02449486927157486, dphi_k_sw: 0.017336934022887388, bias: -0.11888857879934624}
      stance_ankle: {phi_b: -0.05316425330731031, phi_k_st: 0.004636095382730696, phi_a_st: 0.09457249413036477, phi_a_sw: 0.09663683151084249, dphi_t_st: -0.08313808433516796, dphi_il: -0.04018006786229026, dphi_k_st: 0.006374086819619658, dphi_a_st: 0.006471532392868441, dphi_a_sw: -0.004002675641580897, bias: -0.5720336881038056}
      swing_ankle: {phi_a_sw: 0.04054784416763622, dphi_a_sw: -0.09410253729992349, bias: 0.0810739208630839}
      hip_adduction: {phi_a_st: 0.1514197043958576, dphi_a_st: 0.04510284768092123, phi_roll: -0.003239779646418937, phi_yaw: -0.08410878300187268, phi_add: 0.08577648379201806, dphi_roll: 0.16828733657694456, dphi_yaw: 0.10114928361680803, dphi_add: -0.06393671422932434, bias: 0.21395393842102414}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280465178292292, inter_leg: 0.971451680881926, stance_knee: 1.0464812412947297, swing_knee: 0.8644676744900989, stance_ankle: 1.018265178203171, swing_ankle: 0.9676534739754437, hip_adduction: 0.9622875540263592}
    pd_gains:
      upper_body: {kp: 36.87765765895415, kd: 1.107137074251254}
      inter_leg: {kp: 28.049923662306835, kd: 0.22415280770213933}
      stance_knee: {kp: 39.65652611526171, kd: 1.2732721616295812}
      swing_knee: {kp: 2.6932871215641465, kd: 0.06960437780943837}
      stance_ankle: {kp: 34.45474342263022, kd: 0.3667125492288645}
      swing_ankle: {kp: 6.817168306243611, kd: 0.43520098696904763}
      hip_adduction: {kp: 15.49330505900373, kd: 1.0382391663076385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056757623440181974, phi_a_st: -0.2376102931807293, dphi_b: -0.04102335906441163, dphi_k_st: 0.058281471893761067, dphi_k_sw: -0.04319052746381512, dphi_a_st: -0.011783935543453203, bias: -0.4772983237728991}
      inter_leg: {phi_t_st: -0.008803837645988554, phi_il: -0.010910183148416137, phi_k_st: 0.079080506730211, phi_k_sw: -0.21085518622237973, phi_a_st: 0.04180500792167449, dphi_il: -0.2098764914044732, bias: 0.5462563824150782}
      stance_knee: {phi_k_st: -0.021907201654708674, dphi_k_st: 0.07897250064293761, bias: 0.09059505398764069}
      swing_knee: {phi_k_sw: 0.04418955656160409, dphi_k_sw: 0.062257585879024704, bias: -0.1252672732893179}
      stance_ankle: {phi_b: -0.04887800217104135, phi_k_st: 0.0018869780566379292, phi_a_st: 0.11847927830310216, phi_a_sw: 0.1420823339832686, dphi_t_st: -0.08164651858840162, dphi_il: -0.006509573961068908, dphi_k_st: 0.0014895806233653844, dphi_a_st: -0.019961003511790313, dphi_a_sw: -0.002733505830878149, bias: -0.5617433836606115}
      swing_ankle: {phi_a_sw: 0.071816052584886, dphi_a_sw: -0.08119185684966403, bias: 0.08348972359370574}
      hip_adduction: {phi_a_st: 0.16333923964458402, dphi_a_st: 0.015215580481422113, phi_roll: -0.0009054667415184189, phi_yaw: -0.1014822640239978, phi_add: 0.09385462835369514, dphi_roll: 0.13535398754417863, dphi_yaw: 0.11313876325533026, dphi_add: -0.136744580891787, bias: 0.20586960756942055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200958734439677, inter_leg: 0.979052531396513, stance_knee: 1.041741401902059, swing_knee: 0.8709187949460759, stance_ankle: 1.012020268885394, swing_ankle: 0.9679810187563082, hip_adduction: 0.9719942558819004}
    pd_gains:
      upper_body: {kp: 36.87824134059676, kd: 1.1075314981344728}
      inter_leg: {kp: 28.04989518172172, kd: 0.21841797429685522}
      stance_knee: {kp: 39.66492444883963, kd: 1.2754484700903213}
      swing_knee: {kp: 2.692280427847709, kd: 0.06852891277699028}
      stance_ankle: {kp: 34.45018503341781, kd: 0.3624820179620064}
      swing_ankle: {kp: 6.814268124210346, kd: 0.4299795322560333}
      hip_adduction: {kp: 15.499274634420688, kd: 1.0384748894362201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05646809336568612, phi_a_st: -0.2363657180439543, dphi_b: -0.04239455279248247, dphi_k_st: 0.0580211569756681, dphi_k_sw: -0.04077254021235024, dphi_a_st: -0.014086856953131376, bias: -0.47608637840453333}
      inter_leg: {phi_t_st: -0.015749299362134702, phi_il: -0.011477037498200162, phi_k_st: 0.07325546861556897, phi_k_sw: -0.21211471448250885, phi_a_st: 0.04943962005553468, dphi_il: -0.20348997037185088, bias: 0.5375820460802821}
      stance_knee: {phi_k_st: -0.018721014056704326, dphi_k_st: 0.07636101725825484, bias: 0.09808771834088172}
      swing_knee: {phi_k_sw: 0.03809707892808166, dphi_k_sw: 0.06750307153863169, bias: -0.1300502042962562}
      stance_ankle: {phi_b: -0.0455476228202552, phi_k_st: -0.002261679383435075, phi_a_st: 0.1265535999586307, phi_a_sw: 0.14860485938696397, dphi_t_st: -0.08520692892106234, dphi_il: -0.004366977223044319, dphi_k_st: -0.003650527967846689, dphi_a_st: -0.018992990347434766, dphi_a_sw: -0.0013168420892102827, bias: -0.5673871600985735}
      swing_ankle: {phi_a_sw: 0.07352350127728051, dphi_a_sw: -0.08737904351355294, bias: 0.07766124688453956}
      hip_adduction: {phi_a_st: 0.16436045122892348, dphi_a_st: 0.014103058803234498, phi_roll: -0.002049376076629188, phi_yaw: -0.09920212159203415, phi_add: 0.09317391755623104, dphi_roll: 0.13771051543538382, dphi_yaw: 0.10473062523977539, dphi_add: -0.14005757818274808, bias: 0.2055253718418733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400163866121968, inter_leg: 0.9633615956644503, stance_knee: 1.0787242075487895, swing_knee: 0.8142069824997148, stance_ankle: 1.0209137610651762, swing_ankle: 1.0075160222247508, hip_adduction: 0.9912402749677758}
    pd_gains:
      upper_body: {kp: 36.88675978429278, kd: 1.1059131819697676}
      inter_leg: {kp: 28.055234242105374, kd: 0.22612993249690763}
      stance_knee: {kp: 39.66137987920299, kd: 1.2377601537942433}
      swing_knee: {kp: 2.7085808116473657, kd: 0.06251354969479372}
      stance_ankle: {kp: 34.4440652671942, kd: 0.36583556599001515}
      swing_ankle: {kp: 6.810346570151791, kd: 0.43848038666004974}
      hip_adduction: {kp: 15.51776824795071, kd: 1.0637699522985906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04821241549826594, phi_a_st: -0.24340876141130374, dphi_b: -0.03221232423050309, dphi_k_st: 0.05475234550797471, dphi_k_sw: -0.05153621827408842, dphi_a_st: -0.006590518737835953, bias: -0.4844049736257656}
      inter_leg: {phi_t_st: -0.020950185457444273, phi_il: -0.005532966180731247, phi_k_st: 0.05915159189445165, phi_k_sw: -0.2201028105079781, phi_a_st: 0.0303995506924313, dphi_il: -0.20825896754229342, bias: 0.5450204275275474}
      stance_knee: {phi_k_st: -0.03517876213758367, dphi_k_st: 0.10697800232169132, bias: 0.07894552147943323}
      swing_knee: {phi_k_sw: 0.10653858682712285, dphi_k_sw: 0.015242659907468606, bias: -0.11531963743339699}
      stance_ankle: {phi_b: -0.06164492499022746, phi_k_st: 0.0010604810569716664, phi_a_st: 0.09014296698087171, phi_a_sw: 0.15093761815280074, dphi_t_st: -0.07468417322936376, dphi_il: -0.0034909746822020813, dphi_k_st: -0.010737514080033116, dphi_a_st: -0.006679360614998383, dphi_a_sw: -0.0066320499873473585, bias: -0.568520469543613}
      swing_ankle: {phi_a_sw: 0.045468697123132285, dphi_a_sw: -0.11150237716095007, bias: 0.06577143154209852}
      hip_adduction: {phi_a_st: 0.17906273735273145, dphi_a_st: 0.012188069727923438, phi_roll: -0.004500085528296002, phi_yaw: -0.09173947738293464, phi_add: 0.10339771370098677, dphi_roll: 0.131936506294232, dphi_yaw: 0.058178209646905156, dphi_add: -0.06347768734282323, bias: 0.21095259594082533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292358221479388, inter_leg: 0.9679691898636079, stance_knee: 1.0934414410283562, swing_knee: 0.8244855444559225, stance_ankle: 1.0454726741921874, swing_ankle: 0.981343400680265, hip_adduction: 0.9729135420246456}
    pd_gains:
      upper_body: {kp: 36.8825972544796, kd: 1.099474282733359}
      inter_leg: {kp: 28.050379764070357, kd: 0.22289063325493425}
      stance_knee: {kp: 39.63631878454767, kd: 1.247562763917135}
      swing_knee: {kp: 2.7203772814894287, kd: 0.07474653279901532}
      stance_ankle: {kp: 34.478455238632215, kd: 0.3145680762725075}
      swing_ankle: {kp: 6.818785172535373, kd: 0.44253159284238014}
      hip_adduction: {kp: 15.530189427121975, kd: 1.0213137909394983}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07634621955942995, phi_a_st: -0.25950944958696726, dphi_b: -0.016532308743114673, dphi_k_st: 0.03418201920064914, dphi_k_sw: -0.04195123028427874, dphi_a_st: 0.0060700390883555045, bias: -0.46767264147847293}
      inter_leg: {phi_t_st: -0.037396449165820855, phi_il: -0.012959006003014844, phi_k_st: 0.050537715631163334, phi_k_sw: -0.21925197048719838, phi_a_st: 0.0381083367146076, dphi_il: -0.22100214016396239, bias: 0.5309988063121517}
      stance_knee: {phi_k_st: 0.00536823458263736, dphi_k_st: 0.06778181744005649, bias: 0.08228786221301954}
      swing_knee: {phi_k_sw: 0.05494272497530252, dphi_k_sw: 0.0146873194301631, bias: -0.11506980146099396}
      stance_ankle: {phi_b: -0.04092713405046178, phi_k_st: 0.007674954864266047, phi_a_st: 0.07183055335902973, phi_a_sw: 0.10406156763141035, dphi_t_st: -0.06727854566745989, dphi_il: -0.0357479345047978, dphi_k_st: -0.015148543262506815, dphi_a_st: 0.0096594415965995, dphi_a_sw: -0.0014434142832300786, bias: -0.5509984304841254}
      swing_ankle: {phi_a_sw: 0.03182516360468915, dphi_a_sw: -0.09533984194201559, bias: 0.08495523811941397}
      hip_adduction: {phi_a_st: 0.15029538408193657, dphi_a_st: 0.05256730108752977, phi_roll: -0.013558730507318092, phi_yaw: -0.11246988441737356, phi_add: 0.0831914979044915, dphi_roll: 0.14841140856460858, dphi_yaw: 0.09908327899524119, dphi_add: -0.06513435193030519, bias: 0.2192937605130138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288030768432107, inter_leg: 0.9828707926007136, stance_knee: 1.0952020396558289, swing_knee: 0.8289486059326258, stance_ankle: 1.0235538731295548, swing_ankle: 0.9672104281577939, hip_adduction: 0.9751799961420677}
    pd_gains:
      upper_body: {kp: 36.87061449615876, kd: 1.1082631297389074}
      inter_leg: {kp: 28.020445054793957, kd: 0.22237383511805464}
      stance_knee: {kp: 39.66148814596277, kd: 1.2533159433465235}
      swing_knee: {kp: 2.689310865906936, kd: 0.0803582140905608}
      stance_ankle: {kp: 34.452507733102415, kd: 0.3751907676268123}
      swing_ankle: {kp: 6.8193729426871625, kd: 0.4504027006741941}
      hip_adduction: {kp: 15.498359084361216, kd: 1.0346436314614436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05727969376458073, phi_a_st: -0.23637066354513092, dphi_b: -0.04142630196327511, dphi_k_st: 0.06249050922717819, dphi_k_sw: -0.042731429221789616, dphi_a_st: -0.01067709789532769, bias: -0.4752232534439464}
      inter_leg: {phi_t_st: -0.024080543275040396, phi_il: -0.009115890329845337, phi_k_st: 0.0795442444783814, phi_k_sw: -0.20290888199398305, phi_a_st: 0.05707809193256877, dphi_il: -0.1981034855937161, bias: 0.5339827256580405}
      stance_knee: {phi_k_st: -0.024897498508156042, dphi_k_st: 0.06688262225419514, bias: 0.0761407819454321}
      swing_knee: {phi_k_sw: 0.05169742358619938, dphi_k_sw: 0.06625228358021817, bias: -0.126395298746629}
      stance_ankle: {phi_b: -0.04216594701795651, phi_k_st: 0.0018920882086225226, phi_a_st: 0.06591429955643907, phi_a_sw: 0.09682121828045302, dphi_t_st: -0.08188387677758142, dphi_il: -0.026591719257715418, dphi_k_st: 0.012869139618447451, dphi_a_st: -0.022417070069019544, dphi_a_sw: 0.005178031589646746, bias: -0.5659166735291636}
      swing_ankle: {phi_a_sw: 0.07366189574325857, dphi_a_sw: -0.10053857845302006, bias: 0.07974639567254647}
      hip_adduction: {phi_a_st: 0.15521318137060292, dphi_a_st: 0.018890493711452544, phi_roll: 0.01429488538636383, phi_yaw: -0.09725468865511203, phi_add: 0.09482692189749038, dphi_roll: 0.17414781409310334, dphi_yaw: 0.1132535266361631, dphi_add: -0.12870880307258312, bias: 0.2088427159561791}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9365375848427285, inter_leg: 0.9814637359136906, stance_knee: 1.0587177471185634, swing_knee: 0.8346641161125422, stance_ankle: 0.9960035235449368, swing_ankle: 0.9681075044025912, hip_adduction: 0.9479641430040352}
    pd_gains:
      upper_body: {kp: 36.87491508359497, kd: 1.1087878812419354}
      inter_leg: {kp: 28.039809320873356, kd: 0.22727953590996036}
      stance_knee: {kp: 39.67203244185348, kd: 1.2243627634077483}
      swing_knee: {kp: 2.6896689161850396, kd: 0.07694437973817013}
      stance_ankle: {kp: 34.47166069520962, kd: 0.3427461811237277}
      swing_ankle: {kp: 6.813377847942092, kd: 0.45333515564815935}
      hip_adduction: {kp: 15.528671007883732, kd: 1.0711220896064446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056976221593170055, phi_a_st: -0.23942234947167726, dphi_b: -0.01231253189836087, dphi_k_st: 0.0315562171956613, dphi_k_sw: -0.050757146920694704, dphi_a_st: 0.0038039017299692337, bias: -0.4722697082408397}
      inter_leg: {phi_t_st: -0.0218486642405039, phi_il: -0.008293243720010305, phi_k_st: 0.0821862043884636, phi_k_sw: -0.21559144316190365, phi_a_st: 0.052869991071594874, dphi_il: -0.20008859695503867, bias: 0.5276763590390553}
      stance_knee: {phi_k_st: -0.03412597179552564, dphi_k_st: 0.05703242596465344, bias: 0.08563571582794367}
      swing_knee: {phi_k_sw: 0.048401318712127266, dphi_k_sw: 0.009107209193559524, bias: -0.11107116245671575}
      stance_ankle: {phi_b: -0.04882548146345115, phi_k_st: 0.02078255149713663, phi_a_st: 0.03645178206454301, phi_a_sw: 0.1122891799548049, dphi_t_st: -0.08656793067958318, dphi_il: -0.02419435126483343, dphi_k_st: 0.008106896359576156, dphi_a_st: -0.023273422296841338, dphi_a_sw: 0.0008258122553972515, bias: -0.5711546997005718}
      swing_ankle: {phi_a_sw: 0.05659819028551617, dphi_a_sw: -0.07423830504544879, bias: 0.07569703961647255}
      hip_adduction: {phi_a_st: 0.15221704152052906, dphi_a_st: 0.024762251954312777, phi_roll: -0.023230167194957248, phi_yaw: -0.11188946875000086, phi_add: 0.06401393429962274, dphi_roll: 0.13767149451213292, dphi_yaw: 0.12262929301397907, dphi_add: -0.12350650841470298, bias: 0.20381540439364865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9271456740539011, inter_leg: 0.9565943126206816, stance_knee: 1.0138103780407737, swing_knee: 0.8161728374588555, stance_ankle: 1.0172435893966103, swing_ankle: 0.9704199500685413, hip_adduction: 0.9618293251884418}
    pd_gains:
      upper_body: {kp: 36.87421259849368, kd: 1.1410265091438871}
      inter_leg: {kp: 28.04098194982187, kd: 0.223399426635927}
      stance_knee: {kp: 39.64018851577805, kd: 1.2222304246999667}
      swing_knee: {kp: 2.6938110567509272, kd: 0.08310804428304565}
      stance_ankle: {kp: 34.44311881397443, kd: 0.3418287770594464}
      swing_ankle: {kp: 6.825093492233289, kd: 0.42364829975034307}
      hip_adduction: {kp: 15.523274553697348, kd: 1.029311455212441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038571347267340544, phi_a_st: -0.21216658194828447, dphi_b: -0.04452304583165183, dphi_k_st: 0.06261567046278893, dphi_k_sw: -0.01789762495786481, dphi_a_st: 0.038327815688064114, bias: -0.4920288939078634}
      inter_leg: {phi_t_st: -0.009975298462051477, phi_il: -0.002132631026158668, phi_k_st: 0.07366113104973097, phi_k_sw: -0.19001844029433762, phi_a_st: 0.025126309550611778, dphi_il: -0.18385423277550225, bias: 0.5078605825972704}
      stance_knee: {phi_k_st: -0.02563248856366645, dphi_k_st: 0.14213987759522315, bias: 0.08718029264475759}
      swing_knee: {phi_k_sw: 0.09126853583808507, dphi_k_sw: 0.038365213515196575, bias: -0.1401159991832358}
      stance_ankle: {phi_b: -0.056517293355524315, phi_k_st: 0.022302660693686888, phi_a_st: 0.06027620370035474, phi_a_sw: 0.08480852303921482, dphi_t_st: -0.055632645443177024, dphi_il: -0.01650484844935227, dphi_k_st: -0.01448453908411188, dphi_a_st: -0.013185041717506184, dphi_a_sw: -0.012755225747027688, bias: -0.5656978923287868}
      swing_ankle: {phi_a_sw: 0.05297107298813745, dphi_a_sw: -0.07720110806574351, bias: 0.07278616227439771}
      hip_adduction: {phi_a_st: 0.16844902243445867, dphi_a_st: 0.029028098549337474, phi_roll: -0.00897611783273953, phi_yaw: -0.08964725248731399, phi_add: 0.05355799412604807, dphi_roll: 0.14987194126730521, dphi_yaw: 0.06211515459391709, dphi_add: -0.12758856004728267, bias: 0.21786703131273114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9384519264065251, inter_leg: 0.9919621521193552, stance_knee: 1.0491307155014182, swing_knee: 0.7944051399923631, stance_ankle: 1.0376499501394743, swing_ankle: 1.018340512211469, hip_adduction: 0.9829052327695016}
    pd_gains:
      upper_body: {kp: 36.88752818909459, kd: 1.1116739803930147}
      inter_leg: {kp: 28.042588008759846, kd: 0.20807825506429864}
      stance_knee: {kp: 39.67684267110247, kd: 1.2769865422199949}
      swing_knee: {kp: 2.722319599420967, kd: 0.0626674329174899}
      stance_ankle: {kp: 34.43882702546811, kd: 0.3503846410990103}
      swing_ankle: {kp: 6.811891665961588, kd: 0.47025446772134266}
      hip_adduction: {kp: 15.494376992458132, kd: 1.0489156113069547}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06531116334032025, phi_a_st: -0.23537664861270222, dphi_b: -0.04971648788554682, dphi_k_st: 0.0679808042106908, dphi_k_sw: -0.05874931975776907, dphi_a_st: -0.0062514433675874125, bias: -0.471775853928384}
      inter_leg: {phi_t_st: -0.05457953912672517, phi_il: -0.027578424593139958, phi_k_st: 0.07112215798878378, phi_k_sw: -0.21755945723220613, phi_a_st: 0.03153352843066235, dphi_il: -0.2123830229920651, bias: 0.5512312290771778}
      stance_knee: {phi_k_st: -0.020356941628289466, dphi_k_st: 0.08507574722541322, bias: 0.07086699439905503}
      swing_knee: {phi_k_sw: 0.03708859594624191, dphi_k_sw: 0.04132014725656617, bias: -0.14144715225020146}
      stance_ankle: {phi_b: -0.0622784227108238, phi_k_st: 0.007523810526783485, phi_a_st: 0.11667200106236313, phi_a_sw: 0.12473742877071005, dphi_t_st: -0.07285972371518282, dphi_il: -0.012253484389012222, dphi_k_st: -0.005200819534735752, dphi_a_st: 0.00016055062242651807, dphi_a_sw: -2.7691402529778433e-05, bias: -0.5620929560684798}
      swing_ankle: {phi_a_sw: 0.06448348307990262, dphi_a_sw: -0.10588001241303394, bias: 0.09763261674127012}
      hip_adduction: {phi_a_st: 0.18216482598021874, dphi_a_st: 0.021250452419372526, phi_roll: -0.0002324260261066689, phi_yaw: -0.11394525646541678, phi_add: 0.10652956328248536, dphi_roll: 0.13274629458614112, dphi_yaw: 0.05991140888080411, dphi_add: -0.13528178224960155, bias: 0.21700831799344916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9083638745015427, inter_leg: 0.9868255942498847, stance_knee: 1.0570396496102328, swing_knee: 0.7993929677159238, stance_ankle: 1.038804008716349, swing_ankle: 1.019194653342628, hip_adduction: 1.0147845165649225}
    pd_gains:
      upper_body: {kp: 36.88931941969341, kd: 1.096800931398152}
      inter_leg: {kp: 28.02017279961669, kd: 0.2226815785628552}
      stance_knee: {kp: 39.64764281605283, kd: 1.2368897770782228}
      swing_knee: {kp: 2.7144949745945075, kd: 0.07039713060789672}
      stance_ankle: {kp: 34.42386644688995, kd: 0.3646082694313503}
      swing_ankle: {kp: 6.849251108853184, kd: 0.4598559009501127}
      hip_adduction: {kp: 15.515338932895363, kd: 1.04364133225434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05443630641018354, phi_a_st: -0.22958953784388725, dphi_b: -0.021686923904182358, dphi_k_st: 0.06501849770043232, dphi_k_sw: -0.04822843473164159, dphi_a_st: 0.0015102456071666005, bias: -0.4893418360856379}
      inter_leg: {phi_t_st: -0.02161711343392613, phi_il: -0.012751953211301998, phi_k_st: 0.0404123956160949, phi_k_sw: -0.20316934131931236, phi_a_st: 0.03584320989382837, dphi_il: -0.22019119540406498, bias: 0.5563465008578334}
      stance_knee: {phi_k_st: -0.0154214590800687, dphi_k_st: 0.08119806775936098, bias: 0.11120845081696766}
      swing_knee: {phi_k_sw: 0.03472938406229986, dphi_k_sw: 0.0448978244220188, bias: -0.12957904106518814}
      stance_ankle: {phi_b: -0.052857035308852954, phi_k_st: -0.002190749986399491, phi_a_st: 0.05995834288012704, phi_a_sw: 0.14235414289029685, dphi_t_st: -0.07512422775695492, dphi_il: -0.021151303388340974, dphi_k_st: 0.01552424956186151, dphi_a_st: -0.02014029224635576, dphi_a_sw: 0.0030990579962192778, bias: -0.5877962552807032}
      swing_ankle: {phi_a_sw: 0.04684355194623384, dphi_a_sw: -0.1253119192519448, bias: 0.08028886990689837}
      hip_adduction: {phi_a_st: 0.16749380994684046, dphi_a_st: 0.024745578187638697, phi_roll: 0.007811970867953793, phi_yaw: -0.12200241182595736, phi_add: 0.10476028491870572, dphi_roll: 0.12336217076434036, dphi_yaw: 0.04585396180707685, dphi_add: -0.13119186324873128, bias: 0.2186532854639822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307022606784269, inter_leg: 0.9403051407698906, stance_knee: 1.013580628969478, swing_knee: 0.8283411048039953, stance_ankle: 1.0690983564432652, swing_ankle: 0.986152360145027, hip_adduction: 0.9946486129174243}
    pd_gains:
      upper_body: {kp: 36.89939755027155, kd: 1.0972427871696653}
      inter_leg: {kp: 28.072625161171693, kd: 0.21863589058758504}
      stance_knee: {kp: 39.69471682489018, kd: 1.2539102018527375}
      swing_knee: {kp: 2.6843090825182316, kd: 0.07064294806427804}
      stance_ankle: {kp: 34.48272808388449, kd: 0.3406967074695222}
      swing_ankle: {kp: 6.813644148215923, kd: 0.4362869637367943}
      hip_adduction: {kp: 15.530529636357779, kd: 1.0269953499898865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05039056035110719, phi_a_st: -0.2560138180570103, dphi_b: -0.010695819016416891, dphi_k_st: 0.10141809597077019, dphi_k_sw: -0.04420354714779079, dphi_a_st: -0.0038808916626837703, bias: -0.48001787590048695}
      inter_leg: {phi_t_st: -0.02243691922117593, phi_il: -0.02777065124997346, phi_k_st: 0.07572104819281211, phi_k_sw: -0.19400065951085818, phi_a_st: 0.04140284942173428, dphi_il: -0.20674182587605086, bias: 0.5248531423064138}
      stance_knee: {phi_k_st: -0.011083707082596532, dphi_k_st: 0.10835795739709374, bias: 0.0837778236030438}
      swing_knee: {phi_k_sw: 0.05077773989234873, dphi_k_sw: 0.010177308157668144, bias: -0.12142145075101153}
      stance_ankle: {phi_b: -0.04818700071409393, phi_k_st: -0.012142105793114597, phi_a_st: 0.04317318505578731, phi_a_sw: 0.152411836494983, dphi_t_st: -0.07148183509892385, dphi_il: 0.00460292136244498, dphi_k_st: 0.025683672389783238, dphi_a_st: -0.014906124838030419, dphi_a_sw: 0.003902365680692168, bias: -0.5611831959135013}
      swing_ankle: {phi_a_sw: 0.0478256013527782, dphi_a_sw: -0.08886158208416996, bias: 0.08314117721744382}
      hip_adduction: {phi_a_st: 0.1955549476800978, dphi_a_st: 0.047866989600599666, phi_roll: 0.0025742415196570562, phi_yaw: -0.11194644858838586, phi_add: 0.06925835187120763, dphi_roll: 0.16756057150746181, dphi_yaw: 0.040891860728459815, dphi_add: -0.07905420733894977, bias: 0.2138497869379369}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9006638005328589, inter_leg: 0.9539217920689876, stance_knee: 1.0082484607862936, swing_knee: 0.8130635603414198, stance_ankle: 1.018466289112851, swing_ankle: 1.008299100328694, hip_adduction: 0.9607594407770391}
    pd_gains:
      upper_body: {kp: 36.86986006757953, kd: 1.1081791157371228}
      inter_leg: {kp: 28.051680615280016, kd: 0.22075678841693913}
      stance_knee: {kp: 39.63365489096421, kd: 1.2555548735609696}
      swing_knee: {kp: 2.7292717651825433, kd: 0.06761533010303747}
      stance_ankle: {kp: 34.44277037586672, kd: 0.37242640459820653}
      swing_ankle: {kp: 6.83971564832592, kd: 0.4386068369105103}
      hip_adduction: {kp: 15.515397171464727, kd: 1.0383436471590106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05932823931497777, phi_a_st: -0.2605362772202169, dphi_b: -0.01411031939994609, dphi_k_st: 0.0643857384318792, dphi_k_sw: -0.03967827211901405, dphi_a_st: -0.01631375258042666, bias: -0.4731232734473086}
      inter_leg: {phi_t_st: -0.04870089968607786, phi_il: -0.026829700144943257, phi_k_st: 0.05573576150149615, phi_k_sw: -0.19667807352769853, phi_a_st: 0.03350447428384186, dphi_il: -0.2064960320733722, bias: 0.529794047676958}
      stance_knee: {phi_k_st: -0.019046252213694253, dphi_k_st: 0.13814137886954778, bias: 0.08969202636702396}
      swing_knee: {phi_k_sw: 0.05710974746623692, dphi_k_sw: 0.0547634645544093, bias: -0.0984123355663203}
      stance_ankle: {phi_b: -0.04231734434376594, phi_k_st: -0.008572648018471032, phi_a_st: 0.05587198132264892, phi_a_sw: 0.13208906769208908, dphi_t_st: -0.06306172141630334, dphi_il: -0.003332815439382023, dphi_k_st: -0.0010662547342184655, dphi_a_st: -0.05152800341846757, dphi_a_sw: 0.003786475415699942, bias: -0.539641794704594}
      swing_ankle: {phi_a_sw: 0.05148350419467747, dphi_a_sw: -0.03580208476326128, bias: 0.07860560894341377}
      hip_adduction: {phi_a_st: 0.175590282144794, dphi_a_st: 0.04044741510402118, phi_roll: 0.009529237743713071, phi_yaw: -0.1100795676109891, phi_add: 0.10141696261546607, dphi_roll: 0.17621164285544183, dphi_yaw: 0.09513761465920596, dphi_add: -0.1590225718037333, bias: 0.20763384043185718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.898999306555696, inter_leg: 0.9508233102875127, stance_knee: 1.0082517086354414, swing_knee: 0.8128197802642356, stance_ankle: 1.016998479473328, swing_ankle: 1.0063854166715929, hip_adduction: 0.9608335387084068}
    pd_gains:
      upper_body: {kp: 36.87108968720323, kd: 1.1137311416334075}
      inter_leg: {kp: 28.04850542879517, kd: 0.22422904348904016}
      stance_knee: {kp: 39.63752778008718, kd: 1.2583423292542832}
      swing_knee: {kp: 2.7272604066669377, kd: 0.06498734197766785}
      stance_ankle: {kp: 34.45473197111582, kd: 0.3674324999282033}
      swing_ankle: {kp: 6.841452588628397, kd: 0.444886843842272}
      hip_adduction: {kp: 15.512993792798724, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05866644619843192, phi_a_st: -0.2582387630549724, dphi_b: -0.016030494153520328, dphi_k_st: 0.06461335411655289, dphi_k_sw: -0.03880208578282888, dphi_a_st: -0.011645418646638598, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.05522458544513212, phi_il: -0.035754821513334534, phi_k_st: 0.0597225139586246, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03352450724427069, dphi_il: -0.20846107759250246, bias: 0.5305968800832406}
      stance_knee: {phi_k_st: -0.018732211828142577, dphi_k_st: 0.13639835145188361, bias: 0.08805210440641138}
      swing_knee: {phi_k_sw: 0.05263959046904645, dphi_k_sw: 0.05891400618950477, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.040625156164918956, phi_k_st: -0.016121205260415272, phi_a_st: 0.05323083219577954, phi_a_sw: 0.13596270425138846, dphi_t_st: -0.06918264348726474, dphi_il: -0.013512191961218068, dphi_k_st: -0.0006041903092963521, dphi_a_st: -0.059560297614499956, dphi_a_sw: 0.0003232055912323105, bias: -0.5422812804126753}
      swing_ankle: {phi_a_sw: 0.045907113785106854, dphi_a_sw: -0.03449326098257387, bias: 0.07389304314277799}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.03746784348639963, phi_roll: 0.009552967431253107, phi_yaw: -0.10717953889081472, phi_add: 0.09956008383981962, dphi_roll: 0.17524906556133582, dphi_yaw: 0.0959117308971457, dphi_add: -0.16303884212293532, bias: 0.20326663990677685}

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
    learning_rates: {upper_body: 0.9000258843783797, inter_leg: 0.9738501006994028, stance_knee: 1.037401477534579, swing_knee: 0.8213260973432389, stance_ankle: 1.0175839037008376, swing_ankle: 0.9683054448503549, hip_adduction: 1.0004079802192685}
    pd_gains:
      upper_body: {kp: 36.8478035719678, kd: 1.0942474865838612}
      inter_leg: {kp: 28.05395555738777, kd: 0.21179455430991645}
      stance_knee: {kp: 39.63015424406473, kd: 1.2403350628883227}
      swing_knee: {kp: 2.712863108800746, kd: 0.054751066738343575}
      stance_ankle: {kp: 34.47179501101211, kd: 0.340121653222172}
      swing_ankle: {kp: 6.815071893252939, kd: 0.42486824331868656}
      hip_adduction: {kp: 15.555570656279814, kd: 1.0362127981720495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055615606603513376, phi_a_st: -0.27135820380468445, dphi_b: -0.02480855542912557, dphi_k_st: 0.03887805693893675, dphi_k_sw: -0.043339540363900704, dphi_a_st: -0.036140288042456344, bias: -0.4634787827816569}
      inter_leg: {phi_t_st: -0.027983447894388162, phi_il: -0.018603146006692065, phi_k_st: 0.04434682694386381, phi_k_sw: -0.2029754180049809, phi_a_st: 0.0517123652310277, dphi_il: -0.2235919528523093, bias: 0.5313194736875496}
      stance_knee: {phi_k_st: -0.01873278017946981, dphi_k_st: 0.09789888455851008, bias: 0.07899376109371051}
      swing_knee: {phi_k_sw: 0.06537350137419233, dphi_k_sw: 0.03223499769011588, bias: -0.1079972237115731}
      stance_ankle: {phi_b: -0.07732889275424437, phi_k_st: 0.006250225070064794, phi_a_st: 0.0502843925374096, phi_a_sw: 0.17151786159577817, dphi_t_st: -0.09649376570369286, dphi_il: -0.004299307871171038, dphi_k_st: 0.005661766529157014, dphi_a_st: -0.01601006910062171, dphi_a_sw: -0.0056397180585222376, bias: -0.5646816187157334}
      swing_ankle: {phi_a_sw: 0.02587660032589372, dphi_a_sw: -0.06334246725835686, bias: 0.10273850645511078}
      hip_adduction: {phi_a_st: 0.1857328122453167, dphi_a_st: 0.022989541253935875, phi_roll: 0.003424134500087762, phi_yaw: -0.0939368498007675, phi_add: 0.06609971256223379, dphi_roll: 0.15042712895245636, dphi_yaw: 0.08283811684834017, dphi_add: -0.1275562569627914, bias: 0.19808184196310605}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385771268335672, inter_leg: 0.9705547259691998, stance_knee: 1.030775900514462, swing_knee: 0.8294142471979029, stance_ankle: 1.0651183722330555, swing_ankle: 1.0057618515843605, hip_adduction: 0.9904349280557263}
    pd_gains:
      upper_body: {kp: 36.868762856601116, kd: 1.0873603918586998}
      inter_leg: {kp: 28.062912272273564, kd: 0.20863655716369597}
      stance_knee: {kp: 39.69794904446984, kd: 1.2180529325602603}
      swing_knee: {kp: 2.7135208267069535, kd: 0.07823115623645233}
      stance_ankle: {kp: 34.43990040304706, kd: 0.34092607560497945}
      swing_ankle: {kp: 6.819891066524517, kd: 0.4288774871899276}
      hip_adduction: {kp: 15.521399933091516, kd: 1.0212056762132808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07275870558349591, phi_a_st: -0.2303635819906449, dphi_b: -0.053836942703000365, dphi_k_st: 0.04214512027906799, dphi_k_sw: -0.042360973322526946, dphi_a_st: 0.009364409709362224, bias: -0.46631805316391267}
      inter_leg: {phi_t_st: -0.03381423349810396, phi_il: -0.026689020486585054, phi_k_st: 0.08226409012683761, phi_k_sw: -0.2051426734395147, phi_a_st: 0.03618188144872522, dphi_il: -0.2134672374991399, bias: 0.5364096774254333}
      stance_knee: {phi_k_st: -0.04228038938508609, dphi_k_st: 0.10253893621527647, bias: 0.10046508533845941}
      swing_knee: {phi_k_sw: 0.04441177726134462, dphi_k_sw: 0.04332195531924107, bias: -0.11400931047431297}
      stance_ankle: {phi_b: -0.0643046931436825, phi_k_st: -0.0035029785153517703, phi_a_st: 0.04449740175413822, phi_a_sw: 0.14954576355127336, dphi_t_st: -0.059795159323947446, dphi_il: -0.0012141912480267557, dphi_k_st: -0.016047499709831624, dphi_a_st: -0.024463147154593714, dphi_a_sw: -0.005374931698170882, bias: -0.5750837158074109}
      swing_ankle: {phi_a_sw: 0.036097515723912614, dphi_a_sw: -0.08319088922991054, bias: 0.08789709595083108}
      hip_adduction: {phi_a_st: 0.19460870489278068, dphi_a_st: 0.04667296184571569, phi_roll: -0.005126730277774334, phi_yaw: -0.11891168909830087, phi_add: 0.09999188023454626, dphi_roll: 0.1191896921431902, dphi_yaw: 0.09529456900145152, dphi_add: -0.06468118592548557, bias: 0.22091219567438233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342141734285752, inter_leg: 0.9812445334429439, stance_knee: 1.0032397280554433, swing_knee: 0.8092945436138574, stance_ankle: 1.0187504340824087, swing_ankle: 1.005996329814131, hip_adduction: 0.97087627047156}
    pd_gains:
      upper_body: {kp: 36.87473524297541, kd: 1.1060473282595356}
      inter_leg: {kp: 28.066899395675392, kd: 0.2309062399947473}
      stance_knee: {kp: 39.652256629212395, kd: 1.2723582488839158}
      swing_knee: {kp: 2.731078882482552, kd: 0.07596601177610934}
      stance_ankle: {kp: 34.44226186643749, kd: 0.3334778566595378}
      swing_ankle: {kp: 6.823895264270491, kd: 0.4351707223257546}
      hip_adduction: {kp: 15.531087441702532, kd: 1.028562422935026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05523724427939832, phi_a_st: -0.269378274819868, dphi_b: -0.014258897673125687, dphi_k_st: 0.061749256297926956, dphi_k_sw: -0.04046357920966347, dphi_a_st: 0.0030342367371771458, bias: -0.4759630931645304}
      inter_leg: {phi_t_st: -0.01623298710818897, phi_il: -0.028478825000870955, phi_k_st: 0.056701304055383435, phi_k_sw: -0.1989422379337218, phi_a_st: 0.01968419618879671, dphi_il: -0.19983197498337937, bias: 0.5507954853258183}
      stance_knee: {phi_k_st: -0.012273229996695762, dphi_k_st: 0.1276189198224455, bias: 0.11383659721496456}
      swing_knee: {phi_k_sw: 0.056143994994158244, dphi_k_sw: 0.050908145072498565, bias: -0.12083683529459638}
      stance_ankle: {phi_b: -0.04215304731941708, phi_k_st: -0.002454640322634382, phi_a_st: 0.07576713537681574, phi_a_sw: 0.10196430406938767, dphi_t_st: -0.0867496529428166, dphi_il: -0.005644866673905834, dphi_k_st: -0.006578551468443698, dphi_a_st: -0.06459482377124968, dphi_a_sw: -0.004590100790710925, bias: -0.5737973491604964}
      swing_ankle: {phi_a_sw: 0.05932704650393077, dphi_a_sw: -0.041400343202363375, bias: 0.1043490165017788}
      hip_adduction: {phi_a_st: 0.19879803932525594, dphi_a_st: 0.04531654768273758, phi_roll: 0.011177981325934904, phi_yaw: -0.09868767788163609, phi_add: 0.10137878389816077, dphi_roll: 0.13331058313304645, dphi_yaw: 0.09965078500136151, dphi_add: -0.12140311463404456, bias: 0.22708452117844252}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9623067304459753, inter_leg: 0.9203990725184817, stance_knee: 1.0130529569253177, swing_knee: 0.779603115551515, stance_ankle: 1.035329099461912, swing_ankle: 0.9967720553176456, hip_adduction: 0.9645928140633603}
    pd_gains:
      upper_body: {kp: 36.88041501246842, kd: 1.1000133408772454}
      inter_leg: {kp: 28.071290285266887, kd: 0.21126350364305982}
      stance_knee: {kp: 39.64480164754062, kd: 1.2723365749042466}
      swing_knee: {kp: 2.7124086419450957, kd: 0.08568379021645915}
      stance_ankle: {kp: 34.44072980913986, kd: 0.37267432758957525}
      swing_ankle: {kp: 6.796964540780094, kd: 0.44782294492056646}
      hip_adduction: {kp: 15.54352510052632, kd: 1.0351474040848434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055058903113490355, phi_a_st: -0.2620729100390548, dphi_b: -0.02477010320541957, dphi_k_st: 0.05703881973653549, dphi_k_sw: -0.04090230902599887, dphi_a_st: -0.005741663570687948, bias: -0.48122992445973967}
      inter_leg: {phi_t_st: -0.046829530194056494, phi_il: -0.030782393498831655, phi_k_st: 0.05039906610854155, phi_k_sw: -0.19974225617876168, phi_a_st: 0.04639959916307406, dphi_il: -0.18830158941281727, bias: 0.5284722963759182}
      stance_knee: {phi_k_st: -0.023463231734129012, dphi_k_st: 0.13953643556245696, bias: 0.09182267652780902}
      swing_knee: {phi_k_sw: 0.029330032197166477, dphi_k_sw: 0.05561775905091079, bias: -0.09857883857203951}
      stance_ankle: {phi_b: -0.05964429537478873, phi_k_st: -0.012096773872154439, phi_a_st: 0.0841977892212479, phi_a_sw: 0.1277787863183024, dphi_t_st: -0.05506867947488289, dphi_il: -0.02492448301933731, dphi_k_st: 0.008060456475550745, dphi_a_st: -0.0018704235071885732, dphi_a_sw: -0.00067596809904068, bias: -0.5291096084039614}
      swing_ankle: {phi_a_sw: 0.0621770340802783, dphi_a_sw: -0.1013510652927132, bias: 0.08649364243843705}
      hip_adduction: {phi_a_st: 0.17806224829475895, dphi_a_st: 0.030426566888024836, phi_roll: 0.01684550823180091, phi_yaw: -0.0997958463365411, phi_add: 0.0768133160238221, dphi_roll: 0.10647101918437309, dphi_yaw: 0.06171477977656787, dphi_add: -0.1491655449837606, bias: 0.20962244352565515}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9643898974991302, inter_leg: 0.9906199658737941, stance_knee: 1.013563114055234, swing_knee: 0.7871367208456043, stance_ankle: 1.0668078378467178, swing_ankle: 1.0153024670587392, hip_adduction: 0.9698934581423697}
    pd_gains:
      upper_body: {kp: 36.86404296248505, kd: 1.1002636526980678}
      inter_leg: {kp: 28.063119616487246, kd: 0.20700710141259213}
      stance_knee: {kp: 39.69668111297904, kd: 1.2080816492154156}
      swing_knee: {kp: 2.723763085790868, kd: 0.06488459273079661}
      stance_ankle: {kp: 34.430071722762875, kd: 0.3193328818546837}
      swing_ankle: {kp: 6.788717347653133, kd: 0.428201449994683}
      hip_adduction: {kp: 15.529545660055772, kd: 1.0283104685524198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06018630754295313, phi_a_st: -0.250736331489354, dphi_b: -0.020341829861956817, dphi_k_st: 0.033274384758532234, dphi_k_sw: -0.03323537859504963, dphi_a_st: -0.0028133151540672566, bias: -0.46455806733475913}
      inter_leg: {phi_t_st: -0.022666980263431065, phi_il: -0.007738423038686517, phi_k_st: 0.05456617357301729, phi_k_sw: -0.20238059851412524, phi_a_st: 0.029579388403957692, dphi_il: -0.2150435063621706, bias: 0.5183117686093686}
      stance_knee: {phi_k_st: -0.040365761412292984, dphi_k_st: 0.09306129502481036, bias: 0.10434790622397194}
      swing_knee: {phi_k_sw: 0.04535780713753314, dphi_k_sw: 0.04300840254300813, bias: -0.1424489014268125}
      stance_ankle: {phi_b: -0.05953459176892941, phi_k_st: -0.00259529424233688, phi_a_st: 0.0857483882340603, phi_a_sw: 0.13508291366873512, dphi_t_st: -0.07173519308938817, dphi_il: -0.0061322966213861125, dphi_k_st: 0.000940408650775955, dphi_a_st: -0.05106648145902905, dphi_a_sw: -0.00032049379639720755, bias: -0.5533685383200195}
      swing_ankle: {phi_a_sw: 0.04550249847711676, dphi_a_sw: -0.149075716809878, bias: 0.06313740618601237}
      hip_adduction: {phi_a_st: 0.1543450707490059, dphi_a_st: 0.03483877783999531, phi_roll: 0.006655569513978914, phi_yaw: -0.09605147659611275, phi_add: 0.10083062862115992, dphi_roll: 0.10859408296485343, dphi_yaw: 0.06445017620264389, dphi_add: -0.1456468553269357, bias: 0.21102139974723574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9585876140129355, inter_leg: 0.9915094397444634, stance_knee: 1.0501685959305773, swing_knee: 0.8419962616212485, stance_ankle: 1.027222793793024, swing_ankle: 1.0136896882008006, hip_adduction: 0.9661978336071484}
    pd_gains:
      upper_body: {kp: 36.865486509388006, kd: 1.0988951893801917}
      inter_leg: {kp: 28.062372177084615, kd: 0.23943583244709793}
      stance_knee: {kp: 39.68926105719229, kd: 1.2375802061282788}
      swing_knee: {kp: 2.71700805613305, kd: 0.06956565373203046}
      stance_ankle: {kp: 34.47648707112015, kd: 0.36991534715319446}
      swing_ankle: {kp: 6.797580466299912, kd: 0.42608951069277345}
      hip_adduction: {kp: 15.5309544343891, kd: 1.028498452088981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04171636957339909, phi_a_st: -0.21834165946535108, dphi_b: -0.03257765856336122, dphi_k_st: 0.044819199940283515, dphi_k_sw: -0.038670835107569766, dphi_a_st: 0.0037873491014497936, bias: -0.4781893200279649}
      inter_leg: {phi_t_st: -0.0269335115115348, phi_il: -0.015400918792270655, phi_k_st: 0.06095241261171953, phi_k_sw: -0.20066328185083168, phi_a_st: 0.034702183466669145, dphi_il: -0.21964111030669162, bias: 0.5521853177353246}
      stance_knee: {phi_k_st: -0.013373570883955261, dphi_k_st: 0.09568421999929781, bias: 0.1039279208334428}
      swing_knee: {phi_k_sw: 0.11155935824709301, dphi_k_sw: 0.04718955119335855, bias: -0.11443406371161786}
      stance_ankle: {phi_b: -0.06121446396375042, phi_k_st: -0.012089383661029095, phi_a_st: 0.07960374781939632, phi_a_sw: 0.12572117213548167, dphi_t_st: -0.07161882873043905, dphi_il: -0.0038005570647477982, dphi_k_st: -0.0039166667545244265, dphi_a_st: -0.004291556258427901, dphi_a_sw: 0.005433263928083043, bias: -0.5809485677597244}
      swing_ankle: {phi_a_sw: 0.04089683093427901, dphi_a_sw: -0.1460787477923759, bias: 0.03607477407877477}
      hip_adduction: {phi_a_st: 0.15476378762289272, dphi_a_st: 0.033170024825487754, phi_roll: 0.002391944400096293, phi_yaw: -0.10363518218492679, phi_add: 0.09750304623343425, dphi_roll: 0.15927068711683673, dphi_yaw: 0.06133010487869129, dphi_add: -0.14773098581092925, bias: 0.22257264971053878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9414766755827464, inter_leg: 0.9721720333704207, stance_knee: 1.0537944933590806, swing_knee: 0.826637043758423, stance_ankle: 1.0257413809358458, swing_ankle: 1.0153968613742215, hip_adduction: 1.0022378629587645}
    pd_gains:
      upper_body: {kp: 36.85825599744287, kd: 1.1053846994254435}
      inter_leg: {kp: 28.05066014255125, kd: 0.22348623036977922}
      stance_knee: {kp: 39.64467304268286, kd: 1.2339622988629475}
      swing_knee: {kp: 2.7261084045676727, kd: 0.05733291450145053}
      stance_ankle: {kp: 34.44678384859543, kd: 0.3583280973528784}
      swing_ankle: {kp: 6.835246598908368, kd: 0.4394482035252086}
      hip_adduction: {kp: 15.553703474268957, kd: 1.0435272041709795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046476937306869116, phi_a_st: -0.24107322252626415, dphi_b: -0.021852335577737032, dphi_k_st: 0.06461488961344503, dphi_k_sw: -0.03664323213477655, dphi_a_st: -0.031299061650718364, bias: -0.46278772206203833}
      inter_leg: {phi_t_st: -0.0201101897821518, phi_il: -0.029650819657045687, phi_k_st: 0.06848270288138826, phi_k_sw: -0.2018580256818799, phi_a_st: 0.04797856366162866, dphi_il: -0.20542350126515682, bias: 0.5315153140672146}
      stance_knee: {phi_k_st: -0.012280252443954573, dphi_k_st: 0.13222663931885015, bias: 0.09126601679252236}
      swing_knee: {phi_k_sw: 0.09815639102769216, dphi_k_sw: 0.030824184880523256, bias: -0.11339371865113394}
      stance_ankle: {phi_b: -0.06923314426599322, phi_k_st: 0.009862650036865251, phi_a_st: 0.05069688457875004, phi_a_sw: 0.16731004368976782, dphi_t_st: -0.06266930815294959, dphi_il: -0.003852352992393047, dphi_k_st: -0.017543404747260745, dphi_a_st: -0.04965927316494598, dphi_a_sw: 0.0010657074525641614, bias: -0.574251037986434}
      swing_ankle: {phi_a_sw: 0.043545062293027986, dphi_a_sw: -0.03453522130927065, bias: 0.07746081416002462}
      hip_adduction: {phi_a_st: 0.1816937768823314, dphi_a_st: 0.029921855492700954, phi_roll: 0.0004434040355433457, phi_yaw: -0.12078397627657596, phi_add: 0.11741032729634623, dphi_roll: 0.1853118028824187, dphi_yaw: 0.1011818151083407, dphi_add: -0.06331980258154318, bias: 0.22107114729394464}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364279589706459, inter_leg: 0.97707905816752, stance_knee: 1.0248535551587934, swing_knee: 0.8331253462971209, stance_ankle: 1.0694079274357569, swing_ankle: 0.9748703698586156, hip_adduction: 0.9873347396526432}
    pd_gains:
      upper_body: {kp: 36.86031090691503, kd: 1.1051067612432326}
      inter_leg: {kp: 28.067479574299007, kd: 0.2062758239623066}
      stance_knee: {kp: 39.701600677152854, kd: 1.242235073882328}
      swing_knee: {kp: 2.7101947418880434, kd: 0.06836616745847188}
      stance_ankle: {kp: 34.448734314630094, kd: 0.343297639838177}
      swing_ankle: {kp: 6.805384170762083, kd: 0.42991673730345337}
      hip_adduction: {kp: 15.53338939631238, kd: 1.07689055442712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059738887052980784, phi_a_st: -0.23126398980413687, dphi_b: -0.018299050221399143, dphi_k_st: 0.049672174630997365, dphi_k_sw: -0.048708939887762384, dphi_a_st: -0.009283610145715633, bias: -0.4726358456753684}
      inter_leg: {phi_t_st: -0.031828024003744036, phi_il: 0.005329054920316153, phi_k_st: 0.06683210851858663, phi_k_sw: -0.19414217647202814, phi_a_st: 0.029965975033055526, dphi_il: -0.23181354232468931, bias: 0.5237775701483709}
      stance_knee: {phi_k_st: -0.01502323611199399, dphi_k_st: 0.08757067755515889, bias: 0.10369988406041884}
      swing_knee: {phi_k_sw: 0.10242247212919808, dphi_k_sw: 0.039246865944074644, bias: -0.12506435906651744}
      stance_ankle: {phi_b: -0.05898724214768675, phi_k_st: -0.02037813134100626, phi_a_st: 0.08484321642349867, phi_a_sw: 0.1257425968135942, dphi_t_st: -0.04807590477867997, dphi_il: -0.002124120460863149, dphi_k_st: 0.01395154704529617, dphi_a_st: -0.022819528934726076, dphi_a_sw: 0.0015513751895102602, bias: -0.5785145050305621}
      swing_ankle: {phi_a_sw: 0.041093769517497825, dphi_a_sw: -0.1057358872487789, bias: 0.1162559742630621}
      hip_adduction: {phi_a_st: 0.19640225292600347, dphi_a_st: 0.03855583062915291, phi_roll: -0.009092619436432026, phi_yaw: -0.10077937070472892, phi_add: 0.10267778824042657, dphi_roll: 0.1685068127577102, dphi_yaw: 0.07859045293491133, dphi_add: -0.059409273592771025, bias: 0.19887381010102748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920536779318456, inter_leg: 0.9546378880150583, stance_knee: 1.0563416966444754, swing_knee: 0.821582472789696, stance_ankle: 1.032164791805297, swing_ankle: 0.9918635586959762, hip_adduction: 0.9872945226114007}
    pd_gains:
      upper_body: {kp: 36.86271491745575, kd: 1.1010282336565227}
      inter_leg: {kp: 28.04535454837173, kd: 0.22917717676156626}
      stance_knee: {kp: 39.62676972072464, kd: 1.245123263697522}
      swing_knee: {kp: 2.714658035845552, kd: 0.05644330590049739}
      stance_ankle: {kp: 34.446354119787244, kd: 0.3618004643977245}
      swing_ankle: {kp: 6.8269596625829045, kd: 0.4424751671785846}
      hip_adduction: {kp: 15.494497756573098, kd: 1.067590463272387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03967126621526297, phi_a_st: -0.22196649218675263, dphi_b: -0.04239593735408407, dphi_k_st: 0.06245206036092177, dphi_k_sw: -0.04386134797808525, dphi_a_st: -0.011751081468091193, bias: -0.4665662470551319}
      inter_leg: {phi_t_st: -0.02088897933099597, phi_il: -0.01837308209946517, phi_k_st: 0.06097074690927989, phi_k_sw: -0.2239940746187789, phi_a_st: 0.023477902098576132, dphi_il: -0.20693011537960407, bias: 0.5290006170348398}
      stance_knee: {phi_k_st: -0.01648723053921677, dphi_k_st: 0.12937704182341553, bias: 0.07334950338106229}
      swing_knee: {phi_k_sw: 0.09916936100192994, dphi_k_sw: 0.03916664588334467, bias: -0.12244196038567662}
      stance_ankle: {phi_b: -0.05958209535921634, phi_k_st: -0.01416651412077214, phi_a_st: 0.03832941644612692, phi_a_sw: 0.16602604629390474, dphi_t_st: -0.0756214276588751, dphi_il: -0.006594569807024556, dphi_k_st: 0.014147091381621627, dphi_a_st: -0.01694523121101422, dphi_a_sw: -0.007926755665336124, bias: -0.5697364149849246}
      swing_ankle: {phi_a_sw: 0.0399466397379644, dphi_a_sw: -0.0907384352787541, bias: 0.05531131713072865}
      hip_adduction: {phi_a_st: 0.17865287351919246, dphi_a_st: 0.020695577966138662, phi_roll: 0.015024279339573888, phi_yaw: -0.08553392810974099, phi_add: 0.07992854189107569, dphi_roll: 0.16543455569768545, dphi_yaw: 0.09135236209313967, dphi_add: -0.07567196234278406, bias: 0.2069256097692069}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337772409127233, inter_leg: 0.967468820077155, stance_knee: 1.0474755768184918, swing_knee: 0.8135405259535065, stance_ankle: 1.0267672021700514, swing_ankle: 0.9967720553176456, hip_adduction: 0.96652767969412}
    pd_gains:
      upper_body: {kp: 36.88041501246842, kd: 1.1000133408772454}
      inter_leg: {kp: 28.057894811610296, kd: 0.22648964657719425}
      stance_knee: {kp: 39.63315406687988, kd: 1.249806466692947}
      swing_knee: {kp: 2.6961657313892355, kd: 0.08568379021645915}
      stance_ankle: {kp: 34.449715465090186, kd: 0.37267432758957525}
      swing_ankle: {kp: 6.802650590321833, kd: 0.43027943032082405}
      hip_adduction: {kp: 15.497041415632863, kd: 1.0351474040848434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0456968345381596, phi_a_st: -0.22671069009117076, dphi_b: -0.014303398954952378, dphi_k_st: 0.06208014570681746, dphi_k_sw: -0.03253297286468693, dphi_a_st: -0.014721487419612057, bias: -0.47522053143963866}
      inter_leg: {phi_t_st: -0.046829530194056494, phi_il: -0.030782393498831655, phi_k_st: 0.05039906610854155, phi_k_sw: -0.20805725985317516, phi_a_st: 0.024845412908638783, dphi_il: -0.18830158941281727, bias: 0.5203469649151079}
      stance_knee: {phi_k_st: -0.017631199336837513, dphi_k_st: 0.11208584393644018, bias: 0.09182267652780902}
      swing_knee: {phi_k_sw: 0.05447962985902342, dphi_k_sw: 0.05561775905091079, bias: -0.09962107956853238}
      stance_ankle: {phi_b: -0.06586680758475916, phi_k_st: -0.012096773872154439, phi_a_st: 0.0603340630956618, phi_a_sw: 0.10860449767213513, dphi_t_st: -0.055448732124014646, dphi_il: -0.007476656168577752, dphi_k_st: 0.016452940065413296, dphi_a_st: -0.0393768334401855, dphi_a_sw: -0.010489109525224307, bias: -0.5291096084039614}
      swing_ankle: {phi_a_sw: 0.04984680979424494, dphi_a_sw: -0.1013510652927132, bias: 0.04302403039496679}
      hip_adduction: {phi_a_st: 0.17754703447190834, dphi_a_st: 0.03383918134736568, phi_roll: 0.004889102402229492, phi_yaw: -0.07965153073231164, phi_add: 0.08996947727918785, dphi_roll: 0.16852940637454286, dphi_yaw: 0.09926248806526611, dphi_add: -0.1511283281700437, bias: 0.21262458167168793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426250958399207, inter_leg: 0.9842972150351827, stance_knee: 1.0365366697397342, swing_knee: 0.8224597679124589, stance_ankle: 1.0315077857490305, swing_ankle: 1.0062033334424547, hip_adduction: 0.9660304048761523}
    pd_gains:
      upper_body: {kp: 36.871245197961805, kd: 1.102287327673712}
      inter_leg: {kp: 28.06441171433793, kd: 0.24465574680895194}
      stance_knee: {kp: 39.703529953737146, kd: 1.2726051512948526}
      swing_knee: {kp: 2.7095626809945546, kd: 0.07736871071391335}
      stance_ankle: {kp: 34.43224270520682, kd: 0.31759100103213994}
      swing_ankle: {kp: 6.8266865183759755, kd: 0.42979588228490034}
      hip_adduction: {kp: 15.507197703683454, kd: 1.0417236412622124}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050063205348717756, phi_a_st: -0.2194700342792113, dphi_b: -0.03656789508004148, dphi_k_st: 0.038683797327319636, dphi_k_sw: -0.0447387927147092, dphi_a_st: 0.0010390485298136997, bias: -0.49170704418245753}
      inter_leg: {phi_t_st: -0.018435469053505946, phi_il: -0.020202860586478237, phi_k_st: 0.06323490500632782, phi_k_sw: -0.19285262034677364, phi_a_st: 0.043127063535684115, dphi_il: -0.18115588840564764, bias: 0.5203846953992497}
      stance_knee: {phi_k_st: 0.006315550717853178, dphi_k_st: 0.09876568127967086, bias: 0.09686946361298375}
      swing_knee: {phi_k_sw: 0.03267576800063243, dphi_k_sw: 0.03470206672784604, bias: -0.12499663743784392}
      stance_ankle: {phi_b: -0.06707615540309175, phi_k_st: 0.006362659076987568, phi_a_st: 0.08351208525397501, phi_a_sw: 0.13809595581232262, dphi_t_st: -0.07197829025603823, dphi_il: -0.026831328814758307, dphi_k_st: -0.00506565522952742, dphi_a_st: -0.0013154520813552502, dphi_a_sw: -0.01868310232447209, bias: -0.5635586623885341}
      swing_ankle: {phi_a_sw: 0.03952869634728022, dphi_a_sw: -0.149655712099956, bias: 0.0506258924785294}
      hip_adduction: {phi_a_st: 0.1770864243300064, dphi_a_st: 0.04156102025374726, phi_roll: 0.01418029374243811, phi_yaw: -0.10948411762004612, phi_add: 0.07823988375350781, dphi_roll: 0.10128003005014483, dphi_yaw: 0.07057858338091837, dphi_add: -0.08246266739203467, bias: 0.22159362542422423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462694534520112, inter_leg: 0.9937279571100535, stance_knee: 1.0270659553163304, swing_knee: 0.8312380329418246, stance_ankle: 1.0353746253204834, swing_ankle: 0.969678885391242, hip_adduction: 0.9546455843894495}
    pd_gains:
      upper_body: {kp: 36.87364070543386, kd: 1.1124384282695203}
      inter_leg: {kp: 28.061169416146438, kd: 0.2231330301989167}
      stance_knee: {kp: 39.6362964095807, kd: 1.2329368841931099}
      swing_knee: {kp: 2.6985641537818106, kd: 0.07008944231837537}
      stance_ankle: {kp: 34.43843792616216, kd: 0.3170442810800032}
      swing_ankle: {kp: 6.809166293082867, kd: 0.4196620619901308}
      hip_adduction: {kp: 15.543993645632693, kd: 1.0367810986872725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06159908403468271, phi_a_st: -0.25354234517485247, dphi_b: -0.014678346894367575, dphi_k_st: 0.03874179206666538, dphi_k_sw: -0.05154182984065032, dphi_a_st: -0.015539901414701783, bias: -0.47111992047905515}
      inter_leg: {phi_t_st: -0.02784791817711899, phi_il: -0.0375881375796062, phi_k_st: 0.07237554958836462, phi_k_sw: -0.18355666495498074, phi_a_st: 0.031230670363130555, dphi_il: -0.21586125961371974, bias: 0.5475861418238898}
      stance_knee: {phi_k_st: -0.036987931017603407, dphi_k_st: 0.10048653626548726, bias: 0.11184700827517378}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.04220171173782935, bias: -0.12203607619661964}
      stance_ankle: {phi_b: -0.05622440808706995, phi_k_st: -0.013305063155381476, phi_a_st: 0.08429578090714698, phi_a_sw: 0.12781406860928296, dphi_t_st: -0.06322681917691517, dphi_il: -0.009789529751161605, dphi_k_st: -0.03476381614356133, dphi_a_st: -0.0463061839807215, dphi_a_sw: -0.0007556661579802082, bias: -0.5722882446805019}
      swing_ankle: {phi_a_sw: 0.05929257606567422, dphi_a_sw: -0.1090998658738155, bias: 0.10628285164918778}
      hip_adduction: {phi_a_st: 0.18631901123822292, dphi_a_st: 0.03723741697380438, phi_roll: 0.00931557109738321, phi_yaw: -0.1094252507204046, phi_add: 0.1007364156419547, dphi_roll: 0.15404865067385026, dphi_yaw: 0.09615899529068128, dphi_add: -0.12701125465318283, bias: 0.22193691914635688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347749760830516, inter_leg: 1.017175597724469, stance_knee: 1.0168017833212906, swing_knee: 0.8274059669765982, stance_ankle: 1.0230418991627472, swing_ankle: 0.9449514234301959, hip_adduction: 1.0231664467215573}
    pd_gains:
      upper_body: {kp: 36.91199850351448, kd: 1.1035387450427057}
      inter_leg: {kp: 28.07969891217403, kd: 0.20525619325709207}
      stance_knee: {kp: 39.68922766554407, kd: 1.287892139441584}
      swing_knee: {kp: 2.7341445891288076, kd: 0.05656220386584629}
      stance_ankle: {kp: 34.42506727911831, kd: 0.3761028965576438}
      swing_ankle: {kp: 6.825033831404865, kd: 0.4793389157191376}
      hip_adduction: {kp: 15.511870512905261, kd: 1.033350162545406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0615122773905265, phi_a_st: -0.21490441297870808, dphi_b: -0.02273618306632293, dphi_k_st: 0.04421955021327879, dphi_k_sw: -0.04774253979833017, dphi_a_st: 0.0037183674755146435, bias: -0.4452023778843073}
      inter_leg: {phi_t_st: -0.02574329281850972, phi_il: -0.013367100989779945, phi_k_st: 0.06891073678761589, phi_k_sw: -0.17645768009694804, phi_a_st: 0.04606410673085552, dphi_il: -0.23393086872495344, bias: 0.5309027326638897}
      stance_knee: {phi_k_st: -0.02161778533987016, dphi_k_st: 0.08654499667436566, bias: 0.11175435477497712}
      swing_knee: {phi_k_sw: 0.06856406796311089, dphi_k_sw: 0.014158914695025065, bias: -0.10956650939191552}
      stance_ankle: {phi_b: -0.06266798347230744, phi_k_st: 0.019701021067946564, phi_a_st: 0.0632754738094376, phi_a_sw: 0.11506739186424726, dphi_t_st: -0.07598124462474057, dphi_il: -0.005465635742075202, dphi_k_st: -0.030088882391334365, dphi_a_st: -0.011207353850285755, dphi_a_sw: -0.001104251179589929, bias: -0.5602362516818599}
      swing_ankle: {phi_a_sw: 0.06188176672223362, dphi_a_sw: -0.08265833803468553, bias: 0.08207497309082622}
      hip_adduction: {phi_a_st: 0.1949145785711617, dphi_a_st: 0.0750700508335647, phi_roll: -0.011790878694777799, phi_yaw: -0.10276374092279732, phi_add: 0.09782654898267275, dphi_roll: 0.12561552375219787, dphi_yaw: 0.07908701177521078, dphi_add: -0.12112289811184532, bias: 0.2042523672972419}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500023323604906, inter_leg: 0.9804262419828752, stance_knee: 1.0247792170430676, swing_knee: 0.8245319115193532, stance_ankle: 1.0070194737138813, swing_ankle: 0.9498380717622413, hip_adduction: 0.9719084966350908}
    pd_gains:
      upper_body: {kp: 36.88147155391992, kd: 1.0654986677631022}
      inter_leg: {kp: 28.033471855783763, kd: 0.24837509435272748}
      stance_knee: {kp: 39.70946439593042, kd: 1.274701276147978}
      swing_knee: {kp: 2.715134975448596, kd: 0.07822143864591467}
      stance_ankle: {kp: 34.433430293205106, kd: 0.3621001703897193}
      swing_ankle: {kp: 6.821570606353736, kd: 0.4391429842376646}
      hip_adduction: {kp: 15.517611530801759, kd: 1.00265730167056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049340272370566436, phi_a_st: -0.22216902787725504, dphi_b: -0.031546784913621895, dphi_k_st: 0.0370831656391261, dphi_k_sw: -0.04829543322170214, dphi_a_st: 0.016513684111735174, bias: -0.49175469464909255}
      inter_leg: {phi_t_st: -0.025568784858280038, phi_il: -0.021795966267463097, phi_k_st: 0.07082027110200724, phi_k_sw: -0.1974051506129024, phi_a_st: 0.01926001974443468, dphi_il: -0.18705617850363676, bias: 0.5250693634023912}
      stance_knee: {phi_k_st: -0.001077251074423457, dphi_k_st: 0.11453875197680663, bias: 0.0877788665696645}
      swing_knee: {phi_k_sw: 0.052201909533939314, dphi_k_sw: 0.03453427108871985, bias: -0.12084912032766047}
      stance_ankle: {phi_b: -0.048246121335051205, phi_k_st: -0.00693140792511239, phi_a_st: 0.06356688562313566, phi_a_sw: 0.14634229880068794, dphi_t_st: -0.06806869325853493, dphi_il: -0.008655739245387026, dphi_k_st: -0.022014290030640066, dphi_a_st: -0.019180378565011025, dphi_a_sw: 0.0032639685861841506, bias: -0.5652067459708514}
      swing_ankle: {phi_a_sw: 0.02680322226951172, dphi_a_sw: -0.0892606909865428, bias: 0.09088178503279279}
      hip_adduction: {phi_a_st: 0.19109741158341323, dphi_a_st: 0.033604134386586625, phi_roll: 0.018295854256547922, phi_yaw: -0.11087600487653762, phi_add: 0.07363106586571423, dphi_roll: 0.15914006851102666, dphi_yaw: 0.08218286055676051, dphi_add: -0.07787232836759868, bias: 0.22574321622150692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9386302952206836, inter_leg: 0.9894407459112926, stance_knee: 1.020267059440989, swing_knee: 0.8445992879635603, stance_ankle: 1.0230274685593612, swing_ankle: 1.0038280729710252, hip_adduction: 0.9554000302781026}
    pd_gains:
      upper_body: {kp: 36.878757389517155, kd: 1.1205109273049227}
      inter_leg: {kp: 28.036538436664806, kd: 0.23038312680628886}
      stance_knee: {kp: 39.699184006986535, kd: 1.296494386325244}
      swing_knee: {kp: 2.7076728354793564, kd: 0.08358078396360957}
      stance_ankle: {kp: 34.475663063957526, kd: 0.37468678751660256}
      swing_ankle: {kp: 6.829792477605604, kd: 0.44026797494643394}
      hip_adduction: {kp: 15.548267899590718, kd: 1.0308910920064678}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03809382402573827, phi_a_st: -0.21443491427837438, dphi_b: 0.0055988691374703, dphi_k_st: 0.08266125216251474, dphi_k_sw: -0.03765815614470769, dphi_a_st: -0.015909099768021552, bias: -0.4899571971812665}
      inter_leg: {phi_t_st: -0.022222842240982456, phi_il: -0.0374177735444777, phi_k_st: 0.062176666488275946, phi_k_sw: -0.1864383466330445, phi_a_st: 0.0367413594437035, dphi_il: -0.2213426717457495, bias: 0.5353814871586712}
      stance_knee: {phi_k_st: -0.02481881995841924, dphi_k_st: 0.09742256686681153, bias: 0.09527623324944386}
      swing_knee: {phi_k_sw: 0.058074841242292764, dphi_k_sw: 0.04484664008613902, bias: -0.10205904161571214}
      stance_ankle: {phi_b: -0.06533650364857413, phi_k_st: -0.008083792643309669, phi_a_st: 0.06626866737780425, phi_a_sw: 0.12759041665849946, dphi_t_st: -0.06099355791299329, dphi_il: -0.008414598696387917, dphi_k_st: -0.04695895252581671, dphi_a_st: -0.04206806096799648, dphi_a_sw: -0.001434119733011223, bias: -0.5654135580188259}
      swing_ankle: {phi_a_sw: 0.05435954439359814, dphi_a_sw: -0.0884257226141825, bias: 0.09145629495615595}
      hip_adduction: {phi_a_st: 0.19335529946392627, dphi_a_st: 0.0593270438853626, phi_roll: -0.008139889699936606, phi_yaw: -0.12810179046705134, phi_add: 0.10531257584365296, dphi_roll: 0.12960242797442723, dphi_yaw: 0.07313628045790291, dphi_add: -0.1387137533625847, bias: 0.22744676507423348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9368145655319126, inter_leg: 0.9778106109492924, stance_knee: 1.0596341480107632, swing_knee: 0.8265697227027133, stance_ankle: 1.0254923782168857, swing_ankle: 0.9581606848707919, hip_adduction: 0.9892878336558086}
    pd_gains:
      upper_body: {kp: 36.868370445858844, kd: 1.088744971913711}
      inter_leg: {kp: 28.03701780550761, kd: 0.2226643440378944}
      stance_knee: {kp: 39.69713846082044, kd: 1.2862149728426773}
      swing_knee: {kp: 2.715071678564483, kd: 0.06008307949675946}
      stance_ankle: {kp: 34.46898769753452, kd: 0.3594512569181546}
      swing_ankle: {kp: 6.822494405451813, kd: 0.4572239238551577}
      hip_adduction: {kp: 15.51271365439374, kd: 1.0747825279865382}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06523644666641312, phi_a_st: -0.22614207590395025, dphi_b: -0.03400822747137851, dphi_k_st: 0.04373947796217994, dphi_k_sw: -0.045982080921960225, dphi_a_st: 0.0017790293868308101, bias: -0.45764837801906844}
      inter_leg: {phi_t_st: -0.027620195933451636, phi_il: -0.04643703668548717, phi_k_st: 0.07212626269290195, phi_k_sw: -0.18672073239930184, phi_a_st: 0.05683786391871685, dphi_il: -0.20886319993958785, bias: 0.525356436586459}
      stance_knee: {phi_k_st: -0.004838306212314858, dphi_k_st: 0.10256863903628947, bias: 0.07834131460514718}
      swing_knee: {phi_k_sw: 0.09486076942626412, dphi_k_sw: 0.027605474613189192, bias: -0.10413975047005765}
      stance_ankle: {phi_b: -0.05402229954258014, phi_k_st: -0.010205203137812915, phi_a_st: 0.06053064131769292, phi_a_sw: 0.13010657832866154, dphi_t_st: -0.06234380388609698, dphi_il: -0.004942677235200008, dphi_k_st: 0.02929433776031128, dphi_a_st: -0.022673769796623063, dphi_a_sw: 0.01322550921812067, bias: -0.5539917985542169}
      swing_ankle: {phi_a_sw: 0.040433254322699605, dphi_a_sw: -0.08602655040019211, bias: 0.08556519850570052}
      hip_adduction: {phi_a_st: 0.1966664836837058, dphi_a_st: 0.048523466576171646, phi_roll: 0.010196806695297066, phi_yaw: -0.08397043935271921, phi_add: 0.10335741545817313, dphi_roll: 0.13362221871718627, dphi_yaw: 0.06145593148748992, dphi_add: -0.12431897408503628, bias: 0.20786916520314017}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9027099117572183, inter_leg: 1.0144641160240009, stance_knee: 1.0164868122370094, swing_knee: 0.8161842008877032, stance_ankle: 1.0324585054422961, swing_ankle: 0.9714662368754584, hip_adduction: 0.9493305637872628}
    pd_gains:
      upper_body: {kp: 36.87838246741158, kd: 1.0966298015240437}
      inter_leg: {kp: 28.06563579320168, kd: 0.2029061121438702}
      stance_knee: {kp: 39.62764353922932, kd: 1.2480358663319147}
      swing_knee: {kp: 2.7226218287468638, kd: 0.06427608198979928}
      stance_ankle: {kp: 34.430350267823876, kd: 0.3590175096632248}
      swing_ankle: {kp: 6.830202634658582, kd: 0.4500787160799837}
      hip_adduction: {kp: 15.518984361531823, kd: 1.0387057974126486}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04513564627268865, phi_a_st: -0.2540942101255473, dphi_b: -0.010512784133766367, dphi_k_st: 0.05199724937000044, dphi_k_sw: -0.03636784485666943, dphi_a_st: -0.01243493229255564, bias: -0.4764111359256294}
      inter_leg: {phi_t_st: -0.045721666353888274, phi_il: -0.028229702008192366, phi_k_st: 0.0506637968635064, phi_k_sw: -0.18832721136345137, phi_a_st: 0.022784331789733304, dphi_il: -0.18255873468432834, bias: 0.5302492409283553}
      stance_knee: {phi_k_st: -0.03033083498314793, dphi_k_st: 0.08111305445342916, bias: 0.09277533502394769}
      swing_knee: {phi_k_sw: 0.05908041197800412, dphi_k_sw: 0.0063854189954106666, bias: -0.09821622282269726}
      stance_ankle: {phi_b: -0.043172537611273834, phi_k_st: -0.012510269599452858, phi_a_st: 0.05892385027395502, phi_a_sw: 0.13166482066915763, dphi_t_st: -0.0844654995125106, dphi_il: 0.00039899533334454714, dphi_k_st: -0.028663323982211025, dphi_a_st: -0.027911317286212795, dphi_a_sw: -0.010282805134244758, bias: -0.5347350449607813}
      swing_ankle: {phi_a_sw: 0.027480591511989096, dphi_a_sw: -0.11295634718664846, bias: 0.10745811509356079}
      hip_adduction: {phi_a_st: 0.16437074466986157, dphi_a_st: 0.04281188950829503, phi_roll: 0.023111422669120096, phi_yaw: -0.1031014766051651, phi_add: 0.07843265242095865, dphi_roll: 0.15869448851471507, dphi_yaw: 0.09795356515799343, dphi_add: -0.15658270896054843, bias: 0.2168799551719528}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461714520220081, inter_leg: 0.9931859394538399, stance_knee: 1.0469872291584297, swing_knee: 0.8237310498077501, stance_ankle: 1.0646676858400372, swing_ankle: 1.0062173878551164, hip_adduction: 0.9625100289048982}
    pd_gains:
      upper_body: {kp: 36.85982456253851, kd: 1.0765027760083825}
      inter_leg: {kp: 28.057353467614263, kd: 0.20191976483546784}
      stance_knee: {kp: 39.69283064335661, kd: 1.2502044903746796}
      swing_knee: {kp: 2.7001975235555675, kd: 0.07199243774323784}
      stance_ankle: {kp: 34.47211747761902, kd: 0.3512091180523296}
      swing_ankle: {kp: 6.80439911906058, kd: 0.42724368801538243}
      hip_adduction: {kp: 15.53369568256139, kd: 1.0742332494634188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06480144133884085, phi_a_st: -0.25821763818534804, dphi_b: -0.04296992939323753, dphi_k_st: 0.07259073347682188, dphi_k_sw: -0.04295986861958446, dphi_a_st: -0.010826007023456668, bias: -0.46581519864044635}
      inter_leg: {phi_t_st: -0.04517088217323478, phi_il: -0.028074871774215505, phi_k_st: 0.06975690088485821, phi_k_sw: -0.21624520142579048, phi_a_st: 0.019666641618398168, dphi_il: -0.22276657597304295, bias: 0.5234320966953597}
      stance_knee: {phi_k_st: -0.006644204602045895, dphi_k_st: 0.11725296968614882, bias: 0.09139803907285904}
      swing_knee: {phi_k_sw: 0.04026698465853393, dphi_k_sw: 0.03314300674863252, bias: -0.14776071824178574}
      stance_ankle: {phi_b: -0.0419260099526384, phi_k_st: 0.007991722280604196, phi_a_st: 0.055031462248109134, phi_a_sw: 0.10444363015270824, dphi_t_st: -0.05347172960941923, dphi_il: -0.025463824818180658, dphi_k_st: -0.008874366565978578, dphi_a_st: -0.022510892672962714, dphi_a_sw: -0.006134536495759951, bias: -0.5524675373380326}
      swing_ankle: {phi_a_sw: 0.05120308617539804, dphi_a_sw: -0.017285079509470926, bias: 0.06853515898729814}
      hip_adduction: {phi_a_st: 0.15864537714705385, dphi_a_st: 0.04217061635612315, phi_roll: 0.0060910633235169084, phi_yaw: -0.10782319033199853, phi_add: 0.09203272222988636, dphi_roll: 0.11028211876457861, dphi_yaw: 0.08843479928704517, dphi_add: -0.06909171336632512, bias: 0.21925874077723195}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.907904014260228, inter_leg: 0.9492291848384418, stance_knee: 1.0050596353638859, swing_knee: 0.8223186264344862, stance_ankle: 1.0285600565760222, swing_ankle: 1.009387250053984, hip_adduction: 0.952760640470817}
    pd_gains:
      upper_body: {kp: 36.864283966881, kd: 1.1058559637201164}
      inter_leg: {kp: 28.05107128025906, kd: 0.19640273260819474}
      stance_knee: {kp: 39.70764980884254, kd: 1.2687333633604139}
      swing_knee: {kp: 2.7117577022895154, kd: 0.0692597918157237}
      stance_ankle: {kp: 34.435099546616975, kd: 0.3685982007091819}
      swing_ankle: {kp: 6.843556400401942, kd: 0.42788824946032694}
      hip_adduction: {kp: 15.522719753451142, kd: 1.040279350603946}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06214297039386636, phi_a_st: -0.2529179959382194, dphi_b: -0.024837526104135404, dphi_k_st: 0.06636999702168123, dphi_k_sw: -0.041711286900112075, dphi_a_st: -0.014827688767961544, bias: -0.48427788946849426}
      inter_leg: {phi_t_st: -0.019896904876802082, phi_il: -0.03222477221156763, phi_k_st: 0.046429511409780924, phi_k_sw: -0.18780258285721255, phi_a_st: 0.052907652254524484, dphi_il: -0.20481804497864214, bias: 0.5273512371285782}
      stance_knee: {phi_k_st: -0.006571457440516348, dphi_k_st: 0.1366836186572057, bias: 0.10797094015997477}
      swing_knee: {phi_k_sw: 0.06177083907025579, dphi_k_sw: 0.034638692974512386, bias: -0.10997625733792081}
      stance_ankle: {phi_b: -0.044547882058618885, phi_k_st: -0.010417488533708118, phi_a_st: 0.04601394842732913, phi_a_sw: 0.12501927814183325, dphi_t_st: -0.06542783517685498, dphi_il: -0.02078567111639988, dphi_k_st: -0.01746564681394578, dphi_a_st: -0.04266215223036606, dphi_a_sw: 0.0048044605693414524, bias: -0.5405412791326427}
      swing_ankle: {phi_a_sw: 0.042380533985149814, dphi_a_sw: -0.14133077457605844, bias: 0.04989536778176201}
      hip_adduction: {phi_a_st: 0.17667417035135546, dphi_a_st: 0.023416023591494566, phi_roll: 0.0037951625610622474, phi_yaw: -0.11644667847603114, phi_add: 0.10317963142318069, dphi_roll: 0.10421917071251305, dphi_yaw: 0.06135831925850163, dphi_add: -0.15301051912440042, bias: 0.21837973253747706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.898999306555696, inter_leg: 0.9508233102875127, stance_knee: 1.0082517086354414, swing_knee: 0.8401335521644105, stance_ankle: 1.016998479473328, swing_ankle: 1.0063854166715929, hip_adduction: 0.9593520301316198}
    pd_gains:
      upper_body: {kp: 36.87108968720323, kd: 1.1000138460498101}
      inter_leg: {kp: 28.04850542879517, kd: 0.22422904348904016}
      stance_knee: {kp: 39.68395950326964, kd: 1.2352335360388802}
      swing_knee: {kp: 2.7222125753230664, kd: 0.06498734197766785}
      stance_ankle: {kp: 34.45473197111582, kd: 0.34999993470618257}
      swing_ankle: {kp: 6.841452588628397, kd: 0.444886843842272}
      hip_adduction: {kp: 15.512993792798724, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05866644619843192, phi_a_st: -0.25103519304663496, dphi_b: -0.022235112935738578, dphi_k_st: 0.029609264413642748, dphi_k_sw: -0.0311347301186577, dphi_a_st: -0.0012242480991153256, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.020073367104594404, phi_il: -0.0313973507819388, phi_k_st: 0.0597225139586246, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03352450724427069, dphi_il: -0.2268467831320767, bias: 0.5305968800832406}
      stance_knee: {phi_k_st: -0.026299148412151037, dphi_k_st: 0.13639835145188361, bias: 0.10868717812631365}
      swing_knee: {phi_k_sw: 0.04354088000615725, dphi_k_sw: 0.05891400618950477, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.048119242676258694, phi_k_st: -0.012650441464803845, phi_a_st: 0.07880255308956652, phi_a_sw: 0.11565553988765141, dphi_t_st: -0.06815400704731663, dphi_il: -0.013512191961218068, dphi_k_st: -0.0006041903092963521, dphi_a_st: -0.049576431080740085, dphi_a_sw: 0.0003232055912323105, bias: -0.5422812804126753}
      swing_ankle: {phi_a_sw: 0.045907113785106854, dphi_a_sw: -0.0613050447163966, bias: 0.08154803321648542}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.020829836703230825, phi_roll: -0.010021112195130136, phi_yaw: -0.10717953889081472, phi_add: 0.08471663873739847, dphi_roll: 0.17524906556133582, dphi_yaw: 0.08711576478635769, dphi_add: -0.16303884212293532, bias: 0.2213018680497727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9321355105964253, inter_leg: 0.9735492748082282, stance_knee: 1.0452865047566025, swing_knee: 0.8253896293081298, stance_ankle: 1.0246046616056284, swing_ankle: 0.9712462167213833, hip_adduction: 1.0055883331892934}
    pd_gains:
      upper_body: {kp: 36.87750037152327, kd: 1.0889443495649056}
      inter_leg: {kp: 28.039890847198823, kd: 0.24010092683681192}
      stance_knee: {kp: 39.696532092354595, kd: 1.2469275288621517}
      swing_knee: {kp: 2.693024246284846, kd: 0.06902384568790643}
      stance_ankle: {kp: 34.4862149479056, kd: 0.36923760284553425}
      swing_ankle: {kp: 6.831529955523152, kd: 0.4449187143613657}
      hip_adduction: {kp: 15.54267179244922, kd: 1.0461858724558812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048381643492792566, phi_a_st: -0.26040108252333705, dphi_b: -0.02804328475561758, dphi_k_st: 0.031173665968257703, dphi_k_sw: -0.03321076259114561, dphi_a_st: 0.02860529210700058, bias: -0.4791459083094004}
      inter_leg: {phi_t_st: -0.008663690619094618, phi_il: -0.010897582734712122, phi_k_st: 0.05675210222676419, phi_k_sw: -0.20688711358317277, phi_a_st: 0.022683350619843765, dphi_il: -0.20385943818764007, bias: 0.5632805666742515}
      stance_knee: {phi_k_st: -0.017742836609625213, dphi_k_st: 0.12142577714488255, bias: 0.08015987228081392}
      swing_knee: {phi_k_sw: 0.11132264039842343, dphi_k_sw: 0.041865632796932575, bias: -0.11381940080284383}
      stance_ankle: {phi_b: -0.07725191083356014, phi_k_st: 0.005172842396123233, phi_a_st: 0.09712264423724115, phi_a_sw: 0.13603375913713275, dphi_t_st: -0.09420792059805833, dphi_il: -0.000179419708241502, dphi_k_st: 0.007449605314545291, dphi_a_st: -0.0034005983152731014, dphi_a_sw: -0.0021657677379041396, bias: -0.5851329659693509}
      swing_ankle: {phi_a_sw: 0.06472071529099149, dphi_a_sw: -0.0974211492380134, bias: 0.08235305505657628}
      hip_adduction: {phi_a_st: 0.19365200073108552, dphi_a_st: 0.03371461334277912, phi_roll: 0.011610714179764328, phi_yaw: -0.10560620703328233, phi_add: 0.0896562194836102, dphi_roll: 0.16168919174616567, dphi_yaw: 0.07765258260593198, dphi_add: -0.1282486662541009, bias: 0.22342613294306055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9414766755827464, inter_leg: 0.9721720333704207, stance_knee: 1.0537944933590806, swing_knee: 0.8399400967060292, stance_ankle: 1.017340809003988, swing_ankle: 1.0138571212431422, hip_adduction: 1.021926137816134}
    pd_gains:
      upper_body: {kp: 36.85625672465003, kd: 1.0905017453284143}
      inter_leg: {kp: 28.063445671840256, kd: 0.21514057773365444}
      stance_knee: {kp: 39.64622552379527, kd: 1.2632343467551963}
      swing_knee: {kp: 2.72262016021725, kd: 0.05733291450145053}
      stance_ankle: {kp: 34.43755424961553, kd: 0.34120258013759563}
      swing_ankle: {kp: 6.773511227311719, kd: 0.47506331102120264}
      hip_adduction: {kp: 15.553703474268957, kd: 1.0753515607409976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053045090041765074, phi_a_st: -0.250092932605402, dphi_b: -0.036440816969115726, dphi_k_st: 0.09012240903346805, dphi_k_sw: -0.03664323213477655, dphi_a_st: -0.015202527820215547, bias: -0.481606161004906}
      inter_leg: {phi_t_st: -0.02737038621542276, phi_il: -0.01607966810504464, phi_k_st: 0.047171397689743495, phi_k_sw: -0.2018580256818799, phi_a_st: 0.04797856366162866, dphi_il: -0.21925590046666948, bias: 0.542247311855882}
      stance_knee: {phi_k_st: -0.019385280796023356, dphi_k_st: 0.0879004732315258, bias: 0.11026214115623956}
      swing_knee: {phi_k_sw: 0.09815639102769216, dphi_k_sw: 0.014872135198508963, bias: -0.13219982801831623}
      stance_ankle: {phi_b: -0.06923314426599322, phi_k_st: -0.00884822972789628, phi_a_st: 0.07910956856815964, phi_a_sw: 0.15542867795646284, dphi_t_st: -0.09937617755929547, dphi_il: -0.005264207216415049, dphi_k_st: 0.0012312838507923234, dphi_a_st: -0.006052854095206723, dphi_a_sw: 0.00011231926735921489, bias: -0.574251037986434}
      swing_ankle: {phi_a_sw: 0.043545062293027986, dphi_a_sw: -0.13698597955466127, bias: 0.07028196408217943}
      hip_adduction: {phi_a_st: 0.20530192580699425, dphi_a_st: 0.02873599045308585, phi_roll: -0.007672973129123723, phi_yaw: -0.10272457596887483, phi_add: 0.11741032729634623, dphi_roll: 0.15656820257088583, dphi_yaw: 0.08000521772944973, dphi_add: -0.06331980258154318, bias: 0.20314966012083144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313894652068577, inter_leg: 0.9849628782527143, stance_knee: 1.0056761127227962, swing_knee: 0.8354463960878594, stance_ankle: 1.0165470413675293, swing_ankle: 1.00684958587183, hip_adduction: 0.9639474829137089}
    pd_gains:
      upper_body: {kp: 36.87358274768536, kd: 1.1086055098048784}
      inter_leg: {kp: 28.06897688323847, kd: 0.21942588479796477}
      stance_knee: {kp: 39.653446623345, kd: 1.2656702208447739}
      swing_knee: {kp: 2.7096227269061073, kd: 0.07087029750939701}
      stance_ankle: {kp: 34.43340429599003, kd: 0.3243373251839657}
      swing_ankle: {kp: 6.834331856524633, kd: 0.43684195119914715}
      hip_adduction: {kp: 15.538449694201368, kd: 1.021038891120243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055923239624952055, phi_a_st: -0.27485292601888694, dphi_b: -0.015596834697673912, dphi_k_st: 0.06493824999237449, dphi_k_sw: -0.04390941687495127, dphi_a_st: 0.005926588046327435, bias: -0.46938796271638694}
      inter_leg: {phi_t_st: -0.02422826732327302, phi_il: -0.017477566337918096, phi_k_st: 0.05643921527141168, phi_k_sw: -0.18297640119972544, phi_a_st: 0.03744601678896351, dphi_il: -0.20556289523979765, bias: 0.5540183948755567}
      stance_knee: {phi_k_st: -0.02237672609682985, dphi_k_st: 0.10292934702338433, bias: 0.1139177962080429}
      swing_knee: {phi_k_sw: 0.059433764139805806, dphi_k_sw: 0.0517737394940819, bias: -0.09752547676090513}
      stance_ankle: {phi_b: -0.051283668183683094, phi_k_st: -0.01684608335881243, phi_a_st: 0.08032241245543062, phi_a_sw: 0.1084127510219778, dphi_t_st: -0.08482678026197332, dphi_il: -0.014731197944153722, dphi_k_st: -0.028151753565197286, dphi_a_st: -0.0402429725262412, dphi_a_sw: 0.0010685787635938194, bias: -0.5728903860797687}
      swing_ankle: {phi_a_sw: 0.06216264656823907, dphi_a_sw: -0.04489259347297, bias: 0.09787801746907339}
      hip_adduction: {phi_a_st: 0.1901385569852399, dphi_a_st: 0.030620679976789352, phi_roll: 0.016930703880527323, phi_yaw: -0.09792357758036518, phi_add: 0.10514974025824182, dphi_roll: 0.1256051962622524, dphi_yaw: 0.09722525974402027, dphi_add: -0.13170748663871998, bias: 0.21696055706778164}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930307001382867, inter_leg: 0.9719729081000855, stance_knee: 1.05183666753761, swing_knee: 0.849178540284951, stance_ankle: 1.0218859159386944, swing_ankle: 0.9744956203506419, hip_adduction: 0.9960268809801169}
    pd_gains:
      upper_body: {kp: 36.86022106566009, kd: 1.09771946599892}
      inter_leg: {kp: 28.03622201823598, kd: 0.24164096068290805}
      stance_knee: {kp: 39.70774278227095, kd: 1.239616478056308}
      swing_knee: {kp: 2.717734667650554, kd: 0.06408044052042661}
      stance_ankle: {kp: 34.47200060559646, kd: 0.36373803308711333}
      swing_ankle: {kp: 6.82630325950636, kd: 0.43850207840239513}
      hip_adduction: {kp: 15.549040667876184, kd: 1.0331622967962157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039814564182822754, phi_a_st: -0.21250137431424038, dphi_b: -0.032703504242323746, dphi_k_st: 0.026286730079828652, dphi_k_sw: -0.03573150363687786, dphi_a_st: -0.025936075465473253, bias: -0.4847723619330102}
      inter_leg: {phi_t_st: -0.017971913457744848, phi_il: -0.010109331082933073, phi_k_st: 0.060193925426364765, phi_k_sw: -0.20712569800762473, phi_a_st: 0.031102938954834156, dphi_il: -0.1965462755866581, bias: 0.5511536707955538}
      stance_knee: {phi_k_st: -0.007958871895504874, dphi_k_st: 0.09783982644116028, bias: 0.09114411495008404}
      swing_knee: {phi_k_sw: 0.10893531890805622, dphi_k_sw: 0.03797766648351006, bias: -0.12082967414103256}
      stance_ankle: {phi_b: -0.0791059287629947, phi_k_st: -0.011044959638865752, phi_a_st: 0.09266674057169454, phi_a_sw: 0.127212544796624, dphi_t_st: -0.09174291386909177, dphi_il: -0.0015095823992863269, dphi_k_st: 0.00020594468680826202, dphi_a_st: -0.0009750673341697713, dphi_a_sw: 0.00813332093465523, bias: -0.5823495016242938}
      swing_ankle: {phi_a_sw: 0.062084558911078246, dphi_a_sw: -0.09978693488337002, bias: 0.039625744204355176}
      hip_adduction: {phi_a_st: 0.18192170305678834, dphi_a_st: 0.02346198477541278, phi_roll: 0.0002500122870696046, phi_yaw: -0.10380927943874835, phi_add: 0.06836540778977875, dphi_roll: 0.17028875586127018, dphi_yaw: 0.08288557893557832, dphi_add: -0.0799376862741831, bias: 0.2210691084599494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9085738619963801, inter_leg: 0.9467020237137637, stance_knee: 1.0049909637714547, swing_knee: 0.8248423558441503, stance_ankle: 1.0257413809358458, swing_ankle: 0.9530591988177988, hip_adduction: 0.9523518077754882}
    pd_gains:
      upper_body: {kp: 36.85825599744287, kd: 1.1053846994254435}
      inter_leg: {kp: 28.03764893684742, kd: 0.22835175910858077}
      stance_knee: {kp: 39.64467304268286, kd: 1.2656320107300296}
      swing_knee: {kp: 2.7261084045676727, kd: 0.05955272284640703}
      stance_ankle: {kp: 34.44678384859543, kd: 0.3731785629510685}
      swing_ankle: {kp: 6.820737802671358, kd: 0.4394482035252086}
      hip_adduction: {kp: 15.523883915382314, kd: 1.0435272041709795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046476937306869116, phi_a_st: -0.2658678110987355, dphi_b: -0.021852335577737032, dphi_k_st: 0.04452938686329009, dphi_k_sw: -0.0356491045324151, dphi_a_st: -0.012459177213756605, bias: -0.4676063613145098}
      inter_leg: {phi_t_st: -0.04282388888405925, phi_il: -0.029650819657045687, phi_k_st: 0.06084939305374369, phi_k_sw: -0.2067995608414257, phi_a_st: 0.03649630971971698, dphi_il: -0.20542350126515682, bias: 0.5315153140672146}
      stance_knee: {phi_k_st: -0.03824266758972899, dphi_k_st: 0.12094085314637992, bias: 0.07792850829885972}
      swing_knee: {phi_k_sw: 0.06335690237512512, dphi_k_sw: 0.014782211342265946, bias: -0.11339371865113394}
      stance_ankle: {phi_b: -0.05311473960561865, phi_k_st: 0.0039372303871331865, phi_a_st: 0.06214197915773836, phi_a_sw: 0.1194559133591416, dphi_t_st: -0.06266930815294959, dphi_il: -0.003852352992393047, dphi_k_st: -0.017543404747260745, dphi_a_st: -0.04965927316494598, dphi_a_sw: 0.0005441959588975158, bias: -0.5719984405045198}
      swing_ankle: {phi_a_sw: 0.03757769277596891, dphi_a_sw: -0.03453522130927065, bias: 0.08127101579031909}
      hip_adduction: {phi_a_st: 0.1952495434301196, dphi_a_st: 0.03130108088923593, phi_roll: 0.010192355117861065, phi_yaw: -0.12078397627657596, phi_add: 0.10242662495518294, dphi_roll: 0.15440333921831195, dphi_yaw: 0.08751178747769164, dphi_add: -0.12778332397306538, bias: 0.22107114729394464}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9475709671090887, inter_leg: 0.9663343600710043, stance_knee: 1.0269790410974884, swing_knee: 0.8320443864607407, stance_ankle: 1.0248626117570518, swing_ankle: 0.9667514945163642, hip_adduction: 1.002507403851833}
    pd_gains:
      upper_body: {kp: 36.85352887961267, kd: 1.0828985545900067}
      inter_leg: {kp: 28.025765871538674, kd: 0.24009099551057902}
      stance_knee: {kp: 39.704895123139735, kd: 1.2307092557298955}
      swing_knee: {kp: 2.7129762481634163, kd: 0.06905366358186549}
      stance_ankle: {kp: 34.430737447638926, kd: 0.3432438685627748}
      swing_ankle: {kp: 6.811976554873012, kd: 0.4426438067978785}
      hip_adduction: {kp: 15.550533384350786, kd: 1.0356272885036684}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06752545362144315, phi_a_st: -0.25215191122580133, dphi_b: -0.0288376062355114, dphi_k_st: 0.03992312863209948, dphi_k_sw: -0.061708495694520235, dphi_a_st: -0.03024482784455066, bias: -0.4703045340583517}
      inter_leg: {phi_t_st: -0.03132400357885136, phi_il: -0.010392313404863162, phi_k_st: 0.07943325361697173, phi_k_sw: -0.19657118645410382, phi_a_st: 0.03143857958325812, dphi_il: -0.19709692212760918, bias: 0.5353197343897522}
      stance_knee: {phi_k_st: -0.0016964777168135322, dphi_k_st: 0.09525405161269503, bias: 0.10696320669758165}
      swing_knee: {phi_k_sw: 0.06683992084771925, dphi_k_sw: 0.03730201866253286, bias: -0.11724881619050505}
      stance_ankle: {phi_b: -0.06009822194724097, phi_k_st: -0.0017448714775243554, phi_a_st: 0.09640442494726856, phi_a_sw: 0.13186952206553398, dphi_t_st: -0.05160841924591974, dphi_il: 0.008000061409517778, dphi_k_st: -0.031018708198798376, dphi_a_st: -0.012893217907960807, dphi_a_sw: 0.002313083897528752, bias: -0.573386682730147}
      swing_ankle: {phi_a_sw: 0.023286768713780957, dphi_a_sw: -0.11138338308282325, bias: 0.11041770700465306}
      hip_adduction: {phi_a_st: 0.1855728570008214, dphi_a_st: 0.03432400707764501, phi_roll: 0.010222872074860296, phi_yaw: -0.09244442184333257, phi_add: 0.06427192542762937, dphi_roll: 0.1532468094793332, dphi_yaw: 0.08319133180972366, dphi_add: -0.08745645755193915, bias: 0.22452129458953388}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9179507196351492, inter_leg: 1.0299259551635997, stance_knee: 1.007772815013851, swing_knee: 0.8318686681996834, stance_ankle: 1.022597473807003, swing_ankle: 0.9989309495587176, hip_adduction: 1.0125942897215912}
    pd_gains:
      upper_body: {kp: 36.88582099362292, kd: 1.1089988518565363}
      inter_leg: {kp: 28.07392853827117, kd: 0.21703700650215377}
      stance_knee: {kp: 39.65295997491567, kd: 1.2556108310963943}
      swing_knee: {kp: 2.7283799867082346, kd: 0.0862891999453626}
      stance_ankle: {kp: 34.429023689512775, kd: 0.3667431506961029}
      swing_ankle: {kp: 6.843315156605369, kd: 0.47415400591590207}
      hip_adduction: {kp: 15.508384342016555, kd: 1.0290485049763876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05641028304685731, phi_a_st: -0.25452747773897033, dphi_b: -0.00913018937285102, dphi_k_st: 0.09318261169115524, dphi_k_sw: -0.046335524505526006, dphi_a_st: -0.019563908254437906, bias: -0.4678131636826641}
      inter_leg: {phi_t_st: -0.0532927922345994, phi_il: -0.03638924251040174, phi_k_st: 0.05280770054503874, phi_k_sw: -0.19758415856381428, phi_a_st: 0.031272343702041155, dphi_il: -0.18355669147900597, bias: 0.5186505548506504}
      stance_knee: {phi_k_st: -0.015936122712871634, dphi_k_st: 0.14717478919783542, bias: 0.08669660288001005}
      swing_knee: {phi_k_sw: 0.06077915536012975, dphi_k_sw: 0.05315896827987455, bias: -0.13639359854206645}
      stance_ankle: {phi_b: -0.046041134714064416, phi_k_st: 0.011322228424991497, phi_a_st: 0.061796091742537716, phi_a_sw: 0.15550258674284131, dphi_t_st: -0.05674109047739435, dphi_il: -0.019810234372781076, dphi_k_st: 0.007069549375533049, dphi_a_st: -0.011710897809391036, dphi_a_sw: 0.0056395197143289605, bias: -0.5365813893569497}
      swing_ankle: {phi_a_sw: 0.05920462208059175, dphi_a_sw: -0.13050487252706539, bias: 0.0717511177226198}
      hip_adduction: {phi_a_st: 0.17442806946646588, dphi_a_st: 0.03351875886779769, phi_roll: 0.010207040383461877, phi_yaw: -0.09599872487541136, phi_add: 0.08119887214712347, dphi_roll: 0.18348929032302472, dphi_yaw: 0.06862202688584454, dphi_add: -0.15325279646769752, bias: 0.2184960093003395}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286952042903981, inter_leg: 0.9815112848539739, stance_knee: 1.0100495937773628, swing_knee: 0.847119013429084, stance_ankle: 1.0803118341657814, swing_ankle: 0.9753114570895288, hip_adduction: 0.962280482509816}
    pd_gains:
      upper_body: {kp: 36.86759754868799, kd: 1.0827256053450853}
      inter_leg: {kp: 28.033700818442135, kd: 0.22774727756998728}
      stance_knee: {kp: 39.675520552863425, kd: 1.2686699885028934}
      swing_knee: {kp: 2.723476799257553, kd: 0.07487751600629194}
      stance_ankle: {kp: 34.4353507812506, kd: 0.34928340119446705}
      swing_ankle: {kp: 6.810345186522825, kd: 0.42980559717398775}
      hip_adduction: {kp: 15.542529067349692, kd: 1.026918675717425}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055718195720134416, phi_a_st: -0.25197291587253834, dphi_b: -0.012923484563305297, dphi_k_st: 0.01949706921270529, dphi_k_sw: -0.03421396640321929, dphi_a_st: 4.510699344726374e-05, bias: -0.47297541105718227}
      inter_leg: {phi_t_st: -0.02146185891535547, phi_il: -0.02737886057226258, phi_k_st: 0.08240748165871048, phi_k_sw: -0.21102901252545744, phi_a_st: 0.022693948825562853, dphi_il: -0.20006090801736204, bias: 0.5257065956338743}
      stance_knee: {phi_k_st: -0.01869924448422065, dphi_k_st: 0.08090214271043976, bias: 0.10802388121722195}
      swing_knee: {phi_k_sw: 0.10219847255359832, dphi_k_sw: 0.04476028664962662, bias: -0.10596460163816131}
      stance_ankle: {phi_b: -0.060686781094298106, phi_k_st: -0.006175746432773946, phi_a_st: 0.03661196412487102, phi_a_sw: 0.12138428754066108, dphi_t_st: -0.08403849817962317, dphi_il: 0.0008016650750582157, dphi_k_st: -0.008044598323872902, dphi_a_st: -0.05316230638721797, dphi_a_sw: -0.0015797483132741798, bias: -0.5387081579604496}
      swing_ankle: {phi_a_sw: 0.07297566853630295, dphi_a_sw: -0.10735224896984123, bias: 0.10258307356170804}
      hip_adduction: {phi_a_st: 0.17704082582423702, dphi_a_st: 0.04894235606539492, phi_roll: -0.02474306611355886, phi_yaw: -0.11246448719105019, phi_add: 0.08216819826142352, dphi_roll: 0.1689611318235983, dphi_yaw: 0.08804505948211667, dphi_add: -0.12176478233882784, bias: 0.21747769608356707}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8959220217365012, inter_leg: 0.9937279571100535, stance_knee: 1.0469761208093518, swing_knee: 0.8248423558441503, stance_ankle: 1.0353746253204834, swing_ankle: 0.9530591988177988, hip_adduction: 1.0049848282053817}
    pd_gains:
      upper_body: {kp: 36.85664975435291, kd: 1.0816527297845762}
      inter_leg: {kp: 28.03764893684742, kd: 0.20888080125525463}
      stance_knee: {kp: 39.689125049537246, kd: 1.2329368841931099}
      swing_knee: {kp: 2.6924347154120536, kd: 0.07795312767923317}
      stance_ankle: {kp: 34.486369399960786, kd: 0.34881484554957387}
      swing_ankle: {kp: 6.807406290404633, kd: 0.4196620619901308}
      hip_adduction: {kp: 15.530932773058133, kd: 1.0410113260587985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06159908403468271, phi_a_st: -0.25354234517485247, dphi_b: -0.014678346894367575, dphi_k_st: 0.03874179206666538, dphi_k_sw: -0.054796227202620486, dphi_a_st: 0.026905118999225812, bias: -0.47111992047905515}
      inter_leg: {phi_t_st: -0.011502015519939022, phi_il: -0.0013552296299449607, phi_k_st: 0.06084939305374369, phi_k_sw: -0.2067995608414257, phi_a_st: 0.031230670363130555, dphi_il: -0.20165277277507296, bias: 0.5325396533673457}
      stance_knee: {phi_k_st: -0.021078650010329825, dphi_k_st: 0.08672376287687074, bias: 0.11184700827517378}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.042212234039984385, bias: -0.12203607619661964}
      stance_ankle: {phi_b: -0.04245140298718743, phi_k_st: -0.013305063155381476, phi_a_st: 0.06214197915773836, phi_a_sw: 0.14071093297136408, dphi_t_st: -0.05382872786422309, dphi_il: -0.007617910833779993, dphi_k_st: -0.009335975782488015, dphi_a_st: -0.016643604476198226, dphi_a_sw: 0.0005441959588975158, bias: -0.5646904256198962}
      swing_ankle: {phi_a_sw: 0.04901584509846172, dphi_a_sw: -0.1090998658738155, bias: 0.08127101579031909}
      hip_adduction: {phi_a_st: 0.1952495434301196, dphi_a_st: 0.03130108088923593, phi_roll: -0.007153481181998019, phi_yaw: -0.10053895913756872, phi_add: 0.08542728083949618, dphi_roll: 0.15404865067385026, dphi_yaw: 0.08751178747769164, dphi_add: -0.12778332397306538, bias: 0.21489679359187708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9053911351086034, inter_leg: 0.9877020273856902, stance_knee: 1.0396886027911567, swing_knee: 0.8165735535560539, stance_ankle: 1.0625619447583026, swing_ankle: 1.010293065503097, hip_adduction: 0.9741077591210359}
    pd_gains:
      upper_body: {kp: 36.86769669190622, kd: 1.0967546674032707}
      inter_leg: {kp: 28.057202138873578, kd: 0.20959721282390698}
      stance_knee: {kp: 39.6939509311757, kd: 1.2195854595578721}
      swing_knee: {kp: 2.708928492194713, kd: 0.07112341732143294}
      stance_ankle: {kp: 34.4782777193679, kd: 0.33726389785614086}
      swing_ankle: {kp: 6.789150326047131, kd: 0.4238680032022473}
      hip_adduction: {kp: 15.522454079830148, kd: 1.0099640228065059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07438218596719634, phi_a_st: -0.27419823645944186, dphi_b: -0.021924490203151497, dphi_k_st: 0.0352189114330895, dphi_k_sw: -0.03857611051953291, dphi_a_st: -0.004800634257908975, bias: -0.4772091956160658}
      inter_leg: {phi_t_st: -0.027350761441993228, phi_il: -0.018712548172084884, phi_k_st: 0.058227529366269105, phi_k_sw: -0.2034061542281875, phi_a_st: 0.041122911565224414, dphi_il: -0.22358018238770422, bias: 0.5360903648293153}
      stance_knee: {phi_k_st: -0.03341479746273329, dphi_k_st: 0.08085818416285742, bias: 0.09948195815410954}
      swing_knee: {phi_k_sw: 0.04745067470218278, dphi_k_sw: 0.012670388464526481, bias: -0.14351034376737712}
      stance_ankle: {phi_b: -0.054869915222539915, phi_k_st: 0.02638450590459363, phi_a_st: 0.0590773919037604, phi_a_sw: 0.11897669732594787, dphi_t_st: -0.0827230857929584, dphi_il: -0.008232177162378226, dphi_k_st: -0.02692853485263267, dphi_a_st: -0.04084981769455748, dphi_a_sw: 0.006537779529159559, bias: -0.5604839998911132}
      swing_ankle: {phi_a_sw: 0.024996763923304997, dphi_a_sw: -0.06175107021647105, bias: 0.06192034984614267}
      hip_adduction: {phi_a_st: 0.14436677031546824, dphi_a_st: 0.03536629929232373, phi_roll: -0.0038114739790978125, phi_yaw: -0.1126694224054458, phi_add: 0.0673128787156374, dphi_roll: 0.11227119022902951, dphi_yaw: 0.08754894543857722, dphi_add: -0.134258181258401, bias: 0.20882771240798553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.922253332214592, inter_leg: 0.9950892834739065, stance_knee: 1.059841687795064, swing_knee: 0.8346386091418506, stance_ankle: 1.0187821507173724, swing_ankle: 0.9961422961571056, hip_adduction: 0.98759718976762}
    pd_gains:
      upper_body: {kp: 36.86908608390771, kd: 1.0911922460566457}
      inter_leg: {kp: 28.06388379978325, kd: 0.2310658740395243}
      stance_knee: {kp: 39.690236877690126, kd: 1.265509540469729}
      swing_knee: {kp: 2.7045693426015878, kd: 0.07280796021979931}
      stance_ankle: {kp: 34.45432071554355, kd: 0.37352065714656063}
      swing_ankle: {kp: 6.811804700143494, kd: 0.43604117397658854}
      hip_adduction: {kp: 15.487310432827943, kd: 1.028702968637677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04387713205507561, phi_a_st: -0.2312888900156994, dphi_b: -0.030112220254365503, dphi_k_st: 0.03848091547953757, dphi_k_sw: -0.026505955692667824, dphi_a_st: -0.0066395049689226306, bias: -0.4694928821945062}
      inter_leg: {phi_t_st: -0.05298767547774724, phi_il: -0.03510748008247776, phi_k_st: 0.07527524737458348, phi_k_sw: -0.21362663275729973, phi_a_st: 0.03130623481735455, dphi_il: -0.20563303576400374, bias: 0.5306865082685578}
      stance_knee: {phi_k_st: -0.025556306476249943, dphi_k_st: 0.10099140209865287, bias: 0.11492138660497046}
      swing_knee: {phi_k_sw: 0.1045961092805257, dphi_k_sw: 0.054114915168529336, bias: -0.10012105920904027}
      stance_ankle: {phi_b: -0.06432607502424922, phi_k_st: -0.0006657357997691208, phi_a_st: 0.06982861141181326, phi_a_sw: 0.1199494207872399, dphi_t_st: -0.08450564456155622, dphi_il: -0.0186924370917453, dphi_k_st: 0.017374730193697868, dphi_a_st: -0.0031265462084445056, dphi_a_sw: -0.00393069798117781, bias: -0.5598057373301042}
      swing_ankle: {phi_a_sw: 0.0470079241552136, dphi_a_sw: -0.07662846622698408, bias: 0.09683661722727836}
      hip_adduction: {phi_a_st: 0.17205511849218755, dphi_a_st: 0.013573425625982351, phi_roll: 0.007630750508581471, phi_yaw: -0.07818499731320958, phi_add: 0.10148027178305807, dphi_roll: 0.16698180698120227, dphi_yaw: 0.0659981965295986, dphi_add: -0.0803073192224183, bias: 0.19782938326280836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9484125244002919, inter_leg: 0.9868634438135316, stance_knee: 1.0214211370806412, swing_knee: 0.8219794053690677, stance_ankle: 0.999068322012267, swing_ankle: 0.9446086819866891, hip_adduction: 0.9814143801709938}
    pd_gains:
      upper_body: {kp: 36.87556734650753, kd: 1.0713657195000914}
      inter_leg: {kp: 28.03269866429848, kd: 0.24402759693143553}
      stance_knee: {kp: 39.701347662300776, kd: 1.2804439279786086}
      swing_knee: {kp: 2.7074107933372122, kd: 0.08160288368314259}
      stance_ankle: {kp: 34.4221894477425, kd: 0.35368859040995704}
      swing_ankle: {kp: 6.822297999796953, kd: 0.4443149497094654}
      hip_adduction: {kp: 15.515217664260943, kd: 1.0000293576425405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03797428788049617, phi_a_st: -0.2167229966362018, dphi_b: -0.039244085421653474, dphi_k_st: 0.04620931562537133, dphi_k_sw: -0.043059957145420366, dphi_a_st: 0.027253590553021192, bias: -0.49237437581930593}
      inter_leg: {phi_t_st: -0.02060215224270554, phi_il: -0.023807832713026666, phi_k_st: 0.06392425310111599, phi_k_sw: -0.19847918719425064, phi_a_st: 0.024390692665934625, dphi_il: -0.18220912784998286, bias: 0.5141293941222472}
      stance_knee: {phi_k_st: -0.008273132768409058, dphi_k_st: 0.1256378759862553, bias: 0.0835397292411314}
      swing_knee: {phi_k_sw: 0.05445386888314317, dphi_k_sw: 0.03887719768220594, bias: -0.12485752053322226}
      stance_ankle: {phi_b: -0.05696114306620226, phi_k_st: -0.021062261671573632, phi_a_st: 0.05402947805773581, phi_a_sw: 0.14378268184820608, dphi_t_st: -0.07869582436371393, dphi_il: -0.014476698173888964, dphi_k_st: -0.03467598407359336, dphi_a_st: -0.023015796539320305, dphi_a_sw: -0.010119253337438601, bias: -0.5699935833834828}
      swing_ankle: {phi_a_sw: 0.03792072415974411, dphi_a_sw: -0.09747723585587023, bias: 0.09433079244669594}
      hip_adduction: {phi_a_st: 0.18163118155783542, dphi_a_st: 0.04533607823666483, phi_roll: 0.015621252023549307, phi_yaw: -0.10511609568279233, phi_add: 0.07207909131690454, dphi_roll: 0.15865277697009147, dphi_yaw: 0.07869258541106336, dphi_add: -0.09188692567108359, bias: 0.23279499479883173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9497463493175912, inter_leg: 0.9909878436897954, stance_knee: 1.0244767424886134, swing_knee: 0.8261854467901484, stance_ankle: 1.0156814984880838, swing_ankle: 1.0001453424367843, hip_adduction: 0.9813588657039559}
    pd_gains:
      upper_body: {kp: 36.87953774542004, kd: 1.0723952851547245}
      inter_leg: {kp: 28.037845356975048, kd: 0.24674680495974352}
      stance_knee: {kp: 39.70856368552722, kd: 1.2650283786385674}
      swing_knee: {kp: 2.7118415139748087, kd: 0.05602159597801031}
      stance_ankle: {kp: 34.43166033079765, kd: 0.3524249380317508}
      swing_ankle: {kp: 6.8258380281344815, kd: 0.4436555408338549}
      hip_adduction: {kp: 15.526643898505789, kd: 1.03277878726125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04999243039635486, phi_a_st: -0.21982843698907345, dphi_b: -0.031309907835775246, dphi_k_st: 0.060722039885891706, dphi_k_sw: -0.04368077942800147, dphi_a_st: -0.03055607629989528, bias: -0.4780404112949422}
      inter_leg: {phi_t_st: -0.013206256250928725, phi_il: -0.0182170933678595, phi_k_st: 0.05454408456566033, phi_k_sw: -0.2178533847495401, phi_a_st: 0.021817296490446367, dphi_il: -0.1899404635377205, bias: 0.5111669385156561}
      stance_knee: {phi_k_st: -0.023588405693722753, dphi_k_st: 0.12434052909140511, bias: 0.08613352811955645}
      swing_knee: {phi_k_sw: 0.09789956148196016, dphi_k_sw: 0.03960305918825632, bias: -0.12117854629362183}
      stance_ankle: {phi_b: -0.04617416153911178, phi_k_st: -0.010270892024655053, phi_a_st: 0.0512113926268885, phi_a_sw: 0.1468486537864129, dphi_t_st: -0.06197650917272897, dphi_il: 0.00031899002580849413, dphi_k_st: 0.003086891420154941, dphi_a_st: -0.04092530899087233, dphi_a_sw: -0.007177001944348156, bias: -0.5348049945241744}
      swing_ankle: {phi_a_sw: 0.029472324224290435, dphi_a_sw: -0.04108393278469388, bias: 0.04555417404174974}
      hip_adduction: {phi_a_st: 0.18640399094520732, dphi_a_st: 0.04523640728142729, phi_roll: 0.014128512914602582, phi_yaw: -0.11374462504892908, phi_add: 0.08034333065991765, dphi_roll: 0.1737382762870637, dphi_yaw: 0.081372998799272, dphi_add: -0.14820485968173447, bias: 0.22604304307495976}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938047865203554, inter_leg: 0.9897337472552733, stance_knee: 1.0204882146564773, swing_knee: 0.8383287993924634, stance_ankle: 1.03555355449028, swing_ankle: 0.9536848805702967, hip_adduction: 0.9952227213681176}
    pd_gains:
      upper_body: {kp: 36.92704419799545, kd: 1.079656272441415}
      inter_leg: {kp: 28.060645809542812, kd: 0.2321996728181458}
      stance_knee: {kp: 39.69315758424712, kd: 1.2397087884708065}
      swing_knee: {kp: 2.7039157513460665, kd: 0.07359415528096525}
      stance_ankle: {kp: 34.450201310021185, kd: 0.33497998053658623}
      swing_ankle: {kp: 6.824138477310006, kd: 0.4606069827977654}
      hip_adduction: {kp: 15.53025807039708, kd: 1.029095214389125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0700507105042015, phi_a_st: -0.25398295499321727, dphi_b: -0.04204974492732451, dphi_k_st: 0.03764101505324013, dphi_k_sw: -0.04187031415794609, dphi_a_st: 0.007395045193617327, bias: -0.47772439225679497}
      inter_leg: {phi_t_st: -0.019959466107809548, phi_il: -0.04741094982148678, phi_k_st: 0.07367786101445384, phi_k_sw: -0.17820331878833906, phi_a_st: 0.02924596341641878, dphi_il: -0.2288289803739991, bias: 0.5338968361519505}
      stance_knee: {phi_k_st: -0.02897584771579084, dphi_k_st: 0.09827624319758893, bias: 0.08355555814611296}
      swing_knee: {phi_k_sw: 0.06454770323618099, dphi_k_sw: 0.03432906009049598, bias: -0.10003195427991574}
      stance_ankle: {phi_b: -0.06077718518409233, phi_k_st: -0.010064317209683246, phi_a_st: 0.07622131481325344, phi_a_sw: 0.1269189441424151, dphi_t_st: -0.05013732124360549, dphi_il: -0.012684868480864414, dphi_k_st: -0.03864711420665181, dphi_a_st: -0.01959624179599468, dphi_a_sw: -0.004734513390157841, bias: -0.5592680061083722}
      swing_ankle: {phi_a_sw: 0.04700643919192687, dphi_a_sw: -0.08656488019794216, bias: 0.08620720758584714}
      hip_adduction: {phi_a_st: 0.18604601927645312, dphi_a_st: 0.02803591385180193, phi_roll: -0.0049567811977074515, phi_yaw: -0.13233059897364824, phi_add: 0.11584793947517096, dphi_roll: 0.15387562419615997, dphi_yaw: 0.06646302728454051, dphi_add: -0.12389773710044451, bias: 0.21585205296624446}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338525860490593, inter_leg: 0.9934506682650579, stance_knee: 1.0073300587761187, swing_knee: 0.8238059527434147, stance_ankle: 1.0123042651189256, swing_ankle: 1.010777847754173, hip_adduction: 0.945635012952483}
    pd_gains:
      upper_body: {kp: 36.87654894472792, kd: 1.125731553074523}
      inter_leg: {kp: 28.065815302093643, kd: 0.22500811651203717}
      stance_knee: {kp: 39.686408882562006, kd: 1.2661883415417738}
      swing_knee: {kp: 2.71743147516957, kd: 0.07998021802645673}
      stance_ankle: {kp: 34.472315245163344, kd: 0.31546645948562224}
      swing_ankle: {kp: 6.808132361324817, kd: 0.43493709079157356}
      hip_adduction: {kp: 15.547913905078616, kd: 1.0190336489579608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04181810881027527, phi_a_st: -0.2618545445072522, dphi_b: 0.0021439576968456603, dphi_k_st: 0.08483767266945487, dphi_k_sw: -0.053252976114651664, dphi_a_st: -0.032750889730799135, bias: -0.4616075195641845}
      inter_leg: {phi_t_st: -0.030000738549271752, phi_il: -0.0407792826980219, phi_k_st: 0.041418038752242994, phi_k_sw: -0.18088938328022694, phi_a_st: 0.02851286057631882, dphi_il: -0.22705445472411837, bias: 0.535203003115371}
      stance_knee: {phi_k_st: -0.037397589823995936, dphi_k_st: 0.09483004108469521, bias: 0.11641551050823752}
      swing_knee: {phi_k_sw: 0.0621766407838326, dphi_k_sw: 0.04177022512614135, bias: -0.09834793588815041}
      stance_ankle: {phi_b: -0.06302443754539624, phi_k_st: -0.012873354917663869, phi_a_st: 0.07690814422847943, phi_a_sw: 0.16181398039711917, dphi_t_st: -0.062323615651513994, dphi_il: -0.002872954316486256, dphi_k_st: -0.006314593361923324, dphi_a_st: -0.04643778809905196, dphi_a_sw: 0.003153197496222302, bias: -0.5699363696361196}
      swing_ankle: {phi_a_sw: 0.05295402780060975, dphi_a_sw: -0.1120214243715757, bias: 0.10898609446030721}
      hip_adduction: {phi_a_st: 0.18312311029437034, dphi_a_st: 0.04157296533486278, phi_roll: 0.009717707358318345, phi_yaw: -0.10809219656390198, phi_add: 0.11274385930223306, dphi_roll: 0.15019785135660738, dphi_yaw: 0.09915827092141044, dphi_add: -0.13000661597711322, bias: 0.21179125409775132}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.896217209410895, inter_leg: 0.9257502469278758, stance_knee: 1.011455755132748, swing_knee: 0.8114592962633312, stance_ankle: 1.0187170142845148, swing_ankle: 1.0046754261162327, hip_adduction: 0.9607353453851092}
    pd_gains:
      upper_body: {kp: 36.87269244871712, kd: 1.113462721028323}
      inter_leg: {kp: 28.045831174911893, kd: 0.2257687444926553}
      stance_knee: {kp: 39.64618957846327, kd: 1.2697471286268487}
      swing_knee: {kp: 2.713493367634498, kd: 0.07438998978080048}
      stance_ankle: {kp: 34.45579089356967, kd: 0.3696725804640819}
      swing_ankle: {kp: 6.843675516219637, kd: 0.4420679891329043}
      hip_adduction: {kp: 15.541003304742965, kd: 1.0446470658918874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06317993449008888, phi_a_st: -0.2544183005317747, dphi_b: -0.027976570818094154, dphi_k_st: 0.06476859304940133, dphi_k_sw: -0.03656957976276754, dphi_a_st: 0.004143464185376191, bias: -0.48557110228840816}
      inter_leg: {phi_t_st: -0.02171968851753256, phi_il: -0.03407593986628464, phi_k_st: 0.05665268237848834, phi_k_sw: -0.19717554318282768, phi_a_st: 0.03553807500703915, dphi_il: -0.20234295114741752, bias: 0.5284995426884824}
      stance_knee: {phi_k_st: -0.005304666315246232, dphi_k_st: 0.10247607269183684, bias: 0.11190901233626128}
      swing_knee: {phi_k_sw: 0.04906440426101292, dphi_k_sw: 0.0565856331488622, bias: -0.09752498076368762}
      stance_ankle: {phi_b: -0.05372611868613735, phi_k_st: -0.01737069765577222, phi_a_st: 0.053566295127544315, phi_a_sw: 0.13622003072977332, dphi_t_st: -0.07692807352586893, dphi_il: -0.01134512254252348, dphi_k_st: 0.0011968588124414217, dphi_a_st: -0.007463825376534842, dphi_a_sw: 0.0010827357830293506, bias: -0.5661670338483568}
      swing_ankle: {phi_a_sw: 0.0763028639107563, dphi_a_sw: -0.14004531897764738, bias: 0.04907395988151227}
      hip_adduction: {phi_a_st: 0.1766268651173429, dphi_a_st: 0.04066957418832957, phi_roll: 0.0015262103150777313, phi_yaw: -0.09771365310259368, phi_add: 0.08607022741943365, dphi_roll: 0.17073038404056048, dphi_yaw: 0.09046920648670956, dphi_add: -0.14816317434748202, bias: 0.20738241362704143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9414766755827464, inter_leg: 0.9872659806994325, stance_knee: 1.0537944933590806, swing_knee: 0.8399400967060292, stance_ankle: 1.0263216854371187, swing_ankle: 1.014578281955175, hip_adduction: 1.0022378629587645}
    pd_gains:
      upper_body: {kp: 36.873945849676474, kd: 1.0943975037582938}
      inter_leg: {kp: 28.06652279735986, kd: 0.2354872490774165}
      stance_knee: {kp: 39.686515409698494, kd: 1.2339622988629475}
      swing_knee: {kp: 2.7197345367252526, kd: 0.05733291450145053}
      stance_ankle: {kp: 34.43755424961553, kd: 0.3467684428395516}
      swing_ankle: {kp: 6.8081445352326035, kd: 0.44365477556964306}
      hip_adduction: {kp: 15.553703474268957, kd: 1.0753515607409976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053045090041765074, phi_a_st: -0.27730856308026647, dphi_b: -0.036440816969115726, dphi_k_st: 0.04623234242946522, dphi_k_sw: -0.03664323213477655, dphi_a_st: -0.031299061650718364, bias: -0.4687652664484023}
      inter_leg: {phi_t_st: -0.025445729657691672, phi_il: -0.01607966810504464, phi_k_st: 0.05524562932613297, phi_k_sw: -0.2018580256818799, phi_a_st: 0.03622799143892247, dphi_il: -0.22093865742775606, bias: 0.5388990501009359}
      stance_knee: {phi_k_st: -0.022317947890770556, dphi_k_st: 0.10709272018215338, bias: 0.11505767696649409}
      swing_knee: {phi_k_sw: 0.06047419393916587, dphi_k_sw: 0.030824184880523256, bias: -0.11454187636654033}
      stance_ankle: {phi_b: -0.06923314426599322, phi_k_st: -0.00884822972789628, phi_a_st: 0.054064084142722395, phi_a_sw: 0.16103985583740404, dphi_t_st: -0.06969002750956693, dphi_il: -0.005264207216415049, dphi_k_st: 0.0017458582176779023, dphi_a_st: 0.0002923216036982138, dphi_a_sw: 0.00011231926735921489, bias: -0.574251037986434}
      swing_ankle: {phi_a_sw: 0.05404967713506619, dphi_a_sw: -0.10919694648416277, bias: 0.05346043680528628}
      hip_adduction: {phi_a_st: 0.18465813120581626, dphi_a_st: 0.036612346671105606, phi_roll: 0.0004434040355433457, phi_yaw: -0.10226569262754892, phi_add: 0.11741032729634623, dphi_roll: 0.1438784001779191, dphi_yaw: 0.09897272309383556, dphi_add: -0.06331980258154318, bias: 0.20961346820493348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457557477484074, inter_leg: 0.9914439754607727, stance_knee: 1.0117476470395999, swing_knee: 0.8312737645985342, stance_ankle: 1.0416948339885748, swing_ankle: 1.0011343849549854, hip_adduction: 0.9781537771689209}
    pd_gains:
      upper_body: {kp: 36.87299473313994, kd: 1.102357291195749}
      inter_leg: {kp: 28.063653313202703, kd: 0.23716085175006976}
      stance_knee: {kp: 39.62859451036964, kd: 1.208690077755797}
      swing_knee: {kp: 2.699260003730738, kd: 0.07209789466767715}
      stance_ankle: {kp: 34.434457382568965, kd: 0.36325641839268574}
      swing_ankle: {kp: 6.807270655469804, kd: 0.4259209874564978}
      hip_adduction: {kp: 15.497648214636117, kd: 1.03592129370955}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05381289235393498, phi_a_st: -0.2575288038659863, dphi_b: -0.0427294983729781, dphi_k_st: 0.07574758212467851, dphi_k_sw: -0.03952424735565016, dphi_a_st: 0.00610502851452093, bias: -0.4631965305866881}
      inter_leg: {phi_t_st: -0.054380201531501464, phi_il: -0.02885489076861806, phi_k_st: 0.05749713422431464, phi_k_sw: -0.2084445019904343, phi_a_st: 0.031461124612504485, dphi_il: -0.18649288636926217, bias: 0.5251176589982248}
      stance_knee: {phi_k_st: -0.014385444627323881, dphi_k_st: 0.11022864285268048, bias: 0.0796699091943134}
      swing_knee: {phi_k_sw: 0.03630145689912372, dphi_k_sw: 0.0393525502849572, bias: -0.13262083362172178}
      stance_ankle: {phi_b: -0.06814286123952976, phi_k_st: -0.007335804552582143, phi_a_st: 0.061352357557490224, phi_a_sw: 0.104208893629485, dphi_t_st: -0.05493862244733451, dphi_il: -0.008332461020291424, dphi_k_st: 0.022659162290388005, dphi_a_st: -0.04534636688843674, dphi_a_sw: -0.013646752064674167, bias: -0.5705500455648771}
      swing_ankle: {phi_a_sw: 0.040560416276750416, dphi_a_sw: -0.08949263561154519, bias: 0.0634622912891866}
      hip_adduction: {phi_a_st: 0.1497199565693256, dphi_a_st: 0.02261478817043336, phi_roll: -0.004364972090217967, phi_yaw: -0.07628595371114483, phi_add: 0.09231120818957238, dphi_roll: 0.1734027256021345, dphi_yaw: 0.10028223868859498, dphi_add: -0.06620479310685747, bias: 0.21048216933707514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712795826590176, inter_leg: 1.0103617518878836, stance_knee: 1.0364862151499532, swing_knee: 0.7902527910851967, stance_ankle: 1.0137646727732748, swing_ankle: 0.9652809968358645, hip_adduction: 0.9462405499901148}
    pd_gains:
      upper_body: {kp: 36.870137871668994, kd: 1.0935801967229257}
      inter_leg: {kp: 28.058874567839915, kd: 0.21021276804982908}
      stance_knee: {kp: 39.629127985976794, kd: 1.211278577183358}
      swing_knee: {kp: 2.71128517180232, kd: 0.0719632712408743}
      stance_ankle: {kp: 34.43332887628021, kd: 0.342960708664622}
      swing_ankle: {kp: 6.791816861353544, kd: 0.44111121590274543}
      hip_adduction: {kp: 15.525165036042573, kd: 1.0288848568558313}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06354507517287843, phi_a_st: -0.2584728341111584, dphi_b: -0.029764463070775717, dphi_k_st: 0.04098643425548575, dphi_k_sw: -0.0534283284171376, dphi_a_st: 0.002187522258686272, bias: -0.4663063789704371}
      inter_leg: {phi_t_st: -0.021806070447916135, phi_il: -0.0206140254380964, phi_k_st: 0.04303039511867731, phi_k_sw: -0.20396915569968893, phi_a_st: 0.02978531557434677, dphi_il: -0.2203724195488351, bias: 0.5254192728279398}
      stance_knee: {phi_k_st: -0.028592155906462885, dphi_k_st: 0.07827529191724283, bias: 0.10456216067865183}
      swing_knee: {phi_k_sw: 0.0643294424768307, dphi_k_sw: 0.05296474765152206, bias: -0.14238790660650222}
      stance_ankle: {phi_b: -0.06415950689037592, phi_k_st: 0.011019519357715436, phi_a_st: 0.07665210909378861, phi_a_sw: 0.13342734172368934, dphi_t_st: -0.08236429748545741, dphi_il: -0.016775242275026178, dphi_k_st: -0.026261631600902828, dphi_a_st: -0.05161083148584801, dphi_a_sw: -0.009892046164906725, bias: -0.5541506872415575}
      swing_ankle: {phi_a_sw: 0.03371410479510706, dphi_a_sw: -0.14660989196698007, bias: 0.11513689263455507}
      hip_adduction: {phi_a_st: 0.15414247070322806, dphi_a_st: 0.039784346153786676, phi_roll: -0.0016873623668491608, phi_yaw: -0.101649715478968, phi_add: 0.10583550731935265, dphi_roll: 0.12109261784931538, dphi_yaw: 0.0813660510815158, dphi_add: -0.14392433291774714, bias: 0.21546558012849246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9272695863337849, inter_leg: 0.9884847997774168, stance_knee: 1.010131722303271, swing_knee: 0.8207575979902301, stance_ankle: 1.0565616172649217, swing_ankle: 1.006637581519446, hip_adduction: 0.9444268643754106}
    pd_gains:
      upper_body: {kp: 36.869188388018955, kd: 1.0762618055796438}
      inter_leg: {kp: 28.06551824928602, kd: 0.22136081396796686}
      stance_knee: {kp: 39.69607757762174, kd: 1.2667093886165515}
      swing_knee: {kp: 2.7087214565620332, kd: 0.06735626610860651}
      stance_ankle: {kp: 34.46342191087062, kd: 0.3464988400731188}
      swing_ankle: {kp: 6.815076473141668, kd: 0.43476756581105297}
      hip_adduction: {kp: 15.537100375012054, kd: 1.0205619463664497}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04446670585038455, phi_a_st: -0.26689564350075556, dphi_b: -0.0017960096517335013, dphi_k_st: 0.07858053298956673, dphi_k_sw: -0.0523839673651697, dphi_a_st: -0.008897085615122792, bias: -0.4658644814654099}
      inter_leg: {phi_t_st: -0.03325683392808306, phi_il: -0.03618639839774585, phi_k_st: 0.05935572383091551, phi_k_sw: -0.20708675140447516, phi_a_st: 0.03244486078299881, dphi_il: -0.22931222637485, bias: 0.547199305503414}
      stance_knee: {phi_k_st: -0.03333415900987365, dphi_k_st: 0.10760130242644592, bias: 0.11618307746459573}
      swing_knee: {phi_k_sw: 0.04352891259258778, dphi_k_sw: 0.04044662296192421, bias: -0.0959033519592423}
      stance_ankle: {phi_b: -0.04547757352616846, phi_k_st: 0.010205431019356464, phi_a_st: 0.05470455045869904, phi_a_sw: 0.11361847812279208, dphi_t_st: -0.06784186708619185, dphi_il: -0.0016907546383863846, dphi_k_st: -0.031931706790046525, dphi_a_st: -0.048935475594502134, dphi_a_sw: 0.006637618177506854, bias: -0.5708451907793187}
      swing_ankle: {phi_a_sw: 0.03320485148419676, dphi_a_sw: -0.02673345247583614, bias: 0.1089735050713832}
      hip_adduction: {phi_a_st: 0.2046502695105929, dphi_a_st: 0.04327961315635406, phi_roll: 0.008152799632940383, phi_yaw: -0.10105336960811, phi_add: 0.10304493384185318, dphi_roll: 0.12671107745413368, dphi_yaw: 0.08890480043752118, dphi_add: -0.12997155166380667, bias: 0.22031993147305648}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924293787185166, inter_leg: 0.961028448952108, stance_knee: 1.0064056328037898, swing_knee: 0.835629891505639, stance_ankle: 1.0240197053209477, swing_ankle: 0.9981320828588768, hip_adduction: 0.9754818352374662}
    pd_gains:
      upper_body: {kp: 36.874233235756606, kd: 1.097510854508356}
      inter_leg: {kp: 28.061722146995507, kd: 0.21151738703370168}
      stance_knee: {kp: 39.65353248355534, kd: 1.2556434150320612}
      swing_knee: {kp: 2.7233354466726887, kd: 0.08268796745853817}
      stance_ankle: {kp: 34.425095718812265, kd: 0.3453491616462993}
      swing_ankle: {kp: 6.800529765895779, kd: 0.44825289276618663}
      hip_adduction: {kp: 15.53801937593433, kd: 1.0276605499074876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044522829277363826, phi_a_st: -0.2789342265452663, dphi_b: -0.004132568014834945, dphi_k_st: 0.0853213667613921, dphi_k_sw: -0.03923613980137672, dphi_a_st: -0.020225477905906, bias: -0.46500642808024534}
      inter_leg: {phi_t_st: -0.05568046302019705, phi_il: -0.026168147909525787, phi_k_st: 0.053562214830907735, phi_k_sw: -0.2062027095523216, phi_a_st: 0.01729578564115518, dphi_il: -0.1948124204172087, bias: 0.5334375643844369}
      stance_knee: {phi_k_st: -0.030389088743139413, dphi_k_st: 0.14633791827632142, bias: 0.11470251918378568}
      swing_knee: {phi_k_sw: 0.056284443550553634, dphi_k_sw: 0.0380869166013889, bias: -0.0973721123714714}
      stance_ankle: {phi_b: -0.062430981047268866, phi_k_st: -0.014328953087370588, phi_a_st: 0.0792509696312226, phi_a_sw: 0.12855625689352565, dphi_t_st: -0.05461620577194888, dphi_il: 0.0017026721185592333, dphi_k_st: 0.0007050191454667069, dphi_a_st: 0.0060414301523176155, dphi_a_sw: -0.012402191640081396, bias: -0.5339098748779758}
      swing_ankle: {phi_a_sw: 0.049064988071481075, dphi_a_sw: -0.10200846259691011, bias: 0.08627033937926597}
      hip_adduction: {phi_a_st: 0.1791055884963289, dphi_a_st: 0.028860509654681798, phi_roll: 0.01239431750357236, phi_yaw: -0.09058217116543722, phi_add: 0.07415098936095321, dphi_roll: 0.17500821847068618, dphi_yaw: 0.10237415181432473, dphi_add: -0.15491322567691435, bias: 0.2189924545779451}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.913844433149186, inter_leg: 0.9752408011438922, stance_knee: 1.0287146042933757, swing_knee: 0.8330865292971104, stance_ankle: 1.0417438938853247, swing_ankle: 0.9789079718652566, hip_adduction: 1.0021005247671821}
    pd_gains:
      upper_body: {kp: 36.927914954363224, kd: 1.0808680022431965}
      inter_leg: {kp: 28.03508837077909, kd: 0.2277514658693461}
      stance_knee: {kp: 39.67904541953143, kd: 1.2396676767218122}
      swing_knee: {kp: 2.725249489313181, kd: 0.0704155291574738}
      stance_ankle: {kp: 34.47042299110041, kd: 0.3682463471356569}
      swing_ankle: {kp: 6.804989377030078, kd: 0.46653731068162174}
      hip_adduction: {kp: 15.502779004800754, kd: 1.0364442660305913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07557398185757687, phi_a_st: -0.24578667850164204, dphi_b: -0.018159041397629076, dphi_k_st: 0.049043297744676015, dphi_k_sw: -0.049359167680305155, dphi_a_st: -0.00020961475273101457, bias: -0.46212282575880254}
      inter_leg: {phi_t_st: -0.020373659649682, phi_il: -0.04432581807703923, phi_k_st: 0.06175970471519285, phi_k_sw: -0.18258033724493256, phi_a_st: 0.05220704236149189, dphi_il: -0.22873311937245375, bias: 0.5456040398583898}
      stance_knee: {phi_k_st: -0.028163180983306817, dphi_k_st: 0.10610785050774443, bias: 0.0891249876438545}
      swing_knee: {phi_k_sw: 0.04554886982342876, dphi_k_sw: 0.024926914153243555, bias: -0.10398233631664482}
      stance_ankle: {phi_b: -0.04540834113346577, phi_k_st: -0.01283199709445378, phi_a_st: 0.07308184382841458, phi_a_sw: 0.1090143873442053, dphi_t_st: -0.06458377316155915, dphi_il: -0.010723852566410685, dphi_k_st: 0.008970963638394417, dphi_a_st: -0.047515587998335676, dphi_a_sw: 0.010477031211858317, bias: -0.5558305304814111}
      swing_ankle: {phi_a_sw: 0.05147094093855101, dphi_a_sw: -0.05806286770163395, bias: 0.07548139443006671}
      hip_adduction: {phi_a_st: 0.20149980536996823, dphi_a_st: 0.07138177436201029, phi_roll: -0.0073301719024117615, phi_yaw: -0.10883252046542807, phi_add: 0.11401107293037738, dphi_roll: 0.1309786786619011, dphi_yaw: 0.09537052066828966, dphi_add: -0.12845281241656856, bias: 0.21302245826360858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257883414244209, inter_leg: 0.9658949555288103, stance_knee: 1.0202731325801349, swing_knee: 0.8332812554340842, stance_ankle: 1.0205759328393214, swing_ankle: 1.0091015283763676, hip_adduction: 1.0161590864808727}
    pd_gains:
      upper_body: {kp: 36.87308405814072, kd: 1.0965730283023662}
      inter_leg: {kp: 28.035198350543524, kd: 0.22036496611064274}
      stance_knee: {kp: 39.68878373913607, kd: 1.2663912256750387}
      swing_knee: {kp: 2.7144960163488987, kd: 0.0663822458022796}
      stance_ankle: {kp: 34.48493001049579, kd: 0.37226868377016575}
      swing_ankle: {kp: 6.807429311666143, kd: 0.4423227485272014}
      hip_adduction: {kp: 15.510680872118037, kd: 1.040826615169004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0626945732917346, phi_a_st: -0.2866370903863179, dphi_b: -0.0012795918472945774, dphi_k_st: 0.04631619950204199, dphi_k_sw: -0.034808517454684745, dphi_a_st: 0.004872343168834756, bias: -0.4421831728716978}
      inter_leg: {phi_t_st: -0.005636755310873209, phi_il: -0.04357700639785797, phi_k_st: 0.06022955436968032, phi_k_sw: -0.18388979140714243, phi_a_st: 0.03001425907431853, dphi_il: -0.2225075021394362, bias: 0.538666101377888}
      stance_knee: {phi_k_st: -0.023804487130346864, dphi_k_st: 0.10546575720671521, bias: 0.08638873174504028}
      swing_knee: {phi_k_sw: 0.0454898535765418, dphi_k_sw: 0.04267312385225402, bias: -0.10941521814562472}
      stance_ankle: {phi_b: -0.06831728279220614, phi_k_st: 0.0015142666345647118, phi_a_st: 0.07625550515562927, phi_a_sw: 0.16554938866845645, dphi_t_st: -0.0528581907066728, dphi_il: -0.002571708597246187, dphi_k_st: -0.039033862448964514, dphi_a_st: 0.003796046339115835, dphi_a_sw: 2.990260425324385e-05, bias: -0.5761593350148052}
      swing_ankle: {phi_a_sw: 0.059719856785271266, dphi_a_sw: -0.11304581859150012, bias: 0.07630221470698746}
      hip_adduction: {phi_a_st: 0.19816462881326233, dphi_a_st: 0.03530088624542905, phi_roll: 0.010197575820454094, phi_yaw: -0.12332997065938979, phi_add: 0.10041001552542518, dphi_roll: 0.13051213767200842, dphi_yaw: 0.09588643388589693, dphi_add: -0.13345388715712095, bias: 0.1976629664229049}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199954819091977, inter_leg: 0.9663813197983331, stance_knee: 1.0118116607423377, swing_knee: 0.8419962616212485, stance_ankle: 1.0386150271655916, swing_ankle: 0.9718204613164872, hip_adduction: 0.9981642369590495}
    pd_gains:
      upper_body: {kp: 36.887783375403586, kd: 1.114273520607588}
      inter_leg: {kp: 28.06222592999062, kd: 0.23943583244709793}
      stance_knee: {kp: 39.63983760089226, kd: 1.2375802061282788}
      swing_knee: {kp: 2.71700805613305, kd: 0.06214148326136775}
      stance_ankle: {kp: 34.47648707112015, kd: 0.36991534715319446}
      swing_ankle: {kp: 6.825690343330327, kd: 0.43718666018909774}
      hip_adduction: {kp: 15.549710971034118, kd: 1.0318789876629166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06410847392710149, phi_a_st: -0.21834165946535108, dphi_b: -0.03257765856336122, dphi_k_st: 0.07975726253082514, dphi_k_sw: -0.038670835107569766, dphi_a_st: -0.0236660384287367, bias: -0.4774454124973939}
      inter_leg: {phi_t_st: -0.019337518487791406, phi_il: -0.040739479398178895, phi_k_st: 0.05277357074586488, phi_k_sw: -0.1943225228784018, phi_a_st: 0.03437672138460669, dphi_il: -0.19978220761931131, bias: 0.5439138005124956}
      stance_knee: {phi_k_st: -0.013373570883955261, dphi_k_st: 0.10715977719388038, bias: 0.0865407007449916}
      swing_knee: {phi_k_sw: 0.04631743346192308, dphi_k_sw: 0.041320196800205926, bias: -0.11443406371161786}
      stance_ankle: {phi_b: -0.04377933051652427, phi_k_st: -0.012089383661029095, phi_a_st: 0.08930323493392786, phi_a_sw: 0.13972082451364898, dphi_t_st: -0.05971246967056979, dphi_il: -0.004376998440867018, dphi_k_st: -0.03862655097312988, dphi_a_st: -0.01995601894872497, dphi_a_sw: 0.00439091525892633, bias: -0.5809485677597244}
      swing_ankle: {phi_a_sw: 0.04524296558782192, dphi_a_sw: -0.04669150437921996, bias: 0.03607477407877477}
      hip_adduction: {phi_a_st: 0.18671701178688932, dphi_a_st: 0.033170024825487754, phi_roll: 0.0010959915826060504, phi_yaw: -0.10078023907819585, phi_add: 0.06913796649805232, dphi_roll: 0.16154624633364698, dphi_yaw: 0.08247727333310877, dphi_add: -0.07258508507799113, bias: 0.20639160889256758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335883515264868, inter_leg: 0.9897123632515236, stance_knee: 1.061175836196764, swing_knee: 0.8421276903816007, stance_ankle: 1.02440479709507, swing_ankle: 1.0131137827498762, hip_adduction: 0.9464337192649291}
    pd_gains:
      upper_body: {kp: 36.87318519835695, kd: 1.0942867564169096}
      inter_leg: {kp: 28.06113308565302, kd: 0.23257979374634816}
      stance_knee: {kp: 39.680858940000874, kd: 1.269515627175713}
      swing_knee: {kp: 2.715159314287355, kd: 0.0824488207902223}
      stance_ankle: {kp: 34.444600473232114, kd: 0.35107618639065424}
      swing_ankle: {kp: 6.811303154736632, kd: 0.44224340294885817}
      hip_adduction: {kp: 15.54638254867131, kd: 1.0223674683609123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05551911284970999, phi_a_st: -0.28024694260518435, dphi_b: -0.007051072817031642, dphi_k_st: 0.08903834397421653, dphi_k_sw: -0.03203541924920904, dphi_a_st: -0.032055136930797784, bias: -0.47073310226675347}
      inter_leg: {phi_t_st: -0.033809740252305265, phi_il: -0.021917435187317043, phi_k_st: 0.054671801496298494, phi_k_sw: -0.21110990340156638, phi_a_st: 0.040625521393069394, dphi_il: -0.21502449913923757, bias: 0.5431237897931311}
      stance_knee: {phi_k_st: -0.022296452261632637, dphi_k_st: 0.07865149999259576, bias: 0.10768608399418925}
      swing_knee: {phi_k_sw: 0.06327769508556089, dphi_k_sw: 0.041591687519918, bias: -0.10793401827269525}
      stance_ankle: {phi_b: -0.06883728359286884, phi_k_st: -0.008565495292538451, phi_a_st: 0.08018776912853057, phi_a_sw: 0.15940518627191425, dphi_t_st: -0.08574518803775366, dphi_il: 0.0008751494574090763, dphi_k_st: -0.008456815493090266, dphi_a_st: -0.00783761430464915, dphi_a_sw: -0.01869126092435351, bias: -0.5765065282550079}
      swing_ankle: {phi_a_sw: 0.052573219435439335, dphi_a_sw: -0.11626219010749383, bias: 0.09560783287255938}
      hip_adduction: {phi_a_st: 0.1746491134456934, dphi_a_st: 0.041183779470415925, phi_roll: 0.001383519697089333, phi_yaw: -0.09729498956555145, phi_add: 0.10142451654288231, dphi_roll: 0.155257008876333, dphi_yaw: 0.10135621932153485, dphi_add: -0.05327846833783456, bias: 0.2111218227672446}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260492472751689, inter_leg: 0.9906614820002588, stance_knee: 1.0063013423984077, swing_knee: 0.8263117084235063, stance_ankle: 1.0281630411931926, swing_ankle: 0.9588502254731572, hip_adduction: 0.9690802246732684}
    pd_gains:
      upper_body: {kp: 36.9259217839902, kd: 1.1097630873541044}
      inter_leg: {kp: 28.038520438531993, kd: 0.23301995204464138}
      stance_knee: {kp: 39.658024301591546, kd: 1.2687612473277652}
      swing_knee: {kp: 2.708358317122758, kd: 0.07713198596886746}
      stance_ankle: {kp: 34.44451815684147, kd: 0.3574781449328813}
      swing_ankle: {kp: 6.8266989138424465, kd: 0.46107604227783744}
      hip_adduction: {kp: 15.53006772588758, kd: 1.019092315751361}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06488599940446495, phi_a_st: -0.2742643670672088, dphi_b: -0.03416140709671825, dphi_k_st: 0.054145492023937244, dphi_k_sw: -0.051777471917958805, dphi_a_st: -0.004613378549804981, bias: -0.4712012327793795}
      inter_leg: {phi_t_st: -0.023446671386696365, phi_il: -0.053666839142314834, phi_k_st: 0.06709614540706745, phi_k_sw: -0.18748093216397774, phi_a_st: 0.05219460421852754, dphi_il: -0.21793477500722291, bias: 0.5299408404754866}
      stance_knee: {phi_k_st: -0.018172059313558468, dphi_k_st: 0.13624045186060801, bias: 0.10131993737072831}
      swing_knee: {phi_k_sw: 0.045297117430069096, dphi_k_sw: 0.030177245937775418, bias: -0.10909266811352773}
      stance_ankle: {phi_b: -0.043143981452565074, phi_k_st: -0.008677948363885898, phi_a_st: 0.06519120751923267, phi_a_sw: 0.13097579356651795, dphi_t_st: -0.08103953513255067, dphi_il: 0.0006899458523918697, dphi_k_st: -0.03351674451853188, dphi_a_st: -0.0570371019159738, dphi_a_sw: -0.008007555432000905, bias: -0.5528817466948136}
      swing_ankle: {phi_a_sw: 0.047870230795607524, dphi_a_sw: -0.08919248922495457, bias: 0.08418555644375346}
      hip_adduction: {phi_a_st: 0.19501574658370782, dphi_a_st: 0.05542705888681966, phi_roll: 0.013051041489802268, phi_yaw: -0.13325013875221076, phi_add: 0.11452167098399488, dphi_roll: 0.13998284541397332, dphi_yaw: 0.0575263186171615, dphi_add: -0.12700895569494777, bias: 0.19398340294446065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8959220217365012, inter_leg: 0.9706488989052284, stance_knee: 1.0543274560254132, swing_knee: 0.8248423558441503, stance_ankle: 1.0147009519972956, swing_ankle: 1.0063854166715929, hip_adduction: 0.9946664543162451}
    pd_gains:
      upper_body: {kp: 36.87108968720323, kd: 1.1137311416334075}
      inter_leg: {kp: 28.04850542879517, kd: 0.22422904348904016}
      stance_knee: {kp: 39.63752778008718, kd: 1.2583423292542832}
      swing_knee: {kp: 2.7272604066669377, kd: 0.05947691122878521}
      stance_ankle: {kp: 34.43364727300802, kd: 0.353660434383067}
      swing_ankle: {kp: 6.820737802671358, kd: 0.444886843842272}
      hip_adduction: {kp: 15.512993792798724, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056902336857701935, phi_a_st: -0.2582387630549724, dphi_b: -0.03232850734439556, dphi_k_st: 0.038627568375860406, dphi_k_sw: -0.03880208578282888, dphi_a_st: -0.011645418646638598, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.05522458544513212, phi_il: -0.035754821513334534, phi_k_st: 0.07059832158341013, phi_k_sw: -0.21140026210043367, phi_a_st: 0.03352450724427069, dphi_il: -0.20846107759250246, bias: 0.541931925515622}
      stance_knee: {phi_k_st: -0.018088561386675278, dphi_k_st: 0.13639835145188361, bias: 0.07792850829885972}
      swing_knee: {phi_k_sw: 0.05263959046904645, dphi_k_sw: 0.03500824635307804, bias: -0.11053185160609388}
      stance_ankle: {phi_b: -0.040625156164918956, phi_k_st: -0.016121205260415272, phi_a_st: 0.05197331828500115, phi_a_sw: 0.13596270425138846, dphi_t_st: -0.0790328271576214, dphi_il: -0.013512191961218068, dphi_k_st: -0.009335975782488015, dphi_a_st: 0.00048401834679756475, dphi_a_sw: 0.0017836130817716921, bias: -0.5727069044724304}
      swing_ankle: {phi_a_sw: 0.04884499698871448, dphi_a_sw: -0.03321183103240759, bias: 0.07389304314277799}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.03746784348639963, phi_roll: -0.0008748774555878385, phi_yaw: -0.10717953889081472, phi_add: 0.09956008383981962, dphi_roll: 0.17524906556133582, dphi_yaw: 0.07401481723004578, dphi_add: -0.16303884212293532, bias: 0.20326663990677685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296536923843423, inter_leg: 1.0024046175267285, stance_knee: 1.0251131458151332, swing_knee: 0.8200396069268849, stance_ankle: 1.026315166841526, swing_ankle: 0.9904887884626015, hip_adduction: 0.9569646067440694}
    pd_gains:
      upper_body: {kp: 36.853895173075415, kd: 1.1123906203136311}
      inter_leg: {kp: 28.063321142008068, kd: 0.20826599307765573}
      stance_knee: {kp: 39.63512482732169, kd: 1.2380081929482296}
      swing_knee: {kp: 2.7201107321676585, kd: 0.06689011837123415}
      stance_ankle: {kp: 34.47988483747031, kd: 0.34309937274889846}
      swing_ankle: {kp: 6.768738893307433, kd: 0.43553119205715385}
      hip_adduction: {kp: 15.508614047443592, kd: 1.040148226211448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06327540301563231, phi_a_st: -0.250692375211947, dphi_b: -0.028529925250765052, dphi_k_st: 0.09325065386822176, dphi_k_sw: -0.04314210474411743, dphi_a_st: -0.011762715444007346, bias: -0.47697849425949085}
      inter_leg: {phi_t_st: -0.040363808331629794, phi_il: -0.014255115771062504, phi_k_st: 0.053302219987775776, phi_k_sw: -0.21775488021437694, phi_a_st: 0.030711349183471372, dphi_il: -0.216195160315522, bias: 0.5277932378173351}
      stance_knee: {phi_k_st: -0.03427748264108305, dphi_k_st: 0.08676198017904659, bias: 0.08234316439454176}
      swing_knee: {phi_k_sw: 0.061470675262664906, dphi_k_sw: 0.002400327794198971, bias: -0.11520536064734932}
      stance_ankle: {phi_b: -0.06140054116423907, phi_k_st: 0.009261377521995904, phi_a_st: 0.08592393163153655, phi_a_sw: 0.12813332471583808, dphi_t_st: -0.07714699624824531, dphi_il: -0.00818376957432288, dphi_k_st: 0.012907434925727046, dphi_a_st: 0.0018278990047737882, dphi_a_sw: -0.0019518887759599735, bias: -0.5587715338886023}
      swing_ankle: {phi_a_sw: 0.027815365129279776, dphi_a_sw: -0.06796729229345813, bias: 0.07213965035705436}
      hip_adduction: {phi_a_st: 0.2018428329541982, dphi_a_st: 0.02115494570648281, phi_roll: 0.009228098887132836, phi_yaw: -0.10300540767874188, phi_add: 0.06324484293164948, dphi_roll: 0.18061877593681708, dphi_yaw: 0.08026333344211851, dphi_add: -0.12586352537988213, bias: 0.21261103022583494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9664558763193105, inter_leg: 0.9145916276058713, stance_knee: 1.0214111138224944, swing_knee: 0.7823602899287377, stance_ankle: 1.0381648942982524, swing_ankle: 1.0086845651041163, hip_adduction: 0.9645922802192652}
    pd_gains:
      upper_body: {kp: 36.87168207531349, kd: 1.106547074802556}
      inter_leg: {kp: 28.05724246064053, kd: 0.19950991821971906}
      stance_knee: {kp: 39.706859443653116, kd: 1.2836762437712463}
      swing_knee: {kp: 2.708977530722447, kd: 0.07308589936857317}
      stance_ankle: {kp: 34.44926697565329, kd: 0.3261966046093059}
      swing_ankle: {kp: 6.793092668470258, kd: 0.4252377785231405}
      hip_adduction: {kp: 15.538873732639557, kd: 1.0404927367326475}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058275507236456636, phi_a_st: -0.258299909920942, dphi_b: -0.02455257215667914, dphi_k_st: 0.06062464517141628, dphi_k_sw: -0.04136869660546112, dphi_a_st: -0.018028741603845506, bias: -0.472285515878231}
      inter_leg: {phi_t_st: -0.026006856470221374, phi_il: -0.01513517573460102, phi_k_st: 0.04535083381705234, phi_k_sw: -0.19623766522226735, phi_a_st: 0.04752633118558239, dphi_il: -0.22895551068815317, bias: 0.5290415410073341}
      stance_knee: {phi_k_st: -0.006584572481503985, dphi_k_st: 0.10096120376925097, bias: 0.09686841841452888}
      swing_knee: {phi_k_sw: 0.03013439560495381, dphi_k_sw: 0.0425320262516319, bias: -0.09547457122054744}
      stance_ankle: {phi_b: -0.05845142159025447, phi_k_st: 0.003560726136335955, phi_a_st: 0.0780427104317671, phi_a_sw: 0.13020032286373573, dphi_t_st: -0.06822516522966439, dphi_il: -0.02535229734253653, dphi_k_st: -0.005349993217791023, dphi_a_st: 0.004823744201939512, dphi_a_sw: 0.0012016877827657636, bias: -0.5707023762015676}
      swing_ankle: {phi_a_sw: 0.06992331799795731, dphi_a_sw: -0.14746160355165927, bias: 0.04267913326784271}
      hip_adduction: {phi_a_st: 0.17867837521072086, dphi_a_st: 0.031917825752475586, phi_roll: -0.0014215494830929747, phi_yaw: -0.10605204649387734, phi_add: 0.09474290566430979, dphi_roll: 0.09981968580198777, dphi_yaw: 0.06318749355207257, dphi_add: -0.1478183466236612, bias: 0.2087520916768369}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9005179035180887, inter_leg: 0.9725358908108233, stance_knee: 1.0082567530940436, swing_knee: 0.8448617141733819, stance_ankle: 1.018743093185637, swing_ankle: 1.0040804893308894, hip_adduction: 0.9570698343270893}
    pd_gains:
      upper_body: {kp: 36.9233688515162, kd: 1.1154618628893906}
      inter_leg: {kp: 28.050675527732302, kd: 0.2311281418816888}
      stance_knee: {kp: 39.634421042626315, kd: 1.300701524755096}
      swing_knee: {kp: 2.7265158440319865, kd: 0.06682685756453582}
      stance_ankle: {kp: 34.47705362567769, kd: 0.3725324434193222}
      swing_ankle: {kp: 6.844329309365566, kd: 0.45510695398075207}
      hip_adduction: {kp: 15.505253681575933, kd: 1.0411780623009905}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07241101495037365, phi_a_st: -0.25957476601837093, dphi_b: -0.030165413222588647, dphi_k_st: 0.04982557980063743, dphi_k_sw: -0.03454123421026396, dphi_a_st: 0.010124386550306523, bias: -0.4501833095028764}
      inter_leg: {phi_t_st: -0.013703702722265813, phi_il: -0.03709871371226584, phi_k_st: 0.06209477061567577, phi_k_sw: -0.1885228347351176, phi_a_st: 0.03239783157006928, dphi_il: -0.21314942072040932, bias: 0.5349714086488546}
      stance_knee: {phi_k_st: -0.01076961748637017, dphi_k_st: 0.09494189456186974, bias: 0.09004640309925668}
      swing_knee: {phi_k_sw: 0.04777000267921688, dphi_k_sw: 0.033258708310729274, bias: -0.10517187242789666}
      stance_ankle: {phi_b: -0.06780477762786564, phi_k_st: -0.00733229515471402, phi_a_st: 0.05893247275358128, phi_a_sw: 0.1389426277967301, dphi_t_st: -0.061961758586232804, dphi_il: -0.012710046179273786, dphi_k_st: -0.003896329751785181, dphi_a_st: -0.01586962463533729, dphi_a_sw: -0.019055417572165115, bias: -0.5576886423186739}
      swing_ankle: {phi_a_sw: 0.03662652332083442, dphi_a_sw: -0.09194336945000692, bias: 0.0793435868877446}
      hip_adduction: {phi_a_st: 0.18746708155732983, dphi_a_st: 0.03851175334101445, phi_roll: 0.001148010812094146, phi_yaw: -0.10739702701565389, phi_add: 0.10386439315461249, dphi_roll: 0.1202974078368388, dphi_yaw: 0.06438966589071071, dphi_add: -0.1306856697179622, bias: 0.21025468304213224}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328273293298532, inter_leg: 0.9857363180709021, stance_knee: 1.0455933613334873, swing_knee: 0.8388238918256815, stance_ankle: 1.0207764314226717, swing_ankle: 1.0169898980636345, hip_adduction: 0.9546675076497639}
    pd_gains:
      upper_body: {kp: 36.880055226812054, kd: 1.092649816546003}
      inter_leg: {kp: 28.076979793947736, kd: 0.23148465829613438}
      stance_knee: {kp: 39.68552357485037, kd: 1.2741414711604782}
      swing_knee: {kp: 2.7160362522652295, kd: 0.07858031549173757}
      stance_ankle: {kp: 34.44435322750793, kd: 0.3458724112337346}
      swing_ankle: {kp: 6.8176717384519865, kd: 0.44129421377678923}
      hip_adduction: {kp: 15.544856416108088, kd: 1.0138152099601547}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045614138777464855, phi_a_st: -0.27200418463660303, dphi_b: -0.007050737540436858, dphi_k_st: 0.08510636178313413, dphi_k_sw: -0.03463522683897073, dphi_a_st: -0.03354767206382295, bias: -0.457036581009457}
      inter_leg: {phi_t_st: -0.03249615443534497, phi_il: -0.01646970557969574, phi_k_st: 0.05166863312619562, phi_k_sw: -0.20399676982529233, phi_a_st: 0.03457243393862452, dphi_il: -0.21651817609626992, bias: 0.5382936420011641}
      stance_knee: {phi_k_st: -0.023368563902079333, dphi_k_st: 0.08781787121169626, bias: 0.10953364359873019}
      swing_knee: {phi_k_sw: 0.06073332390077879, dphi_k_sw: 0.04512810762553051, bias: -0.09791701051277549}
      stance_ankle: {phi_b: -0.06767625705612096, phi_k_st: -0.010518642622186646, phi_a_st: 0.08300069296676345, phi_a_sw: 0.16127567299550202, dphi_t_st: -0.07035398286696623, dphi_il: -0.0004702908560908622, dphi_k_st: -9.721036940993572e-05, dphi_a_st: -0.00661852141172011, dphi_a_sw: -0.009630066801963029, bias: -0.576318119103845}
      swing_ankle: {phi_a_sw: 0.048939379266069415, dphi_a_sw: -0.11281132286477222, bias: 0.09692973055646086}
      hip_adduction: {phi_a_st: 0.18369749454552317, dphi_a_st: 0.02308099905177502, phi_roll: 0.0016751243392817234, phi_yaw: -0.10520735654787457, phi_add: 0.1058824698220489, dphi_roll: 0.1504115555576914, dphi_yaw: 0.09895099401416056, dphi_add: -0.05575084595603994, bias: 0.2058460376151623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235991417547932, inter_leg: 0.9940405625413123, stance_knee: 1.0165461646943452, swing_knee: 0.8352134631702454, stance_ankle: 1.04045674815404, swing_ankle: 0.9822784526921686, hip_adduction: 0.9635793413665747}
    pd_gains:
      upper_body: {kp: 36.86059409824442, kd: 1.1136081385353511}
      inter_leg: {kp: 28.03088295164313, kd: 0.22461782649319625}
      stance_knee: {kp: 39.63372154536656, kd: 1.230634495903266}
      swing_knee: {kp: 2.725300831059854, kd: 0.07077704778391442}
      stance_ankle: {kp: 34.45096580845369, kd: 0.3542299426239215}
      swing_ankle: {kp: 6.8093227677879415, kd: 0.4433341581410305}
      hip_adduction: {kp: 15.544397134580281, kd: 1.0322225677667813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07053357034406608, phi_a_st: -0.24143387173095074, dphi_b: -0.01856256664215407, dphi_k_st: 0.0800183042826309, dphi_k_sw: -0.047273296576703726, dphi_a_st: -0.019761573736938494, bias: -0.48531019563559763}
      inter_leg: {phi_t_st: -0.02789887857735976, phi_il: -0.030120286672554685, phi_k_st: 0.07844354043190649, phi_k_sw: -0.22450771940535497, phi_a_st: 0.03918932913098463, dphi_il: -0.2278710823666698, bias: 0.5438081862578374}
      stance_knee: {phi_k_st: -0.029598087720700612, dphi_k_st: 0.0811733341103536, bias: 0.11968330519125493}
      swing_knee: {phi_k_sw: 0.051803641963909755, dphi_k_sw: 0.0374679686490989, bias: -0.10783274022766215}
      stance_ankle: {phi_b: -0.060763689511727316, phi_k_st: -0.01192429245011612, phi_a_st: 0.08348058216208065, phi_a_sw: 0.11024472037177574, dphi_t_st: -0.06051574231262336, dphi_il: -0.006702008800741028, dphi_k_st: -0.03374256304064045, dphi_a_st: -0.0525266505253168, dphi_a_sw: 0.0017387631864624982, bias: -0.5456336140944349}
      swing_ankle: {phi_a_sw: 0.06693191577994989, dphi_a_sw: -0.06609553397590812, bias: 0.08902727131344818}
      hip_adduction: {phi_a_st: 0.19257148408254454, dphi_a_st: 0.014294191323415351, phi_roll: -0.0093229165620145, phi_yaw: -0.10939410389511801, phi_add: 0.10262896408730304, dphi_roll: 0.13726263755240722, dphi_yaw: 0.08530842285973576, dphi_add: -0.1226768331358054, bias: 0.2192336743724488}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294575510105734, inter_leg: 0.9774708322916641, stance_knee: 1.007389913178906, swing_knee: 0.8402035242045969, stance_ankle: 1.0438530254063587, swing_ankle: 0.9858721460464641, hip_adduction: 0.961657280880157}
    pd_gains:
      upper_body: {kp: 36.85958523874245, kd: 1.1005645126938188}
      inter_leg: {kp: 28.032432207883335, kd: 0.22807842474073858}
      stance_knee: {kp: 39.6829443053551, kd: 1.2381427574421913}
      swing_knee: {kp: 2.724372820315716, kd: 0.07958453785288386}
      stance_ankle: {kp: 34.44845567805491, kd: 0.3516728110053186}
      swing_ankle: {kp: 6.807211785084571, kd: 0.428930487934628}
      hip_adduction: {kp: 15.544673156162574, kd: 1.0280179229673534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05651500591967795, phi_a_st: -0.25293200621144896, dphi_b: -0.015267320768639403, dphi_k_st: 0.028841351382270175, dphi_k_sw: -0.028804428910719364, dphi_a_st: -0.003969187509358051, bias: -0.45983500495978474}
      inter_leg: {phi_t_st: -0.03001540420468305, phi_il: -0.03238724998893329, phi_k_st: 0.07743243980392546, phi_k_sw: -0.22995839291771392, phi_a_st: 0.024259304902054937, dphi_il: -0.22469164593091365, bias: 0.5264512229755728}
      stance_knee: {phi_k_st: -0.03346521074752777, dphi_k_st: 0.08102100653506353, bias: 0.0980341372908154}
      swing_knee: {phi_k_sw: 0.04667221955664757, dphi_k_sw: 0.046265837879362975, bias: -0.10837227375796729}
      stance_ankle: {phi_b: -0.044508519663331345, phi_k_st: -0.014048873130091085, phi_a_st: 0.06971693572767813, phi_a_sw: 0.1093541450164066, dphi_t_st: -0.07334911411650274, dphi_il: -0.008383614805864685, dphi_k_st: 0.0007237344911096799, dphi_a_st: -0.04937469089702866, dphi_a_sw: 0.006306263014793469, bias: -0.5350096949301579}
      swing_ankle: {phi_a_sw: 0.06949268391053073, dphi_a_sw: -0.06642634441593323, bias: 0.07972873197570633}
      hip_adduction: {phi_a_st: 0.18651212157160163, dphi_a_st: 0.021266420395116323, phi_roll: -0.020770639353351307, phi_yaw: -0.10588732437480096, phi_add: 0.0791758655551286, dphi_roll: 0.15850091550243625, dphi_yaw: 0.08507465140838974, dphi_add: -0.12423320635457885, bias: 0.22535478579306106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9099014477246302, inter_leg: 1.008676842704916, stance_knee: 1.0317848835278394, swing_knee: 0.824481308177671, stance_ankle: 1.0720925098921685, swing_ankle: 0.970626269769571, hip_adduction: 0.9538211456390959}
    pd_gains:
      upper_body: {kp: 36.85406657154999, kd: 1.0915013422102628}
      inter_leg: {kp: 28.055664997069222, kd: 0.22645501720428177}
      stance_knee: {kp: 39.68229371717534, kd: 1.2417021733027926}
      swing_knee: {kp: 2.6861569719539538, kd: 0.056390688895849465}
      stance_ankle: {kp: 34.43690616371196, kd: 0.3867027397296721}
      swing_ankle: {kp: 6.782848628751815, kd: 0.4387760111689672}
      hip_adduction: {kp: 15.516933139356816, kd: 1.0170220340163696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053903868553470034, phi_a_st: -0.25243359047573416, dphi_b: -0.025938489882045244, dphi_k_st: 0.035028749516220134, dphi_k_sw: -0.05376687833376861, dphi_a_st: -0.012555117463240003, bias: -0.4698987405852192}
      inter_leg: {phi_t_st: -0.022317029793970405, phi_il: -0.011809940423688622, phi_k_st: 0.036716575569709434, phi_k_sw: -0.2204512975042478, phi_a_st: 0.03704996316169375, dphi_il: -0.22307137523473983, bias: 0.5218385667434229}
      stance_knee: {phi_k_st: -0.010309000555945233, dphi_k_st: 0.08529183643021836, bias: 0.086979905573321}
      swing_knee: {phi_k_sw: 0.10085654937598261, dphi_k_sw: 0.04810309259054527, bias: -0.11862323044446892}
      stance_ankle: {phi_b: -0.0478813987620993, phi_k_st: 0.017388999018014186, phi_a_st: 0.04487743615694242, phi_a_sw: 0.12652439679569766, dphi_t_st: -0.0870507139759228, dphi_il: -0.018200566467153702, dphi_k_st: 0.022766567890135262, dphi_a_st: -0.0066926742263929955, dphi_a_sw: -0.009250424496062143, bias: -0.5663058694002718}
      swing_ankle: {phi_a_sw: 0.03076214902817029, dphi_a_sw: -0.09993737763686028, bias: 0.10873004071733272}
      hip_adduction: {phi_a_st: 0.18907660978393157, dphi_a_st: 0.04064410694460109, phi_roll: -0.009922378790074536, phi_yaw: -0.09199570370803663, phi_add: 0.05591135137230052, dphi_roll: 0.1562016445646143, dphi_yaw: 0.08654925243775599, dphi_add: -0.12670256447723624, bias: 0.21276093642281835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238525714867022, inter_leg: 0.9792406734939026, stance_knee: 1.0050245695815383, swing_knee: 0.8289201437489156, stance_ankle: 1.0142848644756925, swing_ankle: 0.9521048991206722, hip_adduction: 0.9759007984830302}
    pd_gains:
      upper_body: {kp: 36.88058680399672, kd: 1.1118239832345052}
      inter_leg: {kp: 28.03065283856223, kd: 0.21427197748488463}
      stance_knee: {kp: 39.64080793100512, kd: 1.2690088277220566}
      swing_knee: {kp: 2.7073343395183134, kd: 0.07477901836612326}
      stance_ankle: {kp: 34.43547176878327, kd: 0.3236091342044006}
      swing_ankle: {kp: 6.8267459155567805, kd: 0.4424936070990526}
      hip_adduction: {kp: 15.50575830757708, kd: 1.02525644742545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048678825816281586, phi_a_st: -0.2257796203610597, dphi_b: 0.001817551590924357, dphi_k_st: 0.08610129606453705, dphi_k_sw: -0.05128817333491985, dphi_a_st: -0.013809817936380944, bias: -0.4843815955232036}
      inter_leg: {phi_t_st: -0.022193987637684227, phi_il: -0.03752029446376833, phi_k_st: 0.043271955148725484, phi_k_sw: -0.1906265596265359, phi_a_st: 0.026653165324924063, dphi_il: -0.21306705469117931, bias: 0.5284630318629784}
      stance_knee: {phi_k_st: -0.002946018898966534, dphi_k_st: 0.09360809961642316, bias: 0.1210399682019792}
      swing_knee: {phi_k_sw: 0.059906252695053896, dphi_k_sw: 0.044901576666471765, bias: -0.130111100219791}
      stance_ankle: {phi_b: -0.062326752941233216, phi_k_st: 0.010447540010603683, phi_a_st: 0.0866811161176704, phi_a_sw: 0.11119546392180593, dphi_t_st: -0.06424018984128455, dphi_il: -0.008179335088200197, dphi_k_st: -0.03540879704177875, dphi_a_st: -0.04386979131321156, dphi_a_sw: -0.008716776165873324, bias: -0.5754160072358364}
      swing_ankle: {phi_a_sw: 0.036120864923604265, dphi_a_sw: -0.09123951439324884, bias: 0.10326018439939291}
      hip_adduction: {phi_a_st: 0.2079017821804465, dphi_a_st: 0.03926200778771245, phi_roll: 0.012404683390088453, phi_yaw: -0.11296499056147148, phi_add: 0.10504550505595532, dphi_roll: 0.13227568600920947, dphi_yaw: 0.07526061156267375, dphi_add: -0.09358359602239052, bias: 0.2222616355595731}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371383739185226, inter_leg: 1.0005506042345207, stance_knee: 1.0216999556860846, swing_knee: 0.8200646661151731, stance_ankle: 1.0211209124638057, swing_ankle: 0.9992380741583651, hip_adduction: 0.958724732766531}
    pd_gains:
      upper_body: {kp: 36.855749248831025, kd: 1.0994767933087959}
      inter_leg: {kp: 28.05962268964238, kd: 0.22133088921010127}
      stance_knee: {kp: 39.630000872618105, kd: 1.261296034643539}
      swing_knee: {kp: 2.7114099960320526, kd: 0.08208390395376483}
      stance_ankle: {kp: 34.47917960400005, kd: 0.3430717491093457}
      swing_ankle: {kp: 6.8339135800179225, kd: 0.4302733222283175}
      hip_adduction: {kp: 15.515299380247066, kd: 1.042721538188475}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05784821336698115, phi_a_st: -0.2716818167160669, dphi_b: -0.014862615022432675, dphi_k_st: 0.03457422610606158, dphi_k_sw: -0.04750384781535786, dphi_a_st: 0.004416994486933776, bias: -0.47111746167690377}
      inter_leg: {phi_t_st: -0.02172449152762579, phi_il: -0.01889405535312983, phi_k_st: 0.041883523363448666, phi_k_sw: -0.19584427337255086, phi_a_st: 0.02412587333406777, dphi_il: -0.19814422593427655, bias: 0.5326056462144725}
      stance_knee: {phi_k_st: -0.02857671589389141, dphi_k_st: 0.08602101210165997, bias: 0.08124534795014372}
      swing_knee: {phi_k_sw: 0.0626317719849084, dphi_k_sw: 0.05684996049243225, bias: -0.11325311130725665}
      stance_ankle: {phi_b: -0.03976449982910797, phi_k_st: -0.003925408603409642, phi_a_st: 0.07365376976862076, phi_a_sw: 0.09402791937285308, dphi_t_st: -0.08820562512965884, dphi_il: -0.006237078754559588, dphi_k_st: -0.04265684682618144, dphi_a_st: -0.021734392216237686, dphi_a_sw: -0.007349603918290236, bias: -0.5891619742786194}
      swing_ankle: {phi_a_sw: 0.051338509990686336, dphi_a_sw: -0.03573217048815006, bias: 0.11430000654062698}
      hip_adduction: {phi_a_st: 0.19461365727532315, dphi_a_st: 0.03953965609842994, phi_roll: 0.016021574048619848, phi_yaw: -0.09279791362811442, phi_add: 0.0742217499186879, dphi_roll: 0.1677406100192338, dphi_yaw: 0.09225808346259565, dphi_add: -0.13641121354305, bias: 0.2178482519382325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281562263415043, inter_leg: 0.9811734122486458, stance_knee: 1.0608855205669347, swing_knee: 0.8319146879008362, stance_ankle: 1.0686579697584178, swing_ankle: 1.0089213735882838, hip_adduction: 0.9840008427052817}
    pd_gains:
      upper_body: {kp: 36.87392492392429, kd: 1.10830838400206}
      inter_leg: {kp: 28.05213857862154, kd: 0.21275918548748698}
      stance_knee: {kp: 39.6530676235486, kd: 1.2567608519569335}
      swing_knee: {kp: 2.717314027458758, kd: 0.06187913124018006}
      stance_ankle: {kp: 34.44161996823783, kd: 0.3428304258243328}
      swing_ankle: {kp: 6.78057081460835, kd: 0.43584291693683547}
      hip_adduction: {kp: 15.529037625387192, kd: 1.0289071374254355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06012902799602647, phi_a_st: -0.2520953691795054, dphi_b: -0.032697872356665776, dphi_k_st: 0.0915327584707597, dphi_k_sw: -0.03753790061490949, dphi_a_st: -0.035436289728415823, bias: -0.4794125974494054}
      inter_leg: {phi_t_st: -0.0326832505112544, phi_il: -0.012804643513815639, phi_k_st: 0.0716136018332258, phi_k_sw: -0.2273267507999153, phi_a_st: 0.03302213838712276, dphi_il: -0.23999804466647606, bias: 0.5221116887436925}
      stance_knee: {phi_k_st: -0.02153225475172134, dphi_k_st: 0.07760425150753972, bias: 0.10435117998035556}
      swing_knee: {phi_k_sw: 0.09186993330027902, dphi_k_sw: 0.018099901167523438, bias: -0.12463562476381751}
      stance_ankle: {phi_b: -0.0610286524651243, phi_k_st: -0.011698887749881816, phi_a_st: 0.030656007029472153, phi_a_sw: 0.15746005450199385, dphi_t_st: -0.068321158008421, dphi_il: 0.011414918832469968, dphi_k_st: 0.023825687445692807, dphi_a_st: -0.006620787049217689, dphi_a_sw: -0.00016770169342316386, bias: -0.5547847779609857}
      swing_ankle: {phi_a_sw: 0.06032615407232557, dphi_a_sw: -0.08348936487404021, bias: 0.06375901635669938}
      hip_adduction: {phi_a_st: 0.20062914707971166, dphi_a_st: 0.030827293952560345, phi_roll: -0.0062066320791442815, phi_yaw: -0.10349197291646937, phi_add: 0.1041683050092566, dphi_roll: 0.17899580621748937, dphi_yaw: 0.07177338530069306, dphi_add: -0.12810452210212328, bias: 0.2226480489378695}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9365874611453198, inter_leg: 1.016240048763985, stance_knee: 1.0182131120274878, swing_knee: 0.8128197802642356, stance_ankle: 1.0195828670533245, swing_ankle: 0.9978015533047102, hip_adduction: 0.9608335387084068}
    pd_gains:
      upper_body: {kp: 36.85625672465003, kd: 1.108820478569994}
      inter_leg: {kp: 28.04850542879517, kd: 0.21514057773365444}
      stance_knee: {kp: 39.64622552379527, kd: 1.2632343467551963}
      swing_knee: {kp: 2.7272604066669377, kd: 0.060745078087533474}
      stance_ankle: {kp: 34.45473197111582, kd: 0.3674324999282033}
      swing_ankle: {kp: 6.773511227311719, kd: 0.47506331102120264}
      hip_adduction: {kp: 15.504889222744499, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06141470260886303, phi_a_st: -0.2582387630549724, dphi_b: -0.018578186521166773, dphi_k_st: 0.06461335411655289, dphi_k_sw: -0.03880208578282888, dphi_a_st: -0.015202527820215547, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.05522458544513212, phi_il: -0.035754821513334534, phi_k_st: 0.047171397689743495, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03989452342915574, dphi_il: -0.20846107759250246, bias: 0.5305968800832406}
      stance_knee: {phi_k_st: -0.019385280796023356, dphi_k_st: 0.0879004732315258, bias: 0.08805210440641138}
      swing_knee: {phi_k_sw: 0.06275772745478994, dphi_k_sw: 0.014872135198508963, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.05954883566275083, phi_k_st: -0.016121205260415272, phi_a_st: 0.07910956856815964, phi_a_sw: 0.15542867795646284, dphi_t_st: -0.06918264348726474, dphi_il: -0.018229702749474053, dphi_k_st: 0.008312628428898633, dphi_a_st: -0.006052854095206723, dphi_a_sw: 0.0003232055912323105, bias: -0.5557929661266656}
      swing_ankle: {phi_a_sw: 0.05552554340819321, dphi_a_sw: -0.13698597955466127, bias: 0.07028196408217943}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.03746784348639963, phi_roll: -0.007672973129123723, phi_yaw: -0.10272457596887483, phi_add: 0.09956008383981962, dphi_roll: 0.1773810399724953, dphi_yaw: 0.0959117308971457, dphi_add: -0.12686422417283977, bias: 0.20326663990677685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8976268303371577, inter_leg: 0.9734494001316932, stance_knee: 1.005454469457241, swing_knee: 0.8213260100629567, stance_ankle: 1.02048710283694, swing_ankle: 1.0113511856671593, hip_adduction: 0.9866194352111749}
    pd_gains:
      upper_body: {kp: 36.86307355262928, kd: 1.1033512585848855}
      inter_leg: {kp: 28.055858375892516, kd: 0.23209616869916777}
      stance_knee: {kp: 39.63657841290953, kd: 1.2530565622488155}
      swing_knee: {kp: 2.7337708307747377, kd: 0.05870491374635317}
      stance_ankle: {kp: 34.45800597331008, kd: 0.368279476400608}
      swing_ankle: {kp: 6.800052847338316, kd: 0.41556335973600267}
      hip_adduction: {kp: 15.520136218128899, kd: 1.073077716682926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04380407537992051, phi_a_st: -0.2194112615260961, dphi_b: -0.039064755040452676, dphi_k_st: 0.06646010598030755, dphi_k_sw: -0.04661349557959025, dphi_a_st: -0.013431268140728123, bias: -0.46734438817289337}
      inter_leg: {phi_t_st: -0.048403765742126924, phi_il: -0.026873797293682635, phi_k_st: 0.0699212416356369, phi_k_sw: -0.18917250388223966, phi_a_st: 0.041672527466270905, dphi_il: -0.2037712524801145, bias: 0.5312715433428948}
      stance_knee: {phi_k_st: -0.016831333604904252, dphi_k_st: 0.11277763401348145, bias: 0.08867723358250304}
      swing_knee: {phi_k_sw: 0.06870712792186284, dphi_k_sw: 0.03256183087501901, bias: -0.11696790642777101}
      stance_ankle: {phi_b: -0.06180856701575582, phi_k_st: 0.015647587571590314, phi_a_st: 0.050947096761807566, phi_a_sw: 0.10664942825489167, dphi_t_st: -0.06181807439131679, dphi_il: -0.009262872242763747, dphi_k_st: -0.01849599198131844, dphi_a_st: -0.020237258106330657, dphi_a_sw: 0.003832186690407673, bias: -0.530928710682333}
      swing_ankle: {phi_a_sw: 0.04137523429470888, dphi_a_sw: -0.09652462949064003, bias: 0.03546919603519697}
      hip_adduction: {phi_a_st: 0.1760178563236627, dphi_a_st: 0.02064723065790938, phi_roll: 0.004082726309274356, phi_yaw: -0.12359757492414282, phi_add: 0.09680598831956888, dphi_roll: 0.17554256229591025, dphi_yaw: 0.09485284677583168, dphi_add: -0.06324000508663039, bias: 0.215313401986586}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465955474400074, inter_leg: 0.9724978214241176, stance_knee: 1.0288641190516115, swing_knee: 0.837049214103521, stance_ankle: 1.022868508227993, swing_ankle: 1.0153900671282143, hip_adduction: 0.99491512748398}
    pd_gains:
      upper_body: {kp: 36.86269070864825, kd: 1.076508981053138}
      inter_leg: {kp: 28.04636010770204, kd: 0.2169732851686356}
      stance_knee: {kp: 39.6801553272783, kd: 1.236945586900354}
      swing_knee: {kp: 2.6757346263008985, kd: 0.08275595243720708}
      stance_ankle: {kp: 34.46745659224052, kd: 0.34646343203548524}
      swing_ankle: {kp: 6.811741954910594, kd: 0.4388311094204515}
      hip_adduction: {kp: 15.523886070781677, kd: 1.067237563187876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06990670378774573, phi_a_st: -0.22180433645280934, dphi_b: -0.04016828417949507, dphi_k_st: 0.05054594760471005, dphi_k_sw: -0.030469455608839135, dphi_a_st: -0.030947284341998702, bias: -0.47172359690676235}
      inter_leg: {phi_t_st: -0.02006270817864251, phi_il: -0.012048360838188502, phi_k_st: 0.052917739379014596, phi_k_sw: -0.20167767773816522, phi_a_st: 0.012483298086199583, dphi_il: -0.2300401314624783, bias: 0.5389441923248133}
      stance_knee: {phi_k_st: -0.00741320311693997, dphi_k_st: 0.10523751572328967, bias: 0.08679007820887447}
      swing_knee: {phi_k_sw: 0.03589511978039618, dphi_k_sw: 0.03866393271018789, bias: -0.1151074809353483}
      stance_ankle: {phi_b: -0.06770160211960224, phi_k_st: -0.009704122104743064, phi_a_st: 0.060394404915884416, phi_a_sw: 0.18048673672337118, dphi_t_st: -0.059940369215840124, dphi_il: 0.0012564917366725036, dphi_k_st: 0.007997994322576418, dphi_a_st: -0.04406437622357851, dphi_a_sw: 0.005174640411888541, bias: -0.5787630981008621}
      swing_ankle: {phi_a_sw: 0.042716041200182624, dphi_a_sw: -0.11151443652639953, bias: 0.0649564353614}
      hip_adduction: {phi_a_st: 0.18455368981386083, dphi_a_st: 0.06427641192224982, phi_roll: 0.0017950012123105995, phi_yaw: -0.09579964060551377, phi_add: 0.06133614048278475, dphi_roll: 0.15272326005694334, dphi_yaw: 0.07464554583745359, dphi_add: -0.08032940665187428, bias: 0.2201554615244592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9237130178261548, inter_leg: 1.0308699644050021, stance_knee: 1.0162268420162721, swing_knee: 0.8113007775893917, stance_ankle: 1.0149509171954787, swing_ankle: 1.0020763735610159, hip_adduction: 1.0173906908960768}
    pd_gains:
      upper_body: {kp: 36.87664910923142, kd: 1.1023979045023804}
      inter_leg: {kp: 28.06637376996639, kd: 0.21428481325558751}
      stance_knee: {kp: 39.64971229312713, kd: 1.2439110036947962}
      swing_knee: {kp: 2.725599933172983, kd: 0.09021114301337368}
      stance_ankle: {kp: 34.43591003756439, kd: 0.3688669039724303}
      swing_ankle: {kp: 6.839855243667946, kd: 0.46429476005704734}
      hip_adduction: {kp: 15.506248044141827, kd: 1.0254803989387082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06106929973804156, phi_a_st: -0.2650806662063346, dphi_b: -0.016916124520252998, dphi_k_st: 0.05332269267365709, dphi_k_sw: -0.02576335828317349, dphi_a_st: -0.01796723717242781, bias: -0.47941394631276685}
      inter_leg: {phi_t_st: -0.030543485659801927, phi_il: -0.0029832645779441953, phi_k_st: 0.04630981927395636, phi_k_sw: -0.20256118185128125, phi_a_st: 0.03568487283028834, dphi_il: -0.1903817581934019, bias: 0.525947184630715}
      stance_knee: {phi_k_st: -0.0211748568086178, dphi_k_st: 0.08855330112105765, bias: 0.10870195148863726}
      swing_knee: {phi_k_sw: 0.0680593216881195, dphi_k_sw: 0.054969958254357874, bias: -0.09081933017171723}
      stance_ankle: {phi_b: -0.04209030903069143, phi_k_st: -0.01858091370147965, phi_a_st: 0.06604638148751416, phi_a_sw: 0.12354350466835975, dphi_t_st: -0.07223520691245963, dphi_il: -0.01715183034887196, dphi_k_st: 0.00775140723846233, dphi_a_st: -0.038691801723952986, dphi_a_sw: 0.002975593831357528, bias: -0.5548200017178424}
      swing_ankle: {phi_a_sw: 0.0586593098709787, dphi_a_sw: -0.09901969814713599, bias: 0.09352512317429311}
      hip_adduction: {phi_a_st: 0.19776115075990738, dphi_a_st: 0.03372409177795532, phi_roll: -0.003917626796172657, phi_yaw: -0.08366023057592574, phi_add: 0.07561559285562594, dphi_roll: 0.170951483071256, dphi_yaw: 0.06856774530828029, dphi_add: -0.12230235488904104, bias: 0.2229593758165026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243047720066659, inter_leg: 0.9852652237119378, stance_knee: 1.0310962952082308, swing_knee: 0.832425909307, stance_ankle: 1.0697567267043555, swing_ankle: 0.9979002007881902, hip_adduction: 0.9863184616441693}
    pd_gains:
      upper_body: {kp: 36.87406731737109, kd: 1.1099338298325208}
      inter_leg: {kp: 28.05560101660119, kd: 0.2204094926292109}
      stance_knee: {kp: 39.69932995014436, kd: 1.247194430064329}
      swing_knee: {kp: 2.694809287599289, kd: 0.060232517495275854}
      stance_ankle: {kp: 34.448716671779394, kd: 0.36631370380402956}
      swing_ankle: {kp: 6.8094715820403735, kd: 0.44748781893798306}
      hip_adduction: {kp: 15.544007254377057, kd: 1.0725296175625252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06954625939280919, phi_a_st: -0.27093356394683765, dphi_b: -0.026557952167082226, dphi_k_st: 0.03976998274417366, dphi_k_sw: -0.049545778457590665, dphi_a_st: -0.005067201672964936, bias: -0.46637078348629796}
      inter_leg: {phi_t_st: -0.00926637724879024, phi_il: -0.01670164736517815, phi_k_st: 0.08157368310833508, phi_k_sw: -0.2113966179947337, phi_a_st: 0.032384429088044335, dphi_il: -0.21224805714848546, bias: 0.5307616292778573}
      stance_knee: {phi_k_st: 0.00017769048287446035, dphi_k_st: 0.11813494417259146, bias: 0.07861439465885262}
      swing_knee: {phi_k_sw: 0.05975690902304905, dphi_k_sw: 0.03865766142707353, bias: -0.10989398464050365}
      stance_ankle: {phi_b: -0.05302924756566213, phi_k_st: -0.014395517639580947, phi_a_st: 0.04300626257960013, phi_a_sw: 0.13324013748513847, dphi_t_st: -0.07180649292365598, dphi_il: 0.0013901022107641917, dphi_k_st: 0.02960545854892372, dphi_a_st: -0.02146964648301053, dphi_a_sw: -0.009175144788034282, bias: -0.5676017446209202}
      swing_ankle: {phi_a_sw: 0.03276794780221713, dphi_a_sw: -0.10411207514237532, bias: 0.09209441339249806}
      hip_adduction: {phi_a_st: 0.18556469109378249, dphi_a_st: 0.052972525621303446, phi_roll: -0.00010212987457479134, phi_yaw: -0.09740931283420871, phi_add: 0.10850323034076081, dphi_roll: 0.14265927073787488, dphi_yaw: 0.07766893194930687, dphi_add: -0.051193073599082733, bias: 0.20471512607552134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9103896787127697, inter_leg: 0.9552367680856588, stance_knee: 1.0022187853393092, swing_knee: 0.8236343786614425, stance_ankle: 1.0247892941900638, swing_ankle: 1.0125236886768987, hip_adduction: 0.9562115233311527}
    pd_gains:
      upper_body: {kp: 36.85926363209473, kd: 1.0981271103244026}
      inter_leg: {kp: 28.056557320386244, kd: 0.2290845291187225}
      stance_knee: {kp: 39.64609207955736, kd: 1.2450236449096497}
      swing_knee: {kp: 2.7248985816017854, kd: 0.053672850140610844}
      stance_ankle: {kp: 34.45811810269091, kd: 0.36350747033021397}
      swing_ankle: {kp: 6.8316871416528375, kd: 0.43355363470432856}
      hip_adduction: {kp: 15.533020532927063, kd: 1.044775751706539}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04342736955378327, phi_a_st: -0.24360871042518337, dphi_b: -0.02884701400291012, dphi_k_st: 0.06863997444132544, dphi_k_sw: -0.04983868626237015, dphi_a_st: -0.010624577584236317, bias: -0.46280376001562895}
      inter_leg: {phi_t_st: -0.03561503770245429, phi_il: -0.024335493938774714, phi_k_st: 0.05196426899241567, phi_k_sw: -0.19296633240664737, phi_a_st: 0.03256888314603206, dphi_il: -0.2062212679053306, bias: 0.5345316946716844}
      stance_knee: {phi_k_st: -0.04082359754711493, dphi_k_st: 0.1289481306281697, bias: 0.09578134078756737}
      swing_knee: {phi_k_sw: 0.0633765463053869, dphi_k_sw: 0.05214159800708002, bias: -0.11176674234855426}
      stance_ankle: {phi_b: -0.06002166090596204, phi_k_st: 0.008619098103046861, phi_a_st: 0.053124249996504704, phi_a_sw: 0.11752058972585051, dphi_t_st: -0.07134124687973951, dphi_il: -0.0010011314777773482, dphi_k_st: -0.02865090427802816, dphi_a_st: -0.04849278455195936, dphi_a_sw: 0.003312648889994248, bias: -0.5415843386849456}
      swing_ankle: {phi_a_sw: 0.02952634911091713, dphi_a_sw: -0.026925138603498586, bias: 0.07161707780822339}
      hip_adduction: {phi_a_st: 0.1945153707003773, dphi_a_st: 0.030465772000953774, phi_roll: 0.005929640336076952, phi_yaw: -0.11846088798266294, phi_add: 0.10923531341137406, dphi_roll: 0.18807818114307076, dphi_yaw: 0.10709918237124436, dphi_add: -0.15386337786099197, bias: 0.21969195419902987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8959220217365012, inter_leg: 0.9706488989052284, stance_knee: 1.0543274560254132, swing_knee: 0.8248423558441503, stance_ankle: 1.0147009519972956, swing_ankle: 1.0068036888092813, hip_adduction: 0.9946664543162451}
    pd_gains:
      upper_body: {kp: 36.876714482075954, kd: 1.096776886557945}
      inter_leg: {kp: 28.04938385840963, kd: 0.22778786702664333}
      stance_knee: {kp: 39.689125049537246, kd: 1.254876454248821}
      swing_knee: {kp: 2.7206303708527546, kd: 0.05947691122878521}
      stance_ankle: {kp: 34.43364727300802, kd: 0.353660434383067}
      swing_ankle: {kp: 6.820737802671358, kd: 0.4672839893619818}
      hip_adduction: {kp: 15.503441416401667, kd: 1.0261718601518637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056902336857701935, phi_a_st: -0.21333872811088295, dphi_b: -0.03232850734439556, dphi_k_st: 0.038627568375860406, dphi_k_sw: -0.04190150800833174, dphi_a_st: -0.0334062851283651, bias: -0.4625412473621432}
      inter_leg: {phi_t_st: -0.011502015519939022, phi_il: -0.018885956779172874, phi_k_st: 0.07059832158341013, phi_k_sw: -0.21140026210043367, phi_a_st: 0.04020775385548667, dphi_il: -0.21572775501585106, bias: 0.541931925515622}
      stance_knee: {phi_k_st: -0.018088561386675278, dphi_k_st: 0.10920535602221254, bias: 0.07792850829885972}
      swing_knee: {phi_k_sw: 0.09995629404240465, dphi_k_sw: 0.03500824635307804, bias: -0.11053185160609388}
      stance_ankle: {phi_b: -0.07005085095466297, phi_k_st: -0.005117525973885807, phi_a_st: 0.05197331828500115, phi_a_sw: 0.1566339320077122, dphi_t_st: -0.0790328271576214, dphi_il: -0.0025253473622598964, dphi_k_st: -0.009335975782488015, dphi_a_st: 0.00048401834679756475, dphi_a_sw: 0.0017836130817716921, bias: -0.5727069044724304}
      swing_ankle: {phi_a_sw: 0.04884499698871448, dphi_a_sw: -0.03321183103240759, bias: 0.07704442937922501}
      hip_adduction: {phi_a_st: 0.2081222804955289, dphi_a_st: 0.029638196474943788, phi_roll: -0.0008748774555878385, phi_yaw: -0.09914883329539631, phi_add: 0.09682682662365612, dphi_roll: 0.15340543554839117, dphi_yaw: 0.07401481723004578, dphi_add: -0.058663191419843226, bias: 0.2065063687237222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330127476455632, inter_leg: 0.9729838736152084, stance_knee: 1.0534135986927693, swing_knee: 0.8370041448099462, stance_ankle: 1.0238677158342235, swing_ankle: 1.014578281955175, hip_adduction: 1.004886038936191}
    pd_gains:
      upper_body: {kp: 36.91878749683413, kd: 1.0943975037582938}
      inter_leg: {kp: 28.03808930447615, kd: 0.22794590041577567}
      stance_knee: {kp: 39.686515409698494, kd: 1.2911405925183042}
      swing_knee: {kp: 2.7034657759328287, kd: 0.07132661609557224}
      stance_ankle: {kp: 34.48129570436248, kd: 0.37309342305238374}
      swing_ankle: {kp: 6.808861978973736, kd: 0.4555990782724443}
      hip_adduction: {kp: 15.550127566425113, kd: 1.043451045791367}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050102384912756315, phi_a_st: -0.27730856308026647, dphi_b: 0.000563252970836673, dphi_k_st: 0.04311755664198372, dphi_k_sw: -0.03517342863654639, dphi_a_st: 0.0035801795995404504, bias: -0.4496520487165043}
      inter_leg: {phi_t_st: -0.013953070739773407, phi_il: -0.038883307283569785, phi_k_st: 0.06497568644227975, phi_k_sw: -0.20341437463532408, phi_a_st: 0.03622799143892247, dphi_il: -0.22093865742775606, bias: 0.5388990501009359}
      stance_knee: {phi_k_st: -0.021128742733374208, dphi_k_st: 0.084397909666141, bias: 0.08632834607137267}
      swing_knee: {phi_k_sw: 0.06047419393916587, dphi_k_sw: 0.0370939017306217, bias: -0.1069517292366017}
      stance_ankle: {phi_b: -0.062168196312569715, phi_k_st: -0.0088313659185967, phi_a_st: 0.08020775818581258, phi_a_sw: 0.16103985583740404, dphi_t_st: -0.06969002750956693, dphi_il: -0.00881320689097136, dphi_k_st: 0.0017458582176779023, dphi_a_st: 0.002168382190788213, dphi_a_sw: -0.00432335338057074, bias: -0.5564269483829426}
      swing_ankle: {phi_a_sw: 0.05404967713506619, dphi_a_sw: -0.10919694648416277, bias: 0.09039212714326343}
      hip_adduction: {phi_a_st: 0.18465813120581626, dphi_a_st: 0.06722080081125206, phi_roll: -0.005648850435157477, phi_yaw: -0.10226569262754892, phi_add: 0.10547273233593922, dphi_roll: 0.12690379129886578, dphi_yaw: 0.07550089773798262, dphi_add: -0.12897418823277343, bias: 0.20696445487663076}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9585876140129355, inter_leg: 0.9915094397444634, stance_knee: 1.0474755768184918, swing_knee: 0.8248974682515492, stance_ankle: 1.0654335138367896, swing_ankle: 1.0076861740354532, hip_adduction: 0.9838171248318092}
    pd_gains:
      upper_body: {kp: 36.866524371534254, kd: 1.094878875330854}
      inter_leg: {kp: 28.062372177084615, kd: 0.2083056919412979}
      stance_knee: {kp: 39.68926105719229, kd: 1.249806466692947}
      swing_knee: {kp: 2.6961657313892355, kd: 0.05632102275276888}
      stance_ankle: {kp: 34.449715465090186, kd: 0.3206018382646997}
      swing_ankle: {kp: 6.802650590321833, kd: 0.43027943032082405}
      hip_adduction: {kp: 15.497041415632863, kd: 1.030051615991358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05813042666997388, phi_a_st: -0.25475490477105717, dphi_b: -0.023064785053665843, dphi_k_st: 0.044819199940283515, dphi_k_sw: -0.04515130954453626, dphi_a_st: 0.0037873491014497936, bias: -0.46648644932537175}
      inter_leg: {phi_t_st: -0.0269335115115348, phi_il: -0.015400918792270655, phi_k_st: 0.06458092096250556, phi_k_sw: -0.20805725985317516, phi_a_st: 0.034702183466669145, dphi_il: -0.19525885639681526, bias: 0.5259228110473647}
      stance_knee: {phi_k_st: -0.017631199336837513, dphi_k_st: 0.11208584393644018, bias: 0.1039279208334428}
      swing_knee: {phi_k_sw: 0.06377847979632266, dphi_k_sw: 0.03373305885258022, bias: -0.1414886167628454}
      stance_ankle: {phi_b: -0.06586680758475916, phi_k_st: -0.0026047671859201057, phi_a_st: 0.06044158279495777, phi_a_sw: 0.1337647601695788, dphi_t_st: -0.055448732124014646, dphi_il: -0.01343057594268899, dphi_k_st: 0.016452940065413296, dphi_a_st: -0.04862246837278591, dphi_a_sw: -0.010489109525224307, bias: -0.5691684745467813}
      swing_ankle: {phi_a_sw: 0.04089683093427901, dphi_a_sw: -0.1460787477923759, bias: 0.061662799940150684}
      hip_adduction: {phi_a_st: 0.17754703447190834, dphi_a_st: 0.028680249299425194, phi_roll: 0.002391944400096293, phi_yaw: -0.10363518218492679, phi_add: 0.09750304623343425, dphi_roll: 0.16852940637454286, dphi_yaw: 0.06133010487869129, dphi_add: -0.14773098581092925, bias: 0.21262458167168793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9321141540437072, inter_leg: 0.9736407526767868, stance_knee: 1.0250678944866582, swing_knee: 0.8301143020871212, stance_ankle: 1.0165125097217458, swing_ankle: 0.9660188107099758, hip_adduction: 0.9892878336558086}
    pd_gains:
      upper_body: {kp: 36.868370445858844, kd: 1.10301384971925}
      inter_leg: {kp: 28.049506748496142, kd: 0.2159727495833889}
      stance_knee: {kp: 39.69713846082044, kd: 1.2630981496227165}
      swing_knee: {kp: 2.695339213305898, kd: 0.06008307949675946}
      stance_ankle: {kp: 34.44040690049185, kd: 0.36571022178440554}
      swing_ankle: {kp: 6.808193659952861, kd: 0.43804606262353696}
      hip_adduction: {kp: 15.532399044003062, kd: 1.0754429629983435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06270548693508458, phi_a_st: -0.22614207590395025, dphi_b: -0.03400822747137851, dphi_k_st: 0.039922107683885016, dphi_k_sw: -0.049991356004336816, dphi_a_st: -0.003823492677097453, bias: -0.4727589750336992}
      inter_leg: {phi_t_st: -0.018868050178193044, phi_il: -0.013735214692310312, phi_k_st: 0.06768793989030032, phi_k_sw: -0.19965720725687994, phi_a_st: 0.03261560144837951, dphi_il: -0.20886319993958785, bias: 0.525356436586459}
      stance_knee: {phi_k_st: -0.02077914378394982, dphi_k_st: 0.1127989231335637, bias: 0.07834131460514718}
      swing_knee: {phi_k_sw: 0.06205635850742422, dphi_k_sw: 0.038435614901033595, bias: -0.11728536408773622}
      stance_ankle: {phi_b: -0.04916077388850883, phi_k_st: -0.010205203137812915, phi_a_st: 0.04219703207365441, phi_a_sw: 0.15578584165000087, dphi_t_st: -0.06189962706696548, dphi_il: 0.0018028655543526867, dphi_k_st: -0.03820999233153036, dphi_a_st: -0.022673769796623063, dphi_a_sw: 0.01322550921812067, bias: -0.5769682141455534}
      swing_ankle: {phi_a_sw: 0.03295982172473116, dphi_a_sw: -0.08533175765963767, bias: 0.09051906641471696}
      hip_adduction: {phi_a_st: 0.1966664836837058, dphi_a_st: 0.048523466576171646, phi_roll: 0.00325456839618721, phi_yaw: -0.0965846417240208, phi_add: 0.07510812477480627, dphi_roll: 0.144605476291642, dphi_yaw: 0.07015127403538618, dphi_add: -0.058134093821382515, bias: 0.1990588212631384}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9066261261459678, inter_leg: 1.0130823219538119, stance_knee: 1.0451977255912406, swing_knee: 0.8419319993607578, stance_ankle: 1.0161055390760125, swing_ankle: 0.971768336239667, hip_adduction: 1.0031008365022247}
    pd_gains:
      upper_body: {kp: 36.8519025683701, kd: 1.096758848743976}
      inter_leg: {kp: 28.05995100468856, kd: 0.2039639587522544}
      stance_knee: {kp: 39.710569337133265, kd: 1.2342594240428821}
      swing_knee: {kp: 2.7123374109303997, kd: 0.06306016094738631}
      stance_ankle: {kp: 34.47135715735692, kd: 0.35329234165984685}
      swing_ankle: {kp: 6.792319141062343, kd: 0.43896735672043574}
      hip_adduction: {kp: 15.550272151439842, kd: 1.0250439386248564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06723064781715862, phi_a_st: -0.2681309514301585, dphi_b: -0.03748137399935801, dphi_k_st: 0.02408780564505296, dphi_k_sw: -0.04913272085084826, dphi_a_st: -0.023743030219218704, bias: -0.4674082699978244}
      inter_leg: {phi_t_st: -0.03245464505003157, phi_il: -0.020237356485205592, phi_k_st: 0.04382713609628188, phi_k_sw: -0.20473997272468628, phi_a_st: 0.028022254787562168, dphi_il: -0.2250418529285082, bias: 0.5210066132607818}
      stance_knee: {phi_k_st: -0.017826530982526647, dphi_k_st: 0.0865071912734145, bias: 0.08638867810068797}
      swing_knee: {phi_k_sw: 0.1120417226027285, dphi_k_sw: 0.044530844059967996, bias: -0.11602724412360209}
      stance_ankle: {phi_b: -0.051496969819004215, phi_k_st: 0.00900481397113336, phi_a_st: 0.07675034851809455, phi_a_sw: 0.12171381642186994, dphi_t_st: -0.08292433094716216, dphi_il: -0.010049657679538422, dphi_k_st: -0.03919009419333035, dphi_a_st: -0.009704838794457517, dphi_a_sw: 0.006827342582614715, bias: -0.5814458290971425}
      swing_ankle: {phi_a_sw: 0.06653817962184613, dphi_a_sw: -0.09263399339589387, bias: 0.0446832402213165}
      hip_adduction: {phi_a_st: 0.18834290560987305, dphi_a_st: 0.02085038838881467, phi_roll: 0.004043133638105396, phi_yaw: -0.09318102132320968, phi_add: 0.07358989361635647, dphi_roll: 0.15915320059412677, dphi_yaw: 0.08025964055394884, dphi_add: -0.06971306090785881, bias: 0.22051175735204548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932030984090471, inter_leg: 0.99932459399077, stance_knee: 1.057186305904665, swing_knee: 0.8367253820590621, stance_ankle: 1.0263825689793353, swing_ankle: 1.0155332349142947, hip_adduction: 0.9563787008744739}
    pd_gains:
      upper_body: {kp: 36.85989634789575, kd: 1.1039123278653173}
      inter_leg: {kp: 28.066590038634512, kd: 0.23471393989136755}
      stance_knee: {kp: 39.69058037896733, kd: 1.265733464219326}
      swing_knee: {kp: 2.712799354344354, kd: 0.08137101801303828}
      stance_ankle: {kp: 34.447573243693576, kd: 0.34803551907267777}
      swing_ankle: {kp: 6.821107085160379, kd: 0.4452016851634858}
      hip_adduction: {kp: 15.55386124884436, kd: 1.027005561569863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05672944447296152, phi_a_st: -0.27585353617480357, dphi_b: 0.003285788254284005, dphi_k_st: 0.07555105192928153, dphi_k_sw: -0.03429827881372751, dphi_a_st: -0.028179638161148317, bias: -0.4689143578621315}
      inter_leg: {phi_t_st: -0.026884946973016355, phi_il: -0.010963183512185158, phi_k_st: 0.058725267391479645, phi_k_sw: -0.20840899624377643, phi_a_st: 0.042917806315270125, dphi_il: -0.21901114344112763, bias: 0.5364788227996891}
      stance_knee: {phi_k_st: -0.016902162332349497, dphi_k_st: 0.07728739837686935, bias: 0.11513270775387276}
      swing_knee: {phi_k_sw: 0.05647625935605953, dphi_k_sw: 0.03984050239765443, bias: -0.1069644673727032}
      stance_ankle: {phi_b: -0.06027587909091383, phi_k_st: -0.009130116909882139, phi_a_st: 0.08058496165751527, phi_a_sw: 0.15959612019493558, dphi_t_st: -0.07265539025836891, dphi_il: -0.007099141473439933, dphi_k_st: 0.00270091526711243, dphi_a_st: 0.005429565069297219, dphi_a_sw: -0.005712885607407256, bias: -0.5739296108655618}
      swing_ankle: {phi_a_sw: 0.05943654026744484, dphi_a_sw: -0.09947557201322223, bias: 0.09118480767523436}
      hip_adduction: {phi_a_st: 0.1755868743481411, dphi_a_st: 0.03443596964587158, phi_roll: 0.011511904178701168, phi_yaw: -0.1026214833902684, phi_add: 0.10280071827447394, dphi_roll: 0.14283112333950337, dphi_yaw: 0.10170233356768672, dphi_add: -0.04986578871908912, bias: 0.20836058507335772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9245832126608038, inter_leg: 0.9958204210986372, stance_knee: 1.0169043354805691, swing_knee: 0.8239318808584746, stance_ankle: 1.02453011397416, swing_ankle: 1.006619660416121, hip_adduction: 0.9920431740794944}
    pd_gains:
      upper_body: {kp: 36.8648035928229, kd: 1.1135948312169297}
      inter_leg: {kp: 28.051134615280844, kd: 0.2281877019628605}
      stance_knee: {kp: 39.642249347639606, kd: 1.2461643922573356}
      swing_knee: {kp: 2.7120684227078065, kd: 0.055843751096815254}
      stance_ankle: {kp: 34.44823598511425, kd: 0.36743289037932725}
      swing_ankle: {kp: 6.805065834560261, kd: 0.43413049576347085}
      hip_adduction: {kp: 15.54075237835784, kd: 1.0700009632245213}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044105822840886905, phi_a_st: -0.2257492624773067, dphi_b: 0.0070447223203268725, dphi_k_st: 0.06838020350923034, dphi_k_sw: -0.044177934218200134, dphi_a_st: -0.012290305613387266, bias: -0.47381386023410643}
      inter_leg: {phi_t_st: -0.04293542337128817, phi_il: -0.04214451140354668, phi_k_st: 0.04543371295416637, phi_k_sw: -0.2071153473118347, phi_a_st: 0.020688160444098345, dphi_il: -0.19075380530685973, bias: 0.5215264294812462}
      stance_knee: {phi_k_st: -0.035735190599521606, dphi_k_st: 0.1045214663791735, bias: 0.11544932686461488}
      swing_knee: {phi_k_sw: 0.05314910949985623, dphi_k_sw: 0.04312377674940533, bias: -0.09595164813303003}
      stance_ankle: {phi_b: -0.0664682081505864, phi_k_st: 0.006441772896324253, phi_a_st: 0.08354206818861575, phi_a_sw: 0.10416422315217826, dphi_t_st: -0.05132674601981038, dphi_il: -0.008575480684345806, dphi_k_st: 0.012422634615211769, dphi_a_st: -0.015461690817921585, dphi_a_sw: -0.005346544203333391, bias: -0.5748845509133119}
      swing_ankle: {phi_a_sw: 0.06708726339865895, dphi_a_sw: -0.08663321281346607, bias: 0.041469376866430666}
      hip_adduction: {phi_a_st: 0.17232798115056064, dphi_a_st: 0.037869813235822544, phi_roll: -0.0004578839080844636, phi_yaw: -0.118687073614795, phi_add: 0.10144065406848478, dphi_roll: 0.14515117955149456, dphi_yaw: 0.10066188075135679, dphi_add: -0.12476834792850286, bias: 0.23016475008880038}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199670852967162, inter_leg: 0.9832804620779262, stance_knee: 1.0130529569253177, swing_knee: 0.8087632236082539, stance_ankle: 1.0650549806742244, swing_ankle: 0.9967720553176456, hip_adduction: 0.96652767969412}
    pd_gains:
      upper_body: {kp: 36.88041501246842, kd: 1.1000133408772454}
      inter_leg: {kp: 28.071290285266887, kd: 0.21180620920317048}
      stance_knee: {kp: 39.64480164754062, kd: 1.2095056716126318}
      swing_knee: {kp: 2.6822415188000703, kd: 0.07343574181468344}
      stance_ankle: {kp: 34.432903768184566, kd: 0.37267432758957525}
      swing_ankle: {kp: 6.812755993752058, kd: 0.43196762072705364}
      hip_adduction: {kp: 15.522794211586822, kd: 1.0351474040848434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07064794035747354, phi_a_st: -0.2620729100390548, dphi_b: -0.05588437927717038, dphi_k_st: 0.05703881973653549, dphi_k_sw: -0.035382293054067024, dphi_a_st: -0.01666573152756872, bias: -0.468734242845817}
      inter_leg: {phi_t_st: -0.046829530194056494, phi_il: -0.030782393498831655, phi_k_st: 0.05039906610854155, phi_k_sw: -0.19970593397822853, phi_a_st: 0.018048205293741074, dphi_il: -0.22774554662308605, bias: 0.5370500495569269}
      stance_knee: {phi_k_st: -0.036475298058654, dphi_k_st: 0.13953643556245696, bias: 0.09182267652780902}
      swing_knee: {phi_k_sw: 0.04518921782959592, dphi_k_sw: 0.05561775905091079, bias: -0.09962107956853238}
      stance_ankle: {phi_b: -0.0397172856627657, phi_k_st: -0.012096773872154439, phi_a_st: 0.05626383587948884, phi_a_sw: 0.1277787863183024, dphi_t_st: -0.05506867947488289, dphi_il: -0.008244039332122971, dphi_k_st: -0.010267959341424958, dphi_a_st: -0.0393768334401855, dphi_a_sw: 0.006264631586436876, bias: -0.5535995608716892}
      swing_ankle: {phi_a_sw: 0.036399931866888606, dphi_a_sw: -0.023610094416117403, bias: 0.08649364243843705}
      hip_adduction: {phi_a_st: 0.17234685773371022, dphi_a_st: 0.03383918134736568, phi_roll: 0.0032002200702058257, phi_yaw: -0.09222973546340732, phi_add: 0.060094962214019464, dphi_roll: 0.12014104917268349, dphi_yaw: 0.08878475649595136, dphi_add: -0.08638823504375082, bias: 0.22202712002534525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468743398757162, inter_leg: 0.9807109467824343, stance_knee: 1.0297239685953858, swing_knee: 0.8251280967743173, stance_ankle: 1.0101467517858806, swing_ankle: 0.9489108627440181, hip_adduction: 0.9637111546286921}
    pd_gains:
      upper_body: {kp: 36.88259486658791, kd: 1.0716498989932306}
      inter_leg: {kp: 28.026784762388377, kd: 0.24911030347579305}
      stance_knee: {kp: 39.711433185313304, kd: 1.279383395119512}
      swing_knee: {kp: 2.710842709491456, kd: 0.07778640477297147}
      stance_ankle: {kp: 34.42482285094508, kd: 0.35103242551069647}
      swing_ankle: {kp: 6.82473836791723, kd: 0.4457435309599418}
      hip_adduction: {kp: 15.508215317338571, kd: 0.9971879604406941}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04369257537314096, phi_a_st: -0.22961550771730246, dphi_b: -0.027956883756182688, dphi_k_st: 0.04100092908177877, dphi_k_sw: -0.042310619464129555, dphi_a_st: 0.018342161585437017, bias: -0.4866458103188153}
      inter_leg: {phi_t_st: -0.015553799978601998, phi_il: -0.02928064623655957, phi_k_st: 0.06539630455894713, phi_k_sw: -0.19464132929227815, phi_a_st: 0.022578450330791686, dphi_il: -0.1919253783225407, bias: 0.5175486953926335}
      stance_knee: {phi_k_st: -0.006914456380194167, dphi_k_st: 0.13011578427673381, bias: 0.09286579268650182}
      swing_knee: {phi_k_sw: 0.051705324759622605, dphi_k_sw: 0.037221787052968434, bias: -0.11827071848867642}
      stance_ankle: {phi_b: -0.06098537157661875, phi_k_st: -0.023022111638809916, phi_a_st: 0.056626352673874884, phi_a_sw: 0.14345167458656688, dphi_t_st: -0.07358035324735897, dphi_il: -0.014409880918845121, dphi_k_st: -0.04005871893717188, dphi_a_st: -0.020525036243513393, dphi_a_sw: -0.007960430135413725, bias: -0.5684310845400066}
      swing_ankle: {phi_a_sw: 0.03845751984914507, dphi_a_sw: -0.0889247200977145, bias: 0.09719646056269914}
      hip_adduction: {phi_a_st: 0.18229451885457937, dphi_a_st: 0.03903197504497093, phi_roll: 0.016098229375878282, phi_yaw: -0.11626089343261106, phi_add: 0.08389344150013646, dphi_roll: 0.15441194637348898, dphi_yaw: 0.08115996404950863, dphi_add: -0.08930643540938206, bias: 0.2232485710006866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8841433305472592, inter_leg: 0.9736467397260747, stance_knee: 1.0574117264436045, swing_knee: 0.8249236379040596, stance_ankle: 1.0132470460526437, swing_ankle: 1.005995396164646, hip_adduction: 1.0063786791894542}
    pd_gains:
      upper_body: {kp: 36.882008401130406, kd: 1.0935797286469577}
      inter_leg: {kp: 28.04796100700198, kd: 0.22112294178898825}
      stance_knee: {kp: 39.67112504622403, kd: 1.2311453665647347}
      swing_knee: {kp: 2.7201363987137457, kd: 0.054770520845268025}
      stance_ankle: {kp: 34.439431462904786, kd: 0.35509830428342254}
      swing_ankle: {kp: 6.8185138938011844, kd: 0.43384148972833786}
      hip_adduction: {kp: 15.5563665648618, kd: 1.0728642170319622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05281822900696223, phi_a_st: -0.21035428983741605, dphi_b: -0.039238173298646845, dphi_k_st: 0.036803239423009705, dphi_k_sw: -0.04673078342331986, dphi_a_st: -0.038184786643134384, bias: -0.4618916886266194}
      inter_leg: {phi_t_st: -0.02238199069730054, phi_il: -0.012049674152204348, phi_k_st: 0.07174167889142175, phi_k_sw: -0.19848355941161225, phi_a_st: 0.04991799317219653, dphi_il: -0.21845061360574153, bias: 0.539555699415877}
      stance_knee: {phi_k_st: -0.01037770982341946, dphi_k_st: 0.11015084372458402, bias: 0.08189529498456272}
      swing_knee: {phi_k_sw: 0.10344057731166328, dphi_k_sw: 0.029916758430233514, bias: -0.11348770762493451}
      stance_ankle: {phi_b: -0.06410960325255972, phi_k_st: -0.004317074303129495, phi_a_st: 0.05458808650508678, phi_a_sw: 0.15505908204886812, dphi_t_st: -0.10161619621086543, dphi_il: -0.003059177585302431, dphi_k_st: -0.003608253281410007, dphi_a_st: -0.005221385798472986, dphi_a_sw: 0.000690077038584881, bias: -0.5684394898988407}
      swing_ankle: {phi_a_sw: 0.0554500658159181, dphi_a_sw: -0.031799542608841665, bias: 0.07827024569433073}
      hip_adduction: {phi_a_st: 0.20306843886972054, dphi_a_st: 0.026640256229959743, phi_roll: -0.004594149395300035, phi_yaw: -0.09357613862005057, phi_add: 0.09623022824254639, dphi_roll: 0.15136235309802007, dphi_yaw: 0.07181655054446977, dphi_add: -0.057127216627406566, bias: 0.2153810473595517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.898999306555696, inter_leg: 0.9935334511361736, stance_knee: 1.0108348176803907, swing_knee: 0.8128197802642356, stance_ankle: 1.016998479473328, swing_ankle: 1.0054434150699927, hip_adduction: 0.9608335387084068}
    pd_gains:
      upper_body: {kp: 36.87108968720323, kd: 1.1137311416334075}
      inter_leg: {kp: 28.061169416146438, kd: 0.22422904348904016}
      stance_knee: {kp: 39.63752778008718, kd: 1.2645443453687288}
      swing_knee: {kp: 2.711939394659816, kd: 0.06498734197766785}
      stance_ankle: {kp: 34.47107341260544, kd: 0.3674324999282033}
      swing_ankle: {kp: 6.841452588628397, kd: 0.44200307627463803}
      hip_adduction: {kp: 15.512993792798724, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05866644619843192, phi_a_st: -0.2682176446208628, dphi_b: -0.016030494153520328, dphi_k_st: 0.06461335411655289, dphi_k_sw: -0.05154182984065032, dphi_a_st: -0.015539901414701783, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.02784791817711899, phi_il: -0.035754821513334534, phi_k_st: 0.04876905495219955, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03352450724427069, dphi_il: -0.21586125961371974, bias: 0.5305968800832406}
      stance_knee: {phi_k_st: -0.036987931017603407, dphi_k_st: 0.10048653626548726, bias: 0.11660726685387372}
      swing_knee: {phi_k_sw: 0.04989333733429271, dphi_k_sw: 0.05891400618950477, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.040625156164918956, phi_k_st: 0.0043766681808648025, phi_a_st: 0.05323083219577954, phi_a_sw: 0.10951283256652461, dphi_t_st: -0.06322681917691517, dphi_il: -0.009789529751161605, dphi_k_st: -0.03476381614356133, dphi_a_st: -0.0463061839807215, dphi_a_sw: 0.00360063038856876, bias: -0.5722882446805019}
      swing_ankle: {phi_a_sw: 0.045907113785106854, dphi_a_sw: -0.03756620561331463, bias: 0.10628285164918778}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.03723741697380438, phi_roll: 0.009552967431253107, phi_yaw: -0.10717953889081472, phi_add: 0.09956008383981962, dphi_roll: 0.13807755387796042, dphi_yaw: 0.0959117308971457, dphi_add: -0.12701125465318283, bias: 0.22193691914635688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302205808898838, inter_leg: 0.9691989271010183, stance_knee: 1.0256113089622425, swing_knee: 0.840162254291538, stance_ankle: 1.0150429222340813, swing_ankle: 0.9760150284786996, hip_adduction: 0.9964698066205255}
    pd_gains:
      upper_body: {kp: 36.878134569265356, kd: 1.0792019149673782}
      inter_leg: {kp: 28.068911538227056, kd: 0.2070587574371622}
      stance_knee: {kp: 39.69852776916191, kd: 1.2741878404228397}
      swing_knee: {kp: 2.6996488230537063, kd: 0.0633927464190545}
      stance_ankle: {kp: 34.44546982217078, kd: 0.3592729414984484}
      swing_ankle: {kp: 6.81151246092798, kd: 0.4330646821377645}
      hip_adduction: {kp: 15.543009567402784, kd: 1.0752945080549507}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06066685014271968, phi_a_st: -0.26691294449994873, dphi_b: -0.03153427854325997, dphi_k_st: 0.04687634181758242, dphi_k_sw: -0.04199643334441167, dphi_a_st: -0.006040296961699038, bias: -0.4646001321000013}
      inter_leg: {phi_t_st: -0.018659369399499626, phi_il: 0.0013514290589737108, phi_k_st: 0.0653539128572505, phi_k_sw: -0.20244578988816997, phi_a_st: 0.04653106510070133, dphi_il: -0.21982775283234524, bias: 0.5228765625393773}
      stance_knee: {phi_k_st: -0.015889307009026386, dphi_k_st: 0.11038775459967355, bias: 0.09316206449448537}
      swing_knee: {phi_k_sw: 0.059889440455465626, dphi_k_sw: 0.033069625892292495, bias: -0.11194224551262796}
      stance_ankle: {phi_b: -0.056320153501811986, phi_k_st: 0.006413234555532464, phi_a_st: 0.052714192469958204, phi_a_sw: 0.13029777376497687, dphi_t_st: -0.07039987689148255, dphi_il: 0.0040038173863588145, dphi_k_st: -0.03595694790630321, dphi_a_st: -0.018874449637614654, dphi_a_sw: -0.00801296433110104, bias: -0.571641073591881}
      swing_ankle: {phi_a_sw: 0.028167531925253047, dphi_a_sw: -0.10996716408047073, bias: 0.08521105375396353}
      hip_adduction: {phi_a_st: 0.1949766078107551, dphi_a_st: 0.03846567286584846, phi_roll: -0.0027291749002469152, phi_yaw: -0.09970630120185228, phi_add: 0.062305284678921824, dphi_roll: 0.13916492675941103, dphi_yaw: 0.0674907077164463, dphi_add: -0.06252640171676277, bias: 0.1989168142595907}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312725145111972, inter_leg: 0.9779025615091188, stance_knee: 1.0263015602589551, swing_knee: 0.8240621328436506, stance_ankle: 1.0253391319019132, swing_ankle: 0.9578102697084812, hip_adduction: 1.0033467823150042}
    pd_gains:
      upper_body: {kp: 36.925680566269506, kd: 1.0891970484436804}
      inter_leg: {kp: 28.035095049420892, kd: 0.23029258741194356}
      stance_knee: {kp: 39.689716407758, kd: 1.2928925016581252}
      swing_knee: {kp: 2.7096608956179167, kd: 0.0776606869896372}
      stance_ankle: {kp: 34.46905612753896, kd: 0.3564206232653209}
      swing_ankle: {kp: 6.821013535994684, kd: 0.4599504714410969}
      hip_adduction: {kp: 15.515987583181232, kd: 1.036491226127414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06595783956732393, phi_a_st: -0.2283693981979865, dphi_b: -0.03521530655369176, dphi_k_st: 0.040241217738729546, dphi_k_sw: -0.04389934569581005, dphi_a_st: -0.008145727986395714, bias: -0.4564209154828313}
      inter_leg: {phi_t_st: -0.03368801822858364, phi_il: -0.03989587321912891, phi_k_st: 0.06981268877962588, phi_k_sw: -0.1840168565962561, phi_a_st: 0.054742036775975236, dphi_il: -0.21057672058173174, bias: 0.5408452159068438}
      stance_knee: {phi_k_st: -0.03349191303800663, dphi_k_st: 0.10102127934226696, bias: 0.08753819874938432}
      swing_knee: {phi_k_sw: 0.0342004252118641, dphi_k_sw: 0.028895030113261715, bias: -0.10539541062122237}
      stance_ankle: {phi_b: -0.04736065368456581, phi_k_st: -0.0075243981314971255, phi_a_st: 0.05967438293339794, phi_a_sw: 0.12026687935094903, dphi_t_st: -0.06985033869080906, dphi_il: -0.009026328917238365, dphi_k_st: -0.039151449710940193, dphi_a_st: -0.03589296389057688, dphi_a_sw: 0.014871591166386446, bias: -0.5561316035172461}
      swing_ankle: {phi_a_sw: 0.050773261342364984, dphi_a_sw: -0.09015690408243184, bias: 0.07909864721144516}
      hip_adduction: {phi_a_st: 0.19872310594737033, dphi_a_st: 0.06697159406693261, phi_roll: 0.0062581215111746705, phi_yaw: -0.1273640824419982, phi_add: 0.11620715503444835, dphi_roll: 0.13006840942202452, dphi_yaw: 0.05897460774001333, dphi_add: -0.13046569624854412, bias: 0.2016222996258425}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428819146053762, inter_leg: 0.9650833228498155, stance_knee: 1.0331885870888369, swing_knee: 0.8242004678972821, stance_ankle: 1.0332730950084783, swing_ankle: 0.9842628983641765, hip_adduction: 0.9596079086055046}
    pd_gains:
      upper_body: {kp: 36.85377639770053, kd: 1.1169660229401932}
      inter_leg: {kp: 28.060257916780703, kd: 0.2315312372242693}
      stance_knee: {kp: 39.70877156056236, kd: 1.2407836250214073}
      swing_knee: {kp: 2.7061763385525492, kd: 0.06326073428136834}
      stance_ankle: {kp: 34.485957235095384, kd: 0.35783427185579736}
      swing_ankle: {kp: 6.8031015697156585, kd: 0.45229830894366946}
      hip_adduction: {kp: 15.511186903641219, kd: 1.0385936087345988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06423022535251269, phi_a_st: -0.27241271330965056, dphi_b: -0.02476587718622075, dphi_k_st: 0.03829294869766482, dphi_k_sw: -0.05491877572677577, dphi_a_st: -0.002661570196052284, bias: -0.47493150636285075}
      inter_leg: {phi_t_st: -0.037490443711051535, phi_il: -0.004645979699267203, phi_k_st: 0.04645760017299504, phi_k_sw: -0.1937312749719252, phi_a_st: 0.03736140835986197, dphi_il: -0.21102329659307795, bias: 0.5272592184877009}
      stance_knee: {phi_k_st: -0.026753585878584046, dphi_k_st: 0.0866171798852796, bias: 0.08939602330664016}
      swing_knee: {phi_k_sw: 0.06801890216434803, dphi_k_sw: 0.010855514247113562, bias: -0.12288192238155489}
      stance_ankle: {phi_b: -0.054862191878142424, phi_k_st: 0.016001163940927633, phi_a_st: 0.07782175945962008, phi_a_sw: 0.14550689285852372, dphi_t_st: -0.08165044674650382, dphi_il: 0.0029445354229093402, dphi_k_st: -0.04472644565375898, dphi_a_st: -0.017535415920087893, dphi_a_sw: 0.005693853796648434, bias: -0.5682500716248409}
      swing_ankle: {phi_a_sw: 0.029864707059254883, dphi_a_sw: -0.06473563560823878, bias: 0.12059565725513036}
      hip_adduction: {phi_a_st: 0.19248965037905605, dphi_a_st: 0.03906347129715173, phi_roll: -0.007571210186981033, phi_yaw: -0.10979176749028373, phi_add: 0.056791948575248045, dphi_roll: 0.16037023771170758, dphi_yaw: 0.07769636465349866, dphi_add: -0.12508960975963745, bias: 0.21815012631279057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325146603245471, inter_leg: 0.9634731497134381, stance_knee: 1.0500112550917566, swing_knee: 0.8261255478120907, stance_ankle: 1.0292115486336404, swing_ankle: 1.0059694994135955, hip_adduction: 0.9830033588274522}
    pd_gains:
      upper_body: {kp: 36.866477155083814, kd: 1.087387839836326}
      inter_leg: {kp: 28.068695872805325, kd: 0.21943953155137264}
      stance_knee: {kp: 39.628072844413275, kd: 1.2626316728686269}
      swing_knee: {kp: 2.706148875805092, kd: 0.06862923132063094}
      stance_ankle: {kp: 34.46445099756559, kd: 0.35317479722628986}
      swing_ankle: {kp: 6.81413133576874, kd: 0.4289683189177578}
      hip_adduction: {kp: 15.481116876237166, kd: 1.0798508296912317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04433268612144813, phi_a_st: -0.23245741192547675, dphi_b: -0.03120487094053919, dphi_k_st: 0.0650584373492234, dphi_k_sw: -0.04039178701391949, dphi_a_st: -0.013347916925247236, bias: -0.47251297325009706}
      inter_leg: {phi_t_st: -0.04570811911658142, phi_il: -0.012602036670940495, phi_k_st: 0.07309795747972664, phi_k_sw: -0.19941103665275972, phi_a_st: 0.02314420295099003, dphi_il: -0.19357286638953847, bias: 0.5236433665721861}
      stance_knee: {phi_k_st: -0.02367064188914411, dphi_k_st: 0.1052001185227984, bias: 0.08664458466803437}
      swing_knee: {phi_k_sw: 0.06078551281368653, dphi_k_sw: 0.025862796147942776, bias: -0.11798047281642923}
      stance_ankle: {phi_b: -0.06131005650124238, phi_k_st: -0.0018017446104421162, phi_a_st: 0.07707791595505734, phi_a_sw: 0.11408157938188696, dphi_t_st: -0.06145849007320114, dphi_il: -0.004127739860293779, dphi_k_st: -0.0012026680886358283, dphi_a_st: -0.028918782778907443, dphi_a_sw: -0.008822613997189283, bias: -0.573675087603428}
      swing_ankle: {phi_a_sw: 0.061003155353728654, dphi_a_sw: -0.08724433825048002, bias: 0.03756749587981186}
      hip_adduction: {phi_a_st: 0.17080848042279648, dphi_a_st: 0.015041030280713234, phi_roll: 0.022069658387167124, phi_yaw: -0.07500026979990193, phi_add: 0.08973231236430337, dphi_roll: 0.160552240787157, dphi_yaw: 0.10491403442206383, dphi_add: -0.07198111553519435, bias: 0.21094830340693158}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375514688110045, inter_leg: 0.9658158722115584, stance_knee: 1.008211701315554, swing_knee: 0.7961804398567747, stance_ankle: 1.0598454961379375, swing_ankle: 1.0171184986045616, hip_adduction: 1.0012000171770914}
    pd_gains:
      upper_body: {kp: 36.86961126223654, kd: 1.0968358494733375}
      inter_leg: {kp: 28.0534001361113, kd: 0.22408134932308454}
      stance_knee: {kp: 39.67396801188297, kd: 1.223854512057845}
      swing_knee: {kp: 2.7266830494758834, kd: 0.07112159749566348}
      stance_ankle: {kp: 34.43556556752447, kd: 0.32115932163744065}
      swing_ankle: {kp: 6.807155813785662, kd: 0.43573233666126693}
      hip_adduction: {kp: 15.528764765552493, kd: 1.0389060660105849}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05333684225274204, phi_a_st: -0.20824075047703625, dphi_b: -0.03529458250900024, dphi_k_st: 0.040785905885481, dphi_k_sw: -0.03220833971758846, dphi_a_st: 0.003998546348701548, bias: -0.467074910587304}
      inter_leg: {phi_t_st: -0.019731515693418942, phi_il: -0.018658129181932322, phi_k_st: 0.06154197280936001, phi_k_sw: -0.19913557316268543, phi_a_st: 0.036220498909269844, dphi_il: -0.22100435559944345, bias: 0.538570291864124}
      stance_knee: {phi_k_st: -0.018162297435866313, dphi_k_st: 0.11100311210792398, bias: 0.1000359565795467}
      swing_knee: {phi_k_sw: 0.03465787717985901, dphi_k_sw: 0.031995687100984174, bias: -0.10584980319643737}
      stance_ankle: {phi_b: -0.054230627096327776, phi_k_st: -0.009493185951692937, phi_a_st: 0.08196473083502687, phi_a_sw: 0.18239775194678196, dphi_t_st: -0.10105872919643048, dphi_il: -0.010537906471498302, dphi_k_st: -0.01204868207547843, dphi_a_st: -0.053218560678725206, dphi_a_sw: 0.0019075055803458698, bias: -0.5422199505588345}
      swing_ankle: {phi_a_sw: 0.04112276922760749, dphi_a_sw: -0.14585303603781885, bias: 0.04804858421986839}
      hip_adduction: {phi_a_st: 0.15940442250870912, dphi_a_st: 0.027572860823641812, phi_roll: -0.002400571125696828, phi_yaw: -0.10785183398504257, phi_add: 0.09553903035413998, dphi_roll: 0.15994882291511311, dphi_yaw: 0.07698480161683127, dphi_add: -0.1536840613495078, bias: 0.20199875515435756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9085738619963801, inter_leg: 0.9467020237137637, stance_knee: 1.0178824789303553, swing_knee: 0.8412997608675672, stance_ankle: 1.0238677158342235, swing_ankle: 0.9527692849439773, hip_adduction: 1.004886038936191}
    pd_gains:
      upper_body: {kp: 36.85825599744287, kd: 1.1053846994254435}
      inter_leg: {kp: 28.04862786157308, kd: 0.22835175910858077}
      stance_knee: {kp: 39.695901773642404, kd: 1.2476317703821316}
      swing_knee: {kp: 2.7261084045676727, kd: 0.07132661609557224}
      stance_ankle: {kp: 34.44678384859543, kd: 0.37309342305238374}
      swing_ankle: {kp: 6.835246598908368, kd: 0.4394482035252086}
      hip_adduction: {kp: 15.511711900073326, kd: 1.043451045791367}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046476937306869116, phi_a_st: -0.24107322252626415, dphi_b: -0.03398027389409048, dphi_k_st: 0.06461488961344503, dphi_k_sw: -0.03517342863654639, dphi_a_st: -0.012459177213756605, bias: -0.4496520487165043}
      inter_leg: {phi_t_st: -0.013953070739773407, phi_il: -0.029650819657045687, phi_k_st: 0.06497568644227975, phi_k_sw: -0.18454222080183483, phi_a_st: 0.04986941014012389, dphi_il: -0.2109674923307649, bias: 0.5315153140672146}
      stance_knee: {phi_k_st: -0.021128742733374208, dphi_k_st: 0.13222663931885015, bias: 0.09126601679252236}
      swing_knee: {phi_k_sw: 0.06335690237512512, dphi_k_sw: 0.0370939017306217, bias: -0.11339371865113394}
      stance_ankle: {phi_b: -0.062168196312569715, phi_k_st: -0.0075794228574298066, phi_a_st: 0.05069688457875004, phi_a_sw: 0.1251325358707845, dphi_t_st: -0.06266930815294959, dphi_il: -0.00881320689097136, dphi_k_st: -0.03612385188919015, dphi_a_st: -0.04965927316494598, dphi_a_sw: -0.005861625586308484, bias: -0.5404400747621166}
      swing_ankle: {phi_a_sw: 0.057081320792971235, dphi_a_sw: -0.03453522130927065, bias: 0.07746081416002462}
      hip_adduction: {phi_a_st: 0.19011280740361763, dphi_a_st: 0.029921855492700954, phi_roll: -0.005648850435157477, phi_yaw: -0.12078397627657596, phi_add: 0.10242662495518294, dphi_roll: 0.12690379129886578, dphi_yaw: 0.1011818151083407, dphi_add: -0.12897418823277343, bias: 0.20696445487663076}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296026835592135, inter_leg: 0.9694518723043524, stance_knee: 1.0549305799563038, swing_knee: 0.8299308520275839, stance_ankle: 1.0111079836121162, swing_ankle: 0.9887337738236509, hip_adduction: 0.9972710725930705}
    pd_gains:
      upper_body: {kp: 36.87227809231182, kd: 1.0961445213230165}
      inter_leg: {kp: 28.05395092973126, kd: 0.21777856687011898}
      stance_knee: {kp: 39.69011277049741, kd: 1.243796978417709}
      swing_knee: {kp: 2.7130617123349694, kd: 0.06358431776234134}
      stance_ankle: {kp: 34.44125372430899, kd: 0.35260783614540864}
      swing_ankle: {kp: 6.8193123140028336, kd: 0.4308860757762977}
      hip_adduction: {kp: 15.536424613874605, kd: 1.0790900974516062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04663740984670568, phi_a_st: -0.2309088172289664, dphi_b: -0.03746079497443061, dphi_k_st: 0.04872174500838232, dphi_k_sw: -0.03226087980492564, dphi_a_st: -0.03132404139363239, bias: -0.45843424144882}
      inter_leg: {phi_t_st: -0.017531014220270327, phi_il: -0.01165978048186049, phi_k_st: 0.0669760881947233, phi_k_sw: -0.22200322109762702, phi_a_st: 0.04473292431646435, dphi_il: -0.20126002667258383, bias: 0.5245174727324428}
      stance_knee: {phi_k_st: -0.020634584968718665, dphi_k_st: 0.09488629279016858, bias: 0.0803896753351685}
      swing_knee: {phi_k_sw: 0.09686813749955378, dphi_k_sw: 0.03877459059537802, bias: -0.11599587958681243}
      stance_ankle: {phi_b: -0.05972752460038008, phi_k_st: -0.008392766908136447, phi_a_st: 0.05892831768530018, phi_a_sw: 0.1622485071821422, dphi_t_st: -0.10327785576787993, dphi_il: -0.007044364252242146, dphi_k_st: 0.027946571104265815, dphi_a_st: -0.02400361324382185, dphi_a_sw: 0.02252557967940351, bias: -0.576888818027622}
      swing_ankle: {phi_a_sw: 0.023312222150548293, dphi_a_sw: -0.08306460951291258, bias: 0.05051823324375671}
      hip_adduction: {phi_a_st: 0.19323245181604062, dphi_a_st: 0.032345440265426934, phi_roll: 0.0031407643135368197, phi_yaw: -0.09056275969587183, phi_add: 0.12191846873438869, dphi_roll: 0.16403488993129867, dphi_yaw: 0.082173832215267, dphi_add: -0.0645724566991692, bias: 0.203916882465753}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9190644055290026, inter_leg: 0.9801453189295926, stance_knee: 1.0645496378869324, swing_knee: 0.8347525933168253, stance_ankle: 1.0694679022674067, swing_ankle: 0.9705464247891245, hip_adduction: 0.9864250737589055}
    pd_gains:
      upper_body: {kp: 36.867693950398454, kd: 1.1067792049177212}
      inter_leg: {kp: 28.058895877989485, kd: 0.21788174719511855}
      stance_knee: {kp: 39.70184677467003, kd: 1.262409864532644}
      swing_knee: {kp: 2.711626231616774, kd: 0.05743482240386141}
      stance_ankle: {kp: 34.44425713156501, kd: 0.36520997253579346}
      swing_ankle: {kp: 6.807991387415185, kd: 0.42710461246298537}
      hip_adduction: {kp: 15.534439637254522, kd: 1.078415489542143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062419267318173696, phi_a_st: -0.2632085575118551, dphi_b: -0.03282232437589066, dphi_k_st: 0.03918517515113788, dphi_k_sw: -0.048383535033838354, dphi_a_st: -0.03288436465047594, bias: -0.46819085763229806}
      inter_leg: {phi_t_st: -0.021272566787776767, phi_il: -0.02497048746416637, phi_k_st: 0.06240240764444732, phi_k_sw: -0.1994579769008372, phi_a_st: 0.051644983653473024, dphi_il: -0.20892489302766273, bias: 0.5251060030152599}
      stance_knee: {phi_k_st: -0.019839052782344293, dphi_k_st: 0.10113079826516884, bias: 0.07915795244855038}
      swing_knee: {phi_k_sw: 0.05929772006418685, dphi_k_sw: 0.03605076795120611, bias: -0.11571623505761994}
      stance_ankle: {phi_b: -0.05364891652773714, phi_k_st: -0.004438106333720981, phi_a_st: 0.04181083431250828, phi_a_sw: 0.12934361512131984, dphi_t_st: -0.06742130083562535, dphi_il: 0.0024561870558387, dphi_k_st: -0.036357114574752554, dphi_a_st: -0.03531392169807475, dphi_a_sw: 0.011542713047834037, bias: -0.5805978321759526}
      swing_ankle: {phi_a_sw: 0.037099091955348024, dphi_a_sw: -0.11769172873545128, bias: 0.08082631740044734}
      hip_adduction: {phi_a_st: 0.18843766847106017, dphi_a_st: 0.03198391928152496, phi_roll: 0.005941592147481366, phi_yaw: -0.08488639301939754, phi_add: 0.07615480185941718, dphi_roll: 0.14329979300421633, dphi_yaw: 0.07578859327240761, dphi_add: -0.053409318103483705, bias: 0.20402831608711014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9033663700107243, inter_leg: 1.0087627327143855, stance_knee: 1.0489556633486268, swing_knee: 0.8274542451891068, stance_ankle: 1.005787777281025, swing_ankle: 0.9590767690588744, hip_adduction: 1.006277919788358}
    pd_gains:
      upper_body: {kp: 36.87099857817007, kd: 1.0923766348528854}
      inter_leg: {kp: 28.03970663955992, kd: 0.24767496811128403}
      stance_knee: {kp: 39.68639280894938, kd: 1.2635041861145129}
      swing_knee: {kp: 2.6932992666661115, kd: 0.08001432771177262}
      stance_ankle: {kp: 34.483585660428325, kd: 0.38895417315534986}
      swing_ankle: {kp: 6.823405132480325, kd: 0.4386282633936497}
      hip_adduction: {kp: 15.5237497340583, kd: 1.036463646595354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05831914867533185, phi_a_st: -0.2649961636787895, dphi_b: -0.025754105033770576, dphi_k_st: 0.04308584823679207, dphi_k_sw: -0.025111771649348157, dphi_a_st: 0.026208999297271964, bias: -0.46305603900775766}
      inter_leg: {phi_t_st: -0.004881544901579348, phi_il: -0.04071032547962833, phi_k_st: 0.06053262968047184, phi_k_sw: -0.2058366840153893, phi_a_st: 0.03969314268906707, dphi_il: -0.19399056584392996, bias: 0.5473349504632642}
      stance_knee: {phi_k_st: -0.0177943565740085, dphi_k_st: 0.11780189582488236, bias: 0.07917387497952895}
      swing_knee: {phi_k_sw: 0.05527786209581137, dphi_k_sw: 0.013998522828191242, bias: -0.13292426352572634}
      stance_ankle: {phi_b: -0.054081219655270775, phi_k_st: 0.008125236587269585, phi_a_st: 0.06722651250008488, phi_a_sw: 0.13749426403420073, dphi_t_st: -0.08046406958250464, dphi_il: -0.0017866207667466107, dphi_k_st: -0.0023691801187276816, dphi_a_st: -0.03740515969443618, dphi_a_sw: -0.006499379955956481, bias: -0.5825525313693835}
      swing_ankle: {phi_a_sw: 0.047994940785964585, dphi_a_sw: -0.03954578816148311, bias: 0.0769044776849339}
      hip_adduction: {phi_a_st: 0.18984528612027105, dphi_a_st: 0.02216717199467371, phi_roll: 0.009145151173765808, phi_yaw: -0.11700314121169592, phi_add: 0.09347817299616146, dphi_roll: 0.15136400024098448, dphi_yaw: 0.07844374687385838, dphi_add: -0.12309641972645696, bias: 0.2127334497759861}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268182247750356, inter_leg: 0.9521599628488503, stance_knee: 1.0516815451703745, swing_knee: 0.8261534173637988, stance_ankle: 1.0210658093067597, swing_ankle: 1.0086018520095752, hip_adduction: 0.9713744810815721}
    pd_gains:
      upper_body: {kp: 36.84844236594055, kd: 1.0831665570179707}
      inter_leg: {kp: 28.057802456936138, kd: 0.21726437656045433}
      stance_knee: {kp: 39.63570751078363, kd: 1.2678678016331821}
      swing_knee: {kp: 2.7028488559870683, kd: 0.06388880544182653}
      stance_ankle: {kp: 34.430644627373546, kd: 0.3583679108204833}
      swing_ankle: {kp: 6.787580029184861, kd: 0.44155754999069524}
      hip_adduction: {kp: 15.510734876428911, kd: 1.0227829263600636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043332257661089085, phi_a_st: -0.2562939052165294, dphi_b: -0.03978701508685463, dphi_k_st: 0.06661717930927592, dphi_k_sw: -0.044328812066492494, dphi_a_st: -0.018508013335138934, bias: -0.48452547339097346}
      inter_leg: {phi_t_st: -0.050819216992504704, phi_il: -0.016259391849627044, phi_k_st: 0.057855809802230054, phi_k_sw: -0.20561025124775106, phi_a_st: 0.028579852287005138, dphi_il: -0.21706510780120328, bias: 0.5298169776427835}
      stance_knee: {phi_k_st: -0.01890795351202149, dphi_k_st: 0.10567817765055863, bias: 0.08043837626150936}
      swing_knee: {phi_k_sw: 0.056195637886591876, dphi_k_sw: 0.03332964357962314, bias: -0.1098317331401813}
      stance_ankle: {phi_b: -0.06036383883460234, phi_k_st: 0.0037795428076592874, phi_a_st: 0.08032033551869931, phi_a_sw: 0.10597476254198063, dphi_t_st: -0.06225010886302133, dphi_il: -0.009093412249958837, dphi_k_st: -0.03208452916352069, dphi_a_st: -0.022579985266732498, dphi_a_sw: 0.0036234771589578217, bias: -0.5788690994417613}
      swing_ankle: {phi_a_sw: 0.052767595633038025, dphi_a_sw: -0.1168514276867221, bias: 0.10604526434134609}
      hip_adduction: {phi_a_st: 0.1922659074002856, dphi_a_st: 0.015610267963234161, phi_roll: -0.009545353624500893, phi_yaw: -0.1033568598414929, phi_add: 0.07988187411112485, dphi_roll: 0.14995508357455486, dphi_yaw: 0.09443246523398964, dphi_add: -0.07534743609529893, bias: 0.22203835929763838}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247943213854971, inter_leg: 0.9789975041735018, stance_knee: 1.010642041293276, swing_knee: 0.8404874281733951, stance_ankle: 1.0369650708906464, swing_ankle: 0.9752001748668963, hip_adduction: 0.9589650946700377}
    pd_gains:
      upper_body: {kp: 36.85851412597743, kd: 1.1068963129303209}
      inter_leg: {kp: 28.026648507604982, kd: 0.22265746707452866}
      stance_knee: {kp: 39.673894748313316, kd: 1.2361176863935406}
      swing_knee: {kp: 2.7238796353829833, kd: 0.08059676466068985}
      stance_ankle: {kp: 34.448757318202205, kd: 0.3496605891455106}
      swing_ankle: {kp: 6.802179664372444, kd: 0.42568248893841504}
      hip_adduction: {kp: 15.530399086609336, kd: 1.032297997008644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06739950765219985, phi_a_st: -0.24794682798216808, dphi_b: -0.024681834167010974, dphi_k_st: 0.03379407752928567, dphi_k_sw: -0.03185023766886953, dphi_a_st: 0.005530096455051864, bias: -0.4610535596816344}
      inter_leg: {phi_t_st: -0.020173270634827822, phi_il: -0.032692891277354474, phi_k_st: 0.07801314533209751, phi_k_sw: -0.22178546453094963, phi_a_st: 0.026688829324055294, dphi_il: -0.21948278725784354, bias: 0.5278125203481774}
      stance_knee: {phi_k_st: -0.022234027669992898, dphi_k_st: 0.07194488660017546, bias: 0.1077575996261135}
      swing_knee: {phi_k_sw: 0.042293644628999975, dphi_k_sw: 0.04770635504593146, bias: -0.10240851672927292}
      stance_ankle: {phi_b: -0.053523778398931396, phi_k_st: -0.01793538863885836, phi_a_st: 0.08314811788857929, phi_a_sw: 0.1253389120286802, dphi_t_st: -0.0689888167271423, dphi_il: -0.005667905688120419, dphi_k_st: -0.0035893730536848386, dphi_a_st: -0.05773317639110788, dphi_a_sw: -0.005108321841723008, bias: -0.5427316223659842}
      swing_ankle: {phi_a_sw: 0.06576573413463085, dphi_a_sw: -0.05991715681538608, bias: 0.07859119148309503}
      hip_adduction: {phi_a_st: 0.19193762993997882, dphi_a_st: 0.025212458206899536, phi_roll: -0.010956218645031556, phi_yaw: -0.09922401365266352, phi_add: 0.08895389408331177, dphi_roll: 0.16051223278910745, dphi_yaw: 0.08469087359665046, dphi_add: -0.12149790590560003, bias: 0.21800397924664697}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309820770777795, inter_leg: 0.9706488989052284, stance_knee: 1.0543274560254132, swing_knee: 0.835577649414243, stance_ankle: 1.0291141364007983, swing_ankle: 0.969678885391242, hip_adduction: 0.9546455843894495}
    pd_gains:
      upper_body: {kp: 36.876714482075954, kd: 1.0956749568073898}
      inter_leg: {kp: 28.04894789600471, kd: 0.20888080125525463}
      stance_knee: {kp: 39.630343953830454, kd: 1.2594432525358137}
      swing_knee: {kp: 2.7206303708527546, kd: 0.06125059793664901}
      stance_ankle: {kp: 34.441663864378086, kd: 0.353660434383067}
      swing_ankle: {kp: 6.833081670044003, kd: 0.4466067573839093}
      hip_adduction: {kp: 15.530251456506958, kd: 1.0301747320022279}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05038998843735233, phi_a_st: -0.25640856268614437, dphi_b: -0.03193074180291168, dphi_k_st: 0.03874179206666538, dphi_k_sw: -0.04151588073908106, dphi_a_st: -0.0334062851283651, bias: -0.4717875083460079}
      inter_leg: {phi_t_st: -0.028130284289159195, phi_il: -0.018885956779172874, phi_k_st: 0.048938563929969446, phi_k_sw: -0.19882354135859326, phi_a_st: 0.031230670363130555, dphi_il: -0.1940268241201096, bias: 0.5266358631807132}
      stance_knee: {phi_k_st: -0.029048036649586374, dphi_k_st: 0.1387647342797324, bias: 0.08558904019961035}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.03500824635307804, bias: -0.11053185160609388}
      stance_ankle: {phi_b: -0.055946195892610705, phi_k_st: -0.016525071086090165, phi_a_st: 0.05197331828500115, phi_a_sw: 0.1566339320077122, dphi_t_st: -0.08323964493520142, dphi_il: -0.007617910833779993, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.04351209102238095, dphi_a_sw: 0.0009889369995183905, bias: -0.5321313463658792}
      swing_ankle: {phi_a_sw: 0.05634453797350211, dphi_a_sw: -0.04112384445056197, bias: 0.053646027976513286}
      hip_adduction: {phi_a_st: 0.17857679352879768, dphi_a_st: 0.029638196474943788, phi_roll: 0.0018412678425306795, phi_yaw: -0.10053895913756872, phi_add: 0.10618567649274546, dphi_roll: 0.1613821360805555, dphi_yaw: 0.08265058711819985, dphi_add: -0.12823009015498268, bias: 0.21688870620909323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295024502913243, inter_leg: 0.9894630039184853, stance_knee: 1.0560175277748414, swing_knee: 0.8370041448099462, stance_ankle: 1.0742919458746378, swing_ankle: 0.968707696322904, hip_adduction: 0.9517182732607508}
    pd_gains:
      upper_body: {kp: 36.86052728022935, kd: 1.0943975037582938}
      inter_leg: {kp: 28.06652279735986, kd: 0.22620474393269022}
      stance_knee: {kp: 39.686515409698494, kd: 1.263992780874011}
      swing_knee: {kp: 2.683365090823661, kd: 0.07239119978104823}
      stance_ankle: {kp: 34.436197898432425, kd: 0.3467684428395516}
      swing_ankle: {kp: 6.808861978973736, kd: 0.44365477556964306}
      hip_adduction: {kp: 15.533178043806918, kd: 1.023470581704439}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050102384912756315, phi_a_st: -0.27730856308026647, dphi_b: 0.000563252970836673, dphi_k_st: 0.03462642926730859, dphi_k_sw: -0.034251520316476394, dphi_a_st: -0.010629416008131503, bias: -0.4724597858056739}
      inter_leg: {phi_t_st: -0.020641358576050393, phi_il: -0.018366785680635673, phi_k_st: 0.05524562932613297, phi_k_sw: -0.21624515410868328, phi_a_st: 0.033453265748582435, dphi_il: -0.20318416376060797, bias: 0.5202597509016382}
      stance_knee: {phi_k_st: -0.022317947890770556, dphi_k_st: 0.084397909666141, bias: 0.10803515080727898}
      swing_knee: {phi_k_sw: 0.06047419393916587, dphi_k_sw: 0.03944679670911712, bias: -0.10294845341214426}
      stance_ankle: {phi_b: -0.05323818387764821, phi_k_st: -0.007479300473696086, phi_a_st: 0.04375453530985305, phi_a_sw: 0.16103985583740404, dphi_t_st: -0.08833640001184404, dphi_il: -0.017677235321888682, dphi_k_st: 0.0017458582176779023, dphi_a_st: 0.002168382190788213, dphi_a_sw: -0.0074530127502364495, bias: -0.5752660249435451}
      swing_ankle: {phi_a_sw: 0.05404967713506619, dphi_a_sw: -0.10584821745072984, bias: 0.10077640619788213}
      hip_adduction: {phi_a_st: 0.17292835880997037, dphi_a_st: 0.046995056811106516, phi_roll: 0.0008677267732260692, phi_yaw: -0.08634331394368164, phi_add: 0.0679941626639803, dphi_roll: 0.1438784001779191, dphi_yaw: 0.09897272309383556, dphi_add: -0.14040633926723828, bias: 0.20961346820493348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438244010069209, inter_leg: 0.9967205880119404, stance_knee: 1.0294729502248854, swing_knee: 0.8368250293497885, stance_ankle: 1.0347733249364794, swing_ankle: 0.9664234045881498, hip_adduction: 0.9544112802154971}
    pd_gains:
      upper_body: {kp: 36.85636737026831, kd: 1.0806922774507954}
      inter_leg: {kp: 28.05481886784981, kd: 0.21482712572405696}
      stance_knee: {kp: 39.7070898176692, kd: 1.2312282046378213}
      swing_knee: {kp: 2.7020672039338027, kd: 0.07024932619008244}
      stance_ankle: {kp: 34.44748898559874, kd: 0.3459343930938921}
      swing_ankle: {kp: 6.8106751974099184, kd: 0.4153079646643804}
      hip_adduction: {kp: 15.53363783430345, kd: 1.033893827000352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05488611416476687, phi_a_st: -0.25705210263237155, dphi_b: -0.021187105396110732, dphi_k_st: 0.031318254937420534, dphi_k_sw: -0.05483345138884393, dphi_a_st: -0.005716226188993744, bias: -0.46620244800828664}
      inter_leg: {phi_t_st: -0.02665610898731834, phi_il: 0.004597838586927026, phi_k_st: 0.06697761000207278, phi_k_sw: -0.2019802767403273, phi_a_st: 0.03790986103646973, dphi_il: -0.2408075733056595, bias: 0.5401831155436017}
      stance_knee: {phi_k_st: -0.02478558309565351, dphi_k_st: 0.08241743853710433, bias: 0.11471606318324552}
      swing_knee: {phi_k_sw: 0.06797371933439744, dphi_k_sw: 0.042130027555519145, bias: -0.12188287402725266}
      stance_ankle: {phi_b: -0.05513511278775437, phi_k_st: -0.017801414407824217, phi_a_st: 0.07395008753943381, phi_a_sw: 0.13386088963732834, dphi_t_st: -0.06298758666157579, dphi_il: -0.011216239010115776, dphi_k_st: -0.0314008106230743, dphi_a_st: -0.016139012728826375, dphi_a_sw: -0.008611241094079077, bias: -0.5554998471396946}
      swing_ankle: {phi_a_sw: 0.0330970550092794, dphi_a_sw: -0.11293444027457135, bias: 0.11589731097084206}
      hip_adduction: {phi_a_st: 0.19612272397783456, dphi_a_st: 0.03701057146597059, phi_roll: -0.014464764051611564, phi_yaw: -0.10510712898275432, phi_add: 0.08637624498645378, dphi_roll: 0.1502765313219468, dphi_yaw: 0.07265597981796611, dphi_add: -0.0794063966561564, bias: 0.2173491023990738}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8996282303153487, inter_leg: 1.0034132111196499, stance_knee: 1.0453452420037412, swing_knee: 0.8234285422038942, stance_ankle: 0.9960394377215857, swing_ankle: 0.954532491541904, hip_adduction: 1.0077820080901554}
    pd_gains:
      upper_body: {kp: 36.8811007274929, kd: 1.1079385497485281}
      inter_leg: {kp: 28.04326701863422, kd: 0.2489049475915231}
      stance_knee: {kp: 39.68437142782284, kd: 1.2731787405089936}
      swing_knee: {kp: 2.692118360470911, kd: 0.0885777964215275}
      stance_ankle: {kp: 34.491796476374624, kd: 0.38202584057375544}
      swing_ankle: {kp: 6.820942774131723, kd: 0.4390171825775433}
      hip_adduction: {kp: 15.528232805699941, kd: 1.043145850400605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05761035972474896, phi_a_st: -0.26515455932730203, dphi_b: -0.02093529170052194, dphi_k_st: 0.04970874915433746, dphi_k_sw: -0.03958381696097579, dphi_a_st: 0.0302212240111091, bias: -0.47644470079675655}
      inter_leg: {phi_t_st: -0.007454238151800534, phi_il: -0.04308685894960727, phi_k_st: 0.06712234760012747, phi_k_sw: -0.2010380009233465, phi_a_st: 0.031312769405647624, dphi_il: -0.20695526869717226, bias: 0.5455287232442536}
      stance_knee: {phi_k_st: -0.02319118735376013, dphi_k_st: 0.12302713065442247, bias: 0.07861697288075879}
      swing_knee: {phi_k_sw: 0.050242551047963366, dphi_k_sw: 0.01783710583870017, bias: -0.1270909584891238}
      stance_ankle: {phi_b: -0.04223532266171615, phi_k_st: 0.0024858323167962024, phi_a_st: 0.06259661876827054, phi_a_sw: 0.14225444426976372, dphi_t_st: -0.07366095152039462, dphi_il: 0.004789509563379457, dphi_k_st: -0.014385231856086585, dphi_a_st: -0.03535124973965927, dphi_a_sw: 0.0009729900283675493, bias: -0.5757215231532096}
      swing_ankle: {phi_a_sw: 0.041544032274640326, dphi_a_sw: -0.027595751636169064, bias: 0.0834220472713992}
      hip_adduction: {phi_a_st: 0.20763920534607094, dphi_a_st: 0.03135931063409188, phi_roll: 0.00809558753190842, phi_yaw: -0.10375730389581797, phi_add: 0.07745120573032588, dphi_roll: 0.1502915621380082, dphi_yaw: 0.0985061609988517, dphi_add: -0.1206779652245444, bias: 0.20817162089236368}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352339193050024, inter_leg: 0.9757142346516325, stance_knee: 1.008667823252797, swing_knee: 0.8205204927778346, stance_ankle: 1.0239392560515639, swing_ankle: 0.9648878913496688, hip_adduction: 0.9700058871035719}
    pd_gains:
      upper_body: {kp: 36.87411077662649, kd: 1.0810268612818237}
      inter_leg: {kp: 28.06339555194597, kd: 0.23328541372309042}
      stance_knee: {kp: 39.647619447686765, kd: 1.2558056956060983}
      swing_knee: {kp: 2.6980386393855373, kd: 0.06755198218951437}
      stance_ankle: {kp: 34.43731211639169, kd: 0.3773390055736383}
      swing_ankle: {kp: 6.806540561478536, kd: 0.4350418314304743}
      hip_adduction: {kp: 15.535348637174733, kd: 1.072285116530184}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06311710178725595, phi_a_st: -0.2478874354849619, dphi_b: -0.013762536920537131, dphi_k_st: 0.0778222832363267, dphi_k_sw: -0.04063001255705755, dphi_a_st: -0.005116408342175705, bias: -0.465873129699023}
      inter_leg: {phi_t_st: -0.018935719385339236, phi_il: -0.0556369020120746, phi_k_st: 0.05217973832884841, phi_k_sw: -0.21057260196018973, phi_a_st: 0.0400529215997107, dphi_il: -0.21444461303511278, bias: 0.5215090767131515}
      stance_knee: {phi_k_st: -0.024628226982073544, dphi_k_st: 0.11912181150255738, bias: 0.08389846413214787}
      swing_knee: {phi_k_sw: 0.071026479336954, dphi_k_sw: 0.04579516452939855, bias: -0.11875881607187694}
      stance_ankle: {phi_b: -0.039795859126643955, phi_k_st: -0.0013151443096989335, phi_a_st: 0.06301975724482714, phi_a_sw: 0.1295989659363632, dphi_t_st: -0.07569358007125249, dphi_il: -0.0033995520906963733, dphi_k_st: -0.04301799401066228, dphi_a_st: -0.012502419831263246, dphi_a_sw: 0.006982473958591503, bias: -0.546170371808238}
      swing_ankle: {phi_a_sw: 0.05159410132405601, dphi_a_sw: -0.10203529471825605, bias: 0.09533735119381265}
      hip_adduction: {phi_a_st: 0.1766458111307873, dphi_a_st: 0.04235215415255683, phi_roll: -0.005768597381535827, phi_yaw: -0.10370057840217423, phi_add: 0.07841756964047981, dphi_roll: 0.14505514221324048, dphi_yaw: 0.06717179825882821, dphi_add: -0.06159017560676918, bias: 0.20542896184045353}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9622465439938793, inter_leg: 0.9517269747232872, stance_knee: 1.009403614463167, swing_knee: 0.7734705016277318, stance_ankle: 1.0318907798690438, swing_ankle: 1.006977597641604, hip_adduction: 0.9636206524214008}
    pd_gains:
      upper_body: {kp: 36.86019121017794, kd: 1.1012856058767135}
      inter_leg: {kp: 28.048445779204748, kd: 0.21787734569506848}
      stance_knee: {kp: 39.639265103719694, kd: 1.2717875893773642}
      swing_knee: {kp: 2.728652432727277, kd: 0.06327642381743809}
      stance_ankle: {kp: 34.45972680736505, kd: 0.32299982522905424}
      swing_ankle: {kp: 6.837949399956861, kd: 0.4259040983999263}
      hip_adduction: {kp: 15.506638915544524, kd: 1.0367727942535483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05247360814945813, phi_a_st: -0.2605523934062093, dphi_b: -0.015561222082827739, dphi_k_st: 0.04273610159704392, dphi_k_sw: -0.037258228602840636, dphi_a_st: -0.015093387139694707, bias: -0.4744593529877134}
      inter_leg: {phi_t_st: -0.033366783209763114, phi_il: -0.034095329843905356, phi_k_st: 0.054260352824505004, phi_k_sw: -0.20914432584298573, phi_a_st: 0.02701505231275745, dphi_il: -0.23243161764629075, bias: 0.5238996624084276}
      stance_knee: {phi_k_st: -0.021683367135915173, dphi_k_st: 0.09336792975354191, bias: 0.08720467095856657}
      swing_knee: {phi_k_sw: 0.03323524593034406, dphi_k_sw: 0.034642572529807396, bias: -0.10021194157491325}
      stance_ankle: {phi_b: -0.045935980162937366, phi_k_st: -0.019093999126055174, phi_a_st: 0.08668949511036919, phi_a_sw: 0.12430912546818229, dphi_t_st: -0.06491384429926923, dphi_il: -0.018483342230980377, dphi_k_st: 0.002423161026790197, dphi_a_st: -0.05655777274128798, dphi_a_sw: -0.0007842079153991786, bias: -0.560670373307527}
      swing_ankle: {phi_a_sw: 0.04537006717951723, dphi_a_sw: -0.14257140797622436, bias: 0.07041667962186705}
      hip_adduction: {phi_a_st: 0.17958558191778473, dphi_a_st: 0.020733761314382017, phi_roll: 0.0006538285867501944, phi_yaw: -0.09600736875642941, phi_add: 0.0785062378840281, dphi_roll: 0.10621330537138388, dphi_yaw: 0.09292491327635086, dphi_add: -0.16094615490780387, bias: 0.19821556393890907}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9297368378462223, inter_leg: 0.9669789909380769, stance_knee: 1.059010986544057, swing_knee: 0.8315449868896896, stance_ankle: 1.0262123414618458, swing_ankle: 1.0077153240829124, hip_adduction: 0.9645532230390848}
    pd_gains:
      upper_body: {kp: 36.86940178332959, kd: 1.0988212926560434}
      inter_leg: {kp: 28.060985901287136, kd: 0.2268407144086172}
      stance_knee: {kp: 39.628752078110935, kd: 1.2485132570973732}
      swing_knee: {kp: 2.72175118434067, kd: 0.06280854992107911}
      stance_ankle: {kp: 34.45581864277435, kd: 0.3516189020414737}
      swing_ankle: {kp: 6.7981673870692125, kd: 0.4261733725236257}
      hip_adduction: {kp: 15.505073892564118, kd: 1.0301901618823588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040966922417596384, phi_a_st: -0.22656830067913816, dphi_b: -0.04998112256076917, dphi_k_st: 0.06445941625347107, dphi_k_sw: -0.042858999396653115, dphi_a_st: -0.01762421247824295, bias: -0.4577720876125639}
      inter_leg: {phi_t_st: -0.044146582663534946, phi_il: -0.021898897563047054, phi_k_st: 0.04705607026388119, phi_k_sw: -0.21849920200209796, phi_a_st: 0.02798980152197352, dphi_il: -0.19099465271686242, bias: 0.5255916030000134}
      stance_knee: {phi_k_st: -0.020156735944877102, dphi_k_st: 0.13391361935905888, bias: 0.08365194454514437}
      swing_knee: {phi_k_sw: 0.07069052119481062, dphi_k_sw: 0.0347477482357266, bias: -0.11371083008637371}
      stance_ankle: {phi_b: -0.03972938560663004, phi_k_st: -0.017999087938367287, phi_a_st: 0.06088688714756476, phi_a_sw: 0.15341218431357392, dphi_t_st: -0.057051097790729866, dphi_il: -0.0027075680364968867, dphi_k_st: -0.008297437680836038, dphi_a_st: -0.0141056493828725, dphi_a_sw: -0.01856834689107178, bias: -0.5351320885942444}
      swing_ankle: {phi_a_sw: 0.047447968270024544, dphi_a_sw: -0.038718668052029864, bias: 0.05115999436529021}
      hip_adduction: {phi_a_st: 0.18031273807115458, dphi_a_st: 0.02802397317557364, phi_roll: -0.0072634066720136305, phi_yaw: -0.10655628903597143, phi_add: 0.10396445292277985, dphi_roll: 0.17324510323309208, dphi_yaw: 0.09992366871603181, dphi_add: -0.07885536356204005, bias: 0.20325811805457045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.898999306555696, inter_leg: 0.9508233102875127, stance_knee: 1.0082517086354414, swing_knee: 0.8128197802642356, stance_ankle: 1.0335695252631873, swing_ankle: 1.0063854166715929, hip_adduction: 0.9608335387084068}
    pd_gains:
      upper_body: {kp: 36.86434903043015, kd: 1.1137311416334075}
      inter_leg: {kp: 28.04850542879517, kd: 0.22422904348904016}
      stance_knee: {kp: 39.63752778008718, kd: 1.2583423292542832}
      swing_knee: {kp: 2.7272604066669377, kd: 0.05632102275276888}
      stance_ankle: {kp: 34.45473197111582, kd: 0.3674324999282033}
      swing_ankle: {kp: 6.841452588628397, kd: 0.43027943032082405}
      hip_adduction: {kp: 15.497041415632863, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04423075176755521, phi_a_st: -0.22671069009117076, dphi_b: -0.04159390075738663, dphi_k_st: 0.06461335411655289, dphi_k_sw: -0.03880208578282888, dphi_a_st: -0.014721487419612057, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.049174737193898456, phi_il: -0.022682030506674597, phi_k_st: 0.0597225139586246, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03352450724427069, dphi_il: -0.19525885639681526, bias: 0.5203469649151079}
      stance_knee: {phi_k_st: -0.018732211828142577, dphi_k_st: 0.13639835145188361, bias: 0.08805210440641138}
      swing_knee: {phi_k_sw: 0.06377847979632266, dphi_k_sw: 0.03373305885258022, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.06586680758475916, phi_k_st: 0.008075020709556383, phi_a_st: 0.06044158279495777, phi_a_sw: 0.13596270425138846, dphi_t_st: -0.06918264348726474, dphi_il: -0.013512191961218068, dphi_k_st: -0.0006041903092963521, dphi_a_st: -0.059560297614499956, dphi_a_sw: 0.0003232055912323105, bias: -0.5422812804126753}
      swing_ankle: {phi_a_sw: 0.04984680979424494, dphi_a_sw: -0.03449326098257387, bias: 0.04302403039496679}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.03746784348639963, phi_roll: 0.009552967431253107, phi_yaw: -0.10717953889081472, phi_add: 0.09956008383981962, dphi_roll: 0.16852940637454286, dphi_yaw: 0.0959117308971457, dphi_add: -0.06795191650297666, bias: 0.21262458167168793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9055634586381894, inter_leg: 1.0088852987612893, stance_knee: 1.03576614017105, swing_knee: 0.8230732331163032, stance_ankle: 0.9897600233077022, swing_ankle: 0.9730166361460459, hip_adduction: 1.0096143811651535}
    pd_gains:
      upper_body: {kp: 36.875650643354554, kd: 1.1004256531625198}
      inter_leg: {kp: 28.033240381633025, kd: 0.24263309286920903}
      stance_knee: {kp: 39.63153827133603, kd: 1.26689665583001}
      swing_knee: {kp: 2.6923481269214142, kd: 0.062488602149383}
      stance_ankle: {kp: 34.47761516503899, kd: 0.3492116630148656}
      swing_ankle: {kp: 6.790388833680203, kd: 0.43926951419179805}
      hip_adduction: {kp: 15.510520485255654, kd: 1.0426779229453518}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0617207149175008, phi_a_st: -0.26758825283465865, dphi_b: -0.03698813739944603, dphi_k_st: 0.03941142062028431, dphi_k_sw: -0.05690967320507562, dphi_a_st: 0.02825178759999993, bias: -0.4623204152878874}
      inter_leg: {phi_t_st: -0.00897566465885247, phi_il: -0.04531690572386898, phi_k_st: 0.04553602037396145, phi_k_sw: -0.203785436918558, phi_a_st: 0.026883429326543896, dphi_il: -0.20416752892914472, bias: 0.5432640552368841}
      stance_knee: {phi_k_st: -0.023968308098608396, dphi_k_st: 0.0886051543818553, bias: 0.06707709939513161}
      swing_knee: {phi_k_sw: 0.06433147343912937, dphi_k_sw: 0.011419039441949785, bias: -0.11479580583844978}
      stance_ankle: {phi_b: -0.055260130497127996, phi_k_st: 0.002841189220452705, phi_a_st: 0.06806578979849415, phi_a_sw: 0.12960242644207098, dphi_t_st: -0.07584119052795525, dphi_il: -0.006285474013299583, dphi_k_st: -0.010547984506036485, dphi_a_st: -0.015386928135512339, dphi_a_sw: -0.004294671155071194, bias: -0.5593754466297299}
      swing_ankle: {phi_a_sw: 0.0557777334912048, dphi_a_sw: -0.06268695183304705, bias: 0.08125554827642704}
      hip_adduction: {phi_a_st: 0.19582848970290456, dphi_a_st: 0.015313207029333135, phi_roll: 0.010479428252516977, phi_yaw: -0.11048660507418119, phi_add: 0.06891072967368646, dphi_roll: 0.16474804850851255, dphi_yaw: 0.09031835173634903, dphi_add: -0.13314359238866913, bias: 0.2090619312676638}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9298969262853666, inter_leg: 0.9894630039184853, stance_knee: 1.0560175277748414, swing_knee: 0.8346055740859, stance_ankle: 1.0216991311534551, swing_ankle: 0.968707696322904, hip_adduction: 0.9835500755708494}
    pd_gains:
      upper_body: {kp: 36.86664160401667, kd: 1.0904729534136837}
      inter_leg: {kp: 28.058452443775092, kd: 0.22802559260833438}
      stance_knee: {kp: 39.62965948672225, kd: 1.2576082642944724}
      swing_knee: {kp: 2.683365090823661, kd: 0.07239119978104823}
      stance_ankle: {kp: 34.436197898432425, kd: 0.3722565443701388}
      swing_ankle: {kp: 6.790407148398628, kd: 0.44084409753582315}
      hip_adduction: {kp: 15.487170623200875, kd: 1.0252578607051603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04580532217069552, phi_a_st: -0.24888095879299366, dphi_b: -0.026320348150956813, dphi_k_st: 0.03462642926730859, dphi_k_sw: -0.034251520316476394, dphi_a_st: -0.010629416008131503, bias: -0.47072577943176114}
      inter_leg: {phi_t_st: -0.052434098571383675, phi_il: -0.016550372981619023, phi_k_st: 0.07648641348964552, phi_k_sw: -0.20572278100739666, phi_a_st: 0.025347842672438968, dphi_il: -0.20318416376060797, bias: 0.5288294259993126}
      stance_knee: {phi_k_st: -0.021195935173796848, dphi_k_st: 0.11305856681172317, bias: 0.10803515080727898}
      swing_knee: {phi_k_sw: 0.06056982044703702, dphi_k_sw: 0.03258282101097026, bias: -0.10294845341214426}
      stance_ankle: {phi_b: -0.0648909228388961, phi_k_st: 0.0005531565593755379, phi_a_st: 0.06561088807745892, phi_a_sw: 0.10693183969570969, dphi_t_st: -0.06110258115450026, dphi_il: -0.017677235321888682, dphi_k_st: 0.021622765062083226, dphi_a_st: -0.010490682593809744, dphi_a_sw: -0.011112235018376352, bias: -0.5577317740539783}
      swing_ankle: {phi_a_sw: 0.05408727432445612, dphi_a_sw: -0.0864129072031804, bias: 0.038909524786987365}
      hip_adduction: {phi_a_st: 0.17292835880997037, dphi_a_st: 0.046995056811106516, phi_roll: 0.005300396508749389, phi_yaw: -0.08634331394368164, phi_add: 0.08733966334968993, dphi_roll: 0.16799485110667856, dphi_yaw: 0.10033674998252966, dphi_add: -0.14040633926723828, bias: 0.21046690257756182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467573624557579, inter_leg: 0.9641321156930439, stance_knee: 1.0073916826010962, swing_knee: 0.823293261501212, stance_ankle: 1.0389058539825153, swing_ankle: 0.9817932567246501, hip_adduction: 0.9538520935783596}
    pd_gains:
      upper_body: {kp: 36.860456635925146, kd: 1.1075823311639228}
      inter_leg: {kp: 28.06566871519429, kd: 0.2360734559616644}
      stance_knee: {kp: 39.699920197393595, kd: 1.2369590539491526}
      swing_knee: {kp: 2.7036911325997766, kd: 0.06534169621584215}
      stance_ankle: {kp: 34.43540334841147, kd: 0.3651592774553998}
      swing_ankle: {kp: 6.804011707929417, kd: 0.4193320646904697}
      hip_adduction: {kp: 15.520507106345768, kd: 1.043220979802205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06831839090252326, phi_a_st: -0.2758053076095251, dphi_b: -0.030504032104069226, dphi_k_st: 0.04363111675297239, dphi_k_sw: -0.06063869030496235, dphi_a_st: -0.004812044342686295, bias: -0.46857903876084245}
      inter_leg: {phi_t_st: -0.029193900775950313, phi_il: -0.01908631028524426, phi_k_st: 0.06698014455243331, phi_k_sw: -0.19758480156927727, phi_a_st: 0.022216566164307946, dphi_il: -0.21698180613959492, bias: 0.5292537931139047}
      stance_knee: {phi_k_st: -0.032333017344468785, dphi_k_st: 0.10462347653745484, bias: 0.08071529265737211}
      swing_knee: {phi_k_sw: 0.06251190397621757, dphi_k_sw: 0.04340432730357978, bias: -0.1262641986906821}
      stance_ankle: {phi_b: -0.048323493085831754, phi_k_st: 0.0017298844996573252, phi_a_st: 0.07016974951776386, phi_a_sw: 0.15025244432982116, dphi_t_st: -0.07870134794474774, dphi_il: 0.0007677599872934473, dphi_k_st: -0.03575145001303509, dphi_a_st: -0.017686952962012652, dphi_a_sw: -0.001469361088858407, bias: -0.5597282642067684}
      swing_ankle: {phi_a_sw: 0.05552395839876136, dphi_a_sw: -0.06672484514879916, bias: 0.060370184650564575}
      hip_adduction: {phi_a_st: 0.18135023304225215, dphi_a_st: 0.03412152167530199, phi_roll: -0.0038033701355234123, phi_yaw: -0.10746352051523528, phi_add: 0.07740980872235013, dphi_roll: 0.1512111865530472, dphi_yaw: 0.07586451578070545, dphi_add: -0.08330189152321081, bias: 0.22034675696544692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325293182430169, inter_leg: 0.9742228525802912, stance_knee: 1.0275549303993854, swing_knee: 0.8210681850548777, stance_ankle: 1.0211966126504435, swing_ankle: 0.9570135398605126, hip_adduction: 1.004582423349513}
    pd_gains:
      upper_body: {kp: 36.924007078355906, kd: 1.0931733521939055}
      inter_leg: {kp: 28.038714698137717, kd: 0.2312122397150928}
      stance_knee: {kp: 39.68093404862614, kd: 1.2892678437785967}
      swing_knee: {kp: 2.7107858023280866, kd: 0.07809079463124084}
      stance_ankle: {kp: 34.46966350832177, kd: 0.36247510500484464}
      swing_ankle: {kp: 6.817391967742407, kd: 0.4563420509436266}
      hip_adduction: {kp: 15.510039209844786, kd: 1.0400539510171452}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07584190727372632, phi_a_st: -0.21286120723397403, dphi_b: -0.0417289853016293, dphi_k_st: 0.04852287959241863, dphi_k_sw: -0.049707773354563785, dphi_a_st: -0.0031231030351242155, bias: -0.4569598765055176}
      inter_leg: {phi_t_st: -0.01992186151983096, phi_il: -0.03956483005881573, phi_k_st: 0.06698717708216168, phi_k_sw: -0.18217320973281242, phi_a_st: 0.05823267200228809, dphi_il: -0.2172055276091401, bias: 0.5393063150543143}
      stance_knee: {phi_k_st: -0.020874221800258913, dphi_k_st: 0.10972351009489988, bias: 0.09542031279663526}
      swing_knee: {phi_k_sw: 0.04296994319666686, dphi_k_sw: 0.024329174236909567, bias: -0.10155391840606}
      stance_ankle: {phi_b: -0.046906599076434664, phi_k_st: -0.008412281203119307, phi_a_st: 0.05734001250492562, phi_a_sw: 0.12714309682860495, dphi_t_st: -0.06177732802774488, dphi_il: -0.008370322480253082, dphi_k_st: -0.03288865108909262, dphi_a_st: -0.024320322182159078, dphi_a_sw: 0.00823096261647505, bias: -0.5591250721113056}
      swing_ankle: {phi_a_sw: 0.05248993650491608, dphi_a_sw: -0.07993306376519896, bias: 0.09299750943567764}
      hip_adduction: {phi_a_st: 0.1996070714383632, dphi_a_st: 0.06440478734975849, phi_roll: 0.014214679787633818, phi_yaw: -0.12514031213003995, phi_add: 0.11702809454722735, dphi_roll: 0.14266610627383522, dphi_yaw: 0.06107033899999921, dphi_add: -0.11146332735252974, bias: 0.2112427287354459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246432260238228, inter_leg: 0.9721738531124023, stance_knee: 1.0294651754860502, swing_knee: 0.8226522480848062, stance_ankle: 1.0318765262503118, swing_ankle: 0.9586557629331856, hip_adduction: 0.9601745061395887}
    pd_gains:
      upper_body: {kp: 36.91783264047507, kd: 1.0846746831439074}
      inter_leg: {kp: 28.065855558120088, kd: 0.2301302361074982}
      stance_knee: {kp: 39.68293827099603, kd: 1.2657864823289975}
      swing_knee: {kp: 2.720281686220825, kd: 0.07205532292246922}
      stance_ankle: {kp: 34.44351064183827, kd: 0.3508121875336477}
      swing_ankle: {kp: 6.808988429524252, kd: 0.4603658278243179}
      hip_adduction: {kp: 15.508723036891313, kd: 1.016095128352375}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04241499871854365, phi_a_st: -0.2255381512145169, dphi_b: -0.0456076404968388, dphi_k_st: 0.04245258109996114, dphi_k_sw: -0.04323687916251278, dphi_a_st: -0.030535101408546966, bias: -0.46711584412431595}
      inter_leg: {phi_t_st: -0.02604652058729015, phi_il: -0.04130617227606644, phi_k_st: 0.05235833425157714, phi_k_sw: -0.2076914846689408, phi_a_st: 0.058001176640369606, dphi_il: -0.23298597098870225, bias: 0.5417148012643744}
      stance_knee: {phi_k_st: -0.03177886014641623, dphi_k_st: 0.11184585960968223, bias: 0.09443162212004669}
      swing_knee: {phi_k_sw: 0.0658071871025563, dphi_k_sw: 0.021747463906214817, bias: -0.10356995642402107}
      stance_ankle: {phi_b: -0.06259909583824258, phi_k_st: -0.00597365003706278, phi_a_st: 0.060098425210706005, phi_a_sw: 0.1416410592275066, dphi_t_st: -0.07349781082213717, dphi_il: -0.0074263461198881475, dphi_k_st: -0.03161497645194514, dphi_a_st: -0.02711964372991684, dphi_a_sw: -0.002600880060155533, bias: -0.5761168321687589}
      swing_ankle: {phi_a_sw: 0.053759995583535114, dphi_a_sw: -0.11025252571234725, bias: 0.09220341215038048}
      hip_adduction: {phi_a_st: 0.18217843510400814, dphi_a_st: 0.06799534380362209, phi_roll: 0.01070408148717072, phi_yaw: -0.09753696298724276, phi_add: 0.09933919608122999, dphi_roll: 0.12836177141911703, dphi_yaw: 0.06496960999309857, dphi_add: -0.12508975559986835, bias: 0.21232931871633706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9474915896896722, inter_leg: 0.9808134496111508, stance_knee: 1.0295958447162175, swing_knee: 0.8331317371891708, stance_ankle: 1.073733095458792, swing_ankle: 1.0185618149788447, hip_adduction: 0.996719427115304}
    pd_gains:
      upper_body: {kp: 36.87235288868171, kd: 1.08046738252921}
      inter_leg: {kp: 28.04984006716898, kd: 0.22128462730744683}
      stance_knee: {kp: 39.69765289807743, kd: 1.2207136187716154}
      swing_knee: {kp: 2.6790302189852913, kd: 0.07275565511345518}
      stance_ankle: {kp: 34.46790262867188, kd: 0.3563781970221366}
      swing_ankle: {kp: 6.808931109272361, kd: 0.4303304865480585}
      hip_adduction: {kp: 15.55952530871526, kd: 1.0174562863573975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08920339336258724, phi_a_st: -0.23823067172734042, dphi_b: -0.03774293288292785, dphi_k_st: 0.08223260344042249, dphi_k_sw: -0.039998366718784976, dphi_a_st: -0.02955207955036331, bias: -0.4699366683558612}
      inter_leg: {phi_t_st: -0.022318023659074492, phi_il: -0.02182691074318012, phi_k_st: 0.06861445905904663, phi_k_sw: -0.21380098552412719, phi_a_st: 0.02270908176134808, dphi_il: -0.220966798748558, bias: 0.5291956134604406}
      stance_knee: {phi_k_st: -0.024886832517692366, dphi_k_st: 0.098172989705934, bias: 0.07817940571483994}
      swing_knee: {phi_k_sw: 0.0988621567506465, dphi_k_sw: 0.040925774729438286, bias: -0.15374326890505252}
      stance_ankle: {phi_b: -0.06565778333999897, phi_k_st: -0.012106451758170898, phi_a_st: 0.060028922455523874, phi_a_sw: 0.10553236771714547, dphi_t_st: -0.052213677642212686, dphi_il: -0.0040985869461458956, dphi_k_st: 0.0009302469741683326, dphi_a_st: -0.002311350125912087, dphi_a_sw: -0.004548937124587428, bias: -0.5592591198735045}
      swing_ankle: {phi_a_sw: 0.04720108163726937, dphi_a_sw: -0.11406776818359354, bias: 0.04738064322257645}
      hip_adduction: {phi_a_st: 0.17581994533383977, dphi_a_st: 0.019971646013287124, phi_roll: 0.00560413421740164, phi_yaw: -0.10005006672471964, phi_add: 0.061794215033313886, dphi_roll: 0.15844992361564675, dphi_yaw: 0.08442589526719037, dphi_add: -0.06784897583334987, bias: 0.20745624668065982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199954819091977, inter_leg: 0.9575614866673625, stance_knee: 1.0118116607423377, swing_knee: 0.82541047848548, stance_ankle: 1.0216003820348618, swing_ankle: 1.0068036888092813, hip_adduction: 0.96805656968956}
    pd_gains:
      upper_body: {kp: 36.854328228626784, kd: 1.0816527297845762}
      inter_leg: {kp: 28.06222592999062, kd: 0.23551468373313075}
      stance_knee: {kp: 39.63983760089226, kd: 1.2589085099101642}
      swing_knee: {kp: 2.717054878195656, kd: 0.07008944231837537}
      stance_ankle: {kp: 34.43885783678138, kd: 0.3614430228617354}
      swing_ankle: {kp: 6.808345528266884, kd: 0.44134139801882605}
      hip_adduction: {kp: 15.515679319341299, kd: 1.0318789876629166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04325703925874801, phi_a_st: -0.2528620441628507, dphi_b: -0.01802860512832689, dphi_k_st: 0.07975726253082514, dphi_k_sw: -0.03746321291227178, dphi_a_st: -0.011906040755310869, bias: -0.4774454124973939}
      inter_leg: {phi_t_st: -0.019337518487791406, phi_il: -0.040739479398178895, phi_k_st: 0.05277357074586488, phi_k_sw: -0.1943225228784018, phi_a_st: 0.03437672138460669, dphi_il: -0.21467853025114758, bias: 0.5284569071142718}
      stance_knee: {phi_k_st: -0.009318558223171219, dphi_k_st: 0.10715977719388038, bias: 0.0836078758247936}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.042212234039984385, bias: -0.11866823870349158}
      stance_ankle: {phi_b: -0.04377933051652427, phi_k_st: -0.004507052978113059, phi_a_st: 0.06300614942215549, phi_a_sw: 0.10320525357891627, dphi_t_st: -0.05971246967056979, dphi_il: -0.004376998440867018, dphi_k_st: -0.03862655097312988, dphi_a_st: -0.01995601894872497, dphi_a_sw: -0.0007556661579802082, bias: -0.5412389859612675}
      swing_ankle: {phi_a_sw: 0.0542131320140508, dphi_a_sw: -0.1090998658738155, bias: 0.0909973739724161}
      hip_adduction: {phi_a_st: 0.1799424469477772, dphi_a_st: 0.012149029152657927, phi_roll: -0.0008748774555878385, phi_yaw: -0.10292141359043316, phi_add: 0.08166927983339009, dphi_roll: 0.16154624633364698, dphi_yaw: 0.06706708832554775, dphi_add: -0.0804349122491055, bias: 0.21747019159202793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.89583298495166, inter_leg: 0.9739953621620118, stance_knee: 1.0685650643324793, swing_knee: 0.8298505593018403, stance_ankle: 1.075561489592871, swing_ankle: 1.0142785600080688, hip_adduction: 0.9888556937593505}
    pd_gains:
      upper_body: {kp: 36.86646184789273, kd: 1.1036228958029168}
      inter_leg: {kp: 28.04408820201887, kd: 0.22092246696771817}
      stance_knee: {kp: 39.694636264060335, kd: 1.2438341259270724}
      swing_knee: {kp: 2.729220250975856, kd: 0.05737017277529417}
      stance_ankle: {kp: 34.4458315190657, kd: 0.3694125784747533}
      swing_ankle: {kp: 6.82243851883485, kd: 0.4601747981523884}
      hip_adduction: {kp: 15.495250840780843, kd: 1.0742086684742673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05586104795437488, phi_a_st: -0.22668053705910546, dphi_b: -0.03606075783923855, dphi_k_st: 0.035935062890120426, dphi_k_sw: -0.04888032375865645, dphi_a_st: -0.034570420637115636, bias: -0.47334412276718907}
      inter_leg: {phi_t_st: -0.002602581576416246, phi_il: -0.01000956591069239, phi_k_st: 0.07011438614507882, phi_k_sw: -0.2184918989103636, phi_a_st: 0.050012632359493055, dphi_il: -0.2176743950498486, bias: 0.5408627286648968}
      stance_knee: {phi_k_st: -0.018373105148595296, dphi_k_st: 0.11165560203723413, bias: 0.0805582122102743}
      swing_knee: {phi_k_sw: 0.09413111410720162, dphi_k_sw: 0.03286017875296543, bias: -0.11338876965616387}
      stance_ankle: {phi_b: -0.058169996791197935, phi_k_st: -0.00370949478483331, phi_a_st: 0.05357449876087031, phi_a_sw: 0.1557907758619042, dphi_t_st: -0.08468282239555544, dphi_il: 0.008200845529539926, dphi_k_st: 0.002578192712766384, dphi_a_st: -0.002340829336336171, dphi_a_sw: 0.010634393802181308, bias: -0.5805773402033426}
      swing_ankle: {phi_a_sw: 0.02929578356426838, dphi_a_sw: -0.07884450916147842, bias: 0.07966804827168629}
      hip_adduction: {phi_a_st: 0.19042999488889664, dphi_a_st: 0.05743534951162628, phi_roll: -0.005396357053075184, phi_yaw: -0.09686901614390547, phi_add: 0.10489522131317272, dphi_roll: 0.14912291044856768, dphi_yaw: 0.06411489338723365, dphi_add: -0.06208151001936559, bias: 0.20324253595145914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372538455748365, inter_leg: 1.011641613500809, stance_knee: 1.038350038686443, swing_knee: 0.8397473121762096, stance_ankle: 1.0143786943763562, swing_ankle: 0.9668176140372854, hip_adduction: 0.9514819777915945}
    pd_gains:
      upper_body: {kp: 36.84672041114552, kd: 1.0936768926916767}
      inter_leg: {kp: 28.018971085403283, kd: 0.22243355758945135}
      stance_knee: {kp: 39.63004971736095, kd: 1.256730344914881}
      swing_knee: {kp: 2.688342826668437, kd: 0.07293626758404617}
      stance_ankle: {kp: 34.471851783769395, kd: 0.37432321302099497}
      swing_ankle: {kp: 6.779854151021095, kd: 0.43285883889576854}
      hip_adduction: {kp: 15.520126989038214, kd: 1.0126735931404893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0651310730083527, phi_a_st: -0.24938923029993565, dphi_b: -0.028353090485262886, dphi_k_st: 0.040649767840625815, dphi_k_sw: -0.054879841694776596, dphi_a_st: -0.003008445169793333, bias: -0.4770884512252055}
      inter_leg: {phi_t_st: -0.024443073285524128, phi_il: -0.016432135604547184, phi_k_st: 0.07859334234048783, phi_k_sw: -0.1960524357686565, phi_a_st: 0.028272926151258246, dphi_il: -0.19437785368008687, bias: 0.511887470110223}
      stance_knee: {phi_k_st: -0.03004394363891129, dphi_k_st: 0.08335172305784283, bias: 0.11068870656701421}
      swing_knee: {phi_k_sw: 0.05942181378221299, dphi_k_sw: 0.004974951496254923, bias: -0.11389165272172146}
      stance_ankle: {phi_b: -0.042897346148870065, phi_k_st: 0.022376114299636644, phi_a_st: 0.07684449550588554, phi_a_sw: 0.12937137304447735, dphi_t_st: -0.08251169628592916, dphi_il: -0.00681615229962369, dphi_k_st: -0.042612192618394204, dphi_a_st: -0.015830151771482906, dphi_a_sw: -0.013632380714089374, bias: -0.5697920650509685}
      swing_ankle: {phi_a_sw: 0.043236892130314904, dphi_a_sw: -0.10067778184340097, bias: 0.11445492900291825}
      hip_adduction: {phi_a_st: 0.18867761698096808, dphi_a_st: 0.03840317079997494, phi_roll: 0.002668367375956557, phi_yaw: -0.1013733745842038, phi_add: 0.06356862687735486, dphi_roll: 0.15792737522069492, dphi_yaw: 0.09140465404915098, dphi_add: -0.12623065868247596, bias: 0.21354020941599972}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9486941248909773, inter_leg: 1.0082598451959146, stance_knee: 1.03957076347963, swing_knee: 0.8006525648501458, stance_ankle: 1.0660247473809212, swing_ankle: 1.0101980709611849, hip_adduction: 0.9546455843894495}
    pd_gains:
      upper_body: {kp: 36.86061536561806, kd: 1.0792356028664112}
      inter_leg: {kp: 28.040061863408237, kd: 0.20888080125525463}
      stance_knee: {kp: 39.694810671894025, kd: 1.2344102733727373}
      swing_knee: {kp: 2.6853689417384614, kd: 0.06125059793664901}
      stance_ankle: {kp: 34.47642342530784, kd: 0.34881484554957387}
      swing_ankle: {kp: 6.788629166438098, kd: 0.4197805488228645}
      hip_adduction: {kp: 15.515679319341299, kd: 1.0340112152635292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06164135407088892, phi_a_st: -0.2699616871827054, dphi_b: -0.02420348377395539, dphi_k_st: 0.03874179206666538, dphi_k_sw: -0.03147882173058982, dphi_a_st: -0.005432250824660672, bias: -0.4717875083460079}
      inter_leg: {phi_t_st: -0.01819236190719811, phi_il: -0.01659883719658254, phi_k_st: 0.04496268900164765, phi_k_sw: -0.19882354135859326, phi_a_st: 0.031230670363130555, dphi_il: -0.21903821394852735, bias: 0.5284569071142718}
      stance_knee: {phi_k_st: -0.04317303790414992, dphi_k_st: 0.1003661016364562, bias: 0.0836078758247936}
      swing_knee: {phi_k_sw: 0.03814253574924714, dphi_k_sw: 0.005822256678589925, bias: -0.14308573888568063}
      stance_ankle: {phi_b: -0.046557677972726794, phi_k_st: 0.017109997117918517, phi_a_st: 0.07837181379804312, phi_a_sw: 0.12781406860928296, dphi_t_st: -0.08323964493520142, dphi_il: -0.007617910833779993, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.053926798231430324, dphi_a_sw: -0.0016647575058089644, bias: -0.5680027959411221}
      swing_ankle: {phi_a_sw: 0.043683638089758406, dphi_a_sw: -0.06551471170381662, bias: 0.06728912187354195}
      hip_adduction: {phi_a_st: 0.15717181229185068, dphi_a_st: 0.03987781712987644, phi_roll: 0.0018412678425306795, phi_yaw: -0.10053895913756872, phi_add: 0.054554406483647566, dphi_roll: 0.12132008022171212, dphi_yaw: 0.08900427670958172, dphi_add: -0.08440698219728861, bias: 0.21440923124677352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279842054923018, inter_leg: 0.9631267999666482, stance_knee: 1.0481198551913955, swing_knee: 0.8284421071689857, stance_ankle: 1.0175459803484646, swing_ankle: 1.0053823643999997, hip_adduction: 0.9840274320981479}
    pd_gains:
      upper_body: {kp: 36.86732009900227, kd: 1.0900604448764732}
      inter_leg: {kp: 28.056903108026738, kd: 0.22251802754099564}
      stance_knee: {kp: 39.62775356728009, kd: 1.266508394547985}
      swing_knee: {kp: 2.6952999303124066, kd: 0.05701022622208222}
      stance_ankle: {kp: 34.46455997403954, kd: 0.3559295823965537}
      swing_ankle: {kp: 6.824620763129767, kd: 0.4305306835225059}
      hip_adduction: {kp: 15.491600713118315, kd: 1.0842785089521605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04883600003802078, phi_a_st: -0.22630907458404528, dphi_b: -0.028567925235535616, dphi_k_st: 0.06174159600489383, dphi_k_sw: -0.029968171653688685, dphi_a_st: -0.012023613600285246, bias: -0.47543879966439195}
      inter_leg: {phi_t_st: -0.05503194542281446, phi_il: -0.020022363712374175, phi_k_st: 0.08047565390308001, phi_k_sw: -0.205381498109102, phi_a_st: 0.031039886961802918, dphi_il: -0.19196408523215414, bias: 0.5265678122625784}
      stance_knee: {phi_k_st: -0.023539906710693014, dphi_k_st: 0.11301518429942455, bias: 0.08432124654689288}
      swing_knee: {phi_k_sw: 0.05739888203210497, dphi_k_sw: 0.035334948331191426, bias: -0.11766833377864949}
      stance_ankle: {phi_b: -0.05521061223809391, phi_k_st: 0.003275392587642927, phi_a_st: 0.06250093979210082, phi_a_sw: 0.10461376107528715, dphi_t_st: -0.05795573237584486, dphi_il: -0.010320810583985578, dphi_k_st: -0.006757652140453124, dphi_a_st: -0.025888694086980572, dphi_a_sw: -0.01806653876315277, bias: -0.5679542454307474}
      swing_ankle: {phi_a_sw: 0.05110324916447555, dphi_a_sw: -0.08606672054579535, bias: 0.04194640598018627}
      hip_adduction: {phi_a_st: 0.17413380559992908, dphi_a_st: 0.008966792310171069, phi_roll: -0.00020379001522166738, phi_yaw: -0.08675846340799347, phi_add: 0.08836699351688293, dphi_roll: 0.16073966785864136, dphi_yaw: 0.09799197488309322, dphi_add: -0.06422274815768848, bias: 0.21112862127790233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199210199216206, inter_leg: 0.9935334511361736, stance_knee: 1.0501685959305773, swing_knee: 0.8300546339118987, stance_ankle: 1.0131249093740118, swing_ankle: 0.9684277644233894, hip_adduction: 0.9487354915006545}
    pd_gains:
      upper_body: {kp: 36.87364070543386, kd: 1.099534203253608}
      inter_leg: {kp: 28.061169416146438, kd: 0.2231330301989167}
      stance_knee: {kp: 39.70544596841978, kd: 1.2645443453687288}
      swing_knee: {kp: 2.711939394659816, kd: 0.06214148326136775}
      stance_ankle: {kp: 34.47648707112015, kd: 0.3170442810800032}
      swing_ankle: {kp: 6.825690343330327, kd: 0.43718666018909774}
      hip_adduction: {kp: 15.543993645632693, kd: 1.028498452088981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040303250438402625, phi_a_st: -0.21834165946535108, dphi_b: -0.03257765856336122, dphi_k_st: 0.0836784265340605, dphi_k_sw: -0.038670835107569766, dphi_a_st: -0.0236660384287367, bias: -0.48701628010078724}
      inter_leg: {phi_t_st: -0.02784791817711899, phi_il: -0.0375881375796062, phi_k_st: 0.04876905495219955, phi_k_sw: -0.18355666495498074, phi_a_st: 0.038121343207607336, dphi_il: -0.21586125961371974, bias: 0.5521853177353246}
      stance_knee: {phi_k_st: -0.036987931017603407, dphi_k_st: 0.10048653626548726, bias: 0.0865407007449916}
      swing_knee: {phi_k_sw: 0.11155935824709301, dphi_k_sw: 0.041320196800205926, bias: -0.11443406371161786}
      stance_ankle: {phi_b: -0.05622440808706995, phi_k_st: -0.012089383661029095, phi_a_st: 0.08930323493392786, phi_a_sw: 0.10951283256652461, dphi_t_st: -0.09451231289791227, dphi_il: -0.0038005570647477982, dphi_k_st: -0.03476381614356133, dphi_a_st: -0.0463061839807215, dphi_a_sw: 0.00360063038856876, bias: -0.5722882446805019}
      swing_ankle: {phi_a_sw: 0.05929257606567422, dphi_a_sw: -0.09965632456346114, bias: 0.10628285164918778}
      hip_adduction: {phi_a_st: 0.18723981279682764, dphi_a_st: 0.033170024825487754, phi_roll: 0.00931557109738321, phi_yaw: -0.10078023907819585, phi_add: 0.1007364156419547, dphi_roll: 0.15927068711683673, dphi_yaw: 0.08247727333310877, dphi_add: -0.12701125465318283, bias: 0.22193691914635688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.898515632242846, inter_leg: 0.972820484839282, stance_knee: 1.0484761900978792, swing_knee: 0.827577534853746, stance_ankle: 1.0111342819218159, swing_ankle: 1.0013695298622138, hip_adduction: 0.990913159939607}
    pd_gains:
      upper_body: {kp: 36.86145208253715, kd: 1.1032414168549887}
      inter_leg: {kp: 28.052272491784453, kd: 0.22698486908865384}
      stance_knee: {kp: 39.62980688665258, kd: 1.2568790923480466}
      swing_knee: {kp: 2.7138464688614383, kd: 0.05698213909945827}
      stance_ankle: {kp: 34.44027163261825, kd: 0.36535554448355273}
      swing_ankle: {kp: 6.8042838373605745, kd: 0.4643207639497658}
      hip_adduction: {kp: 15.490054675072079, kd: 1.0646981678031815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038345181449482235, phi_a_st: -0.20333779547105296, dphi_b: -0.035136412352748204, dphi_k_st: 0.05436797274139688, dphi_k_sw: -0.04523017762254456, dphi_a_st: -0.018400158739379988, bias: -0.4696170938375915}
      inter_leg: {phi_t_st: -0.01536423686949272, phi_il: -0.014172804910741871, phi_k_st: 0.08070100066540045, phi_k_sw: -0.21581383896493017, phi_a_st: 0.03806359397536709, dphi_il: -0.21626719760774002, bias: 0.5493285309584409}
      stance_knee: {phi_k_st: -0.012110094474075588, dphi_k_st: 0.11114297320485822, bias: 0.07735212959849581}
      swing_knee: {phi_k_sw: 0.05862300046316088, dphi_k_sw: 0.039431669409966424, bias: -0.12422377206493977}
      stance_ankle: {phi_b: -0.05954438674265555, phi_k_st: 0.0024016818253676867, phi_a_st: 0.060273182145071276, phi_a_sw: 0.16381748863340395, dphi_t_st: -0.05452886332868058, dphi_il: -0.005869613117067149, dphi_k_st: -0.018285816193347876, dphi_a_st: 0.002545943630169581, dphi_a_sw: -0.013772752099918514, bias: -0.568050317255097}
      swing_ankle: {phi_a_sw: 0.04171470506996247, dphi_a_sw: -0.02758296158968367, bias: 0.043438832370736334}
      hip_adduction: {phi_a_st: 0.20930718915028265, dphi_a_st: 0.028145596726321956, phi_roll: -0.0064081262140550715, phi_yaw: -0.09352583289314151, phi_add: 0.098476475717711, dphi_roll: 0.15196534185338784, dphi_yaw: 0.0990292776686231, dphi_add: -0.07159043238620211, bias: 0.21631683472487118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395943749490615, inter_leg: 0.9736583963548412, stance_knee: 1.0437723814088053, swing_knee: 0.8280022691766753, stance_ankle: 1.0452957101098412, swing_ankle: 1.0136478038487924, hip_adduction: 0.9777041157083218}
    pd_gains:
      upper_body: {kp: 36.926410280385085, kd: 1.097758200378945}
      inter_leg: {kp: 28.059267218163942, kd: 0.2311525857495401}
      stance_knee: {kp: 39.6322302762593, kd: 1.244635181570373}
      swing_knee: {kp: 2.710782868924296, kd: 0.05502785696053904}
      stance_ankle: {kp: 34.446399821224865, kd: 0.3614217355045422}
      swing_ankle: {kp: 6.801281959115788, kd: 0.45118689126231615}
      hip_adduction: {kp: 15.491802790267144, kd: 1.0726424915795352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042293194161124814, phi_a_st: -0.2281383059292566, dphi_b: -0.04432792269980664, dphi_k_st: 0.047695538920487855, dphi_k_sw: -0.045364028736768064, dphi_a_st: 0.005342180749512397, bias: -0.46594958061465297}
      inter_leg: {phi_t_st: -0.018412935789428778, phi_il: -0.01938093271902341, phi_k_st: 0.05794385607515476, phi_k_sw: -0.21355031423114987, phi_a_st: 0.02227294172196124, dphi_il: -0.22193853764144666, bias: 0.5353573692452325}
      stance_knee: {phi_k_st: -0.011927651208814562, dphi_k_st: 0.10062155525022472, bias: 0.0794248818894394}
      swing_knee: {phi_k_sw: 0.04365322709103335, dphi_k_sw: 0.03517196123336225, bias: -0.1046920612858387}
      stance_ankle: {phi_b: -0.060456642209639304, phi_k_st: 0.0038987798404469184, phi_a_st: 0.0627260025376629, phi_a_sw: 0.12068231243092468, dphi_t_st: -0.05463047638222272, dphi_il: 0.0018944154925455443, dphi_k_st: 0.02033188224614662, dphi_a_st: -0.017151209150422786, dphi_a_sw: -0.008037149244971915, bias: -0.5502593624182291}
      swing_ankle: {phi_a_sw: 0.049490119407672645, dphi_a_sw: -0.08373834704597333, bias: 0.09862764522880343}
      hip_adduction: {phi_a_st: 0.17271080267809058, dphi_a_st: 0.029350649114107726, phi_roll: 0.007835275731133035, phi_yaw: -0.09225447577603732, phi_add: 0.11118468894100493, dphi_roll: 0.17118855273579292, dphi_yaw: 0.060164028115600975, dphi_add: -0.11817276200189104, bias: 0.20317375619857028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450691453097436, inter_leg: 0.958005786606748, stance_knee: 1.0007908249929063, swing_knee: 0.8419474390087605, stance_ankle: 1.031398088195747, swing_ankle: 0.9862614780093066, hip_adduction: 0.9799809892242882}
    pd_gains:
      upper_body: {kp: 36.859411540253134, kd: 1.1142573940709823}
      inter_leg: {kp: 28.06136719957081, kd: 0.23374537874747645}
      stance_knee: {kp: 39.707341515885865, kd: 1.2343991635377414}
      swing_knee: {kp: 2.698211835148769, kd: 0.06267829597293964}
      stance_ankle: {kp: 34.44381568820919, kd: 0.35543839241697334}
      swing_ankle: {kp: 6.81575883078735, kd: 0.4164583768004625}
      hip_adduction: {kp: 15.513803930998623, kd: 1.0389011784164726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04631043440552588, phi_a_st: -0.26886673369970093, dphi_b: -0.039041253307169725, dphi_k_st: 0.038910685241861635, dphi_k_sw: -0.060064696350389385, dphi_a_st: -0.013221541780945235, bias: -0.4676403889821283}
      inter_leg: {phi_t_st: -0.02198594477114619, phi_il: -0.014679247954591412, phi_k_st: 0.07531126440466947, phi_k_sw: -0.20906435678811977, phi_a_st: 0.02113375421952616, dphi_il: -0.21330964167407745, bias: 0.5332531875222801}
      stance_knee: {phi_k_st: -0.04121020006956497, dphi_k_st: 0.10334717504501902, bias: 0.0913079296355969}
      swing_knee: {phi_k_sw: 0.07145092397633762, dphi_k_sw: 0.044160147120856405, bias: -0.11573583154657235}
      stance_ankle: {phi_b: -0.05542163370993328, phi_k_st: -0.007708542443551743, phi_a_st: 0.06688856793856363, phi_a_sw: 0.10305386375794752, dphi_t_st: -0.07153142369177282, dphi_il: -0.010868948518721049, dphi_k_st: -0.02875029226455073, dphi_a_st: -0.006979122609500251, dphi_a_sw: 0.006714179349444588, bias: -0.5757938294998282}
      swing_ankle: {phi_a_sw: 0.05906555640849053, dphi_a_sw: -0.055808600212467446, bias: 0.11460610740642321}
      hip_adduction: {phi_a_st: 0.18406304241089877, dphi_a_st: 0.02468904965547844, phi_roll: -0.0032596205247375377, phi_yaw: -0.11042848133234115, phi_add: 0.07204953647616093, dphi_roll: 0.14674473120233475, dphi_yaw: 0.08855865313218152, dphi_add: -0.07621461131784987, bias: 0.20584468861869035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342377040552375, inter_leg: 0.9782170568616961, stance_knee: 1.0205470354517667, swing_knee: 0.8233032636095252, stance_ankle: 1.0625093179829888, swing_ankle: 0.9975028453303986, hip_adduction: 0.9596292180676479}
    pd_gains:
      upper_body: {kp: 36.85551437116169, kd: 1.1142077042580614}
      inter_leg: {kp: 28.06828604276189, kd: 0.2136611930767521}
      stance_knee: {kp: 39.68124820964234, kd: 1.2067445660594383}
      swing_knee: {kp: 2.684178867390438, kd: 0.05731113181587644}
      stance_ankle: {kp: 34.46846412574229, kd: 0.33960418581242546}
      swing_ankle: {kp: 6.773612108337032, kd: 0.47110759139294894}
      hip_adduction: {kp: 15.503937343975345, kd: 1.0227324463636132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06211874509195093, phi_a_st: -0.24599960250309486, dphi_b: -0.05524583472339296, dphi_k_st: 0.08941669696899801, dphi_k_sw: -0.04184858960059221, dphi_a_st: -0.017997080876182497, bias: -0.49119385303840823}
      inter_leg: {phi_t_st: -0.012477849135800802, phi_il: -0.023050086437071494, phi_k_st: 0.0420071497916084, phi_k_sw: -0.22088572064406234, phi_a_st: 0.021300473987990818, dphi_il: -0.23322217477752935, bias: 0.5382746124882225}
      stance_knee: {phi_k_st: -0.03289128452288544, dphi_k_st: 0.09388131597689484, bias: 0.10328964063958868}
      swing_knee: {phi_k_sw: 0.04864226786888496, dphi_k_sw: 0.03274383500338353, bias: -0.13466900878106244}
      stance_ankle: {phi_b: -0.05556397890834937, phi_k_st: -0.005080946822230349, phi_a_st: 0.0546097114567404, phi_a_sw: 0.09721787425216738, dphi_t_st: -0.09069112006415878, dphi_il: -0.013511466675809207, dphi_k_st: -0.013626422086043921, dphi_a_st: -0.009943674688849151, dphi_a_sw: 0.010317273203420624, bias: -0.5553285708611677}
      swing_ankle: {phi_a_sw: 0.057174205999330825, dphi_a_sw: -0.14167198198430953, bias: 0.07164698381357401}
      hip_adduction: {phi_a_st: 0.145489537819379, dphi_a_st: 0.057549909332107865, phi_roll: -0.008047830254472787, phi_yaw: -0.1118649045366674, phi_add: 0.09273654764928717, dphi_roll: 0.1761047528303513, dphi_yaw: 0.08595496372304044, dphi_add: -0.09030100016448135, bias: 0.21424958046029505}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213791568339581, inter_leg: 0.9572780761235308, stance_knee: 1.005287997543527, swing_knee: 0.8152519394445157, stance_ankle: 1.0390749085727915, swing_ankle: 0.9913986103225085, hip_adduction: 0.9706480692257939}
    pd_gains:
      upper_body: {kp: 36.88192928293736, kd: 1.0978492631462884}
      inter_leg: {kp: 28.06891258899626, kd: 0.226469961635996}
      stance_knee: {kp: 39.64265588422788, kd: 1.2421673463709635}
      swing_knee: {kp: 2.721073626422029, kd: 0.08725231715216863}
      stance_ankle: {kp: 34.435070358629645, kd: 0.35367899556282756}
      swing_ankle: {kp: 6.835716857728636, kd: 0.43251552332321824}
      hip_adduction: {kp: 15.525454022134095, kd: 1.0370165852207054}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03770640347625119, phi_a_st: -0.2516019505962472, dphi_b: -0.018649703282489417, dphi_k_st: 0.05503263861394547, dphi_k_sw: -0.03563414672165077, dphi_a_st: -0.01272326413912512, bias: -0.48108949115342264}
      inter_leg: {phi_t_st: -0.016249800905510453, phi_il: -0.020723971025921058, phi_k_st: 0.05458256282135467, phi_k_sw: -0.1966937376329436, phi_a_st: 0.024296531494184037, dphi_il: -0.19172764998521125, bias: 0.5144443653189443}
      stance_knee: {phi_k_st: -0.03125304011858683, dphi_k_st: 0.13573420359216742, bias: 0.10678017114833559}
      swing_knee: {phi_k_sw: 0.04318492528214971, dphi_k_sw: 0.05742748283783149, bias: -0.10428034709699863}
      stance_ankle: {phi_b: -0.032010129717092786, phi_k_st: -0.007607683718366751, phi_a_st: 0.08049716949047793, phi_a_sw: 0.1419161721577376, dphi_t_st: -0.06651860759952223, dphi_il: -0.002754829644132758, dphi_k_st: 0.01500989311804381, dphi_a_st: -0.03943551435934079, dphi_a_sw: 0.010590847536236377, bias: -0.5301173486213927}
      swing_ankle: {phi_a_sw: 0.06875730731056706, dphi_a_sw: -0.057861918330433276, bias: 0.08717440276314585}
      hip_adduction: {phi_a_st: 0.18777687879010335, dphi_a_st: 0.027398491356989352, phi_roll: 0.014958369170807659, phi_yaw: -0.08628502480842558, phi_add: 0.08741899214000672, dphi_roll: 0.15607102475640022, dphi_yaw: 0.09661862829341063, dphi_add: -0.12732463530438068, bias: 0.22006141088709316}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9228855502627833, inter_leg: 0.9877328612628674, stance_knee: 1.0144827740559188, swing_knee: 0.797240948324318, stance_ankle: 1.0260986300887762, swing_ankle: 0.9955807638645814, hip_adduction: 0.9640627083711036}
    pd_gains:
      upper_body: {kp: 36.878611493358285, kd: 1.0926084385055712}
      inter_leg: {kp: 28.072965203090153, kd: 0.20001946320482128}
      stance_knee: {kp: 39.68975347288037, kd: 1.243322265836341}
      swing_knee: {kp: 2.73904894617725, kd: 0.07916775984659481}
      stance_ankle: {kp: 34.473360599326426, kd: 0.35176847012596507}
      swing_ankle: {kp: 6.800887631445822, kd: 0.4245046530977148}
      hip_adduction: {kp: 15.533824479054605, kd: 1.0125854489778796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042483959292274595, phi_a_st: -0.255112247366449, dphi_b: -0.015917308522636415, dphi_k_st: 0.05504048360534835, dphi_k_sw: -0.03661303864906426, dphi_a_st: -0.01643508383550811, bias: -0.4768273479668556}
      inter_leg: {phi_t_st: -0.042639949112053585, phi_il: -0.033639632937868265, phi_k_st: 0.06116128312625057, phi_k_sw: -0.210381740305256, phi_a_st: 0.02957688137723427, dphi_il: -0.18714463883724924, bias: 0.5386549396513998}
      stance_knee: {phi_k_st: -0.0151168478448824, dphi_k_st: 0.09682512326901073, bias: 0.08680791652708211}
      swing_knee: {phi_k_sw: 0.03469008972849729, dphi_k_sw: 0.05204754504403184, bias: -0.14574623325636954}
      stance_ankle: {phi_b: -0.04838419688959802, phi_k_st: 0.003318671348926572, phi_a_st: 0.054391604918023445, phi_a_sw: 0.13535897805067604, dphi_t_st: -0.04521944018574721, dphi_il: -0.000845491863429043, dphi_k_st: 0.002004285875512891, dphi_a_st: -0.057353234698003644, dphi_a_sw: -0.0044526915873064135, bias: -0.5437985469077331}
      swing_ankle: {phi_a_sw: 0.05186246134575553, dphi_a_sw: -0.09110073882362513, bias: 0.0913497311218778}
      hip_adduction: {phi_a_st: 0.15782483373278755, dphi_a_st: 0.036073089429097115, phi_roll: -0.012306594625184979, phi_yaw: -0.09976258260238974, phi_add: 0.07642903193425424, dphi_roll: 0.16934201437024896, dphi_yaw: 0.09991914118337096, dphi_add: -0.15104798715661544, bias: 0.20860308420625168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9386811786637212, inter_leg: 0.9728402791096684, stance_knee: 1.046610487745168, swing_knee: 0.8392011807683851, stance_ankle: 1.0145664756598067, swing_ankle: 1.0190772436112643, hip_adduction: 0.997568057788034}
    pd_gains:
      upper_body: {kp: 36.87578532509563, kd: 1.0829749305858065}
      inter_leg: {kp: 28.051042155295676, kd: 0.21775427125315444}
      stance_knee: {kp: 39.6769923701915, kd: 1.2341207705775017}
      swing_knee: {kp: 2.7201627689292156, kd: 0.05894815200828831}
      stance_ankle: {kp: 34.439604112292066, kd: 0.36214001439082066}
      swing_ankle: {kp: 6.806262593612416, kd: 0.43633635793724895}
      hip_adduction: {kp: 15.552746256702886, kd: 1.0685490662448376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059382719320458334, phi_a_st: -0.20054582941129415, dphi_b: -0.033486497658744, dphi_k_st: 0.05416418824512242, dphi_k_sw: -0.03844489212289201, dphi_a_st: -0.03835174317104324, bias: -0.4583213829293897}
      inter_leg: {phi_t_st: -0.03217459817661851, phi_il: -0.016507463812868477, phi_k_st: 0.06646052298635356, phi_k_sw: -0.20169688673682476, phi_a_st: 0.04829837486846536, dphi_il: -0.22482335915741203, bias: 0.5460944027175484}
      stance_knee: {phi_k_st: -0.00945783635550345, dphi_k_st: 0.10774131277310756, bias: 0.08052741253710277}
      swing_knee: {phi_k_sw: 0.10310676544592638, dphi_k_sw: 0.03828642686148844, bias: -0.11244706940685983}
      stance_ankle: {phi_b: -0.06550553726486161, phi_k_st: -0.008034359666309894, phi_a_st: 0.05318410513013016, phi_a_sw: 0.16713346523085765, dphi_t_st: -0.10002375267399431, dphi_il: -0.0063137527352069974, dphi_k_st: -0.00011933844151661827, dphi_a_st: -0.004144782123147933, dphi_a_sw: -0.004171717267121415, bias: -0.5703142370990649}
      swing_ankle: {phi_a_sw: 0.0413323389972105, dphi_a_sw: -0.10527716575215898, bias: 0.05815389205813169}
      hip_adduction: {phi_a_st: 0.17726106511837414, dphi_a_st: 0.0281214908379398, phi_roll: 0.0006840153770065122, phi_yaw: -0.10079287320628326, phi_add: 0.11402090106102875, dphi_roll: 0.15460978633847025, dphi_yaw: 0.07339207472991952, dphi_add: -0.06301119536358421, bias: 0.20439232851784742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9039779364143963, inter_leg: 1.0027885776273668, stance_knee: 1.0391061787438411, swing_knee: 0.8224461804020271, stance_ankle: 1.0150054382977154, swing_ankle: 0.9545206539298701, hip_adduction: 0.9544533625143726}
    pd_gains:
      upper_body: {kp: 36.8532043122572, kd: 1.089392816309267}
      inter_leg: {kp: 28.038142570632832, kd: 0.20739908044486666}
      stance_knee: {kp: 39.686841293751876, kd: 1.2665671419971187}
      swing_knee: {kp: 2.6950159758798007, kd: 0.07901404661278338}
      stance_ankle: {kp: 34.465809492113046, kd: 0.35959978904959633}
      swing_ankle: {kp: 6.822791053219459, kd: 0.432122763088775}
      hip_adduction: {kp: 15.53914586601791, kd: 1.0229216216731019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05598303200863367, phi_a_st: -0.2689071301184709, dphi_b: -0.020989193169503165, dphi_k_st: 0.05291330159231723, dphi_k_sw: -0.04102143764728768, dphi_a_st: 0.0028286589361010113, bias: -0.470793898462527}
      inter_leg: {phi_t_st: -0.010509914444137321, phi_il: -0.05015298013035793, phi_k_st: 0.050215717473598945, phi_k_sw: -0.2095017261623818, phi_a_st: 0.03487566141141427, dphi_il: -0.21797243526943538, bias: 0.5505065694388656}
      stance_knee: {phi_k_st: -0.016415134916151902, dphi_k_st: 0.09529562793082594, bias: 0.08164816343704244}
      swing_knee: {phi_k_sw: 0.055835544290701124, dphi_k_sw: 0.013471228592513831, bias: -0.10861580863944113}
      stance_ankle: {phi_b: -0.04087794586122684, phi_k_st: 0.005469072055687403, phi_a_st: 0.08465569904218247, phi_a_sw: 0.13944312138578502, dphi_t_st: -0.082111202302154, dphi_il: 0.0012321117431446267, dphi_k_st: -0.009165282672032501, dphi_a_st: -0.03057816749182839, dphi_a_sw: 0.001445458026034819, bias: -0.5732216528420704}
      swing_ankle: {phi_a_sw: 0.02161119061870663, dphi_a_sw: -0.039710992850850335, bias: 0.10512664495413639}
      hip_adduction: {phi_a_st: 0.1946832661327086, dphi_a_st: 0.03593538683860682, phi_roll: 0.012590205301320368, phi_yaw: -0.1182012334834396, phi_add: 0.08028607986082098, dphi_roll: 0.14993656104517492, dphi_yaw: 0.08929792183158793, dphi_add: -0.12386423663733266, bias: 0.2176378030783538}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199366381009609, inter_leg: 0.9662028023353779, stance_knee: 1.0448964751205723, swing_knee: 0.8321023639722741, stance_ankle: 1.0242731550448965, swing_ankle: 0.9998129841370305, hip_adduction: 0.9782804237434334}
    pd_gains:
      upper_body: {kp: 36.88009881553675, kd: 1.0862421454809779}
      inter_leg: {kp: 28.02342081835487, kd: 0.22304974719771684}
      stance_knee: {kp: 39.643299425124845, kd: 1.263819853308349}
      swing_knee: {kp: 2.6886446240587314, kd: 0.0556137406799981}
      stance_ankle: {kp: 34.43808920550255, kd: 0.35039444997254987}
      swing_ankle: {kp: 6.786906247671251, kd: 0.44802425965102405}
      hip_adduction: {kp: 15.539973665419895, kd: 1.033709784716927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05812270007891911, phi_a_st: -0.25768540972857795, dphi_b: -0.02423511339528676, dphi_k_st: 0.05582357724041749, dphi_k_sw: -0.036835106501454974, dphi_a_st: -0.01081257573289052, bias: -0.4716820970019201}
      inter_leg: {phi_t_st: -0.030665630883195315, phi_il: -0.027044627482260546, phi_k_st: 0.07559408586634465, phi_k_sw: -0.21022777323473682, phi_a_st: 0.03600874928219447, dphi_il: -0.20440076610845753, bias: 0.5269313135027581}
      stance_knee: {phi_k_st: -0.010626975923549975, dphi_k_st: 0.1375881697171086, bias: 0.09383725283181396}
      swing_knee: {phi_k_sw: 0.10315428155785597, dphi_k_sw: 0.05501403439394495, bias: -0.09981930494479649}
      stance_ankle: {phi_b: -0.05979892064860101, phi_k_st: -0.008622104542956558, phi_a_st: 0.05247315106561594, phi_a_sw: 0.15427584471645467, dphi_t_st: -0.08767476598418211, dphi_il: -0.019073047664373614, dphi_k_st: 0.031100950706383072, dphi_a_st: -0.050084892686911096, dphi_a_sw: 0.004122403322488177, bias: -0.5533102037437883}
      swing_ankle: {phi_a_sw: 0.05509675183864113, dphi_a_sw: -0.03353442158375929, bias: 0.04952294381306015}
      hip_adduction: {phi_a_st: 0.18686246639653994, dphi_a_st: 0.053271956299919286, phi_roll: -0.007570469081862114, phi_yaw: -0.10328424835799625, phi_add: 0.0666763118850556, dphi_roll: 0.17292924817927613, dphi_yaw: 0.0785087628273665, dphi_add: -0.13462024861198224, bias: 0.2070063054212268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8905261893564056, inter_leg: 0.9893209800269571, stance_knee: 1.0064391096023635, swing_knee: 0.8228901403362686, stance_ankle: 1.0260537359504571, swing_ankle: 1.0123026210238955, hip_adduction: 1.003786054413686}
    pd_gains:
      upper_body: {kp: 36.86186096485426, kd: 1.1163823048946122}
      inter_leg: {kp: 28.031510185922826, kd: 0.2209988511193652}
      stance_knee: {kp: 39.693861369157375, kd: 1.258343501056041}
      swing_knee: {kp: 2.736537832607667, kd: 0.06945219807285598}
      stance_ankle: {kp: 34.48256381861, kd: 0.3756117958253601}
      swing_ankle: {kp: 6.827073465469794, kd: 0.46048699698510415}
      hip_adduction: {kp: 15.514521782721362, kd: 1.0490623964808055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059296360637031365, phi_a_st: -0.2610407118271935, dphi_b: -0.017023497902394276, dphi_k_st: 0.06265252287332486, dphi_k_sw: -0.033595591792009945, dphi_a_st: -0.006417562270703502, bias: -0.4527136065860831}
      inter_leg: {phi_t_st: -0.011578083049887495, phi_il: -0.04414108794352218, phi_k_st: 0.07078553954026941, phi_k_sw: -0.18085752402307992, phi_a_st: 0.0267456626198909, dphi_il: -0.22004592020628028, bias: 0.5277637854225253}
      stance_knee: {phi_k_st: -0.016637243204350588, dphi_k_st: 0.10141588624709473, bias: 0.0883792231249906}
      swing_knee: {phi_k_sw: 0.04468211319838839, dphi_k_sw: 0.0670685801577216, bias: -0.0973156226612418}
      stance_ankle: {phi_b: -0.046876588203339904, phi_k_st: -0.015167010380913584, phi_a_st: 0.04429235940932779, phi_a_sw: 0.13127466330476525, dphi_t_st: -0.05387184395926204, dphi_il: -0.006088723588343321, dphi_k_st: -0.03485701456504184, dphi_a_st: -0.01709677638863163, dphi_a_sw: -0.005009137929418886, bias: -0.5565889573938186}
      swing_ankle: {phi_a_sw: 0.04921985995140149, dphi_a_sw: -0.08734398267378712, bias: 0.08337921440914896}
      hip_adduction: {phi_a_st: 0.1733812080945077, dphi_a_st: 0.034530739864414635, phi_roll: 0.011035019783939327, phi_yaw: -0.11064464901365538, phi_add: 0.0944610183825493, dphi_roll: 0.11816245387114707, dphi_yaw: 0.09575762869755364, dphi_add: -0.16377389690717345, bias: 0.20852652119773582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342348466641317, inter_leg: 0.9710664817684527, stance_knee: 1.0279851035644318, swing_knee: 0.8426050575797208, stance_ankle: 1.0201705773052434, swing_ankle: 0.9675218894089785, hip_adduction: 0.9981436160948588}
    pd_gains:
      upper_body: {kp: 36.86755871611021, kd: 1.0809014093708231}
      inter_leg: {kp: 28.05800828155251, kd: 0.2125097237020111}
      stance_knee: {kp: 39.69855606787183, kd: 1.2654255596648578}
      swing_knee: {kp: 2.698491088954764, kd: 0.0635291863945748}
      stance_ankle: {kp: 34.44599476244857, kd: 0.3706111463187503}
      swing_ankle: {kp: 6.79598708936032, kd: 0.43574536909262296}
      hip_adduction: {kp: 15.53129309901392, kd: 1.077129747416458}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061008123486062556, phi_a_st: -0.26849827539207477, dphi_b: -0.025064653440090897, dphi_k_st: 0.04309146384859991, dphi_k_sw: -0.05175436030903072, dphi_a_st: 0.0015987034492620754, bias: -0.47615112975603496}
      inter_leg: {phi_t_st: -0.022153354013160053, phi_il: -0.018677482155887958, phi_k_st: 0.07311913759940035, phi_k_sw: -0.19536464478006005, phi_a_st: 0.04194254741924004, dphi_il: -0.2055144390453377, bias: 0.5241607775164744}
      stance_knee: {phi_k_st: -0.019588482730889624, dphi_k_st: 0.11104964533722562, bias: 0.07786656083196747}
      swing_knee: {phi_k_sw: 0.0655150164594785, dphi_k_sw: 0.04401046716294259, bias: -0.10976989335267522}
      stance_ankle: {phi_b: -0.05273572575707121, phi_k_st: -0.0033379302595037902, phi_a_st: 0.03327936697054877, phi_a_sw: 0.13000177699827886, dphi_t_st: -0.06456646084389515, dphi_il: 0.002904362971071736, dphi_k_st: -0.03892637408302646, dphi_a_st: -0.014093532413206883, dphi_a_sw: -0.007590150292965129, bias: -0.5760644470172426}
      swing_ankle: {phi_a_sw: 0.03297848258909797, dphi_a_sw: -0.10426219974945045, bias: 0.08820981235324797}
      hip_adduction: {phi_a_st: 0.19566395166153247, dphi_a_st: 0.03787509647795378, phi_roll: 0.003704005901342551, phi_yaw: -0.09292535140671783, phi_add: 0.07640935857307989, dphi_roll: 0.1428610753971578, dphi_yaw: 0.082421198327336, dphi_add: -0.05573659790671664, bias: 0.19655229262980908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430913590626198, inter_leg: 0.9780332813959386, stance_knee: 0.9998210146517046, swing_knee: 0.8218351996950981, stance_ankle: 1.0093604668940026, swing_ankle: 0.9739620681735474, hip_adduction: 0.9716267743350576}
    pd_gains:
      upper_body: {kp: 36.87632800729047, kd: 1.0795305464032237}
      inter_leg: {kp: 28.043845965980612, kd: 0.22746873764120576}
      stance_knee: {kp: 39.71657036653716, kd: 1.232694045634852}
      swing_knee: {kp: 2.706785360567547, kd: 0.07464112661579053}
      stance_ankle: {kp: 34.44736673643375, kd: 0.35043964430679725}
      swing_ankle: {kp: 6.80635986485665, kd: 0.4468733480442761}
      hip_adduction: {kp: 15.523514012193106, kd: 1.0032239824368838}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062195328195777194, phi_a_st: -0.21505735163520004, dphi_b: -0.025570352743579723, dphi_k_st: 0.034031612807220925, dphi_k_sw: -0.05800722311973108, dphi_a_st: -0.0024844305539535043, bias: -0.4826765994394412}
      inter_leg: {phi_t_st: -0.02966382880485145, phi_il: -0.019864142039264433, phi_k_st: 0.0665419227366321, phi_k_sw: -0.18352588689282634, phi_a_st: 0.031057419693417198, dphi_il: -0.22178097260390892, bias: 0.5259504989436439}
      stance_knee: {phi_k_st: -0.0022598240585143528, dphi_k_st: 0.09786461632952002, bias: 0.09261142516742031}
      swing_knee: {phi_k_sw: 0.06645487261145887, dphi_k_sw: 0.035011073850538886, bias: -0.12436784106290198}
      stance_ankle: {phi_b: -0.05825253609400543, phi_k_st: -0.022794260636072816, phi_a_st: 0.07128827759202605, phi_a_sw: 0.14069546448377196, dphi_t_st: -0.07004185075735016, dphi_il: -0.00321866652241455, dphi_k_st: -0.042705387755440284, dphi_a_st: -0.017442982982845797, dphi_a_sw: -0.01724670102783158, bias: -0.5687159762866394}
      swing_ankle: {phi_a_sw: 0.0683803421859058, dphi_a_sw: -0.054120824508654075, bias: 0.0602573283998574}
      hip_adduction: {phi_a_st: 0.1889310555781789, dphi_a_st: 0.029860585830611547, phi_roll: 0.006704726464919445, phi_yaw: -0.10909065565206676, phi_add: 0.07482814500305975, dphi_roll: 0.15188477668940226, dphi_yaw: 0.08885096920538298, dphi_add: -0.08782207409998172, bias: 0.2183446532654059}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462694534520112, inter_leg: 0.9937279571100535, stance_knee: 1.0270659553163304, swing_knee: 0.8300546339118987, stance_ankle: 1.0131249093740118, swing_ankle: 1.0054434150699927, hip_adduction: 0.9487354915006545}
    pd_gains:
      upper_body: {kp: 36.87364070543386, kd: 1.1124384282695203}
      inter_leg: {kp: 28.06160733363584, kd: 0.2231330301989167}
      stance_knee: {kp: 39.6362964095807, kd: 1.2645443453687288}
      swing_knee: {kp: 2.6985641537818106, kd: 0.08224089926049843}
      stance_ankle: {kp: 34.43843792616216, kd: 0.3170442810800032}
      swing_ankle: {kp: 6.807406290404633, kd: 0.44200307627463803}
      hip_adduction: {kp: 15.543993645632693, kd: 1.0367810986872725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040303250438402625, phi_a_st: -0.2682176446208628, dphi_b: 0.0010517284647250874, dphi_k_st: 0.0836784265340605, dphi_k_sw: -0.054796227202620486, dphi_a_st: -0.005432250824660672, bias: -0.47111992047905515}
      inter_leg: {phi_t_st: -0.028584604515992852, phi_il: -0.0013552296299449607, phi_k_st: 0.07237554958836462, phi_k_sw: -0.18355666495498074, phi_a_st: 0.038121343207607336, dphi_il: -0.21586125961371974, bias: 0.5325396533673457}
      stance_knee: {phi_k_st: -0.021078650010329825, dphi_k_st: 0.10048653626548726, bias: 0.11660726685387372}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.042212234039984385, bias: -0.12203607619661964}
      stance_ankle: {phi_b: -0.05374983698186367, phi_k_st: 0.0043766681808648025, phi_a_st: 0.08429578090714698, phi_a_sw: 0.12781406860928296, dphi_t_st: -0.05382872786422309, dphi_il: -0.009789529751161605, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.016643604476198226, dphi_a_sw: -0.0007556661579802082, bias: -0.5646904256198962}
      swing_ankle: {phi_a_sw: 0.03354468363739937, dphi_a_sw: -0.1090998658738155, bias: 0.1142546525241695}
      hip_adduction: {phi_a_st: 0.18631901123822292, dphi_a_st: 0.03723741697380438, phi_roll: -0.007153481181998019, phi_yaw: -0.1094252507204046, phi_add: 0.08166927983339009, dphi_roll: 0.15404865067385026, dphi_yaw: 0.07364952458277636, dphi_add: -0.0804349122491055, bias: 0.22193691914635688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9105693029720197, inter_leg: 0.9494578989763999, stance_knee: 1.0352411214397808, swing_knee: 0.8266077878296527, stance_ankle: 1.0060494991669635, swing_ankle: 1.0129685872474, hip_adduction: 0.947437855841708}
    pd_gains:
      upper_body: {kp: 36.860012131534326, kd: 1.1040308974640665}
      inter_leg: {kp: 28.032096800918907, kd: 0.23322941143093814}
      stance_knee: {kp: 39.68033807137001, kd: 1.243497072457555}
      swing_knee: {kp: 2.6894655396530087, kd: 0.07822323254130298}
      stance_ankle: {kp: 34.48372243701167, kd: 0.3897645195251463}
      swing_ankle: {kp: 6.843900872877971, kd: 0.44663086261577534}
      hip_adduction: {kp: 15.534550827805123, kd: 1.0419867634460402}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05436220161266163, phi_a_st: -0.23556626605952224, dphi_b: -0.02979294174937621, dphi_k_st: 0.04258026873192274, dphi_k_sw: -0.040310512724697295, dphi_a_st: 0.03215694212689593, bias: -0.470941362910119}
      inter_leg: {phi_t_st: -0.0402292424034835, phi_il: -0.026707522671156367, phi_k_st: 0.05954865103013399, phi_k_sw: -0.1889148915561937, phi_a_st: 0.02585354913911049, dphi_il: -0.20202934640207557, bias: 0.5300157278200167}
      stance_knee: {phi_k_st: -0.014934031101564438, dphi_k_st: 0.1328870339339823, bias: 0.07951834387054854}
      swing_knee: {phi_k_sw: 0.04957960635707868, dphi_k_sw: 0.013480128859277496, bias: -0.13390268000552466}
      stance_ankle: {phi_b: -0.04699835750339256, phi_k_st: 0.012914166930180798, phi_a_st: 0.049867936966295816, phi_a_sw: 0.13314765472443116, dphi_t_st: -0.08322593389136303, dphi_il: -0.004218458084960218, dphi_k_st: -0.004185668462083375, dphi_a_st: -0.05017297502568649, dphi_a_sw: -0.0007748234902608426, bias: -0.5741292751052826}
      swing_ankle: {phi_a_sw: 0.04487326505007466, dphi_a_sw: -0.03709587459140925, bias: 0.08590274247164}
      hip_adduction: {phi_a_st: 0.19807811419774804, dphi_a_st: 0.03202053590341894, phi_roll: 0.004614309904823274, phi_yaw: -0.11567257101227643, phi_add: 0.08487712716259774, dphi_roll: 0.18819296135501512, dphi_yaw: 0.08503913716626318, dphi_add: -0.15821443210388025, bias: 0.21041563092264595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.954967909530838, inter_leg: 0.974021306347617, stance_knee: 1.0305791199697871, swing_knee: 0.8480622870216201, stance_ankle: 1.017817579226609, swing_ankle: 0.9724627018889074, hip_adduction: 0.981209856591443}
    pd_gains:
      upper_body: {kp: 36.88356470801129, kd: 1.0829859922495542}
      inter_leg: {kp: 28.041041303169244, kd: 0.2545925834907232}
      stance_knee: {kp: 39.7039642329129, kd: 1.2806378596515922}
      swing_knee: {kp: 2.69812331548881, kd: 0.0747143872149717}
      stance_ankle: {kp: 34.44211526377163, kd: 0.3635091999141663}
      swing_ankle: {kp: 6.8096874671169205, kd: 0.44238209079754}
      hip_adduction: {kp: 15.51817345041525, kd: 1.0741695925431685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0649656411653322, phi_a_st: -0.26298412788521575, dphi_b: -0.03897509205719317, dphi_k_st: 0.041598494177329116, dphi_k_sw: -0.04961602579431767, dphi_a_st: 0.0017162339267268413, bias: -0.4728850789027131}
      inter_leg: {phi_t_st: -0.01912368293022856, phi_il: -0.015390696076795206, phi_k_st: 0.06484104879181235, phi_k_sw: -0.1858251029758032, phi_a_st: 0.021380945691036036, dphi_il: -0.194005389931618, bias: 0.5188477865610016}
      stance_knee: {phi_k_st: -0.008748843646538062, dphi_k_st: 0.1317552310162912, bias: 0.09571472966154708}
      swing_knee: {phi_k_sw: 0.061371682989299466, dphi_k_sw: 0.03952037620933658, bias: -0.11039404169722508}
      stance_ankle: {phi_b: -0.056509864275243654, phi_k_st: -0.02763214331929842, phi_a_st: 0.05907681585826875, phi_a_sw: 0.13113393822964803, dphi_t_st: -0.0662311010559173, dphi_il: 0.0006885268199149518, dphi_k_st: -0.03699954021587477, dphi_a_st: -0.020983609309650444, dphi_a_sw: -0.01754712260502854, bias: -0.5642532039904088}
      swing_ankle: {phi_a_sw: 0.03219396108418746, dphi_a_sw: -0.09460751085594958, bias: 0.09571674729705128}
      hip_adduction: {phi_a_st: 0.18375248484216433, dphi_a_st: 0.031087337302072682, phi_roll: 0.017212941398068636, phi_yaw: -0.11302919341959784, phi_add: 0.07682174866671103, dphi_roll: 0.14898982938261213, dphi_yaw: 0.08267818340099463, dphi_add: -0.06373706621696729, bias: 0.20778276364865775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356020135494264, inter_leg: 0.9972027534454289, stance_knee: 1.0566995060895166, swing_knee: 0.835229899002029, stance_ankle: 1.0708365144297132, swing_ankle: 0.9974073813827439, hip_adduction: 0.9486725968695408}
    pd_gains:
      upper_body: {kp: 36.873345783432605, kd: 1.1080317209356616}
      inter_leg: {kp: 28.06313176330121, kd: 0.22885586554734771}
      stance_knee: {kp: 39.63138064044204, kd: 1.2570852769031873}
      swing_knee: {kp: 2.6756611836561377, kd: 0.07429215669054805}
      stance_ankle: {kp: 34.44023459776374, kd: 0.3024185049189387}
      swing_ankle: {kp: 6.812474249945583, kd: 0.44553806648191224}
      hip_adduction: {kp: 15.541811865889436, kd: 1.0272984403882215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04140380515840976, phi_a_st: -0.25413820494978295, dphi_b: -0.02662069294992743, dphi_k_st: 0.029391854444734793, dphi_k_sw: -0.02628887290628009, dphi_a_st: -0.014118938996462847, bias: -0.4930258637469713}
      inter_leg: {phi_t_st: -0.030534538265347362, phi_il: -0.03283452608386107, phi_k_st: 0.04937466235341013, phi_k_sw: -0.2213080653607862, phi_a_st: 0.03243347372652307, dphi_il: -0.21661693834320497, bias: 0.522164360872845}
      stance_knee: {phi_k_st: -0.03818581795585109, dphi_k_st: 0.09728588892848, bias: 0.09829997115784926}
      swing_knee: {phi_k_sw: 0.09715095517448384, dphi_k_sw: 0.04629108440420914, bias: -0.09186424859104068}
      stance_ankle: {phi_b: -0.04718744189481144, phi_k_st: 0.0034558689209137953, phi_a_st: 0.04623828114307122, phi_a_sw: 0.10960787944185409, dphi_t_st: -0.06669014827218063, dphi_il: -0.010004126009993706, dphi_k_st: 0.019610093856825554, dphi_a_st: -0.011304816318470658, dphi_a_sw: -0.005773129672084355, bias: -0.578601842174374}
      swing_ankle: {phi_a_sw: 0.04989233569215666, dphi_a_sw: -0.10670018559551182, bias: 0.10622765379197853}
      hip_adduction: {phi_a_st: 0.17023281067967738, dphi_a_st: 0.04954982529721088, phi_roll: 0.015168651862332447, phi_yaw: -0.11176814178590888, phi_add: 0.07122162134591205, dphi_roll: 0.13560809953588296, dphi_yaw: 0.10228714741365992, dphi_add: -0.12570703910966857, bias: 0.22068708483684074}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934614692501941, inter_leg: 0.9580709453150099, stance_knee: 1.06180719843851, swing_knee: 0.8156092873086357, stance_ankle: 1.0187929569696175, swing_ankle: 1.0082346809614993, hip_adduction: 0.9629993984096717}
    pd_gains:
      upper_body: {kp: 36.87497253127924, kd: 1.0860032561612092}
      inter_leg: {kp: 28.045663858374336, kd: 0.22091495620159834}
      stance_knee: {kp: 39.65607191761032, kd: 1.2511084799279133}
      swing_knee: {kp: 2.703291574282173, kd: 0.05464459738401951}
      stance_ankle: {kp: 34.45849944721382, kd: 0.3588536946436211}
      swing_ankle: {kp: 6.840068160712682, kd: 0.4417272573492418}
      hip_adduction: {kp: 15.48737872457729, kd: 1.0288251698539657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05584300767862932, phi_a_st: -0.22435500650156792, dphi_b: -0.03533087639069629, dphi_k_st: 0.05911839684126528, dphi_k_sw: -0.03315997053208392, dphi_a_st: -0.008020226124335304, bias: -0.4702033211255529}
      inter_leg: {phi_t_st: -0.008567258235485273, phi_il: -0.009645196501183825, phi_k_st: 0.07063865041184665, phi_k_sw: -0.20339968069891468, phi_a_st: 0.025929702698938264, dphi_il: -0.2005096670868047, bias: 0.5339122241661418}
      stance_knee: {phi_k_st: -0.011492587771642995, dphi_k_st: 0.11304514784026709, bias: 0.07915617001884824}
      swing_knee: {phi_k_sw: 0.055755647761694976, dphi_k_sw: 0.030290976554626613, bias: -0.11017361199379483}
      stance_ankle: {phi_b: -0.04338769722944068, phi_k_st: -0.012314330760005803, phi_a_st: 0.05223588435742342, phi_a_sw: 0.1075955359910898, dphi_t_st: -0.04732632790421042, dphi_il: -0.00478292313332791, dphi_k_st: -0.004528714169917648, dphi_a_st: -0.026192553673954184, dphi_a_sw: 0.01232680352715778, bias: -0.572434556998798}
      swing_ankle: {phi_a_sw: 0.06303546166769193, dphi_a_sw: -0.03976526341723372, bias: 0.05339589252947856}
      hip_adduction: {phi_a_st: 0.177654271604137, dphi_a_st: 0.01120769846333804, phi_roll: 0.0023944394179468103, phi_yaw: -0.07476760545946233, phi_add: 0.1037845638636561, dphi_roll: 0.16828443753102554, dphi_yaw: 0.09706975943196143, dphi_add: -0.06799812807386531, bias: 0.2045377714481711}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267324918318852, inter_leg: 0.9618192552788761, stance_knee: 1.0453355870472238, swing_knee: 0.8256889550792269, stance_ankle: 1.0175825102431812, swing_ankle: 1.0015059444440357, hip_adduction: 0.9738015654724954}
    pd_gains:
      upper_body: {kp: 36.86610939091545, kd: 1.086161698299715}
      inter_leg: {kp: 28.054934689418904, kd: 0.22342168224751194}
      stance_knee: {kp: 39.628088626407056, kd: 1.2544383668023016}
      swing_knee: {kp: 2.6973217303011725, kd: 0.06405227377931445}
      stance_ankle: {kp: 34.46430488770275, kd: 0.3527943150517365}
      swing_ankle: {kp: 6.813432328120063, kd: 0.4360369077892154}
      hip_adduction: {kp: 15.487304893940244, kd: 1.0764792057358004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041766456902416524, phi_a_st: -0.22965194964768085, dphi_b: -0.0240613663692281, dphi_k_st: 0.06251046234664188, dphi_k_sw: -0.02945238566785604, dphi_a_st: -0.006485214686871599, bias: -0.47274231412122386}
      inter_leg: {phi_t_st: -0.05733297702998442, phi_il: -0.02018257653153299, phi_k_st: 0.07984405464055082, phi_k_sw: -0.21158872324816697, phi_a_st: 0.02481668932278129, dphi_il: -0.19503411517132146, bias: 0.5257259349965391}
      stance_knee: {phi_k_st: -0.024250589154711687, dphi_k_st: 0.11059288499638388, bias: 0.0993531928909277}
      swing_knee: {phi_k_sw: 0.0630951636164634, dphi_k_sw: 0.02706359290036923, bias: -0.1186525660158751}
      stance_ankle: {phi_b: -0.0603458489300149, phi_k_st: 0.002733431735349415, phi_a_st: 0.06314814115940573, phi_a_sw: 0.1127166430903351, dphi_t_st: -0.06124978445763823, dphi_il: -0.0065314336161453835, dphi_k_st: 0.002633312236880304, dphi_a_st: -0.016070779736291254, dphi_a_sw: -0.006981160446780252, bias: -0.571626630544878}
      swing_ankle: {phi_a_sw: 0.05499009055763692, dphi_a_sw: -0.09293650655595173, bias: 0.04066865430499626}
      hip_adduction: {phi_a_st: 0.17965714334477248, dphi_a_st: 0.01122560881148618, phi_roll: 0.006973921671459271, phi_yaw: -0.08742578861440431, phi_add: 0.08526750661063544, dphi_roll: 0.16544403306326744, dphi_yaw: 0.10066594694837065, dphi_add: -0.05874739137430023, bias: 0.21047078638255137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935354877930553, inter_leg: 0.9843724298953426, stance_knee: 1.0059380731912397, swing_knee: 0.8128197802642356, stance_ankle: 1.016998479473328, swing_ankle: 1.0062010371856454, hip_adduction: 0.9647110089179951}
    pd_gains:
      upper_body: {kp: 36.87108968720323, kd: 1.1137311416334075}
      inter_leg: {kp: 28.04850542879517, kd: 0.22497233999357155}
      stance_knee: {kp: 39.65846462038041, kd: 1.2583423292542832}
      swing_knee: {kp: 2.7308719560711343, kd: 0.07830050120381755}
      stance_ankle: {kp: 34.45473197111582, kd: 0.3674324999282033}
      swing_ankle: {kp: 6.828087256129942, kd: 0.4384879612645416}
      hip_adduction: {kp: 15.512993792798724, kd: 1.0469714685955496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055599527704172154, phi_a_st: -0.2751340185015165, dphi_b: -0.016030494153520328, dphi_k_st: 0.06040438077115331, dphi_k_sw: -0.04104459524208469, dphi_a_st: -0.011645418646638598, bias: -0.47619753691113365}
      inter_leg: {phi_t_st: -0.05522458544513212, phi_il: -0.024769619347930132, phi_k_st: 0.05679867933976217, phi_k_sw: -0.19657177774901055, phi_a_st: 0.03352450724427069, dphi_il: -0.20846107759250246, bias: 0.5496215512661089}
      stance_knee: {phi_k_st: -0.016352084756659578, dphi_k_st: 0.13639835145188361, bias: 0.08805210440641138}
      swing_knee: {phi_k_sw: 0.054486212485626705, dphi_k_sw: 0.05891400618950477, bias: -0.0984078035833004}
      stance_ankle: {phi_b: -0.03764752358273506, phi_k_st: -0.0007906342025985847, phi_a_st: 0.07986813201627085, phi_a_sw: 0.13596270425138846, dphi_t_st: -0.06918264348726474, dphi_il: -0.013512191961218068, dphi_k_st: 0.001798170987845525, dphi_a_st: -0.060397156118711166, dphi_a_sw: 0.0003232055912323105, bias: -0.5422812804126753}
      swing_ankle: {phi_a_sw: 0.045907113785106854, dphi_a_sw: -0.03449326098257387, bias: 0.09481850355158787}
      hip_adduction: {phi_a_st: 0.17800281379088478, dphi_a_st: 0.0450123393718678, phi_roll: 0.012867282642970082, phi_yaw: -0.10717953889081472, phi_add: 0.09956008383981962, dphi_roll: 0.17524906556133582, dphi_yaw: 0.0926220381781347, dphi_add: -0.16303884212293532, bias: 0.22195730290365506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199210199216206, inter_leg: 0.9575614866673625, stance_knee: 1.0428622439309652, swing_knee: 0.8300546339118987, stance_ankle: 1.0216003820348618, swing_ankle: 1.0068036888092813, hip_adduction: 0.9487354915006545}
    pd_gains:
      upper_body: {kp: 36.87364070543386, kd: 1.1124384282695203}
      inter_leg: {kp: 28.06160733363584, kd: 0.22270657236810962}
      stance_knee: {kp: 39.63147185498387, kd: 1.2645443453687288}
      swing_knee: {kp: 2.701685962729162, kd: 0.07008944231837537}
      stance_ankle: {kp: 34.43885783678138, kd: 0.3614430228617354}
      swing_ankle: {kp: 6.788629166438098, kd: 0.44200307627463803}
      hip_adduction: {kp: 15.515679319341299, kd: 1.0367810986872725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04325703925874801, phi_a_st: -0.2699616871827054, dphi_b: -0.036149535950847765, dphi_k_st: 0.06196437477643819, dphi_k_sw: -0.05154182984065032, dphi_a_st: -0.01158276000393459, bias: -0.48701628010078724}
      inter_leg: {phi_t_st: -0.02784791817711899, phi_il: -0.01659883719658254, phi_k_st: 0.04876905495219955, phi_k_sw: -0.2067995608414257, phi_a_st: 0.025655056840935667, dphi_il: -0.21586125961371974, bias: 0.5475861418238898}
      stance_knee: {phi_k_st: -0.036987931017603407, dphi_k_st: 0.11113667924135766, bias: 0.11660726685387372}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.04220171173782935, bias: -0.09698908489464522}
      stance_ankle: {phi_b: -0.05622440808706995, phi_k_st: -0.00018053936005772828, phi_a_st: 0.08429578090714698, phi_a_sw: 0.10951283256652461, dphi_t_st: -0.06067291296466858, dphi_il: -0.009789529751161605, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.0463061839807215, dphi_a_sw: 0.00360063038856876, bias: -0.5719984405045198}
      swing_ankle: {phi_a_sw: 0.0542131320140508, dphi_a_sw: -0.03756620561331463, bias: 0.10628285164918778}
      hip_adduction: {phi_a_st: 0.19808849629382627, dphi_a_st: 0.03723741697380438, phi_roll: 0.00931557109738321, phi_yaw: -0.10053895913756872, phi_add: 0.1007364156419547, dphi_roll: 0.15404865067385026, dphi_yaw: 0.09640159566043677, dphi_add: -0.12701125465318283, bias: 0.21747019159202793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9368145655319126, inter_leg: 1.0082598451959146, stance_knee: 1.0364841387170212, swing_knee: 0.8194192574627241, stance_ankle: 1.0158947567286691, swing_ankle: 0.9581606848707919, hip_adduction: 1.0023931292031583}
    pd_gains:
      upper_body: {kp: 36.851274440066504, kd: 1.088744971913711}
      inter_leg: {kp: 28.03701780550761, kd: 0.22825996800696044}
      stance_knee: {kp: 39.630343953830454, kd: 1.2862149728426773}
      swing_knee: {kp: 2.709188217063741, kd: 0.06125059793664901}
      stance_ankle: {kp: 34.47448941437208, kd: 0.34881484554957387}
      swing_ankle: {kp: 6.822199696269328, kd: 0.4572239238551577}
      hip_adduction: {kp: 15.51271365439374, kd: 1.0390248497047556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06523644666641312, phi_a_st: -0.2699616871827054, dphi_b: -0.02420348377395539, dphi_k_st: 0.03874179206666538, dphi_k_sw: -0.045982080921960225, dphi_a_st: -0.005432250824660672, bias: -0.45764837801906844}
      inter_leg: {phi_t_st: -0.024500583165732275, phi_il: -0.04643703668548717, phi_k_st: 0.04496268900164765, phi_k_sw: -0.18672073239930184, phi_a_st: 0.031230670363130555, dphi_il: -0.21795296145516613, bias: 0.5284569071142718}
      stance_knee: {phi_k_st: -0.025593525168731028, dphi_k_st: 0.08672376287687074, bias: 0.08953054709968657}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.027605474613189192, bias: -0.11310886486333946}
      stance_ankle: {phi_b: -0.04874879496766284, phi_k_st: -0.005259334017023274, phi_a_st: 0.06053064131769292, phi_a_sw: 0.13010657832866154, dphi_t_st: -0.06234380388609698, dphi_il: -0.007617910833779993, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.02659480659213529, dphi_a_sw: 0.006748250624225247, bias: -0.5539917985542169}
      swing_ankle: {phi_a_sw: 0.025374086556529757, dphi_a_sw: -0.06551471170381662, bias: 0.08694050407108753}
      hip_adduction: {phi_a_st: 0.19760385689689675, dphi_a_st: 0.03669111073383374, phi_roll: 0.010196806695297066, phi_yaw: -0.1310152859335123, phi_add: 0.11382871619111125, dphi_roll: 0.13362221871718627, dphi_yaw: 0.06145593148748992, dphi_add: -0.12823009015498268, bias: 0.21688870620909323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8884517990853703, inter_leg: 0.9673002988360939, stance_knee: 1.041590200319603, swing_knee: 0.829914426121691, stance_ankle: 1.0015988598797125, swing_ankle: 1.0042551377853026, hip_adduction: 0.995434952104017}
    pd_gains:
      upper_body: {kp: 36.87648607626433, kd: 1.1028186466473808}
      inter_leg: {kp: 28.029579934948003, kd: 0.24764644459807078}
      stance_knee: {kp: 39.692769169498405, kd: 1.2561422457280746}
      swing_knee: {kp: 2.6935010893621882, kd: 0.05856291067490534}
      stance_ankle: {kp: 34.48366769391198, kd: 0.34797241394124834}
      swing_ankle: {kp: 6.821963469394752, kd: 0.4374955851608998}
      hip_adduction: {kp: 15.503314088690917, kd: 1.027348876410475}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05165852629465202, phi_a_st: -0.25970801635661817, dphi_b: -0.033564537909138235, dphi_k_st: 0.04418472676453297, dphi_k_sw: -0.029182274350635275, dphi_a_st: -0.03705229783485411, bias: -0.4692290567901754}
      inter_leg: {phi_t_st: -0.01401765081142054, phi_il: -0.015193991824869038, phi_k_st: 0.05384450099748294, phi_k_sw: -0.20555111705383872, phi_a_st: 0.03685680555066446, dphi_il: -0.21883024325502898, bias: 0.5451965432356556}
      stance_knee: {phi_k_st: -0.02233456752596957, dphi_k_st: 0.1155172097635335, bias: 0.07416640400150006}
      swing_knee: {phi_k_sw: 0.0984019907397301, dphi_k_sw: 0.03857662687354317, bias: -0.12839537565933226}
      stance_ankle: {phi_b: -0.041434008615666665, phi_k_st: -5.9469994490294296e-05, phi_a_st: 0.060712124936962396, phi_a_sw: 0.14107973949368818, dphi_t_st: -0.07688151766338558, dphi_il: 0.00043163554106671453, dphi_k_st: 0.0033797166603533896, dphi_a_st: 0.007708652562305988, dphi_a_sw: 0.001420837601019839, bias: -0.575192537417685}
      swing_ankle: {phi_a_sw: 0.044480141380401884, dphi_a_sw: -0.029722177809847213, bias: 0.08201045306755123}
      hip_adduction: {phi_a_st: 0.19438750419607692, dphi_a_st: 0.03125699317629171, phi_roll: 0.0031237048311813266, phi_yaw: -0.09254808495699542, phi_add: 0.08780125817824141, dphi_roll: 0.15480490716683537, dphi_yaw: 0.08480769714750226, dphi_add: -0.1277797690516287, bias: 0.21871266405286854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9485645008300968, inter_leg: 0.9937279571100535, stance_knee: 1.0273106317596465, swing_knee: 0.8242149268996316, stance_ankle: 1.0353746253204834, swing_ankle: 0.969678885391242, hip_adduction: 0.9758401018558865}
    pd_gains:
      upper_body: {kp: 36.87920436942231, kd: 1.0816527297845762}
      inter_leg: {kp: 28.036545791445, kd: 0.20888080125525463}
      stance_knee: {kp: 39.709956550064426, kd: 1.2767180654395818}
      swing_knee: {kp: 2.707869962141408, kd: 0.07008944231837537}
      stance_ankle: {kp: 34.42696171261428, kd: 0.34881484554957387}
      swing_ankle: {kp: 6.826763177925272, kd: 0.4196620619901308}
      hip_adduction: {kp: 15.534770454535524, kd: 1.0367810986872725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047191240914301415, phi_a_st: -0.2217837771149327, dphi_b: -0.03676766989887172, dphi_k_st: 0.037137365481583015, dphi_k_sw: -0.054796227202620486, dphi_a_st: 0.022151032236467055, bias: -0.47111992047905515}
      inter_leg: {phi_t_st: -0.028584604515992852, phi_il: -0.0013552296299449607, phi_k_st: 0.06978077275779393, phi_k_sw: -0.19212219621839327, phi_a_st: 0.031230670363130555, dphi_il: -0.23409549618469247, bias: 0.5200080516626281}
      stance_knee: {phi_k_st: -0.003928551309989547, dphi_k_st: 0.08672376287687074, bias: 0.09047696469588842}
      swing_knee: {phi_k_sw: 0.06393948585757173, dphi_k_sw: 0.042212234039984385, bias: -0.1239145526317804}
      stance_ankle: {phi_b: -0.057139215825867784, phi_k_st: -0.019416373008210464, phi_a_st: 0.07837181379804312, phi_a_sw: 0.14218265250235065, dphi_t_st: -0.05382872786422309, dphi_il: -0.014623625507088775, dphi_k_st: -0.037637010022543174, dphi_a_st: -0.02337409781024645, dphi_a_sw: -0.0007556661579802082, bias: -0.5688471034392398}
      swing_ankle: {phi_a_sw: 0.037492871168807236, dphi_a_sw: -0.1090998658738155, bias: 0.09217586603398491}
      hip_adduction: {phi_a_st: 0.18631901123822292, dphi_a_st: 0.03449864177146618, phi_roll: -0.007153481181998019, phi_yaw: -0.10053895913756872, phi_add: 0.08166927983339009, dphi_roll: 0.15433339140426866, dphi_yaw: 0.07364952458277636, dphi_add: -0.08618046370297293, bias: 0.22286384782617322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307275303847456, inter_leg: 0.9728162748667704, stance_knee: 1.055189685012553, swing_knee: 0.8412290710597322, stance_ankle: 1.010905092563781, swing_ankle: 1.004156909513854, hip_adduction: 1.0117772351888576}
    pd_gains:
      upper_body: {kp: 36.8721719651084, kd: 1.0876387788031947}
      inter_leg: {kp: 28.054835008404922, kd: 0.22665090220948828}
      stance_knee: {kp: 39.673924561111406, kd: 1.226013067121962}
      swing_knee: {kp: 2.7282444039967024, kd: 0.059648936406399476}
      stance_ankle: {kp: 34.43458270566711, kd: 0.35159624083506014}
      swing_ankle: {kp: 6.809026641450149, kd: 0.43501779964571674}
      hip_adduction: {kp: 15.55232958202715, kd: 1.0831137243918614}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05409282306449876, phi_a_st: -0.20803294224691943, dphi_b: -0.038445935101758, dphi_k_st: 0.04266258691916338, dphi_k_sw: -0.033468739308000844, dphi_a_st: -0.030202437343410257, bias: -0.4718360639140725}
      inter_leg: {phi_t_st: -0.015940565254372034, phi_il: -0.005078716907444238, phi_k_st: 0.0765439161378532, phi_k_sw: -0.2122335021195461, phi_a_st: 0.0449759487456349, dphi_il: -0.217024277941946, bias: 0.539683373142583}
      stance_knee: {phi_k_st: -0.007905796722300242, dphi_k_st: 0.1086920920115112, bias: 0.08144606619457172}
      swing_knee: {phi_k_sw: 0.0979137459885181, dphi_k_sw: 0.026110513435993483, bias: -0.11782093319334398}
      stance_ankle: {phi_b: -0.06958998310928996, phi_k_st: -0.009856207582435765, phi_a_st: 0.05696181745215794, phi_a_sw: 0.17088808917333728, dphi_t_st: -0.10189896892171504, dphi_il: -0.00023332243542799683, dphi_k_st: 0.00497859942805327, dphi_a_st: 0.004018804008298147, dphi_a_sw: 0.006590378061073769, bias: -0.5765851740837225}
      swing_ankle: {phi_a_sw: 0.044570472011244165, dphi_a_sw: -0.11665841792337321, bias: 0.060740468818380994}
      hip_adduction: {phi_a_st: 0.18959753301375912, dphi_a_st: 0.026312079006888804, phi_roll: -0.00023789417056131084, phi_yaw: -0.0965650476984366, phi_add: 0.10953950206563495, dphi_roll: 0.1683440835993719, dphi_yaw: 0.06870501604036175, dphi_add: -0.07042187023450204, bias: 0.19923927817552564}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9577475778695546, inter_leg: 0.9850610789888646, stance_knee: 1.022406041372832, swing_knee: 0.8265557786882727, stance_ankle: 1.0351683080603227, swing_ankle: 1.0222340397887246, hip_adduction: 0.9579929543907378}
    pd_gains:
      upper_body: {kp: 36.864035092973154, kd: 1.1036785153368793}
      inter_leg: {kp: 28.06871437948979, kd: 0.21215677967386842}
      stance_knee: {kp: 39.69064649319433, kd: 1.2286892192221088}
      swing_knee: {kp: 2.7016739229966764, kd: 0.07279766912004046}
      stance_ankle: {kp: 34.42875902608049, kd: 0.32408551309725836}
      swing_ankle: {kp: 6.799288162753741, kd: 0.41831851568950634}
      hip_adduction: {kp: 15.533618133144346, kd: 1.031360896572076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06300640805598448, phi_a_st: -0.255167909714193, dphi_b: -0.016848227855986577, dphi_k_st: 0.053098834657138404, dphi_k_sw: -0.03685319864864104, dphi_a_st: -0.004759955136970532, bias: -0.4734694607824331}
      inter_leg: {phi_t_st: -0.016069415171538447, phi_il: -0.009303041395050834, phi_k_st: 0.06701560140407367, phi_k_sw: -0.20664271229680706, phi_a_st: 0.03824749697849392, dphi_il: -0.23633742459883084, bias: 0.5378032889892254}
      stance_knee: {phi_k_st: -0.02187832797119603, dphi_k_st: 0.0950916696994689, bias: 0.11174660273980062}
      swing_knee: {phi_k_sw: 0.0723588878501761, dphi_k_sw: 0.042502481229173814, bias: -0.11595425524656532}
      stance_ankle: {phi_b: -0.0636228997424211, phi_k_st: -0.004332987448551186, phi_a_st: 0.07963139225757829, phi_a_sw: 0.13624608100273858, dphi_t_st: -0.06941198605201679, dphi_il: -0.00461005318963628, dphi_k_st: -0.013618215734773158, dphi_a_st: -0.01711042439258341, dphi_a_sw: -0.00551232393692634, bias: -0.560620265880531}
      swing_ankle: {phi_a_sw: 0.026887388198620712, dphi_a_sw: -0.13698111243139827, bias: 0.117846722410221}
      hip_adduction: {phi_a_st: 0.18506407257935523, dphi_a_st: 0.02089831520361031, phi_roll: 0.009324367967612449, phi_yaw: -0.09761716776965322, phi_add: 0.10256516907752114, dphi_roll: 0.1558806726685075, dphi_yaw: 0.07668604835998497, dphi_add: -0.08120424522398634, bias: 0.20849676622406962}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191368644117344, inter_leg: 1.0088542034747512, stance_knee: 1.0162267911187162, swing_knee: 0.8342001931805676, stance_ankle: 1.005901547208281, swing_ankle: 1.0073978664978052, hip_adduction: 0.9531025548466556}
    pd_gains:
      upper_body: {kp: 36.870270541471285, kd: 1.124132789582879}
      inter_leg: {kp: 28.059439773279095, kd: 0.220378935737433}
      stance_knee: {kp: 39.639694498657896, kd: 1.2534552202366689}
      swing_knee: {kp: 2.710830292881595, kd: 0.08314948104395072}
      stance_ankle: {kp: 34.46703277715729, kd: 0.32474534620133133}
      swing_ankle: {kp: 6.808876208462221, kd: 0.4416399643227472}
      hip_adduction: {kp: 15.541172094879396, kd: 1.021817805012369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042904320262342616, phi_a_st: -0.26940400955038674, dphi_b: 0.001644297357877464, dphi_k_st: 0.07928107130487816, dphi_k_sw: -0.05459492364855079, dphi_a_st: -0.0203252336277453, bias: -0.4884623979211608}
      inter_leg: {phi_t_st: -0.031863152643722074, phi_il: -0.03887023718862046, phi_k_st: 0.05387945392054094, phi_k_sw: -0.17423215715491747, phi_a_st: 0.026655382305167317, dphi_il: -0.21323927614848773, bias: 0.5403784718856026}
      stance_knee: {phi_k_st: -0.03568087102893462, dphi_k_st: 0.09364714362385641, bias: 0.11558447677685356}
      swing_knee: {phi_k_sw: 0.05124362480962763, dphi_k_sw: 0.04499944530651594, bias: -0.09635108148956643}
      stance_ankle: {phi_b: -0.052001501563204384, phi_k_st: 0.0045488495142433725, phi_a_st: 0.08135298488269557, phi_a_sw: 0.10490488776161072, dphi_t_st: -0.06597607511601689, dphi_il: -0.013137995321764264, dphi_k_st: -0.029999374324505286, dphi_a_st: -0.04800279443281725, dphi_a_sw: -0.00582600035183133, bias: -0.5803399762716043}
      swing_ankle: {phi_a_sw: 0.05408160989243078, dphi_a_sw: -0.03559516873928385, bias: 0.10887711764268188}
      hip_adduction: {phi_a_st: 0.19295854361649248, dphi_a_st: 0.035508503819152014, phi_roll: 0.011402769462126318, phi_yaw: -0.11658228333765686, phi_add: 0.10362951058649497, dphi_roll: 0.1439119306599435, dphi_yaw: 0.0905104800927802, dphi_add: -0.13054949484353115, bias: 0.21507511469605267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390623960948363, inter_leg: 0.9702840905264122, stance_knee: 1.0517051901488284, swing_knee: 0.8420002606139015, stance_ankle: 1.0270388502634085, swing_ankle: 0.9694501265693098, hip_adduction: 1.0111507830973556}
    pd_gains:
      upper_body: {kp: 36.86878183167207, kd: 1.1006625764634692}
      inter_leg: {kp: 28.04414133082009, kd: 0.24172354150812683}
      stance_knee: {kp: 39.70923971383824, kd: 1.2381651711841382}
      swing_knee: {kp: 2.717595801742253, kd: 0.06255816046546392}
      stance_ankle: {kp: 34.47506075961104, kd: 0.3623077314634341}
      swing_ankle: {kp: 6.8270401436651085, kd: 0.4411706054856824}
      hip_adduction: {kp: 15.547547742291318, kd: 1.0286763281726836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04762418831960377, phi_a_st: -0.2188206679530151, dphi_b: -0.02176186289017809, dphi_k_st: 0.03498893796061121, dphi_k_sw: -0.036825909823765574, dphi_a_st: -0.02000258068151864, bias: -0.4791372305783334}
      inter_leg: {phi_t_st: -0.008974662070151976, phi_il: -0.007331832402866277, phi_k_st: 0.058747961965455085, phi_k_sw: -0.20630906240423622, phi_a_st: 0.0320732045715303, dphi_il: -0.20668295185489616, bias: 0.5568645554816909}
      stance_knee: {phi_k_st: -0.011641903863186594, dphi_k_st: 0.10427617430311804, bias: 0.0856685554460398}
      swing_knee: {phi_k_sw: 0.10790818629958202, dphi_k_sw: 0.045804501357336894, bias: -0.11651055348136784}
      stance_ankle: {phi_b: -0.07913533918057639, phi_k_st: -0.00664619002371168, phi_a_st: 0.08858155326884315, phi_a_sw: 0.13136864314437577, dphi_t_st: -0.10474693428755644, dphi_il: -0.00017009199860147173, dphi_k_st: 0.0011855477118102287, dphi_a_st: -0.010585626116582189, dphi_a_sw: 0.008107673037372299, bias: -0.5774328195281035}
      swing_ankle: {phi_a_sw: 0.059982872810210815, dphi_a_sw: -0.10523850854861193, bias: 0.04534411150747383}
      hip_adduction: {phi_a_st: 0.1877383491290406, dphi_a_st: 0.029880505286170558, phi_roll: -0.0029104845023169377, phi_yaw: -0.08420705664996998, phi_add: 0.06520183618780312, dphi_roll: 0.155692192911227, dphi_yaw: 0.0810895257863882, dphi_add: -0.07212776500691015, bias: 0.22454702030549192}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917891292030178, inter_leg: 1.0200427017087055, stance_knee: 1.0123999245636124, swing_knee: 0.8275168897876722, stance_ankle: 1.017437379075972, swing_ankle: 0.9703720694242203, hip_adduction: 1.018659081255018}
    pd_gains:
      upper_body: {kp: 36.85057713530935, kd: 1.0796943283284253}
      inter_leg: {kp: 28.06469562448438, kd: 0.21032726050186124}
      stance_knee: {kp: 39.69824901960216, kd: 1.2654743699344955}
      swing_knee: {kp: 2.7321879053335905, kd: 0.05799088342112795}
      stance_ankle: {kp: 34.450168975314874, kd: 0.3588567962043246}
      swing_ankle: {kp: 6.805327197409186, kd: 0.43579869614924005}
      hip_adduction: {kp: 15.5325884810219, kd: 1.0241803205795021}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0578295016327921, phi_a_st: -0.2737712341419244, dphi_b: -0.02880494260946419, dphi_k_st: 0.08666034092393353, dphi_k_sw: -0.054968527565224606, dphi_a_st: -0.01998906342181808, bias: -0.48157731998334413}
      inter_leg: {phi_t_st: -0.034000998560559416, phi_il: -0.01183577609714958, phi_k_st: 0.04352590563126388, phi_k_sw: -0.21321610910067434, phi_a_st: 0.047679526279730225, dphi_il: -0.23294609842566819, bias: 0.5246395310801317}
      stance_knee: {phi_k_st: -0.020577922730764562, dphi_k_st: 0.11680200508241846, bias: 0.07756699805330086}
      swing_knee: {phi_k_sw: 0.054262279862534284, dphi_k_sw: 0.03567969767190513, bias: -0.11208489446093088}
      stance_ankle: {phi_b: -0.05320174341579245, phi_k_st: 0.009198086240360288, phi_a_st: 0.07361653311647932, phi_a_sw: 0.15196592561200584, dphi_t_st: -0.061575348842567906, dphi_il: -0.027905678923614154, dphi_k_st: -0.0459259686765716, dphi_a_st: -0.0010755612567195112, dphi_a_sw: -0.015306710003646954, bias: -0.5620390631544631}
      swing_ankle: {phi_a_sw: 0.0368992285322934, dphi_a_sw: -0.14755097714878584, bias: 0.07203472956685657}
      hip_adduction: {phi_a_st: 0.19776379730865723, dphi_a_st: 0.03125610237350321, phi_roll: -0.00922281280189927, phi_yaw: -0.10366916471472991, phi_add: 0.09725998362605348, dphi_roll: 0.15008294033962688, dphi_yaw: 0.06744307178503019, dphi_add: -0.0544383770789186, bias: 0.2220811112506789}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454552441499898, inter_leg: 0.9690604052056874, stance_knee: 1.013118860802448, swing_knee: 0.8208302679213759, stance_ankle: 1.0287371923827775, swing_ankle: 1.0052018489746526, hip_adduction: 0.9800368754669307}
    pd_gains:
      upper_body: {kp: 36.862823349540975, kd: 1.0999037354684207}
      inter_leg: {kp: 28.064255925232928, kd: 0.22215270370330692}
      stance_knee: {kp: 39.62499388566903, kd: 1.227657382999015}
      swing_knee: {kp: 2.697816737843715, kd: 0.06923274209606926}
      stance_ankle: {kp: 34.44508277593984, kd: 0.3574048276691301}
      swing_ankle: {kp: 6.80924789882019, kd: 0.42067399414381795}
      hip_adduction: {kp: 15.484184428378398, kd: 1.084258272263954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061063716406834445, phi_a_st: -0.232247076531969, dphi_b: -0.03139860104313301, dphi_k_st: 0.06678197262251034, dphi_k_sw: -0.03484982832022601, dphi_a_st: -0.003939722335945776, bias: -0.47564155822913146}
      inter_leg: {phi_t_st: -0.054233909101125057, phi_il: -0.014949913915293225, phi_k_st: 0.07932851154373245, phi_k_sw: -0.19793480136072134, phi_a_st: 0.026389188147063494, dphi_il: -0.22180568979354243, bias: 0.5298643743510127}
      stance_knee: {phi_k_st: -0.03746744762992241, dphi_k_st: 0.11513735892816837, bias: 0.08938433418286851}
      swing_knee: {phi_k_sw: 0.0603669463022046, dphi_k_sw: 0.03951824405124194, bias: -0.12499340127063387}
      stance_ankle: {phi_b: -0.05419714221117158, phi_k_st: 0.005885204510810539, phi_a_st: 0.0757113065512087, phi_a_sw: 0.10698947126135126, dphi_t_st: -0.08253655319485756, dphi_il: -0.005378911104503491, dphi_k_st: 0.001110333669168378, dphi_a_st: -0.015527534567615657, dphi_a_sw: -0.01210491040529689, bias: -0.5774708970813427}
      swing_ankle: {phi_a_sw: 0.061690985068257875, dphi_a_sw: -0.09294058251505168, bias: 0.05428627367628782}
      hip_adduction: {phi_a_st: 0.18308487624830302, dphi_a_st: 0.0373006675936459, phi_roll: 0.00015564146383373388, phi_yaw: -0.10142415508553743, phi_add: 0.07502803510711917, dphi_roll: 0.15313382063582406, dphi_yaw: 0.07688040360638884, dphi_add: -0.06861303327646744, bias: 0.20794890954668302}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9030595576357658, inter_leg: 0.9507701939912396, stance_knee: 1.0098022544436185, swing_knee: 0.814106045420641, stance_ankle: 1.0114423280215128, swing_ankle: 1.0044483535306594, hip_adduction: 0.9633596161196368}
    pd_gains:
      upper_body: {kp: 36.86714439588223, kd: 1.1148662643507674}
      inter_leg: {kp: 28.038660081027547, kd: 0.21853204521031586}
      stance_knee: {kp: 39.6387408854779, kd: 1.2625436881748535}
      swing_knee: {kp: 2.730415613820076, kd: 0.06696258405686324}
      stance_ankle: {kp: 34.452299286993096, kd: 0.36961385761271137}
      swing_ankle: {kp: 6.845106507383594, kd: 0.4447285384824771}
      hip_adduction: {kp: 15.511501636318915, kd: 1.0442145312192537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059177266707767684, phi_a_st: -0.2547906600894603, dphi_b: -0.022252253163628492, dphi_k_st: 0.06812051312799107, dphi_k_sw: -0.039392038492292406, dphi_a_st: -0.012014984773156585, bias: -0.48010137724269386}
      inter_leg: {phi_t_st: -0.05874170036436183, phi_il: -0.0443136513066443, phi_k_st: 0.06397796924378685, phi_k_sw: -0.19086650156330412, phi_a_st: 0.03751048911506433, dphi_il: -0.21341505285757162, bias: 0.5296679193582916}
      stance_knee: {phi_k_st: -0.02128505222041239, dphi_k_st: 0.14510383975161928, bias: 0.08518013553406464}
      swing_knee: {phi_k_sw: 0.04901723235371974, dphi_k_sw: 0.0660391813625403, bias: -0.10380874039675084}
      stance_ankle: {phi_b: -0.04386980293457772, phi_k_st: -0.017707887304443927, phi_a_st: 0.05068900816803044, phi_a_sw: 0.13432248356849721, dphi_t_st: -0.06951714407980877, dphi_il: -0.021393696239343476, dphi_k_st: 0.003830388626714094, dphi_a_st: -0.059341193827210884, dphi_a_sw: 0.00526529048000673, bias: -0.538555203945484}
      swing_ankle: {phi_a_sw: 0.04102409141971606, dphi_a_sw: -0.04013286226906193, bias: 0.0683198908717538}
      hip_adduction: {phi_a_st: 0.17663627250132216, dphi_a_st: 0.03834388545101436, phi_roll: 0.004259892301564707, phi_yaw: -0.10709269197297393, phi_add: 0.10293853036235837, dphi_roll: 0.18013943986885875, dphi_yaw: 0.09601153053491367, dphi_add: -0.16143735617570412, bias: 0.19641798549433426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9034175389104897, inter_leg: 1.0040927033225218, stance_knee: 1.0156976727611744, swing_knee: 0.8318726722192731, stance_ankle: 1.0153090104168143, swing_ankle: 0.9645425212756689, hip_adduction: 0.963297425712386}
    pd_gains:
      upper_body: {kp: 36.85171027512975, kd: 1.0983536065787787}
      inter_leg: {kp: 28.06126574514976, kd: 0.21561353327372526}
      stance_knee: {kp: 39.62547621851288, kd: 1.2254691252396919}
      swing_knee: {kp: 2.6990284771095565, kd: 0.057171766395497536}
      stance_ankle: {kp: 34.43681036932753, kd: 0.34689004254725203}
      swing_ankle: {kp: 6.809822466036061, kd: 0.4155577119792938}
      hip_adduction: {kp: 15.51962138846152, kd: 1.0316270502629625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0664408300595496, phi_a_st: -0.2643558477356112, dphi_b: -0.011799046174488789, dphi_k_st: 0.031178128959824435, dphi_k_sw: -0.05054337138483875, dphi_a_st: 0.00032693498040154475, bias: -0.4692060884048506}
      inter_leg: {phi_t_st: -0.029688097297181013, phi_il: -0.021302613935900647, phi_k_st: 0.06951692187376059, phi_k_sw: -0.199559426985956, phi_a_st: 0.03125172240966989, dphi_il: -0.22789437638101773, bias: 0.5398789353453519}
      stance_knee: {phi_k_st: -0.0320420133507318, dphi_k_st: 0.08021704182603655, bias: 0.0926895435852331}
      swing_knee: {phi_k_sw: 0.06298570941507495, dphi_k_sw: 0.04410005797113096, bias: -0.1242933434549409}
      stance_ankle: {phi_b: -0.06354108715950342, phi_k_st: -0.015527002425445144, phi_a_st: 0.07123415394171304, phi_a_sw: 0.12133761499620811, dphi_t_st: -0.08318791231485766, dphi_il: -0.004100247666442616, dphi_k_st: -0.035987638587743564, dphi_a_st: -0.012962085557252114, dphi_a_sw: -0.004886231258145672, bias: -0.5545095390795935}
      swing_ankle: {phi_a_sw: 0.04380441816082496, dphi_a_sw: -0.06583167453213873, bias: 0.10780685063554951}
      hip_adduction: {phi_a_st: 0.186223840382583, dphi_a_st: 0.04356466190794678, phi_roll: 0.0007417997721823675, phi_yaw: -0.09834773510486017, phi_add: 0.08163074332210249, dphi_roll: 0.16207845997125225, dphi_yaw: 0.08979412402751114, dphi_add: -0.13594413383849724, bias: 0.21403523896179627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9049514841304372, inter_leg: 1.0036297311157178, stance_knee: 1.0307068314148378, swing_knee: 0.8321075165529161, stance_ankle: 1.0190534383318666, swing_ankle: 0.9720276215180934, hip_adduction: 0.9612755431356147}
    pd_gains:
      upper_body: {kp: 36.87651240907597, kd: 1.0993156426563795}
      inter_leg: {kp: 28.049185633295934, kd: 0.21384426950213128}
      stance_knee: {kp: 39.62432321608337, kd: 1.2586349283422515}
      swing_knee: {kp: 2.7093241221518483, kd: 0.05938658326252874}
      stance_ankle: {kp: 34.43625143942419, kd: 0.3511516440539408}
      swing_ankle: {kp: 6.814550368961902, kd: 0.4601787501263295}
      hip_adduction: {kp: 15.506549214967222, kd: 1.0299760982087567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054874527259632405, phi_a_st: -0.2650078788812408, dphi_b: -0.023155084351158213, dphi_k_st: 0.04020979547462774, dphi_k_sw: -0.04571411615814843, dphi_a_st: -0.0025971577798577705, bias: -0.45971832021963605}
      inter_leg: {phi_t_st: -0.007657650228398202, phi_il: -0.016891705786345104, phi_k_st: 0.07327920483127306, phi_k_sw: -0.19615703621977404, phi_a_st: 0.03329694423898393, dphi_il: -0.208740269238487, bias: 0.5494804528178817}
      stance_knee: {phi_k_st: -0.03922328335122213, dphi_k_st: 0.12173121075610749, bias: 0.08049021753682732}
      swing_knee: {phi_k_sw: 0.06461519820820248, dphi_k_sw: 0.03239330532613297, bias: -0.1119745995436266}
      stance_ankle: {phi_b: -0.0750607445255372, phi_k_st: -0.0011775059771670726, phi_a_st: 0.052832407081889333, phi_a_sw: 0.15624274788077433, dphi_t_st: -0.08761322360566381, dphi_il: -0.005849740625661678, dphi_k_st: -0.028902011825463092, dphi_a_st: -0.017333795482756306, dphi_a_sw: -3.801173300385077e-05, bias: -0.5732918332341875}
      swing_ankle: {phi_a_sw: 0.024273070116150187, dphi_a_sw: -0.02921207282700095, bias: 0.0772973832977965}
      hip_adduction: {phi_a_st: 0.19002671553451256, dphi_a_st: 0.03483683625545398, phi_roll: -0.004114010596758839, phi_yaw: -0.09609616094821591, phi_add: 0.06722225829658222, dphi_roll: 0.1648423565523026, dphi_yaw: 0.07502514819794602, dphi_add: -0.05921173786077953, bias: 0.21022629034090123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263757545993903, inter_leg: 0.9752383144111839, stance_knee: 1.0142010085103415, swing_knee: 0.8391926251660097, stance_ankle: 1.0182867001667073, swing_ankle: 0.9582792178980905, hip_adduction: 1.0034012553378617}
    pd_gains:
      upper_body: {kp: 36.871731574843544, kd: 1.0799418956523714}
      inter_leg: {kp: 28.04241791377441, kd: 0.2212426932332283}
      stance_knee: {kp: 39.69975132067203, kd: 1.2943623733575966}
      swing_knee: {kp: 2.6944692959938665, kd: 0.06761478153574861}
      stance_ankle: {kp: 34.474586756541036, kd: 0.3689650504888058}
      swing_ankle: {kp: 6.800399871765844, kd: 0.4536578645279997}
      hip_adduction: {kp: 15.538591148212134, kd: 1.0755349726681154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06563112814289478, phi_a_st: -0.27708266431294776, dphi_b: -0.038212803437650385, dphi_k_st: 0.03441817564730075, dphi_k_sw: -0.0373181264561305, dphi_a_st: -0.004113962030446971, bias: -0.4450384630960112}
      inter_leg: {phi_t_st: -0.01752803878466359, phi_il: -0.017591315823616064, phi_k_st: 0.07724124241780239, phi_k_sw: -0.18542807825175164, phi_a_st: 0.05654963901972242, dphi_il: -0.21903885484568256, bias: 0.5288032203553854}
      stance_knee: {phi_k_st: -0.015356555728392462, dphi_k_st: 0.109821328235532, bias: 0.093395867694793}
      swing_knee: {phi_k_sw: 0.05080730987707074, dphi_k_sw: 0.03138180212545504, bias: -0.10757903539074117}
      stance_ankle: {phi_b: -0.04930920728321288, phi_k_st: -0.004963497412715505, phi_a_st: 0.06518575832232903, phi_a_sw: 0.1307394474069489, dphi_t_st: -0.05664218073392012, dphi_il: 4.492610570519095e-05, dphi_k_st: -0.03828820014933565, dphi_a_st: -0.00848952921520037, dphi_a_sw: -0.01140952580534281, bias: -0.5752294130047398}
      swing_ankle: {phi_a_sw: 0.03760746837759708, dphi_a_sw: -0.09828811226476253, bias: 0.08967448526723355}
      hip_adduction: {phi_a_st: 0.19067268246484784, dphi_a_st: 0.03356828891102583, phi_roll: -0.003040401412576311, phi_yaw: -0.12342303447782968, phi_add: 0.07976742266031166, dphi_roll: 0.1300426787609297, dphi_yaw: 0.08176972562298274, dphi_add: -0.1337950566868646, bias: 0.20206477624704502}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286275401797236, inter_leg: 0.9776536486540843, stance_knee: 1.0513195003204712, swing_knee: 0.8087694787556032, stance_ankle: 1.0568636714269601, swing_ankle: 1.0110285660131249, hip_adduction: 0.9654463657954813}
    pd_gains:
      upper_body: {kp: 36.87535883376542, kd: 1.0944007390621637}
      inter_leg: {kp: 28.058715083641747, kd: 0.24336949699259944}
      stance_knee: {kp: 39.68572657266986, kd: 1.197924321882542}
      swing_knee: {kp: 2.6806533632901535, kd: 0.07136117743030702}
      stance_ankle: {kp: 34.476402010303595, kd: 0.3424563114434406}
      swing_ankle: {kp: 6.820124070399333, kd: 0.44081053187954394}
      hip_adduction: {kp: 15.522094308223323, kd: 1.02219172703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04385942274954712, phi_a_st: -0.25172623255737747, dphi_b: -0.05671398257461764, dphi_k_st: 0.08964848761316714, dphi_k_sw: -0.05014856651238963, dphi_a_st: 0.0027600501080287886, bias: -0.4698268423441612}
      inter_leg: {phi_t_st: -0.032630431757420905, phi_il: -0.017421088613278908, phi_k_st: 0.06196492890409635, phi_k_sw: -0.20508835890505303, phi_a_st: 0.007271670559782114, dphi_il: -0.22928661952546328, bias: 0.5444901347601356}
      stance_knee: {phi_k_st: -0.02972945265209407, dphi_k_st: 0.08306989364308408, bias: 0.11227228243783219}
      swing_knee: {phi_k_sw: 0.05780293183430973, dphi_k_sw: 0.036513884726408125, bias: -0.10993640358472376}
      stance_ankle: {phi_b: -0.055881160146227064, phi_k_st: -0.005307893573185491, phi_a_st: 0.06075544646446203, phi_a_sw: 0.10817004950185394, dphi_t_st: -0.07005706031687577, dphi_il: -0.011596549684323443, dphi_k_st: -0.0036284431055433773, dphi_a_st: 0.0018611653319923114, dphi_a_sw: -0.006563600642151923, bias: -0.5685923792991733}
      swing_ankle: {phi_a_sw: 0.02935501409889347, dphi_a_sw: -0.02254640023354831, bias: 0.05831712732330143}
      hip_adduction: {phi_a_st: 0.14049932685732933, dphi_a_st: 0.0444606201702588, phi_roll: 0.007983110116205061, phi_yaw: -0.11500328518365407, phi_add: 0.09507663766726619, dphi_roll: 0.14596080370509082, dphi_yaw: 0.08474160230066259, dphi_add: -0.057644745036115976, bias: 0.20989156357003436}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947000391344875, inter_leg: 0.9766824611364695, stance_knee: 1.0381062637512046, swing_knee: 0.8083837139677487, stance_ankle: 1.0678994690935923, swing_ankle: 1.0192572862219436, hip_adduction: 0.967974546553588}
    pd_gains:
      upper_body: {kp: 36.86862334824098, kd: 1.0725498146726504}
      inter_leg: {kp: 28.054052648359043, kd: 0.2181593596506394}
      stance_knee: {kp: 39.690933753138104, kd: 1.2052455137927394}
      swing_knee: {kp: 2.680608450199719, kd: 0.07383102140248766}
      stance_ankle: {kp: 34.46839405161575, kd: 0.3526948423935354}
      swing_ankle: {kp: 6.81079197790488, kd: 0.42712367992836014}
      hip_adduction: {kp: 15.518380358907987, kd: 1.0219389502982428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07688194109114622, phi_a_st: -0.24259943246334623, dphi_b: -0.05998813745437158, dphi_k_st: 0.09479384511574605, dphi_k_sw: -0.045237684408561935, dphi_a_st: 0.00026574708601924835, bias: -0.4691703005698859}
      inter_leg: {phi_t_st: -0.023512103370790755, phi_il: -0.022538154888705995, phi_k_st: 0.05346643082542652, phi_k_sw: -0.21301508203650024, phi_a_st: 0.012052447065792848, dphi_il: -0.21849596921316028, bias: 0.5330621067321402}
      stance_knee: {phi_k_st: -0.03850449358949724, dphi_k_st: 0.10218727449018859, bias: 0.10506891479508855}
      swing_knee: {phi_k_sw: 0.03945008907797317, dphi_k_sw: 0.04177013925680264, bias: -0.15029769978919283}
      stance_ankle: {phi_b: -0.04610034987589205, phi_k_st: -0.008398643617153478, phi_a_st: 0.0632336342391045, phi_a_sw: 0.10069631702010864, dphi_t_st: -0.0513551108387304, dphi_il: -0.008143234205176974, dphi_k_st: -0.015113742419089618, dphi_a_st: -0.04159350345801176, dphi_a_sw: 0.008488447823307595, bias: -0.5535124026302087}
      swing_ankle: {phi_a_sw: 0.03569344465696605, dphi_a_sw: -0.032103520279064754, bias: 0.06570783582456274}
      hip_adduction: {phi_a_st: 0.14523964999400876, dphi_a_st: 0.051532563527202375, phi_roll: 0.008527353580467509, phi_yaw: -0.11432462374579043, phi_add: 0.06040398069663613, dphi_roll: 0.11784610648116886, dphi_yaw: 0.09542450512277936, dphi_add: -0.08373414104185335, bias: 0.22263316717494364}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288294202868864, inter_leg: 0.9584003503680102, stance_knee: 1.035634804213104, swing_knee: 0.8248232927340531, stance_ankle: 1.0232055246635319, swing_ankle: 0.9920510217683256, hip_adduction: 0.981402506455358}
    pd_gains:
      upper_body: {kp: 36.852399609732096, kd: 1.089577393468906}
      inter_leg: {kp: 28.05507590148658, kd: 0.22734049350651958}
      stance_knee: {kp: 39.62531851709026, kd: 1.2669850044789068}
      swing_knee: {kp: 2.696677529496561, kd: 0.06874212296511992}
      stance_ankle: {kp: 34.444705664357386, kd: 0.35763403515484565}
      swing_ankle: {kp: 6.805636786298789, kd: 0.4380997070497632}
      hip_adduction: {kp: 15.506805063754697, kd: 1.0342987772589192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04476357359501778, phi_a_st: -0.2709107269987696, dphi_b: -0.030773851773645458, dphi_k_st: 0.06510693432942645, dphi_k_sw: -0.028491493882822478, dphi_a_st: -0.016857242537110982, bias: -0.4610483758847611}
      inter_leg: {phi_t_st: -0.04938858104180985, phi_il: -0.020911653178850978, phi_k_st: 0.07478294965000418, phi_k_sw: -0.20987262157462008, phi_a_st: 0.023706049371796822, dphi_il: -0.22838494537921586, bias: 0.5238199918285428}
      stance_knee: {phi_k_st: -0.019121682187937236, dphi_k_st: 0.10473160551564523, bias: 0.08699837768487378}
      swing_knee: {phi_k_sw: 0.055255530231578205, dphi_k_sw: 0.047394976508288625, bias: -0.11872770010913844}
      stance_ankle: {phi_b: -0.049408318854049005, phi_k_st: 0.007939556261727229, phi_a_st: 0.08126215299447373, phi_a_sw: 0.10442466258610776, dphi_t_st: -0.0576621297814896, dphi_il: -0.019613035980981727, dphi_k_st: -0.03573706889673696, dphi_a_st: -0.017775665551491578, dphi_a_sw: 0.0022943270977577104, bias: -0.5696595933608728}
      swing_ankle: {phi_a_sw: 0.05934228225207979, dphi_a_sw: -0.11307015734662447, bias: 0.10703469804560597}
      hip_adduction: {phi_a_st: 0.1902110313033879, dphi_a_st: 0.007062813953405098, phi_roll: 0.00031337313431173885, phi_yaw: -0.09772649630927929, phi_add: 0.08497753379107952, dphi_roll: 0.15158971074368802, dphi_yaw: 0.09003865217303102, dphi_add: -0.07809302835564519, bias: 0.21097129031635858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199954819091977, inter_leg: 0.9663813197983331, stance_knee: 1.0118116607423377, swing_knee: 0.82541047848548, stance_ankle: 1.0386150271655916, swing_ankle: 0.9718204613164872, hip_adduction: 0.96805656968956}
    pd_gains:
      upper_body: {kp: 36.887783375403586, kd: 1.114273520607588}
      inter_leg: {kp: 28.06222592999062, kd: 0.23551468373313075}
      stance_knee: {kp: 39.63983760089226, kd: 1.2589085099101642}
      swing_knee: {kp: 2.717054878195656, kd: 0.07074660709422373}
      stance_ankle: {kp: 34.43780304949315, kd: 0.34970829617431287}
      swing_ankle: {kp: 6.808345528266884, kd: 0.43158238296261}
      hip_adduction: {kp: 15.529278400440413, kd: 1.0318789876629166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06410847392710149, phi_a_st: -0.2528620441628507, dphi_b: -0.01802860512832689, dphi_k_st: 0.07975726253082514, dphi_k_sw: -0.03746321291227178, dphi_a_st: -0.011906040755310869, bias: -0.4774454124973939}
      inter_leg: {phi_t_st: -0.019337518487791406, phi_il: -0.040739479398178895, phi_k_st: 0.05277357074586488, phi_k_sw: -0.1943225228784018, phi_a_st: 0.03437672138460669, dphi_il: -0.21467853025114758, bias: 0.5439138005124956}
      stance_knee: {phi_k_st: -0.009318558223171219, dphi_k_st: 0.10715977719388038, bias: 0.1166820512615218}
      swing_knee: {phi_k_sw: 0.04631743346192308, dphi_k_sw: 0.053456459597251794, bias: -0.11866823870349158}
      stance_ankle: {phi_b: -0.04377933051652427, phi_k_st: -0.004507052978113059, phi_a_st: 0.06300614942215549, phi_a_sw: 0.13972082451364898, dphi_t_st: -0.05971246967056979, dphi_il: -0.004376998440867018, dphi_k_st: -0.03862655097312988, dphi_a_st: -0.01995601894872497, dphi_a_sw: 0.00439091525892633, bias: -0.5412389859612675}
      swing_ankle: {phi_a_sw: 0.04524296558782192, dphi_a_sw: -0.04669150437921996, bias: 0.0909973739724161}
      hip_adduction: {phi_a_st: 0.18671701178688932, dphi_a_st: 0.026616214290108173, phi_roll: -0.0009689506339753116, phi_yaw: -0.10292141359043316, phi_add: 0.08586020871331754, dphi_roll: 0.16154624633364698, dphi_yaw: 0.06706708832554775, dphi_add: -0.12446631744524933, bias: 0.20639160889256758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337772409127233, inter_leg: 0.9872659806994325, stance_knee: 1.0534135986927693, swing_knee: 0.8248974682515492, stance_ankle: 1.0263216854371187, swing_ankle: 1.0076861740354532, hip_adduction: 0.9838171248318092}
    pd_gains:
      upper_body: {kp: 36.873945849676474, kd: 1.0943975037582938}
      inter_leg: {kp: 28.06652279735986, kd: 0.2354872490774165}
      stance_knee: {kp: 39.63315406687988, kd: 1.267982707437011}
      swing_knee: {kp: 2.7197345367252526, kd: 0.05632102275276888}
      stance_ankle: {kp: 34.449715465090186, kd: 0.3467684428395516}
      swing_ankle: {kp: 6.808861978973736, kd: 0.43027943032082405}
      hip_adduction: {kp: 15.497041415632863, kd: 1.023470581704439}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04423075176755521, phi_a_st: -0.22671069009117076, dphi_b: 0.000563252970836673, dphi_k_st: 0.06208014570681746, dphi_k_sw: -0.04143269316533503, dphi_a_st: -0.014721487419612057, bias: -0.4687652664484023}
      inter_leg: {phi_t_st: -0.025445729657691672, phi_il: -0.018366785680635673, phi_k_st: 0.05524562932613297, phi_k_sw: -0.20805725985317516, phi_a_st: 0.023020875022434523, dphi_il: -0.22093865742775606, bias: 0.5388990501009359}
      stance_knee: {phi_k_st: -0.022317947890770556, dphi_k_st: 0.084397909666141, bias: 0.11505767696649409}
      swing_knee: {phi_k_sw: 0.06377847979632266, dphi_k_sw: 0.03944679670911712, bias: -0.12062811970195911}
      stance_ankle: {phi_b: -0.06577136231858853, phi_k_st: -0.0088313659185967, phi_a_st: 0.06044158279495777, phi_a_sw: 0.16103985583740404, dphi_t_st: -0.06969002750956693, dphi_il: -0.007476656168577752, dphi_k_st: 0.016452940065413296, dphi_a_st: -0.022173789247844407, dphi_a_sw: -0.010489109525224307, bias: -0.5752660249435451}
      swing_ankle: {phi_a_sw: 0.04984680979424494, dphi_a_sw: -0.08945695699716648, bias: 0.04302403039496679}
      hip_adduction: {phi_a_st: 0.18465813120581626, dphi_a_st: 0.036612346671105606, phi_roll: 0.007595987676108494, phi_yaw: -0.10226569262754892, phi_add: 0.08996947727918785, dphi_roll: 0.16852940637454286, dphi_yaw: 0.09620880882071683, dphi_add: -0.060252713447480864, bias: 0.21262458167168793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935354877930553, inter_leg: 0.9721720333704207, stance_knee: 1.0537944933590806, swing_knee: 0.8101430012095825, stance_ankle: 1.017554958749422, swing_ankle: 1.0138571212431422, hip_adduction: 0.9647110089179951}
    pd_gains:
      upper_body: {kp: 36.87883505624147, kd: 1.1079257929491662}
      inter_leg: {kp: 28.05066014255125, kd: 0.22348623036977922}
      stance_knee: {kp: 39.65846462038041, kd: 1.2625183686062238}
      swing_knee: {kp: 2.72262016021725, kd: 0.05733291450145053}
      stance_ankle: {kp: 34.438666062409695, kd: 0.3583280973528784}
      swing_ankle: {kp: 6.828087256129942, kd: 0.43329022279512963}
      hip_adduction: {kp: 15.553703474268957, kd: 1.0167856417096546}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053045090041765074, phi_a_st: -0.20651917836308675, dphi_b: -0.01749422447966991, dphi_k_st: 0.06040438077115331, dphi_k_sw: -0.03664323213477655, dphi_a_st: 0.0041478998595356874, bias: -0.4691112565876233}
      inter_leg: {phi_t_st: -0.018617860800354907, phi_il: -0.01607966810504464, phi_k_st: 0.05679867933976217, phi_k_sw: -0.19890546768250555, phi_a_st: 0.02672845029143556, dphi_il: -0.2010080998298612, bias: 0.5386238748752922}
      stance_knee: {phi_k_st: -0.016352084756659578, dphi_k_st: 0.1347063524122734, bias: 0.07980979717672457}
      swing_knee: {phi_k_sw: 0.054486212485626705, dphi_k_sw: 0.030824184880523256, bias: -0.11454187636654033}
      stance_ankle: {phi_b: -0.03764752358273506, phi_k_st: -0.0007906342025985847, phi_a_st: 0.054064084142722395, phi_a_sw: 0.1024210599772224, dphi_t_st: -0.08360243350807536, dphi_il: -0.005264207216415049, dphi_k_st: 0.001798170987845525, dphi_a_st: -0.060397156118711166, dphi_a_sw: 0.00011231926735921489, bias: -0.574251037986434}
      swing_ankle: {phi_a_sw: 0.043545062293027986, dphi_a_sw: -0.04036375917123594, bias: 0.09481850355158787}
      hip_adduction: {phi_a_st: 0.1816937768823314, dphi_a_st: 0.0450123393718678, phi_roll: 0.012867282642970082, phi_yaw: -0.09672580105398404, phi_add: 0.11741032729634623, dphi_roll: 0.13653979549886341, dphi_yaw: 0.0926220381781347, dphi_add: -0.12280233178537013, bias: 0.22195730290365506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9085738619963801, inter_leg: 0.9736407526767868, stance_knee: 1.0250678944866582, swing_knee: 0.838873483977071, stance_ankle: 1.0165125097217458, swing_ankle: 1.0153968613742215, hip_adduction: 0.9523518077754882}
    pd_gains:
      upper_body: {kp: 36.87340842883591, kd: 1.1053846994254435}
      inter_leg: {kp: 28.04862786157308, kd: 0.22835175910858077}
      stance_knee: {kp: 39.64467304268286, kd: 1.2630981496227165}
      swing_knee: {kp: 2.7261084045676727, kd: 0.06391887826000217}
      stance_ankle: {kp: 34.44678384859543, kd: 0.3731785629510685}
      swing_ankle: {kp: 6.835246598908368, kd: 0.43804606262353696}
      hip_adduction: {kp: 15.534459384031193, kd: 1.0754429629983435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06270548693508458, phi_a_st: -0.26835051605608107, dphi_b: -0.02813962024891102, dphi_k_st: 0.06461488961344503, dphi_k_sw: -0.049991356004336816, dphi_a_st: -0.012459177213756605, bias: -0.4698070546917062}
      inter_leg: {phi_t_st: -0.04282388888405925, phi_il: -0.013735214692310312, phi_k_st: 0.04933473426498952, phi_k_sw: -0.19965720725687994, phi_a_st: 0.03649630971971698, dphi_il: -0.20918793757619047, bias: 0.5250567597693576}
      stance_knee: {phi_k_st: -0.02077914378394982, dphi_k_st: 0.13222663931885015, bias: 0.09126601679252236}
      swing_knee: {phi_k_sw: 0.06205635850742422, dphi_k_sw: 0.038435614901033595, bias: -0.11194912243577085}
      stance_ankle: {phi_b: -0.04916077388850883, phi_k_st: -0.004245257289300084, phi_a_st: 0.044243250600410955, phi_a_sw: 0.1194559133591416, dphi_t_st: -0.06189962706696548, dphi_il: -0.003852352992393047, dphi_k_st: -0.03820999233153036, dphi_a_st: -0.014795894983499992, dphi_a_sw: -0.008127835241305639, bias: -0.5712672954449812}
      swing_ankle: {phi_a_sw: 0.03757769277596891, dphi_a_sw: -0.10874068138716107, bias: 0.07746081416002462}
      hip_adduction: {phi_a_st: 0.1883200823615285, dphi_a_st: 0.03488100397382683, phi_roll: 0.00325456839618721, phi_yaw: -0.12078397627657596, phi_add: 0.10242662495518294, dphi_roll: 0.1853118028824187, dphi_yaw: 0.07582878532372382, dphi_add: -0.060215475880328585, bias: 0.22107114729394464}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935114740508856, inter_leg: 0.9682492750745268, stance_knee: 1.009748749875509, swing_knee: 0.8346291773348845, stance_ankle: 1.0208956456177603, swing_ankle: 0.9987352509750528, hip_adduction: 0.9609209335192684}
    pd_gains:
      upper_body: {kp: 36.854383910766266, kd: 1.1018534476326332}
      inter_leg: {kp: 28.043634219839685, kd: 0.2266837502358029}
      stance_knee: {kp: 39.64792570419738, kd: 1.2521519764180884}
      swing_knee: {kp: 2.7208560013045675, kd: 0.06724054799779446}
      stance_ankle: {kp: 34.44799521106594, kd: 0.3384668107593097}
      swing_ankle: {kp: 6.779565426467831, kd: 0.47652815315868535}
      hip_adduction: {kp: 15.507778621693808, kd: 1.016915244118878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05729925294325077, phi_a_st: -0.2504895851008915, dphi_b: -0.03429841582355907, dphi_k_st: 0.08385197651281057, dphi_k_sw: -0.03899409207360348, dphi_a_st: -0.01663177241125885, bias: -0.46925189495300546}
      inter_leg: {phi_t_st: -0.01648267204639651, phi_il: -0.007300941898056412, phi_k_st: 0.047456609876235616, phi_k_sw: -0.21498691676578296, phi_a_st: 0.04479562805693581, dphi_il: -0.23024141896297107, bias: 0.5241459663324987}
      stance_knee: {phi_k_st: -0.012252420144404811, dphi_k_st: 0.14692967250467825, bias: 0.11011951278470734}
      swing_knee: {phi_k_sw: 0.0629625671312483, dphi_k_sw: 0.013145493035510734, bias: -0.1118789381975707}
      stance_ankle: {phi_b: -0.03943550521208323, phi_k_st: 0.006815235955247136, phi_a_st: 0.059943418660974364, phi_a_sw: 0.15670010169759296, dphi_t_st: -0.050116887165157005, dphi_il: -0.01068793974634135, dphi_k_st: 5.350207727576606e-05, dphi_a_st: -0.0054658695138704895, dphi_a_sw: -0.005012033295358024, bias: -0.5249311164177017}
      swing_ankle: {phi_a_sw: 0.04902122744443378, dphi_a_sw: -0.1450593111909035, bias: 0.051672606580147155}
      hip_adduction: {phi_a_st: 0.17396988307528014, dphi_a_st: 0.024158485429844802, phi_roll: -0.011444672840683756, phi_yaw: -0.10191107739941437, phi_add: 0.09063164030137219, dphi_roll: 0.17099525767640555, dphi_yaw: 0.08952733769793848, dphi_add: -0.13616679238183882, bias: 0.22007808381964175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445644598189799, inter_leg: 0.9853967986466736, stance_knee: 1.029279783403811, swing_knee: 0.8212683626377297, stance_ankle: 1.074271698815055, swing_ankle: 0.9395215378371057, hip_adduction: 0.9676181907021787}
    pd_gains:
      upper_body: {kp: 36.859375880706565, kd: 1.074222395047808}
      inter_leg: {kp: 28.031551879003892, kd: 0.24515094152203692}
      stance_knee: {kp: 39.71620215202481, kd: 1.268555657186921}
      swing_knee: {kp: 2.676506869712749, kd: 0.07133149999595438}
      stance_ankle: {kp: 34.42906382894768, kd: 0.3671199140665777}
      swing_ankle: {kp: 6.790745324579398, kd: 0.43211684694282}
      hip_adduction: {kp: 15.512212432999283, kd: 1.0001164663277315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04881297940617893, phi_a_st: -0.2501384124168778, dphi_b: -0.03869371455046644, dphi_k_st: 0.04283623018335577, dphi_k_sw: -0.026716324983966543, dphi_a_st: -0.012155159167586367, bias: -0.4621095231741819}
      inter_leg: {phi_t_st: -0.017911975036275528, phi_il: -0.031164328281167372, phi_k_st: 0.06872897052472478, phi_k_sw: -0.18830329833665965, phi_a_st: 0.018427238685475196, dphi_il: -0.20619309555724122, bias: 0.5160093700563932}
      stance_knee: {phi_k_st: -0.0025805012251064927, dphi_k_st: 0.1112995940203941, bias: 0.08937551032475458}
      swing_knee: {phi_k_sw: 0.09768411726470247, dphi_k_sw: 0.04227179774804615, bias: -0.10521634622611754}
      stance_ankle: {phi_b: -0.059461400132417054, phi_k_st: -0.023118043218064897, phi_a_st: 0.05675959052951411, phi_a_sw: 0.12926467578501158, dphi_t_st: -0.08762702176600753, dphi_il: -0.01544664709550139, dphi_k_st: 0.030119522447399398, dphi_a_st: -0.00521912475216571, dphi_a_sw: -0.007679907401529181, bias: -0.5623546058820432}
      swing_ankle: {phi_a_sw: 0.03798376439438032, dphi_a_sw: -0.10903726536990031, bias: 0.09661609815419316}
      hip_adduction: {phi_a_st: 0.18565185426458508, dphi_a_st: 0.04884324713867048, phi_roll: 0.003943354070588944, phi_yaw: -0.08231097820437103, phi_add: 0.08223637292115295, dphi_roll: 0.16621269760238078, dphi_yaw: 0.0764304199228897, dphi_add: -0.08638573687001179, bias: 0.22943653368956202}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9501485489692199, inter_leg: 0.9958483819034785, stance_knee: 1.0508181754346169, swing_knee: 0.798987899722664, stance_ankle: 1.0580976269407665, swing_ankle: 1.0142502981230606, hip_adduction: 0.9469263721167943}
    pd_gains:
      upper_body: {kp: 36.8719841245995, kd: 1.0784995667842416}
      inter_leg: {kp: 28.042699402927962, kd: 0.20541772245035092}
      stance_knee: {kp: 39.69006839761659, kd: 1.2110793543143565}
      swing_knee: {kp: 2.6875137430445792, kd: 0.06165208067007453}
      stance_ankle: {kp: 34.47599033446089, kd: 0.3622231428583533}
      swing_ankle: {kp: 6.80197539363448, kd: 0.42663449077998383}
      hip_adduction: {kp: 15.553959324904197, kd: 1.0793297249045355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059720633323843635, phi_a_st: -0.2521631116329923, dphi_b: -0.050634960231799586, dphi_k_st: 0.04489117909915536, dphi_k_sw: -0.03544736077911685, dphi_a_st: 0.0012281021727825535, bias: -0.47179219796348254}
      inter_leg: {phi_t_st: -0.014290620580605063, phi_il: -0.006400749851477721, phi_k_st: 0.07629280625841373, phi_k_sw: -0.20317575471815333, phi_a_st: 0.04842880928747909, dphi_il: -0.21695284077947988, bias: 0.5398708237762005}
      stance_knee: {phi_k_st: -0.03867139903870459, dphi_k_st: 0.1172733524927644, bias: 0.07949736461511257}
      swing_knee: {phi_k_sw: 0.03485657297263295, dphi_k_sw: 0.04386434378866528, bias: -0.14164051241833991}
      stance_ankle: {phi_b: -0.03912810060760938, phi_k_st: -0.006318341759753196, phi_a_st: 0.05990113913251713, phi_a_sw: 0.1629250156670578, dphi_t_st: -0.10157614035422655, dphi_il: -0.015204546779328608, dphi_k_st: 0.0047454308947782785, dphi_a_st: -0.04904581331363181, dphi_a_sw: -9.598275227340434e-05, bias: -0.5459267577657737}
      swing_ankle: {phi_a_sw: 0.03674059071668244, dphi_a_sw: -0.02389241299622542, bias: 0.054265746271672015}
      hip_adduction: {phi_a_st: 0.18526781959928412, dphi_a_st: 0.02848597805962421, phi_roll: -0.01412877043343907, phi_yaw: -0.10734274159404114, phi_add: 0.05630343460478388, dphi_roll: 0.11748745366670393, dphi_yaw: 0.08841586663568206, dphi_add: -0.06071949012682587, bias: 0.2166516523807651}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454241698108025, inter_leg: 0.9605630584915368, stance_knee: 1.0473467646905394, swing_knee: 0.8390381022996171, stance_ankle: 1.03957581479431, swing_ankle: 0.9836663891886436, hip_adduction: 0.9620692917561561}
    pd_gains:
      upper_body: {kp: 36.860434523969744, kd: 1.1064366522112112}
      inter_leg: {kp: 28.054327875217904, kd: 0.23079143359123075}
      stance_knee: {kp: 39.698884987747526, kd: 1.260640234396702}
      swing_knee: {kp: 2.714291805053979, kd: 0.06859766507893802}
      stance_ankle: {kp: 34.45697891803669, kd: 0.35159296874498563}
      swing_ankle: {kp: 6.799331391732626, kd: 0.4357592969732219}
      hip_adduction: {kp: 15.521455265961894, kd: 1.0371035318357535}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062152990294897924, phi_a_st: -0.27017738212174025, dphi_b: -0.0228133834900147, dphi_k_st: 0.05659104674044916, dphi_k_sw: -0.0487662108402218, dphi_a_st: -0.0050800792302384415, bias: -0.47020455806498407}
      inter_leg: {phi_t_st: -0.05239109261422919, phi_il: -0.011463898798981511, phi_k_st: 0.07351340802190427, phi_k_sw: -0.18889663110963584, phi_a_st: 0.023490892173459565, dphi_il: -0.1936377681727822, bias: 0.5254603338362179}
      stance_knee: {phi_k_st: -0.019530185928001924, dphi_k_st: 0.104305568372981, bias: 0.07840758164782652}
      swing_knee: {phi_k_sw: 0.056443887788940286, dphi_k_sw: 0.039747089758720225, bias: -0.12396044313421506}
      stance_ankle: {phi_b: -0.05133054174485055, phi_k_st: -0.020651577867423603, phi_a_st: 0.07988102237899673, phi_a_sw: 0.14543781797969516, dphi_t_st: -0.07622253054502029, dphi_il: -0.0015745762509901898, dphi_k_st: -0.03288070019243608, dphi_a_st: -0.016097684779120006, dphi_a_sw: -0.010478118404400195, bias: -0.5580617931664857}
      swing_ankle: {phi_a_sw: 0.056448302761745714, dphi_a_sw: -0.08156525888079251, bias: 0.03001218367789641}
      hip_adduction: {phi_a_st: 0.19299034408647645, dphi_a_st: 0.031780110523014736, phi_roll: 0.0018778791836038793, phi_yaw: -0.08202607735148826, phi_add: 0.07729184226792221, dphi_roll: 0.16769560709846876, dphi_yaw: 0.09581673463911855, dphi_add: -0.07419717743315003, bias: 0.21468082910909436}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930528285078059, inter_leg: 0.9591797659455229, stance_knee: 0.995681970857456, swing_knee: 0.8233702221425895, stance_ankle: 1.0300200583714822, swing_ankle: 0.9782509246285488, hip_adduction: 1.0131699502058178}
    pd_gains:
      upper_body: {kp: 36.855379105887835, kd: 1.1130786528489058}
      inter_leg: {kp: 28.027855985172742, kd: 0.22573015838932708}
      stance_knee: {kp: 39.68993333513821, kd: 1.2918410318210527}
      swing_knee: {kp: 2.700584305935757, kd: 0.08081141275280165}
      stance_ankle: {kp: 34.485323868514485, kd: 0.370395298768701}
      swing_ankle: {kp: 6.818334872466795, kd: 0.45192278713152906}
      hip_adduction: {kp: 15.515888781072286, kd: 1.0409324115294278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05778264086428174, phi_a_st: -0.2657442886736363, dphi_b: -0.033753629069269014, dphi_k_st: 0.03830078479807472, dphi_k_sw: -0.03763829365796112, dphi_a_st: -0.003683592910044788, bias: -0.46632755896132927}
      inter_leg: {phi_t_st: -0.012296635614970857, phi_il: -0.038836357982059665, phi_k_st: 0.07425493697913545, phi_k_sw: -0.1831687837124363, phi_a_st: 0.050857474059820454, dphi_il: -0.22112818318236463, bias: 0.5314054493787277}
      stance_knee: {phi_k_st: -0.022133576893179557, dphi_k_st: 0.10302918930130339, bias: 0.09172525562354883}
      swing_knee: {phi_k_sw: 0.06896729862355096, dphi_k_sw: 0.032391586358486324, bias: -0.1286151227670569}
      stance_ankle: {phi_b: -0.06636465566544857, phi_k_st: -0.004476089218788113, phi_a_st: 0.06902279499245959, phi_a_sw: 0.12391524141640473, dphi_t_st: -0.08448347129507826, dphi_il: -0.013894101713219545, dphi_k_st: -0.034280891359277484, dphi_a_st: -0.0125792993161645, dphi_a_sw: -0.003657568974722975, bias: -0.5647697005257208}
      swing_ankle: {phi_a_sw: 0.0626298027478695, dphi_a_sw: -0.060015659048514636, bias: 0.0902414533573307}
      hip_adduction: {phi_a_st: 0.18540862499587302, dphi_a_st: 0.07732655221345133, phi_roll: -0.006182581347822036, phi_yaw: -0.11178233195425942, phi_add: 0.0781492987240582, dphi_roll: 0.15846602332235213, dphi_yaw: 0.0679862861854349, dphi_add: -0.0787137990725013, bias: 0.21460720679712086}

winners:
  {}
winner_tournament_mean:
  {}
checksum: ecf2c43e403683c0
