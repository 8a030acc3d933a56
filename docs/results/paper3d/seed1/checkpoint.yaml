lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 233
generation: 233
evaluations: 34950
generation_rows: 233
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896]
previous_elite_fitness: []
elite_generation: [183, 184, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232]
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
    learning_rates: {upper_body: 0.9093936170010808, inter_leg: 0.9801873859114255, stance_knee: 0.9789964792021019, swing_knee: 0.920058099605845, stance_ankle: 1.078841612710068, swing_ankle: 1.0223835117815037, hip_adduction: 1.006726657383562}
    pd_gains:
      upper_body: {kp: 36.87594216821842, kd: 1.1195278717887}
      inter_leg: {kp: 28.054535409436976, kd: 0.19367322801679798}
      stance_knee: {kp: 39.5774320688092, kd: 1.29999808077097}
      swing_knee: {kp: 2.726917581535946, kd: 0.13146734024169326}
      stance_ankle: {kp: 34.42261617510671, kd: 0.41752953079450494}
      swing_ankle: {kp: 6.737058344685226, kd: 0.43397211239862243}
      hip_adduction: {kp: 15.57526318991446, kd: 1.0598492722743387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0688778380897051, phi_a_st: -0.18261605310002818, dphi_b: -0.02859611463675645, dphi_k_st: 0.0874579452536411, dphi_k_sw: -0.013819356607305277, dphi_a_st: 0.027041300705198928, bias: -0.46457246601700247}
      inter_leg: {phi_t_st: -0.005392275844690354, phi_il: 0.013108032093010296, phi_k_st: 0.01964301953216497, phi_k_sw: -0.12957927889645357, phi_a_st: 0.0653963085492518, dphi_il: -0.12851665189326217, bias: 0.5181448888925451}
      stance_knee: {phi_k_st: 0.017951936438483567, dphi_k_st: 0.12833878765200518, bias: 0.06087916745196271}
      swing_knee: {phi_k_sw: 0.06172355455443054, dphi_k_sw: -0.0234533848681591, bias: -0.13928947715249576}
      stance_ankle: {phi_b: -0.06457010111622821, phi_k_st: 0.021301918852885075, phi_a_st: 0.06570762302558925, phi_a_sw: 0.1210776577118166, dphi_t_st: -0.024628703450276995, dphi_il: -0.04177339905714784, dphi_k_st: 0.016344887904272805, dphi_a_st: 0.015569270036044837, dphi_a_sw: -0.013945082048554977, bias: -0.5486446515036731}
      swing_ankle: {phi_a_sw: -0.0943651204041106, dphi_a_sw: -0.038662131123516144, bias: 0.04620989991234353}
      hip_adduction: {phi_a_st: 0.1108083079413497, dphi_a_st: -0.09143932249767203, phi_roll: 0.022250411222646836, phi_yaw: -0.106621406229472, phi_add: 0.12083264993270845, dphi_roll: 0.10898939364699432, dphi_yaw: 0.02350730639250066, dphi_add: -0.05552713509280697, bias: 0.19655692347147274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8955545887047325, inter_leg: 0.9952456328054026, stance_knee: 0.9661416326749699, swing_knee: 0.9159183375368808, stance_ankle: 1.0579356744015491, swing_ankle: 1.0049954634741656, hip_adduction: 1.0002240122733368}
    pd_gains:
      upper_body: {kp: 36.875127842774944, kd: 1.0962783003139507}
      inter_leg: {kp: 28.06207028332722, kd: 0.23648831276407317}
      stance_knee: {kp: 39.56368424338733, kd: 1.2987615812449}
      swing_knee: {kp: 2.7473883231501732, kd: 0.1324918844874426}
      stance_ankle: {kp: 34.403446644403914, kd: 0.4149806741967291}
      swing_ankle: {kp: 6.7750040156533125, kd: 0.43893164912835325}
      hip_adduction: {kp: 15.572141207052539, kd: 1.0369981474135104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07275989142983069, phi_a_st: -0.22979472439102325, dphi_b: -0.03608010736239267, dphi_k_st: 0.08242867852023972, dphi_k_sw: -0.011805588193832007, dphi_a_st: 0.011156921157315583, bias: -0.46032109412449107}
      inter_leg: {phi_t_st: 0.012350998921550248, phi_il: 0.01511220667844695, phi_k_st: 0.0413542987472341, phi_k_sw: -0.12778184090785114, phi_a_st: 0.030868957807554, dphi_il: -0.11855967843354465, bias: 0.4995463115540464}
      stance_knee: {phi_k_st: -0.006888227498263595, dphi_k_st: 0.10248487212907341, bias: 0.06675661038977526}
      swing_knee: {phi_k_sw: 0.09250339139863847, dphi_k_sw: 0.004196554393134694, bias: -0.10069892346137722}
      stance_ankle: {phi_b: -0.032537939802139086, phi_k_st: 0.018183307251691438, phi_a_st: 0.047629008256074905, phi_a_sw: 0.08606912255597753, dphi_t_st: -0.00833450090367124, dphi_il: -0.02467436989843684, dphi_k_st: 0.01648107229926499, dphi_a_st: 0.01711256050672265, dphi_a_sw: -0.013727017055125409, bias: -0.5245569267358453}
      swing_ankle: {phi_a_sw: -0.07215268299759696, dphi_a_sw: -0.07453972107879321, bias: 0.042988581510486304}
      hip_adduction: {phi_a_st: 0.11404328041180113, dphi_a_st: -0.11533062370940325, phi_roll: 0.011545845192655375, phi_yaw: -0.08891723342864269, phi_add: 0.09241691162938866, dphi_roll: 0.12949904987654526, dphi_yaw: 0.039530686417991796, dphi_add: -0.06196507941447605, bias: 0.18200213440563615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9033359092586453, inter_leg: 0.9983246325369312, stance_knee: 1.0595912047342118, swing_knee: 0.9127819148508968, stance_ankle: 1.0490212630475317, swing_ankle: 1.0126424233427893, hip_adduction: 0.9816521760040738}
    pd_gains:
      upper_body: {kp: 36.87651833211254, kd: 1.0912188427983682}
      inter_leg: {kp: 28.03237386589284, kd: 0.18405001848907995}
      stance_knee: {kp: 39.57149627801392, kd: 1.304340341816532}
      swing_knee: {kp: 2.7567368479063483, kd: 0.12937168983460068}
      stance_ankle: {kp: 34.40285684221889, kd: 0.4273886982786948}
      swing_ankle: {kp: 6.754376785673441, kd: 0.43744618025137044}
      hip_adduction: {kp: 15.57295546456073, kd: 1.0404639622573566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06062471031021977, phi_a_st: -0.18166950711971952, dphi_b: -0.04455870840960535, dphi_k_st: 0.06130361855541766, dphi_k_sw: -0.010627123235696699, dphi_a_st: 0.039874391718470015, bias: -0.4650963602871856}
      inter_leg: {phi_t_st: -0.002903291622246398, phi_il: 0.011033309725909109, phi_k_st: 0.006210841698627624, phi_k_sw: -0.18297720254668923, phi_a_st: 0.02229102690660374, dphi_il: -0.11476011718373631, bias: 0.5393675507197377}
      stance_knee: {phi_k_st: 0.037688496185262564, dphi_k_st: 0.11391002387397653, bias: 0.0500409472563875}
      swing_knee: {phi_k_sw: 0.08944616695173585, dphi_k_sw: 0.008675977960681692, bias: -0.14188890661570705}
      stance_ankle: {phi_b: -0.03748695569141097, phi_k_st: 0.019953484945795567, phi_a_st: 0.019397134731681358, phi_a_sw: 0.08891714511409131, dphi_t_st: 0.0059311953268539296, dphi_il: -0.009652023544443734, dphi_k_st: -0.00020400772933835314, dphi_a_st: 0.012369615859796484, dphi_a_sw: -0.011411410141502619, bias: -0.5263775371350077}
      swing_ankle: {phi_a_sw: -0.05866900556460684, dphi_a_sw: -0.07012896474777336, bias: 0.05681346590861235}
      hip_adduction: {phi_a_st: 0.11584162560535056, dphi_a_st: -0.11395399306594478, phi_roll: 0.016912498412579264, phi_yaw: -0.09235618944691493, phi_add: 0.10971593558165366, dphi_roll: 0.12049919849856348, dphi_yaw: 0.03672864272704174, dphi_add: -0.04509728397289596, bias: 0.19164407084508897}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9543485002253678, inter_leg: 0.9647638216807686, stance_knee: 0.9756037381540044, swing_knee: 0.8385386283935936, stance_ankle: 0.9989333517608023, swing_ankle: 1.022020355634812, hip_adduction: 1.0177103345307157}
    pd_gains:
      upper_body: {kp: 36.86862614362171, kd: 1.107697610853385}
      inter_leg: {kp: 28.049385310975104, kd: 0.2192100749964643}
      stance_knee: {kp: 39.58576396787557, kd: 1.3265240560550506}
      swing_knee: {kp: 2.725637653900106, kd: 0.13950453369508806}
      stance_ankle: {kp: 34.40330266720241, kd: 0.378907796894868}
      swing_ankle: {kp: 6.76761877839653, kd: 0.4267813346677443}
      hip_adduction: {kp: 15.57911628736583, kd: 1.0534094265170002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0626717973596003, phi_a_st: -0.1704532095887908, dphi_b: -0.023692153179495107, dphi_k_st: 0.08463896564965151, dphi_k_sw: -0.009474508980184393, dphi_a_st: 0.010979910211201746, bias: -0.45744641421623017}
      inter_leg: {phi_t_st: -0.023977720820925058, phi_il: -0.006487127974771142, phi_k_st: 0.04190759372223669, phi_k_sw: -0.12767383665752047, phi_a_st: 0.055288448562596015, dphi_il: -0.1185050451284709, bias: 0.5067473756743447}
      stance_knee: {phi_k_st: 0.01794417210643436, dphi_k_st: 0.09238930949958833, bias: 0.04536086107141031}
      swing_knee: {phi_k_sw: 0.08445041027286851, dphi_k_sw: -0.00992433511998916, bias: -0.10253556163754654}
      stance_ankle: {phi_b: -0.034066189258746424, phi_k_st: 0.04148981497830068, phi_a_st: 0.04080179112744978, phi_a_sw: 0.07856100610741734, dphi_t_st: -0.0021535345030615173, dphi_il: -0.037541645783848915, dphi_k_st: 0.0183964026338926, dphi_a_st: 0.016687197697344697, dphi_a_sw: -0.013658928877579428, bias: -0.5283588845545023}
      swing_ankle: {phi_a_sw: -0.0697557287025421, dphi_a_sw: -0.043203317164294756, bias: 0.0738109711628882}
      hip_adduction: {phi_a_st: 0.12383849838361297, dphi_a_st: -0.0938810975955485, phi_roll: 0.020832404920805826, phi_yaw: -0.1020512066950309, phi_add: 0.1401403780164884, dphi_roll: 0.11919331414155492, dphi_yaw: 0.06695628858209111, dphi_add: -0.05317183964568532, bias: 0.18501049865341546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518705711902726, inter_leg: 0.9606051619859718, stance_knee: 0.9775296566746805, swing_knee: 0.8971275337268696, stance_ankle: 1.0506423760173544, swing_ankle: 1.0167098896261186, hip_adduction: 1.023618655512633}
    pd_gains:
      upper_body: {kp: 36.86443254970617, kd: 1.1032112672412753}
      inter_leg: {kp: 28.05751482262216, kd: 0.21582864610765537}
      stance_knee: {kp: 39.588073538277435, kd: 1.322547379106986}
      swing_knee: {kp: 2.7325260810356546, kd: 0.14120501780461683}
      stance_ankle: {kp: 34.425033006253095, kd: 0.36608176916482205}
      swing_ankle: {kp: 6.766199928074044, kd: 0.4231233266538902}
      hip_adduction: {kp: 15.580809666766056, kd: 1.0475735535500623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05721955456215396, phi_a_st: -0.17024957934702567, dphi_b: -0.021886867153107746, dphi_k_st: 0.0665786409393653, dphi_k_sw: -0.0038579529740581063, dphi_a_st: 0.008010879160950581, bias: -0.45082219981109806}
      inter_leg: {phi_t_st: -0.02276621411965406, phi_il: -0.014579597768785396, phi_k_st: 0.04076786580686197, phi_k_sw: -0.12373351340676896, phi_a_st: 0.02276644633505592, dphi_il: -0.12804330589832275, bias: 0.5070071101799785}
      stance_knee: {phi_k_st: 0.01782748330450686, dphi_k_st: 0.08930500269991032, bias: 0.05428356260116465}
      swing_knee: {phi_k_sw: 0.0819033334958856, dphi_k_sw: -0.005079023880705607, bias: -0.1342069765036409}
      stance_ankle: {phi_b: -0.0312770914759007, phi_k_st: 0.03814876923284645, phi_a_st: 0.04798004229830259, phi_a_sw: 0.09473790580286945, dphi_t_st: 0.007132576727509212, dphi_il: -0.025939108505473103, dphi_k_st: 0.03160281518216363, dphi_a_st: -0.006119526286796484, dphi_a_sw: -0.020258181092203984, bias: -0.5413274305621508}
      swing_ankle: {phi_a_sw: -0.06611749734019631, dphi_a_sw: -0.04268694890432378, bias: 0.07364266790056283}
      hip_adduction: {phi_a_st: 0.13143148892513382, dphi_a_st: -0.08850512569617602, phi_roll: 0.01843363720368379, phi_yaw: -0.10300988296184314, phi_add: 0.13402004568300116, dphi_roll: 0.11849040752579876, dphi_yaw: 0.04402171898605248, dphi_add: -0.05963625035703442, bias: 0.18430127648345943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9613611103493874, inter_leg: 0.9647638216807686, stance_knee: 0.9756037381540044, swing_knee: 0.8927629439910858, stance_ankle: 1.0143967477718634, swing_ankle: 1.0271258587423397, hip_adduction: 1.0131134655854601}
    pd_gains:
      upper_body: {kp: 36.86651103310026, kd: 1.0922201961849187}
      inter_leg: {kp: 28.050827986408347, kd: 0.22486681466457253}
      stance_knee: {kp: 39.58938436381944, kd: 1.3315101520423778}
      swing_knee: {kp: 2.735833577538319, kd: 0.11641970310205266}
      stance_ankle: {kp: 34.42985582212643, kd: 0.389493609241068}
      swing_ankle: {kp: 6.728020735234123, kd: 0.4286099586643136}
      hip_adduction: {kp: 15.57313556626843, kd: 1.0498529451699992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058096990449748524, phi_a_st: -0.1596293699847813, dphi_b: -0.031265557374774294, dphi_k_st: 0.0766416507007748, dphi_k_sw: -0.011720263750140672, dphi_a_st: 0.010979910211201746, bias: -0.4574709459554722}
      inter_leg: {phi_t_st: -0.02897622014679568, phi_il: 0.005158791732303778, phi_k_st: 0.03819411116928269, phi_k_sw: -0.1367179229045319, phi_a_st: 0.03607886642749395, dphi_il: -0.12514915010639036, bias: 0.502359190095175}
      stance_knee: {phi_k_st: 0.022684564250875817, dphi_k_st: 0.09685236801303854, bias: 0.05048772119538018}
      swing_knee: {phi_k_sw: 0.044721303122985764, dphi_k_sw: -0.012064325924870674, bias: -0.11906239505675358}
      stance_ankle: {phi_b: -0.033686709224018646, phi_k_st: 0.025968188473014152, phi_a_st: 0.04195917497702448, phi_a_sw: 0.07892024352622283, dphi_t_st: -0.02153067108633549, dphi_il: -0.04126663304891988, dphi_k_st: -0.002846915337938788, dphi_a_st: 0.004337999061603529, dphi_a_sw: -0.010479802481046099, bias: -0.528174601682181}
      swing_ankle: {phi_a_sw: -0.060784253235219056, dphi_a_sw: -0.040976095546410726, bias: 0.05495898672936348}
      hip_adduction: {phi_a_st: 0.1014779399209318, dphi_a_st: -0.10779616132202702, phi_roll: 0.02621837690418021, phi_yaw: -0.09726223627077249, phi_add: 0.1358216012271418, dphi_roll: 0.1301013081487091, dphi_yaw: 0.07534174276426012, dphi_add: -0.06137137126308373, bias: 0.20562574725927743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9599945102790081, inter_leg: 1.0587418016839667, stance_knee: 0.9775721645665018, swing_knee: 0.937490662618687, stance_ankle: 1.0116678197962048, swing_ankle: 1.023189977240587, hip_adduction: 1.0143833938131237}
    pd_gains:
      upper_body: {kp: 36.90156107034846, kd: 1.095869695199512}
      inter_leg: {kp: 28.06751316326828, kd: 0.19751078035259623}
      stance_knee: {kp: 39.581450045150945, kd: 1.3193504840278676}
      swing_knee: {kp: 2.7398561377167754, kd: 0.13716771362335775}
      stance_ankle: {kp: 34.43501379718242, kd: 0.4105241912218247}
      swing_ankle: {kp: 6.728579069206339, kd: 0.4025791656915104}
      hip_adduction: {kp: 15.568750316489906, kd: 1.0388220629087939}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051585386292021515, phi_a_st: -0.1777717061121768, dphi_b: -0.021668697882994505, dphi_k_st: 0.08743604560664865, dphi_k_sw: -0.005695717861660507, dphi_a_st: 0.005494445811864137, bias: -0.4588653581286004}
      inter_leg: {phi_t_st: -0.022907013558219995, phi_il: 0.0011974215312401774, phi_k_st: 0.029567241106933574, phi_k_sw: -0.14213490812224397, phi_a_st: 0.003958788832744767, dphi_il: -0.11523653940894692, bias: 0.5086298245157591}
      stance_knee: {phi_k_st: 0.013113213020811096, dphi_k_st: 0.10705390335878366, bias: 0.04720093814787235}
      swing_knee: {phi_k_sw: 0.051715070702325956, dphi_k_sw: -0.024070187640957915, bias: -0.10490354698803804}
      stance_ankle: {phi_b: -0.041237631413022974, phi_k_st: 0.005563451825064751, phi_a_st: 0.07261391938579058, phi_a_sw: 0.09419804044135781, dphi_t_st: -0.026919223323046377, dphi_il: -0.03130504221249939, dphi_k_st: 0.012061795272149442, dphi_a_st: 0.0016823990269312404, dphi_a_sw: -0.0036673772798275577, bias: -0.5307552092613746}
      swing_ankle: {phi_a_sw: -0.07594698311533031, dphi_a_sw: -0.03885525781001415, bias: 0.06472979152068825}
      hip_adduction: {phi_a_st: 0.110789717793762, dphi_a_st: -0.09731284800678203, phi_roll: 0.015639398908733067, phi_yaw: -0.09990408009079481, phi_add: 0.12087106405133351, dphi_roll: 0.1292699901480593, dphi_yaw: 0.015308783423953589, dphi_add: -0.04485875293103773, bias: 0.1807520459226515}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9680718319170087, inter_leg: 0.9966269051074486, stance_knee: 0.9669231529681269, swing_knee: 0.8735609294259546, stance_ankle: 1.014789578292387, swing_ankle: 1.0464691164219417, hip_adduction: 1.0183470672905988}
    pd_gains:
      upper_body: {kp: 36.861052139234616, kd: 1.090238267415918}
      inter_leg: {kp: 28.056199390918636, kd: 0.2041303482041098}
      stance_knee: {kp: 39.59559981403313, kd: 1.331905578309803}
      swing_knee: {kp: 2.7396508753314026, kd: 0.1234957974079572}
      stance_ankle: {kp: 34.456714472352616, kd: 0.3972191251797561}
      swing_ankle: {kp: 6.721976563569713, kd: 0.42524295189281347}
      hip_adduction: {kp: 15.58897056918205, kd: 1.0361769595970527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055263913364147196, phi_a_st: -0.19751170279891928, dphi_b: -0.031830011346726965, dphi_k_st: 0.06129907684888162, dphi_k_sw: -0.0049209427446719415, dphi_a_st: 0.015129259909818615, bias: -0.45912527789075874}
      inter_leg: {phi_t_st: -0.033272276394467074, phi_il: 0.0019067758803390537, phi_k_st: 0.041804562471913546, phi_k_sw: -0.13250946268448344, phi_a_st: 0.010121028499386007, dphi_il: -0.12298036773723355, bias: 0.504777455662754}
      stance_knee: {phi_k_st: 0.018169798668925093, dphi_k_st: 0.09977977340596693, bias: 0.046234096824665345}
      swing_knee: {phi_k_sw: 0.04799675664355866, dphi_k_sw: -0.008049406763347476, bias: -0.11837525029940167}
      stance_ankle: {phi_b: -0.028654705431138988, phi_k_st: 0.025089450591360862, phi_a_st: 0.047677025931380686, phi_a_sw: 0.07910449826455707, dphi_t_st: -0.02431897791202861, dphi_il: -0.03509602450206979, dphi_k_st: -0.001692455486553841, dphi_a_st: 0.020860020941250633, dphi_a_sw: -0.011473991415475502, bias: -0.5266696623752991}
      swing_ankle: {phi_a_sw: -0.06450485139605636, dphi_a_sw: -0.036357340899338425, bias: 0.050975634706647864}
      hip_adduction: {phi_a_st: 0.10380267454732517, dphi_a_st: -0.06300929314179289, phi_roll: 0.03355418465773502, phi_yaw: -0.10315199192947933, phi_add: 0.13514338567382223, dphi_roll: 0.1266799680041964, dphi_yaw: 0.07206666342446624, dphi_add: -0.06450772256242662, bias: 0.20606649765691878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9293455764142272, inter_leg: 1.0061770102028498, stance_knee: 0.9836945633212127, swing_knee: 0.9075394645430007, stance_ankle: 1.0703852771215356, swing_ankle: 1.0355321405513012, hip_adduction: 0.981098483456874}
    pd_gains:
      upper_body: {kp: 36.86972879828399, kd: 1.0975523511548675}
      inter_leg: {kp: 28.064061202906192, kd: 0.1977079858182376}
      stance_knee: {kp: 39.584280165193896, kd: 1.2953350645984636}
      swing_knee: {kp: 2.7379529070282365, kd: 0.1047312876239264}
      stance_ankle: {kp: 34.44992997683221, kd: 0.38533967391112006}
      swing_ankle: {kp: 6.717907399691427, kd: 0.39099495893680514}
      hip_adduction: {kp: 15.560173099607493, kd: 1.0309780680310985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039796741460974346, phi_a_st: -0.20116313778582648, dphi_b: -0.019447240771325872, dphi_k_st: 0.07093043693230675, dphi_k_sw: -0.008069409840841165, dphi_a_st: 0.005066902846785952, bias: -0.4545133513400259}
      inter_leg: {phi_t_st: -0.037693991698018445, phi_il: 0.010874777769444103, phi_k_st: 0.03486088580382334, phi_k_sw: -0.11783741653250285, phi_a_st: 0.031831433494435374, dphi_il: -0.11802634771189074, bias: 0.5121877240092709}
      stance_knee: {phi_k_st: 0.019226357350359942, dphi_k_st: 0.10459808891544065, bias: 0.056455321543011125}
      swing_knee: {phi_k_sw: 0.0536871624982751, dphi_k_sw: 0.011708608318967395, bias: -0.09709242197137888}
      stance_ankle: {phi_b: -0.0726938533537016, phi_k_st: 0.022281622191915044, phi_a_st: 0.07984158127478334, phi_a_sw: 0.09865555052439626, dphi_t_st: -0.015101489471806853, dphi_il: -0.02734467292715371, dphi_k_st: 0.061798797949684826, dphi_a_st: 0.009016950280523236, dphi_a_sw: -0.012476673820149862, bias: -0.5728285408362093}
      swing_ankle: {phi_a_sw: -0.0689369065630319, dphi_a_sw: -0.029606486862247452, bias: 0.07605096586094968}
      hip_adduction: {phi_a_st: 0.10648829023850524, dphi_a_st: -0.09420852445693942, phi_roll: 0.021070933140837512, phi_yaw: -0.09716307765285595, phi_add: 0.13042762143743192, dphi_roll: 0.11481857757612221, dphi_yaw: 0.07791652725847838, dphi_add: -0.09037490254435018, bias: 0.19564860889136623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9600685077062387, inter_leg: 1.0043125469194492, stance_knee: 0.9772894668120684, swing_knee: 0.935618062315746, stance_ankle: 1.0244576548770954, swing_ankle: 1.0246035337696193, hip_adduction: 0.9848953560604587}
    pd_gains:
      upper_body: {kp: 36.86225817352848, kd: 1.0896562099962455}
      inter_leg: {kp: 28.05174409811804, kd: 0.21354405696504233}
      stance_knee: {kp: 39.571629485338626, kd: 1.3230091103636774}
      swing_knee: {kp: 2.7179362623483327, kd: 0.13559868090986096}
      stance_ankle: {kp: 34.42401949779204, kd: 0.3945395798960212}
      swing_ankle: {kp: 6.7220222793314495, kd: 0.41093285708982874}
      hip_adduction: {kp: 15.59406679682645, kd: 1.051433010413894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04251855316538684, phi_a_st: -0.17444743154988937, dphi_b: -0.038691240590646145, dphi_k_st: 0.052838456449955884, dphi_k_sw: -0.007322411502259277, dphi_a_st: 0.0007994350210975779, bias: -0.4710290878255388}
      inter_leg: {phi_t_st: -0.004096848711889891, phi_il: -0.021044140657050348, phi_k_st: 0.04585008677207348, phi_k_sw: -0.11144720000842225, phi_a_st: 0.03707229793422818, dphi_il: -0.11176213754312189, bias: 0.5267999937044833}
      stance_knee: {phi_k_st: 0.001616155914274997, dphi_k_st: 0.09387590615443636, bias: 0.05346878307339077}
      swing_knee: {phi_k_sw: 0.10421577813298533, dphi_k_sw: -0.008226553330750215, bias: -0.09579457506037983}
      stance_ankle: {phi_b: -0.03891419625337852, phi_k_st: 0.02008323233440762, phi_a_st: 0.036754161926536986, phi_a_sw: 0.09182703350922244, dphi_t_st: -0.045511715711851614, dphi_il: -0.03719496185550964, dphi_k_st: -0.010056213913505228, dphi_a_st: 0.032516996970256236, dphi_a_sw: -0.0013768427315536081, bias: -0.5594413372825839}
      swing_ankle: {phi_a_sw: -0.06617827969873333, dphi_a_sw: -0.05416933194409662, bias: 0.07699198565486429}
      hip_adduction: {phi_a_st: 0.1276981509327544, dphi_a_st: -0.11820586512626462, phi_roll: 0.020768991034828828, phi_yaw: -0.10562094856875409, phi_add: 0.13817643486919257, dphi_roll: 0.13354435528432212, dphi_yaw: 0.027579682734512695, dphi_add: -0.05568069949683316, bias: 0.1965389521537292}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671512750875875, inter_leg: 1.022463594712678, stance_knee: 0.98685876774713, swing_knee: 0.8811459398887475, stance_ankle: 1.010958754560675, swing_ankle: 1.0302839744093102, hip_adduction: 1.0073931978475754}
    pd_gains:
      upper_body: {kp: 36.870886819310535, kd: 1.0833574367619512}
      inter_leg: {kp: 28.051928476642278, kd: 0.20661937259565524}
      stance_knee: {kp: 39.56348549313249, kd: 1.3312476673426816}
      swing_knee: {kp: 2.726562539935066, kd: 0.1361798519977081}
      stance_ankle: {kp: 34.42876232827583, kd: 0.40924965602162683}
      swing_ankle: {kp: 6.702156132904365, kd: 0.42840386552234966}
      hip_adduction: {kp: 15.563907245010945, kd: 1.0513360553221283}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04682009588611192, phi_a_st: -0.1840120078459959, dphi_b: -0.04454684686895507, dphi_k_st: 0.053134552493213326, dphi_k_sw: 0.0010471063379432644, dphi_a_st: 0.009177674171245029, bias: -0.46776071380383605}
      inter_leg: {phi_t_st: -0.004328315120143864, phi_il: -0.01837354417607184, phi_k_st: 0.046382337853031086, phi_k_sw: -0.11263772074194564, phi_a_st: 0.028699648700513485, dphi_il: -0.11722751326395672, bias: 0.5226058082670227}
      stance_knee: {phi_k_st: 0.004683067937320361, dphi_k_st: 0.09446821730264134, bias: 0.04908501933362378}
      swing_knee: {phi_k_sw: 0.10791921896628012, dphi_k_sw: -0.004810413963680897, bias: -0.09731306380752565}
      stance_ankle: {phi_b: -0.039017688493162624, phi_k_st: 0.01735380495001975, phi_a_st: 0.0499886175868537, phi_a_sw: 0.08813018288862254, dphi_t_st: -0.05221413852645727, dphi_il: -0.025559495440013867, dphi_k_st: 0.005618301044765689, dphi_a_st: 0.03980150737146462, dphi_a_sw: 0.00022451833567977406, bias: -0.5434512278730294}
      swing_ankle: {phi_a_sw: -0.06348798092416845, dphi_a_sw: -0.054508997409477615, bias: 0.0835809514867769}
      hip_adduction: {phi_a_st: 0.09674722896149025, dphi_a_st: -0.11476940290695727, phi_roll: 0.01960093585152653, phi_yaw: -0.10554211067203415, phi_add: 0.13081635658974763, dphi_roll: 0.12742601420207214, dphi_yaw: 0.018470049751724293, dphi_add: -0.04635188236865101, bias: 0.19352869613339704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671512750875875, inter_leg: 1.0007336312338422, stance_knee: 0.98685876774713, swing_knee: 0.82988891051675, stance_ankle: 1.010958754560675, swing_ankle: 1.022997388724386, hip_adduction: 1.021886914718695}
    pd_gains:
      upper_body: {kp: 36.870886819310535, kd: 1.0833574367619512}
      inter_leg: {kp: 28.051928476642278, kd: 0.20661937259565524}
      stance_knee: {kp: 39.567557469179974, kd: 1.3312476673426816}
      swing_knee: {kp: 2.740821587701898, kd: 0.11800575082923043}
      stance_ankle: {kp: 34.42876232827583, kd: 0.40924965602162683}
      swing_ankle: {kp: 6.702156132904365, kd: 0.4289505115872156}
      hip_adduction: {kp: 15.578861032305852, kd: 1.0513360553221283}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04840708645545453, phi_a_st: -0.20172051728553306, dphi_b: -0.04454684686895507, dphi_k_st: 0.053134552493213326, dphi_k_sw: 0.0010471063379432644, dphi_a_st: 0.019929089911319423, bias: -0.46776071380383605}
      inter_leg: {phi_t_st: -0.004328315120143864, phi_il: -0.02337818208287057, phi_k_st: 0.03290410956683704, phi_k_sw: -0.11338603404977102, phi_a_st: 0.009853670823900755, dphi_il: -0.126932729349248, bias: 0.5093711297778172}
      stance_knee: {phi_k_st: 0.004683067937320361, dphi_k_st: 0.09727420548791349, bias: 0.06038008421465362}
      swing_knee: {phi_k_sw: 0.10791921896628012, dphi_k_sw: -0.004810413963680897, bias: -0.12415747136952153}
      stance_ankle: {phi_b: -0.03768001538892991, phi_k_st: 0.01735380495001975, phi_a_st: 0.039214131470463404, phi_a_sw: 0.08813018288862254, dphi_t_st: -0.05221413852645727, dphi_il: -0.03667642602283954, dphi_k_st: 0.005618301044765689, dphi_a_st: 0.0066448419521980655, dphi_a_sw: -0.014291209605536804, bias: -0.5434512278730294}
      swing_ankle: {phi_a_sw: -0.06348798092416845, dphi_a_sw: -0.029326330566248712, bias: 0.0835809514867769}
      hip_adduction: {phi_a_st: 0.11708351155707264, dphi_a_st: -0.10839550739917504, phi_roll: 0.01960093585152653, phi_yaw: -0.10289603580496581, phi_add: 0.13081635658974763, dphi_roll: 0.12875306744033038, dphi_yaw: 0.018470049751724293, dphi_add: -0.07044625586340718, bias: 0.19352869613339704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9547660563781235, inter_leg: 1.0434651811720483, stance_knee: 0.9960584308303847, swing_knee: 0.9485769846030735, stance_ankle: 1.005146232351796, swing_ankle: 1.0227702785527828, hip_adduction: 0.9940581015111489}
    pd_gains:
      upper_body: {kp: 36.901448305337084, kd: 1.1277194970615014}
      inter_leg: {kp: 28.05570559591387, kd: 0.22054717240199845}
      stance_knee: {kp: 39.584840212263515, kd: 1.3064419776003202}
      swing_knee: {kp: 2.74824632286812, kd: 0.131422960132483}
      stance_ankle: {kp: 34.40941059162942, kd: 0.3814507229807816}
      swing_ankle: {kp: 6.715223622101428, kd: 0.4495427912964658}
      hip_adduction: {kp: 15.571700546746769, kd: 1.0421363368479797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04869897553861837, phi_a_st: -0.17778869693824054, dphi_b: -0.03488167880255604, dphi_k_st: 0.06836438498588536, dphi_k_sw: -0.0015708200352311432, dphi_a_st: -0.0013703583661956046, bias: -0.47444612102971667}
      inter_leg: {phi_t_st: -0.032090987116501296, phi_il: -0.022645086914263087, phi_k_st: 0.04067842770677754, phi_k_sw: -0.1351743354256745, phi_a_st: 0.060617549921874486, dphi_il: -0.12213883601327027, bias: 0.5222750360180022}
      stance_knee: {phi_k_st: 0.017834752301332666, dphi_k_st: 0.10986217952680968, bias: 0.06420114510281934}
      swing_knee: {phi_k_sw: 0.09883169233504203, dphi_k_sw: -0.043475996725405405, bias: -0.13105342253606442}
      stance_ankle: {phi_b: -0.04012774853070256, phi_k_st: 0.019519049285859506, phi_a_st: 0.061565366964548805, phi_a_sw: 0.09686142728537381, dphi_t_st: -0.03271209112889718, dphi_il: -0.02755119951557213, dphi_k_st: 0.008502139048009614, dphi_a_st: 0.020117123291422657, dphi_a_sw: -0.005085307314910116, bias: -0.5398360810245791}
      swing_ankle: {phi_a_sw: -0.05176716811741357, dphi_a_sw: -0.06991003016274863, bias: 0.08080947020463246}
      hip_adduction: {phi_a_st: 0.11565185524180487, dphi_a_st: -0.10799810817963176, phi_roll: 0.028218329874359405, phi_yaw: -0.10983235083808332, phi_add: 0.1412527284983316, dphi_roll: 0.13183401326340657, dphi_yaw: 0.0245138699257929, dphi_add: -0.08990264158972022, bias: 0.2001470965125482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671512750875875, inter_leg: 1.0581258502573552, stance_knee: 1.0644014052961988, swing_knee: 0.8318355226777816, stance_ankle: 1.0294336962407442, swing_ankle: 1.030856541150889, hip_adduction: 0.983873205853012}
    pd_gains:
      upper_body: {kp: 36.88600805841753, kd: 1.1185938758689709}
      inter_leg: {kp: 28.0470069051776, kd: 0.20731610391463964}
      stance_knee: {kp: 39.61137778275636, kd: 1.3029432871831443}
      swing_knee: {kp: 2.7486104907699627, kd: 0.1157788673232909}
      stance_ankle: {kp: 34.43107029381931, kd: 0.3982433469576738}
      swing_ankle: {kp: 6.735853577762087, kd: 0.42840386552234966}
      hip_adduction: {kp: 15.572239256551146, kd: 1.0404650785497407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06853079980983319, phi_a_st: -0.16462404020442906, dphi_b: -0.031744965279125445, dphi_k_st: 0.06067942078435061, dphi_k_sw: -0.010611105303819821, dphi_a_st: 0.010478428005960919, bias: -0.44918030819744054}
      inter_leg: {phi_t_st: -0.03877007863287641, phi_il: -0.021866263128677524, phi_k_st: 0.04625669039543481, phi_k_sw: -0.11263772074194564, phi_a_st: 0.052233484932717913, dphi_il: -0.12756617929512276, bias: 0.4851797800662844}
      stance_knee: {phi_k_st: 0.004683067937320361, dphi_k_st: 0.12116946778178599, bias: 0.057586128190330425}
      swing_knee: {phi_k_sw: 0.10007025238292455, dphi_k_sw: -0.03676533197230382, bias: -0.12530666283883646}
      stance_ankle: {phi_b: -0.04276351117803845, phi_k_st: 0.0174363762696971, phi_a_st: 0.05959180016819672, phi_a_sw: 0.11241175508515067, dphi_t_st: -0.007223369223563261, dphi_il: -0.025559495440013867, dphi_k_st: 0.03181014168963679, dphi_a_st: 0.01291590020392902, dphi_a_sw: -0.010430523962618978, bias: -0.5161998683004403}
      swing_ankle: {phi_a_sw: -0.06938180206256209, dphi_a_sw: -0.02627321877385931, bias: 0.06028578556160122}
      hip_adduction: {phi_a_st: 0.12633525461995554, dphi_a_st: -0.07379193313886284, phi_roll: 0.030179857647486347, phi_yaw: -0.09650762608820222, phi_add: 0.13081635658974763, dphi_roll: 0.12570961329637798, dphi_yaw: 0.048817149781092736, dphi_add: -0.0821140904318426, bias: 0.1858753710911196}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9059032765659272, inter_leg: 1.0602437843756396, stance_knee: 1.079935302702669, swing_knee: 0.8353306399182175, stance_ankle: 1.0086242418169735, swing_ankle: 1.0301993397811557, hip_adduction: 1.0070275251460163}
    pd_gains:
      upper_body: {kp: 36.8661868995746, kd: 1.0859851820732505}
      inter_leg: {kp: 28.03767369550473, kd: 0.20368690434903888}
      stance_knee: {kp: 39.61840699579089, kd: 1.316567075720863}
      swing_knee: {kp: 2.749166444822568, kd: 0.1190753078007651}
      stance_ankle: {kp: 34.437098306029064, kd: 0.3994121376740542}
      swing_ankle: {kp: 6.793251190592423, kd: 0.422533882328757}
      hip_adduction: {kp: 15.577026684877694, kd: 1.0325728516369177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06846889430169684, phi_a_st: -0.16724195560947802, dphi_b: -0.03237048832727765, dphi_k_st: 0.06634349177175604, dphi_k_sw: -0.01053922116853306, dphi_a_st: 0.023526306512367784, bias: -0.4514613363772179}
      inter_leg: {phi_t_st: -0.03524194158471203, phi_il: -0.016613060140423897, phi_k_st: 0.051931367536809395, phi_k_sw: -0.12733846218174058, phi_a_st: 0.009222014072200479, dphi_il: -0.13247616003647433, bias: 0.48499972380805834}
      stance_knee: {phi_k_st: 0.012215269698021154, dphi_k_st: 0.11815097114260635, bias: 0.05921598921945003}
      swing_knee: {phi_k_sw: 0.10891370572934136, dphi_k_sw: -0.007344163307462761, bias: -0.1310581486963705}
      stance_ankle: {phi_b: -0.0352536188791908, phi_k_st: 0.010692178886682986, phi_a_st: 0.05328138056313543, phi_a_sw: 0.11326927353769525, dphi_t_st: -0.008638641078790919, dphi_il: -0.04620163238574345, dphi_k_st: 0.051858407497765255, dphi_a_st: 0.012866354398487373, dphi_a_sw: -0.005224021692591217, bias: -0.5070683524521689}
      swing_ankle: {phi_a_sw: -0.06809136629448846, dphi_a_sw: -0.036935777325584125, bias: 0.0740108074041145}
      hip_adduction: {phi_a_st: 0.11588781461232579, dphi_a_st: -0.07622064901279942, phi_roll: 0.03292160761606848, phi_yaw: -0.11669802687244772, phi_add: 0.11365079116181752, dphi_roll: 0.11986776348027574, dphi_yaw: 0.020654728326634467, dphi_add: -0.03825570082220313, bias: 0.18239058909170994}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9114763285196933, inter_leg: 1.0564953060809974, stance_knee: 1.0588312718338388, swing_knee: 0.8322230516817692, stance_ankle: 1.0298918510710844, swing_ankle: 1.0355635953517237, hip_adduction: 1.0043778765621572}
    pd_gains:
      upper_body: {kp: 36.88497306733388, kd: 1.097234167766202}
      inter_leg: {kp: 28.037402391608776, kd: 0.20129649483469245}
      stance_knee: {kp: 39.60749417556399, kd: 1.3092581751049144}
      swing_knee: {kp: 2.743000585688037, kd: 0.11753804595021661}
      stance_ankle: {kp: 34.44550016008331, kd: 0.4007403530174248}
      swing_ankle: {kp: 6.783136405085903, kd: 0.4364841122537484}
      hip_adduction: {kp: 15.564214011498466, kd: 1.0380189216770643}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07428698204284004, phi_a_st: -0.17066256690113338, dphi_b: -0.02858077250819547, dphi_k_st: 0.056393261059102244, dphi_k_sw: -0.013228600362571253, dphi_a_st: 0.012977168979549522, bias: -0.44635925368160345}
      inter_leg: {phi_t_st: -0.05238124945115792, phi_il: -0.016129910879534217, phi_k_st: 0.03639768643209301, phi_k_sw: -0.12895658889472175, phi_a_st: 0.032567759851013435, dphi_il: -0.1333324383136904, bias: 0.4830691691706089}
      stance_knee: {phi_k_st: 0.010152507194229266, dphi_k_st: 0.1190772773812636, bias: 0.05518936609950952}
      swing_knee: {phi_k_sw: 0.09822782114209383, dphi_k_sw: -0.03664615143511065, bias: -0.1303793787926752}
      stance_ankle: {phi_b: -0.043107887260296435, phi_k_st: 0.01060797026383721, phi_a_st: 0.05413340859363622, phi_a_sw: 0.12110692736192094, dphi_t_st: -0.00961427457717648, dphi_il: -0.04229954461057273, dphi_k_st: 0.04104403743307839, dphi_a_st: 0.0027068404250016834, dphi_a_sw: 0.0034622877869676517, bias: -0.5144664541275941}
      swing_ankle: {phi_a_sw: -0.06668518154855788, dphi_a_sw: -0.03348834049264508, bias: 0.052004878865711764}
      hip_adduction: {phi_a_st: 0.1286251785245928, dphi_a_st: -0.06737239643790274, phi_roll: 0.03238252123350402, phi_yaw: -0.10116122678915886, phi_add: 0.10388270406239802, dphi_roll: 0.13811039879997752, dphi_yaw: 0.04042751117103398, dphi_add: -0.07935382552055152, bias: 0.17834570702235927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9672243396040336, inter_leg: 1.0141992947339271, stance_knee: 0.9692102147181659, swing_knee: 0.827372356184366, stance_ankle: 1.015661201713449, swing_ankle: 1.0364279613562264, hip_adduction: 1.0105132785110422}
    pd_gains:
      upper_body: {kp: 36.89209916051309, kd: 1.1009477676890367}
      inter_leg: {kp: 28.063969194424907, kd: 0.2084165892309184}
      stance_knee: {kp: 39.58461754884173, kd: 1.3292998060502583}
      swing_knee: {kp: 2.7472647498464893, kd: 0.10053125700553091}
      stance_ankle: {kp: 34.42739858491378, kd: 0.4064972287900729}
      swing_ankle: {kp: 6.764044650807437, kd: 0.4275752921386851}
      hip_adduction: {kp: 15.564655381466007, kd: 1.0313063289202797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061246167953421915, phi_a_st: -0.20935095753282568, dphi_b: -0.020237017851744775, dphi_k_st: 0.06605374638977433, dphi_k_sw: -0.020161975761298592, dphi_a_st: -0.013457585586502766, bias: -0.45398896104983905}
      inter_leg: {phi_t_st: -0.0332449972539923, phi_il: -0.01989373987371046, phi_k_st: 0.049435470765321045, phi_k_sw: -0.11806478278489346, phi_a_st: 0.02429396198340226, dphi_il: -0.13130854223132443, bias: 0.5043462679134022}
      stance_knee: {phi_k_st: 0.033665729405101485, dphi_k_st: 0.08672046494571564, bias: 0.04954658318767359}
      swing_knee: {phi_k_sw: 0.09916979241164374, dphi_k_sw: -0.04204437904900958, bias: -0.10491748734343517}
      stance_ankle: {phi_b: -0.02857384368606162, phi_k_st: 0.0286240748330941, phi_a_st: 0.042202436595162894, phi_a_sw: 0.09211682796284068, dphi_t_st: -0.02298670146073492, dphi_il: -0.021412076232037912, dphi_k_st: 0.016742998602015516, dphi_a_st: 0.00764099006167192, dphi_a_sw: -0.0001982055408513982, bias: -0.5530312108990437}
      swing_ankle: {phi_a_sw: -0.039205002637199705, dphi_a_sw: -0.03983555129544834, bias: 0.07118958798353162}
      hip_adduction: {phi_a_st: 0.10606568843407295, dphi_a_st: -0.05133893322924325, phi_roll: 0.02391311613797423, phi_yaw: -0.09377284421568331, phi_add: 0.10928376361852728, dphi_roll: 0.1571891484833036, dphi_yaw: 0.05207289148435125, dphi_add: -0.050625156526933265, bias: 0.1930908242619258}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294548372187735, inter_leg: 1.0557507625762128, stance_knee: 1.0644014052961988, swing_knee: 0.9388491244376519, stance_ankle: 1.055679408932736, swing_ankle: 1.0197826664713003, hip_adduction: 1.001069101889811}
    pd_gains:
      upper_body: {kp: 36.913461340946895, kd: 1.1387542768224552}
      inter_leg: {kp: 28.056797290630023, kd: 0.18251743716409435}
      stance_knee: {kp: 39.57433866744702, kd: 1.3065213637899573}
      swing_knee: {kp: 2.7571393611322272, kd: 0.13804985300865005}
      stance_ankle: {kp: 34.42502235341727, kd: 0.4018017266605234}
      swing_ankle: {kp: 6.7680048870854925, kd: 0.41264241000753266}
      hip_adduction: {kp: 15.571738491474163, kd: 1.0313282145382503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0560659629657763, phi_a_st: -0.1939043388980505, dphi_b: -0.029534970621494974, dphi_k_st: 0.06374624080057897, dphi_k_sw: 0.0003550742248232613, dphi_a_st: -0.01199712300452368, bias: -0.46649137465874}
      inter_leg: {phi_t_st: -0.04437193374442636, phi_il: -0.027388986812829193, phi_k_st: 0.042608511179025636, phi_k_sw: -0.10801368113904389, phi_a_st: 0.04386246050562493, dphi_il: -0.13625051832357152, bias: 0.5069602869853603}
      stance_knee: {phi_k_st: 0.018396971055260104, dphi_k_st: 0.10027593810672017, bias: 0.04702940251303258}
      swing_knee: {phi_k_sw: 0.10041726037324822, dphi_k_sw: -0.017693592383782226, bias: -0.12337720479188276}
      stance_ankle: {phi_b: -0.03395523815911006, phi_k_st: 0.02106808922567654, phi_a_st: 0.06549889166271408, phi_a_sw: 0.07743852557570446, dphi_t_st: -0.021162960683024666, dphi_il: -0.02116867726159062, dphi_k_st: 0.0021420256597442016, dphi_a_st: 0.005201780626361756, dphi_a_sw: -0.008544890078372525, bias: -0.5516635221747258}
      swing_ankle: {phi_a_sw: -0.04697040030030896, dphi_a_sw: -0.04094900195049396, bias: 0.07020219049193813}
      hip_adduction: {phi_a_st: 0.10409860710225546, dphi_a_st: -0.06411674433898926, phi_roll: 0.027005710294348194, phi_yaw: -0.1074655563225559, phi_add: 0.13572599562617088, dphi_roll: 0.13735881096171873, dphi_yaw: 0.08410790136056819, dphi_add: -0.08007250544769513, bias: 0.17935210130375606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9657708476032728, inter_leg: 1.0097908901112171, stance_knee: 0.9795271825716961, swing_knee: 0.8245554350826442, stance_ankle: 1.0230769143253804, swing_ankle: 1.026929774716742, hip_adduction: 1.0117579337027782}
    pd_gains:
      upper_body: {kp: 36.89919552413219, kd: 1.1140522949676679}
      inter_leg: {kp: 28.045726413604616, kd: 0.1987688638680439}
      stance_knee: {kp: 39.61376965610452, kd: 1.2966373105125915}
      swing_knee: {kp: 2.7452261571420262, kd: 0.11084302259573789}
      stance_ankle: {kp: 34.42120129585533, kd: 0.39718141832038717}
      swing_ankle: {kp: 6.7867542986020615, kd: 0.4131421529723347}
      hip_adduction: {kp: 15.574268452426415, kd: 1.0314443294038989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06711505395897173, phi_a_st: -0.1678812448951919, dphi_b: -0.02352197213404619, dphi_k_st: 0.07374747760290772, dphi_k_sw: -0.020436019339729633, dphi_a_st: -0.003964128157534594, bias: -0.4450395083687574}
      inter_leg: {phi_t_st: -0.03156758587356601, phi_il: -0.02117205642574218, phi_k_st: 0.04987737774758426, phi_k_sw: -0.13733175332544847, phi_a_st: 0.054046426469776594, dphi_il: -0.1326186561126194, bias: 0.510130155601636}
      stance_knee: {phi_k_st: 0.01702488145981496, dphi_k_st: 0.13313386634491203, bias: 0.04872334012544025}
      swing_knee: {phi_k_sw: 0.10068287475251293, dphi_k_sw: -0.012106205566991025, bias: -0.1154825130039009}
      stance_ankle: {phi_b: -0.04599174341746155, phi_k_st: 0.02423277776719483, phi_a_st: 0.05199625084042198, phi_a_sw: 0.0959523004937966, dphi_t_st: -0.037542793895709, dphi_il: -0.034490361658188556, dphi_k_st: 0.02029677814072242, dphi_a_st: 0.015812442451726187, dphi_a_sw: -0.006238359025371098, bias: -0.5567982503003079}
      swing_ankle: {phi_a_sw: -0.055591753672917514, dphi_a_sw: -0.06110173195186603, bias: 0.06430898851906731}
      hip_adduction: {phi_a_st: 0.099282886322597, dphi_a_st: -0.06124035483108954, phi_roll: 0.016710138467910078, phi_yaw: -0.07993596402115766, phi_add: 0.10258302889734537, dphi_roll: 0.143105693172823, dphi_yaw: 0.04253956290292034, dphi_add: -0.041108217466984405, bias: 0.19020820918460696}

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
    learning_rates: {upper_body: 0.976145555411092, inter_leg: 1.0343392862897862, stance_knee: 0.9401502535949291, swing_knee: 0.8496032472674432, stance_ankle: 1.0400652635166607, swing_ankle: 1.0286293910509114, hip_adduction: 0.9934437369394151}
    pd_gains:
      upper_body: {kp: 36.860778566735135, kd: 1.09853983565748}
      inter_leg: {kp: 28.04769549063507, kd: 0.1983385467653552}
      stance_knee: {kp: 39.651841497986524, kd: 1.325703903236324}
      swing_knee: {kp: 2.7871312110457667, kd: 0.1183351889863034}
      stance_ankle: {kp: 34.47701923997733, kd: 0.3814901643636568}
      swing_ankle: {kp: 6.781247632453701, kd: 0.4343416019421759}
      hip_adduction: {kp: 15.533302052401337, kd: 1.022052950709031}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06872715137433597, phi_a_st: -0.18867440252422107, dphi_b: -0.027533762523943454, dphi_k_st: 0.08324174535402197, dphi_k_sw: -0.014100747632494283, dphi_a_st: -0.0316424975332675, bias: -0.45182548625795477}
      inter_leg: {phi_t_st: -0.03645826161467159, phi_il: -0.023838033974710023, phi_k_st: 0.07779131649757391, phi_k_sw: -0.1460499242441266, phi_a_st: 0.056494917514865774, dphi_il: -0.14938216983773725, bias: 0.5109078521048491}
      stance_knee: {phi_k_st: 0.0029461813468148654, dphi_k_st: 0.05985101999591152, bias: 0.06608671524392261}
      swing_knee: {phi_k_sw: 0.06564179087701932, dphi_k_sw: -0.023255074087903504, bias: -0.14511735572919035}
      stance_ankle: {phi_b: -0.020619118527509046, phi_k_st: 0.011485239002255081, phi_a_st: 0.03435915563448972, phi_a_sw: 0.11338290444167586, dphi_t_st: -0.07864830845401849, dphi_il: -0.014165604660786025, dphi_k_st: 0.009997925426301343, dphi_a_st: 0.027430891378564717, dphi_a_sw: -0.00041735819616276707, bias: -0.5308146172485041}
      swing_ankle: {phi_a_sw: -0.07300992578098035, dphi_a_sw: -0.03222954814362257, bias: 0.028101087569669708}
      hip_adduction: {phi_a_st: 0.185356960465141, dphi_a_st: -0.06363206825064266, phi_roll: -0.017030032034718198, phi_yaw: -0.11653940098055865, phi_add: 0.09544882800276959, dphi_roll: 0.12196252433019819, dphi_yaw: 0.050145889762689466, dphi_add: -0.08670745512520231, bias: 0.2087256482632884}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.995682182923815, inter_leg: 1.023730746821286, stance_knee: 1.0018066633548801, swing_knee: 0.8632717430934779, stance_ankle: 1.042583610117244, swing_ankle: 0.9752133199901336, hip_adduction: 1.0011497643511353}
    pd_gains:
      upper_body: {kp: 36.87406132182069, kd: 1.099121747789342}
      inter_leg: {kp: 28.03735739586116, kd: 0.1746172780768043}
      stance_knee: {kp: 39.62759035501975, kd: 1.3211673260787302}
      swing_knee: {kp: 2.781694687551528, kd: 0.10931340233272419}
      stance_ankle: {kp: 34.443403272457644, kd: 0.3841001550778603}
      swing_ankle: {kp: 6.78170055180578, kd: 0.43824318653514643}
      hip_adduction: {kp: 15.539971777918412, kd: 1.0372168702347826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05080137143488142, phi_a_st: -0.18648548945930535, dphi_b: -0.0489033721059496, dphi_k_st: 0.04063360589162883, dphi_k_sw: -0.011044308938131926, dphi_a_st: -0.016276988283640617, bias: -0.4553950124280943}
      inter_leg: {phi_t_st: -0.047707022388054895, phi_il: 0.020389240634798675, phi_k_st: 0.061586777198187954, phi_k_sw: -0.1434284549677167, phi_a_st: 0.054104639094753784, dphi_il: -0.1503152759318332, bias: 0.4853238001372904}
      stance_knee: {phi_k_st: -0.00779178717481701, dphi_k_st: 0.0701982118957847, bias: 0.07616908094190301}
      swing_knee: {phi_k_sw: 0.09044597805431284, dphi_k_sw: 0.009234964149784582, bias: -0.1319167954344585}
      stance_ankle: {phi_b: -0.03660106629802757, phi_k_st: 0.018568696038024076, phi_a_st: 0.03149568361235862, phi_a_sw: 0.11395184471929119, dphi_t_st: -0.04074557748731369, dphi_il: -0.04049109254670507, dphi_k_st: 0.02768575075973472, dphi_a_st: 0.007106945659628328, dphi_a_sw: -0.0061623559362738636, bias: -0.5268945328072839}
      swing_ankle: {phi_a_sw: -0.05310862888043471, dphi_a_sw: -0.036515348584103054, bias: 0.0649141722145792}
      hip_adduction: {phi_a_st: 0.1635531420596839, dphi_a_st: -0.03941362794599988, phi_roll: -0.0009790752024308865, phi_yaw: -0.15348103349052725, phi_add: 0.1182291593041596, dphi_roll: 0.13549472612524427, dphi_yaw: 0.057332603402785016, dphi_add: -0.09664756162056189, bias: 0.21463319322579197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0110469203728316, inter_leg: 1.0305494031330087, stance_knee: 0.9682091817187176, swing_knee: 0.8329934613881245, stance_ankle: 1.0224579506000793, swing_ankle: 1.0004039214998142, hip_adduction: 1.0291765917889093}
    pd_gains:
      upper_body: {kp: 36.865236863850065, kd: 1.1147139029180937}
      inter_leg: {kp: 28.024081666705083, kd: 0.20224687683248624}
      stance_knee: {kp: 39.6397991367361, kd: 1.334021893670213}
      swing_knee: {kp: 2.7723082935596493, kd: 0.09892185000071009}
      stance_ankle: {kp: 34.46827483462536, kd: 0.38920885314524006}
      swing_ankle: {kp: 6.806818664712538, kd: 0.445455871503916}
      hip_adduction: {kp: 15.522266359718074, kd: 1.062142458557314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04217184202905803, phi_a_st: -0.19288260585317887, dphi_b: -0.020286080008877497, dphi_k_st: 0.0699499228556659, dphi_k_sw: -0.018203862341826332, dphi_a_st: -0.0061731196739291784, bias: -0.4540292774616542}
      inter_leg: {phi_t_st: -0.02133181702893725, phi_il: 0.0031083704358917923, phi_k_st: 0.057370795212732126, phi_k_sw: -0.1411507967431337, phi_a_st: 0.054180041239202094, dphi_il: -0.12252618901920187, bias: 0.5046839478697327}
      stance_knee: {phi_k_st: 0.012372569704844195, dphi_k_st: 0.09477519921192765, bias: 0.06811452990564794}
      swing_knee: {phi_k_sw: 0.08415137708435266, dphi_k_sw: -0.026502025932531256, bias: -0.13167549288540986}
      stance_ankle: {phi_b: -0.016558270850696347, phi_k_st: 0.014681009408899947, phi_a_st: 0.02982177275118176, phi_a_sw: 0.12427147396501403, dphi_t_st: -0.048025823119269076, dphi_il: -0.0157632204216315, dphi_k_st: -0.014674442853155327, dphi_a_st: 0.014622851464149583, dphi_a_sw: 0.002152517520664786, bias: -0.54020829487277}
      swing_ankle: {phi_a_sw: -0.05520954715409822, dphi_a_sw: -0.03840186863808258, bias: 0.0557771443884673}
      hip_adduction: {phi_a_st: 0.1499268050488991, dphi_a_st: -0.06632017874191168, phi_roll: -0.014351855012463114, phi_yaw: -0.13328521010479852, phi_add: 0.0954174246772111, dphi_roll: 0.10584832544474819, dphi_yaw: 0.053708969381543625, dphi_add: -0.08682574354018395, bias: 0.20962342097252845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248694816801876, inter_leg: 0.9899574168415197, stance_knee: 1.0097118148964768, swing_knee: 0.8595576618483582, stance_ankle: 1.0294924430813372, swing_ankle: 1.00389812811855, hip_adduction: 1.000934694640403}
    pd_gains:
      upper_body: {kp: 36.84789601071088, kd: 1.1150276178799408}
      inter_leg: {kp: 28.015551063476085, kd: 0.22259280303558293}
      stance_knee: {kp: 39.62078510907858, kd: 1.3182093591926252}
      swing_knee: {kp: 2.7841165756699366, kd: 0.10398215815717143}
      stance_ankle: {kp: 34.47134767624971, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.784801168210947, kd: 0.4353470636693292}
      hip_adduction: {kp: 15.511795115844459, kd: 1.0415845117673608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04655378577354095, phi_a_st: -0.17363229438044825, dphi_b: -0.04163618225704866, dphi_k_st: 0.05746456080121327, dphi_k_sw: -0.009817316487247273, dphi_a_st: 0.004538266280322423, bias: -0.460486391435528}
      inter_leg: {phi_t_st: -0.06719797622707238, phi_il: -0.023318120411967697, phi_k_st: 0.04996900058879367, phi_k_sw: -0.13305467676362148, phi_a_st: 0.0823916847794551, dphi_il: -0.14864297889140177, bias: 0.4996263179138924}
      stance_knee: {phi_k_st: -0.0032253724627968917, dphi_k_st: 0.042849169771457675, bias: 0.09165769018006387}
      swing_knee: {phi_k_sw: 0.08892991424916288, dphi_k_sw: 0.029442532274692897, bias: -0.12644127631993124}
      stance_ankle: {phi_b: -0.03191572676384261, phi_k_st: 0.012286141003113302, phi_a_st: 0.014930867094047045, phi_a_sw: 0.11288351981202789, dphi_t_st: -0.06419693837141571, dphi_il: -0.0496410775949232, dphi_k_st: -0.019821390500209694, dphi_a_st: 0.044089476084924, dphi_a_sw: 0.002564112265298804, bias: -0.5594490306845727}
      swing_ankle: {phi_a_sw: -0.03623770521097565, dphi_a_sw: -0.06210401338958586, bias: 0.052172020173428424}
      hip_adduction: {phi_a_st: 0.1566626559602455, dphi_a_st: -0.04655879704441753, phi_roll: 0.02699958178865925, phi_yaw: -0.12381623825666571, phi_add: 0.10639374643302241, dphi_roll: 0.11601854234838291, dphi_yaw: 0.0744208888730881, dphi_add: -0.08794556845800665, bias: 0.1750711077070114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9678131946662775, inter_leg: 1.0291345468549298, stance_knee: 0.9858153332914547, swing_knee: 0.8366252173959658, stance_ankle: 1.0391310615099187, swing_ankle: 1.0309361040999467, hip_adduction: 1.0012688689161404}
    pd_gains:
      upper_body: {kp: 36.854927463970945, kd: 1.1093163037852976}
      inter_leg: {kp: 28.02598199038118, kd: 0.20710418657246024}
      stance_knee: {kp: 39.666361128559394, kd: 1.3121284930397685}
      swing_knee: {kp: 2.7599092524999196, kd: 0.1170741128805951}
      stance_ankle: {kp: 34.44464413006734, kd: 0.37631062389927517}
      swing_ankle: {kp: 6.792978231694838, kd: 0.4389789551901445}
      hip_adduction: {kp: 15.525533111292065, kd: 1.0694106751362713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044385769521244726, phi_a_st: -0.18123542485435204, dphi_b: -0.05054851213482779, dphi_k_st: 0.024118750032634695, dphi_k_sw: -0.005660164764267953, dphi_a_st: -0.017313157253723926, bias: -0.4878543302130515}
      inter_leg: {phi_t_st: -0.053538358840119045, phi_il: 0.022880903578556128, phi_k_st: 0.05058608385097545, phi_k_sw: -0.15781608675989925, phi_a_st: 0.05831865266461168, dphi_il: -0.16821092530151477, bias: 0.49306910085859085}
      stance_knee: {phi_k_st: -0.015662338452120426, dphi_k_st: 0.07414279716380709, bias: 0.08547579127406663}
      swing_knee: {phi_k_sw: 0.08235138258172435, dphi_k_sw: -0.02592738211967181, bias: -0.1378414252903122}
      stance_ankle: {phi_b: -0.029369878491443423, phi_k_st: 0.014121598310731558, phi_a_st: 0.020136513741844747, phi_a_sw: 0.11559540046265872, dphi_t_st: -0.05867703217845719, dphi_il: -0.04000567675534664, dphi_k_st: 0.05858170085266672, dphi_a_st: 0.015865086820275816, dphi_a_sw: -0.0016554447933321416, bias: -0.5517558515483142}
      swing_ankle: {phi_a_sw: -0.04302280946210676, dphi_a_sw: -0.029097734195576104, bias: 0.05354763243029694}
      hip_adduction: {phi_a_st: 0.15802907427297308, dphi_a_st: -0.09564876109956429, phi_roll: 0.01240283757954652, phi_yaw: -0.13875306888750302, phi_add: 0.10992161701980281, dphi_roll: 0.12433417574547444, dphi_yaw: 0.09071467362848498, dphi_add: -0.06730713958233156, bias: 0.20624937204812355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9117505696126625, inter_leg: 1.004491487244977, stance_knee: 1.0168974906981052, swing_knee: 0.8509003016666548, stance_ankle: 1.0252204302353383, swing_ankle: 1.0308612486465794, hip_adduction: 0.9906854972440545}
    pd_gains:
      upper_body: {kp: 36.86634039201481, kd: 1.128599879944035}
      inter_leg: {kp: 28.025980185753628, kd: 0.19288003492106495}
      stance_knee: {kp: 39.65065375723006, kd: 1.310710056323205}
      swing_knee: {kp: 2.754658891295325, kd: 0.10543483471684814}
      stance_ankle: {kp: 34.47357265929405, kd: 0.3722284816306082}
      swing_ankle: {kp: 6.771816189338101, kd: 0.4521217228650761}
      hip_adduction: {kp: 15.537166965374428, kd: 1.077898456764829}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06806271926669573, phi_a_st: -0.18068254416005886, dphi_b: -0.04348368636030193, dphi_k_st: 0.0764549175560245, dphi_k_sw: -0.008342196823916005, dphi_a_st: -0.017043645235108158, bias: -0.45907838491445674}
      inter_leg: {phi_t_st: -0.05077808536178404, phi_il: -0.02047205155318783, phi_k_st: 0.052579254101215334, phi_k_sw: -0.13488418001362448, phi_a_st: 0.07988622322578098, dphi_il: -0.16022956487275458, bias: 0.48340126033287073}
      stance_knee: {phi_k_st: 0.039538210108078224, dphi_k_st: 0.051768773762136226, bias: 0.07650019763083457}
      swing_knee: {phi_k_sw: 0.09415405627919368, dphi_k_sw: 0.01830827603967961, bias: -0.14149427526028216}
      stance_ankle: {phi_b: -0.0577943990320529, phi_k_st: -0.00024611603672040623, phi_a_st: 0.04147987336520847, phi_a_sw: 0.12857687658124753, dphi_t_st: -0.024675268557297566, dphi_il: -0.033019814263988256, dphi_k_st: -0.008413099215057323, dphi_a_st: 0.02721220459296235, dphi_a_sw: 0.00630148934768603, bias: -0.5371430579369968}
      swing_ankle: {phi_a_sw: -0.04699097240565576, dphi_a_sw: -0.03981893057126095, bias: 0.03785330891124943}
      hip_adduction: {phi_a_st: 0.13029978930438854, dphi_a_st: -0.029984305903387926, phi_roll: -0.01233907175737979, phi_yaw: -0.13456127650055963, phi_add: 0.11686607807100963, dphi_roll: 0.12471525082162006, dphi_yaw: 0.09053492140353397, dphi_add: -0.1142468190117668, bias: 0.20921859167115453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9937588712929389, inter_leg: 1.0037154121486742, stance_knee: 0.9504299347882749, swing_knee: 0.857733281300975, stance_ankle: 1.052850736634299, swing_ankle: 0.9970611445010636, hip_adduction: 1.0274567756874706}
    pd_gains:
      upper_body: {kp: 36.8685703854246, kd: 1.1031771408739282}
      inter_leg: {kp: 28.039878152597627, kd: 0.17330091333590963}
      stance_knee: {kp: 39.612324946997454, kd: 1.3020065666495864}
      swing_knee: {kp: 2.7920535963526065, kd: 0.10297196092048416}
      stance_ankle: {kp: 34.46891310145402, kd: 0.38772299695675305}
      swing_ankle: {kp: 6.7863997087303005, kd: 0.4431635311288115}
      hip_adduction: {kp: 15.513875220843529, kd: 1.036115251119573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03883958060968566, phi_a_st: -0.18037972909483305, dphi_b: -0.051506500146131555, dphi_k_st: 0.05561169259331688, dphi_k_sw: -0.01970839725113291, dphi_a_st: -0.00129568796619812, bias: -0.45644095092775844}
      inter_leg: {phi_t_st: -0.0486723597620531, phi_il: -0.017496498927215574, phi_k_st: 0.061202391157959196, phi_k_sw: -0.13044409435680876, phi_a_st: 0.0765788520756934, dphi_il: -0.1488974544269249, bias: 0.49178782851408703}
      stance_knee: {phi_k_st: -0.00048817614709616413, dphi_k_st: 0.038205321444144125, bias: 0.07344875100010691}
      swing_knee: {phi_k_sw: 0.09373946011814849, dphi_k_sw: 0.01643637917756579, bias: -0.1410006606917259}
      stance_ankle: {phi_b: -0.03506555748970044, phi_k_st: 0.009564511941630126, phi_a_st: 0.028162516701645386, phi_a_sw: 0.12971893105104887, dphi_t_st: -0.07090438240224466, dphi_il: -0.010993881413674038, dphi_k_st: -0.015238905783144734, dphi_a_st: 0.0004661072418891423, dphi_a_sw: 0.012159315777713583, bias: -0.5581280253194393}
      swing_ankle: {phi_a_sw: -0.04181390360572327, dphi_a_sw: -0.07127441250885436, bias: 0.05485847504524723}
      hip_adduction: {phi_a_st: 0.15925568206904261, dphi_a_st: -0.054356523328099815, phi_roll: 0.012412028183229836, phi_yaw: -0.11281890943378656, phi_add: 0.10061823842023558, dphi_roll: 0.1357541693957632, dphi_yaw: 0.06235331020497337, dphi_add: -0.09154379890171005, bias: 0.20123020199079442}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9137536905301132, inter_leg: 1.0907536115964394, stance_knee: 1.006262281151599, swing_knee: 0.860546968527448, stance_ankle: 1.0232960742429635, swing_ankle: 1.0356271999429882, hip_adduction: 0.9979210527171359}
    pd_gains:
      upper_body: {kp: 36.8605779850833, kd: 1.1049634399244546}
      inter_leg: {kp: 28.02603047368762, kd: 0.19582260407788707}
      stance_knee: {kp: 39.64916262987018, kd: 1.3195578580723875}
      swing_knee: {kp: 2.726986000999628, kd: 0.11101930146132752}
      stance_ankle: {kp: 34.46051707263051, kd: 0.45507048182476606}
      swing_ankle: {kp: 6.768119449873856, kd: 0.4508960180780034}
      hip_adduction: {kp: 15.536828469318031, kd: 1.0697576041369365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05129892037540587, phi_a_st: -0.17328871408231156, dphi_b: -0.0335854987065356, dphi_k_st: 0.09291196746777515, dphi_k_sw: -0.010886756098055922, dphi_a_st: 0.0008685643243090176, bias: -0.46969970524136556}
      inter_leg: {phi_t_st: -0.04050263967125207, phi_il: -0.0006505570732476453, phi_k_st: 0.04522788266403624, phi_k_sw: -0.14254830227486118, phi_a_st: 0.054109368094649, dphi_il: -0.14758843744191213, bias: 0.4863967604377521}
      stance_knee: {phi_k_st: 0.04215712116198499, dphi_k_st: 0.0444781334438171, bias: 0.06901997694829247}
      swing_knee: {phi_k_sw: 0.0861006363762513, dphi_k_sw: 0.017090358675293325, bias: -0.1417531611239589}
      stance_ankle: {phi_b: -0.029235949044219528, phi_k_st: 0.004392473820819051, phi_a_st: 0.029871086238373968, phi_a_sw: 0.1206882103462864, dphi_t_st: -0.05117377475800208, dphi_il: -0.03970319764796171, dphi_k_st: 0.033677974292254234, dphi_a_st: 0.008365338106468332, dphi_a_sw: -0.010023021958482235, bias: -0.5351248406315923}
      swing_ankle: {phi_a_sw: -0.050034620923550245, dphi_a_sw: -0.07046169171425379, bias: 0.04595754807171164}
      hip_adduction: {phi_a_st: 0.14780320514694048, dphi_a_st: -0.06916245188583785, phi_roll: -0.0030076312076742035, phi_yaw: -0.13839839210840946, phi_add: 0.10771641434395199, dphi_roll: 0.10719280722313486, dphi_yaw: 0.07217723682138444, dphi_add: -0.11072281872955436, bias: 0.20208508950521534}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9695500262186264, inter_leg: 1.0317758436189377, stance_knee: 1.0263753523062662, swing_knee: 0.8447685691760977, stance_ankle: 1.046426852549561, swing_ankle: 1.0051197942979975, hip_adduction: 1.0081971612196898}
    pd_gains:
      upper_body: {kp: 36.88491333126551, kd: 1.1143950199549315}
      inter_leg: {kp: 28.045194742661856, kd: 0.21146946199706804}
      stance_knee: {kp: 39.665283072232675, kd: 1.312955827488314}
      swing_knee: {kp: 2.774772123151238, kd: 0.11389497908047862}
      stance_ankle: {kp: 34.466316461893165, kd: 0.3698377110829026}
      swing_ankle: {kp: 6.76796322164091, kd: 0.47240000145056443}
      hip_adduction: {kp: 15.532202113374629, kd: 1.0670132178562615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04483213787927186, phi_a_st: -0.17772781612503072, dphi_b: -0.04472939578329531, dphi_k_st: 0.09811529913063573, dphi_k_sw: -0.018359869244623222, dphi_a_st: -0.007657347400437083, bias: -0.4904689032572485}
      inter_leg: {phi_t_st: -0.07094403603611923, phi_il: -0.012372139261491851, phi_k_st: 0.045673594445045075, phi_k_sw: -0.1539498966916414, phi_a_st: 0.05428755826890986, dphi_il: -0.17767429299989052, bias: 0.48848110637569586}
      stance_knee: {phi_k_st: -0.008978166931751857, dphi_k_st: 0.07953494593265026, bias: 0.05733128072718702}
      swing_knee: {phi_k_sw: 0.07746775832871557, dphi_k_sw: -0.0324136743665855, bias: -0.13025254531078043}
      stance_ankle: {phi_b: -0.04978102833973638, phi_k_st: 0.006591208317480118, phi_a_st: 0.023606133734623974, phi_a_sw: 0.13015323822861063, dphi_t_st: -0.05159668375792697, dphi_il: -0.027382436516069402, dphi_k_st: -0.00042667234301700603, dphi_a_st: -0.011794483084402629, dphi_a_sw: 0.008235161975452977, bias: -0.5439866815856198}
      swing_ankle: {phi_a_sw: -0.0532724980182087, dphi_a_sw: -0.007164521025734448, bias: 0.04627522782636172}
      hip_adduction: {phi_a_st: 0.14829393591425427, dphi_a_st: -0.08599295230510783, phi_roll: -0.002909655677173797, phi_yaw: -0.11907533550282658, phi_add: 0.10243070535730905, dphi_roll: 0.12358241234324471, dphi_yaw: 0.061267181114021366, dphi_add: -0.0704837428398862, bias: 0.20758938680273123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203203865014331, inter_leg: 1.0070636817945382, stance_knee: 1.0095889764028014, swing_knee: 0.8591134236493044, stance_ankle: 1.0362974863475565, swing_ankle: 1.0286189768862901, hip_adduction: 1.00545233461115}
    pd_gains:
      upper_body: {kp: 36.86634039201481, kd: 1.128599879944035}
      inter_leg: {kp: 28.044501291659895, kd: 0.20910402553840748}
      stance_knee: {kp: 39.64479379820863, kd: 1.3229983359836772}
      swing_knee: {kp: 2.7685890097473136, kd: 0.10543483471684814}
      stance_ankle: {kp: 34.43597811645508, kd: 0.3722284816306082}
      swing_ankle: {kp: 6.787431040136478, kd: 0.4393550533360375}
      hip_adduction: {kp: 15.516264041381534, kd: 1.0666390255145681}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0629604607430629, phi_a_st: -0.18790410612599465, dphi_b: -0.04318780254391222, dphi_k_st: 0.040632509054247985, dphi_k_sw: -0.019635309499562062, dphi_a_st: -0.017043645235108158, bias: -0.46672223845645416}
      inter_leg: {phi_t_st: -0.034609788722187576, phi_il: -0.006560832371957397, phi_k_st: 0.06416325165044971, phi_k_sw: -0.14229509149168387, phi_a_st: 0.07988622322578098, dphi_il: -0.16623751919320365, bias: 0.4922734748790308}
      stance_knee: {phi_k_st: 0.014411438510862424, dphi_k_st: 0.08086226355013644, bias: 0.07650019763083457}
      swing_knee: {phi_k_sw: 0.09415405627919368, dphi_k_sw: 0.022826844736850708, bias: -0.13943831447531693}
      stance_ankle: {phi_b: -0.0577943990320529, phi_k_st: -0.00024611603672040623, phi_a_st: 0.027262855913339278, phi_a_sw: 0.095090347314893, dphi_t_st: -0.04132243572669773, dphi_il: -0.04039319229927527, dphi_k_st: -0.014759796704940147, dphi_a_st: 0.0021024676965504183, dphi_a_sw: 7.329501924972087e-05, bias: -0.5409852740645104}
      swing_ankle: {phi_a_sw: -0.04699097240565576, dphi_a_sw: -0.011783007631759766, bias: 0.06790651363860194}
      hip_adduction: {phi_a_st: 0.14788623265796252, dphi_a_st: -0.029984305903387926, phi_roll: -0.01233907175737979, phi_yaw: -0.11705797183560272, phi_add: 0.10003938183396191, dphi_roll: 0.12420328779628315, dphi_yaw: 0.07692774275853684, dphi_add: -0.05769849780701953, bias: 0.20921859167115453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9841998886237983, inter_leg: 1.007448172767799, stance_knee: 1.0111317473086945, swing_knee: 0.8469014132087124, stance_ankle: 1.0531135598229047, swing_ankle: 0.9880360236498356, hip_adduction: 1.0035933135922097}
    pd_gains:
      upper_body: {kp: 36.88350667951695, kd: 1.1124734781851195}
      inter_leg: {kp: 28.02736035332951, kd: 0.21722116395372504}
      stance_knee: {kp: 39.635621005411245, kd: 1.3215669532316703}
      swing_knee: {kp: 2.7716741537115555, kd: 0.1059286110849012}
      stance_ankle: {kp: 34.450147880227405, kd: 0.3983879743952094}
      swing_ankle: {kp: 6.7780394586793244, kd: 0.403421423927723}
      hip_adduction: {kp: 15.520694076474234, kd: 1.0818846954345145}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048682513092163156, phi_a_st: -0.16914028531380515, dphi_b: -0.033871639324914854, dphi_k_st: 0.0567876077161877, dphi_k_sw: -0.001841147715888245, dphi_a_st: 0.010887765468276566, bias: -0.4632706022709302}
      inter_leg: {phi_t_st: -0.028947549988571138, phi_il: -0.014657209267755824, phi_k_st: 0.03855347900917955, phi_k_sw: -0.13232552608075712, phi_a_st: 0.07214295280291678, dphi_il: -0.1548052656851013, bias: 0.48648288941084067}
      stance_knee: {phi_k_st: 0.023537509673746675, dphi_k_st: 0.05572973772830639, bias: 0.09569944978433965}
      swing_knee: {phi_k_sw: 0.09668927957544435, dphi_k_sw: 0.01038266042298043, bias: -0.12904185424012318}
      stance_ankle: {phi_b: -0.057274184896334034, phi_k_st: 0.00454036319785514, phi_a_st: 0.018732972597027532, phi_a_sw: 0.10772402075473149, dphi_t_st: -0.03504000773263196, dphi_il: -0.03236700707732683, dphi_k_st: -0.018087144695806214, dphi_a_st: 0.02578465994171062, dphi_a_sw: 0.00017046198488880919, bias: -0.5689508841209276}
      swing_ankle: {phi_a_sw: -0.04241204250918843, dphi_a_sw: -0.006307595676362161, bias: 0.04696958329668686}
      hip_adduction: {phi_a_st: 0.1530142285942518, dphi_a_st: -0.04316589712207798, phi_roll: 0.0013965685710023, phi_yaw: -0.1313971634207837, phi_add: 0.09907403891335578, dphi_roll: 0.08601771193172006, dphi_yaw: 0.08114718064584332, dphi_add: -0.09133214459547306, bias: 0.1605355396913461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9819668655344693, inter_leg: 0.9897802345484804, stance_knee: 0.9827444158170416, swing_knee: 0.8676195309067873, stance_ankle: 1.0609487522132115, swing_ankle: 0.9976165078804287, hip_adduction: 1.005869563615755}
    pd_gains:
      upper_body: {kp: 36.85854542209144, kd: 1.110843101210997}
      inter_leg: {kp: 28.024498082288332, kd: 0.21882986119952316}
      stance_knee: {kp: 39.61495175704648, kd: 1.3151453888373115}
      swing_knee: {kp: 2.735032375948475, kd: 0.11329238386446645}
      stance_ankle: {kp: 34.47300887588572, kd: 0.3922973436869066}
      swing_ankle: {kp: 6.792393894078385, kd: 0.4392498408964821}
      hip_adduction: {kp: 15.518625766369574, kd: 1.0683146368600276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05061408631188216, phi_a_st: -0.1815217179439795, dphi_b: -0.04437319112729847, dphi_k_st: 0.0986197897354551, dphi_k_sw: -0.009655186945781847, dphi_a_st: 0.010608206985566793, bias: -0.46129329960928284}
      inter_leg: {phi_t_st: -0.04040602989073799, phi_il: 0.003765446117317047, phi_k_st: 0.0460008455586912, phi_k_sw: -0.13147568437562956, phi_a_st: 0.06124018412470539, dphi_il: -0.13979546893241698, bias: 0.499520986121437}
      stance_knee: {phi_k_st: -0.004428630447950669, dphi_k_st: 0.07442491796772667, bias: 0.07973655713514068}
      swing_knee: {phi_k_sw: 0.08794106809130567, dphi_k_sw: 0.010769758747058343, bias: -0.1278589578562471}
      stance_ankle: {phi_b: -0.054919293513069345, phi_k_st: 0.013256270174683948, phi_a_st: 0.02746997074163126, phi_a_sw: 0.10638160637648354, dphi_t_st: -0.07644565471320035, dphi_il: -0.0356118333851674, dphi_k_st: -0.024187091883349526, dphi_a_st: 0.0064858299892184175, dphi_a_sw: -0.006323061841190658, bias: -0.556333180580043}
      swing_ankle: {phi_a_sw: -0.03610986897922018, dphi_a_sw: -0.05919728208878159, bias: 0.055675065678344036}
      hip_adduction: {phi_a_st: 0.15603988376695976, dphi_a_st: -0.0449331152838308, phi_roll: 0.013501869476015432, phi_yaw: -0.1319453132132949, phi_add: 0.10223320075044648, dphi_roll: 0.11424061492534236, dphi_yaw: 0.0848105595673854, dphi_add: -0.08523526315237785, bias: 0.20346009500662854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9936470892537667, inter_leg: 1.0190809573133897, stance_knee: 1.0110550596142218, swing_knee: 0.854688427774264, stance_ankle: 1.0112874150733477, swing_ankle: 1.0111068518408763, hip_adduction: 1.0083888105412768}
    pd_gains:
      upper_body: {kp: 36.83891692816657, kd: 1.1158400411391758}
      inter_leg: {kp: 28.03156337363434, kd: 0.22703910998750357}
      stance_knee: {kp: 39.65084869708844, kd: 1.3036419592914512}
      swing_knee: {kp: 2.7399748058952116, kd: 0.10693632478235454}
      stance_ankle: {kp: 34.44437264567971, kd: 0.38176269422804343}
      swing_ankle: {kp: 6.792198132115365, kd: 0.44150987043724227}
      hip_adduction: {kp: 15.510191558462463, kd: 1.055459177661429}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04777627017830115, phi_a_st: -0.18329849190096012, dphi_b: -0.03703642196871935, dphi_k_st: 0.031712422850793266, dphi_k_sw: 0.006697866227430016, dphi_a_st: -0.022384817798141374, bias: -0.45821875087238056}
      inter_leg: {phi_t_st: -0.029212420737022002, phi_il: 0.003751577751871591, phi_k_st: 0.04502112635014186, phi_k_sw: -0.15137087071119332, phi_a_st: 0.05855794590436518, dphi_il: -0.15447229737345686, bias: 0.5098915009935081}
      stance_knee: {phi_k_st: 0.011399460952200732, dphi_k_st: 0.07188513987730834, bias: 0.06786995931438522}
      swing_knee: {phi_k_sw: 0.08418470146440471, dphi_k_sw: -0.011559081738097905, bias: -0.12775697028797245}
      stance_ankle: {phi_b: -0.04147719029157176, phi_k_st: 0.024408822878793087, phi_a_st: 0.0017841816409324255, phi_a_sw: 0.13524240772091267, dphi_t_st: -0.0674550056946056, dphi_il: -0.01995909636061741, dphi_k_st: -0.00014907222100951287, dphi_a_st: 0.007809715287698477, dphi_a_sw: 0.01817304090934674, bias: -0.5347454325165754}
      swing_ankle: {phi_a_sw: -0.05861560160617392, dphi_a_sw: -0.04581152769620879, bias: 0.01726672229916749}
      hip_adduction: {phi_a_st: 0.15182315758671647, dphi_a_st: -0.027163914985002344, phi_roll: 0.01177647873450942, phi_yaw: -0.1233015291258528, phi_add: 0.0910256773402938, dphi_roll: 0.09667376792812588, dphi_yaw: 0.09086675415604814, dphi_add: -0.07654055111642612, bias: 0.19652281216484602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9805469936565105, inter_leg: 0.9948572513015652, stance_knee: 0.9466181658263259, swing_knee: 0.8697249456319758, stance_ankle: 1.0322763522314353, swing_ankle: 1.0047318570884616, hip_adduction: 1.0112232921703894}
    pd_gains:
      upper_body: {kp: 36.87097183374594, kd: 1.0859050039662754}
      inter_leg: {kp: 28.038569738779277, kd: 0.17669487950724622}
      stance_knee: {kp: 39.63979125840655, kd: 1.3019446791740472}
      swing_knee: {kp: 2.7565670659326464, kd: 0.11347420557618311}
      stance_ankle: {kp: 34.449708499239286, kd: 0.3688120688809284}
      swing_ankle: {kp: 6.78246930190863, kd: 0.43666892965996373}
      hip_adduction: {kp: 15.527872298734257, kd: 1.0259324675335708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0555722770358521, phi_a_st: -0.18248484157133465, dphi_b: -0.04050982679810189, dphi_k_st: 0.06887821005674162, dphi_k_sw: -0.02433890358768671, dphi_a_st: -0.016091798694303824, bias: -0.45032487702368984}
      inter_leg: {phi_t_st: -0.032171024958382366, phi_il: -0.01872100631121625, phi_k_st: 0.045889168076300176, phi_k_sw: -0.15401417317678, phi_a_st: 0.08506717221874657, dphi_il: -0.17541968128900154, bias: 0.48971488436302923}
      stance_knee: {phi_k_st: -0.003227650512767156, dphi_k_st: 0.05156001757379189, bias: 0.06032767862588788}
      swing_knee: {phi_k_sw: 0.09086225525898654, dphi_k_sw: 0.012011717053498183, bias: -0.13187523867797737}
      stance_ankle: {phi_b: -0.02920146984943047, phi_k_st: 0.026459452861928454, phi_a_st: 0.03448935666483358, phi_a_sw: 0.11593548999526973, dphi_t_st: -0.054177091957282875, dphi_il: -0.017886834036021298, dphi_k_st: -0.01799953793046116, dphi_a_st: 0.0057454161504491875, dphi_a_sw: 0.016328086842011414, bias: -0.5409796631989855}
      swing_ankle: {phi_a_sw: -0.05517180515116484, dphi_a_sw: -0.02736976483140499, bias: 0.07065160951615028}
      hip_adduction: {phi_a_st: 0.1526359116240114, dphi_a_st: -0.0663776986239414, phi_roll: -0.007956699699702825, phi_yaw: -0.10770176737549193, phi_add: 0.09373439823207376, dphi_roll: 0.12862126210905098, dphi_yaw: 0.06387279260150341, dphi_add: -0.12083783396032755, bias: 0.2038131457288707}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201690218593606, inter_leg: 1.03573847639003, stance_knee: 0.9416690754983416, swing_knee: 0.845004377188644, stance_ankle: 1.041165529379451, swing_ankle: 1.022159183594765, hip_adduction: 1.0235508099059627}
    pd_gains:
      upper_body: {kp: 36.863972374638465, kd: 1.1003321872181087}
      inter_leg: {kp: 28.013942781677997, kd: 0.2025417464392164}
      stance_knee: {kp: 39.654775084343775, kd: 1.338180735745626}
      swing_knee: {kp: 2.7547793325207337, kd: 0.11810334271576418}
      stance_ankle: {kp: 34.474690821264936, kd: 0.3954936821510947}
      swing_ankle: {kp: 6.780288895172657, kd: 0.4402303197076621}
      hip_adduction: {kp: 15.529889672180252, kd: 1.0718561502676907}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04688526534461848, phi_a_st: -0.17931898149607745, dphi_b: -0.047541537539669144, dphi_k_st: 0.030054828153154294, dphi_k_sw: -0.021061209185145768, dphi_a_st: -0.013147536159727427, bias: -0.4814068273326304}
      inter_leg: {phi_t_st: -0.042245627127893946, phi_il: -0.01686893428374171, phi_k_st: 0.04491438281968691, phi_k_sw: -0.1469835221697466, phi_a_st: 0.06795950372256292, dphi_il: -0.1697645213234147, bias: 0.4925268974354568}
      stance_knee: {phi_k_st: -0.017693652489171454, dphi_k_st: 0.05648159947732749, bias: 0.09037220831981177}
      swing_knee: {phi_k_sw: 0.09399274606245936, dphi_k_sw: -0.040682221301907934, bias: -0.12999566593499431}
      stance_ankle: {phi_b: -0.0398138997994485, phi_k_st: 0.01762495171395135, phi_a_st: 0.020249782392435755, phi_a_sw: 0.12239685613406902, dphi_t_st: -0.04955101507523269, dphi_il: -0.05519188700755832, dphi_k_st: -0.017995487854188752, dphi_a_st: 0.011590865164940857, dphi_a_sw: 0.0003136398870355443, bias: -0.5281826045207435}
      swing_ankle: {phi_a_sw: -0.06533604874538779, dphi_a_sw: -0.05193049243349661, bias: 0.03625116722520269}
      hip_adduction: {phi_a_st: 0.1664440894907093, dphi_a_st: -0.08160834419599333, phi_roll: 0.003639641973524392, phi_yaw: -0.13140733402228788, phi_add: 0.07077240233612243, dphi_roll: 0.12542671751905998, dphi_yaw: 0.07736256427167293, dphi_add: -0.0974311021578725, bias: 0.16584328845735913}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.915386097420684, inter_leg: 1.0224790592826603, stance_knee: 0.9924045333838242, swing_knee: 0.871412996216616, stance_ankle: 1.0362306202141163, swing_ankle: 1.0083381576541697, hip_adduction: 1.0183344813153266}
    pd_gains:
      upper_body: {kp: 36.84562009179939, kd: 1.1082837020474245}
      inter_leg: {kp: 28.034715080721465, kd: 0.21849793243411042}
      stance_knee: {kp: 39.66183712101858, kd: 1.30993233055238}
      swing_knee: {kp: 2.760506503247396, kd: 0.13496047332658784}
      stance_ankle: {kp: 34.468614829654385, kd: 0.36821696725816927}
      swing_ankle: {kp: 6.795539984022903, kd: 0.46654607556032746}
      hip_adduction: {kp: 15.541514578811698, kd: 1.0550146269421783}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041732076780935524, phi_a_st: -0.18298616727879596, dphi_b: -0.0357498691355087, dphi_k_st: 0.08501560946530355, dphi_k_sw: -0.0005536028660068346, dphi_a_st: -0.017240231494136837, bias: -0.4543576767082833}
      inter_leg: {phi_t_st: -0.028296446026271713, phi_il: 0.0042452247091148846, phi_k_st: 0.04282494972125975, phi_k_sw: -0.15681018784071343, phi_a_st: 0.05587956513890781, dphi_il: -0.15588006842027716, bias: 0.5009979578733458}
      stance_knee: {phi_k_st: 0.009702957189740218, dphi_k_st: 0.07092785629408953, bias: 0.08047020168346411}
      swing_knee: {phi_k_sw: 0.08415586759215453, dphi_k_sw: -0.017217488479388678, bias: -0.12457400654703057}
      stance_ankle: {phi_b: -0.02212384602991106, phi_k_st: 0.02579483745929145, phi_a_st: 9.710201628587278e-05, phi_a_sw: 0.135568712543032, dphi_t_st: -0.05454036834176763, dphi_il: -0.01896539476676864, dphi_k_st: 0.003389449664039483, dphi_a_st: 0.02008016715145311, dphi_a_sw: -0.0041669829957182505, bias: -0.5359488451329992}
      swing_ankle: {phi_a_sw: -0.05058662940668264, dphi_a_sw: -0.04092110840774502, bias: 0.03667134147954643}
      hip_adduction: {phi_a_st: 0.1533906058824837, dphi_a_st: -0.07010518802266374, phi_roll: 0.013154756327695036, phi_yaw: -0.11975908987989085, phi_add: 0.11959086215395326, dphi_roll: 0.11651741565647288, dphi_yaw: 0.05103154912892819, dphi_add: -0.11175494950754418, bias: 0.15486392327827014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917716979224116, inter_leg: 1.0992379343210372, stance_knee: 0.9320082339757954, swing_knee: 0.8434674100253734, stance_ankle: 1.0450210107895996, swing_ankle: 1.036957071633194, hip_adduction: 1.0155094541493854}
    pd_gains:
      upper_body: {kp: 36.85456073404944, kd: 1.1041415252629294}
      inter_leg: {kp: 28.038892039697526, kd: 0.21061366168463033}
      stance_knee: {kp: 39.631728952487, kd: 1.3114905876449712}
      swing_knee: {kp: 2.778335608851309, kd: 0.1161174928805748}
      stance_ankle: {kp: 34.4730344844696, kd: 0.386197332109749}
      swing_ankle: {kp: 6.779721329015593, kd: 0.4459874919458185}
      hip_adduction: {kp: 15.528256179441852, kd: 1.0457979413798582}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048673927409651846, phi_a_st: -0.18181575156505786, dphi_b: -0.04230592172383979, dphi_k_st: 0.07526851167752233, dphi_k_sw: -0.011752281889669135, dphi_a_st: -0.011775487236291873, bias: -0.45904474038023024}
      inter_leg: {phi_t_st: -0.06491857363582115, phi_il: 0.008659404763125027, phi_k_st: 0.04045896912424039, phi_k_sw: -0.12890742302679298, phi_a_st: 0.06983508365360938, dphi_il: -0.1713154489285985, bias: 0.48441157644154276}
      stance_knee: {phi_k_st: 0.003396298842327548, dphi_k_st: 0.0479818027682365, bias: 0.06264949053969579}
      swing_knee: {phi_k_sw: 0.09159198221480659, dphi_k_sw: 0.008242535004241944, bias: -0.1261558004799573}
      stance_ankle: {phi_b: -0.037332710337188754, phi_k_st: 0.006300739697120042, phi_a_st: 0.020625116897196115, phi_a_sw: 0.11138429287020313, dphi_t_st: -0.06252380673904967, dphi_il: -0.0414420063345227, dphi_k_st: -0.026325478680884435, dphi_a_st: 0.012934479096289322, dphi_a_sw: 0.004373482400013373, bias: -0.5502859191581839}
      swing_ankle: {phi_a_sw: -0.04987798022078552, dphi_a_sw: -0.045938474849795734, bias: 0.044921983219814644}
      hip_adduction: {phi_a_st: 0.14879014486038253, dphi_a_st: -0.02576629532478597, phi_roll: 0.004434236700832209, phi_yaw: -0.13339642539798824, phi_add: 0.07466374780086538, dphi_roll: 0.12076942177040782, dphi_yaw: 0.07462267414694777, dphi_add: -0.08843565555044632, bias: 0.17740825782593547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9121255668392033, inter_leg: 1.0185513277444, stance_knee: 1.0151731388331688, swing_knee: 0.877822483656411, stance_ankle: 1.0157261827750341, swing_ankle: 1.0250987061173058, hip_adduction: 1.0004774651090966}
    pd_gains:
      upper_body: {kp: 36.86420648836844, kd: 1.1089489151597616}
      inter_leg: {kp: 28.058444166560385, kd: 0.1973883636862519}
      stance_knee: {kp: 39.62141185921108, kd: 1.3345313657796958}
      swing_knee: {kp: 2.775094587358594, kd: 0.11483602459984465}
      stance_ankle: {kp: 34.462680824792955, kd: 0.3709330924219943}
      swing_ankle: {kp: 6.785564612211154, kd: 0.4432145373869474}
      hip_adduction: {kp: 15.516057831679323, kd: 1.0545797537530435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06959015996583323, phi_a_st: -0.175888538800825, dphi_b: -0.04399739808326237, dphi_k_st: 0.0870142737207971, dphi_k_sw: 0.0038845598736589153, dphi_a_st: -0.012127500795574633, bias: -0.45937685630058694}
      inter_leg: {phi_t_st: -0.04173585025460611, phi_il: -0.021384939424535357, phi_k_st: 0.04615030992845788, phi_k_sw: -0.14858997645987898, phi_a_st: 0.06980286882974295, dphi_il: -0.16539984004714264, bias: 0.48604292512398783}
      stance_knee: {phi_k_st: -0.007830363444677836, dphi_k_st: 0.029609354867250366, bias: 0.07368462732294928}
      swing_knee: {phi_k_sw: 0.08917920329795839, dphi_k_sw: 0.014023652004022428, bias: -0.14513519783394208}
      stance_ankle: {phi_b: -0.035341336544880954, phi_k_st: 0.013548884863159198, phi_a_st: 0.06798619764280187, phi_a_sw: 0.11078535553786231, dphi_t_st: -0.04959854700888274, dphi_il: -0.028019281532817623, dphi_k_st: -0.006875029154036301, dphi_a_st: 0.004547895479535908, dphi_a_sw: 0.0021216254005642313, bias: -0.5488315092947563}
      swing_ankle: {phi_a_sw: -0.07537356594741765, dphi_a_sw: -0.003558696024947525, bias: 0.06400785359153427}
      hip_adduction: {phi_a_st: 0.13837997504615882, dphi_a_st: -0.037173318440895955, phi_roll: 0.021122406645759574, phi_yaw: -0.14974290305494503, phi_add: 0.08192455819699429, dphi_roll: 0.13255471357374674, dphi_yaw: 0.07338219463345366, dphi_add: -0.08543900422919617, bias: 0.21079814683256773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129706132957844, inter_leg: 1.0178299709892045, stance_knee: 0.9448213089853937, swing_knee: 0.8605576408699134, stance_ankle: 1.027741993394172, swing_ankle: 1.0147437843126759, hip_adduction: 1.0202154474688094}
    pd_gains:
      upper_body: {kp: 36.877501776340566, kd: 1.107622630808947}
      inter_leg: {kp: 28.020859813497694, kd: 0.17852636132238897}
      stance_knee: {kp: 39.66981965273533, kd: 1.3067788063672527}
      swing_knee: {kp: 2.7297640641219387, kd: 0.11382640292875801}
      stance_ankle: {kp: 34.468074440831586, kd: 0.3671026232561566}
      swing_ankle: {kp: 6.794185207629984, kd: 0.4414560643775755}
      hip_adduction: {kp: 15.525387271219385, kd: 1.0859931793758284}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04764933995356299, phi_a_st: -0.18627303549045057, dphi_b: -0.04581925248439039, dphi_k_st: 0.07169733143499266, dphi_k_sw: -0.02052743429201621, dphi_a_st: -0.022561885700131613, bias: -0.46648520841714713}
      inter_leg: {phi_t_st: -0.056391241839386, phi_il: -0.01867295258256387, phi_k_st: 0.06399362714521355, phi_k_sw: -0.13585847456465225, phi_a_st: 0.0795957715813011, dphi_il: -0.15945027918051569, bias: 0.49038888213060583}
      stance_knee: {phi_k_st: -0.015954767956270287, dphi_k_st: 0.03185442417848389, bias: 0.07393977193416854}
      swing_knee: {phi_k_sw: 0.08826863821983755, dphi_k_sw: 0.02398021842423126, bias: -0.13847645135515924}
      stance_ankle: {phi_b: -0.03420105641855456, phi_k_st: 0.030875351555658313, phi_a_st: 0.027963064753481096, phi_a_sw: 0.11611615731926644, dphi_t_st: -0.047687200324316364, dphi_il: -0.014448187551229378, dphi_k_st: -0.02784187706373553, dphi_a_st: 0.0034875260180997313, dphi_a_sw: -0.005466501289925259, bias: -0.5367193077251992}
      swing_ankle: {phi_a_sw: -0.052242056672902784, dphi_a_sw: -0.02865285947157097, bias: 0.08166098931298052}
      hip_adduction: {phi_a_st: 0.1500510985644196, dphi_a_st: -0.07051185352955197, phi_roll: -0.0066852077875019945, phi_yaw: -0.1270007010698972, phi_add: 0.09285079344802655, dphi_roll: 0.12777625987072988, dphi_yaw: 0.04984909811998851, dphi_add: -0.10717766556113548, bias: 0.2018958039352577}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941282199562655, inter_leg: 1.0423200067180831, stance_knee: 0.9909184809092648, swing_knee: 0.8516805214567313, stance_ankle: 1.0344724005849517, swing_ankle: 1.0051404622423876, hip_adduction: 1.0201640835738153}
    pd_gains:
      upper_body: {kp: 36.8814724592467, kd: 1.113881356805715}
      inter_leg: {kp: 28.063596765743892, kd: 0.20744032943283325}
      stance_knee: {kp: 39.631825112006666, kd: 1.3122696558373903}
      swing_knee: {kp: 2.7629388793043104, kd: 0.106159671189645}
      stance_ankle: {kp: 34.43336554810907, kd: 0.3654499781939476}
      swing_ankle: {kp: 6.790702262848583, kd: 0.4371475939228513}
      hip_adduction: {kp: 15.52681581390345, kd: 1.0616727879280183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04678350422435662, phi_a_st: -0.19473185457633058, dphi_b: -0.03821348946775907, dphi_k_st: 0.09990374364113273, dphi_k_sw: -0.005692217796175968, dphi_a_st: 0.004786986640233214, bias: -0.4637438569045477}
      inter_leg: {phi_t_st: -0.03183752654137607, phi_il: -0.0008895392881608291, phi_k_st: 0.0605662536107796, phi_k_sw: -0.14068563550273858, phi_a_st: 0.08788561611488319, dphi_il: -0.15502695970130506, bias: 0.5016967913821231}
      stance_knee: {phi_k_st: 0.008080092934919228, dphi_k_st: 0.0377380850973382, bias: 0.07105965734653676}
      swing_knee: {phi_k_sw: 0.0887414037897392, dphi_k_sw: 0.02411931011040681, bias: -0.12546397785374291}
      stance_ankle: {phi_b: -0.03875585633951767, phi_k_st: 0.02693813741615108, phi_a_st: 0.022109871152130055, phi_a_sw: 0.11243368779002422, dphi_t_st: -0.05087491506054845, dphi_il: -0.044358377253956055, dphi_k_st: -0.018547012911884948, dphi_a_st: 0.017821149201820784, dphi_a_sw: -0.009911159729576915, bias: -0.535159229892033}
      swing_ankle: {phi_a_sw: -0.030044634512159385, dphi_a_sw: -0.008317647303218306, bias: 0.055041589459061825}
      hip_adduction: {phi_a_st: 0.1439726436502872, dphi_a_st: -0.03192037843373557, phi_roll: 0.015161431947232977, phi_yaw: -0.1267379868962421, phi_add: 0.10144107429409646, dphi_roll: 0.13106287891416368, dphi_yaw: 0.08695343557984231, dphi_add: -0.12485395478231726, bias: 0.18002232066178728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9169562972782181, inter_leg: 1.0391841955216266, stance_knee: 0.9866494665231986, swing_knee: 0.8514893159111728, stance_ankle: 1.0262684865345844, swing_ankle: 1.0072943378797226, hip_adduction: 1.0173575622305524}
    pd_gains:
      upper_body: {kp: 36.87959992094602, kd: 1.1145966243709216}
      inter_leg: {kp: 28.052044732427195, kd: 0.213773545439561}
      stance_knee: {kp: 39.629152122340656, kd: 1.311293628313347}
      swing_knee: {kp: 2.793373437230588, kd: 0.0927704994119388}
      stance_ankle: {kp: 34.469635581789, kd: 0.3815238979137401}
      swing_ankle: {kp: 6.800468904344279, kd: 0.4376360564716867}
      hip_adduction: {kp: 15.531281591765898, kd: 1.0542067624422242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05798930877272674, phi_a_st: -0.18922950113223377, dphi_b: -0.03536660989843906, dphi_k_st: 0.10241431128762739, dphi_k_sw: -0.005112547401075053, dphi_a_st: 7.404692130005787e-05, bias: -0.47454558830424665}
      inter_leg: {phi_t_st: -0.006712555710706409, phi_il: -0.016663000192445293, phi_k_st: 0.050460414419164955, phi_k_sw: -0.13445734646300816, phi_a_st: 0.08900608175726023, dphi_il: -0.16876424102881182, bias: 0.49343665385003854}
      stance_knee: {phi_k_st: 0.022368766540029637, dphi_k_st: 0.05931761002310297, bias: 0.06998497980182028}
      swing_knee: {phi_k_sw: 0.08626596915610615, dphi_k_sw: 0.019945927918005254, bias: -0.13412428116495234}
      stance_ankle: {phi_b: -0.025880849353334224, phi_k_st: 0.02293959347104396, phi_a_st: 0.02198062511657356, phi_a_sw: 0.11469843680962337, dphi_t_st: -0.06213309639379042, dphi_il: -0.049220489631808424, dphi_k_st: -0.015546147138630777, dphi_a_st: 0.00967473720546082, dphi_a_sw: -0.006390403104985186, bias: -0.5388563583889316}
      swing_ankle: {phi_a_sw: -0.06457579925914532, dphi_a_sw: -0.04868177663405303, bias: 0.038533619613734846}
      hip_adduction: {phi_a_st: 0.14263642172541965, dphi_a_st: -0.031832380606759476, phi_roll: 0.010077838826852363, phi_yaw: -0.12503631600380472, phi_add: 0.09659428486390627, dphi_roll: 0.12846074948711653, dphi_yaw: 0.08950620590410635, dphi_add: -0.12039889869450308, bias: 0.17787802741767716}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9923867435799121, inter_leg: 1.0197119984724345, stance_knee: 1.015927582710586, swing_knee: 0.8178899509439029, stance_ankle: 1.0362306202141163, swing_ankle: 1.007417062848285, hip_adduction: 1.0183344813153266}
    pd_gains:
      upper_body: {kp: 36.84559005682929, kd: 1.1061296331486956}
      inter_leg: {kp: 28.036065049065822, kd: 0.21697497242048758}
      stance_knee: {kp: 39.611240725987074, kd: 1.3214392425332273}
      swing_knee: {kp: 2.760506503247396, kd: 0.13496047332658784}
      stance_ankle: {kp: 34.47649820355866, kd: 0.37851019134325303}
      swing_ankle: {kp: 6.804408264141644, kd: 0.446994253216523}
      hip_adduction: {kp: 15.523009480500612, kd: 1.0778166634203192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041732076780935524, phi_a_st: -0.18298616727879596, dphi_b: -0.0357498691355087, dphi_k_st: 0.08501560946530355, dphi_k_sw: -0.0005536028660068346, dphi_a_st: -0.017240231494136837, bias: -0.4543576767082833}
      inter_leg: {phi_t_st: -0.04776934261435052, phi_il: -0.024272217907949874, phi_k_st: 0.05776926246485739, phi_k_sw: -0.15681018784071343, phi_a_st: 0.05733495856326362, dphi_il: -0.15588006842027716, bias: 0.4998407272685027}
      stance_knee: {phi_k_st: 0.009702957189740218, dphi_k_st: 0.03501640886701349, bias: 0.0802098655180821}
      swing_knee: {phi_k_sw: 0.08621817403471348, dphi_k_sw: 0.019814202234151913, bias: -0.12457400654703057}
      stance_ankle: {phi_b: -0.02674724880214109, phi_k_st: 0.03457796182420074, phi_a_st: 0.07489539569891368, phi_a_sw: 0.135568712543032, dphi_t_st: -0.05454036834176763, dphi_il: -0.01896539476676864, dphi_k_st: -1.7417801742042154e-05, dphi_a_st: 0.04390855384311427, dphi_a_sw: 0.0008756631361794779, bias: -0.5428453188856881}
      swing_ankle: {phi_a_sw: -0.006942848280695054, dphi_a_sw: -0.08319915817123234, bias: 0.06330415304997877}
      hip_adduction: {phi_a_st: 0.16322811672317866, dphi_a_st: -0.051370440470299594, phi_roll: 0.017161481596815766, phi_yaw: -0.13075424043574188, phi_add: 0.119418704490738, dphi_roll: 0.10829376977280468, dphi_yaw: 0.09516187262732448, dphi_add: -0.11947973891153327, bias: 0.15486392327827014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9068925093507592, inter_leg: 1.0247159613671104, stance_knee: 1.005495012510476, swing_knee: 0.8631282795587716, stance_ankle: 1.0171365086275914, swing_ankle: 1.0033803154930645, hip_adduction: 1.0074366246747442}
    pd_gains:
      upper_body: {kp: 36.84906596105196, kd: 1.1117749433334254}
      inter_leg: {kp: 28.040155018588926, kd: 0.2200376791543908}
      stance_knee: {kp: 39.60990644555866, kd: 1.2971912813111424}
      swing_knee: {kp: 2.7390336660108234, kd: 0.09983809224866418}
      stance_ankle: {kp: 34.47193584828599, kd: 0.43743295588288345}
      swing_ankle: {kp: 6.7883061613727795, kd: 0.4355677479158451}
      hip_adduction: {kp: 15.531143083877732, kd: 1.026349728718607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052404289614376834, phi_a_st: -0.18145449596493762, dphi_b: -0.04136582588292163, dphi_k_st: 0.11335972151396194, dphi_k_sw: 0.004567311399130019, dphi_a_st: -0.03169722911164089, bias: -0.4714151628883051}
      inter_leg: {phi_t_st: -0.031504493485593726, phi_il: -0.01597329208922863, phi_k_st: 0.05230139262107781, phi_k_sw: -0.16793447275888412, phi_a_st: 0.05510437023874868, dphi_il: -0.16244542655625027, bias: 0.5057992523070103}
      stance_knee: {phi_k_st: 0.01662981856824059, dphi_k_st: 0.03879782566839853, bias: 0.08086863861867671}
      swing_knee: {phi_k_sw: 0.09232021647311928, dphi_k_sw: -0.021402718146787358, bias: -0.1382710184554958}
      stance_ankle: {phi_b: -0.021988519250706627, phi_k_st: 0.028447480423979345, phi_a_st: 0.07326597259934824, phi_a_sw: 0.10834959676144044, dphi_t_st: -0.0563696565418448, dphi_il: -0.05028782497087155, dphi_k_st: -0.00787748116905105, dphi_a_st: 0.002842362835610496, dphi_a_sw: -0.002800761443959812, bias: -0.5457625010747664}
      swing_ankle: {phi_a_sw: -0.012105509993430644, dphi_a_sw: -0.0010962640107806095, bias: 0.037630345693023974}
      hip_adduction: {phi_a_st: 0.14428289444710482, dphi_a_st: -0.04479312775528667, phi_roll: -0.0068136396332539656, phi_yaw: -0.11335631560702625, phi_add: 0.11868932166964369, dphi_roll: 0.10476997570319944, dphi_yaw: 0.062146164881301175, dphi_add: -0.12028053902283911, bias: 0.18852393287404345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163435728541174, inter_leg: 1.023203591957502, stance_knee: 0.9756739339399079, swing_knee: 0.8620784989915276, stance_ankle: 1.0309968692894085, swing_ankle: 1.0030043112689988, hip_adduction: 1.0330276316535643}
    pd_gains:
      upper_body: {kp: 36.86685966602113, kd: 1.1081477423094535}
      inter_leg: {kp: 28.043471375580076, kd: 0.1808755276061011}
      stance_knee: {kp: 39.640894420276446, kd: 1.3135445935563066}
      swing_knee: {kp: 2.7449426317260337, kd: 0.10614450876996577}
      stance_ankle: {kp: 34.464454509962245, kd: 0.3889089185771089}
      swing_ankle: {kp: 6.784098968621555, kd: 0.44465029753405283}
      hip_adduction: {kp: 15.523605935415985, kd: 1.0594927400624294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06260708277260761, phi_a_st: -0.18767565666166733, dphi_b: -0.04466449231814761, dphi_k_st: 0.06438351700319511, dphi_k_sw: -0.02236062844350589, dphi_a_st: -0.016854681480673765, bias: -0.45423751115076755}
      inter_leg: {phi_t_st: -0.019028790406686008, phi_il: 0.016587400177991006, phi_k_st: 0.06201380200440969, phi_k_sw: -0.15174937680546496, phi_a_st: 0.061258272593004925, dphi_il: -0.17173918829141266, bias: 0.5030584462985352}
      stance_knee: {phi_k_st: 0.007437820925942501, dphi_k_st: 0.09184289721728961, bias: 0.08639236031963507}
      swing_knee: {phi_k_sw: 0.07743297813275092, dphi_k_sw: -0.020765611134862274, bias: -0.1332545791872491}
      stance_ankle: {phi_b: -0.019565889545144703, phi_k_st: 0.01574649256271995, phi_a_st: 0.036271443946435084, phi_a_sw: 0.12671465789731373, dphi_t_st: -0.03758886390804838, dphi_il: -0.030045960903633352, dphi_k_st: -0.00643896000265112, dphi_a_st: 0.012783947342215609, dphi_a_sw: -0.005261070559333099, bias: -0.534514854645303}
      swing_ankle: {phi_a_sw: -0.055251899183827, dphi_a_sw: -0.04288069872549675, bias: 0.06827219345969289}
      hip_adduction: {phi_a_st: 0.1469866718393107, dphi_a_st: -0.03313940660452488, phi_roll: 0.010257871620619446, phi_yaw: -0.1273033451103653, phi_add: 0.0934641684109667, dphi_roll: 0.11135286186344096, dphi_yaw: 0.06100050821598011, dphi_add: -0.08460427479747712, bias: 0.20630793963343985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9387409785634641, inter_leg: 1.0070636817945382, stance_knee: 0.9866494665231986, swing_knee: 0.8597663897957553, stance_ankle: 1.0493045531257588, swing_ankle: 1.0286189768862901, hip_adduction: 1.00545233461115}
    pd_gains:
      upper_body: {kp: 36.85111712772253, kd: 1.0834517415745912}
      inter_leg: {kp: 28.038259918036033, kd: 0.1744009942289066}
      stance_knee: {kp: 39.64978954389581, kd: 1.3229983359836772}
      swing_knee: {kp: 2.7774144003511023, kd: 0.11605141088820303}
      stance_ankle: {kp: 34.476626367609626, kd: 0.3654724551755257}
      swing_ankle: {kp: 6.800468904344279, kd: 0.4432573413752812}
      hip_adduction: {kp: 15.534942599576222, kd: 1.0571346975797233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05104886212308359, phi_a_st: -0.1762052725353426, dphi_b: -0.04318780254391222, dphi_k_st: 0.040632509054247985, dphi_k_sw: -0.005112547401075053, dphi_a_st: 0.009577187236471371, bias: -0.4717109604634403}
      inter_leg: {phi_t_st: -0.034609788722187576, phi_il: -0.006560832371957397, phi_k_st: 0.06416325165044971, phi_k_sw: -0.14229509149168387, phi_a_st: 0.0650645591990539, dphi_il: -0.16623751919320365, bias: 0.49343665385003854}
      stance_knee: {phi_k_st: 0.01656657562593853, dphi_k_st: 0.07669201238058156, bias: 0.07365918589558552}
      swing_knee: {phi_k_sw: 0.10273555648302914, dphi_k_sw: 0.022826844736850708, bias: -0.14165934445069214}
      stance_ankle: {phi_b: -0.052365698846796344, phi_k_st: 0.034682566152050814, phi_a_st: 0.026724889234019132, phi_a_sw: 0.11246549148448214, dphi_t_st: -0.04132243572669773, dphi_il: -0.04039319229927527, dphi_k_st: -0.014759796704940147, dphi_a_st: 0.00967473720546082, dphi_a_sw: -0.0027513758994862757, bias: -0.5490124608541487}
      swing_ankle: {phi_a_sw: -0.08042990672083936, dphi_a_sw: -0.011783007631759766, bias: 0.060291108595953505}
      hip_adduction: {phi_a_st: 0.14788623265796252, dphi_a_st: -0.031832380606759476, phi_roll: -0.002367577848142126, phi_yaw: -0.1161859062814097, phi_add: 0.09659428486390627, dphi_roll: 0.12420328779628315, dphi_yaw: 0.07256288552890074, dphi_add: -0.07766855860502582, bias: 0.20905611194566656}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.01262979153195, inter_leg: 1.034106413465303, stance_knee: 0.9864621280699524, swing_knee: 0.8265254537082911, stance_ankle: 1.0306082296973647, swing_ankle: 1.0122911864447612, hip_adduction: 1.0133616839694404}
    pd_gains:
      upper_body: {kp: 36.88151552727096, kd: 1.1151870902009287}
      inter_leg: {kp: 28.0503869375703, kd: 0.20543145439342458}
      stance_knee: {kp: 39.63844261222427, kd: 1.3344322169447425}
      swing_knee: {kp: 2.753441103735813, kd: 0.10596189196904318}
      stance_ankle: {kp: 34.44424724042009, kd: 0.39044132401344445}
      swing_ankle: {kp: 6.806070378059812, kd: 0.4523668422081085}
      hip_adduction: {kp: 15.525442461213396, kd: 1.0647408659719058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06207310804756569, phi_a_st: -0.18931303803525665, dphi_b: -0.03545150404338331, dphi_k_st: 0.10872093539001972, dphi_k_sw: -0.003814131479318617, dphi_a_st: -0.01154292420310917, bias: -0.457708639876289}
      inter_leg: {phi_t_st: -0.03023688999371384, phi_il: -0.0023082660674153916, phi_k_st: 0.055789109024653546, phi_k_sw: -0.13882110069282255, phi_a_st: 0.05251372910473302, dphi_il: -0.16759503086100033, bias: 0.49788026916812655}
      stance_knee: {phi_k_st: 0.003557626005908382, dphi_k_st: 0.04403047745371614, bias: 0.06514856935563428}
      swing_knee: {phi_k_sw: 0.08635835597197117, dphi_k_sw: 0.020269582769917558, bias: -0.12008122427753182}
      stance_ankle: {phi_b: -0.02452273024322224, phi_k_st: 0.011925441589336271, phi_a_st: 0.016612195240016, phi_a_sw: 0.11682732279888906, dphi_t_st: -0.05526740982333785, dphi_il: -0.02561376133880293, dphi_k_st: 0.0022438819473226965, dphi_a_st: 0.0051832802058418915, dphi_a_sw: -0.004923378109330086, bias: -0.5383029416915881}
      swing_ankle: {phi_a_sw: -0.06515190454683809, dphi_a_sw: -0.04134384412608195, bias: 0.05857996108255774}
      hip_adduction: {phi_a_st: 0.15426286501820755, dphi_a_st: -0.055911486195286304, phi_roll: -0.012290253581522697, phi_yaw: -0.12802674528500252, phi_add: 0.1085547007858803, dphi_roll: 0.12851901054375278, dphi_yaw: 0.09906124667118271, dphi_add: -0.07900114962507429, bias: 0.1750333094597057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9925557518808413, inter_leg: 1.0299039450262963, stance_knee: 1.0242682778956897, swing_knee: 0.8609797271382871, stance_ankle: 1.013988644604002, swing_ankle: 1.0056384918093857, hip_adduction: 0.9983526829293377}
    pd_gains:
      upper_body: {kp: 36.8516946526783, kd: 1.116663438731453}
      inter_leg: {kp: 28.038486651899873, kd: 0.2201291234611839}
      stance_knee: {kp: 39.63993029375301, kd: 1.3034121006562451}
      swing_knee: {kp: 2.7428642017044846, kd: 0.13282845714436106}
      stance_ankle: {kp: 34.453569899735854, kd: 0.42849653894568684}
      swing_ankle: {kp: 6.788279795911561, kd: 0.45549245850336}
      hip_adduction: {kp: 15.542156476190812, kd: 1.080882135480164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04253339422226734, phi_a_st: -0.16872105772688634, dphi_b: -0.033430626493082066, dphi_k_st: 0.08763639674467595, dphi_k_sw: -0.004153927095667022, dphi_a_st: -0.022334184762928987, bias: -0.46234628981128506}
      inter_leg: {phi_t_st: -0.029301856290877375, phi_il: 0.0030883808612643194, phi_k_st: 0.06364273395773612, phi_k_sw: -0.15309588093846327, phi_a_st: 0.06980511418921949, dphi_il: -0.15258452163298425, bias: 0.4929291314883797}
      stance_knee: {phi_k_st: 0.021025806520547412, dphi_k_st: 0.07083143203811416, bias: 0.06598374763157877}
      swing_knee: {phi_k_sw: 0.08553649796597704, dphi_k_sw: 0.017856481016480682, bias: -0.13374242290523178}
      stance_ankle: {phi_b: -0.02007085918623245, phi_k_st: 0.036042335589593355, phi_a_st: 0.0038800278759435897, phi_a_sw: 0.13920083582329978, dphi_t_st: -0.06876348673131884, dphi_il: -0.05198275224298056, dphi_k_st: 0.005645727824175486, dphi_a_st: 0.04254582189180975, dphi_a_sw: -0.0028714259217437568, bias: -0.5512420394128948}
      swing_ankle: {phi_a_sw: -0.05100437210289196, dphi_a_sw: -0.04655943950136781, bias: 0.0761041703227667}
      hip_adduction: {phi_a_st: 0.16201019901169908, dphi_a_st: -0.04979431104423349, phi_roll: 0.002532268304128683, phi_yaw: -0.13183073885612295, phi_add: 0.09804682699507891, dphi_roll: 0.09960486527420309, dphi_yaw: 0.08983776176526813, dphi_add: -0.11077918105257042, bias: 0.1751881023639423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919518970508031, inter_leg: 1.0197119984724345, stance_knee: 1.015927582710586, swing_knee: 0.8678318661086566, stance_ankle: 1.054463960979919, swing_ankle: 1.0064534103518754, hip_adduction: 0.9993953984121919}
    pd_gains:
      upper_body: {kp: 36.87871046964128, kd: 1.1061296331486956}
      inter_leg: {kp: 28.036065049065822, kd: 0.21697497242048758}
      stance_knee: {kp: 39.64051595156788, kd: 1.324587577815542}
      swing_knee: {kp: 2.735784787612454, kd: 0.11012801042177217}
      stance_ankle: {kp: 34.45487133879904, kd: 0.39159018659405975}
      swing_ankle: {kp: 6.783552166455998, kd: 0.4118021974850202}
      hip_adduction: {kp: 15.541479397701597, kd: 1.0771570228996055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04795839382213638, phi_a_st: -0.1762052725353426, dphi_b: -0.043627255926197823, dphi_k_st: 0.1102920580592161, dphi_k_sw: -0.0014123477693527339, dphi_a_st: -0.029877339977776526, bias: -0.4678580692697517}
      inter_leg: {phi_t_st: -0.04776934261435052, phi_il: -0.012658598851913694, phi_k_st: 0.05776926246485739, phi_k_sw: -0.16224706193621674, phi_a_st: 0.0736915862632664, dphi_il: -0.14267097444461, bias: 0.4998407272685027}
      stance_knee: {phi_k_st: 0.028638768447620217, dphi_k_st: 0.03501640886701349, bias: 0.0802098655180821}
      swing_knee: {phi_k_sw: 0.09388329104868295, dphi_k_sw: 0.010513747532724826, bias: -0.1293580631137062}
      stance_ankle: {phi_b: -0.06192496671477399, phi_k_st: 0.03457796182420074, phi_a_st: 0.01964491830292629, phi_a_sw: 0.11294617845065025, dphi_t_st: -0.038532444745192934, dphi_il: -0.029365974200045133, dphi_k_st: -0.01713213485894817, dphi_a_st: 0.04390855384311427, dphi_a_sw: 0.0008756631361794779, bias: -0.562149230329688}
      swing_ankle: {phi_a_sw: -0.044968307021396606, dphi_a_sw: -0.01092948547327063, bias: 0.04673443843212245}
      hip_adduction: {phi_a_st: 0.16322811672317866, dphi_a_st: -0.05305042970185353, phi_roll: 0.017161481596815766, phi_yaw: -0.13075424043574188, phi_add: 0.09945953078783458, dphi_roll: 0.10829376977280468, dphi_yaw: 0.0728719429786672, dphi_add: -0.08402608836680502, bias: 0.18381103555694517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9925153544610901, inter_leg: 1.0071765995712487, stance_knee: 0.9328080071750685, swing_knee: 0.8672637639708398, stance_ankle: 1.034396653602481, swing_ankle: 1.0082223293788577, hip_adduction: 0.9937277578993519}
    pd_gains:
      upper_body: {kp: 36.869582187584044, kd: 1.0951517203987118}
      inter_leg: {kp: 28.031318424667948, kd: 0.17851391430603028}
      stance_knee: {kp: 39.640905208904606, kd: 1.3423843135041167}
      swing_knee: {kp: 2.7774773246599613, kd: 0.12458454314032527}
      stance_ankle: {kp: 34.43329471364666, kd: 0.37653386516610454}
      swing_ankle: {kp: 6.785100184468637, kd: 0.42604738473915343}
      hip_adduction: {kp: 15.496829726819456, kd: 1.04786469370965}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07527726621535336, phi_a_st: -0.17269894178393225, dphi_b: -0.053381542923176296, dphi_k_st: 0.034840782934631, dphi_k_sw: -0.011967089620607985, dphi_a_st: 0.004279280924348122, bias: -0.46857976310472677}
      inter_leg: {phi_t_st: -0.055590869478620936, phi_il: -0.0036770712518516603, phi_k_st: 0.062313604653154074, phi_k_sw: -0.13665393686027183, phi_a_st: 0.08318718774682268, dphi_il: -0.15642976121427526, bias: 0.4885542617809475}
      stance_knee: {phi_k_st: -0.016126399727181683, dphi_k_st: 0.02561724809388909, bias: 0.05704037082939271}
      swing_knee: {phi_k_sw: 0.10273456309187137, dphi_k_sw: 0.02349108561085266, bias: -0.13168971521056222}
      stance_ankle: {phi_b: -0.024781240842000094, phi_k_st: 0.0176000656669815, phi_a_st: 0.02459296773386871, phi_a_sw: 0.10280043869575073, dphi_t_st: -0.045463162036279176, dphi_il: -0.03734585468353942, dphi_k_st: 0.02678526985793292, dphi_a_st: -0.004820767858302681, dphi_a_sw: 0.002945310177356944, bias: -0.5466515238736811}
      swing_ankle: {phi_a_sw: -0.07096817281770858, dphi_a_sw: -0.03793484488330993, bias: 0.06597182950116252}
      hip_adduction: {phi_a_st: 0.1592677403742823, dphi_a_st: -0.036494273432061984, phi_roll: -0.008916671234700073, phi_yaw: -0.14416468572032515, phi_add: 0.10838149335567819, dphi_roll: 0.15050293610337362, dphi_yaw: 0.06200717120407952, dphi_add: -0.07493819916268064, bias: 0.2193812269402556}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277366821787272, inter_leg: 1.0168676584855243, stance_knee: 1.0126414046327248, swing_knee: 0.8577123061941625, stance_ankle: 1.021895642077511, swing_ankle: 1.0036783094187622, hip_adduction: 1.0112116592783729}
    pd_gains:
      upper_body: {kp: 36.847740225594094, kd: 1.1195052211823375}
      inter_leg: {kp: 28.022023255329188, kd: 0.21141661563412648}
      stance_knee: {kp: 39.616347418697, kd: 1.3193068503724847}
      swing_knee: {kp: 2.7355094388395904, kd: 0.09831936592655632}
      stance_ankle: {kp: 34.473199697780274, kd: 0.44065399406427547}
      swing_ankle: {kp: 6.793384070367823, kd: 0.43989478843024254}
      hip_adduction: {kp: 15.545559180913209, kd: 1.0744918265711199}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050028415264972495, phi_a_st: -0.16682169693848647, dphi_b: -0.040998341391004556, dphi_k_st: 0.10420794027770805, dphi_k_sw: 0.0005475740956649633, dphi_a_st: -0.02047511624753937, bias: -0.47295108962539145}
      inter_leg: {phi_t_st: -0.05393836649834799, phi_il: -0.022004372187774037, phi_k_st: 0.05999105802052964, phi_k_sw: -0.16398128448436214, phi_a_st: 0.06438747414081177, dphi_il: -0.14620827407001502, bias: 0.5113080516401228}
      stance_knee: {phi_k_st: 0.022583732868711622, dphi_k_st: 0.026683001275695332, bias: 0.09087188525756949}
      swing_knee: {phi_k_sw: 0.07732467201887015, dphi_k_sw: 0.03180469524987511, bias: -0.14160928824771177}
      stance_ankle: {phi_b: -0.02916209502826895, phi_k_st: 0.026647162225525215, phi_a_st: 0.09218069932866894, phi_a_sw: 0.11987206273810906, dphi_t_st: -0.06525419724121442, dphi_il: -0.05186674938002605, dphi_k_st: -0.00014782449641902087, dphi_a_st: 0.0493586003464983, dphi_a_sw: 0.001665501584090967, bias: -0.5371352861124016}
      swing_ankle: {phi_a_sw: -0.008692677902522247, dphi_a_sw: -0.07778719559127438, bias: 0.0454192177192564}
      hip_adduction: {phi_a_st: 0.15845083286701228, dphi_a_st: -0.041033355324477994, phi_roll: 0.03442419498866184, phi_yaw: -0.12117343872484533, phi_add: 0.1304167109015809, dphi_roll: 0.12367577516921255, dphi_yaw: 0.08960015913031955, dphi_add: -0.11183074586216978, bias: 0.17650788407054824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920565970282378, inter_leg: 1.0216715322530945, stance_knee: 1.0118347233884162, swing_knee: 0.8551042705764, stance_ankle: 1.0251450513656772, swing_ankle: 1.0097678593811796, hip_adduction: 0.9947429419071288}
    pd_gains:
      upper_body: {kp: 36.84580098569505, kd: 1.117379952958259}
      inter_leg: {kp: 28.017565869082922, kd: 0.2112212091425639}
      stance_knee: {kp: 39.62004306451756, kd: 1.315030999276946}
      swing_knee: {kp: 2.736251716734561, kd: 0.10250190295515081}
      stance_ankle: {kp: 34.47252637960405, kd: 0.4386139955391048}
      swing_ankle: {kp: 6.787006583021685, kd: 0.44405888045265746}
      hip_adduction: {kp: 15.545297193142629, kd: 1.0906140631962482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05232157312883686, phi_a_st: -0.1821781562501876, dphi_b: -0.03674924751567382, dphi_k_st: 0.10587593843157059, dphi_k_sw: 0.00627163087308222, dphi_a_st: -0.024357895912208355, bias: -0.4634865709874252}
      inter_leg: {phi_t_st: -0.04529036657541868, phi_il: -0.027463478451478347, phi_k_st: 0.05224894003050689, phi_k_sw: -0.1636661943868015, phi_a_st: 0.06132746188227443, dphi_il: -0.14646036670501036, bias: 0.4910503102069568}
      stance_knee: {phi_k_st: 0.01947054402711458, dphi_k_st: 0.0339294085495892, bias: 0.08500662469986922}
      swing_knee: {phi_k_sw: 0.08192434935726921, dphi_k_sw: 0.02898169414421954, bias: -0.1294327524239345}
      stance_ankle: {phi_b: -0.03244794858288311, phi_k_st: 0.024140850681364383, phi_a_st: 0.08359573738517051, phi_a_sw: 0.1097093735414223, dphi_t_st: -0.07115330652617363, dphi_il: -0.04465863778841845, dphi_k_st: -0.010530212829791902, dphi_a_st: 0.04080724434643319, dphi_a_sw: -0.0027795412733822014, bias: -0.5288177176186475}
      swing_ankle: {phi_a_sw: 0.004346253118933415, dphi_a_sw: -0.07035708820687599, bias: 0.059233876664499904}
      hip_adduction: {phi_a_st: 0.1541325570580009, dphi_a_st: -0.05215659233463595, phi_roll: 0.03458291429858095, phi_yaw: -0.11899196540319769, phi_add: 0.12350712408225287, dphi_roll: 0.11735147907268262, dphi_yaw: 0.09393610885892095, dphi_add: -0.11075979619808773, bias: 0.17629239814376219}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9151263617140268, inter_leg: 1.0072551262960618, stance_knee: 0.9404497026307332, swing_knee: 0.8486769424506351, stance_ankle: 1.0404108738950504, swing_ankle: 0.9893832394170479, hip_adduction: 0.9953242601671295}
    pd_gains:
      upper_body: {kp: 36.86109993102067, kd: 1.1045417246462288}
      inter_leg: {kp: 28.044932136743103, kd: 0.2106279378652699}
      stance_knee: {kp: 39.63027659358689, kd: 1.307924977240574}
      swing_knee: {kp: 2.777425884792914, kd: 0.11418362381049525}
      stance_ankle: {kp: 34.46912635762006, kd: 0.37626996005094143}
      swing_ankle: {kp: 6.778415541237675, kd: 0.4341182049184398}
      hip_adduction: {kp: 15.513040922355428, kd: 1.046403459184416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05531648273074877, phi_a_st: -0.18295979871327506, dphi_b: -0.04011242810340474, dphi_k_st: 0.08847243388084404, dphi_k_sw: -0.008428793561748932, dphi_a_st: 0.006925773097483352, bias: -0.476673179047457}
      inter_leg: {phi_t_st: -0.008941261136994321, phi_il: -0.009975146265622827, phi_k_st: 0.0629568898267816, phi_k_sw: -0.1250829102460491, phi_a_st: 0.06823775460056064, dphi_il: -0.16280795609297893, bias: 0.49338915841865677}
      stance_knee: {phi_k_st: 0.02128646516137716, dphi_k_st: 0.07375842820212669, bias: 0.05669691210924324}
      swing_knee: {phi_k_sw: 0.08943706398165584, dphi_k_sw: -0.033799371848315024, bias: -0.13912231107252734}
      stance_ankle: {phi_b: -0.030749940576396403, phi_k_st: 0.01739632987257652, phi_a_st: 0.014655562474518376, phi_a_sw: 0.11796317340396217, dphi_t_st: -0.05328923191813889, dphi_il: -0.03693260965364105, dphi_k_st: -0.011537539991425115, dphi_a_st: 0.023235474903438448, dphi_a_sw: -0.024977191170338937, bias: -0.5313741499142596}
      swing_ankle: {phi_a_sw: -0.0757036183017035, dphi_a_sw: -0.04207463927778069, bias: 0.06755126672263552}
      hip_adduction: {phi_a_st: 0.1732956794609781, dphi_a_st: -0.07583790052780993, phi_roll: -0.011537638385705793, phi_yaw: -0.13189229336392247, phi_add: 0.07782679620443161, dphi_roll: 0.13015239114559635, dphi_yaw: 0.06630558974123273, dphi_add: -0.08310008394865699, bias: 0.2175210813666608}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9186447576808373, inter_leg: 1.0827045264070494, stance_knee: 0.9304990939714706, swing_knee: 0.8373132054138692, stance_ankle: 1.046683040195759, swing_ankle: 1.0364891831670242, hip_adduction: 1.0189922601121622}
    pd_gains:
      upper_body: {kp: 36.85007956589815, kd: 1.0959181690439181}
      inter_leg: {kp: 28.037921614831674, kd: 0.212745303531906}
      stance_knee: {kp: 39.62769600981106, kd: 1.3108794654916474}
      swing_knee: {kp: 2.771702820516559, kd: 0.1141316660978478}
      stance_ankle: {kp: 34.47217818708685, kd: 0.3878297934488578}
      swing_ankle: {kp: 6.783272827741002, kd: 0.44234534338121245}
      hip_adduction: {kp: 15.520392539630622, kd: 1.0473553880283937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05600895543033884, phi_a_st: -0.18576654647917268, dphi_b: -0.040163599290081654, dphi_k_st: 0.07345857537557385, dphi_k_sw: -0.012207430059442054, dphi_a_st: -0.018210603273626988, bias: -0.4590210977675831}
      inter_leg: {phi_t_st: -0.06207998865300539, phi_il: 0.004344870959700865, phi_k_st: 0.049819180629176556, phi_k_sw: -0.13661298064989294, phi_a_st: 0.06855909286155458, dphi_il: -0.1694653239934182, bias: 0.4884441308595055}
      stance_knee: {phi_k_st: 0.00629333139634582, dphi_k_st: 0.05703796291988324, bias: 0.06511857090597167}
      swing_knee: {phi_k_sw: 0.09452933623796834, dphi_k_sw: 0.011317444670232076, bias: -0.12251782014441047}
      stance_ankle: {phi_b: -0.04217415040131089, phi_k_st: 0.02294719365345879, phi_a_st: 0.013592096867679315, phi_a_sw: 0.10800508360996251, dphi_t_st: -0.05881806441510681, dphi_il: -0.039638515422679925, dphi_k_st: -0.01966825430463708, dphi_a_st: 0.011231057323467429, dphi_a_sw: -0.00634402678503949, bias: -0.5655744705617932}
      swing_ankle: {phi_a_sw: -0.04386327235880085, dphi_a_sw: -0.06019274237806159, bias: 0.04693055755228132}
      hip_adduction: {phi_a_st: 0.152151994793057, dphi_a_st: -0.025053286667572016, phi_roll: 0.011554622495813969, phi_yaw: -0.13781133765162693, phi_add: 0.08043944135767402, dphi_roll: 0.11877102006725712, dphi_yaw: 0.07110196962499246, dphi_add: -0.07942149471368863, bias: 0.17739064710414557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268263265428128, inter_leg: 0.9906342353909788, stance_knee: 0.9415371952457725, swing_knee: 0.8722708351863993, stance_ankle: 1.0377182743385005, swing_ankle: 1.0164750207269124, hip_adduction: 0.9787372408545587}
    pd_gains:
      upper_body: {kp: 36.85493915632156, kd: 1.0998684346189218}
      inter_leg: {kp: 28.03367372060984, kd: 0.20697686353709077}
      stance_knee: {kp: 39.649562315347154, kd: 1.319964191037286}
      swing_knee: {kp: 2.7771559307031697, kd: 0.1154841604431215}
      stance_ankle: {kp: 34.48295654529564, kd: 0.44143816756262366}
      swing_ankle: {kp: 6.78178130543255, kd: 0.44201008329981106}
      hip_adduction: {kp: 15.508104787456203, kd: 1.032985889084589}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046724020431423985, phi_a_st: -0.1840233426795075, dphi_b: -0.04079673215000627, dphi_k_st: 0.07654861081058999, dphi_k_sw: -0.004227377990853681, dphi_a_st: -0.03218152842341491, bias: -0.46717594271294677}
      inter_leg: {phi_t_st: -0.045100464752272494, phi_il: 0.027761448482027763, phi_k_st: 0.04900750490734699, phi_k_sw: -0.16079748268007174, phi_a_st: 0.06714646865726334, dphi_il: -0.1760482074740219, bias: 0.5068257133101045}
      stance_knee: {phi_k_st: -0.010315320684423299, dphi_k_st: 0.03051769802705533, bias: 0.08241510467238984}
      swing_knee: {phi_k_sw: 0.07208993698793009, dphi_k_sw: 0.026675537143979525, bias: -0.12679319330454325}
      stance_ankle: {phi_b: -0.02692057797320563, phi_k_st: 0.04249647013314687, phi_a_st: 0.0787034511587449, phi_a_sw: 0.12390853267385644, dphi_t_st: -0.054672946597721796, dphi_il: -0.055098206119887264, dphi_k_st: -0.00926639138818957, dphi_a_st: 0.018632742803890948, dphi_a_sw: 0.005790913284502621, bias: -0.541130206198148}
      swing_ankle: {phi_a_sw: -0.009181575740499473, dphi_a_sw: -0.07668628355131454, bias: 0.07624426800713117}
      hip_adduction: {phi_a_st: 0.15204628946361987, dphi_a_st: -0.054005191909487174, phi_roll: -0.002627826096856056, phi_yaw: -0.1324177034753181, phi_add: 0.10907824280431999, dphi_roll: 0.10435138628272717, dphi_yaw: 0.08183073316204757, dphi_add: -0.08112987923967231, bias: 0.18985730495334102}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203203865014331, inter_leg: 1.0226396102083355, stance_knee: 1.0095889764028014, swing_knee: 0.8178899509439029, stance_ankle: 1.0362306202141163, swing_ankle: 1.0286189768862901, hip_adduction: 1.00545233461115}
    pd_gains:
      upper_body: {kp: 36.85111712772253, kd: 1.0834517415745912}
      inter_leg: {kp: 28.034715080721465, kd: 0.22349537743720155}
      stance_knee: {kp: 39.63970680847604, kd: 1.30993233055238}
      swing_knee: {kp: 2.760506503247396, kd: 0.13496047332658784}
      stance_ankle: {kp: 34.453907463489834, kd: 0.36231131456250704}
      swing_ankle: {kp: 6.787431040136478, kd: 0.4432573413752812}
      hip_adduction: {kp: 15.523009480500612, kd: 1.0550146269421783}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0629604607430629, phi_a_st: -0.18298616727879596, dphi_b: -0.0357498691355087, dphi_k_st: 0.040632509054247985, dphi_k_sw: -0.019635309499562062, dphi_a_st: -0.018864240988719243, bias: -0.4543576767082833}
      inter_leg: {phi_t_st: -0.034609788722187576, phi_il: 0.0042452247091148846, phi_k_st: 0.06416325165044971, phi_k_sw: -0.14229509149168387, phi_a_st: 0.05733495856326362, dphi_il: -0.15588006842027716, bias: 0.5020418113646401}
      stance_knee: {phi_k_st: 0.014411438510862424, dphi_k_st: 0.07092785629408953, bias: 0.07172800312130258}
      swing_knee: {phi_k_sw: 0.07496333950415754, dphi_k_sw: -0.017217488479388678, bias: -0.12457400654703057}
      stance_ankle: {phi_b: -0.02674724880214109, phi_k_st: 0.018270513498914457, phi_a_st: 9.710201628587278e-05, phi_a_sw: 0.11246549148448214, dphi_t_st: -0.05454036834176763, dphi_il: -0.01896539476676864, dphi_k_st: -1.7417801742042154e-05, dphi_a_st: 0.02008016715145311, dphi_a_sw: 0.013561181067013796, bias: -0.5512838439878699}
      swing_ankle: {phi_a_sw: -0.08302068563366705, dphi_a_sw: -0.011783007631759766, bias: 0.06959793446600147}
      hip_adduction: {phi_a_st: 0.1533906058824837, dphi_a_st: -0.051370440470299594, phi_roll: 0.013154756327695036, phi_yaw: -0.11975908987989085, phi_add: 0.10003938183396191, dphi_roll: 0.10115143437212132, dphi_yaw: 0.07256288552890074, dphi_add: -0.09260248325335221, bias: 0.20716414130372665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9052079726231405, inter_leg: 1.0301236400160143, stance_knee: 0.943578619896125, swing_knee: 0.8481708962524269, stance_ankle: 1.0148046057390006, swing_ankle: 1.0363171100736468, hip_adduction: 1.0184958146509966}
    pd_gains:
      upper_body: {kp: 36.85596892043674, kd: 1.1082225074795509}
      inter_leg: {kp: 28.046952204637382, kd: 0.17336387919424107}
      stance_knee: {kp: 39.65855503469782, kd: 1.3225817334827636}
      swing_knee: {kp: 2.7623455544516435, kd: 0.11111189028848709}
      stance_ankle: {kp: 34.480030291061624, kd: 0.3745311054749516}
      swing_ankle: {kp: 6.774430886462253, kd: 0.44744626838039325}
      hip_adduction: {kp: 15.534899656719874, kd: 1.0191875144885119}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07501430677984376, phi_a_st: -0.18823454830559297, dphi_b: -0.04921281364515183, dphi_k_st: 0.08655792345105859, dphi_k_sw: -0.027100184774358042, dphi_a_st: -0.024568469810370554, bias: -0.4481149004899492}
      inter_leg: {phi_t_st: -0.046251728778811736, phi_il: -0.018671920628756437, phi_k_st: 0.05560396812247599, phi_k_sw: -0.1377304622503881, phi_a_st: 0.05106338330678494, dphi_il: -0.14844323633527087, bias: 0.5016295421554622}
      stance_knee: {phi_k_st: -0.004372188381744338, dphi_k_st: 0.04849557831111336, bias: 0.06336000439216553}
      swing_knee: {phi_k_sw: 0.09081914731383993, dphi_k_sw: 0.015304263183854198, bias: -0.14905625291472208}
      stance_ankle: {phi_b: -0.03787681009950535, phi_k_st: -0.002828686255659069, phi_a_st: 0.04334302419937877, phi_a_sw: 0.13508746337087163, dphi_t_st: -0.052049652363965394, dphi_il: -0.017811426609728558, dphi_k_st: 0.03887063540313443, dphi_a_st: 0.025456548486535155, dphi_a_sw: -0.007806290478589734, bias: -0.5339465652090855}
      swing_ankle: {phi_a_sw: -0.045118854273059845, dphi_a_sw: -0.06942213352451662, bias: 0.030188824680745765}
      hip_adduction: {phi_a_st: 0.16175964574801827, dphi_a_st: -0.06255221863176726, phi_roll: -0.009607560683526112, phi_yaw: -0.13039986915006613, phi_add: 0.11803662030453617, dphi_roll: 0.11871918985851992, dphi_yaw: 0.07187401428260026, dphi_add: -0.11418695212100217, bias: 0.20507421746226012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9796510972042797, inter_leg: 1.032355911099998, stance_knee: 0.9421088618560575, swing_knee: 0.838876411771347, stance_ankle: 1.0317802557285534, swing_ankle: 1.019856477915951, hip_adduction: 1.0013408417969345}
    pd_gains:
      upper_body: {kp: 36.86370994766076, kd: 1.0992444273020086}
      inter_leg: {kp: 28.043230776410446, kd: 0.21254874848705047}
      stance_knee: {kp: 39.66007465729161, kd: 1.3090591124592568}
      swing_knee: {kp: 2.773676717672099, kd: 0.11574991504767365}
      stance_ankle: {kp: 34.4418225967614, kd: 0.3910950847120109}
      swing_ankle: {kp: 6.785589707954805, kd: 0.4200506921724391}
      hip_adduction: {kp: 15.519086470191235, kd: 1.0583666907912046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04130385016882185, phi_a_st: -0.17846773645207395, dphi_b: -0.04823469449476174, dphi_k_st: 0.077860825087571, dphi_k_sw: -0.017933020362397377, dphi_a_st: 0.0017633094115309944, bias: -0.4771819417187488}
      inter_leg: {phi_t_st: -0.055289638460305136, phi_il: -0.015923199830951387, phi_k_st: 0.049224766924626975, phi_k_sw: -0.148905634586259, phi_a_st: 0.054250209835099115, dphi_il: -0.18662231743378968, bias: 0.4839174326641472}
      stance_knee: {phi_k_st: 0.015796340830924235, dphi_k_st: 0.07233859113721178, bias: 0.08573744795375166}
      swing_knee: {phi_k_sw: 0.0923278279548152, dphi_k_sw: -0.027148077121207686, bias: -0.14481587037123853}
      stance_ankle: {phi_b: -0.03302488882163096, phi_k_st: 0.02287609440844122, phi_a_st: 0.014624675622515269, phi_a_sw: 0.10669840256570805, dphi_t_st: -0.0493563236710233, dphi_il: -0.03612287967532055, dphi_k_st: 0.05366156541475729, dphi_a_st: 0.00715683518320839, dphi_a_sw: -0.0040941639473812096, bias: -0.5420884375767785}
      swing_ankle: {phi_a_sw: -0.08277214244308925, dphi_a_sw: -0.03049258896937481, bias: 0.05705278440919803}
      hip_adduction: {phi_a_st: 0.1496306015606027, dphi_a_st: -0.08268243122481608, phi_roll: -0.018241027093019953, phi_yaw: -0.13466281191039695, phi_add: 0.1000907047369399, dphi_roll: 0.13128778179933745, dphi_yaw: 0.06372925059283988, dphi_add: -0.07730818658570701, bias: 0.20722927716878137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0038525877312836, inter_leg: 1.0271215631862385, stance_knee: 0.978212801111513, swing_knee: 0.8266132197367285, stance_ankle: 1.0198075379236082, swing_ankle: 0.9951249430735097, hip_adduction: 1.0370573130947165}
    pd_gains:
      upper_body: {kp: 36.854163986716856, kd: 1.108714172109177}
      inter_leg: {kp: 28.022515614362216, kd: 0.201434172016966}
      stance_knee: {kp: 39.64086826059462, kd: 1.3382586578191231}
      swing_knee: {kp: 2.770781916663182, kd: 0.1016927949719742}
      stance_ankle: {kp: 34.47559562488108, kd: 0.38961067869437827}
      swing_ankle: {kp: 6.8102049472114174, kd: 0.44323980919546596}
      hip_adduction: {kp: 15.5162232032807, kd: 1.0637562509156384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03539630427214983, phi_a_st: -0.19211587180559905, dphi_b: -0.02622021503746041, dphi_k_st: 0.06081050457274838, dphi_k_sw: -0.02369582585183287, dphi_a_st: -0.0016988460247683978, bias: -0.4549049148933161}
      inter_leg: {phi_t_st: -0.019640014858274737, phi_il: 0.004185486960893169, phi_k_st: 0.06718377115723377, phi_k_sw: -0.1425662361970601, phi_a_st: 0.05305992093072643, dphi_il: -0.1314233888396705, bias: 0.5012327132729364}
      stance_knee: {phi_k_st: -0.0030659231525602855, dphi_k_st: 0.09435133890045327, bias: 0.06801978672726017}
      swing_knee: {phi_k_sw: 0.08014959877105156, dphi_k_sw: -0.021699432968761888, bias: -0.13441322568592445}
      stance_ankle: {phi_b: -0.032366189485823156, phi_k_st: 0.003461855903247116, phi_a_st: 0.016217538850545048, phi_a_sw: 0.11380065018366113, dphi_t_st: -0.053385146509568306, dphi_il: -0.014521164753516095, dphi_k_st: -0.009314210967361599, dphi_a_st: 0.009097025449508293, dphi_a_sw: -0.00417511770022004, bias: -0.5435217464098073}
      swing_ankle: {phi_a_sw: -0.06031984771135596, dphi_a_sw: -0.039400688698315894, bias: 0.04440487293929168}
      hip_adduction: {phi_a_st: 0.15845946165116342, dphi_a_st: -0.053543358403736294, phi_roll: -0.008205140198300999, phi_yaw: -0.1298431515389136, phi_add: 0.0793717901889057, dphi_roll: 0.10566693575202708, dphi_yaw: 0.05279445461331244, dphi_add: -0.08347969168889839, bias: 0.20208208306885425}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9177578805348037, inter_leg: 1.0229083628340834, stance_knee: 1.0168974906981052, swing_knee: 0.8732211760359795, stance_ankle: 1.0252204302353383, swing_ankle: 1.027912992431848, hip_adduction: 1.0105788392229076}
    pd_gains:
      upper_body: {kp: 36.85302334361548, kd: 1.1069908543932647}
      inter_leg: {kp: 28.025980185753628, kd: 0.19729740968974452}
      stance_knee: {kp: 39.63026519656057, kd: 1.3334723523900933}
      swing_knee: {kp: 2.723240579845671, kd: 0.11468680759742894}
      stance_ankle: {kp: 34.47389679494917, kd: 0.45627464693062114}
      swing_ankle: {kp: 6.771816189338101, kd: 0.4460773833590166}
      hip_adduction: {kp: 15.539045416155094, kd: 1.066018014952753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06806271926669573, phi_a_st: -0.1752173804261982, dphi_b: -0.026649941237086257, dphi_k_st: 0.04775767905438258, dphi_k_sw: -0.0077831554660678665, dphi_a_st: -0.015519568071930046, bias: -0.45907838491445674}
      inter_leg: {phi_t_st: -0.05077808536178404, phi_il: -0.011063380033894697, phi_k_st: 0.052579254101215334, phi_k_sw: -0.13488418001362448, phi_a_st: 0.06187990470058941, dphi_il: -0.13740165362519774, bias: 0.48340126033287073}
      stance_knee: {phi_k_st: 0.039538210108078224, dphi_k_st: 0.051768773762136226, bias: 0.07200398149649329}
      swing_knee: {phi_k_sw: 0.07408375035486799, dphi_k_sw: 0.01830827603967961, bias: -0.14149427526028216}
      stance_ankle: {phi_b: -0.03742758620128777, phi_k_st: 0.023208130879624693, phi_a_st: 0.07422295994852636, phi_a_sw: 0.12857687658124753, dphi_t_st: -0.024675268557297566, dphi_il: -0.041309475799572795, dphi_k_st: 0.033992004230947497, dphi_a_st: 0.02721220459296235, dphi_a_sw: 0.0023373106866785877, bias: -0.5371430579369968}
      swing_ankle: {phi_a_sw: -0.05014633917288885, dphi_a_sw: -0.06897028410530484, bias: 0.03785330891124943}
      hip_adduction: {phi_a_st: 0.1392278947791601, dphi_a_st: -0.0641283911441896, phi_roll: 0.02895545082376231, phi_yaw: -0.13457491638926491, phi_add: 0.11686607807100963, dphi_roll: 0.11623822774234366, dphi_yaw: 0.06969311835093299, dphi_add: -0.11678612614027871, bias: 0.2063162826594097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9850527013648459, inter_leg: 1.0019142419457925, stance_knee: 0.9339544807403144, swing_knee: 0.8481385097843416, stance_ankle: 1.0528501426155616, swing_ankle: 0.9860832625634192, hip_adduction: 1.0102326637438086}
    pd_gains:
      upper_body: {kp: 36.875741418617416, kd: 1.1169270449491007}
      inter_leg: {kp: 28.021431519830134, kd: 0.21222531619891083}
      stance_knee: {kp: 39.640351613745054, kd: 1.3209116346509013}
      swing_knee: {kp: 2.7791870807602654, kd: 0.10414009241254493}
      stance_ankle: {kp: 34.45276487005629, kd: 0.35696877698708934}
      swing_ankle: {kp: 6.7804758956080375, kd: 0.40377242880912373}
      hip_adduction: {kp: 15.514789769405235, kd: 1.0371093075934712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05264979093836905, phi_a_st: -0.17840774419684247, dphi_b: -0.05011970844326888, dphi_k_st: 0.08311844840505894, dphi_k_sw: -0.01087271580323331, dphi_a_st: 0.01209699341831773, bias: -0.46413798743043366}
      inter_leg: {phi_t_st: -0.04325500733022961, phi_il: 0.014561844407465201, phi_k_st: 0.043443933929799124, phi_k_sw: -0.1458455219517392, phi_a_st: 0.07873165672561487, dphi_il: -0.15259723027912162, bias: 0.5068828866649617}
      stance_knee: {phi_k_st: -0.007747609598895044, dphi_k_st: 0.07042377476302249, bias: 0.08546183013111312}
      swing_knee: {phi_k_sw: 0.0943191602601437, dphi_k_sw: 0.01340796692911553, bias: -0.12091970364648227}
      stance_ankle: {phi_b: -0.058269024021149335, phi_k_st: 0.002498762612134896, phi_a_st: 0.020085745866758327, phi_a_sw: 0.11367438243069394, dphi_t_st: -0.038302767999798384, dphi_il: -0.046225637331945575, dphi_k_st: 0.017764622630996783, dphi_a_st: 0.02069487078506974, dphi_a_sw: -0.0009143769497338724, bias: -0.5497916639020741}
      swing_ankle: {phi_a_sw: -0.03606094057824926, dphi_a_sw: -0.032395543114016795, bias: 0.06793362236433291}
      hip_adduction: {phi_a_st: 0.15516627576036338, dphi_a_st: -0.02048591107562269, phi_roll: 0.006357186297702815, phi_yaw: -0.12947026330261255, phi_add: 0.10891208562781449, dphi_roll: 0.12120180550988617, dphi_yaw: 0.07326097267569441, dphi_add: -0.0879373346654612, bias: 0.1990128863239216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222378684015666, inter_leg: 1.0870007779433082, stance_knee: 0.9399021683056783, swing_knee: 0.859538343742319, stance_ankle: 1.0197607092570429, swing_ankle: 1.0278819699062867, hip_adduction: 1.0131922505096975}
    pd_gains:
      upper_body: {kp: 36.87793088532679, kd: 1.1006460819612938}
      inter_leg: {kp: 28.044755630558303, kd: 0.17936540352011826}
      stance_knee: {kp: 39.64749787867766, kd: 1.31966860186516}
      swing_knee: {kp: 2.770192915809793, kd: 0.1077301956419719}
      stance_ankle: {kp: 34.45030954866834, kd: 0.3665676196002024}
      swing_ankle: {kp: 6.78846405804901, kd: 0.4354750146480802}
      hip_adduction: {kp: 15.530179053083561, kd: 1.025281127646688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053555157231129795, phi_a_st: -0.17307536287484665, dphi_b: -0.028619625016641986, dphi_k_st: 0.08694260940905364, dphi_k_sw: -0.008182089740073614, dphi_a_st: -0.027756473528300022, bias: -0.46910941649090476}
      inter_leg: {phi_t_st: -0.03493004295398996, phi_il: -0.009090993398166504, phi_k_st: 0.04834628897935197, phi_k_sw: -0.1450419195020412, phi_a_st: 0.05288901937659585, dphi_il: -0.16120212069604714, bias: 0.4962286863006198}
      stance_knee: {phi_k_st: 0.0385542567894682, dphi_k_st: 0.054874726812220206, bias: 0.07145850634107626}
      swing_knee: {phi_k_sw: 0.09484287874613034, dphi_k_sw: 0.016548006961665692, bias: -0.1324360519968598}
      stance_ankle: {phi_b: -0.033573318980187825, phi_k_st: 0.01800773922300629, phi_a_st: 0.03183962992830566, phi_a_sw: 0.12496913489234965, dphi_t_st: -0.06762175048879675, dphi_il: -0.03858651163385286, dphi_k_st: -0.02557605492810566, dphi_a_st: 0.009196650366800401, dphi_a_sw: 0.021271993109927646, bias: -0.5283811805099761}
      swing_ankle: {phi_a_sw: -0.04332782214221483, dphi_a_sw: -0.031747688409533216, bias: 0.03933575874478783}
      hip_adduction: {phi_a_st: 0.15656632430356293, dphi_a_st: -0.07051125220393228, phi_roll: -0.012203210794032072, phi_yaw: -0.13942154092263143, phi_add: 0.09138014076096923, dphi_roll: 0.13504039497203427, dphi_yaw: 0.06697673288464125, dphi_add: -0.11676354389950706, bias: 0.20242752626521904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248694816801876, inter_leg: 0.9983240078275208, stance_knee: 1.0097118148964768, swing_knee: 0.8595576618483582, stance_ankle: 1.0294924430813372, swing_ankle: 0.992283631490109, hip_adduction: 1.010162357747303}
    pd_gains:
      upper_body: {kp: 36.84789601071088, kd: 1.1001773155539492}
      inter_leg: {kp: 28.015551063476085, kd: 0.1966155789546788}
      stance_knee: {kp: 39.62078510907858, kd: 1.3182093591926252}
      swing_knee: {kp: 2.7774144003511023, kd: 0.11605141088820303}
      stance_ankle: {kp: 34.47134767624971, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.791591797848735, kd: 0.41957894646279614}
      hip_adduction: {kp: 15.521142785259737, kd: 1.0571346975797233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05104886212308359, phi_a_st: -0.17363229438044825, dphi_b: -0.03536660989843906, dphi_k_st: 0.039057453774685606, dphi_k_sw: -0.005112547401075053, dphi_a_st: -0.025173531207760547, bias: -0.4669423104976279}
      inter_leg: {phi_t_st: -0.05116936567824399, phi_il: -0.023318120411967697, phi_k_st: 0.05607969816231676, phi_k_sw: -0.162193858764264, phi_a_st: 0.06392254448904623, dphi_il: -0.1475758756061486, bias: 0.49343665385003854}
      stance_knee: {phi_k_st: 0.027196862660874593, dphi_k_st: 0.033411556208833765, bias: 0.09165769018006387}
      swing_knee: {phi_k_sw: 0.10273555648302914, dphi_k_sw: 0.029442532274692897, bias: -0.14165934445069214}
      stance_ankle: {phi_b: -0.03191572676384261, phi_k_st: 0.034682566152050814, phi_a_st: 0.08735701280767019, phi_a_sw: 0.11392415904169628, dphi_t_st: -0.04384828461313241, dphi_il: -0.049220489631808424, dphi_k_st: -0.010790674335773905, dphi_a_st: 0.00967473720546082, dphi_a_sw: -0.0027513758994862757, bias: -0.5490124608541487}
      swing_ankle: {phi_a_sw: -7.818919457590508e-06, dphi_a_sw: -0.06413483560246189, bias: 0.060291108595953505}
      hip_adduction: {phi_a_st: 0.15813022446241562, dphi_a_st: -0.031832380606759476, phi_roll: 0.02699958178865925, phi_yaw: -0.1278972289161356, phi_add: 0.12360887983719492, dphi_roll: 0.11461654199242266, dphi_yaw: 0.0901878833275862, dphi_add: -0.11529564710005694, bias: 0.1750711077070114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9197780919061743, inter_leg: 1.0885969630193106, stance_knee: 1.0225258691653416, swing_knee: 0.867150393852213, stance_ankle: 1.0201723142567791, swing_ankle: 1.0315247877154963, hip_adduction: 0.9953155592802017}
    pd_gains:
      upper_body: {kp: 36.851555213337484, kd: 1.1023947715613147}
      inter_leg: {kp: 28.037996831149012, kd: 0.19544676187809043}
      stance_knee: {kp: 39.65649946421676, kd: 1.308339111276444}
      swing_knee: {kp: 2.7312922156531854, kd: 0.09755625324236446}
      stance_ankle: {kp: 34.454808935787476, kd: 0.45046868018122044}
      swing_ankle: {kp: 6.778715457114281, kd: 0.4467378634361237}
      hip_adduction: {kp: 15.542765058779953, kd: 1.075507462933288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059308039065319645, phi_a_st: -0.17788444593094524, dphi_b: -0.031704458930897725, dphi_k_st: 0.08842571896750129, dphi_k_sw: -0.012462360037696836, dphi_a_st: -0.003903899338907661, bias: -0.47209769630027415}
      inter_leg: {phi_t_st: -0.04723857291589222, phi_il: -0.011036680605246946, phi_k_st: 0.04938917836212585, phi_k_sw: -0.15023464782908005, phi_a_st: 0.06727204711996783, dphi_il: -0.1602150811419557, bias: 0.48256647114713347}
      stance_knee: {phi_k_st: 0.034380482372893664, dphi_k_st: 0.05533851947660216, bias: 0.06916742101306406}
      swing_knee: {phi_k_sw: 0.0884015616754778, dphi_k_sw: 0.013724587926125438, bias: -0.12525573471345613}
      stance_ankle: {phi_b: -0.0267569295296289, phi_k_st: -0.00014594362065291572, phi_a_st: 0.019510854492738598, phi_a_sw: 0.12207381379373006, dphi_t_st: -0.0640158357318494, dphi_il: -0.04331634003081889, dphi_k_st: 0.027077770581906593, dphi_a_st: 0.014320411647139514, dphi_a_sw: 0.003970924056574984, bias: -0.5379747940565667}
      swing_ankle: {phi_a_sw: -0.04725587964590376, dphi_a_sw: -0.0732494496608096, bias: 0.03072863266908677}
      hip_adduction: {phi_a_st: 0.14052562581266323, dphi_a_st: -0.06404415459566704, phi_roll: -0.009965970321480028, phi_yaw: -0.13785600624878414, phi_add: 0.1039232673100502, dphi_roll: 0.1082232679598648, dphi_yaw: 0.07052751187441718, dphi_add: -0.11657187980301861, bias: 0.19866131383283536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9111597287134825, inter_leg: 1.00501462156683, stance_knee: 0.9420354135001504, swing_knee: 0.8598988957631635, stance_ankle: 1.0211240662375478, swing_ankle: 0.9934161917677481, hip_adduction: 0.9983552278646877}
    pd_gains:
      upper_body: {kp: 36.84754344009755, kd: 1.0903100110338944}
      inter_leg: {kp: 28.056948738528522, kd: 0.19860529428321644}
      stance_knee: {kp: 39.65267533420766, kd: 1.3144645306015321}
      swing_knee: {kp: 2.730868136897194, kd: 0.10187142499440892}
      stance_ankle: {kp: 34.44357629949952, kd: 0.38115288316844503}
      swing_ankle: {kp: 6.781308679640282, kd: 0.4634365614369938}
      hip_adduction: {kp: 15.542746821463822, kd: 1.0737933762378329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05456774219459798, phi_a_st: -0.1776848453063385, dphi_b: -0.04468953075738205, dphi_k_st: 0.08661351884632212, dphi_k_sw: -0.009346634958721248, dphi_a_st: 0.012046673385507594, bias: -0.47308040851589733}
      inter_leg: {phi_t_st: -0.029347788023985084, phi_il: -0.008042396333982101, phi_k_st: 0.04515446467276203, phi_k_sw: -0.15199419520496546, phi_a_st: 0.0610813980795136, dphi_il: -0.1627456097743219, bias: 0.48496324738760593}
      stance_knee: {phi_k_st: 0.03679917559887641, dphi_k_st: 0.05543799253795065, bias: 0.08130674353695334}
      swing_knee: {phi_k_sw: 0.09276125495688367, dphi_k_sw: 0.016138734188383155, bias: -0.14554579092317682}
      stance_ankle: {phi_b: -0.02542092004135616, phi_k_st: 0.011200958364261326, phi_a_st: 0.01910611925178543, phi_a_sw: 0.11421826897529185, dphi_t_st: -0.06413336174264642, dphi_il: -0.04358665479964979, dphi_k_st: -0.005893025584137786, dphi_a_st: 0.005974250863016681, dphi_a_sw: -0.005085179852120841, bias: -0.5280036541226568}
      swing_ankle: {phi_a_sw: -0.05247664726854586, dphi_a_sw: -0.06765016950425148, bias: 0.060701425706062115}
      hip_adduction: {phi_a_st: 0.15185010818536215, dphi_a_st: -0.07312124293634692, phi_roll: -0.009723106037691356, phi_yaw: -0.13583246914020702, phi_add: 0.10063387753485328, dphi_roll: 0.13505989719397438, dphi_yaw: 0.0804221695101318, dphi_add: -0.12698591097227105, bias: 0.21082669986637756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9861282234619605, inter_leg: 0.991649334493351, stance_knee: 0.942877147788801, swing_knee: 0.8495875787696381, stance_ankle: 1.0233433112643018, swing_ankle: 1.0060799688750737, hip_adduction: 0.9939710079173598}
    pd_gains:
      upper_body: {kp: 36.87233291496267, kd: 1.0883889084110623}
      inter_leg: {kp: 28.019290526428012, kd: 0.21972852818158495}
      stance_knee: {kp: 39.6237426630355, kd: 1.3196249594864289}
      swing_knee: {kp: 2.7321011152651615, kd: 0.10970249745911849}
      stance_ankle: {kp: 34.45142075755851, kd: 0.3736755703799979}
      swing_ankle: {kp: 6.791261074671267, kd: 0.44439145456998386}
      hip_adduction: {kp: 15.520710998321205, kd: 1.0146558360456186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04977556348723085, phi_a_st: -0.17224837147772873, dphi_b: -0.0318345816122657, dphi_k_st: 0.05658979286010475, dphi_k_sw: -0.012103284862702006, dphi_a_st: -0.017236699177863992, bias: -0.46758986652155393}
      inter_leg: {phi_t_st: -0.04879848665160173, phi_il: -0.02201441409633855, phi_k_st: 0.04810106042731456, phi_k_sw: -0.156533882783074, phi_a_st: 0.06932724492497352, dphi_il: -0.18137727307421103, bias: 0.5021875009720357}
      stance_knee: {phi_k_st: -0.0011784960627593995, dphi_k_st: 0.040289752560059136, bias: 0.08933036748542462}
      swing_knee: {phi_k_sw: 0.09161978894806513, dphi_k_sw: 0.03421797762361266, bias: -0.13544134184526074}
      stance_ankle: {phi_b: -0.022424556377021163, phi_k_st: 0.008642508262933613, phi_a_st: 0.04174748402954222, phi_a_sw: 0.11140645916911651, dphi_t_st: -0.0480175782805106, dphi_il: -0.020752699951996696, dphi_k_st: -0.01604191142890082, dphi_a_st: 0.01501817747504431, dphi_a_sw: 0.001879363741377621, bias: -0.5188722146448083}
      swing_ankle: {phi_a_sw: -0.03555224786502769, dphi_a_sw: -0.07111737302884293, bias: 0.06862072111148128}
      hip_adduction: {phi_a_st: 0.15789894615799502, dphi_a_st: -0.04420474577760392, phi_roll: -0.011489288728675466, phi_yaw: -0.12410102753733032, phi_add: 0.12081754154122094, dphi_roll: 0.13040521559817878, dphi_yaw: 0.08843841557636874, dphi_add: -0.11005978140272839, bias: 0.17921088617212824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9865051307115298, inter_leg: 0.9899574168415197, stance_knee: 0.9316856514207875, swing_knee: 0.8457637241552711, stance_ankle: 1.059434207974383, swing_ankle: 1.0140422901799262, hip_adduction: 0.9889250772360499}
    pd_gains:
      upper_body: {kp: 36.85416992177481, kd: 1.1081477423094535}
      inter_leg: {kp: 28.043471375580076, kd: 0.1808755276061011}
      stance_knee: {kp: 39.619798261940254, kd: 1.3207863039814682}
      swing_knee: {kp: 2.7449426317260337, kd: 0.10354817868928264}
      stance_ankle: {kp: 34.464454509962245, kd: 0.37485363016796297}
      swing_ankle: {kp: 6.784801168210947, kd: 0.4685846624714644}
      hip_adduction: {kp: 15.523605935415985, kd: 1.0415845117673608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06260708277260761, phi_a_st: -0.17970126833213687, dphi_b: -0.04466449231814761, dphi_k_st: 0.05746456080121327, dphi_k_sw: -0.009817316487247273, dphi_a_st: -0.016854681480673765, bias: -0.460486391435528}
      inter_leg: {phi_t_st: -0.06719797622707238, phi_il: -0.003955123993690211, phi_k_st: 0.04662271754181938, phi_k_sw: -0.13305467676362148, phi_a_st: 0.061258272593004925, dphi_il: -0.14864297889140177, bias: 0.5072696465741465}
      stance_knee: {phi_k_st: -0.0032253724627968917, dphi_k_st: 0.042849169771457675, bias: 0.07231830829726717}
      swing_knee: {phi_k_sw: 0.08892991424916288, dphi_k_sw: 0.008426981836920231, bias: -0.13960037130066788}
      stance_ankle: {phi_b: -0.03309005599272236, phi_k_st: 0.01574649256271995, phi_a_st: 0.014930867094047045, phi_a_sw: 0.12896176155032518, dphi_t_st: -0.03758886390804838, dphi_il: -0.04357583033152945, dphi_k_st: 0.02813045903722119, dphi_a_st: 0.0165931117978671, dphi_a_sw: 0.002564112265298804, bias: -0.5594490306845727}
      swing_ankle: {phi_a_sw: -0.055251899183827, dphi_a_sw: -0.06210401338958586, bias: 0.06827219345969289}
      hip_adduction: {phi_a_st: 0.1566626559602455, dphi_a_st: -0.03313940660452488, phi_roll: 0.009295018242216978, phi_yaw: -0.13656209336620362, phi_add: 0.10639374643302241, dphi_roll: 0.12964930434600855, dphi_yaw: 0.06100050821598011, dphi_add: -0.08794556845800665, bias: 0.17611657656824614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0134447375547417, inter_leg: 1.0264667426212677, stance_knee: 0.9780983986729199, swing_knee: 0.8245615454567461, stance_ankle: 1.0471244008576344, swing_ankle: 0.9979321119276575, hip_adduction: 1.0155077650885462}
    pd_gains:
      upper_body: {kp: 36.872290126514464, kd: 1.111755657023267}
      inter_leg: {kp: 28.01991551199663, kd: 0.21006579087535748}
      stance_knee: {kp: 39.63058760515653, kd: 1.3377656420318964}
      swing_knee: {kp: 2.761134828859612, kd: 0.10418858331880224}
      stance_ankle: {kp: 34.47252717602591, kd: 0.3952726016157738}
      swing_ankle: {kp: 6.775809320257866, kd: 0.44573031460890117}
      hip_adduction: {kp: 15.516483466449005, kd: 1.091933502107071}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03907986393029882, phi_a_st: -0.18195960633864186, dphi_b: -0.026497390145880404, dphi_k_st: 0.05704325778604271, dphi_k_sw: -0.02161521301175902, dphi_a_st: -0.005242323501509754, bias: -0.47385886985436576}
      inter_leg: {phi_t_st: -0.00032131625269688716, phi_il: -0.0005713994903778505, phi_k_st: 0.06534055590007046, phi_k_sw: -0.14689058537035893, phi_a_st: 0.06744983561293925, dphi_il: -0.13225172710379982, bias: 0.5051851208553696}
      stance_knee: {phi_k_st: 0.023809867794672618, dphi_k_st: 0.08678286797896366, bias: 0.057771046886105674}
      swing_knee: {phi_k_sw: 0.0802640080605685, dphi_k_sw: -0.03898014285085267, bias: -0.13668240677547344}
      stance_ankle: {phi_b: -0.02246823792410756, phi_k_st: 0.009174378053393356, phi_a_st: 0.028088836405674143, phi_a_sw: 0.1351877896395758, dphi_t_st: -0.06140506003061989, dphi_il: -0.05360077127611305, dphi_k_st: -0.004190772488034229, dphi_a_st: -0.0004897187098492732, dphi_a_sw: -0.004766951851731875, bias: -0.5351009760259438}
      swing_ankle: {phi_a_sw: -0.06728222615877708, dphi_a_sw: -0.04348617217047528, bias: 0.041833955783387784}
      hip_adduction: {phi_a_st: 0.1711989588887004, dphi_a_st: -0.07804068175945311, phi_roll: -0.01089976362346859, phi_yaw: -0.12724133669936266, phi_add: 0.06216920366852542, dphi_roll: 0.12315160480669718, dphi_yaw: 0.061432124696782255, dphi_add: -0.07901101243329166, bias: 0.16001312980501467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088273844425578, inter_leg: 1.0467943934965567, stance_knee: 1.0111230038338725, swing_knee: 0.8421841129196047, stance_ankle: 1.025557072516609, swing_ankle: 0.9829813199813788, hip_adduction: 1.0044400429894556}
    pd_gains:
      upper_body: {kp: 36.85820725460466, kd: 1.1070758014212863}
      inter_leg: {kp: 28.02133213511401, kd: 0.1940875483610155}
      stance_knee: {kp: 39.6393124325724, kd: 1.28793142777487}
      swing_knee: {kp: 2.743285941776387, kd: 0.119178850343884}
      stance_ankle: {kp: 34.43913934928227, kd: 0.3972316046798276}
      swing_ankle: {kp: 6.765045065927175, kd: 0.44286325581279573}
      hip_adduction: {kp: 15.540455658936061, kd: 1.0618731240707018}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06148579447426985, phi_a_st: -0.17300634616790825, dphi_b: -0.026200065496887942, dphi_k_st: 0.03331447491494428, dphi_k_sw: -0.006550467920134322, dphi_a_st: -0.020249812599305667, bias: -0.4649346139904199}
      inter_leg: {phi_t_st: -0.022292436164069486, phi_il: -0.016304086756255907, phi_k_st: 0.040879334115212496, phi_k_sw: -0.1591049878802448, phi_a_st: 0.0465205869299676, dphi_il: -0.1694581932307127, bias: 0.4828562877101938}
      stance_knee: {phi_k_st: 0.04519587537905183, dphi_k_st: 0.06007786771020211, bias: 0.07724027609401847}
      swing_knee: {phi_k_sw: 0.08529262955108095, dphi_k_sw: 0.02581570565932234, bias: -0.15289031397339717}
      stance_ankle: {phi_b: -0.031749045077135586, phi_k_st: 0.011659527703481321, phi_a_st: 0.04276883460681191, phi_a_sw: 0.13729141735987704, dphi_t_st: -0.06796354329196531, dphi_il: -0.05121940534271654, dphi_k_st: 0.030902294444771744, dphi_a_st: 0.036396379474667395, dphi_a_sw: -0.004716777668059461, bias: -0.5396497221820493}
      swing_ankle: {phi_a_sw: -0.039873345743062345, dphi_a_sw: -0.06282282807210102, bias: 0.025649049111864736}
      hip_adduction: {phi_a_st: 0.13509563612866402, dphi_a_st: -0.08116321694394574, phi_roll: 0.03209016980654748, phi_yaw: -0.12554843228141824, phi_add: 0.11974781997284226, dphi_roll: 0.12545193006014116, dphi_yaw: 0.0913397873717628, dphi_add: -0.12493793204707601, bias: 0.20485341975568988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9866215866859602, inter_leg: 0.9980012809123276, stance_knee: 0.9468266494182348, swing_knee: 0.8519825226157298, stance_ankle: 1.0334799051105945, swing_ankle: 1.0077207502497048, hip_adduction: 1.0225317161049645}
    pd_gains:
      upper_body: {kp: 36.864464826559555, kd: 1.0979630834506675}
      inter_leg: {kp: 28.047957937947682, kd: 0.21252834746864696}
      stance_knee: {kp: 39.62555759069959, kd: 1.3408732028018273}
      swing_knee: {kp: 2.7679821092240604, kd: 0.09347120040484971}
      stance_ankle: {kp: 34.44783695695641, kd: 0.38836709417042486}
      swing_ankle: {kp: 6.7751775813967, kd: 0.44244332352295584}
      hip_adduction: {kp: 15.53544491867956, kd: 1.024363321652327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0444500200076904, phi_a_st: -0.18227384718485012, dphi_b: -0.03417010658694248, dphi_k_st: 0.08122166303904683, dphi_k_sw: -0.019755942867587875, dphi_a_st: -0.018599686368092193, bias: -0.47032501056378795}
      inter_leg: {phi_t_st: -0.008385853258019911, phi_il: -0.013910187790846653, phi_k_st: 0.05556325114783139, phi_k_sw: -0.13639058053473185, phi_a_st: 0.07071280465292994, dphi_il: -0.17395659372468236, bias: 0.49140714582774314}
      stance_knee: {phi_k_st: 0.029215310463902126, dphi_k_st: 0.04662068012497662, bias: 0.05633232697631622}
      swing_knee: {phi_k_sw: 0.0966630855271242, dphi_k_sw: 0.014883345600878211, bias: -0.13430937283250402}
      stance_ankle: {phi_b: -0.022988842700921976, phi_k_st: 0.011344343519785565, phi_a_st: 0.027853188057342704, phi_a_sw: 0.12117656121242676, dphi_t_st: -0.055641753629749435, dphi_il: -0.029518900569265198, dphi_k_st: -0.02323007620795485, dphi_a_st: -0.0018414821084013766, dphi_a_sw: 0.01385588512539313, bias: -0.5329120687201135}
      swing_ankle: {phi_a_sw: -0.06273514158000261, dphi_a_sw: -0.043052588396925, bias: 0.07048702191663837}
      hip_adduction: {phi_a_st: 0.16180657091216727, dphi_a_st: -0.060551678732831835, phi_roll: -0.010921935664121234, phi_yaw: -0.11299131106446837, phi_add: 0.08484770367502226, dphi_roll: 0.13490449486402242, dphi_yaw: 0.06413900274207511, dphi_add: -0.09603126474157184, bias: 0.20460315955912892}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9955392917443946, inter_leg: 0.9908925993008638, stance_knee: 0.9239386120979594, swing_knee: 0.8465124660201351, stance_ankle: 1.0564219486263533, swing_ankle: 0.9932950165937934, hip_adduction: 0.9861701460521608}
    pd_gains:
      upper_body: {kp: 36.855518305751325, kd: 1.0989723404397922}
      inter_leg: {kp: 28.045102578115877, kd: 0.21890898744671797}
      stance_knee: {kp: 39.6186385443841, kd: 1.3270713851500369}
      swing_knee: {kp: 2.7893229316050583, kd: 0.10911765409161843}
      stance_ankle: {kp: 34.47367196961637, kd: 0.38163263591105234}
      swing_ankle: {kp: 6.788170175523637, kd: 0.431071213664974}
      hip_adduction: {kp: 15.50424921259219, kd: 1.0438543362005446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049493032150989213, phi_a_st: -0.18721267018674442, dphi_b: -0.04983557610398325, dphi_k_st: 0.05290187732334349, dphi_k_sw: -0.0070008492920432645, dphi_a_st: -0.0010635346802444498, bias: -0.45991297981496254}
      inter_leg: {phi_t_st: -0.06489314767570595, phi_il: -0.01421850639236794, phi_k_st: 0.047988060343187706, phi_k_sw: -0.14008570126741018, phi_a_st: 0.08429782482631937, dphi_il: -0.14604573291520334, bias: 0.4991746113935584}
      stance_knee: {phi_k_st: -0.005436971413231195, dphi_k_st: 0.04112115205935102, bias: 0.06676747247871226}
      swing_knee: {phi_k_sw: 0.08547216643010151, dphi_k_sw: 0.011562286978191751, bias: -0.11819915330261724}
      stance_ankle: {phi_b: -0.0308636632663627, phi_k_st: 0.0094006708824107, phi_a_st: 0.01726282086866292, phi_a_sw: 0.11457264316785075, dphi_t_st: -0.06539017822941086, dphi_il: -0.051135464128827066, dphi_k_st: -0.021242956393626795, dphi_a_st: 0.018514799435327974, dphi_a_sw: 0.0034974016084776544, bias: -0.5494691581725611}
      swing_ankle: {phi_a_sw: -0.042389523128520616, dphi_a_sw: -0.06544531225578684, bias: 0.04741179039643245}
      hip_adduction: {phi_a_st: 0.15669003013653043, dphi_a_st: -0.027699853724893406, phi_roll: 0.010413290754338068, phi_yaw: -0.137187688892959, phi_add: 0.11442974268630271, dphi_roll: 0.1164497172043213, dphi_yaw: 0.08319403095841578, dphi_add: -0.08684020393621797, bias: 0.18022737390259047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203203865014331, inter_leg: 1.0070636817945382, stance_knee: 1.0095889764028014, swing_knee: 0.8592154322721044, stance_ankle: 1.054463960979919, swing_ankle: 0.9884000469866525, hip_adduction: 1.0080811299896666}
    pd_gains:
      upper_body: {kp: 36.85111712772253, kd: 1.0834517415745912}
      inter_leg: {kp: 28.02929678095797, kd: 0.1744009942289066}
      stance_knee: {kp: 39.64978954389581, kd: 1.3229983359836772}
      swing_knee: {kp: 2.7699312758810657, kd: 0.11012801042177217}
      stance_ankle: {kp: 34.476626367609626, kd: 0.36231131456250704}
      swing_ankle: {kp: 6.783552166455998, kd: 0.4118021974850202}
      hip_adduction: {kp: 15.534942599576222, kd: 1.0666390255145681}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0629604607430629, phi_a_st: -0.18790410612599465, dphi_b: -0.04318780254391222, dphi_k_st: 0.040632509054247985, dphi_k_sw: -0.019635309499562062, dphi_a_st: -0.018864240988719243, bias: -0.4594623050418672}
      inter_leg: {phi_t_st: -0.02825397701588605, phi_il: -0.012658598851913694, phi_k_st: 0.06416325165044971, phi_k_sw: -0.1340680423810367, phi_a_st: 0.0736915862632664, dphi_il: -0.14943006060924846, bias: 0.4922734748790308}
      stance_knee: {phi_k_st: 0.02165120902236463, dphi_k_st: 0.08086226355013644, bias: 0.07365918589558552}
      swing_knee: {phi_k_sw: 0.07496333950415754, dphi_k_sw: 0.010513747532724826, bias: -0.12846913413599031}
      stance_ankle: {phi_b: -0.03801653754911918, phi_k_st: 0.003753329079110787, phi_a_st: 0.01964491830292629, phi_a_sw: 0.11208841406506391, dphi_t_st: -0.038532444745192934, dphi_il: -0.04039319229927527, dphi_k_st: -0.01713213485894817, dphi_a_st: 0.0021024676965504183, dphi_a_sw: 7.329501924972087e-05, bias: -0.5279876624034614}
      swing_ankle: {phi_a_sw: -0.08302068563366705, dphi_a_sw: -0.011783007631759766, bias: 0.04673443843212245}
      hip_adduction: {phi_a_st: 0.14788623265796252, dphi_a_st: -0.04712563242522965, phi_roll: -0.002367577848142126, phi_yaw: -0.1161859062814097, phi_add: 0.10003938183396191, dphi_roll: 0.08215604794026994, dphi_yaw: 0.07256288552890074, dphi_add: -0.08054581757235663, bias: 0.20716414130372665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.915386097420684, inter_leg: 1.0226396102083355, stance_knee: 0.9924045333838242, swing_knee: 0.871412996216616, stance_ankle: 1.0237680492654158, swing_ankle: 1.0083381576541697, hip_adduction: 1.0030822292713224}
    pd_gains:
      upper_body: {kp: 36.84562009179939, kd: 1.1356016827495603}
      inter_leg: {kp: 28.034715080721465, kd: 0.22349537743720155}
      stance_knee: {kp: 39.63970680847604, kd: 1.30993233055238}
      swing_knee: {kp: 2.732480826163048, kd: 0.11866528186222751}
      stance_ankle: {kp: 34.468614829654385, kd: 0.36821696725816927}
      swing_ankle: {kp: 6.804408264141644, kd: 0.46654607556032746}
      hip_adduction: {kp: 15.523009480500612, kd: 1.0550146269421783}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052804675281949744, phi_a_st: -0.18298616727879596, dphi_b: -0.0357498691355087, dphi_k_st: 0.0787305218974632, dphi_k_sw: -0.016860919943103903, dphi_a_st: -0.017240231494136837, bias: -0.4672341995686685}
      inter_leg: {phi_t_st: -0.028296446026271713, phi_il: 0.0042452247091148846, phi_k_st: 0.04282494972125975, phi_k_sw: -0.15681018784071343, phi_a_st: 0.05587956513890781, dphi_il: -0.15588006842027716, bias: 0.5020418113646401}
      stance_knee: {phi_k_st: -0.00516356878927764, dphi_k_st: 0.036478712923070956, bias: 0.07172800312130258}
      swing_knee: {phi_k_sw: 0.08621817403471348, dphi_k_sw: -0.017217488479388678, bias: -0.13634003194960587}
      stance_ankle: {phi_b: -0.02674724880214109, phi_k_st: 0.02579483745929145, phi_a_st: 0.026632238156960766, phi_a_sw: 0.12147952670077648, dphi_t_st: -0.04956486907331898, dphi_il: -0.05900874297859082, dphi_k_st: 0.003389449664039483, dphi_a_st: 0.012588059980078073, dphi_a_sw: 0.013561181067013796, bias: -0.5359488451329992}
      swing_ankle: {phi_a_sw: -0.0025292286168298247, dphi_a_sw: -0.035667053011287184, bias: 0.03667134147954643}
      hip_adduction: {phi_a_st: 0.1533906058824837, dphi_a_st: -0.07010518802266374, phi_roll: 0.013154756327695036, phi_yaw: -0.13240578903544045, phi_add: 0.11959086215395326, dphi_roll: 0.10115143437212132, dphi_yaw: 0.09516187262732448, dphi_add: -0.11175494950754418, bias: 0.19918883514003138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9162356316658324, inter_leg: 1.0138285622796988, stance_knee: 1.01171398906413, swing_knee: 0.858777857077774, stance_ankle: 1.037426646972823, swing_ankle: 1.033155087305161, hip_adduction: 1.0020984394196037}
    pd_gains:
      upper_body: {kp: 36.87086559264377, kd: 1.1070708763262174}
      inter_leg: {kp: 28.039706449114785, kd: 0.20301039170853938}
      stance_knee: {kp: 39.63386413057087, kd: 1.3174951307423768}
      swing_knee: {kp: 2.7278391624884963, kd: 0.09989353694753796}
      stance_ankle: {kp: 34.445861945596604, kd: 0.37695436720877534}
      swing_ankle: {kp: 6.773493550459211, kd: 0.454015809484157}
      hip_adduction: {kp: 15.534339607700938, kd: 1.0733861098427682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05367417660501868, phi_a_st: -0.18754230780410489, dphi_b: -0.04882636270894938, dphi_k_st: 0.08647774584917564, dphi_k_sw: -0.012700866131383796, dphi_a_st: -0.0011532028732286724, bias: -0.469990823530616}
      inter_leg: {phi_t_st: -0.05315395877876813, phi_il: 0.023326875003558234, phi_k_st: 0.05584425619318428, phi_k_sw: -0.13907583550406022, phi_a_st: 0.05423996417488711, dphi_il: -0.16035212073185334, bias: 0.4801632494955045}
      stance_knee: {phi_k_st: -0.0076479289136246135, dphi_k_st: 0.07559854519044495, bias: 0.07608995041607049}
      swing_knee: {phi_k_sw: 0.08648276496052465, dphi_k_sw: 0.015244441768506617, bias: -0.1324158293514122}
      stance_ankle: {phi_b: -0.03141070202247757, phi_k_st: 0.020876319839136136, phi_a_st: 0.03283269157942318, phi_a_sw: 0.11122752299583534, dphi_t_st: -0.040056975177527654, dphi_il: -0.03838555573084378, dphi_k_st: 0.029930004669787, dphi_a_st: 0.0024864039300967777, dphi_a_sw: -0.0034295439477222576, bias: -0.5362316872778627}
      swing_ankle: {phi_a_sw: -0.04875680218445154, dphi_a_sw: -0.035072311449211316, bias: 0.07342579821562673}
      hip_adduction: {phi_a_st: 0.14030514555095633, dphi_a_st: -0.0717449579135911, phi_roll: -0.004518920369002761, phi_yaw: -0.14445993274987093, phi_add: 0.1101521180365373, dphi_roll: 0.109522558929431, dphi_yaw: 0.05713065218567946, dphi_add: -0.09297960078008344, bias: 0.22020472392086593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9987539522736375, inter_leg: 1.0172600118416277, stance_knee: 1.0162949635127543, swing_knee: 0.8606627304759312, stance_ankle: 1.037685789039189, swing_ankle: 0.980052160055531, hip_adduction: 1.0149496380779455}
    pd_gains:
      upper_body: {kp: 36.87286659854861, kd: 1.1120259000810115}
      inter_leg: {kp: 28.04480476921696, kd: 0.17636105816113698}
      stance_knee: {kp: 39.633110101785554, kd: 1.317327619666236}
      swing_knee: {kp: 2.782381038888994, kd: 0.10622593418599441}
      stance_ankle: {kp: 34.444024679762904, kd: 0.3702519857095011}
      swing_ankle: {kp: 6.7786336417846, kd: 0.4358818293696027}
      hip_adduction: {kp: 15.526865771993114, kd: 1.0324646601536358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04417801394598517, phi_a_st: -0.1920562224328734, dphi_b: -0.04729780944504665, dphi_k_st: 0.037396806272619966, dphi_k_sw: -0.00787299860020509, dphi_a_st: -0.018354934710770255, bias: -0.46003465311541014}
      inter_leg: {phi_t_st: -0.05402859974419913, phi_il: 0.01908379392206596, phi_k_st: 0.05507213422380881, phi_k_sw: -0.13519456212124314, phi_a_st: 0.06379428047366777, dphi_il: -0.171442122069501, bias: 0.48648366526457204}
      stance_knee: {phi_k_st: -0.02226698422630336, dphi_k_st: 0.08641383829530035, bias: 0.08055716786657371}
      swing_knee: {phi_k_sw: 0.08622486324658866, dphi_k_sw: 0.013861878523705864, bias: -0.13618165274318064}
      stance_ankle: {phi_b: -0.03369527396759047, phi_k_st: 0.011695984594310817, phi_a_st: 0.03484378139583086, phi_a_sw: 0.11083974335197021, dphi_t_st: -0.03978206488845532, dphi_il: -0.040518907367354605, dphi_k_st: 0.02977842663542271, dphi_a_st: -0.003659848177799081, dphi_a_sw: -0.017756865678029046, bias: -0.5311252660324194}
      swing_ankle: {phi_a_sw: -0.048785333812455485, dphi_a_sw: -0.035709432870541756, bias: 0.07506861610317246}
      hip_adduction: {phi_a_st: 0.15715436446922312, dphi_a_st: -0.03422170446335043, phi_roll: -0.002297219345421536, phi_yaw: -0.13894623469012463, phi_add: 0.09628111550806055, dphi_roll: 0.14652302062037798, dphi_yaw: 0.06141411484365276, dphi_add: -0.09326929518928097, bias: 0.21285930607774722}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194454106093326, inter_leg: 1.0095387452495705, stance_knee: 0.9794953167135674, swing_knee: 0.8571710595051272, stance_ankle: 1.026274246356289, swing_ankle: 1.0101800482621004, hip_adduction: 1.0013230636215802}
    pd_gains:
      upper_body: {kp: 36.840851016297165, kd: 1.1317960278821009}
      inter_leg: {kp: 28.03130898166544, kd: 0.20905191178901075}
      stance_knee: {kp: 39.616839351684014, kd: 1.3195966232799061}
      swing_knee: {kp: 2.731983304086938, kd: 0.11362427220662039}
      stance_ankle: {kp: 34.476957884916935, kd: 0.43823435495785057}
      swing_ankle: {kp: 6.7909471383149205, kd: 0.45368928340262993}
      hip_adduction: {kp: 15.546495135804035, kd: 1.064657742050749}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055125557849248524, phi_a_st: -0.1872140893844044, dphi_b: -0.04145780052327131, dphi_k_st: 0.1085071720049738, dphi_k_sw: 0.008852201860107396, dphi_a_st: -0.021114605045661365, bias: -0.47404897677010316}
      inter_leg: {phi_t_st: -0.0548839424919083, phi_il: -0.02746598986375003, phi_k_st: 0.055643670755709515, phi_k_sw: -0.1569664220473484, phi_a_st: 0.06991889281306413, dphi_il: -0.1558873788401985, bias: 0.4992816231904103}
      stance_knee: {phi_k_st: -0.011206948407307396, dphi_k_st: 0.0788384172959252, bias: 0.09766664988540795}
      swing_knee: {phi_k_sw: 0.09002330869418225, dphi_k_sw: 0.03329466256631232, bias: -0.13040681081047156}
      stance_ankle: {phi_b: -0.035188829674726974, phi_k_st: 0.02416088299896552, phi_a_st: 0.08683119055240765, phi_a_sw: 0.11203382164050384, dphi_t_st: -0.08312042391321232, dphi_il: -0.05508213384938808, dphi_k_st: -0.001400573909700749, dphi_a_st: 0.03561749139155464, dphi_a_sw: 0.012701295877200414, bias: -0.529692703195666}
      swing_ankle: {phi_a_sw: -0.011090130654064483, dphi_a_sw: -0.03094718355960865, bias: 0.06840310899803106}
      hip_adduction: {phi_a_st: 0.16534708514550941, dphi_a_st: -0.07292621317879507, phi_roll: 0.023764716937736106, phi_yaw: -0.1258381631848584, phi_add: 0.1076385183685344, dphi_roll: 0.10843492253461567, dphi_yaw: 0.06731769219060935, dphi_add: -0.08046978304614236, bias: 0.2046252361872428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360623960332526, inter_leg: 1.0237186235909286, stance_knee: 1.006304550453703, swing_knee: 0.8718959497564603, stance_ankle: 1.0112859223118569, swing_ankle: 1.0324049632039496, hip_adduction: 1.0100544639204831}
    pd_gains:
      upper_body: {kp: 36.859675289195735, kd: 1.104388174627033}
      inter_leg: {kp: 28.052959859034466, kd: 0.19413528171817082}
      stance_knee: {kp: 39.620080175025436, kd: 1.3214128165222727}
      swing_knee: {kp: 2.7330497414702406, kd: 0.11169454041672115}
      stance_ankle: {kp: 34.472318670432834, kd: 0.44444840048011824}
      swing_ankle: {kp: 6.792087300517601, kd: 0.4402303188130342}
      hip_adduction: {kp: 15.552816086571319, kd: 1.0834524724786754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04355109544027244, phi_a_st: -0.17414793976442403, dphi_b: -0.04001078581219151, dphi_k_st: 0.0939040864437161, dphi_k_sw: -0.004134738041197605, dphi_a_st: -0.017331712271568413, bias: -0.4700765872342773}
      inter_leg: {phi_t_st: -0.05158098476652325, phi_il: -0.015881845073637955, phi_k_st: 0.04859958744035551, phi_k_sw: -0.16125952588923062, phi_a_st: 0.06440901377788538, dphi_il: -0.15200354261176782, bias: 0.5000766582253399}
      stance_knee: {phi_k_st: 0.024356519874095428, dphi_k_st: 0.03868320754482013, bias: 0.09250365663471845}
      swing_knee: {phi_k_sw: 0.07992683482586428, dphi_k_sw: 0.0301865436209483, bias: -0.13356079606180674}
      stance_ankle: {phi_b: -0.02943650522654279, phi_k_st: 0.02508371961262535, phi_a_st: 0.08775177102219085, phi_a_sw: 0.11265733436416255, dphi_t_st: -0.049097136818045194, dphi_il: -0.03165906028792953, dphi_k_st: -0.0178244115253748, dphi_a_st: 0.01540357028565426, dphi_a_sw: 0.007335407560089557, bias: -0.5298311566374895}
      swing_ankle: {phi_a_sw: -0.08261752777651579, dphi_a_sw: -0.06730998892040921, bias: 0.045176073834557406}
      hip_adduction: {phi_a_st: 0.14064603660192845, dphi_a_st: -0.04048928298635622, phi_roll: 0.02559665772393176, phi_yaw: -0.12162758191475741, phi_add: 0.12129633409490657, dphi_roll: 0.11076165411294618, dphi_yaw: 0.10060083377192777, dphi_add: -0.12466745217481509, bias: 0.2057477979347845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344887239671751, inter_leg: 1.041281587864647, stance_knee: 1.0061692255248254, swing_knee: 0.8511250424974058, stance_ankle: 1.0103139088378776, swing_ankle: 0.9817543041230105, hip_adduction: 0.9992173758233771}
    pd_gains:
      upper_body: {kp: 36.854949152966334, kd: 1.1088738053485931}
      inter_leg: {kp: 28.03143982997043, kd: 0.18891279733525196}
      stance_knee: {kp: 39.64075456790914, kd: 1.2886339839151497}
      swing_knee: {kp: 2.738507050927194, kd: 0.10232665320916982}
      stance_ankle: {kp: 34.44363579000691, kd: 0.3843046693009177}
      swing_ankle: {kp: 6.798390031603617, kd: 0.4312490169591053}
      hip_adduction: {kp: 15.526937499481644, kd: 1.0428157206740045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05151476627141051, phi_a_st: -0.18842183235278498, dphi_b: -0.03735017248105327, dphi_k_st: 0.037518308445220284, dphi_k_sw: -0.006073756911231362, dphi_a_st: -0.015157026687166432, bias: -0.4645351168563787}
      inter_leg: {phi_t_st: -0.02096470945165691, phi_il: -0.001899125374531327, phi_k_st: 0.038179510089410604, phi_k_sw: -0.15053816380747803, phi_a_st: 0.05557648045909643, dphi_il: -0.16641562032327292, bias: 0.5091605493901139}
      stance_knee: {phi_k_st: -0.004491429133282607, dphi_k_st: 0.05784346748163386, bias: 0.06640599889952685}
      swing_knee: {phi_k_sw: 0.10301557702743072, dphi_k_sw: -0.02186222436330103, bias: -0.12704335145623458}
      stance_ankle: {phi_b: -0.04545606438662966, phi_k_st: 0.008667925708409126, phi_a_st: 0.020494755578909105, phi_a_sw: 0.12424897047388771, dphi_t_st: -0.07190899411710959, dphi_il: -0.04751510035173499, dphi_k_st: -0.013305820048733692, dphi_a_st: 0.015727549790025528, dphi_a_sw: -0.005834472758043317, bias: -0.5268471902865909}
      swing_ankle: {phi_a_sw: -0.033288240708018724, dphi_a_sw: -0.0605981930230329, bias: 0.01771176380120142}
      hip_adduction: {phi_a_st: 0.15235392563737316, dphi_a_st: -0.03165147232629261, phi_roll: -0.010082713236783164, phi_yaw: -0.1191002983151931, phi_add: 0.08370522728927711, dphi_roll: 0.12557506521212825, dphi_yaw: 0.08858376714490299, dphi_add: -0.07721473758438736, bias: 0.2015719652904375}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273034417396472, inter_leg: 1.0240509333179617, stance_knee: 1.0095520016636736, swing_knee: 0.8674131155979719, stance_ankle: 1.02302725069492, swing_ankle: 1.0022756859205986, hip_adduction: 0.9984138254862559}
    pd_gains:
      upper_body: {kp: 36.84327439598345, kd: 1.1017871078981576}
      inter_leg: {kp: 28.037205306789392, kd: 0.2117013275079584}
      stance_knee: {kp: 39.61026622239996, kd: 1.3103851535626467}
      swing_knee: {kp: 2.733001238070806, kd: 0.10091220802204234}
      stance_ankle: {kp: 34.48082953811066, kd: 0.45287877944607285}
      swing_ankle: {kp: 6.782536945126313, kd: 0.44568878625570885}
      hip_adduction: {kp: 15.536745871473522, kd: 1.0626188179012792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07244341905763774, phi_a_st: -0.18686221032849643, dphi_b: -0.04899610853390146, dphi_k_st: 0.1094279400628332, dphi_k_sw: -0.010905583720590164, dphi_a_st: -0.011614109615870548, bias: -0.469484431447176}
      inter_leg: {phi_t_st: -0.05085558909169747, phi_il: -0.026638716414144545, phi_k_st: 0.061473564783188286, phi_k_sw: -0.16266982732888247, phi_a_st: 0.05089239629812895, dphi_il: -0.1569288785916173, bias: 0.49760322624556086}
      stance_knee: {phi_k_st: 0.04175018986032765, dphi_k_st: 0.05406066587364963, bias: 0.08442808299780369}
      swing_knee: {phi_k_sw: 0.07452282438163815, dphi_k_sw: 0.019400475657729455, bias: -0.14094559197410086}
      stance_ankle: {phi_b: -0.021034080976253526, phi_k_st: 0.036175199766927346, phi_a_st: 0.07546588865077909, phi_a_sw: 0.13155303793707182, dphi_t_st: -0.06531517148453307, dphi_il: -0.05361709735483222, dphi_k_st: 0.03356615686809145, dphi_a_st: 0.041818840317185024, dphi_a_sw: 0.002502027387513613, bias: -0.5370393477750479}
      swing_ankle: {phi_a_sw: -0.0031960024898188095, dphi_a_sw: -0.07625264558108932, bias: 0.03417574492763017}
      hip_adduction: {phi_a_st: 0.1316206538095668, dphi_a_st: -0.04256312619871528, phi_roll: 0.014451215947013563, phi_yaw: -0.1331646051189777, phi_add: 0.11965910601499012, dphi_roll: 0.12467595959092978, dphi_yaw: 0.08528730013291846, dphi_add: -0.12275633740403395, bias: 0.18842365714063017}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9004814168333195, inter_leg: 1.0412331714966485, stance_knee: 1.0088553913811105, swing_knee: 0.8455175513016032, stance_ankle: 1.0059861060278337, swing_ankle: 1.0308736685198525, hip_adduction: 1.004946544862935}
    pd_gains:
      upper_body: {kp: 36.85149133878654, kd: 1.1160338326121833}
      inter_leg: {kp: 28.026148745199755, kd: 0.19396494690761382}
      stance_knee: {kp: 39.6371059960512, kd: 1.2965964625614483}
      swing_knee: {kp: 2.7245154211139435, kd: 0.11934131533719874}
      stance_ankle: {kp: 34.4366865660947, kd: 0.4509225372609293}
      swing_ankle: {kp: 6.802671631691364, kd: 0.4353432655358945}
      hip_adduction: {kp: 15.528121849050457, kd: 1.0369442775172588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05770578463398283, phi_a_st: -0.1760193746897401, dphi_b: -0.03010636215750659, dphi_k_st: 0.03925497286383677, dphi_k_sw: -0.010450134959530418, dphi_a_st: -0.01664983694630602, bias: -0.46342624999336024}
      inter_leg: {phi_t_st: -0.03087275096282918, phi_il: -0.018612513687624736, phi_k_st: 0.05327845350068588, phi_k_sw: -0.1338184521253784, phi_a_st: 0.05835957914733895, dphi_il: -0.16636708006407855, bias: 0.4694391760048199}
      stance_knee: {phi_k_st: 0.0022675685922639945, dphi_k_st: 0.05384357868070074, bias: 0.06706541155305684}
      swing_knee: {phi_k_sw: 0.08536920101307918, dphi_k_sw: 0.017191439422716993, bias: -0.14306643575763056}
      stance_ankle: {phi_b: -0.033381486202273596, phi_k_st: 0.015068751116800538, phi_a_st: 0.04523511077675737, phi_a_sw: 0.1368967469576083, dphi_t_st: -0.06381862622355429, dphi_il: -0.044493417490929166, dphi_k_st: 0.03590493125458146, dphi_a_st: 0.03244118854119808, dphi_a_sw: -0.009743178496108796, bias: -0.5387302876162754}
      swing_ankle: {phi_a_sw: -0.02420425551846894, dphi_a_sw: -0.0681587908573207, bias: 0.04038335350993476}
      hip_adduction: {phi_a_st: 0.13651328518155134, dphi_a_st: -0.028625424748446364, phi_roll: 0.005717994018780887, phi_yaw: -0.13700537655242206, phi_add: 0.09560241484206483, dphi_roll: 0.11317861219670856, dphi_yaw: 0.09387725772085351, dphi_add: -0.08615232524798946, bias: 0.19581150905494638}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9881778512443941, inter_leg: 1.0229083628340834, stance_knee: 1.004829682384312, swing_knee: 0.8547949129572219, stance_ankle: 1.0191539480658942, swing_ankle: 0.992283631490109, hip_adduction: 0.9944047317049997}
    pd_gains:
      upper_body: {kp: 36.86634039201481, kd: 1.1069908543932647}
      inter_leg: {kp: 28.05523636735262, kd: 0.19729740968974452}
      stance_knee: {kp: 39.63026519656057, kd: 1.310710056323205}
      swing_knee: {kp: 2.775331017453496, kd: 0.10835667934136949}
      stance_ankle: {kp: 34.47389679494917, kd: 0.3646396803994579}
      swing_ankle: {kp: 6.796186100778827, kd: 0.4460773833590166}
      hip_adduction: {kp: 15.539045416155094, kd: 1.0449368652763025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04873252174014067, phi_a_st: -0.1711267464450862, dphi_b: -0.044505846037446624, dphi_k_st: 0.0764549175560245, dphi_k_sw: -0.0077831554660678665, dphi_a_st: -0.015519568071930046, bias: -0.47588562575448107}
      inter_leg: {phi_t_st: -0.047975006774205325, phi_il: -0.011038063261139132, phi_k_st: 0.05121442176118098, phi_k_sw: -0.15545709475152222, phi_a_st: 0.05793925661113967, dphi_il: -0.13740165362519774, bias: 0.4926701165825403}
      stance_knee: {phi_k_st: 0.03027392061090641, dphi_k_st: 0.07669201238058156, bias: 0.07630052138269187}
      swing_knee: {phi_k_sw: 0.08376435416752297, dphi_k_sw: 0.010513747532724826, bias: -0.14165934445069214}
      stance_ankle: {phi_b: -0.03998474561304622, phi_k_st: 0.019066963499155223, phi_a_st: 0.07422295994852636, phi_a_sw: 0.11802109110339132, dphi_t_st: -0.043435148640319284, dphi_il: -0.03287406755662177, dphi_k_st: -0.010424011880841839, dphi_a_st: 0.007728949584414732, dphi_a_sw: 0.0023373106866785877, bias: -0.5250619251575979}
      swing_ankle: {phi_a_sw: -0.08432558073003246, dphi_a_sw: -0.004024925145988999, bias: 0.06981321463526362}
      hip_adduction: {phi_a_st: 0.1392278947791601, dphi_a_st: -0.07032296553447105, phi_roll: 0.02895545082376231, phi_yaw: -0.13457491638926491, phi_add: 0.07719871747305984, dphi_roll: 0.13236561892500293, dphi_yaw: 0.06969311835093299, dphi_add: -0.07995641013657971, bias: 0.2063162826594097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9971752731426071, inter_leg: 1.0145588543591257, stance_knee: 1.0052355700762905, swing_knee: 0.8639093020375317, stance_ankle: 1.0371577787970547, swing_ankle: 0.9679535675072567, hip_adduction: 0.9936254116904826}
    pd_gains:
      upper_body: {kp: 36.87388725438453, kd: 1.1048759860333321}
      inter_leg: {kp: 28.03440431515654, kd: 0.1749884232993445}
      stance_knee: {kp: 39.6357479133906, kd: 1.3244565420224756}
      swing_knee: {kp: 2.779447239696745, kd: 0.10642293095518224}
      stance_ankle: {kp: 34.43692373755723, kd: 0.37502537209381687}
      swing_ankle: {kp: 6.781173072453676, kd: 0.44746547209773485}
      hip_adduction: {kp: 15.534123988324334, kd: 1.038053534730642}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05454407613704593, phi_a_st: -0.19297979272314592, dphi_b: -0.048161493103274826, dphi_k_st: 0.04305585205401433, dphi_k_sw: -0.015426088200313206, dphi_a_st: -0.022757816669950207, bias: -0.4672984175362577}
      inter_leg: {phi_t_st: -0.051280749352854156, phi_il: 0.025185101799803367, phi_k_st: 0.053979745203088444, phi_k_sw: -0.14470496314867665, phi_a_st: 0.0594071290694232, dphi_il: -0.160717867548823, bias: 0.48471376589710014}
      stance_knee: {phi_k_st: -0.013020371793051044, dphi_k_st: 0.07859421787579324, bias: 0.07959130502120822}
      swing_knee: {phi_k_sw: 0.08289550730469163, dphi_k_sw: 0.014009064234973287, bias: -0.12729042748628722}
      stance_ankle: {phi_b: -0.028829801582191707, phi_k_st: 0.01980571313823522, phi_a_st: 0.04026579590351702, phi_a_sw: 0.11154000509521797, dphi_t_st: -0.03818200209034857, dphi_il: -0.028856985973443328, dphi_k_st: 0.023068891312110894, dphi_a_st: 0.008789466976192302, dphi_a_sw: -0.01144232968568712, bias: -0.5335057114890464}
      swing_ankle: {phi_a_sw: -0.05276435945384855, dphi_a_sw: -0.029698949779736236, bias: 0.0701193197484288}
      hip_adduction: {phi_a_st: 0.1595599541918015, dphi_a_st: -0.03186882511539933, phi_roll: 0.0037326475361316707, phi_yaw: -0.1461787164561397, phi_add: 0.11173274560243178, dphi_roll: 0.14317314573797846, dphi_yaw: 0.051297083898738986, dphi_add: -0.08901939879912898, bias: 0.2249503654729758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.008553001563097, inter_leg: 1.0105033267288677, stance_knee: 0.9743951463823352, swing_knee: 0.8565167945233254, stance_ankle: 1.0206304310121352, swing_ankle: 0.9772741920639948, hip_adduction: 1.0048854803054739}
    pd_gains:
      upper_body: {kp: 36.85560193176466, kd: 1.1080649474608966}
      inter_leg: {kp: 28.023762436442414, kd: 0.17066053556508848}
      stance_knee: {kp: 39.647292475665765, kd: 1.3367331544583998}
      swing_knee: {kp: 2.781135178712153, kd: 0.10689915672074252}
      stance_ankle: {kp: 34.46823308415506, kd: 0.3907308186487273}
      swing_ankle: {kp: 6.811760383654012, kd: 0.43995402944019607}
      hip_adduction: {kp: 15.539233157550163, kd: 1.053172894342269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05525248102564524, phi_a_st: -0.1976126886558601, dphi_b: -0.04430845911626594, dphi_k_st: 0.05905618446004911, dphi_k_sw: -0.0037233285773224985, dphi_a_st: -0.02195512194239855, bias: -0.4429339391417543}
      inter_leg: {phi_t_st: -0.02541091574021872, phi_il: 0.02396845149714512, phi_k_st: 0.05280710892939049, phi_k_sw: -0.14254490030565167, phi_a_st: 0.05363077833315015, dphi_il: -0.12868409796519453, bias: 0.4763725922343485}
      stance_knee: {phi_k_st: 0.004775727706899092, dphi_k_st: 0.06814796967670943, bias: 0.08181027788792765}
      swing_knee: {phi_k_sw: 0.07783675684106194, dphi_k_sw: -0.014796858671318306, bias: -0.13018635241639873}
      stance_ankle: {phi_b: -0.03493363539551358, phi_k_st: 0.021287817036843817, phi_a_st: 0.027679061155505166, phi_a_sw: 0.12415191500276558, dphi_t_st: -0.039828011630670894, dphi_il: -0.021863852900378847, dphi_k_st: 0.043296822366086896, dphi_a_st: 0.005198429063897134, dphi_a_sw: -0.011884847373211348, bias: -0.5429788337023486}
      swing_ankle: {phi_a_sw: -0.06996890223898591, dphi_a_sw: -0.039906126637386546, bias: 0.04854637946206306}
      hip_adduction: {phi_a_st: 0.1534522371762384, dphi_a_st: -0.047711671286648716, phi_roll: -0.006300977599292947, phi_yaw: -0.14929911520441405, phi_add: 0.11537065855316618, dphi_roll: 0.11415711352892, dphi_yaw: 0.05923302350017348, dphi_add: -0.07574340976669848, bias: 0.20347069647149882}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457001618977102, inter_leg: 1.0896828882399214, stance_knee: 0.991399500710642, swing_knee: 0.858777857077774, stance_ankle: 1.0246296652107079, swing_ankle: 1.0026375751362222, hip_adduction: 1.0020984394196037}
    pd_gains:
      upper_body: {kp: 36.84873780208207, kd: 1.1070708763262174}
      inter_leg: {kp: 28.035570412358055, kd: 0.20301039170853938}
      stance_knee: {kp: 39.64219372451713, kd: 1.3174951307423768}
      swing_knee: {kp: 2.7278391624884963, kd: 0.11936903055499617}
      stance_ankle: {kp: 34.47052473628226, kd: 0.45336564089036663}
      swing_ankle: {kp: 6.788353109342558, kd: 0.40893615665317085}
      hip_adduction: {kp: 15.5361914812965, kd: 1.0514774961666442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054679723101144856, phi_a_st: -0.1943294129331121, dphi_b: -0.028155628336667078, dphi_k_st: 0.06376990324081588, dphi_k_sw: -0.012700866131383796, dphi_a_st: -0.012119645740574022, bias: -0.45403651991759997}
      inter_leg: {phi_t_st: -0.04843327934041921, phi_il: -0.007940468189824707, phi_k_st: 0.051367974130489616, phi_k_sw: -0.14335544404193212, phi_a_st: 0.052452406951189905, dphi_il: -0.1303891688257291, bias: 0.4866730744989594}
      stance_knee: {phi_k_st: 0.03967709193328159, dphi_k_st: 0.055477858194318705, bias: 0.07238769336681858}
      swing_knee: {phi_k_sw: 0.0823027349220012, dphi_k_sw: 0.017284108030046832, bias: -0.14124253894431765}
      stance_ankle: {phi_b: -0.026131663010054356, phi_k_st: 0.009630582028269424, phi_a_st: 0.031001003003884482, phi_a_sw: 0.115252856065744, dphi_t_st: -0.07446767438141917, dphi_il: -0.02690229711190464, dphi_k_st: -0.014371877550860517, dphi_a_st: 0.013794642982731298, dphi_a_sw: -0.0034295439477222576, bias: -0.555690455698049}
      swing_ankle: {phi_a_sw: -0.0844323098896705, dphi_a_sw: -0.06815285221113992, bias: 0.039362748376322004}
      hip_adduction: {phi_a_st: 0.14030514555095633, dphi_a_st: -0.0717449579135911, phi_roll: -0.006584345616701874, phi_yaw: -0.13263932744637896, phi_add: 0.1101521180365373, dphi_roll: 0.109522558929431, dphi_yaw: 0.07183042210281376, dphi_add: -0.08665912019466826, bias: 0.21170037822831445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9198895801936786, inter_leg: 1.0363977666959896, stance_knee: 1.0073906207276986, swing_knee: 0.8487021512049183, stance_ankle: 1.0261266112553706, swing_ankle: 1.008841692518133, hip_adduction: 1.0062411199524444}
    pd_gains:
      upper_body: {kp: 36.8809200880761, kd: 1.1053321240498093}
      inter_leg: {kp: 28.04793060974125, kd: 0.1723849176130171}
      stance_knee: {kp: 39.647993794422334, kd: 1.3111535934793175}
      swing_knee: {kp: 2.7639063015720025, kd: 0.12260098403103976}
      stance_ankle: {kp: 34.465698771009336, kd: 0.3596772743663422}
      swing_ankle: {kp: 6.779867864741415, kd: 0.4370440609248647}
      hip_adduction: {kp: 15.531915890608609, kd: 1.031745465323871}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048792599017725945, phi_a_st: -0.18588254442042307, dphi_b: -0.05231044093620289, dphi_k_st: 0.0805639958687727, dphi_k_sw: -0.012059250047757396, dphi_a_st: -0.0058302524884313485, bias: -0.4682184053613345}
      inter_leg: {phi_t_st: -0.06511215014387443, phi_il: -0.01547376057469753, phi_k_st: 0.04398130059463854, phi_k_sw: -0.1482844628124444, phi_a_st: 0.06344245918189229, dphi_il: -0.16240114381810578, bias: 0.5043220706590473}
      stance_knee: {phi_k_st: 0.010119653809103527, dphi_k_st: 0.04510514351384724, bias: 0.07679396329788543}
      swing_knee: {phi_k_sw: 0.08392870732875665, dphi_k_sw: -0.020511442083538875, bias: -0.14552763942166239}
      stance_ankle: {phi_b: -0.023877386629096917, phi_k_st: 0.017624277753338344, phi_a_st: 0.006186243129298579, phi_a_sw: 0.13097272766917348, dphi_t_st: -0.04486005010242644, dphi_il: -0.03708356539493968, dphi_k_st: 0.009319079966491742, dphi_a_st: -0.001445861455749911, dphi_a_sw: 0.00023932848249994716, bias: -0.5447771027486106}
      swing_ankle: {phi_a_sw: -0.07624978234942231, dphi_a_sw: -0.009606777642346333, bias: 0.016838896975558418}
      hip_adduction: {phi_a_st: 0.13677357661794617, dphi_a_st: -0.056283486698809435, phi_roll: -0.007324491254049666, phi_yaw: -0.11881234889925872, phi_add: 0.09738912655740183, dphi_roll: 0.12483769128708735, dphi_yaw: 0.06918915127788777, dphi_add: -0.051432931208620324, bias: 0.20605317751581784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257885489851589, inter_leg: 1.0353753377337016, stance_knee: 0.9882075781272647, swing_knee: 0.8465937199258801, stance_ankle: 1.0253227489834813, swing_ankle: 0.9949023311195936, hip_adduction: 0.9854530577847902}
    pd_gains:
      upper_body: {kp: 36.871784642480485, kd: 1.0995666452143413}
      inter_leg: {kp: 28.031367609773362, kd: 0.20717181183455538}
      stance_knee: {kp: 39.63708520041369, kd: 1.3457847856992418}
      swing_knee: {kp: 2.7568729410516606, kd: 0.11801671130005487}
      stance_ankle: {kp: 34.43080807952066, kd: 0.370951597481692}
      swing_ankle: {kp: 6.800202693990781, kd: 0.4333034331561416}
      hip_adduction: {kp: 15.527842972511836, kd: 1.04502289889233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05448883060389432, phi_a_st: -0.1823578105469444, dphi_b: -0.06768945731683032, dphi_k_st: 0.10337534278716891, dphi_k_sw: -0.011947757078634574, dphi_a_st: -0.008665858712384282, bias: -0.4611189699140866}
      inter_leg: {phi_t_st: -0.022569220566734396, phi_il: -0.0036163173041677907, phi_k_st: 0.044086339922614154, phi_k_sw: -0.14144346946701178, phi_a_st: 0.08655115258822535, dphi_il: -0.16013287135205673, bias: 0.498980176503116}
      stance_knee: {phi_k_st: 0.020918734118313284, dphi_k_st: 0.03376631286355821, bias: 0.07011847012985868}
      swing_knee: {phi_k_sw: 0.09511172278190863, dphi_k_sw: 0.0238795553778698, bias: -0.12869462480418237}
      stance_ankle: {phi_b: -0.05749102997489576, phi_k_st: 0.00829058726658319, phi_a_st: 0.024035795646842564, phi_a_sw: 0.09676030053439322, dphi_t_st: -0.0589011306939739, dphi_il: -0.04976401099971749, dphi_k_st: -0.01791857588804207, dphi_a_st: 0.017099910616353648, dphi_a_sw: 0.00035016704126033214, bias: -0.5432993307460676}
      swing_ankle: {phi_a_sw: -0.04332942741428729, dphi_a_sw: -0.002201961464473942, bias: 0.05853942743670311}
      hip_adduction: {phi_a_st: 0.14892399308923215, dphi_a_st: -0.047421596995520406, phi_roll: -0.01514878962361265, phi_yaw: -0.12056578409836488, phi_add: 0.10811646463909161, dphi_roll: 0.12837048587336913, dphi_yaw: 0.09396817550467491, dphi_add: -0.0837762039213559, bias: 0.1743229649344873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224243157892784, inter_leg: 1.0007450430893017, stance_knee: 1.010385630438352, swing_knee: 0.8537834486108693, stance_ankle: 1.0078901711864237, swing_ankle: 0.9963519479528987, hip_adduction: 1.010162357747303}
    pd_gains:
      upper_body: {kp: 36.87087753276488, kd: 1.101841032612333}
      inter_leg: {kp: 28.02828844590169, kd: 0.20326581693231144}
      stance_knee: {kp: 39.64034378413178, kd: 1.2911812457028355}
      swing_knee: {kp: 2.7790007111123844, kd: 0.11637376491865994}
      stance_ankle: {kp: 34.435450926835344, kd: 0.39155913312702845}
      swing_ankle: {kp: 6.785175977569986, kd: 0.43303909292862836}
      hip_adduction: {kp: 15.52982352052903, kd: 1.0391850906149949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06263438441420423, phi_a_st: -0.19302839510479464, dphi_b: -0.03536660989843906, dphi_k_st: 0.06174245139703617, dphi_k_sw: -0.019695186141972878, dphi_a_st: -0.018071963599496647, bias: -0.45802662424046275}
      inter_leg: {phi_t_st: -0.03684692626573048, phi_il: -0.005175777857532219, phi_k_st: 0.04453967556518238, phi_k_sw: -0.1429833468125775, phi_a_st: 0.0572143760190869, dphi_il: -0.16659818420852665, bias: 0.48855325570271607}
      stance_knee: {phi_k_st: 0.0024195931276521296, dphi_k_st: 0.03100620876172533, bias: 0.060929120805858904}
      swing_knee: {phi_k_sw: 0.10273555648302914, dphi_k_sw: 0.00934668986387117, bias: -0.14222092347856402}
      stance_ankle: {phi_b: -0.05854013875179942, phi_k_st: 0.00947768630046509, phi_a_st: 0.015999279786292467, phi_a_sw: 0.12204495670588322, dphi_t_st: -0.06701345006095473, dphi_il: -0.049220489631808424, dphi_k_st: -0.01460984506584774, dphi_a_st: -0.023608409965968885, dphi_a_sw: -0.006390403104985186, bias: -0.5507167063356674}
      swing_ankle: {phi_a_sw: -0.030117524623163826, dphi_a_sw: -0.059389687504477276, bias: 0.06424377747482252}
      hip_adduction: {phi_a_st: 0.15580509056710704, dphi_a_st: -0.04710469489588748, phi_roll: -0.0028591548018272214, phi_yaw: -0.11974342523013332, phi_add: 0.09468635880798858, dphi_roll: 0.13099641489336789, dphi_yaw: 0.06155337643329351, dphi_add: -0.07766855860502582, bias: 0.20110106634790517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437629706801162, inter_leg: 1.0306727229867676, stance_knee: 0.9835727466302303, swing_knee: 0.8241427362701105, stance_ankle: 1.026498286861681, swing_ankle: 1.006895419205099, hip_adduction: 1.01097817688764}
    pd_gains:
      upper_body: {kp: 36.85572253726109, kd: 1.101531816827039}
      inter_leg: {kp: 28.04484200444419, kd: 0.2010717607465856}
      stance_knee: {kp: 39.636349424622516, kd: 1.3292518254790844}
      swing_knee: {kp: 2.780091888155244, kd: 0.10952891844359447}
      stance_ankle: {kp: 34.46156365582669, kd: 0.38863321007462254}
      swing_ankle: {kp: 6.784192039345958, kd: 0.40501728316936303}
      hip_adduction: {kp: 15.51442760375516, kd: 1.0640273334177042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05524357592656366, phi_a_st: -0.19705244803100683, dphi_b: -0.05244946769546671, dphi_k_st: 0.06345269876815358, dphi_k_sw: -0.011799925706775068, dphi_a_st: -0.014984384552124128, bias: -0.44880938080450233}
      inter_leg: {phi_t_st: -0.021392948394604677, phi_il: 0.01250320272948766, phi_k_st: 0.05247535291535013, phi_k_sw: -0.12643700046692768, phi_a_st: 0.051357200062851015, dphi_il: -0.12667028833745425, bias: 0.5008747469041}
      stance_knee: {phi_k_st: -0.006049777245229251, dphi_k_st: 0.08888375805296551, bias: 0.07123832170885644}
      swing_knee: {phi_k_sw: 0.07071671679645303, dphi_k_sw: -0.01695525572634374, bias: -0.14105795106292407}
      stance_ankle: {phi_b: -0.05607496651283437, phi_k_st: 0.015187064477761738, phi_a_st: 0.034711454793873615, phi_a_sw: 0.11735690736849047, dphi_t_st: -0.07370530143555075, dphi_il: -0.026687365731081623, dphi_k_st: -0.02006194242514914, dphi_a_st: 0.016870686099102722, dphi_a_sw: -0.0019513360586045012, bias: -0.5509841814924411}
      swing_ankle: {phi_a_sw: -0.08276345538432207, dphi_a_sw: -0.0602111075827342, bias: 0.03384993025011607}
      hip_adduction: {phi_a_st: 0.15175009162854627, dphi_a_st: -0.06302087190897274, phi_roll: -0.012890675991570675, phi_yaw: -0.12952076553853, phi_add: 0.09031047240847619, dphi_roll: 0.08795485078483936, dphi_yaw: 0.04740057162898768, dphi_add: -0.07937046876571517, bias: 0.1998008549119324}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0034672045312267, inter_leg: 1.0401135010407272, stance_knee: 0.9772979835571225, swing_knee: 0.8436436760129371, stance_ankle: 1.0218490632696606, swing_ankle: 0.9890822206956634, hip_adduction: 1.0326011361510323}
    pd_gains:
      upper_body: {kp: 36.86091530296797, kd: 1.1098069677083098}
      inter_leg: {kp: 28.03028857308084, kd: 0.20355719975047326}
      stance_knee: {kp: 39.640096634666605, kd: 1.3283575736494018}
      swing_knee: {kp: 2.736634022126052, kd: 0.10457986555346745}
      stance_ankle: {kp: 34.4436303367942, kd: 0.3929460788849488}
      swing_ankle: {kp: 6.81211096996335, kd: 0.4418022074468397}
      hip_adduction: {kp: 15.51955841106103, kd: 1.0563462183230932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050718312451762795, phi_a_st: -0.18842351066698534, dphi_b: -0.024951902793323107, dphi_k_st: 0.06246091770100794, dphi_k_sw: -0.004635528809327019, dphi_a_st: -0.018249204385349018, bias: -0.4487386055522242}
      inter_leg: {phi_t_st: -0.01720812021509782, phi_il: 0.0037674454432691223, phi_k_st: 0.06494691388354182, phi_k_sw: -0.1527251201763024, phi_a_st: 0.06324953725533035, dphi_il: -0.11737907485994113, bias: 0.4950946402398678}
      stance_knee: {phi_k_st: 0.01405196681117955, dphi_k_st: 0.08258758905771012, bias: 0.06765525916586136}
      swing_knee: {phi_k_sw: 0.10602443505177947, dphi_k_sw: -0.02157214280196452, bias: -0.13156277407944442}
      stance_ankle: {phi_b: -0.017411866541923494, phi_k_st: 0.019875307704232747, phi_a_st: 0.015812480930045343, phi_a_sw: 0.12671812631538495, dphi_t_st: -0.05664379703558417, dphi_il: -0.02460135303397445, dphi_k_st: -0.005792579479924899, dphi_a_st: 0.004189946625349503, dphi_a_sw: -0.00038111633343813726, bias: -0.5369122748778232}
      swing_ankle: {phi_a_sw: -0.023818125642531832, dphi_a_sw: -0.042881527465931615, bias: 0.028620916199674124}
      hip_adduction: {phi_a_st: 0.15024356600289757, dphi_a_st: -0.05293587745769503, phi_roll: -0.003743951689520653, phi_yaw: -0.13519437586630279, phi_add: 0.10044340362648606, dphi_roll: 0.12109540281189186, dphi_yaw: 0.09035010477679754, dphi_add: -0.07591283865394506, bias: 0.20146473545070315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9985099743556528, inter_leg: 1.016856786907125, stance_knee: 1.019908839416012, swing_knee: 0.8571454478467989, stance_ankle: 1.0543650898526236, swing_ankle: 0.9961119893302625, hip_adduction: 1.003544316269223}
    pd_gains:
      upper_body: {kp: 36.8692446640921, kd: 1.1059383614754894}
      inter_leg: {kp: 28.038770886597568, kd: 0.21473390828266783}
      stance_knee: {kp: 39.634514006426286, kd: 1.31865049680814}
      swing_knee: {kp: 2.7919223407633376, kd: 0.10364946848507153}
      stance_ankle: {kp: 34.44697630075296, kd: 0.3725980658149899}
      swing_ankle: {kp: 6.789915170836058, kd: 0.4038949137744067}
      hip_adduction: {kp: 15.515260645574628, kd: 1.073774329034451}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05644669988511083, phi_a_st: -0.1794010966669119, dphi_b: -0.04989949889816259, dphi_k_st: 0.0556245303310023, dphi_k_sw: -0.014186120121341872, dphi_a_st: 0.007720660819697592, bias: -0.4644769231608453}
      inter_leg: {phi_t_st: -0.03523820573939948, phi_il: -0.015808609133333356, phi_k_st: 0.045606726692966774, phi_k_sw: -0.14476775455573165, phi_a_st: 0.06597527464559844, dphi_il: -0.15148715412275174, bias: 0.48683133770490095}
      stance_knee: {phi_k_st: 0.03379076971501491, dphi_k_st: 0.04974985282216078, bias: 0.08058731963308853}
      swing_knee: {phi_k_sw: 0.08551930902526772, dphi_k_sw: 0.015531511501186571, bias: -0.13727672273503458}
      stance_ankle: {phi_b: -0.03585238973593057, phi_k_st: 0.006845528929808265, phi_a_st: 0.03233398670145908, phi_a_sw: 0.10714422045024179, dphi_t_st: -0.038216627321582514, dphi_il: -0.046625521253906815, dphi_k_st: -0.01035556652190672, dphi_a_st: 0.010522705304388341, dphi_a_sw: -0.013506270075163458, bias: -0.5490878365187978}
      swing_ankle: {phi_a_sw: -0.04252141306336746, dphi_a_sw: -0.010856735862984858, bias: 0.04440302200975518}
      hip_adduction: {phi_a_st: 0.16354754882266856, dphi_a_st: -0.04120260971032261, phi_roll: -0.006485220451049308, phi_yaw: -0.14111331509707573, phi_add: 0.09738222162592636, dphi_roll: 0.08740193037610863, dphi_yaw: 0.05810148994190015, dphi_add: -0.083880918938655, bias: 0.2246978317559536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191423103568834, inter_leg: 1.0119225865374237, stance_knee: 0.9937019149819895, swing_knee: 0.872562187245317, stance_ankle: 1.0246253511950842, swing_ankle: 1.0081424766302798, hip_adduction: 1.0042907657745979}
    pd_gains:
      upper_body: {kp: 36.8787874792949, kd: 1.1093236862652716}
      inter_leg: {kp: 28.015746217811216, kd: 0.2208493644816065}
      stance_knee: {kp: 39.66705122361852, kd: 1.3148368976498708}
      swing_knee: {kp: 2.735014864055612, kd: 0.10708475196421863}
      stance_ankle: {kp: 34.44384759912793, kd: 0.3656798626797592}
      swing_ankle: {kp: 6.801127767396787, kd: 0.4422313541808821}
      hip_adduction: {kp: 15.541977972055802, kd: 1.048193192725865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05214137469900766, phi_a_st: -0.1832452588172322, dphi_b: -0.030801388401396516, dphi_k_st: 0.10671198746487742, dphi_k_sw: -0.0027173324221215368, dphi_a_st: -0.03232357441427012, bias: -0.4690541957427003}
      inter_leg: {phi_t_st: -0.0498057132321157, phi_il: -0.018379456039532865, phi_k_st: 0.053712795671302396, phi_k_sw: -0.1442723971155659, phi_a_st: 0.052591661141258766, dphi_il: -0.17865072812148564, bias: 0.5039186844667339}
      stance_knee: {phi_k_st: -0.002277504548559588, dphi_k_st: 0.04168723014057728, bias: 0.07781143754132078}
      swing_knee: {phi_k_sw: 0.08824232027925205, dphi_k_sw: 0.03388346502520093, bias: -0.13451889009734153}
      stance_ankle: {phi_b: -0.028440181211768667, phi_k_st: 0.029646974936756176, phi_a_st: 0.03593450735243193, phi_a_sw: 0.12467838337111951, dphi_t_st: -0.05183492365843889, dphi_il: -0.037338453958084314, dphi_k_st: -0.013198960631915673, dphi_a_st: 0.005230304850567097, dphi_a_sw: -0.004440757818296914, bias: -0.5425728674596402}
      swing_ankle: {phi_a_sw: 0.007494153952338892, dphi_a_sw: -0.007595534662390796, bias: 0.06443543875731755}
      hip_adduction: {phi_a_st: 0.18218563349336866, dphi_a_st: -0.026914959122536705, phi_roll: 0.013014594564929958, phi_yaw: -0.12667363986344182, phi_add: 0.11784957307275312, dphi_roll: 0.12672102509014313, dphi_yaw: 0.09013089878687633, dphi_add: -0.10804774144791335, bias: 0.19073305694806114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166274453889052, inter_leg: 1.0909682881471567, stance_knee: 0.9277288713859566, swing_knee: 0.8475260679910003, stance_ankle: 1.0520052943441824, swing_ankle: 1.0125825531829007, hip_adduction: 1.0145385216413947}
    pd_gains:
      upper_body: {kp: 36.885180024820826, kd: 1.1055584718927536}
      inter_leg: {kp: 28.04362331471574, kd: 0.17994768337719785}
      stance_knee: {kp: 39.638698268329705, kd: 1.308495203433019}
      swing_knee: {kp: 2.7720714329219405, kd: 0.11124300183840205}
      stance_ankle: {kp: 34.46382881447459, kd: 0.3702801826076802}
      swing_ankle: {kp: 6.777542648753376, kd: 0.4840912128807118}
      hip_adduction: {kp: 15.524717916514318, kd: 1.0397849728137893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04839524721511576, phi_a_st: -0.18611986578480927, dphi_b: -0.04226043633802269, dphi_k_st: 0.08314795439345912, dphi_k_sw: -0.022067118031124815, dphi_a_st: -0.011252342266714814, bias: -0.45412255421797776}
      inter_leg: {phi_t_st: -0.057992913842700326, phi_il: 0.005248794210527643, phi_k_st: 0.03944486520796631, phi_k_sw: -0.14595548884361464, phi_a_st: 0.06351729525435897, dphi_il: -0.1692289871832295, bias: 0.49054274754244065}
      stance_knee: {phi_k_st: 0.016015589529989528, dphi_k_st: 0.054191717341125455, bias: 0.05743649972690897}
      swing_knee: {phi_k_sw: 0.0798888827316468, dphi_k_sw: 0.02513607633066629, bias: -0.11906224882836902}
      stance_ankle: {phi_b: -0.04211435101442151, phi_k_st: 0.01973799702171982, phi_a_st: 0.011757791466792433, phi_a_sw: 0.1157866053022297, dphi_t_st: -0.052955893379405865, dphi_il: -0.04120048170641353, dphi_k_st: -0.0011697979344804051, dphi_a_st: 0.004074258414456673, dphi_a_sw: -0.0046611883215218995, bias: -0.5645236403220274}
      swing_ankle: {phi_a_sw: -0.055561933703687304, dphi_a_sw: -0.012481536719629233, bias: 0.01796906341303531}
      hip_adduction: {phi_a_st: 0.14273979104867815, dphi_a_st: -0.02898426282299749, phi_roll: -0.005808214782959007, phi_yaw: -0.1317847052888607, phi_add: 0.09180352219250774, dphi_roll: 0.12457150208019746, dphi_yaw: 0.07587264757477133, dphi_add: -0.1257874403882943, bias: 0.2019754291678641}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354510051014122, inter_leg: 1.031147819096636, stance_knee: 0.9826750866632336, swing_knee: 0.8618094812758145, stance_ankle: 1.0335989445414646, swing_ankle: 1.0124142631816742, hip_adduction: 1.0235157506755954}
    pd_gains:
      upper_body: {kp: 36.882431355462494, kd: 1.1096227477754255}
      inter_leg: {kp: 28.053510367316033, kd: 0.20841171998655933}
      stance_knee: {kp: 39.6444822104102, kd: 1.308738088890253}
      swing_knee: {kp: 2.7553440292249998, kd: 0.10306889438799957}
      stance_ankle: {kp: 34.43623978672608, kd: 0.36847888748106716}
      swing_ankle: {kp: 6.804296631460393, kd: 0.4341810755650348}
      hip_adduction: {kp: 15.535691600530695, kd: 1.0531496123965662}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050411575375018974, phi_a_st: -0.19455287038247024, dphi_b: -0.04352196804289532, dphi_k_st: 0.10257320896054556, dphi_k_sw: -5.045788296178643e-05, dphi_a_st: 0.00241505936180595, bias: -0.45772565528840004}
      inter_leg: {phi_t_st: -0.02721940237122963, phi_il: -0.0077852536455259936, phi_k_st: 0.048378005634951406, phi_k_sw: -0.15680534175771643, phi_a_st: 0.08512880958446235, dphi_il: -0.15885446131753383, bias: 0.4899754754780129}
      stance_knee: {phi_k_st: 0.00231180187414713, dphi_k_st: 0.04745366995408139, bias: 0.06135736439061515}
      swing_knee: {phi_k_sw: 0.08281533409770783, dphi_k_sw: 0.019961434617435516, bias: -0.12803879306737068}
      stance_ankle: {phi_b: -0.0375779080426465, phi_k_st: 0.01822419694259265, phi_a_st: 0.02714595218361127, phi_a_sw: 0.11974223188942024, dphi_t_st: -0.05399782045946238, dphi_il: -0.05287165841361909, dphi_k_st: -0.015941579880366846, dphi_a_st: 0.001953607018437129, dphi_a_sw: -0.009535631700235555, bias: -0.5394364609802809}
      swing_ankle: {phi_a_sw: -0.03501989564442156, dphi_a_sw: -0.009786742332142963, bias: 0.049173985595920365}
      hip_adduction: {phi_a_st: 0.14267410891235088, dphi_a_st: -0.027837778035557162, phi_roll: 0.01192286776329587, phi_yaw: -0.1157437382715458, phi_add: 0.10056519736984126, dphi_roll: 0.13389282901366417, dphi_yaw: 0.09048325815957131, dphi_add: -0.11818257449819697, bias: 0.16904785756820676}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311549700685835, inter_leg: 0.9910094080899515, stance_knee: 0.9417090005486617, swing_knee: 0.8719788064141745, stance_ankle: 1.0460449591216225, swing_ankle: 0.9669403494501778, hip_adduction: 0.9789230396517117}
    pd_gains:
      upper_body: {kp: 36.86100638690053, kd: 1.1058152918342878}
      inter_leg: {kp: 28.044181246830448, kd: 0.209942687444558}
      stance_knee: {kp: 39.63308637377519, kd: 1.3224365274126055}
      swing_knee: {kp: 2.7782969599606573, kd: 0.11729404764525783}
      stance_ankle: {kp: 34.44257879205428, kd: 0.3577392592384251}
      swing_ankle: {kp: 6.785191136665852, kd: 0.4406404169268241}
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
      upper_body: {phi_b: 0.05247471118807105, phi_a_st: -0.18395390115524463, dphi_b: -0.046986551183496726, dphi_k_st: 0.08260497955435261, dphi_k_sw: -0.019928297644867206, dphi_a_st: -0.007563097853184397, bias: -0.4873281105418249}
      inter_leg: {phi_t_st: -0.04805669500520186, phi_il: 0.02855104656221121, phi_k_st: 0.0482881892253626, phi_k_sw: -0.1468783637811581, phi_a_st: 0.07991987669783622, dphi_il: -0.18397603578178115, bias: 0.5053833975114623}
      stance_knee: {phi_k_st: -0.007122880201189277, dphi_k_st: 0.07243856501524241, bias: 0.0784736940002179}
      swing_knee: {phi_k_sw: 0.07512282747982545, dphi_k_sw: 0.032957684380623825, bias: -0.12951882619942978}
      stance_ankle: {phi_b: -0.04901514349953297, phi_k_st: -0.007258847268141931, phi_a_st: 0.03301773792314384, phi_a_sw: 0.11430322231218623, dphi_t_st: -0.04876435641899997, dphi_il: -0.03093190103360441, dphi_k_st: 0.0161218364775943, dphi_a_st: 0.0025704558411789712, dphi_a_sw: 0.01611388550148062, bias: -0.5451125060724185}
      swing_ankle: {phi_a_sw: -0.04343140932436567, dphi_a_sw: -0.028497569062938086, bias: 0.0707324935358575}
      hip_adduction: {phi_a_st: 0.1546563337068111, dphi_a_st: -0.03290484539230801, phi_roll: 0.00601710406961555, phi_yaw: -0.1209416457239505, phi_add: 0.11799631113405844, dphi_roll: 0.12035506628496638, dphi_yaw: 0.06860662903867241, dphi_add: -0.08734014934009589, bias: 0.19843776582005607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9859239212563937, inter_leg: 1.0341363186582928, stance_knee: 0.9970322103259714, swing_knee: 0.8182679039158033, stance_ankle: 1.0299510202243751, swing_ankle: 1.014016795695747, hip_adduction: 1.020000536519538}
    pd_gains:
      upper_body: {kp: 36.87887406742909, kd: 1.104296955677257}
      inter_leg: {kp: 28.030696182400366, kd: 0.23512781557304865}
      stance_knee: {kp: 39.63543097255312, kd: 1.3094514258061265}
      swing_knee: {kp: 2.764579501168286, kd: 0.14366488300762378}
      stance_ankle: {kp: 34.46504352235808, kd: 0.37306060751274467}
      swing_ankle: {kp: 6.803635955677204, kd: 0.45469424419889465}
      hip_adduction: {kp: 15.527742176951037, kd: 1.0583312856393026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044452051462907066, phi_a_st: -0.1829400912188733, dphi_b: -0.029057113171437603, dphi_k_st: 0.07541905856905708, dphi_k_sw: 0.0009858601517223281, dphi_a_st: -0.022980740647315697, bias: -0.4477264777927752}
      inter_leg: {phi_t_st: -0.06149078607794499, phi_il: 0.009788605743469042, phi_k_st: 0.04483704621901108, phi_k_sw: -0.14742675766205612, phi_a_st: 0.05866612161998688, dphi_il: -0.17025931148141976, bias: 0.49304323821722684}
      stance_knee: {phi_k_st: 0.018743833453884765, dphi_k_st: 0.06892341638083888, bias: 0.08052717156229498}
      swing_knee: {phi_k_sw: 0.07621552584502198, dphi_k_sw: -0.019642424375417883, bias: -0.12879881840082594}
      stance_ankle: {phi_b: -0.0326554091786444, phi_k_st: 0.008444984992645396, phi_a_st: -0.000950862396379376, phi_a_sw: 0.13714967457218416, dphi_t_st: -0.044470975581087153, dphi_il: -0.02442194711436733, dphi_k_st: 0.0002719047207612382, dphi_a_st: 0.014270811021565155, dphi_a_sw: 0.0019613027567158174, bias: -0.5487814111542285}
      swing_ankle: {phi_a_sw: -0.04881939333903099, dphi_a_sw: -0.039429083198781224, bias: 0.02894556779394262}
      hip_adduction: {phi_a_st: 0.15170473257558192, dphi_a_st: -0.05806866308315843, phi_roll: 0.008040525283493284, phi_yaw: -0.12264402979005161, phi_add: 0.10098023219031764, dphi_roll: 0.09448712116521904, dphi_yaw: 0.0559112812622073, dphi_add: -0.09142325097442357, bias: 0.1445781868033844}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9923867435799121, inter_leg: 1.0226396102083355, stance_knee: 0.9864845063602657, swing_knee: 0.8638565848214407, stance_ankle: 1.0362306202141163, swing_ankle: 1.007417062848285, hip_adduction: 1.004175263724549}
    pd_gains:
      upper_body: {kp: 36.84943254527457, kd: 1.1356016827495603}
      inter_leg: {kp: 28.024070439325737, kd: 0.21974348868676002}
      stance_knee: {kp: 39.61718124456751, kd: 1.30993233055238}
      swing_knee: {kp: 2.736611720698654, kd: 0.13496047332658784}
      stance_ankle: {kp: 34.47124703654426, kd: 0.37851019134325303}
      swing_ankle: {kp: 6.804408264141644, kd: 0.446994253216523}
      hip_adduction: {kp: 15.523009480500612, kd: 1.0550146269421783}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041732076780935524, phi_a_st: -0.18298616727879596, dphi_b: -0.0357498691355087, dphi_k_st: 0.10831514652440646, dphi_k_sw: -0.0005536028660068346, dphi_a_st: -0.013113817674011385, bias: -0.4543576767082833}
      inter_leg: {phi_t_st: -0.052357958668773984, phi_il: -0.019981845780001554, phi_k_st: 0.04282494972125975, phi_k_sw: -0.15681018784071343, phi_a_st: 0.05733495856326362, dphi_il: -0.15588006842027716, bias: 0.5002766151735925}
      stance_knee: {phi_k_st: 0.009702957189740218, dphi_k_st: 0.07229381688802229, bias: 0.09066731158207199}
      swing_knee: {phi_k_sw: 0.09153673388654904, dphi_k_sw: -0.017217488479388678, bias: -0.13163749525848373}
      stance_ankle: {phi_b: -0.02674724880214109, phi_k_st: 0.012116003738090741, phi_a_st: 9.710201628587278e-05, phi_a_sw: 0.10813817080458088, dphi_t_st: -0.07616057352745804, dphi_il: -0.01896539476676864, dphi_k_st: -1.7417801742042154e-05, dphi_a_st: 0.02008016715145311, dphi_a_sw: 0.013561181067013796, bias: -0.5357311292617963}
      swing_ankle: {phi_a_sw: -0.005088704621864426, dphi_a_sw: -0.031659888535307504, bias: 0.03667134147954643}
      hip_adduction: {phi_a_st: 0.16174243497565405, dphi_a_st: -0.051370440470299594, phi_roll: 0.020325419489015922, phi_yaw: -0.12995671508514695, phi_add: 0.1057902694338544, dphi_roll: 0.10806535652542734, dphi_yaw: 0.09516187262732448, dphi_add: -0.09260248325335221, bias: 0.15486392327827014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9905306391718306, inter_leg: 0.9955043781166467, stance_knee: 1.0118736329051135, swing_knee: 0.8456634141161266, stance_ankle: 1.0190316209650725, swing_ankle: 0.9881750906267663, hip_adduction: 1.0044507441460244}
    pd_gains:
      upper_body: {kp: 36.855892520134, kd: 1.100483958746101}
      inter_leg: {kp: 28.04731226685381, kd: 0.21286371034751475}
      stance_knee: {kp: 39.64844019251346, kd: 1.315776120021212}
      swing_knee: {kp: 2.729812089278813, kd: 0.09748275642333545}
      stance_ankle: {kp: 34.452708139422185, kd: 0.44872289579016583}
      swing_ankle: {kp: 6.784946697066509, kd: 0.4166601455541022}
      hip_adduction: {kp: 15.534825471260506, kd: 1.0693745505632608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05540385943743796, phi_a_st: -0.1733030302345469, dphi_b: -0.0234360157788781, dphi_k_st: 0.07343413118199028, dphi_k_sw: -0.013308764522079068, dphi_a_st: 0.01717390949479438, bias: -0.4648513549379497}
      inter_leg: {phi_t_st: -0.04835389937189256, phi_il: -0.013207901105857739, phi_k_st: 0.04948413642952615, phi_k_sw: -0.1460819328840279, phi_a_st: 0.054237329141595056, dphi_il: -0.17044695823854153, bias: 0.4924589634071712}
      stance_knee: {phi_k_st: 0.04369491342443219, dphi_k_st: 0.08440263510525366, bias: 0.07990938048225789}
      swing_knee: {phi_k_sw: 0.08081852031948077, dphi_k_sw: 0.012898544113535824, bias: -0.13329345325838743}
      stance_ankle: {phi_b: -0.04567504704398873, phi_k_st: 0.00619623390888475, phi_a_st: 0.024572773676957593, phi_a_sw: 0.12611541072169702, dphi_t_st: -0.055817384524774305, dphi_il: -0.03693185607948448, dphi_k_st: -0.006966472485753935, dphi_a_st: 0.01484689373332318, dphi_a_sw: 0.00023873805535220855, bias: -0.5305535593991921}
      swing_ankle: {phi_a_sw: -0.05726246858451817, dphi_a_sw: -0.04841223349831295, bias: 0.041109949943692034}
      hip_adduction: {phi_a_st: 0.14750624489813352, dphi_a_st: -0.07383323781687262, phi_roll: -0.01701445088750181, phi_yaw: -0.13861827761221993, phi_add: 0.08931406618967132, dphi_roll: 0.1048268591140322, dphi_yaw: 0.07967879577875839, dphi_add: -0.11441905116028646, bias: 0.22609635461007505}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235572149618783, inter_leg: 1.017832651272984, stance_knee: 1.0205426669010482, swing_knee: 0.8674042620971417, stance_ankle: 1.0196393526815717, swing_ankle: 0.9668083178602801, hip_adduction: 0.9929201558302565}
    pd_gains:
      upper_body: {kp: 36.8492977291521, kd: 1.0989545998902635}
      inter_leg: {kp: 28.0303219263742, kd: 0.2015444868111665}
      stance_knee: {kp: 39.63533753200231, kd: 1.3268154986010867}
      swing_knee: {kp: 2.7779524040123857, kd: 0.11255923548900583}
      stance_ankle: {kp: 34.448817022757325, kd: 0.43574073220653403}
      swing_ankle: {kp: 6.790388662975205, kd: 0.4551624130069019}
      hip_adduction: {kp: 15.534337964866072, kd: 1.0717606491366989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05038697264739844, phi_a_st: -0.18186951259677228, dphi_b: -0.039182240385996964, dphi_k_st: 0.07052899660825947, dphi_k_sw: -0.005172528414635844, dphi_a_st: -0.03419972977111527, bias: -0.47919928582733007}
      inter_leg: {phi_t_st: -0.03347285163252512, phi_il: 0.032155541920384056, phi_k_st: 0.0516934043877655, phi_k_sw: -0.16627631907959584, phi_a_st: 0.06810392521565128, dphi_il: -0.18557464839849996, bias: 0.5130947151570934}
      stance_knee: {phi_k_st: 0.03312223799983783, dphi_k_st: 0.07487609986372874, bias: 0.07429786090346825}
      swing_knee: {phi_k_sw: 0.07933436523548552, dphi_k_sw: 0.03132489895263742, bias: -0.12845454505295478}
      stance_ankle: {phi_b: -0.0319019199961606, phi_k_st: -0.0017073782357119672, phi_a_st: 0.07670333366601652, phi_a_sw: 0.1157876015748926, dphi_t_st: -0.07456649100151706, dphi_il: -0.03474059267661265, dphi_k_st: 0.01297162992217463, dphi_a_st: 0.0132287341994726, dphi_a_sw: -7.51726146202028e-05, bias: -0.5498810014271401}
      swing_ankle: {phi_a_sw: -0.004828448697965457, dphi_a_sw: -0.07687514170229105, bias: 0.0720620341479879}
      hip_adduction: {phi_a_st: 0.15833463002901788, dphi_a_st: -0.020855663766392155, phi_roll: 0.018205512629004755, phi_yaw: -0.11883942921194575, phi_add: 0.10486699440619304, dphi_roll: 0.10261772364652494, dphi_yaw: 0.0714358132914339, dphi_add: -0.1267145830363558, bias: 0.17608199971670915}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9917464684885672, inter_leg: 1.0199655462982928, stance_knee: 0.9910133945510543, swing_knee: 0.8167218434444774, stance_ankle: 1.0279067357107219, swing_ankle: 1.0390101932426548, hip_adduction: 1.019896569187261}
    pd_gains:
      upper_body: {kp: 36.8476150527817, kd: 1.1295471628638367}
      inter_leg: {kp: 28.02062094530679, kd: 0.22136043322131405}
      stance_knee: {kp: 39.63541860854171, kd: 1.3227599541699946}
      swing_knee: {kp: 2.759542249220589, kd: 0.13532684079123186}
      stance_ankle: {kp: 34.4605723375879, kd: 0.44352840735541954}
      swing_ankle: {kp: 6.803043342966699, kd: 0.4443959663664767}
      hip_adduction: {kp: 15.513693334354725, kd: 1.057198296885277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03903746216976296, phi_a_st: -0.18500970321812268, dphi_b: -0.036323177217056954, dphi_k_st: 0.0855430309608979, dphi_k_sw: 0.004503390743612726, dphi_a_st: -0.00974333090463532, bias: -0.45299646099848134}
      inter_leg: {phi_t_st: -0.031082709453720454, phi_il: -0.02245214876914381, phi_k_st: 0.05311089483739833, phi_k_sw: -0.15517735594426338, phi_a_st: 0.057689570300545015, dphi_il: -0.15047003573052056, bias: 0.5049784850914668}
      stance_knee: {phi_k_st: -0.011895553574438738, dphi_k_st: 0.07363645314360119, bias: 0.0912165212210969}
      swing_knee: {phi_k_sw: 0.08522485116551812, dphi_k_sw: 0.038221279048445314, bias: -0.12359837420118791}
      stance_ankle: {phi_b: -0.04095922107210702, phi_k_st: 0.016497181070319056, phi_a_st: 0.003549912908352602, phi_a_sw: 0.10426138980666949, dphi_t_st: -0.05310700363239205, dphi_il: -0.05354515438589866, dphi_k_st: -0.00079527584400611, dphi_a_st: 0.0221782671890206, dphi_a_sw: 0.01423124155964886, bias: -0.5315757906751923}
      swing_ankle: {phi_a_sw: -0.05502991022305727, dphi_a_sw: -0.03447245756973705, bias: 0.035235694921794077}
      hip_adduction: {phi_a_st: 0.15940597450895347, dphi_a_st: -0.06518294063716688, phi_roll: 0.007568552888892899, phi_yaw: -0.12193383537245939, phi_add: 0.12460443946444055, dphi_roll: 0.11238582123376872, dphi_yaw: 0.08996763167208582, dphi_add: -0.07185736247186997, bias: 0.2166105238201481}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9167555596546242, inter_leg: 0.9926666458377115, stance_knee: 1.0176585257203636, swing_knee: 0.8522349254520774, stance_ankle: 1.0406725831380175, swing_ankle: 0.9959328724086405, hip_adduction: 0.9898775835736029}
    pd_gains:
      upper_body: {kp: 36.87379984915679, kd: 1.1053999920534903}
      inter_leg: {kp: 28.025844681811044, kd: 0.2087229972273552}
      stance_knee: {kp: 39.63536010750409, kd: 1.3378595903564028}
      swing_knee: {kp: 2.7767343907070954, kd: 0.10870787328930491}
      stance_ankle: {kp: 34.4548017016887, kd: 0.38792715715602993}
      swing_ankle: {kp: 6.783352876477718, kd: 0.44117852692142145}
      hip_adduction: {kp: 15.539987474817254, kd: 1.0404168044685769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04697526780152409, phi_a_st: -0.19072479056060562, dphi_b: -0.045715438780197126, dphi_k_st: 0.05714672978919864, dphi_k_sw: -0.021548592127415046, dphi_a_st: -0.0021405362220824095, bias: -0.4639507135626363}
      inter_leg: {phi_t_st: -0.03516514994852084, phi_il: -0.003222805457903063, phi_k_st: 0.045492698928494835, phi_k_sw: -0.14744441173709713, phi_a_st: 0.07898967072256871, dphi_il: -0.15657651740214573, bias: 0.5023917468909044}
      stance_knee: {phi_k_st: 0.03570391320035359, dphi_k_st: 0.06665656940079978, bias: 0.04387212019975407}
      swing_knee: {phi_k_sw: 0.10629287665669934, dphi_k_sw: -0.015268644877817483, bias: -0.14628280954246412}
      stance_ankle: {phi_b: -0.033439105438102024, phi_k_st: 0.013597396426261824, phi_a_st: 0.0060893098662026905, phi_a_sw: 0.09434910811851797, dphi_t_st: -0.06025749035627593, dphi_il: -0.04366606948385029, dphi_k_st: -0.009368995236297552, dphi_a_st: 0.0023368086086243255, dphi_a_sw: -0.00016822203453804212, bias: -0.5525439218066466}
      swing_ankle: {phi_a_sw: -0.07086957986907838, dphi_a_sw: -0.011472139837478967, bias: 0.026741140737465766}
      hip_adduction: {phi_a_st: 0.14139151828631108, dphi_a_st: -0.046672767066639295, phi_roll: -0.011361931521557109, phi_yaw: -0.12241460396609356, phi_add: 0.10149631506047556, dphi_roll: 0.11842795236670979, dphi_yaw: 0.05255864762564236, dphi_add: -0.05626476846821584, bias: 0.20036122892948746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395874860155429, inter_leg: 1.0375316790026934, stance_knee: 0.980288818935522, swing_knee: 0.8572068472360544, stance_ankle: 1.0220883686250188, swing_ankle: 1.0116826622070112, hip_adduction: 1.0207999220967412}
    pd_gains:
      upper_body: {kp: 36.87895262313593, kd: 1.1106029383536307}
      inter_leg: {kp: 28.059158988793538, kd: 0.2222106897982253}
      stance_knee: {kp: 39.638292218656176, kd: 1.3022927528768062}
      swing_knee: {kp: 2.7461401595791974, kd: 0.10541197991706444}
      stance_ankle: {kp: 34.446677893030504, kd: 0.3719646690171911}
      swing_ankle: {kp: 6.800551206492236, kd: 0.4325033280476778}
      hip_adduction: {kp: 15.535442480158034, kd: 1.050813530641264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04488593089479348, phi_a_st: -0.1882196497094723, dphi_b: -0.036342484829040705, dphi_k_st: 0.10071667137146978, dphi_k_sw: -0.010521497822576713, dphi_a_st: -0.011318676871549627, bias: -0.4570420342564756}
      inter_leg: {phi_t_st: -0.03969419387689167, phi_il: -0.007066903434450598, phi_k_st: 0.05258850397614154, phi_k_sw: -0.15150667648206098, phi_a_st: 0.0947315230428875, dphi_il: -0.16487774364143104, bias: 0.49421904498111635}
      stance_knee: {phi_k_st: -0.008545067009852787, dphi_k_st: 0.04566791377582946, bias: 0.059096231285594866}
      swing_knee: {phi_k_sw: 0.08316219112496667, dphi_k_sw: 0.01736586886218914, bias: -0.1308782074647618}
      stance_ankle: {phi_b: -0.02912404886638526, phi_k_st: 0.022771622369654212, phi_a_st: 0.02866573865254455, phi_a_sw: 0.12787162501573857, dphi_t_st: -0.057153681068255295, dphi_il: -0.04168443909845429, dphi_k_st: -0.01686123891025179, dphi_a_st: 0.005858787985982395, dphi_a_sw: -0.011763380079965968, bias: -0.5339607960830963}
      swing_ankle: {phi_a_sw: -0.03476200099717296, dphi_a_sw: -0.005181409438127057, bias: 0.0542534422644113}
      hip_adduction: {phi_a_st: 0.1389747550655496, dphi_a_st: -0.03488835896817501, phi_roll: 0.005092336782353214, phi_yaw: -0.125107423704864, phi_add: 0.09953479521434339, dphi_roll: 0.12891958282439397, dphi_yaw: 0.08680222442025697, dphi_add: -0.11887917278192085, bias: 0.18125937925858068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9865019092372265, inter_leg: 1.0021593456215667, stance_knee: 0.9356401286357371, swing_knee: 0.8509072294334283, stance_ankle: 1.0456941338686787, swing_ankle: 0.9932150371871372, hip_adduction: 0.9913591842239837}
    pd_gains:
      upper_body: {kp: 36.85960795781054, kd: 1.0972613157529538}
      inter_leg: {kp: 28.050260403000657, kd: 0.2109697586773486}
      stance_knee: {kp: 39.65820716755221, kd: 1.3071078126661857}
      swing_knee: {kp: 2.773845753768565, kd: 0.11659853023445783}
      stance_ankle: {kp: 34.43524839933298, kd: 0.38510775711371104}
      swing_ankle: {kp: 6.779954234745351, kd: 0.41933318123923535}
      hip_adduction: {kp: 15.514755503628445, kd: 1.041602936063154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05768486711132693, phi_a_st: -0.17594925727513014, dphi_b: -0.04337724201026708, dphi_k_st: 0.06952626837863107, dphi_k_sw: -0.0027310153422560896, dphi_a_st: 0.010321350887661871, bias: -0.475081308146837}
      inter_leg: {phi_t_st: -0.03749697528879642, phi_il: -0.009475713994510051, phi_k_st: 0.04886724902329267, phi_k_sw: -0.12470953354246914, phi_a_st: 0.056662174782781155, dphi_il: -0.14990271566695432, bias: 0.49529892749150606}
      stance_knee: {phi_k_st: 0.020328600141876537, dphi_k_st: 0.07444255436999427, bias: 0.07266902807911739}
      swing_knee: {phi_k_sw: 0.08071479396768058, dphi_k_sw: 0.016417627660989226, bias: -0.1373823695240461}
      stance_ankle: {phi_b: -0.038334268683430185, phi_k_st: 0.01021617236453756, phi_a_st: 0.015824603066113902, phi_a_sw: 0.11997454237348236, dphi_t_st: -0.0473210728436861, dphi_il: -0.03125396949996893, dphi_k_st: -6.399271880665018e-05, dphi_a_st: 0.020570475366952938, dphi_a_sw: -0.007688068918197791, bias: -0.5396310597736698}
      swing_ankle: {phi_a_sw: -0.07607278752672043, dphi_a_sw: -0.03322821174950441, bias: 0.0620255525201996}
      hip_adduction: {phi_a_st: 0.15898909494027455, dphi_a_st: -0.07348496174839377, phi_roll: -0.019192239346467976, phi_yaw: -0.12298724523809972, phi_add: 0.09189882402116148, dphi_roll: 0.1291939052191802, dphi_yaw: 0.06652801566224478, dphi_add: -0.08296646327449764, bias: 0.20317536029796812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.911724756470782, inter_leg: 1.0294814251101247, stance_knee: 1.0294577373042006, swing_knee: 0.8597335173663019, stance_ankle: 1.0200225176370403, swing_ankle: 1.005020239139782, hip_adduction: 1.0104075583093386}
    pd_gains:
      upper_body: {kp: 36.87902980456508, kd: 1.0995773164474913}
      inter_leg: {kp: 28.063581147165767, kd: 0.18152181031895737}
      stance_knee: {kp: 39.644041564873724, kd: 1.30214070614407}
      swing_knee: {kp: 2.7632253636488135, kd: 0.11444588703481873}
      stance_ankle: {kp: 34.46442722990705, kd: 0.39119419670938155}
      swing_ankle: {kp: 6.793929925379794, kd: 0.440900348324036}
      hip_adduction: {kp: 15.538656773036271, kd: 1.0366328483293001}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043316734917626935, phi_a_st: -0.18572536998367978, dphi_b: -0.04939935472739989, dphi_k_st: 0.08641384792237661, dphi_k_sw: -0.0030200278141290973, dphi_a_st: -0.018831632359788398, bias: -0.4653346494628277}
      inter_leg: {phi_t_st: -0.03922580940350833, phi_il: -0.01391203305810897, phi_k_st: 0.05120044747812741, phi_k_sw: -0.15097665684089492, phi_a_st: 0.065631774726253, dphi_il: -0.15801348385426273, bias: 0.501208162029076}
      stance_knee: {phi_k_st: 0.013224334926429951, dphi_k_st: 0.039012285220334335, bias: 0.05835844948555367}
      swing_knee: {phi_k_sw: 0.09488560960045536, dphi_k_sw: -0.014735168259054122, bias: -0.13910839076441373}
      stance_ankle: {phi_b: -0.03883307574246104, phi_k_st: 0.031920590996525944, phi_a_st: 0.0371497832776017, phi_a_sw: 0.12444064625727742, dphi_t_st: -0.05702119745638248, dphi_il: -0.028904731446307924, dphi_k_st: 0.006562780269559769, dphi_a_st: -0.002076219507995863, dphi_a_sw: 0.001447501054294852, bias: -0.5448133663025558}
      swing_ankle: {phi_a_sw: -0.04960071047012869, dphi_a_sw: 0.0013570863997316761, bias: 0.03141181430107183}
      hip_adduction: {phi_a_st: 0.15067838771518385, dphi_a_st: -0.0668989831779657, phi_roll: -0.0037866207541458145, phi_yaw: -0.1174784218361697, phi_add: 0.10008382830336544, dphi_roll: 0.10187794157857494, dphi_yaw: 0.06819817746055339, dphi_add: -0.06048693419983691, bias: 0.20718015439812917}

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
    learning_rates: {upper_body: 0.9302002678606367, inter_leg: 1.0158913674826897, stance_knee: 1.0147413826873326, swing_knee: 0.8708471444114037, stance_ankle: 1.04196416000274, swing_ankle: 1.0140422901799262, hip_adduction: 1.001345129934209}
    pd_gains:
      upper_body: {kp: 36.856243956879176, kd: 1.1081477423094535}
      inter_leg: {kp: 28.043471375580076, kd: 0.1808755276061011}
      stance_knee: {kp: 39.642565222203466, kd: 1.3135445935563066}
      swing_knee: {kp: 2.7449426317260337, kd: 0.114879269834988}
      stance_ankle: {kp: 34.44574986200573, kd: 0.37485363016796297}
      swing_ankle: {kp: 6.784098968621555, kd: 0.44417731961088663}
      hip_adduction: {kp: 15.508087801982766, kd: 1.034083584892605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05242527744196168, phi_a_st: -0.18079412439144893, dphi_b: -0.04466449231814761, dphi_k_st: 0.07684565404196392, dphi_k_sw: -0.0159736008621297, dphi_a_st: -0.009005026015823418, bias: -0.45423751115076755}
      inter_leg: {phi_t_st: -0.030647155521299627, phi_il: 0.025937835999862845, phi_k_st: 0.047141380870935834, phi_k_sw: -0.14538157604846155, phi_a_st: 0.061258272593004925, dphi_il: -0.1832157709541899, bias: 0.5072696465741465}
      stance_knee: {phi_k_st: -0.010483643527190967, dphi_k_st: 0.0338232215026797, bias: 0.08639236031963507}
      swing_knee: {phi_k_sw: 0.09002655784261475, dphi_k_sw: 0.02772784668216429, bias: -0.12493742641541178}
      stance_ankle: {phi_b: -0.05093347436959399, phi_k_st: 0.01574649256271995, phi_a_st: 0.036271443946435084, phi_a_sw: 0.12896176155032518, dphi_t_st: -0.03758886390804838, dphi_il: -0.030045960903633352, dphi_k_st: 0.02813045903722119, dphi_a_st: 0.010597285037522794, dphi_a_sw: 0.009453272564644968, bias: -0.5422466533751409}
      swing_ankle: {phi_a_sw: -0.042762398479687685, dphi_a_sw: -0.03822553209276957, bias: 0.06827219345969289}
      hip_adduction: {phi_a_st: 0.15458020917479048, dphi_a_st: -0.027710089454479486, phi_roll: 0.004246038688755705, phi_yaw: -0.11589068509106817, phi_add: 0.11334320123221267, dphi_roll: 0.12964930434600855, dphi_yaw: 0.06100050821598011, dphi_add: -0.08460427479747712, bias: 0.1983219739886758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9950337860980335, inter_leg: 1.0145149227867516, stance_knee: 1.010690749452768, swing_knee: 0.8666693988149652, stance_ankle: 1.0470440122157654, swing_ankle: 0.9780293003219949, hip_adduction: 0.9970399705155069}
    pd_gains:
      upper_body: {kp: 36.87030369812258, kd: 1.1112195876900743}
      inter_leg: {kp: 28.04405882902944, kd: 0.1774068949693041}
      stance_knee: {kp: 39.632139720423375, kd: 1.31241953081339}
      swing_knee: {kp: 2.782727557607724, kd: 0.1122017987537762}
      stance_ankle: {kp: 34.44319450867296, kd: 0.3779523475787562}
      swing_ankle: {kp: 6.7845819339495135, kd: 0.4293423460330959}
      hip_adduction: {kp: 15.520317961662903, kd: 1.0530023878348314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06853678700352699, phi_a_st: -0.1760294567975547, dphi_b: -0.05530001447769133, dphi_k_st: 0.08691421620963986, dphi_k_sw: -0.009774141908889394, dphi_a_st: -0.021939534443388448, bias: -0.4586721533354006}
      inter_leg: {phi_t_st: -0.0492550863556042, phi_il: 0.018121118480569416, phi_k_st: 0.047947713009117945, phi_k_sw: -0.14348010011608553, phi_a_st: 0.06393961795368872, dphi_il: -0.1604445908099031, bias: 0.4815849524397723}
      stance_knee: {phi_k_st: -0.006645281984669262, dphi_k_st: 0.024923597539521634, bias: 0.08829758947007542}
      swing_knee: {phi_k_sw: 0.0807722445054205, dphi_k_sw: 0.010254975118631333, bias: -0.14428311870216348}
      stance_ankle: {phi_b: -0.038660759187939375, phi_k_st: 0.018581338641631417, phi_a_st: 0.030556400309080342, phi_a_sw: 0.131396971691334, dphi_t_st: -0.039006438524570274, dphi_il: -0.04373112863189206, dphi_k_st: 0.023136601387694418, dphi_a_st: 0.025564137862397057, dphi_a_sw: -0.012877864714384783, bias: -0.5290466908532194}
      swing_ankle: {phi_a_sw: -0.04661693443849603, dphi_a_sw: -0.032145099607704904, bias: 0.06679915221998754}
      hip_adduction: {phi_a_st: 0.14577974443495917, dphi_a_st: -0.034784004803724365, phi_roll: 0.01185905470095227, phi_yaw: -0.15032937614211003, phi_add: 0.10926416579380187, dphi_roll: 0.15353110307710263, dphi_yaw: 0.055536071773222395, dphi_add: -0.0884297664055336, bias: 0.21285776610741533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443314390646607, inter_leg: 1.0467083497814516, stance_knee: 0.9987907354179401, swing_knee: 0.8598126659131649, stance_ankle: 1.0147573120231628, swing_ankle: 0.9982456219560139, hip_adduction: 1.0149178359747757}
    pd_gains:
      upper_body: {kp: 36.87512313477407, kd: 1.096629386080051}
      inter_leg: {kp: 28.03939853765254, kd: 0.1977393919050177}
      stance_knee: {kp: 39.64655204694857, kd: 1.3005228709851187}
      swing_knee: {kp: 2.785222602000114, kd: 0.11341529351426356}
      stance_ankle: {kp: 34.48005932924953, kd: 0.39019388670271077}
      swing_ankle: {kp: 6.786533215562631, kd: 0.40739069964764757}
      hip_adduction: {kp: 15.496883573107326, kd: 1.0538127289897068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05995779498815509, phi_a_st: -0.19968477680649852, dphi_b: -0.05481060642152499, dphi_k_st: 0.06122420468405814, dphi_k_sw: -0.007236220104051269, dphi_a_st: -0.004057328739093768, bias: -0.45837847751101607}
      inter_leg: {phi_t_st: -0.01184469965937764, phi_il: 0.013623595769434107, phi_k_st: 0.06117398545060425, phi_k_sw: -0.14032901235989895, phi_a_st: 0.04638928498012466, dphi_il: -0.13118286074584887, bias: 0.49183105948510536}
      stance_knee: {phi_k_st: -0.004455032905304485, dphi_k_st: 0.06813172008439856, bias: 0.06815147953518048}
      swing_knee: {phi_k_sw: 0.08421496754874146, dphi_k_sw: 0.016362196195498526, bias: -0.14643515935944507}
      stance_ankle: {phi_b: -0.05477013719307953, phi_k_st: 0.012693760093344969, phi_a_st: 0.029284470809199242, phi_a_sw: 0.10936674819733126, dphi_t_st: -0.07529604727748562, dphi_il: -0.026442356650003954, dphi_k_st: -0.010892376632034621, dphi_a_st: 0.01872599571831804, dphi_a_sw: -0.006468938912289247, bias: -0.5581605878575228}
      swing_ankle: {phi_a_sw: -0.09154218556936415, dphi_a_sw: -0.07137897605972726, bias: 0.049661965425802077}
      hip_adduction: {phi_a_st: 0.14508878529166389, dphi_a_st: -0.06554708638229562, phi_roll: -0.00426396151226768, phi_yaw: -0.12589872767829718, phi_add: 0.1079377190996642, dphi_roll: 0.09379280354102325, dphi_yaw: 0.06808693321320511, dphi_add: -0.0902850681654481, bias: 0.20981486771560268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9893977699491638, inter_leg: 1.02193748649116, stance_knee: 0.950018952611848, swing_knee: 0.8250071494207076, stance_ankle: 1.036188738505455, swing_ankle: 1.00695023330166, hip_adduction: 0.9909003592624657}
    pd_gains:
      upper_body: {kp: 36.84659851264414, kd: 1.1324400509088715}
      inter_leg: {kp: 28.018937216438463, kd: 0.20013605755765557}
      stance_knee: {kp: 39.6490554781312, kd: 1.3058784236473444}
      swing_knee: {kp: 2.753501100485079, kd: 0.13341249604184155}
      stance_ankle: {kp: 34.44039742551469, kd: 0.3763828982499029}
      swing_ankle: {kp: 6.806705547589948, kd: 0.44393140267056297}
      hip_adduction: {kp: 15.52089180154031, kd: 1.0662433728695184}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048859666959913825, phi_a_st: -0.18188768924705623, dphi_b: -0.034427695297811645, dphi_k_st: 0.0809501708673843, dphi_k_sw: -0.016944914460522875, dphi_a_st: -0.008222926765844787, bias: -0.4665208481648498}
      inter_leg: {phi_t_st: -0.044183478348194576, phi_il: 0.005201419942541023, phi_k_st: 0.06340247793932413, phi_k_sw: -0.1649486679990961, phi_a_st: 0.08576797514358464, dphi_il: -0.15570198730812987, bias: 0.500299030522697}
      stance_knee: {phi_k_st: 0.009813527438020466, dphi_k_st: 0.07337841673491075, bias: 0.06689860122515777}
      swing_knee: {phi_k_sw: 0.08224304654333307, dphi_k_sw: -0.016968030946632923, bias: -0.12580170646083252}
      stance_ankle: {phi_b: -0.02633925733315412, phi_k_st: 0.011293994047228213, phi_a_st: 0.022642368850910772, phi_a_sw: 0.08536942600459005, dphi_t_st: -0.059369179840912285, dphi_il: -0.041667678290193105, dphi_k_st: -0.017228754952388604, dphi_a_st: 0.017858126301338057, dphi_a_sw: 0.009805970496738401, bias: -0.5524013572868094}
      swing_ankle: {phi_a_sw: -0.04407370478933446, dphi_a_sw: -0.02722008439728707, bias: 0.07483651399537622}
      hip_adduction: {phi_a_st: 0.15530045224403638, dphi_a_st: -0.047256141642815844, phi_roll: -0.011880887410955346, phi_yaw: -0.11748101225159459, phi_add: 0.10071225874267331, dphi_roll: 0.12028968353274828, dphi_yaw: 0.1067905006998169, dphi_add: -0.05699215898971236, bias: 0.20085298414855135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9098660470937313, inter_leg: 1.084747940051701, stance_knee: 0.9277647943403456, swing_knee: 0.8497805686909197, stance_ankle: 1.0637736485111935, swing_ankle: 1.0015982112741808, hip_adduction: 1.018897956064896}
    pd_gains:
      upper_body: {kp: 36.854094604901995, kd: 1.0984979540366284}
      inter_leg: {kp: 28.03412512557781, kd: 0.22099228179109937}
      stance_knee: {kp: 39.621795656107025, kd: 1.3391920001313662}
      swing_knee: {kp: 2.78467253102505, kd: 0.09879089606539941}
      stance_ankle: {kp: 34.473508280489185, kd: 0.38205748431592895}
      swing_ankle: {kp: 6.78104570105271, kd: 0.4275066853964178}
      hip_adduction: {kp: 15.537777649218526, kd: 1.0908275301792414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04545258087518146, phi_a_st: -0.19324523120817247, dphi_b: -0.05589469321111803, dphi_k_st: 0.08901181840782132, dphi_k_sw: -0.011725206802831416, dphi_a_st: 0.012954026008005565, bias: -0.47747022518215093}
      inter_leg: {phi_t_st: -0.06639127391520598, phi_il: -0.024313036163954964, phi_k_st: 0.046023348880466906, phi_k_sw: -0.13342894335134245, phi_a_st: 0.09437591536064785, dphi_il: -0.14361103261824903, bias: 0.4908055752564079}
      stance_knee: {phi_k_st: 0.01646104201926625, dphi_k_st: 0.051240852538760887, bias: 0.060463378971630025}
      swing_knee: {phi_k_sw: 0.09947667839961023, dphi_k_sw: 0.003874860759203587, bias: -0.1374007120231869}
      stance_ankle: {phi_b: -0.035259053742385416, phi_k_st: 0.015130430187420512, phi_a_st: 0.03105677272679489, phi_a_sw: 0.10981109006125689, dphi_t_st: -0.06494372837370391, dphi_il: -0.04368270905511633, dphi_k_st: -0.01371761934316245, dphi_a_st: 0.0034866463931793974, dphi_a_sw: -0.0002767150883713843, bias: -0.5532929593039866}
      swing_ankle: {phi_a_sw: -0.029051648263857397, dphi_a_sw: -0.05747473817555302, bias: 0.04736424789430809}
      hip_adduction: {phi_a_st: 0.16965224838419213, dphi_a_st: -0.03354086102122982, phi_roll: -0.016728875698805136, phi_yaw: -0.12225786681991145, phi_add: 0.06848038617636983, dphi_roll: 0.12961244386944057, dphi_yaw: 0.07163833165912738, dphi_add: -0.0824411687504866, bias: 0.18153627355020327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9871113571788355, inter_leg: 1.0175824975505394, stance_knee: 0.9242695009048102, swing_knee: 0.8502774739841104, stance_ankle: 1.0493363415366024, swing_ankle: 0.9962042491863191, hip_adduction: 0.9973857068464284}
    pd_gains:
      upper_body: {kp: 36.85028254658203, kd: 1.093521859626329}
      inter_leg: {kp: 28.034259692793967, kd: 0.19683330381853428}
      stance_knee: {kp: 39.65443344620488, kd: 1.3087806033954494}
      swing_knee: {kp: 2.730227371183886, kd: 0.11665913805148195}
      stance_ankle: {kp: 34.46905859492909, kd: 0.4566250661411681}
      swing_ankle: {kp: 6.784913296340861, kd: 0.4351326485359539}
      hip_adduction: {kp: 15.53546758181631, kd: 1.064652266605041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038796225057073724, phi_a_st: -0.17940340694675388, dphi_b: -0.029134219547066974, dphi_k_st: 0.0993488973779081, dphi_k_sw: -0.009613053280065096, dphi_a_st: -0.0012773872162528616, bias: -0.45436656123803093}
      inter_leg: {phi_t_st: -0.0766875490851096, phi_il: 0.00020510631779221446, phi_k_st: 0.057494769805549815, phi_k_sw: -0.13579965367366234, phi_a_st: 0.09070934553895421, dphi_il: -0.1554786500034675, bias: 0.4831239256656917}
      stance_knee: {phi_k_st: 0.048762515405530865, dphi_k_st: 0.051267787901889454, bias: 0.07629914001349543}
      swing_knee: {phi_k_sw: 0.08177853909841258, dphi_k_sw: 0.02771912405106476, bias: -0.14078053302793478}
      stance_ankle: {phi_b: -0.03853665327011873, phi_k_st: 0.009305176361643809, phi_a_st: 0.04338671528569879, phi_a_sw: 0.11343428298152129, dphi_t_st: -0.025655081258402518, dphi_il: -0.04393574741843309, dphi_k_st: 0.04184795935430728, dphi_a_st: 0.028322567602315524, dphi_a_sw: -0.0046514123830799226, bias: -0.5575684756629508}
      swing_ankle: {phi_a_sw: -0.04287955023918292, dphi_a_sw: -0.06728022399002477, bias: 0.05148232237532733}
      hip_adduction: {phi_a_st: 0.12881702082048405, dphi_a_st: -0.03583112634575901, phi_roll: 0.03697191293476345, phi_yaw: -0.1389499640704718, phi_add: 0.11763199657284752, dphi_roll: 0.11968483554601189, dphi_yaw: 0.07439921977312705, dphi_add: -0.11304668773507119, bias: 0.20094421483708633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9881778512443941, inter_leg: 1.0007450430893017, stance_knee: 0.943195974068437, swing_knee: 0.8547949129572219, stance_ankle: 1.0362974863475565, swing_ankle: 0.9963519479528987, hip_adduction: 0.9894963295965119}
    pd_gains:
      upper_body: {kp: 36.86634039201481, kd: 1.1001773155539492}
      inter_leg: {kp: 28.046141269694893, kd: 0.20910402553840748}
      stance_knee: {kp: 39.64034378413178, kd: 1.3393522033763317}
      swing_knee: {kp: 2.7790007111123844, kd: 0.11605141088820303}
      stance_ankle: {kp: 34.435450926835344, kd: 0.38630969510811536}
      swing_ankle: {kp: 6.783552166455998, kd: 0.43303909292862836}
      hip_adduction: {kp: 15.507148480104602, kd: 1.0449368652763025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06163511189743197, phi_a_st: -0.1786939811271437, dphi_b: -0.0616678860682891, dphi_k_st: 0.06174245139703617, dphi_k_sw: -0.019695186141972878, dphi_a_st: 0.009577187236471371, bias: -0.4653856145399461}
      inter_leg: {phi_t_st: -0.03684692626573048, phi_il: -0.005175777857532219, phi_k_st: 0.05121442176118098, phi_k_sw: -0.1270826272332098, phi_a_st: 0.08016306370907657, dphi_il: -0.14808748385662956, bias: 0.48855325570271607}
      stance_knee: {phi_k_st: 0.01656657562593853, dphi_k_st: 0.03100620876172533, bias: 0.060929120805858904}
      swing_knee: {phi_k_sw: 0.10298897564005, dphi_k_sw: 0.00934668986387117, bias: -0.14165934445069214}
      stance_ankle: {phi_b: -0.05854013875179942, phi_k_st: 0.019066963499155223, phi_a_st: 0.017919786622925996, phi_a_sw: 0.11554146346505509, dphi_t_st: -0.03402080306900823, dphi_il: -0.033748892985160976, dphi_k_st: -0.01460984506584774, dphi_a_st: 0.020403483016031173, dphi_a_sw: 0.0018406801236343336, bias: -0.5409852740645104}
      swing_ankle: {phi_a_sw: -0.08042990672083936, dphi_a_sw: -0.03981893057126095, bias: 0.06981321463526362}
      hip_adduction: {phi_a_st: 0.14928548135832234, dphi_a_st: -0.07032296553447105, phi_roll: -0.009773000680845778, phi_yaw: -0.12260427931100011, phi_add: 0.11085313396517663, dphi_roll: 0.12049888527672992, dphi_yaw: 0.06181084137959302, dphi_add: -0.08131837150789385, bias: 0.21678709392282497}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170612796415036, inter_leg: 1.0020812134060868, stance_knee: 1.0091499533605326, swing_knee: 0.8581804155692696, stance_ankle: 1.0368098455230594, swing_ankle: 0.9941971861612527, hip_adduction: 0.993119262701593}
    pd_gains:
      upper_body: {kp: 36.85593449470285, kd: 1.1299142392836017}
      inter_leg: {kp: 28.022380193340314, kd: 0.22459442385136458}
      stance_knee: {kp: 39.623084191538624, kd: 1.3194021488702474}
      swing_knee: {kp: 2.7394445157996006, kd: 0.09883660179784284}
      stance_ankle: {kp: 34.47126289167779, kd: 0.4502840047639089}
      swing_ankle: {kp: 6.78459943834951, kd: 0.44599772105302554}
      hip_adduction: {kp: 15.515786025174268, kd: 1.0739227252425407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0474497582906074, phi_a_st: -0.18109540830469695, dphi_b: -0.04286621067322692, dphi_k_st: 0.06877278195373801, dphi_k_sw: -0.014965977956197064, dphi_a_st: -0.021939947970271854, bias: -0.46587114514678096}
      inter_leg: {phi_t_st: -0.043575218251903976, phi_il: -0.017872710117935814, phi_k_st: 0.06234311854493466, phi_k_sw: -0.16826420280120075, phi_a_st: 0.07768802159579813, dphi_il: -0.16276610295456215, bias: 0.5053850001705567}
      stance_knee: {phi_k_st: -0.0022756735055911668, dphi_k_st: 0.03254657008007055, bias: 0.08917435275346658}
      swing_knee: {phi_k_sw: 0.0918414653541916, dphi_k_sw: 0.03143102831843633, bias: -0.1416063113522996}
      stance_ankle: {phi_b: -0.061186257600699276, phi_k_st: 0.0034500352758022853, phi_a_st: 0.03137729271489871, phi_a_sw: 0.12451934648113874, dphi_t_st: -0.06630227800740625, dphi_il: -0.03690090225345856, dphi_k_st: 8.934204739331503e-05, dphi_a_st: 0.045975610419701995, dphi_a_sw: 0.003158354399490128, bias: -0.5340955164016682}
      swing_ankle: {phi_a_sw: -0.054025469350475606, dphi_a_sw: -0.07726149240395064, bias: 0.04772398712698076}
      hip_adduction: {phi_a_st: 0.15511645588404016, dphi_a_st: -0.04032298388970576, phi_roll: 0.034288449573621066, phi_yaw: -0.11752762311130074, phi_add: 0.1214200865798282, dphi_roll: 0.12873140609027567, dphi_yaw: 0.07032737016840708, dphi_add: -0.12728769374049556, bias: 0.21215400718261107}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199621959134849, inter_leg: 1.0780142042968308, stance_knee: 0.9388267133748388, swing_knee: 0.8420839521720928, stance_ankle: 1.0567954732864484, swing_ankle: 1.0370409039528192, hip_adduction: 1.0182467097445524}
    pd_gains:
      upper_body: {kp: 36.857808804639845, kd: 1.104047700255622}
      inter_leg: {kp: 28.042280459536638, kd: 0.20241246773063987}
      stance_knee: {kp: 39.63598553004337, kd: 1.2993573921485457}
      swing_knee: {kp: 2.7838808259807566, kd: 0.11209066341133199}
      stance_ankle: {kp: 34.470644676936644, kd: 0.3787195465799621}
      swing_ankle: {kp: 6.781906320739056, kd: 0.43926633374751206}
      hip_adduction: {kp: 15.521744615611004, kd: 1.0426855148022232}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04891914175948303, phi_a_st: -0.18926374259376935, dphi_b: -0.04815363493966801, dphi_k_st: 0.07363648197746517, dphi_k_sw: -0.012706020032884527, dphi_a_st: -0.010387262858569852, bias: -0.45938860211944144}
      inter_leg: {phi_t_st: -0.059023625301812536, phi_il: 0.0068091116828057, phi_k_st: 0.0439949733041229, phi_k_sw: -0.13643127751122003, phi_a_st: 0.06644874333893927, dphi_il: -0.17509943650150742, bias: 0.47852086725154114}
      stance_knee: {phi_k_st: 0.0034678883069976588, dphi_k_st: 0.057611952801295406, bias: 0.060677520565908714}
      swing_knee: {phi_k_sw: 0.09370076516242662, dphi_k_sw: 0.00694558333748811, bias: -0.1316056603781171}
      stance_ankle: {phi_b: -0.0486172023630107, phi_k_st: 0.01402903862739269, phi_a_st: 0.01486616790918762, phi_a_sw: 0.11620347390310226, dphi_t_st: -0.06524159978792289, dphi_il: -0.04181277796625326, dphi_k_st: -0.012284034456175473, dphi_a_st: 0.022445626012432218, dphi_a_sw: -0.0020864693439125942, bias: -0.5604037737000193}
      swing_ankle: {phi_a_sw: -0.04727740833887864, dphi_a_sw: -0.054704517383040684, bias: 0.0490897235747598}
      hip_adduction: {phi_a_st: 0.1444920312552238, dphi_a_st: -0.02289197039826846, phi_roll: 0.010458465158033376, phi_yaw: -0.1348101640029934, phi_add: 0.08366256082061448, dphi_roll: 0.1277773515444673, dphi_yaw: 0.07157869054995974, dphi_add: -0.075364574567358, bias: 0.17447453530677542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9408474915454401, inter_leg: 1.0510187213635862, stance_knee: 0.9938287269910177, swing_knee: 0.8572870444401073, stance_ankle: 1.0323338829371742, swing_ankle: 0.9809958043686727, hip_adduction: 0.9953629800960855}
    pd_gains:
      upper_body: {kp: 36.84293723466148, kd: 1.1203450138639097}
      inter_leg: {kp: 28.026391773364125, kd: 0.21133578242913933}
      stance_knee: {kp: 39.666082863364394, kd: 1.3131655385595151}
      swing_knee: {kp: 2.7383313371403024, kd: 0.11822984983911929}
      stance_ankle: {kp: 34.481727896491975, kd: 0.3762506220870993}
      swing_ankle: {kp: 6.787878462502017, kd: 0.4627257473085764}
      hip_adduction: {kp: 15.541101983912936, kd: 1.0346436035422115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07050087852474576, phi_a_st: -0.18828957812728947, dphi_b: -0.0431204418758106, dphi_k_st: 0.038766180336389414, dphi_k_sw: -0.02131027719663965, dphi_a_st: -0.025922859284023228, bias: -0.4601586784607537}
      inter_leg: {phi_t_st: -0.020075780231041847, phi_il: -0.008362251251637434, phi_k_st: 0.045383224017083786, phi_k_sw: -0.1371077340569829, phi_a_st: 0.05783579416295804, dphi_il: -0.13760707084382193, bias: 0.5037374808773417}
      stance_knee: {phi_k_st: -0.007017032017812302, dphi_k_st: 0.03599661440947656, bias: 0.08195098702827205}
      swing_knee: {phi_k_sw: 0.10070924317048309, dphi_k_sw: -0.013112125036876424, bias: -0.12966773787098038}
      stance_ankle: {phi_b: -0.01620545260744173, phi_k_st: 0.02858041247191102, phi_a_st: 0.02826216045748247, phi_a_sw: 0.11439530552855935, dphi_t_st: -0.05034489188978184, dphi_il: -0.050429143158336596, dphi_k_st: -0.004643797631675923, dphi_a_st: 0.013980945644849389, dphi_a_sw: 0.0031602642499871476, bias: -0.5325630866419395}
      swing_ankle: {phi_a_sw: -0.02580957792985338, dphi_a_sw: -0.03755203196197829, bias: 0.024154112323137057}
      hip_adduction: {phi_a_st: 0.16959740455775835, dphi_a_st: -0.037371284557150344, phi_roll: -0.005964134313549864, phi_yaw: -0.13443900326252234, phi_add: 0.09650245013496511, dphi_roll: 0.14163011808616002, dphi_yaw: 0.05630715536276039, dphi_add: -0.08276635529726911, bias: 0.20126361399675785}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9654153925092667, inter_leg: 1.0243642040936387, stance_knee: 0.9940945324146337, swing_knee: 0.8371180949262729, stance_ankle: 1.0266007285426775, swing_ankle: 1.0291113827764296, hip_adduction: 1.0060689275711168}
    pd_gains:
      upper_body: {kp: 36.855259563078256, kd: 1.1034154184528193}
      inter_leg: {kp: 28.017854414514517, kd: 0.22136915200837878}
      stance_knee: {kp: 39.60802083286947, kd: 1.3092581771449299}
      swing_knee: {kp: 2.7598024567034285, kd: 0.11784742630291856}
      stance_ankle: {kp: 34.44180483041399, kd: 0.44483056525474785}
      swing_ankle: {kp: 6.800916392167454, kd: 0.44092369625656225}
      hip_adduction: {kp: 15.54037437549687, kd: 1.0682497116322973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04543537374197002, phi_a_st: -0.19258234764044663, dphi_b: -0.04977539408118736, dphi_k_st: 0.10893839713763918, dphi_k_sw: 0.003088860214818251, dphi_a_st: -0.014997287078485206, bias: -0.49438982656596725}
      inter_leg: {phi_t_st: -0.048713283568891486, phi_il: -0.01722840633304721, phi_k_st: 0.04207348355591065, phi_k_sw: -0.16160507669995827, phi_a_st: 0.055673502860457906, dphi_il: -0.17584028548169353, bias: 0.4927582104936569}
      stance_knee: {phi_k_st: -0.009577539396911697, dphi_k_st: 0.06697232863778169, bias: 0.08486229163704465}
      swing_knee: {phi_k_sw: 0.09608608059893246, dphi_k_sw: 0.03295535097041891, bias: -0.13757805867007528}
      stance_ankle: {phi_b: -0.04035820917625811, phi_k_st: 0.010091827217790643, phi_a_st: 0.02397425768183896, phi_a_sw: 0.10407840011297717, dphi_t_st: -0.05312334197989235, dphi_il: -0.03598458076013169, dphi_k_st: -0.009552405554269677, dphi_a_st: 0.0034454564199960644, dphi_a_sw: 0.015154391493742689, bias: -0.5387784144758857}
      swing_ankle: {phi_a_sw: -0.0024277473440911653, dphi_a_sw: -0.030069956131939135, bias: 0.05202285322578473}
      hip_adduction: {phi_a_st: 0.15840377321872165, dphi_a_st: -0.07279107354655748, phi_roll: 0.014575904689388252, phi_yaw: -0.12742635706764238, phi_add: 0.11402742578755601, dphi_roll: 0.11954289499675937, dphi_yaw: 0.0845052029782052, dphi_add: -0.07014919994631318, bias: 0.1981321291128058}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9923867435799121, inter_leg: 0.9997595122299979, stance_knee: 0.9384265247038355, swing_knee: 0.8178899509439029, stance_ankle: 1.0362306202141163, swing_ankle: 1.007417062848285, hip_adduction: 0.9786154117156982}
    pd_gains:
      upper_body: {kp: 36.84583840702284, kd: 1.1026537495038553}
      inter_leg: {kp: 28.034715080721465, kd: 0.22349537743720155}
      stance_knee: {kp: 39.642565222203466, kd: 1.3225743006787323}
      swing_knee: {kp: 2.760506503247396, kd: 0.11244113146545692}
      stance_ankle: {kp: 34.453907463489834, kd: 0.36438950909991413}
      swing_ankle: {kp: 6.804408264141644, kd: 0.446994253216523}
      hip_adduction: {kp: 15.508087801982766, kd: 1.034083584892605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041732076780935524, phi_a_st: -0.18079412439144893, dphi_b: -0.0357498691355087, dphi_k_st: 0.07684565404196392, dphi_k_sw: -0.0005536028660068346, dphi_a_st: -0.017240231494136837, bias: -0.4814619377165871}
      inter_leg: {phi_t_st: -0.028296446026271713, phi_il: 0.025937835999862845, phi_k_st: 0.04282494972125975, phi_k_sw: -0.14538157604846155, phi_a_st: 0.05733495856326362, dphi_il: -0.1832157709541899, bias: 0.5020418113646401}
      stance_knee: {phi_k_st: 0.009702957189740218, dphi_k_st: 0.07553435398241301, bias: 0.07620340974469858}
      swing_knee: {phi_k_sw: 0.07495503408207677, dphi_k_sw: -0.017217488479388678, bias: -0.12457400654703057}
      stance_ankle: {phi_b: -0.054024859168961464, phi_k_st: -0.006840048189097016, phi_a_st: 9.710201628587278e-05, phi_a_sw: 0.11545040471943488, dphi_t_st: -0.04845073403371442, dphi_il: -0.04396228418130011, dphi_k_st: 0.02019876547872217, dphi_a_st: 0.010597285037522794, dphi_a_sw: 0.013561181067013796, bias: -0.5512838439878699}
      swing_ankle: {phi_a_sw: -0.042762398479687685, dphi_a_sw: -0.04092110840774502, bias: 0.03667134147954643}
      hip_adduction: {phi_a_st: 0.1533906058824837, dphi_a_st: -0.051370440470299594, phi_roll: 0.004246038688755705, phi_yaw: -0.11589068509106817, phi_add: 0.11334320123221267, dphi_roll: 0.12238389171956164, dphi_yaw: 0.09516187262732448, dphi_add: -0.09260248325335221, bias: 0.1983219739886758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251862208993097, inter_leg: 1.007498283197957, stance_knee: 0.9374825322413277, swing_knee: 0.8713550011005882, stance_ankle: 1.0261759854100607, swing_ankle: 1.005805303541918, hip_adduction: 0.9995583586959771}
    pd_gains:
      upper_body: {kp: 36.8493518176268, kd: 1.1080235593611225}
      inter_leg: {kp: 28.05163904096985, kd: 0.2158493642818088}
      stance_knee: {kp: 39.64479245628687, kd: 1.311621080353971}
      swing_knee: {kp: 2.73622336813396, kd: 0.1206751997436797}
      stance_ankle: {kp: 34.44671622624869, kd: 0.365279519806334}
      swing_ankle: {kp: 6.788083865251286, kd: 0.43998018748649353}
      hip_adduction: {kp: 15.496482264202118, kd: 1.0322775235442547}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049107389738226995, phi_a_st: -0.18103861370220198, dphi_b: -0.03542734400268647, dphi_k_st: 0.07111678750383567, dphi_k_sw: -0.012261034628746358, dphi_a_st: -0.013796481484686953, bias: -0.4641953039720856}
      inter_leg: {phi_t_st: -0.04493898401512181, phi_il: -0.02070568000283554, phi_k_st: 0.05295960717774326, phi_k_sw: -0.15240119726465193, phi_a_st: 0.0766072905659874, dphi_il: -0.18140847756766443, bias: 0.5090526619526264}
      stance_knee: {phi_k_st: -0.006871820085698664, dphi_k_st: 0.039601632104351935, bias: 0.07232896798168817}
      swing_knee: {phi_k_sw: 0.07250491869240877, dphi_k_sw: 0.03597872455127228, bias: -0.12874547144099985}
      stance_ankle: {phi_b: -0.06209201526620253, phi_k_st: -0.01338538563909297, phi_a_st: 0.03101305102238458, phi_a_sw: 0.11713388446067718, dphi_t_st: -0.047770923821791614, dphi_il: -0.03950003403266869, dphi_k_st: 0.017631788489251746, dphi_a_st: 0.0024608265025278624, dphi_a_sw: -0.004132246031977847, bias: -0.5527434126875612}
      swing_ankle: {phi_a_sw: -0.0011643813293314676, dphi_a_sw: -0.027375986062945168, bias: 0.06080245137365966}
      hip_adduction: {phi_a_st: 0.1782039070700091, dphi_a_st: -0.023467749440935413, phi_roll: 0.009795018004448462, phi_yaw: -0.13422946611656955, phi_add: 0.11941039276941548, dphi_roll: 0.11535196498722687, dphi_yaw: 0.06918147290805918, dphi_add: -0.10126921238325108, bias: 0.1995840930081356}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0074360103290823, inter_leg: 1.0225615235865184, stance_knee: 1.0097118148964768, swing_knee: 0.8252691069758578, stance_ankle: 1.0294924430813372, swing_ankle: 1.00389812811855, hip_adduction: 1.0330276316535643}
    pd_gains:
      upper_body: {kp: 36.854805522663746, kd: 1.1150276178799408}
      inter_leg: {kp: 28.022904605605344, kd: 0.19889731817116846}
      stance_knee: {kp: 39.62078510907858, kd: 1.3182093591926252}
      swing_knee: {kp: 2.7342370603758672, kd: 0.10398215815717143}
      stance_ankle: {kp: 34.46601857748018, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.791591797848735, kd: 0.44465029753405283}
      hip_adduction: {kp: 15.54424477367755, kd: 1.085752267531766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043644797718828544, phi_a_st: -0.17363229438044825, dphi_b: -0.04163618225704866, dphi_k_st: 0.10263895568402169, dphi_k_sw: 0.00011756135770595597, dphi_a_st: -0.025173531207760547, bias: -0.45253119445733864}
      inter_leg: {phi_t_st: -0.05116936567824399, phi_il: -0.023318120411967697, phi_k_st: 0.05607969816231676, phi_k_sw: -0.162193858764264, phi_a_st: 0.06392254448904623, dphi_il: -0.12650257121691663, bias: 0.5030584462985352}
      stance_knee: {phi_k_st: 0.027196862660874593, dphi_k_st: 0.09184289721728961, bias: 0.06685977860688237}
      swing_knee: {phi_k_sw: 0.07743297813275092, dphi_k_sw: -0.020765611134862274, bias: -0.1332545791872491}
      stance_ankle: {phi_b: -0.03191572676384261, phi_k_st: 0.011403577444005428, phi_a_st: 0.024304382769809327, phi_a_sw: 0.11871245385437852, dphi_t_st: -0.06584317402969182, dphi_il: -0.0496410775949232, dphi_k_st: -0.00643896000265112, dphi_a_st: 0.044089476084924, dphi_a_sw: 0.002930019374812522, bias: -0.534514854645303}
      swing_ankle: {phi_a_sw: -0.062211954312681034, dphi_a_sw: -0.07455107576582842, bias: 0.051724746348958746}
      hip_adduction: {phi_a_st: 0.15813022446241562, dphi_a_st: -0.05840000856680645, phi_roll: -0.012266372278124396, phi_yaw: -0.12381623825666571, phi_add: 0.12360887983719492, dphi_roll: 0.11135286186344096, dphi_yaw: 0.0574378632046382, dphi_add: -0.11529564710005694, bias: 0.20207966161240176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920644416417013, inter_leg: 1.096510367541064, stance_knee: 1.0170103041624714, swing_knee: 0.8621150032619849, stance_ankle: 1.0292250961678449, swing_ankle: 1.0329217404212734, hip_adduction: 0.9989782218743393}
    pd_gains:
      upper_body: {kp: 36.85558966119042, kd: 1.107908271464716}
      inter_leg: {kp: 28.03155658333425, kd: 0.19852464854154633}
      stance_knee: {kp: 39.66731114975251, kd: 1.3165120046499446}
      swing_knee: {kp: 2.7576034181876667, kd: 0.1184198508316861}
      stance_ankle: {kp: 34.452729084489306, kd: 0.4495837847838685}
      swing_ankle: {kp: 6.788706653827488, kd: 0.4276668847626506}
      hip_adduction: {kp: 15.529672397086893, kd: 1.0649667859659293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046518756235491794, phi_a_st: -0.17925806892256485, dphi_b: -0.04795830529434479, dphi_k_st: 0.0351827015490655, dphi_k_sw: -0.008538973865756402, dphi_a_st: -0.013076340761890827, bias: -0.46806809464747234}
      inter_leg: {phi_t_st: -0.04719084909372855, phi_il: -0.010346935445034804, phi_k_st: 0.04675641233148182, phi_k_sw: -0.1534345366519043, phi_a_st: 0.052134867473828644, dphi_il: -0.16901003475514761, bias: 0.49358332183943715}
      stance_knee: {phi_k_st: 0.041129405008218704, dphi_k_st: 0.08498528092324238, bias: 0.06915287536850162}
      swing_knee: {phi_k_sw: 0.08049907101957, dphi_k_sw: 0.013723498082074752, bias: -0.1500053458265902}
      stance_ankle: {phi_b: -0.027890811511126948, phi_k_st: -0.004235946080517197, phi_a_st: 0.009615811509455098, phi_a_sw: 0.11406842505112241, dphi_t_st: -0.048228929758030586, dphi_il: -0.04713985140244283, dphi_k_st: 0.05158298418097525, dphi_a_st: 0.007883035519870726, dphi_a_sw: 0.001989556592087459, bias: -0.5431977492715203}
      swing_ankle: {phi_a_sw: -0.04967470525015659, dphi_a_sw: -0.06436191382868732, bias: 0.05112115446556821}
      hip_adduction: {phi_a_st: 0.1672755167177374, dphi_a_st: -0.07506872147726801, phi_roll: 0.011905883019541378, phi_yaw: -0.13351630679108176, phi_add: 0.10945219137395455, dphi_roll: 0.12378320817410557, dphi_yaw: 0.08633112686357935, dphi_add: -0.0689269142723814, bias: 0.2039472252772883}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926499705360684, inter_leg: 1.043798158681881, stance_knee: 1.0102693913205287, swing_knee: 0.8437719303203179, stance_ankle: 1.0025120769513538, swing_ankle: 0.9829342353598333, hip_adduction: 1.0060312798467306}
    pd_gains:
      upper_body: {kp: 36.857662867340885, kd: 1.0797687136951217}
      inter_leg: {kp: 28.04365838470992, kd: 0.17428978274021278}
      stance_knee: {kp: 39.642941885038994, kd: 1.2869748510346097}
      swing_knee: {kp: 2.767626518158748, kd: 0.11194132961684934}
      stance_ankle: {kp: 34.447279724719124, kd: 0.3659924087322099}
      swing_ankle: {kp: 6.7809477831260185, kd: 0.4434706106283635}
      hip_adduction: {kp: 15.536023082192683, kd: 1.0730661178204943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06944890054639932, phi_a_st: -0.19000441933642706, dphi_b: -0.034589056002870495, dphi_k_st: 0.0352551072121565, dphi_k_sw: -0.010780677040422952, dphi_a_st: -0.010520289834983269, bias: -0.47041036748289006}
      inter_leg: {phi_t_st: -0.032100407878052996, phi_il: 0.004696024927132669, phi_k_st: 0.0466580512239929, phi_k_sw: -0.13628937676566355, phi_a_st: 0.07183789477447741, dphi_il: -0.1695500083117868, bias: 0.49226804090062515}
      stance_knee: {phi_k_st: 0.0035019186191584915, dphi_k_st: 0.08310879339259127, bias: 0.06876228074225542}
      swing_knee: {phi_k_sw: 0.10056122082498462, dphi_k_sw: -0.02363104670204333, bias: -0.14374266128635635}
      stance_ankle: {phi_b: -0.04995540999690978, phi_k_st: 0.01288749829299115, phi_a_st: 0.03223405311104411, phi_a_sw: 0.10517901516760557, dphi_t_st: -0.033697678036719636, dphi_il: -0.048242956662279644, dphi_k_st: -0.012371803433272833, dphi_a_st: 0.01826906526879095, dphi_a_sw: -0.008172611415874014, bias: -0.5295797391970609}
      swing_ankle: {phi_a_sw: -0.0891763187394512, dphi_a_sw: -0.059016525140940766, bias: 0.06633757105283493}
      hip_adduction: {phi_a_st: 0.15314105142023138, dphi_a_st: -0.06897827050619952, phi_roll: -0.002170410867949522, phi_yaw: -0.12256541299174427, phi_add: 0.10637548161211918, dphi_roll: 0.12195151623602592, dphi_yaw: 0.07039920461308233, dphi_add: -0.08222756171819247, bias: 0.19414434864324745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465531756037722, inter_leg: 1.039579483090968, stance_knee: 0.993314098671997, swing_knee: 0.8467482582533495, stance_ankle: 1.0263602022940337, swing_ankle: 0.9991961250838017, hip_adduction: 1.0159077231002231}
    pd_gains:
      upper_body: {kp: 36.88108197579247, kd: 1.0973978216494837}
      inter_leg: {kp: 28.04356107740908, kd: 0.20052714454319046}
      stance_knee: {kp: 39.63753625874004, kd: 1.3082055409860582}
      swing_knee: {kp: 2.781938875322124, kd: 0.11387799953140143}
      stance_ankle: {kp: 34.471146805053245, kd: 0.39469250058068767}
      swing_ankle: {kp: 6.780571994502116, kd: 0.4063082947932812}
      hip_adduction: {kp: 15.497430772595422, kd: 1.0576478878843703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05663211684880308, phi_a_st: -0.19548510198229702, dphi_b: -0.049405779679107385, dphi_k_st: 0.07778797572897252, dphi_k_sw: -0.013678274279088097, dphi_a_st: -0.01577934835800828, bias: -0.4637809097611172}
      inter_leg: {phi_t_st: -0.02092729920162937, phi_il: 0.011446936395724869, phi_k_st: 0.05399128304822316, phi_k_sw: -0.12175105565505372, phi_a_st: 0.054704386608218504, dphi_il: -0.11823080123696716, bias: 0.49738443142933536}
      stance_knee: {phi_k_st: -0.001663723815502444, dphi_k_st: 0.06094282277924271, bias: 0.0621106167912679}
      swing_knee: {phi_k_sw: 0.0836171429436375, dphi_k_sw: 0.023577492287052575, bias: -0.1441530678931887}
      stance_ankle: {phi_b: -0.06298097859808835, phi_k_st: 0.004272507647860243, phi_a_st: 0.03542402055675481, phi_a_sw: 0.11729158380768268, dphi_t_st: -0.07951244225771427, dphi_il: -0.02171928689538655, dphi_k_st: -0.01683842444440898, dphi_a_st: 0.015165500006815808, dphi_a_sw: 0.0026804926501781115, bias: -0.5617612913653426}
      swing_ankle: {phi_a_sw: -0.07865643498475566, dphi_a_sw: -0.06862768920765215, bias: 0.04418482868858846}
      hip_adduction: {phi_a_st: 0.1335500648711569, dphi_a_st: -0.07375294266105756, phi_roll: -0.008912583128207018, phi_yaw: -0.11998918495946037, phi_add: 0.10807449207660842, dphi_roll: 0.09842747572427285, dphi_yaw: 0.07311759106044292, dphi_add: -0.0898361873467052, bias: 0.21113282544388678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204607513989336, inter_leg: 0.9899574168415197, stance_knee: 0.9316856514207875, swing_knee: 0.8457637241552711, stance_ankle: 1.059434207974383, swing_ankle: 0.9943292412813406, hip_adduction: 0.9906854972440545}
    pd_gains:
      upper_body: {kp: 36.86634039201481, kd: 1.128599879944035}
      inter_leg: {kp: 28.042324341608072, kd: 0.20910402553840748}
      stance_knee: {kp: 39.64479379820863, kd: 1.3207863039814682}
      swing_knee: {kp: 2.7841165756699366, kd: 0.10543483471684814}
      stance_ankle: {kp: 34.47153832895795, kd: 0.3722284816306082}
      swing_ankle: {kp: 6.776123333700728, kd: 0.4353470636693292}
      hip_adduction: {kp: 15.516264041381534, kd: 1.0415845117673608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04655378577354095, phi_a_st: -0.17970126833213687, dphi_b: -0.04348368636030193, dphi_k_st: 0.05746456080121327, dphi_k_sw: -0.009817316487247273, dphi_a_st: 0.004538266280322423, bias: -0.460486391435528}
      inter_leg: {phi_t_st: -0.06719797622707238, phi_il: -0.003955123993690211, phi_k_st: 0.05985256621867293, phi_k_sw: -0.13305467676362148, phi_a_st: 0.07988622322578098, dphi_il: -0.16022956487275458, bias: 0.4982008294270966}
      stance_knee: {phi_k_st: 0.0022439928302243114, dphi_k_st: 0.042849169771457675, bias: 0.07231830829726717}
      swing_knee: {phi_k_sw: 0.09415405627919368, dphi_k_sw: 0.008426981836920231, bias: -0.12644127631993124}
      stance_ankle: {phi_b: -0.03309005599272236, phi_k_st: -0.00024611603672040623, phi_a_st: 0.027262855913339278, phi_a_sw: 0.095090347314893, dphi_t_st: -0.06419693837141571, dphi_il: -0.04357583033152945, dphi_k_st: -0.019821390500209694, dphi_a_st: -0.012340947340823374, dphi_a_sw: 0.00630148934768603, bias: -0.5409852740645104}
      swing_ankle: {phi_a_sw: -0.03623770521097565, dphi_a_sw: -0.03981893057126095, bias: 0.049280396033864915}
      hip_adduction: {phi_a_st: 0.1607448602507498, dphi_a_st: -0.03619331342458553, phi_roll: 0.009295018242216978, phi_yaw: -0.11705797183560272, phi_add: 0.09941566200670482, dphi_roll: 0.11601854234838291, dphi_yaw: 0.0744208888730881, dphi_add: -0.05769849780701953, bias: 0.17611657656824614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9197560117066932, inter_leg: 1.0021873964144083, stance_knee: 0.9381450972193534, swing_knee: 0.8619547994967536, stance_ankle: 1.0319972886407618, swing_ankle: 0.9942290633348821, hip_adduction: 0.9938654529856884}
    pd_gains:
      upper_body: {kp: 36.871583219665666, kd: 1.1325862918048375}
      inter_leg: {kp: 28.050316894700202, kd: 0.2079608144582446}
      stance_knee: {kp: 39.6650121539178, kd: 1.3099829363679494}
      swing_knee: {kp: 2.756336444508065, kd: 0.1181105372259427}
      stance_ankle: {kp: 34.43887950934043, kd: 0.3781771698403182}
      swing_ankle: {kp: 6.790790344383844, kd: 0.4212616917175512}
      hip_adduction: {kp: 15.523835480208025, kd: 1.0708778862296837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05327107908151929, phi_a_st: -0.189245182279741, dphi_b: -0.04402225383593002, dphi_k_st: 0.0679114699091717, dphi_k_sw: -0.005642562272175339, dphi_a_st: -0.009115229699552684, bias: -0.46499363336112143}
      inter_leg: {phi_t_st: -0.047689588143149754, phi_il: -0.01919023787820859, phi_k_st: 0.055849026556494284, phi_k_sw: -0.12744171594857828, phi_a_st: 0.056271765026583966, dphi_il: -0.15106328877287067, bias: 0.4897281229710683}
      stance_knee: {phi_k_st: 0.015238541916009601, dphi_k_st: 0.08073023810512947, bias: 0.07679857514170152}
      swing_knee: {phi_k_sw: 0.08862485556172323, dphi_k_sw: 0.018563172968020552, bias: -0.13734573708026435}
      stance_ankle: {phi_b: -0.038659441565270174, phi_k_st: -0.003046178617536784, phi_a_st: 0.028200251192940177, phi_a_sw: 0.0962743460679711, dphi_t_st: -0.06258290666926636, dphi_il: -0.03974009777622332, dphi_k_st: -0.0018586045585849238, dphi_a_st: 0.022729970076286767, dphi_a_sw: -0.0014703466020210638, bias: -0.5407322743000759}
      swing_ankle: {phi_a_sw: -0.07881236493587779, dphi_a_sw: -0.046141916784318025, bias: 0.06606180604096545}
      hip_adduction: {phi_a_st: 0.15044315334958372, dphi_a_st: -0.02387928103338816, phi_roll: -0.01549557744958677, phi_yaw: -0.12198820597591546, phi_add: 0.08717760418088948, dphi_roll: 0.13498569951264247, dphi_yaw: 0.07120528408056036, dphi_add: -0.07522948826977094, bias: 0.2110801328152897}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170986906442067, inter_leg: 1.005821009302024, stance_knee: 0.9465940336082744, swing_knee: 0.8566303971950013, stance_ankle: 1.0352001970221167, swing_ankle: 1.007465882594109, hip_adduction: 1.0067294593724554}
    pd_gains:
      upper_body: {kp: 36.856151919085185, kd: 1.1224535270275529}
      inter_leg: {kp: 28.05023543110935, kd: 0.21222302711231997}
      stance_knee: {kp: 39.618891047476396, kd: 1.3224783424767814}
      swing_knee: {kp: 2.733957981618079, kd: 0.11390587848805206}
      stance_ankle: {kp: 34.47359979978045, kd: 0.36905525688806173}
      swing_ankle: {kp: 6.792205736093086, kd: 0.4535243199339839}
      hip_adduction: {kp: 15.541360182843805, kd: 1.0483657906776458}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06554498635915945, phi_a_st: -0.1915584238296773, dphi_b: -0.02796889987719163, dphi_k_st: 0.10830635133134163, dphi_k_sw: -0.01656148504228901, dphi_a_st: -0.025735866331824758, bias: -0.46930360418682304}
      inter_leg: {phi_t_st: -0.07016393052657516, phi_il: -0.01502960903844466, phi_k_st: 0.04666400444958926, phi_k_sw: -0.16674041989491478, phi_a_st: 0.07156501719542402, dphi_il: -0.1609393932108207, bias: 0.4937380481679242}
      stance_knee: {phi_k_st: 0.012760783043569502, dphi_k_st: 0.02444568792577779, bias: 0.08211044730025187}
      swing_knee: {phi_k_sw: 0.08841373075626748, dphi_k_sw: 0.019350059204482167, bias: -0.13354408365735015}
      stance_ankle: {phi_b: -0.03236470044152519, phi_k_st: 0.02814332364375184, phi_a_st: 0.08659233266420345, phi_a_sw: 0.09933304023265492, dphi_t_st: -0.0741983820168496, dphi_il: -0.04849369865081207, dphi_k_st: 0.0028137673664996123, dphi_a_st: -0.0013323524686555664, dphi_a_sw: 0.012108296958009503, bias: -0.5345374366762587}
      swing_ankle: {phi_a_sw: -0.0009322611800550865, dphi_a_sw: -0.02803599992763093, bias: 0.07503079380827588}
      hip_adduction: {phi_a_st: 0.16916429093824822, dphi_a_st: -0.028056555427005164, phi_roll: 0.01581464401670414, phi_yaw: -0.13668585714980971, phi_add: 0.113618483854303, dphi_roll: 0.13523876774294546, dphi_yaw: 0.06471370631754941, dphi_add: -0.07306120916109533, bias: 0.21550878857718708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9497651334988182, inter_leg: 0.9972171834425569, stance_knee: 0.9344849003427048, swing_knee: 0.8513219321858135, stance_ankle: 1.0078397184093004, swing_ankle: 0.9928825840506234, hip_adduction: 0.9995059602455627}
    pd_gains:
      upper_body: {kp: 36.8732733314788, kd: 1.1015261924628992}
      inter_leg: {kp: 28.038552194371725, kd: 0.2032976553283621}
      stance_knee: {kp: 39.64262045581403, kd: 1.2884705710156057}
      swing_knee: {kp: 2.741714984865956, kd: 0.1236428588756243}
      stance_ankle: {kp: 34.43673916405694, kd: 0.3887880159416264}
      swing_ankle: {kp: 6.803785875537232, kd: 0.4332535673689575}
      hip_adduction: {kp: 15.511889568835091, kd: 1.0426087070997219}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0644083874038248, phi_a_st: -0.17179528304097183, dphi_b: -0.034816017307669034, dphi_k_st: 0.06329537180843661, dphi_k_sw: -0.006729951487641468, dphi_a_st: 0.0029236768925786534, bias: -0.47079967546004736}
      inter_leg: {phi_t_st: -0.04175481922602283, phi_il: -0.010230625129477172, phi_k_st: 0.04808155692060347, phi_k_sw: -0.14647714888462735, phi_a_st: 0.05104035744881404, dphi_il: -0.14338594218662212, bias: 0.4836485419481283}
      stance_knee: {phi_k_st: 0.027041275952173503, dphi_k_st: 0.05870451033892714, bias: 0.07077219062470695}
      swing_knee: {phi_k_sw: 0.10402737664984746, dphi_k_sw: -0.02020546274715163, bias: -0.12874158726790094}
      stance_ankle: {phi_b: -0.059108446226934445, phi_k_st: 0.021060361000997074, phi_a_st: 0.013954630547561978, phi_a_sw: 0.08290947773184205, dphi_t_st: -0.030931180604560245, dphi_il: -0.027464117600170826, dphi_k_st: -0.009173245966872572, dphi_a_st: 0.010270359928976324, dphi_a_sw: -3.296607075390051e-05, bias: -0.5391804578590048}
      swing_ankle: {phi_a_sw: -0.07578327704689132, dphi_a_sw: -0.036069607576492774, bias: 0.0646723501532189}
      hip_adduction: {phi_a_st: 0.16157561811848603, dphi_a_st: -0.04603924414947011, phi_roll: -0.020535205878005107, phi_yaw: -0.11844817831053517, phi_add: 0.10220393582266096, dphi_roll: 0.13561279005968654, dphi_yaw: 0.091580860388037, dphi_add: -0.08360728334326582, bias: 0.2017018373758501}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9753813187172492, inter_leg: 1.0021028922435917, stance_knee: 1.0139009671883716, swing_knee: 0.8549168194601464, stance_ankle: 1.0139649577811685, swing_ankle: 0.98699831328165, hip_adduction: 1.0062745870500354}
    pd_gains:
      upper_body: {kp: 36.86070201975723, kd: 1.096275661667476}
      inter_leg: {kp: 28.038477583667355, kd: 0.20992306041220507}
      stance_knee: {kp: 39.61463504869951, kd: 1.3143014759115834}
      swing_knee: {kp: 2.769498332446824, kd: 0.11511484399339686}
      stance_ankle: {kp: 34.43985265544658, kd: 0.44136443712815376}
      swing_ankle: {kp: 6.798687702056051, kd: 0.4183595861394908}
      hip_adduction: {kp: 15.53883664759692, kd: 1.0453865093665042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05222322135900254, phi_a_st: -0.16474165817753517, dphi_b: -0.04178969437900932, dphi_k_st: 0.11410232361153952, dphi_k_sw: -0.0038353098545736973, dphi_a_st: -0.030374114666046035, bias: -0.47053109124452436}
      inter_leg: {phi_t_st: -0.03358072801230276, phi_il: -0.013689573845139401, phi_k_st: 0.04651494260395456, phi_k_sw: -0.1601799051150876, phi_a_st: 0.06420891924438805, dphi_il: -0.15192720386261793, bias: 0.48947587206030785}
      stance_knee: {phi_k_st: 0.026798009074459454, dphi_k_st: 0.03219806897117908, bias: 0.07085261995257404}
      swing_knee: {phi_k_sw: 0.07269459823856429, dphi_k_sw: 0.006112603785552484, bias: -0.1426794647798417}
      stance_ankle: {phi_b: -0.018682575747174666, phi_k_st: 0.023811587149022838, phi_a_st: 0.07682225446077498, phi_a_sw: 0.11491286388690176, dphi_t_st: -0.05627664746856057, dphi_il: -0.036304340704367145, dphi_k_st: -0.00632929634311768, dphi_a_st: 0.04068358689923186, dphi_a_sw: -0.006322189335879065, bias: -0.5461589088682398}
      swing_ankle: {phi_a_sw: -0.00383170352258215, dphi_a_sw: -0.07233972683252396, bias: 0.05928574970421282}
      hip_adduction: {phi_a_st: 0.1610330807204944, dphi_a_st: -0.051029223847430215, phi_roll: -0.01220977817614611, phi_yaw: -0.12107124934539301, phi_add: 0.11967852101653602, dphi_roll: 0.11164292330442661, dphi_yaw: 0.08754172974820057, dphi_add: -0.08301672103356325, bias: 0.20923418956621048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9873309558714521, inter_leg: 1.003053575387209, stance_knee: 0.9392974791987277, swing_knee: 0.8537834486108693, stance_ankle: 1.0313865445628148, swing_ankle: 0.9963519479528987, hip_adduction: 0.9894963295965119}
    pd_gains:
      upper_body: {kp: 36.87871046964128, kd: 1.101841032612333}
      inter_leg: {kp: 28.028138400230496, kd: 0.20326581693231144}
      stance_knee: {kp: 39.64051595156788, kd: 1.3393522033763317}
      swing_knee: {kp: 2.7790007111123844, kd: 0.11637376491865994}
      stance_ankle: {kp: 34.45487133879904, kd: 0.39159018659405975}
      swing_ankle: {kp: 6.785175977569986, kd: 0.4118021974850202}
      hip_adduction: {kp: 15.507148480104602, kd: 1.0771570228996055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04795839382213638, phi_a_st: -0.1786939811271437, dphi_b: -0.0616678860682891, dphi_k_st: 0.05910301393608684, dphi_k_sw: -0.019695186141972878, dphi_a_st: 0.001129244574384911, bias: -0.4594623050418672}
      inter_leg: {phi_t_st: -0.03684692626573048, phi_il: -0.012658598851913694, phi_k_st: 0.04613331686343635, phi_k_sw: -0.1429833468125775, phi_a_st: 0.0736915862632664, dphi_il: -0.14808748385662956, bias: 0.48855325570271607}
      stance_knee: {phi_k_st: 0.02165120902236463, dphi_k_st: 0.03100620876172533, bias: 0.060929120805858904}
      swing_knee: {phi_k_sw: 0.09388329104868295, dphi_k_sw: 0.00934668986387117, bias: -0.14222092347856402}
      stance_ankle: {phi_b: -0.06192496671477399, phi_k_st: 0.00947768630046509, phi_a_st: 0.01964491830292629, phi_a_sw: 0.11208841406506391, dphi_t_st: -0.03402080306900823, dphi_il: -0.033748892985160976, dphi_k_st: -0.01460984506584774, dphi_a_st: -0.023608409965968885, dphi_a_sw: 0.0018406801236343336, bias: -0.5507167063356674}
      swing_ankle: {phi_a_sw: -0.044968307021396606, dphi_a_sw: -0.04023425080604065, bias: 0.06424377747482252}
      hip_adduction: {phi_a_st: 0.15022385048972858, dphi_a_st: -0.04712563242522965, phi_roll: 0.006542651689700316, phi_yaw: -0.13706665220558775, phi_add: 0.11085313396517663, dphi_roll: 0.12049888527672992, dphi_yaw: 0.0728719429786672, dphi_add: -0.08402608836680502, bias: 0.20110106634790517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9831629845068702, inter_leg: 1.005812015965726, stance_knee: 0.9817136913280871, swing_knee: 0.8669940470763429, stance_ankle: 1.0490349147849896, swing_ankle: 0.9904266848940397, hip_adduction: 1.017877889667286}
    pd_gains:
      upper_body: {kp: 36.850476795659475, kd: 1.1135662790548155}
      inter_leg: {kp: 28.03008396996234, kd: 0.2269218282199968}
      stance_knee: {kp: 39.646214101272456, kd: 1.3249135383399582}
      swing_knee: {kp: 2.772849669253074, kd: 0.11118482998818412}
      stance_ankle: {kp: 34.47452739043401, kd: 0.4414767215543585}
      swing_ankle: {kp: 6.793202977211291, kd: 0.41791679788569525}
      hip_adduction: {kp: 15.520302061570037, kd: 1.072441257038216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05332522657990868, phi_a_st: -0.178042530733224, dphi_b: -0.0323463722976292, dphi_k_st: 0.06508120151866482, dphi_k_sw: -0.002985835508743202, dphi_a_st: 0.0012712421823903447, bias: -0.4696006004374883}
      inter_leg: {phi_t_st: -0.04431645451384079, phi_il: -0.016936936752702338, phi_k_st: 0.04753572943285261, phi_k_sw: -0.15593510674880515, phi_a_st: 0.07626950419230209, dphi_il: -0.14709080119509232, bias: 0.49520915436444046}
      stance_knee: {phi_k_st: -0.002198899288857913, dphi_k_st: 0.0654732883324873, bias: 0.08654512964947202}
      swing_knee: {phi_k_sw: 0.0938536245492965, dphi_k_sw: 0.011140322955066579, bias: -0.14105455685111573}
      stance_ankle: {phi_b: -0.0522532923762632, phi_k_st: 0.010161896626991147, phi_a_st: 0.029431679484159746, phi_a_sw: 0.10655416656379245, dphi_t_st: -0.07535679162588943, dphi_il: -0.03266760816116023, dphi_k_st: -0.006767875727354789, dphi_a_st: 0.04570272067995881, dphi_a_sw: -0.003328224028780658, bias: -0.5291608658598779}
      swing_ankle: {phi_a_sw: -0.04644031766419541, dphi_a_sw: -0.03267032662915198, bias: 0.038031573047348645}
      hip_adduction: {phi_a_st: 0.15855549974268707, dphi_a_st: -0.08559563724776025, phi_roll: 0.004799972472313698, phi_yaw: -0.12258904325623286, phi_add: 0.1162765193909239, dphi_roll: 0.10231586982467307, dphi_yaw: 0.08926797333520291, dphi_add: -0.0806679962373099, bias: 0.16421836025144354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9830456324370725, inter_leg: 0.9910067435419145, stance_knee: 0.9352172106224453, swing_knee: 0.8631241047210039, stance_ankle: 1.0305756657801095, swing_ankle: 0.995860235542261, hip_adduction: 1.0137308794575821}
    pd_gains:
      upper_body: {kp: 36.844122016129525, kd: 1.0942876168237372}
      inter_leg: {kp: 28.048603355259154, kd: 0.18391318306185941}
      stance_knee: {kp: 39.62064647014786, kd: 1.2939441981532247}
      swing_knee: {kp: 2.7673000857884893, kd: 0.11422773679000588}
      stance_ankle: {kp: 34.45419619266625, kd: 0.38110759399604327}
      swing_ankle: {kp: 6.78968601469399, kd: 0.45127224996628534}
      hip_adduction: {kp: 15.526057523256451, kd: 1.0421696360368748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05238371841737893, phi_a_st: -0.18207002580832324, dphi_b: -0.04533448082143847, dphi_k_st: 0.0587060719155731, dphi_k_sw: -0.02116446610738066, dphi_a_st: 0.003588434943360117, bias: -0.4392010226573444}
      inter_leg: {phi_t_st: -0.07304417371527903, phi_il: -0.019032273927062728, phi_k_st: 0.054622419398955895, phi_k_sw: -0.14828373799681424, phi_a_st: 0.08037370266071578, dphi_il: -0.17807856095561825, bias: 0.4974698688511467}
      stance_knee: {phi_k_st: -0.006521999404178491, dphi_k_st: 0.041453116177046945, bias: 0.06012273329538633}
      swing_knee: {phi_k_sw: 0.09492520250546754, dphi_k_sw: 0.0189966220676187, bias: -0.13503075487301452}
      stance_ankle: {phi_b: -0.0202801926757801, phi_k_st: 0.008003432481751418, phi_a_st: 0.01677640985752375, phi_a_sw: 0.12731339591892393, dphi_t_st: -0.07258196187911718, dphi_il: -0.024316107669643625, dphi_k_st: -0.01272380216097052, dphi_a_st: 0.020321024657666966, dphi_a_sw: 0.002261933480391895, bias: -0.5333948488741583}
      swing_ankle: {phi_a_sw: -0.04282713190941144, dphi_a_sw: -0.036883211788126605, bias: 0.05338528465993906}
      hip_adduction: {phi_a_st: 0.15732640337451925, dphi_a_st: -0.06539783142926331, phi_roll: -0.012861287920443523, phi_yaw: -0.14008244693913238, phi_add: 0.10455695267743145, dphi_roll: 0.13641973052038697, dphi_yaw: 0.06937823365634084, dphi_add: -0.08387386538186305, bias: 0.2019104474968548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9821963734880466, inter_leg: 1.00461863275118, stance_knee: 0.9482234338932931, swing_knee: 0.8651347308873331, stance_ankle: 1.0308031401789435, swing_ankle: 1.0036251938686032, hip_adduction: 1.0211230933247142}
    pd_gains:
      upper_body: {kp: 36.87155556707171, kd: 1.104745418588123}
      inter_leg: {kp: 28.044066210242647, kd: 0.17353372001535522}
      stance_knee: {kp: 39.640247333249874, kd: 1.2991066263196114}
      swing_knee: {kp: 2.768820902727279, kd: 0.10703808127454853}
      stance_ankle: {kp: 34.45266984271726, kd: 0.3731573201302105}
      swing_ankle: {kp: 6.785948466392008, kd: 0.44191345134372445}
      hip_adduction: {kp: 15.528617641157695, kd: 1.0290742020967165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046578197106327116, phi_a_st: -0.1839688751603448, dphi_b: -0.046593855902529076, dphi_k_st: 0.0746273128144151, dphi_k_sw: -0.026386443830483233, dphi_a_st: -0.010240584904495299, bias: -0.4470342838848894}
      inter_leg: {phi_t_st: -0.04762682536703188, phi_il: -0.014078242555858593, phi_k_st: 0.056312839708237084, phi_k_sw: -0.1429777463201601, phi_a_st: 0.08857670976148163, dphi_il: -0.18246284988278605, bias: 0.49029126944520685}
      stance_knee: {phi_k_st: 0.004970361822262258, dphi_k_st: 0.04799917578521339, bias: 0.06162347809345284}
      swing_knee: {phi_k_sw: 0.09252577446061921, dphi_k_sw: 0.017976052893688484, bias: -0.13759352994809337}
      stance_ankle: {phi_b: -0.03221036231607709, phi_k_st: 0.012781645100008118, phi_a_st: 0.028306514349500208, phi_a_sw: 0.1264749525127832, dphi_t_st: -0.05872164929815494, dphi_il: -0.020460517562267206, dphi_k_st: -0.023113982006967005, dphi_a_st: -0.0013182610813874621, dphi_a_sw: 0.01862295805841763, bias: -0.5365660532851133}
      swing_ankle: {phi_a_sw: -0.04653281192647833, dphi_a_sw: -0.036269495892642396, bias: 0.06935337641950114}
      hip_adduction: {phi_a_st: 0.16183320786323357, dphi_a_st: -0.07089606111792877, phi_roll: -0.010442285682914935, phi_yaw: -0.11915557562001487, phi_add: 0.0931550989564174, dphi_roll: 0.1398569201474742, dphi_yaw: 0.06495095829502175, dphi_add: -0.11677480811686093, bias: 0.2009170991285075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089291981223419, inter_leg: 1.0368453770985808, stance_knee: 0.9892108345036824, swing_knee: 0.8352406426022151, stance_ankle: 1.0206538814661088, swing_ankle: 1.018986172876073, hip_adduction: 1.0052858547531098}
    pd_gains:
      upper_body: {kp: 36.86367683215039, kd: 1.115018252672529}
      inter_leg: {kp: 28.03490604579508, kd: 0.21529194095484766}
      stance_knee: {kp: 39.620211651183816, kd: 1.3145954170938472}
      swing_knee: {kp: 2.7362111654249897, kd: 0.12098117493201319}
      stance_ankle: {kp: 34.45962103686848, kd: 0.3758370769774164}
      swing_ankle: {kp: 6.7796573217353995, kd: 0.4508872912896828}
      hip_adduction: {kp: 15.528967935085218, kd: 1.0694826226931284}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0394327624182917, phi_a_st: -0.18313941447976828, dphi_b: -0.04259495364378827, dphi_k_st: 0.033250142693113736, dphi_k_sw: 0.004965357541681737, dphi_a_st: -0.009453425548263403, bias: -0.4628741247746281}
      inter_leg: {phi_t_st: -0.05008619126683328, phi_il: 0.028582376190348945, phi_k_st: 0.05476791799095014, phi_k_sw: -0.14987336141687832, phi_a_st: 0.061071573499991844, dphi_il: -0.1731254782153381, bias: 0.5004303948638406}
      stance_knee: {phi_k_st: -0.007526472434594854, dphi_k_st: 0.0752547431150068, bias: 0.09507848736952502}
      swing_knee: {phi_k_sw: 0.08747166807082163, dphi_k_sw: -0.031224524040666533, bias: -0.13936567313251794}
      stance_ankle: {phi_b: -0.03807351139716071, phi_k_st: 0.009522996123335615, phi_a_st: 0.03184618662523505, phi_a_sw: 0.1177016298359088, dphi_t_st: -0.0556014905307722, dphi_il: -0.03928829740762584, dphi_k_st: 0.003040942884589673, dphi_a_st: 0.0069934139778194265, dphi_a_sw: 0.002433409402476451, bias: -0.529118875153814}
      swing_ankle: {phi_a_sw: -0.001985834923440226, dphi_a_sw: -0.030457450429453806, bias: 0.043285842429586496}
      hip_adduction: {phi_a_st: 0.15691087065433829, dphi_a_st: -0.07351342924979498, phi_roll: 0.015121063852583466, phi_yaw: -0.11733119315397655, phi_add: 0.12443561487920049, dphi_roll: 0.10838526175531482, dphi_yaw: 0.06768571556386584, dphi_add: -0.07374003463860648, bias: 0.20421255547383507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9422855945314645, inter_leg: 1.0466489943596995, stance_knee: 0.9919672234794664, swing_knee: 0.8619048444443519, stance_ankle: 1.0236956658607197, swing_ankle: 0.9951260754912912, hip_adduction: 1.010038184534069}
    pd_gains:
      upper_body: {kp: 36.888950774941385, kd: 1.0997660037411343}
      inter_leg: {kp: 28.050019457416084, kd: 0.2084894536894694}
      stance_knee: {kp: 39.64280008553885, kd: 1.3027769639387476}
      swing_knee: {kp: 2.780493019254936, kd: 0.11408906656348161}
      stance_ankle: {kp: 34.472391986679575, kd: 0.38365313069845725}
      swing_ankle: {kp: 6.795648983207692, kd: 0.4089583686221103}
      hip_adduction: {kp: 15.494232785419795, kd: 1.0521941358288356}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05406659183120551, phi_a_st: -0.190746701641013, dphi_b: -0.05204767514432342, dphi_k_st: 0.06576752337434497, dphi_k_sw: -0.008209053369214632, dphi_a_st: -0.011126636107091048, bias: -0.46097021927220205}
      inter_leg: {phi_t_st: -0.020911110730203703, phi_il: 0.014069380331239226, phi_k_st: 0.05474094936772295, phi_k_sw: -0.12953252896574521, phi_a_st: 0.056953737836963454, dphi_il: -0.12575120906578988, bias: 0.498749710243302}
      stance_knee: {phi_k_st: -0.002247410636880369, dphi_k_st: 0.06118965139242791, bias: 0.06391223034186654}
      swing_knee: {phi_k_sw: 0.08709006020992287, dphi_k_sw: 0.01931356475484426, bias: -0.1382542755002513}
      stance_ankle: {phi_b: -0.05005704665269686, phi_k_st: 0.020486546476211502, phi_a_st: 0.03764409720043495, phi_a_sw: 0.11304071452903605, dphi_t_st: -0.07564286695427082, dphi_il: -0.0267102268871596, dphi_k_st: -0.00814595085168733, dphi_a_st: 0.01567984472021395, dphi_a_sw: 0.0020139666588722327, bias: -0.5585407811562889}
      swing_ankle: {phi_a_sw: -0.07892087401571783, dphi_a_sw: -0.0714041071344096, bias: 0.04032046496548727}
      hip_adduction: {phi_a_st: 0.1409032674709488, dphi_a_st: -0.06926828032304122, phi_roll: -0.005496952276319216, phi_yaw: -0.11552685983072386, phi_add: 0.1123305706841375, dphi_roll: 0.09397851086074464, dphi_yaw: 0.07402175747267452, dphi_add: -0.086828082379863, bias: 0.20731617032745847}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9925749771200055, inter_leg: 1.0226567377872782, stance_knee: 0.9967384903649388, swing_knee: 0.8565825623117092, stance_ankle: 1.021710178675104, swing_ankle: 1.0261387482133635, hip_adduction: 1.0198903706465607}
    pd_gains:
      upper_body: {kp: 36.84523629138903, kd: 1.1072696788162137}
      inter_leg: {kp: 28.031742074148273, kd: 0.2228670678662486}
      stance_knee: {kp: 39.62557552789118, kd: 1.3050976213010617}
      swing_knee: {kp: 2.7597446271532258, kd: 0.13954106851361595}
      stance_ankle: {kp: 34.45355876421017, kd: 0.3780607556944972}
      swing_ankle: {kp: 6.805928235424636, kd: 0.44078637597822257}
      hip_adduction: {kp: 15.538600657280464, kd: 1.0657028118385565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04269541797333692, phi_a_st: -0.1900374491114314, dphi_b: -0.04587763953739962, dphi_k_st: 0.09542328255647475, dphi_k_sw: 0.000285398490103064, dphi_a_st: -0.014449955586191152, bias: -0.45462008401759024}
      inter_leg: {phi_t_st: -0.025079777467274706, phi_il: -0.0241162383656923, phi_k_st: 0.048600544569362226, phi_k_sw: -0.15430652332165512, phi_a_st: 0.07010688184907292, dphi_il: -0.13416952176909344, bias: 0.5009564219856584}
      stance_knee: {phi_k_st: 0.005579297123722001, dphi_k_st: 0.06134514231869171, bias: 0.0770627540701143}
      swing_knee: {phi_k_sw: 0.08481388533630876, dphi_k_sw: -0.013750507501202078, bias: -0.12846205563890756}
      stance_ankle: {phi_b: -0.019603947853613423, phi_k_st: 0.009034404947109224, phi_a_st: -0.008001147303786076, phi_a_sw: 0.1389829298302625, dphi_t_st: -0.07671830756323192, dphi_il: -0.04778010461964094, dphi_k_st: 0.002259425887814086, dphi_a_st: 0.04653639884161922, dphi_a_sw: 0.02248038614801106, bias: -0.5549025740907609}
      swing_ankle: {phi_a_sw: -0.04294507048977271, dphi_a_sw: -0.029201638638253986, bias: 0.03416497397051143}
      hip_adduction: {phi_a_st: 0.15888325133545372, dphi_a_st: -0.04607125457868774, phi_roll: 0.03144720238676284, phi_yaw: -0.13122924297387564, phi_add: 0.12227911068634312, dphi_roll: 0.10754213581576158, dphi_yaw: 0.08860277720084328, dphi_add: -0.10435957830290969, bias: 0.15094466715504884}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9744983039276429, inter_leg: 1.0308864109185647, stance_knee: 0.9775446987478862, swing_knee: 0.8392171890617649, stance_ankle: 1.0349277779014159, swing_ankle: 1.0355335354630386, hip_adduction: 1.0036308719949696}
    pd_gains:
      upper_body: {kp: 36.85686709560609, kd: 1.117633573074617}
      inter_leg: {kp: 28.036257249111117, kd: 0.20895647047977306}
      stance_knee: {kp: 39.66380695726047, kd: 1.3108144736954104}
      swing_knee: {kp: 2.75806838317447, kd: 0.11628687451201732}
      stance_ankle: {kp: 34.44023526233008, kd: 0.37590414870303485}
      swing_ankle: {kp: 6.791224858960724, kd: 0.4285392993242771}
      hip_adduction: {kp: 15.526085048603784, kd: 1.0614527491601136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040877322753107834, phi_a_st: -0.18012258412663237, dphi_b: -0.05254409326219484, dphi_k_st: 0.039575816312063694, dphi_k_sw: -0.015315559781060275, dphi_a_st: -0.014616601135776383, bias: -0.4956949582518691}
      inter_leg: {phi_t_st: -0.057924729061990136, phi_il: 0.02078285736796228, phi_k_st: 0.05046913779140152, phi_k_sw: -0.15996863921771431, phi_a_st: 0.06294908485545285, dphi_il: -0.17112752793676783, bias: 0.5003448485672453}
      stance_knee: {phi_k_st: -0.013147362845233435, dphi_k_st: 0.07811449345901583, bias: 0.09240549435784971}
      swing_knee: {phi_k_sw: 0.07808444840385456, dphi_k_sw: -0.026546457598988698, bias: -0.1431765536725503}
      stance_ankle: {phi_b: -0.03772990082844277, phi_k_st: 0.005148384673771402, phi_a_st: 0.018382686273497664, phi_a_sw: 0.12042367782066316, dphi_t_st: -0.056015153496330246, dphi_il: -0.04404847628078207, dphi_k_st: 0.044925361882421966, dphi_a_st: 0.010044493383346918, dphi_a_sw: -0.012482197071728252, bias: -0.5583772043091163}
      swing_ankle: {phi_a_sw: -0.048700402541983, dphi_a_sw: -0.028347854192590248, bias: 0.05230828199424882}
      hip_adduction: {phi_a_st: 0.1709525198149462, dphi_a_st: -0.08876991871353505, phi_roll: 0.009986228201248755, phi_yaw: -0.12178303161926815, phi_add: 0.10609768720449664, dphi_roll: 0.1298426698876522, dphi_yaw: 0.08655095483715802, dphi_add: -0.07960442007137214, bias: 0.2059863750132089}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395625885114359, inter_leg: 1.0387755714172522, stance_knee: 1.010385630438352, swing_knee: 0.8489275237238034, stance_ankle: 1.0078901711864237, swing_ankle: 0.9852117009453727, hip_adduction: 1.010162357747303}
    pd_gains:
      upper_body: {kp: 36.85879002277094, kd: 1.1145966243709216}
      inter_leg: {kp: 28.02828844590169, kd: 0.19278743759911404}
      stance_knee: {kp: 39.64649053903307, kd: 1.2911812457028355}
      swing_knee: {kp: 2.740200079403233, kd: 0.104137234425696}
      stance_ankle: {kp: 34.44180965514163, kd: 0.39155913312702845}
      swing_ankle: {kp: 6.800468904344279, kd: 0.4376360564716867}
      hip_adduction: {kp: 15.52982352052903, kd: 1.0391850906149949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06263438441420423, phi_a_st: -0.19302839510479464, dphi_b: -0.03536660989843906, dphi_k_st: 0.039057453774685606, dphi_k_sw: -0.011866901869892149, dphi_a_st: -0.018071963599496647, bias: -0.45802662424046275}
      inter_leg: {phi_t_st: -0.03197739478960568, phi_il: 0.0004495829454037221, phi_k_st: 0.04453967556518238, phi_k_sw: -0.15279244083516272, phi_a_st: 0.0572143760190869, dphi_il: -0.16659818420852665, bias: 0.5057312536644712}
      stance_knee: {phi_k_st: 0.0024195931276521296, dphi_k_st: 0.05235294458923089, bias: 0.06998497980182028}
      swing_knee: {phi_k_sw: 0.10273555648302914, dphi_k_sw: -0.016799618900293974, bias: -0.12973906097038165}
      stance_ankle: {phi_b: -0.045264452489481535, phi_k_st: 0.015517790129726153, phi_a_st: 0.023464746756479898, phi_a_sw: 0.12204495670588322, dphi_t_st: -0.06701345006095473, dphi_il: -0.049220489631808424, dphi_k_st: -0.004160538089585294, dphi_a_st: 0.00967473720546082, dphi_a_sw: -0.006390403104985186, bias: -0.5351590485399284}
      swing_ankle: {phi_a_sw: -0.030117524623163826, dphi_a_sw: -0.059389687504477276, bias: 0.02618155011922703}
      hip_adduction: {phi_a_st: 0.15580509056710704, dphi_a_st: -0.031832380606759476, phi_roll: -0.0028591548018272214, phi_yaw: -0.11974342523013332, phi_add: 0.09468635880798858, dphi_roll: 0.13099641489336789, dphi_yaw: 0.08950620590410635, dphi_add: -0.07766855860502582, bias: 0.19907760148039208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188432745364826, inter_leg: 1.080882716694553, stance_knee: 0.9328378477666186, swing_knee: 0.8388088707189466, stance_ankle: 1.0567041191457407, swing_ankle: 1.040045005889018, hip_adduction: 1.0209802289825047}
    pd_gains:
      upper_body: {kp: 36.85607469685126, kd: 1.1046247215250344}
      inter_leg: {kp: 28.045185702158122, kd: 0.2166364615337615}
      stance_knee: {kp: 39.62643262308721, kd: 1.3024437134970877}
      swing_knee: {kp: 2.7762453146762907, kd: 0.11589049662326588}
      stance_ankle: {kp: 34.474556168887716, kd: 0.3906608437403431}
      swing_ankle: {kp: 6.787887900950921, kd: 0.4507421160083477}
      hip_adduction: {kp: 15.535720507144648, kd: 1.0494159300671264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045321683236326564, phi_a_st: -0.18174364924922637, dphi_b: -0.038668496126811405, dphi_k_st: 0.07652889136212931, dphi_k_sw: -0.01460920053730417, dphi_a_st: -0.018740076607141963, bias: -0.4482736644142788}
      inter_leg: {phi_t_st: -0.05547863358133644, phi_il: 0.005913951155492648, phi_k_st: 0.04500261295770739, phi_k_sw: -0.13456511427543633, phi_a_st: 0.06723934607946903, dphi_il: -0.1692156346308688, bias: 0.49135630406249714}
      stance_knee: {phi_k_st: -0.007879744614435406, dphi_k_st: 0.062051669598333276, bias: 0.06135147010916489}
      swing_knee: {phi_k_sw: 0.08693719449403052, dphi_k_sw: 0.007399537210621666, bias: -0.12552753450911514}
      stance_ankle: {phi_b: -0.037277455228950485, phi_k_st: 0.008275790283389248, phi_a_st: 0.022230256320412825, phi_a_sw: 0.11630227859135313, dphi_t_st: -0.060738502184791966, dphi_il: -0.04618192194934228, dphi_k_st: -0.009201787509389102, dphi_a_st: 0.014180779246178207, dphi_a_sw: -0.008710368865442505, bias: -0.5675148642919424}
      swing_ankle: {phi_a_sw: -0.03897350849885394, dphi_a_sw: -0.04268569089522362, bias: 0.05052867092525665}
      hip_adduction: {phi_a_st: 0.14071598345100803, dphi_a_st: -0.03194744367037133, phi_roll: 0.008052825999722481, phi_yaw: -0.13573865010064767, phi_add: 0.08833310753763772, dphi_roll: 0.13377426067107406, dphi_yaw: 0.07009176366260852, dphi_add: -0.09000906646581264, bias: 0.16863266163610233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9226174090416607, inter_leg: 1.0847436224126554, stance_knee: 0.9388447196192308, swing_knee: 0.8408452415826879, stance_ankle: 1.0639856158806342, swing_ankle: 1.0348772306159033, hip_adduction: 0.9786513380296986}
    pd_gains:
      upper_body: {kp: 36.86546882406908, kd: 1.103141615401619}
      inter_leg: {kp: 28.03499400519833, kd: 0.20782988800767835}
      stance_knee: {kp: 39.6431487522214, kd: 1.323012127701151}
      swing_knee: {kp: 2.7772401204891874, kd: 0.11187702446707046}
      stance_ankle: {kp: 34.47348240658233, kd: 0.3693441838601387}
      swing_ankle: {kp: 6.7735027236629755, kd: 0.4524384014008684}
      hip_adduction: {kp: 15.51559770573574, kd: 1.0466512546005509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0519199433033746, phi_a_st: -0.18680039092625086, dphi_b: -0.040250540555002386, dphi_k_st: 0.07271735354470671, dphi_k_sw: -0.016767467118134798, dphi_a_st: -0.013104786910526255, bias: -0.46702651872207906}
      inter_leg: {phi_t_st: -0.03943071599067876, phi_il: 0.030835571261751075, phi_k_st: 0.038154908780469815, phi_k_sw: -0.14565995727673217, phi_a_st: 0.0801719647231857, dphi_il: -0.18523962615952097, bias: 0.4885061728642319}
      stance_knee: {phi_k_st: -0.008716433797708461, dphi_k_st: 0.07169174673824573, bias: 0.05686562269262745}
      swing_knee: {phi_k_sw: 0.09104736327898395, dphi_k_sw: 0.030542424406343274, bias: -0.12993029127067965}
      stance_ankle: {phi_b: -0.030404489763106522, phi_k_st: -0.009881559617304882, phi_a_st: 0.020068242899206272, phi_a_sw: 0.11842715723000952, dphi_t_st: -0.052022226311741804, dphi_il: -0.03863402239575648, dphi_k_st: -0.01086052929340528, dphi_a_st: 0.00599123064170634, dphi_a_sw: -0.007334521654282743, bias: -0.5490826494096598}
      swing_ankle: {phi_a_sw: -0.04514045167657107, dphi_a_sw: -0.044238283176833613, bias: 0.04220105170357143}
      hip_adduction: {phi_a_st: 0.1450270940788389, dphi_a_st: -0.033711914916242446, phi_roll: 0.007998854137190311, phi_yaw: -0.13784195917494446, phi_add: 0.1140564176082875, dphi_roll: 0.12926627211315256, dphi_yaw: 0.07239198816754931, dphi_add: -0.07208339316110775, bias: 0.1851644869095662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248694816801876, inter_leg: 1.0197119984724345, stance_knee: 1.0097118148964768, swing_knee: 0.8678318661086566, stance_ankle: 1.0294924430813372, swing_ankle: 1.00389812811855, hip_adduction: 1.000934694640403}
    pd_gains:
      upper_body: {kp: 36.84789601071088, kd: 1.1061296331486956}
      inter_leg: {kp: 28.015551063476085, kd: 0.2176445976751634}
      stance_knee: {kp: 39.62078510907858, kd: 1.3214392425332273}
      swing_knee: {kp: 2.7342370603758672, kd: 0.09854501832277049}
      stance_ankle: {kp: 34.47134767624971, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.789344918676539, kd: 0.4411593257622442}
      hip_adduction: {kp: 15.54424477367755, kd: 1.085752267531766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05199873833035634, phi_a_st: -0.17363229438044825, dphi_b: -0.04163618225704866, dphi_k_st: 0.1102920580592161, dphi_k_sw: 0.00011756135770595597, dphi_a_st: -0.029877339977776526, bias: -0.4678580692697517}
      inter_leg: {phi_t_st: -0.05116936567824399, phi_il: -0.024272217907949874, phi_k_st: 0.05776926246485739, phi_k_sw: -0.162193858764264, phi_a_st: 0.06392254448904623, dphi_il: -0.1475758756061486, bias: 0.4996263179138924}
      stance_knee: {phi_k_st: 0.027196862660874593, dphi_k_st: 0.033411556208833765, bias: 0.09165769018006387}
      swing_knee: {phi_k_sw: 0.0802026387634417, dphi_k_sw: 0.019814202234151913, bias: -0.1293580631137062}
      stance_ankle: {phi_b: -0.019566720556736725, phi_k_st: 0.025573264908924774, phi_a_st: 0.08735701280767019, phi_a_sw: 0.11871245385437852, dphi_t_st: -0.06584317402969182, dphi_il: -0.04881237071532016, dphi_k_st: -0.004245011007606613, dphi_a_st: 0.044089476084924, dphi_a_sw: 0.0008756631361794779, bias: -0.5315110915495537}
      swing_ankle: {phi_a_sw: -0.006942848280695054, dphi_a_sw: -0.08319915817123234, bias: 0.06330415304997877}
      hip_adduction: {phi_a_st: 0.15813022446241562, dphi_a_st: -0.04655879704441753, phi_roll: 0.017161481596815766, phi_yaw: -0.12381623825666571, phi_add: 0.119418704490738, dphi_roll: 0.10829376977280468, dphi_yaw: 0.0901878833275862, dphi_add: -0.11947973891153327, bias: 0.1750711077070114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188719408286253, inter_leg: 1.0362351180520086, stance_knee: 1.0217947506062477, swing_knee: 0.8528658319454295, stance_ankle: 1.0246338389922307, swing_ankle: 1.0096545628625813, hip_adduction: 1.0010526319316697}
    pd_gains:
      upper_body: {kp: 36.851681195008446, kd: 1.1011532205717516}
      inter_leg: {kp: 28.04662305028457, kd: 0.1754426109346281}
      stance_knee: {kp: 39.65089773756707, kd: 1.3186109485672717}
      swing_knee: {kp: 2.7257645830471495, kd: 0.11144738755000858}
      stance_ankle: {kp: 34.47249270888467, kd: 0.36839274654614523}
      swing_ankle: {kp: 6.766714093598827, kd: 0.44990466763003256}
      hip_adduction: {kp: 15.536754040716248, kd: 1.0758948509353026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0584849157831706, phi_a_st: -0.16661564655374167, dphi_b: -0.05689757022632834, dphi_k_st: 0.09504866592790052, dphi_k_sw: -0.010888543962774853, dphi_a_st: -0.0016696939739555812, bias: -0.46750327748950427}
      inter_leg: {phi_t_st: -0.06610409685793038, phi_il: -0.014489925501014224, phi_k_st: 0.051942318137396734, phi_k_sw: -0.1435679025705964, phi_a_st: 0.06257214189523932, dphi_il: -0.1597298841155148, bias: 0.48923445244798985}
      stance_knee: {phi_k_st: 0.040474682205069105, dphi_k_st: 0.04653873872846986, bias: 0.08059981499318536}
      swing_knee: {phi_k_sw: 0.0839871864924607, dphi_k_sw: 0.01770994893133686, bias: -0.13643669780106923}
      stance_ankle: {phi_b: -0.03887114755483788, phi_k_st: 0.0037873371863346127, phi_a_st: 0.029270498390788127, phi_a_sw: 0.13569636985085662, dphi_t_st: -0.04817109459309033, dphi_il: -0.04386075335793431, dphi_k_st: -0.007562327187672344, dphi_a_st: 0.008598895372643524, dphi_a_sw: -0.00670652123426735, bias: -0.5433444478743664}
      swing_ankle: {phi_a_sw: -0.050688317509566996, dphi_a_sw: -0.07561085824234866, bias: 0.039629051682350834}
      hip_adduction: {phi_a_st: 0.1407494560389465, dphi_a_st: -0.061687033458564924, phi_roll: -0.0038731623574696904, phi_yaw: -0.11201685699806208, phi_add: 0.107891966406472, dphi_roll: 0.10286716099094105, dphi_yaw: 0.07824851448124702, dphi_add: -0.12232731602511017, bias: 0.1969428977637999}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9938472264140766, inter_leg: 1.0453960873722195, stance_knee: 1.0244279762169364, swing_knee: 0.8527992484011452, stance_ankle: 1.0334611184316078, swing_ankle: 0.9860888923386434, hip_adduction: 1.0294151676801149}
    pd_gains:
      upper_body: {kp: 36.89424053005043, kd: 1.1090207365722347}
      inter_leg: {kp: 28.04702836635421, kd: 0.22158774697925454}
      stance_knee: {kp: 39.64324192969435, kd: 1.3196868705419618}
      swing_knee: {kp: 2.774263002043772, kd: 0.11503525048629315}
      stance_ankle: {kp: 34.46278345862849, kd: 0.36875761782326477}
      swing_ankle: {kp: 6.77684658298687, kd: 0.4125603441483844}
      hip_adduction: {kp: 15.524929180093478, kd: 1.0625463197361837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056194285084470844, phi_a_st: -0.17815990948537852, dphi_b: -0.02251200490397801, dphi_k_st: 0.061226132347375034, dphi_k_sw: -0.003849218663365182, dphi_a_st: 0.009317545742512768, bias: -0.4567078920551944}
      inter_leg: {phi_t_st: -0.03456722766136893, phi_il: -0.01876084349257912, phi_k_st: 0.048975167611921167, phi_k_sw: -0.12934400229213833, phi_a_st: 0.06931767413309332, dphi_il: -0.14416457688169446, bias: 0.4862293520909005}
      stance_knee: {phi_k_st: 0.005938526647162801, dphi_k_st: 0.039257125929258174, bias: 0.07471895697289621}
      swing_knee: {phi_k_sw: 0.07897984103227106, dphi_k_sw: 0.014086710847221108, bias: -0.13727759768625694}
      stance_ankle: {phi_b: -0.06487605194005905, phi_k_st: 0.021423334129712444, phi_a_st: 0.01515287236369875, phi_a_sw: 0.13398938572090727, dphi_t_st: -0.0470084215632754, dphi_il: -0.033473841286912366, dphi_k_st: -0.02135450173345189, dphi_a_st: 0.014635924536796886, dphi_a_sw: 0.006278826324145498, bias: -0.572574216541812}
      swing_ankle: {phi_a_sw: -0.04552206411960746, dphi_a_sw: -0.010560834478845966, bias: 0.043402050594876555}
      hip_adduction: {phi_a_st: 0.15672721711485116, dphi_a_st: -0.044909020177215556, phi_roll: 0.008164769098681702, phi_yaw: -0.12247172338194877, phi_add: 0.09263639897562523, dphi_roll: 0.08206417699078603, dphi_yaw: 0.06359379424775055, dphi_add: -0.08824948635193813, bias: 0.2073585167537064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9073769662348097, inter_leg: 1.0160260424492669, stance_knee: 0.9814404236557336, swing_knee: 0.8393859781040859, stance_ankle: 1.0565685634383928, swing_ankle: 0.9944801318237374, hip_adduction: 0.9962748992013369}
    pd_gains:
      upper_body: {kp: 36.85676409688554, kd: 1.1050275459166763}
      inter_leg: {kp: 28.015916222960566, kd: 0.22103876157638586}
      stance_knee: {kp: 39.661867493052405, kd: 1.3180000183898806}
      swing_knee: {kp: 2.7872985119415645, kd: 0.10017441031392545}
      stance_ankle: {kp: 34.46639695996231, kd: 0.39293690266902465}
      swing_ankle: {kp: 6.778103840427747, kd: 0.4614475621714808}
      hip_adduction: {kp: 15.544014750482622, kd: 1.035656411522387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0409262012099297, phi_a_st: -0.1725762531480376, dphi_b: -0.04901842106078424, dphi_k_st: 0.07759696568529786, dphi_k_sw: -0.017199695763523423, dphi_a_st: -0.03435291016731251, bias: -0.4671610422251463}
      inter_leg: {phi_t_st: -0.059635933259801766, phi_il: -0.015297226292774607, phi_k_st: 0.04968784234348739, phi_k_sw: -0.1460669001100908, phi_a_st: 0.07469599411470698, dphi_il: -0.15315843016652841, bias: 0.49502945667658904}
      stance_knee: {phi_k_st: -0.00027846649545128915, dphi_k_st: 0.045496148153816446, bias: 0.0628343757437078}
      swing_knee: {phi_k_sw: 0.09053559146058485, dphi_k_sw: 0.02872316935755937, bias: -0.12516556819324576}
      stance_ankle: {phi_b: -0.01751194263941427, phi_k_st: 0.028100705948362146, phi_a_st: 0.028087098479037446, phi_a_sw: 0.12728425375918828, dphi_t_st: -0.06465564222263315, dphi_il: -0.04427430563760238, dphi_k_st: 0.0041862019766202635, dphi_a_st: 0.009086829607908083, dphi_a_sw: 0.002042936395994321, bias: -0.5606985378379464}
      swing_ankle: {phi_a_sw: -0.008257884932088923, dphi_a_sw: -0.05454036251443391, bias: 0.055709463769362144}
      hip_adduction: {phi_a_st: 0.17198035341334994, dphi_a_st: -0.03082378161728132, phi_roll: 0.009394821807890752, phi_yaw: -0.13339048778226886, phi_add: 0.10909338399091924, dphi_roll: 0.12310524997289579, dphi_yaw: 0.061008357344596156, dphi_add: -0.09427873275339252, bias: 0.1966498549596279}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221450360996508, inter_leg: 1.0129599489920036, stance_knee: 1.0102349307421103, swing_knee: 0.8610748162549338, stance_ankle: 1.0497635459607402, swing_ankle: 1.0221129360276482, hip_adduction: 0.9959355883995737}
    pd_gains:
      upper_body: {kp: 36.85097692975486, kd: 1.0801509583535263}
      inter_leg: {kp: 28.042263556967818, kd: 0.17052940705981895}
      stance_knee: {kp: 39.65585621717099, kd: 1.322330054115557}
      swing_knee: {kp: 2.7758637593751887, kd: 0.11140990385284705}
      stance_ankle: {kp: 34.47606759723138, kd: 0.3664984819082606}
      swing_ankle: {kp: 6.779412237727786, kd: 0.4466547270255582}
      hip_adduction: {kp: 15.539559197163635, kd: 1.0669468374061373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06022367227874777, phi_a_st: -0.18441409689550398, dphi_b: -0.04717209002930449, dphi_k_st: 0.040271224210457576, dphi_k_sw: -0.019743978430738596, dphi_a_st: -0.01344515885869167, bias: -0.4630125612694506}
      inter_leg: {phi_t_st: -0.039038881311187185, phi_il: -0.0009949875076448126, phi_k_st: 0.06144109884427322, phi_k_sw: -0.13560071044069927, phi_a_st: 0.07216019111534475, dphi_il: -0.16304024625690672, bias: 0.4923266939692579}
      stance_knee: {phi_k_st: 0.024176586401192506, dphi_k_st: 0.07942228060970684, bias: 0.07695949948400256}
      swing_knee: {phi_k_sw: 0.0765561067221236, dphi_k_sw: 0.021897305424631208, bias: -0.13521778521404954}
      stance_ankle: {phi_b: -0.034706936041740605, phi_k_st: 0.012297266142216039, phi_a_st: 0.016462566050984326, phi_a_sw: 0.11572475950147382, dphi_t_st: -0.04630299170620167, dphi_il: -0.04328005517239165, dphi_k_st: -0.008915149587085142, dphi_a_st: -0.0006258699492653241, dphi_a_sw: 0.008896677366128349, bias: -0.5321887228650752}
      swing_ankle: {phi_a_sw: -0.08168663083532425, dphi_a_sw: -0.011014782345748039, bias: 0.07903371608335866}
      hip_adduction: {phi_a_st: 0.15672556060487966, dphi_a_st: -0.060043503510427185, phi_roll: -0.008635209328946684, phi_yaw: -0.11819811266673177, phi_add: 0.1042476727390724, dphi_roll: 0.12303986535152019, dphi_yaw: 0.0716841320756944, dphi_add: -0.08658694913986047, bias: 0.21186923928197163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9873309558714521, inter_leg: 1.003053575387209, stance_knee: 1.0193731743709926, swing_knee: 0.838082463638858, stance_ankle: 1.054463960979919, swing_ankle: 0.9884000469866525, hip_adduction: 1.0063883987408262}
    pd_gains:
      upper_body: {kp: 36.87871046964128, kd: 1.1085524764044667}
      inter_leg: {kp: 28.039706449114785, kd: 0.17879844451958032}
      stance_knee: {kp: 39.64051595156788, kd: 1.324187807703804}
      swing_knee: {kp: 2.7839429481774602, kd: 0.10834064177656326}
      stance_ankle: {kp: 34.45487133879904, kd: 0.39159018659405975}
      swing_ankle: {kp: 6.782887194844287, kd: 0.4118021974850202}
      hip_adduction: {kp: 15.525448965652314, kd: 1.0382557072718166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04795839382213638, phi_a_st: -0.18754230780410489, dphi_b: -0.04882636270894938, dphi_k_st: 0.05910301393608684, dphi_k_sw: -0.009226437771631811, dphi_a_st: -0.019663765944440855, bias: -0.4594623050418672}
      inter_leg: {phi_t_st: -0.02825397701588605, phi_il: -0.012658598851913694, phi_k_st: 0.04613331686343635, phi_k_sw: -0.1340680423810367, phi_a_st: 0.0736915862632664, dphi_il: -0.16158769478100837, bias: 0.49275271509148827}
      stance_knee: {phi_k_st: 0.02165120902236463, dphi_k_st: 0.05415885034796563, bias: 0.07608995041607049}
      swing_knee: {phi_k_sw: 0.09388329104868295, dphi_k_sw: 0.010513747532724826, bias: -0.12846913413599031}
      stance_ankle: {phi_b: -0.03141070202247757, phi_k_st: 0.003753329079110787, phi_a_st: 0.03283269157942318, phi_a_sw: 0.11122752299583534, dphi_t_st: -0.038532444745192934, dphi_il: -0.029365974200045133, dphi_k_st: -0.01713213485894817, dphi_a_st: 0.0024864039300967777, dphi_a_sw: 0.0011921165470310325, bias: -0.5362316872778627}
      swing_ankle: {phi_a_sw: -0.05085064404085529, dphi_a_sw: -0.035072311449211316, bias: 0.07342579821562673}
      hip_adduction: {phi_a_st: 0.15775460692201096, dphi_a_st: -0.034473731357071734, phi_roll: -0.005499931930737136, phi_yaw: -0.14445993274987093, phi_add: 0.10730280314746267, dphi_roll: 0.14522804713914983, dphi_yaw: 0.05713065218567946, dphi_add: -0.08402608836680502, bias: 0.22020472392086593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9956700867961679, inter_leg: 1.0138285622796988, stance_knee: 1.0127565923497854, swing_knee: 0.8457637241552711, stance_ankle: 1.059434207974383, swing_ankle: 0.9741231596508934, hip_adduction: 0.9889250772360499}
    pd_gains:
      upper_body: {kp: 36.87086559264377, kd: 1.0994275235178508}
      inter_leg: {kp: 28.039706449114785, kd: 0.17879844451958032}
      stance_knee: {kp: 39.63386413057087, kd: 1.3207863039814682}
      swing_knee: {kp: 2.7839429481774602, kd: 0.10354817868928264}
      stance_ankle: {kp: 34.445861945596604, kd: 0.37695436720877534}
      swing_ankle: {kp: 6.782887194844287, kd: 0.4353470636693292}
      hip_adduction: {kp: 15.534339607700938, kd: 1.0382557072718166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04655378577354095, phi_a_st: -0.17970126833213687, dphi_b: -0.04882636270894938, dphi_k_st: 0.03697077033920524, dphi_k_sw: -0.011889071448497197, dphi_a_st: -0.019663765944440855, bias: -0.4619796849224738}
      inter_leg: {phi_t_st: -0.06719797622707238, phi_il: 0.023326875003558234, phi_k_st: 0.05584425619318428, phi_k_sw: -0.13305467676362148, phi_a_st: 0.0823916847794551, dphi_il: -0.14864297889140177, bias: 0.4801632494955045}
      stance_knee: {phi_k_st: -0.0032253724627968917, dphi_k_st: 0.07559854519044495, bias: 0.07608995041607049}
      swing_knee: {phi_k_sw: 0.08648276496052465, dphi_k_sw: 0.016136311245531214, bias: -0.1324158293514122}
      stance_ankle: {phi_b: -0.03141070202247757, phi_k_st: 0.012286141003113302, phi_a_st: 0.014930867094047045, phi_a_sw: 0.11122752299583534, dphi_t_st: -0.06419693837141571, dphi_il: -0.03838555573084378, dphi_k_st: 0.029930004669787, dphi_a_st: 0.017348889712037095, dphi_a_sw: -0.011592113967024495, bias: -0.5362316872778627}
      swing_ankle: {phi_a_sw: -0.05085064404085529, dphi_a_sw: -0.06210401338958586, bias: 0.07342579821562673}
      hip_adduction: {phi_a_st: 0.15859090889404703, dphi_a_st: -0.034473731357071734, phi_roll: 0.009295018242216978, phi_yaw: -0.13656209336620362, phi_add: 0.10730280314746267, dphi_roll: 0.14522804713914983, dphi_yaw: 0.05713065218567946, dphi_add: -0.09297960078008344, bias: 0.17611657656824614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927479649664113, inter_leg: 0.9976227934405927, stance_knee: 0.9431294742430774, swing_knee: 0.8611235595764204, stance_ankle: 1.0414930969481846, swing_ankle: 0.9933612908289357, hip_adduction: 0.9857904440693402}
    pd_gains:
      upper_body: {kp: 36.861652689057316, kd: 1.1000039511743063}
      inter_leg: {kp: 28.046261545515655, kd: 0.20658699873421402}
      stance_knee: {kp: 39.65051520352818, kd: 1.3171300101723464}
      swing_knee: {kp: 2.777195451172292, kd: 0.12128290523058242}
      stance_ankle: {kp: 34.447126271990754, kd: 0.3851329382451918}
      swing_ankle: {kp: 6.784963433739195, kd: 0.41685397093420384}
      hip_adduction: {kp: 15.519405904841346, kd: 1.0405011100547736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05056265089479695, phi_a_st: -0.17772331089372856, dphi_b: -0.05156111418921776, dphi_k_st: 0.07802587359847375, dphi_k_sw: -0.012208018830281926, dphi_a_st: -0.009672226128343049, bias: -0.47679123696211806}
      inter_leg: {phi_t_st: -0.025046807293225753, phi_il: -0.0061276131258332055, phi_k_st: 0.05045536611052188, phi_k_sw: -0.14693073227762346, phi_a_st: 0.05103755109090122, dphi_il: -0.16310750369674845, bias: 0.5006536364089942}
      stance_knee: {phi_k_st: -0.0033169044358658936, dphi_k_st: 0.07960791947370216, bias: 0.07483552037633175}
      swing_knee: {phi_k_sw: 0.07980483660721124, dphi_k_sw: 0.023051380961669025, bias: -0.14259357015707216}
      stance_ankle: {phi_b: -0.05547022746995826, phi_k_st: -0.011945079060822261, phi_a_st: 0.011334812800992532, phi_a_sw: 0.11496389542913851, dphi_t_st: -0.04122918003632868, dphi_il: -0.038236746420019126, dphi_k_st: -0.006473298340806365, dphi_a_st: 0.0046282947490242105, dphi_a_sw: 0.00025967613275598884, bias: -0.5478813436417818}
      swing_ankle: {phi_a_sw: -0.07393582097656841, dphi_a_sw: -0.035445288326310054, bias: 0.07150683593363909}
      hip_adduction: {phi_a_st: 0.1562841521766496, dphi_a_st: -0.07351361128819726, phi_roll: -0.01452368475245323, phi_yaw: -0.11878605830814971, phi_add: 0.10319925498240863, dphi_roll: 0.12717618401195221, dphi_yaw: 0.05755980522749625, dphi_add: -0.07452174049439524, bias: 0.19744135548417222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9513511418478703, inter_leg: 1.0325060757504114, stance_knee: 0.951769797041187, swing_knee: 0.8404552487746055, stance_ankle: 1.0384586075508895, swing_ankle: 1.0288030130891328, hip_adduction: 0.9971010857748446}
    pd_gains:
      upper_body: {kp: 36.87961752475986, kd: 1.1204808128824655}
      inter_leg: {kp: 28.05864657624171, kd: 0.19589222209603666}
      stance_knee: {kp: 39.64589985342281, kd: 1.3160686029438144}
      swing_knee: {kp: 2.7883651430792495, kd: 0.11820673220880695}
      stance_ankle: {kp: 34.47684208337129, kd: 0.39213169674769716}
      swing_ankle: {kp: 6.792417800578744, kd: 0.4102047738432202}
      hip_adduction: {kp: 15.490171007703744, kd: 1.0525927786079599}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056061867564144476, phi_a_st: -0.19451797311388924, dphi_b: -0.046193075041478134, dphi_k_st: 0.08441239500168209, dphi_k_sw: -0.006151482779959996, dphi_a_st: -0.02930232939973485, bias: -0.45556638782381426}
      inter_leg: {phi_t_st: -0.022410849342580093, phi_il: 0.021079765531100123, phi_k_st: 0.0501374144575551, phi_k_sw: -0.15104632131776705, phi_a_st: 0.061832840981900644, dphi_il: -0.14208515853201517, bias: 0.49286668197284234}
      stance_knee: {phi_k_st: 0.014045761668517193, dphi_k_st: 0.06046934049429757, bias: 0.07603853864406238}
      swing_knee: {phi_k_sw: 0.09089565300809303, dphi_k_sw: -0.03292100543652915, bias: -0.13864030989315956}
      stance_ankle: {phi_b: -0.02408193948784397, phi_k_st: 0.008795719997323422, phi_a_st: 0.034719074608191895, phi_a_sw: 0.11699197822172058, dphi_t_st: -0.07818429981341704, dphi_il: -0.030356140478850026, dphi_k_st: -0.010279261046825574, dphi_a_st: 0.02895513155391495, dphi_a_sw: -0.003830425862277903, bias: -0.5311495008209319}
      swing_ankle: {phi_a_sw: -0.06376746812871059, dphi_a_sw: -0.03844387140240056, bias: 0.0272222731467257}
      hip_adduction: {phi_a_st: 0.16949648379226412, dphi_a_st: -0.07050924180357615, phi_roll: -0.005351414513419412, phi_yaw: -0.1221948028996453, phi_add: 0.10200127957251141, dphi_roll: 0.12589462650336858, dphi_yaw: 0.052294842185256055, dphi_add: -0.08815922875437532, bias: 0.2096929399572847}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9852247497870936, inter_leg: 1.0049962151858034, stance_knee: 0.9819458783770953, swing_knee: 0.865675207351429, stance_ankle: 1.031828540339452, swing_ankle: 1.003951430160447, hip_adduction: 0.9954054564383366}
    pd_gains:
      upper_body: {kp: 36.8779998105328, kd: 1.118744360057769}
      inter_leg: {kp: 28.05010016053679, kd: 0.209030276804839}
      stance_knee: {kp: 39.65164085900255, kd: 1.3195343359378164}
      swing_knee: {kp: 2.7788640386290124, kd: 0.117540052789824}
      stance_ankle: {kp: 34.429043063323626, kd: 0.3883066824708314}
      swing_ankle: {kp: 6.781086060694174, kd: 0.42906842627996333}
      hip_adduction: {kp: 15.527711056944305, kd: 1.0465085092926618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048609697990475396, phi_a_st: -0.19382886358289947, dphi_b: -0.028891463286016023, dphi_k_st: 0.0760154556314327, dphi_k_sw: -0.011733898102542741, dphi_a_st: 0.004418387795915845, bias: -0.47087435456517285}
      inter_leg: {phi_t_st: -0.02563093163934442, phi_il: -0.007442904803801781, phi_k_st: 0.05283471757407433, phi_k_sw: -0.13818595573928388, phi_a_st: 0.06308807941631252, dphi_il: -0.15358288757375704, bias: 0.48714312704733453}
      stance_knee: {phi_k_st: 0.013792745769948898, dphi_k_st: 0.07443407215729157, bias: 0.08401861651243253}
      swing_knee: {phi_k_sw: 0.08581502606284191, dphi_k_sw: 0.01500428795980601, bias: -0.145370350185812}
      stance_ankle: {phi_b: -0.03563595107231454, phi_k_st: 0.009722192377971041, phi_a_st: 0.024519577459763964, phi_a_sw: 0.11881678215649953, dphi_t_st: -0.06352897064652421, dphi_il: -0.03971156255839375, dphi_k_st: -0.020906955787175573, dphi_a_st: 0.0117332539484078, dphi_a_sw: -0.007240924693241494, bias: -0.5277844935622866}
      swing_ankle: {phi_a_sw: -0.07938535381701553, dphi_a_sw: -0.037950794977056446, bias: 0.07142353933897015}
      hip_adduction: {phi_a_st: 0.14429273696293443, dphi_a_st: -0.06425761983262682, phi_roll: 0.016319429135542844, phi_yaw: -0.12195923537493679, phi_add: 0.1047976738534168, dphi_roll: 0.1256215446414966, dphi_yaw: 0.08309484819082477, dphi_add: -0.12835128007781008, bias: 0.2070136893087841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9173226487222195, inter_leg: 1.0064847429881363, stance_knee: 0.9327028338040114, swing_knee: 0.8621311174594275, stance_ankle: 1.0363002417174363, swing_ankle: 1.005028191933567, hip_adduction: 1.0032529197373514}
    pd_gains:
      upper_body: {kp: 36.85498941951943, kd: 1.1325138834518464}
      inter_leg: {kp: 28.042367882933164, kd: 0.21748932235725826}
      stance_knee: {kp: 39.61371709256296, kd: 1.3272820949684139}
      swing_knee: {kp: 2.738910105686331, kd: 0.11936572116393765}
      stance_ankle: {kp: 34.4705611579077, kd: 0.3906060735978608}
      swing_ankle: {kp: 6.79134090572349, kd: 0.4588003097502588}
      hip_adduction: {kp: 15.543384863526034, kd: 1.0509962476414405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05603039986467788, phi_a_st: -0.19046532378411576, dphi_b: -0.042660323134828926, dphi_k_st: 0.11857230797757098, dphi_k_sw: -0.01648192109649148, dphi_a_st: -0.02454547268980037, bias: -0.4841225361690121}
      inter_leg: {phi_t_st: -0.06590026290011547, phi_il: -0.023616708089260183, phi_k_st: 0.051217367150227025, phi_k_sw: -0.1623222470658236, phi_a_st: 0.07724023792617557, dphi_il: -0.16710399560307135, bias: 0.49829013275569783}
      stance_knee: {phi_k_st: 0.014425135671287653, dphi_k_st: 0.030316401150749413, bias: 0.08178660186967028}
      swing_knee: {phi_k_sw: 0.09141467630527365, dphi_k_sw: 0.023050384318889956, bias: -0.13298745234377587}
      stance_ankle: {phi_b: -0.029968111356320614, phi_k_st: 0.015181744838576488, phi_a_st: 0.07374670104430497, phi_a_sw: 0.11210723212491787, dphi_t_st: -0.0628693919695611, dphi_il: -0.055229070061228146, dphi_k_st: 0.0009486833060425223, dphi_a_st: 0.0006282547338960114, dphi_a_sw: 0.0023026190432120204, bias: -0.5503468265991408}
      swing_ankle: {phi_a_sw: -0.006678424033301872, dphi_a_sw: -0.030723530615701954, bias: 0.05916321477470668}
      hip_adduction: {phi_a_st: 0.15107143312084634, dphi_a_st: -0.03286667561514708, phi_roll: 0.009873606102730994, phi_yaw: -0.13193131346162354, phi_add: 0.10785986972048978, dphi_roll: 0.12726952709619832, dphi_yaw: 0.06754542307484208, dphi_add: -0.08283458869754856, bias: 0.21318766265031666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921195091404731, inter_leg: 1.0173811684741616, stance_knee: 0.9882314702960966, swing_knee: 0.8199871639046677, stance_ankle: 1.0152864289446406, swing_ankle: 1.0280548599669226, hip_adduction: 0.9934685719919948}
    pd_gains:
      upper_body: {kp: 36.86448037547733, kd: 1.108679979981319}
      inter_leg: {kp: 28.025166208642197, kd: 0.20250497705146592}
      stance_knee: {kp: 39.64683274492341, kd: 1.3213774938046483}
      swing_knee: {kp: 2.7383888587915086, kd: 0.12466018651893529}
      stance_ankle: {kp: 34.474693365826056, kd: 0.44658286715691364}
      swing_ankle: {kp: 6.7948068861605595, kd: 0.4418013849839023}
      hip_adduction: {kp: 15.51728009133385, kd: 1.0549477008979107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04320891542323265, phi_a_st: -0.18932639809543436, dphi_b: -0.02877118064469506, dphi_k_st: 0.060611414232550884, dphi_k_sw: 0.003698924642053932, dphi_a_st: -0.016002963255124434, bias: -0.4703399115543488}
      inter_leg: {phi_t_st: -0.04934045757157816, phi_il: -0.001600549118986599, phi_k_st: 0.06830862484214818, phi_k_sw: -0.1482131465470907, phi_a_st: 0.052963274718221584, dphi_il: -0.12482122310721498, bias: 0.5037588529373783}
      stance_knee: {phi_k_st: -0.01213560498323142, dphi_k_st: 0.07219006771806848, bias: 0.0846672766207107}
      swing_knee: {phi_k_sw: 0.07993914005209221, dphi_k_sw: -0.025471087502859577, bias: -0.13721029474083973}
      stance_ankle: {phi_b: -0.026204938244305018, phi_k_st: 0.008058385294152832, phi_a_st: 0.016127503114960823, phi_a_sw: 0.1244405995467365, dphi_t_st: -0.0788187523902373, dphi_il: -0.04159973936531726, dphi_k_st: 0.0033682653922350704, dphi_a_st: 0.010315718440002605, dphi_a_sw: 0.004341170906879623, bias: -0.5391887711500276}
      swing_ankle: {phi_a_sw: 0.0022936714120405906, dphi_a_sw: -0.0421102984697219, bias: 0.056608181059960426}
      hip_adduction: {phi_a_st: 0.15709654234042184, dphi_a_st: -0.05834258039517372, phi_roll: 0.0254533305043625, phi_yaw: -0.1324914143770614, phi_add: 0.1126347077464194, dphi_roll: 0.10651728618790991, dphi_yaw: 0.049821778518126705, dphi_add: -0.087592851484354, bias: 0.21641939762255274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9181641633275708, inter_leg: 1.0021553362059712, stance_knee: 0.9991274854416722, swing_knee: 0.8611643073893476, stance_ankle: 1.0286689615605427, swing_ankle: 1.002627990909858, hip_adduction: 0.9895134699939306}
    pd_gains:
      upper_body: {kp: 36.882057416318155, kd: 1.1047173567941613}
      inter_leg: {kp: 28.02948842140822, kd: 0.19818096214428502}
      stance_knee: {kp: 39.64044400350759, kd: 1.3431521062542284}
      swing_knee: {kp: 2.7800029467022664, kd: 0.11403527782828415}
      stance_ankle: {kp: 34.469526405274394, kd: 0.3679853633942451}
      swing_ankle: {kp: 6.7891020064905465, kd: 0.43159262424965233}
      hip_adduction: {kp: 15.524441013577595, kd: 1.0579458319772514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04419168679231439, phi_a_st: -0.17029653877501644, dphi_b: -0.05341936715108146, dphi_k_st: 0.0610510246711948, dphi_k_sw: -0.021266446192728664, dphi_a_st: 0.007559394066171432, bias: -0.46774066929592834}
      inter_leg: {phi_t_st: -0.03589623711578475, phi_il: -0.010732674017573102, phi_k_st: 0.04166717318947063, phi_k_sw: -0.15387333298140315, phi_a_st: 0.07702202591826891, dphi_il: -0.1719965196293655, bias: 0.4946219390942901}
      stance_knee: {phi_k_st: 0.01611629077697345, dphi_k_st: 0.08206126915084833, bias: 0.057251720642869645}
      swing_knee: {phi_k_sw: 0.09784835093357871, dphi_k_sw: -0.031988171237034596, bias: -0.14759789220426967}
      stance_ankle: {phi_b: -0.05053036674322705, phi_k_st: 0.029314575851831184, phi_a_st: 0.01784743723968514, phi_a_sw: 0.11674622231659179, dphi_t_st: -0.023667392163929653, dphi_il: -0.047889961341462645, dphi_k_st: -0.01186031836096824, dphi_a_st: -0.0016064845698303496, dphi_a_sw: 0.0017391043201609448, bias: -0.5552340447032634}
      swing_ankle: {phi_a_sw: -0.07319090941466412, dphi_a_sw: -0.04872968192173904, bias: 0.06810446391101847}
      hip_adduction: {phi_a_st: 0.14304333210377987, dphi_a_st: -0.04196759804969996, phi_roll: -0.006515978145000375, phi_yaw: -0.1311822067691075, phi_add: 0.113237905767873, dphi_roll: 0.13159855701466358, dphi_yaw: 0.07360937989649954, dphi_add: -0.06822337917399113, bias: 0.19989341088356585}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279360766082575, inter_leg: 1.0035021195435485, stance_knee: 0.9536442337110268, swing_knee: 0.8598962141017824, stance_ankle: 1.0408200634354143, swing_ankle: 1.0105821766092027, hip_adduction: 1.0101094338140602}
    pd_gains:
      upper_body: {kp: 36.84796366763772, kd: 1.1311659091858173}
      inter_leg: {kp: 28.02486710086266, kd: 0.20943465090860303}
      stance_knee: {kp: 39.61931940026809, kd: 1.3171274841223886}
      swing_knee: {kp: 2.7535616722260405, kd: 0.1095695289141149}
      stance_ankle: {kp: 34.471189694001204, kd: 0.3663223904370843}
      swing_ankle: {kp: 6.809340231938298, kd: 0.44893264039081954}
      hip_adduction: {kp: 15.51475274240236, kd: 1.0574228877713228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054347336792515015, phi_a_st: -0.19165324997557442, dphi_b: -0.04243283865068689, dphi_k_st: 0.07365353323452613, dphi_k_sw: -0.01639762962295231, dphi_a_st: -0.027413624875995506, bias: -0.475444734324424}
      inter_leg: {phi_t_st: -0.05775510843090411, phi_il: -0.016377620248028156, phi_k_st: 0.0583786182306461, phi_k_sw: -0.15860362998508945, phi_a_st: 0.07734239577234138, dphi_il: -0.1483392077676497, bias: 0.4958992841809973}
      stance_knee: {phi_k_st: 0.012145787272280273, dphi_k_st: 0.03710332092670353, bias: 0.07257015266396794}
      swing_knee: {phi_k_sw: 0.09329612228639607, dphi_k_sw: 0.01877612674243789, bias: -0.13211641998696944}
      stance_ankle: {phi_b: -0.0572350710063667, phi_k_st: 0.019622519402314013, phi_a_st: 0.027015259920165655, phi_a_sw: 0.09472279341230408, dphi_t_st: -0.08091131621671774, dphi_il: -0.02504182261830175, dphi_k_st: 0.007490607406840382, dphi_a_st: -0.012792733220262715, dphi_a_sw: 0.008092576088620422, bias: -0.5402538106920448}
      swing_ankle: {phi_a_sw: 0.0012828522579401754, dphi_a_sw: -0.03033304722132303, bias: 0.061665352146329386}
      hip_adduction: {phi_a_st: 0.15302932814705025, dphi_a_st: -0.035148331693126714, phi_roll: -0.014090718703118192, phi_yaw: -0.11432414530100787, phi_add: 0.11167173362310193, dphi_roll: 0.12726320962821563, dphi_yaw: 0.06502209780486413, dphi_add: -0.08459563038007879, bias: 0.21546884361997728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437290108378258, inter_leg: 1.0422987133831365, stance_knee: 0.9915354027529617, swing_knee: 0.8502175539084772, stance_ankle: 1.0146979605470938, swing_ankle: 0.996858158871548, hip_adduction: 0.9995158551338662}
    pd_gains:
      upper_body: {kp: 36.86402024561059, kd: 1.0881176764381002}
      inter_leg: {kp: 28.039075957850383, kd: 0.20922467323767685}
      stance_knee: {kp: 39.63735138998756, kd: 1.3135535605155955}
      swing_knee: {kp: 2.777445317971547, kd: 0.11703859961070712}
      stance_ankle: {kp: 34.4722023225675, kd: 0.3963393293928133}
      swing_ankle: {kp: 6.782989319433456, kd: 0.40327983787835986}
      hip_adduction: {kp: 15.497752352338752, kd: 1.0577481494423115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05297724143822578, phi_a_st: -0.19418995342214135, dphi_b: -0.041520254536363196, dphi_k_st: 0.06613522826371597, dphi_k_sw: 0.0034712798071212837, dphi_a_st: -0.011508036254603927, bias: -0.44533743853060526}
      inter_leg: {phi_t_st: -0.014943967200516464, phi_il: 0.01938956200489245, phi_k_st: 0.04777829450834422, phi_k_sw: -0.1271331546949999, phi_a_st: 0.06035979379525503, dphi_il: -0.13453007197103192, bias: 0.48539126728131543}
      stance_knee: {phi_k_st: -0.003140154423976123, dphi_k_st: 0.06446284005264848, bias: 0.06926082530031098}
      swing_knee: {phi_k_sw: 0.08275695496883176, dphi_k_sw: 0.022236078314303034, bias: -0.14196339144211292}
      stance_ankle: {phi_b: -0.054213051681094734, phi_k_st: 0.01540444876721405, phi_a_st: 0.037250608772996074, phi_a_sw: 0.1183905052339348, dphi_t_st: -0.0753599534509724, dphi_il: -0.027950122925813215, dphi_k_st: -0.015612720891960107, dphi_a_st: 0.015741965418465627, dphi_a_sw: 0.012786320519272684, bias: -0.5556492092385455}
      swing_ankle: {phi_a_sw: -0.08422285085933816, dphi_a_sw: -0.066831996872083, bias: 0.033283679577429344}
      hip_adduction: {phi_a_st: 0.13668699121331485, dphi_a_st: -0.06742175564773904, phi_roll: -0.0016858098036251481, phi_yaw: -0.1189241436240624, phi_add: 0.10613467068528587, dphi_roll: 0.10199180276454956, dphi_yaw: 0.06411257316394645, dphi_add: -0.08660237458091137, bias: 0.2054304392903055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296817006765976, inter_leg: 1.016411571499839, stance_knee: 1.0064500525617746, swing_knee: 0.8746797630387461, stance_ankle: 1.0328222593274252, swing_ankle: 1.0019479869721177, hip_adduction: 0.9991139946770031}
    pd_gains:
      upper_body: {kp: 36.843394805732295, kd: 1.116054812656119}
      inter_leg: {kp: 28.037846764256944, kd: 0.22113124979138976}
      stance_knee: {kp: 39.629994724446156, kd: 1.3190765880835562}
      swing_knee: {kp: 2.7364854788079627, kd: 0.09781331910389386}
      stance_ankle: {kp: 34.47842699089875, kd: 0.43884768380366157}
      swing_ankle: {kp: 6.796172564628355, kd: 0.44700814465975136}
      hip_adduction: {kp: 15.539044570794955, kd: 1.080821393260119}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047269186984318465, phi_a_st: -0.1793543505327277, dphi_b: -0.03708727671464993, dphi_k_st: 0.10961385338088137, dphi_k_sw: 0.0069549917479515885, dphi_a_st: -0.03364257716823759, bias: -0.47089348198400943}
      inter_leg: {phi_t_st: -0.04788465160929099, phi_il: -0.027058228953319368, phi_k_st: 0.051495705635313624, phi_k_sw: -0.16280049843371805, phi_a_st: 0.0625409543058548, dphi_il: -0.15362697742109346, bias: 0.49042534534632726}
      stance_knee: {phi_k_st: 0.0374963075929827, dphi_k_st: 0.03410386064573087, bias: 0.0864962203894812}
      swing_knee: {phi_k_sw: 0.07957664824898705, dphi_k_sw: 0.028108490718703152, bias: -0.11982893402977364}
      stance_ankle: {phi_b: -0.022245159008602536, phi_k_st: 0.024441311445688486, phi_a_st: 0.08597109775204137, phi_a_sw: 0.11733191265249031, dphi_t_st: -0.06971480383041521, dphi_il: -0.0441186563778454, dphi_k_st: -0.005412133366355858, dphi_a_st: 0.04932611905860559, dphi_a_sw: 0.00676045735061892, bias: -0.5434595906699949}
      swing_ankle: {phi_a_sw: -0.005200685779368105, dphi_a_sw: -0.0690984290067284, bias: 0.050031225030240004}
      hip_adduction: {phi_a_st: 0.16705829793500712, dphi_a_st: -0.05207170346845692, phi_roll: 0.021152335602752582, phi_yaw: -0.11484796316572844, phi_add: 0.12608456259576037, dphi_roll: 0.11575071974273224, dphi_yaw: 0.0929134101292802, dphi_add: -0.11532919393476813, bias: 0.1908244052667292}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163435728541174, inter_leg: 1.0158913674826897, stance_knee: 1.0147413826873326, swing_knee: 0.8620784989915276, stance_ankle: 1.037426646972823, swing_ankle: 0.9741231596508934, hip_adduction: 1.001345129934209}
    pd_gains:
      upper_body: {kp: 36.86685966602113, kd: 1.1081477423094535}
      inter_leg: {kp: 28.039706449114785, kd: 0.17879844451958032}
      stance_knee: {kp: 39.63372126602033, kd: 1.3135445935563066}
      swing_knee: {kp: 2.7839429481774602, kd: 0.10834064177656326}
      stance_ankle: {kp: 34.445861945596604, kd: 0.37695436720877534}
      swing_ankle: {kp: 6.784098968621555, kd: 0.4685846624714644}
      hip_adduction: {kp: 15.534339607700938, kd: 1.0541423118533495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05367417660501868, phi_a_st: -0.18754230780410489, dphi_b: -0.04882636270894938, dphi_k_st: 0.09063153019991538, dphi_k_sw: -0.006535950691923392, dphi_a_st: -0.019663765944440855, bias: -0.4619796849224738}
      inter_leg: {phi_t_st: -0.05315395877876813, phi_il: 0.023326875003558234, phi_k_st: 0.05584425619318428, phi_k_sw: -0.13907583550406022, phi_a_st: 0.06605983060237154, dphi_il: -0.17173918829141266, bias: 0.4801632494955045}
      stance_knee: {phi_k_st: -0.0076479289136246135, dphi_k_st: 0.0338232215026797, bias: 0.07608995041607049}
      swing_knee: {phi_k_sw: 0.08648276496052465, dphi_k_sw: 0.016136311245531214, bias: -0.1324158293514122}
      stance_ankle: {phi_b: -0.05093347436959399, phi_k_st: 0.020876319839136136, phi_a_st: 0.03283269157942318, phi_a_sw: 0.11122752299583534, dphi_t_st: -0.03758886390804838, dphi_il: -0.03838555573084378, dphi_k_st: 0.02813045903722119, dphi_a_st: 0.0024864039300967777, dphi_a_sw: -0.011592113967024495, bias: -0.5362316872778627}
      swing_ankle: {phi_a_sw: -0.055251899183827, dphi_a_sw: -0.035072311449211316, bias: 0.07342579821562673}
      hip_adduction: {phi_a_st: 0.1469866718393107, dphi_a_st: -0.034473731357071734, phi_roll: -0.005499931930737136, phi_yaw: -0.14445993274987093, phi_add: 0.0934641684109667, dphi_roll: 0.12964930434600855, dphi_yaw: 0.06100050821598011, dphi_add: -0.08460427479747712, bias: 0.20630793963343985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206173767305599, inter_leg: 1.0081536851373436, stance_knee: 0.9390300174488984, swing_knee: 0.8516457133504483, stance_ankle: 1.0211770136120328, swing_ankle: 0.9934795112050743, hip_adduction: 1.0092688057849377}
    pd_gains:
      upper_body: {kp: 36.85444795984935, kd: 1.1009759996372468}
      inter_leg: {kp: 28.023990006675934, kd: 0.2104611220481877}
      stance_knee: {kp: 39.627300569563324, kd: 1.3343510174016369}
      swing_knee: {kp: 2.7692793101405684, kd: 0.11013624196619809}
      stance_ankle: {kp: 34.47737752508469, kd: 0.36586083551338966}
      swing_ankle: {kp: 6.790356104070972, kd: 0.4456718959861312}
      hip_adduction: {kp: 15.545813744622386, kd: 1.1046743251659243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062185792473384634, phi_a_st: -0.17836991609259636, dphi_b: -0.02936094081344934, dphi_k_st: 0.04675904397301908, dphi_k_sw: -0.023849668103787504, dphi_a_st: -0.002239965061610316, bias: -0.46653479087881444}
      inter_leg: {phi_t_st: -0.032081476837786206, phi_il: -0.02821219632236, phi_k_st: 0.049371050100425265, phi_k_sw: -0.15662655543300938, phi_a_st: 0.08357444490103087, dphi_il: -0.13618467821109725, bias: 0.4952615875159144}
      stance_knee: {phi_k_st: 0.02550485169492448, dphi_k_st: 0.02860234582977593, bias: 0.07516708981002058}
      swing_knee: {phi_k_sw: 0.06695915216745446, dphi_k_sw: 0.008095250929754225, bias: -0.15193299956021042}
      stance_ankle: {phi_b: -0.05348112472808077, phi_k_st: 0.02393342409785854, phi_a_st: 0.018455806895296897, phi_a_sw: 0.12158535995801122, dphi_t_st: -0.04683079076787157, dphi_il: -0.03742603629211274, dphi_k_st: -0.0068485003191730495, dphi_a_st: 0.005689984381988802, dphi_a_sw: 0.014277756379392575, bias: -0.5217434187923005}
      swing_ankle: {phi_a_sw: -0.08584412725838361, dphi_a_sw: -0.0009017437440224404, bias: 0.06110998650210403}
      hip_adduction: {phi_a_st: 0.1393514819070919, dphi_a_st: -0.06926291108206983, phi_roll: -0.01362917216142025, phi_yaw: -0.1449696867347713, phi_add: 0.08165166998367293, dphi_roll: 0.11140715036977317, dphi_yaw: 0.05853625117091013, dphi_add: -0.07962911714088494, bias: 0.20271652439598212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9957888752128632, inter_leg: 1.0140853255438291, stance_knee: 0.9845622850704313, swing_knee: 0.8247050689960557, stance_ankle: 1.023636639552525, swing_ankle: 1.0064437079565347, hip_adduction: 1.0243548434984902}
    pd_gains:
      upper_body: {kp: 36.871083980819876, kd: 1.096734121293349}
      inter_leg: {kp: 28.01820294868177, kd: 0.16357509920952407}
      stance_knee: {kp: 39.645025606400544, kd: 1.2994677719511123}
      swing_knee: {kp: 2.7644068094114433, kd: 0.1092740297889797}
      stance_ankle: {kp: 34.462858769659945, kd: 0.3703993733325132}
      swing_ankle: {kp: 6.804488984629796, kd: 0.4484675605642783}
      hip_adduction: {kp: 15.529175333850977, kd: 1.0601260011095137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05013609359198805, phi_a_st: -0.19004224487029178, dphi_b: -0.043782211901045094, dphi_k_st: 0.06202339415991798, dphi_k_sw: -0.017920142486152296, dphi_a_st: -0.018865059122417135, bias: -0.45582085696878094}
      inter_leg: {phi_t_st: -0.01986728317879614, phi_il: -0.004451841725893432, phi_k_st: 0.06186985097765327, phi_k_sw: -0.13990932650369245, phi_a_st: 0.08153552883508443, dphi_il: -0.18344033816858038, bias: 0.5019467534348527}
      stance_knee: {phi_k_st: 0.007195950936795221, dphi_k_st: 0.10009863183611241, bias: 0.06639565308324383}
      swing_knee: {phi_k_sw: 0.07510561786028944, dphi_k_sw: -0.021265305814132173, bias: -0.1327991127429025}
      stance_ankle: {phi_b: -0.024886346472965563, phi_k_st: 0.0037546310388967413, phi_a_st: 0.0373488305669525, phi_a_sw: 0.12463269602868722, dphi_t_st: -0.05041240487920686, dphi_il: -0.018907620431406792, dphi_k_st: -0.020466779887112364, dphi_a_st: 0.004478226715624077, dphi_a_sw: -0.005421330737950621, bias: -0.5346242287345624}
      swing_ankle: {phi_a_sw: -0.062143613633006564, dphi_a_sw: -0.042274731326402554, bias: 0.05702852728057123}
      hip_adduction: {phi_a_st: 0.15635988044835986, dphi_a_st: -0.0636390340198894, phi_roll: -0.0035094556771693985, phi_yaw: -0.1085526020568074, phi_add: 0.09188825140976403, dphi_roll: 0.11698866087401734, dphi_yaw: 0.06024500780665889, dphi_add: -0.12036684129368017, bias: 0.19724537326877412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149811685826738, inter_leg: 1.020419582686012, stance_knee: 0.9864845063602657, swing_knee: 0.8638565848214407, stance_ankle: 1.0246296652107079, swing_ankle: 1.0278053936591585, hip_adduction: 1.0020984394196037}
    pd_gains:
      upper_body: {kp: 36.84943254527457, kd: 1.107744505687913}
      inter_leg: {kp: 28.024070439325737, kd: 0.20301039170853938}
      stance_knee: {kp: 39.65405928425354, kd: 1.3174951307423768}
      swing_knee: {kp: 2.736611720698654, kd: 0.11582659587977719}
      stance_ankle: {kp: 34.47124703654426, kd: 0.45336564089036663}
      swing_ankle: {kp: 6.773493550459211, kd: 0.43942776345522766}
      hip_adduction: {kp: 15.5361914812965, kd: 1.0623212118221559}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054679723101144856, phi_a_st: -0.1725368024973024, dphi_b: -0.046541826764618294, dphi_k_st: 0.10831514652440646, dphi_k_sw: 0.0024150638450524545, dphi_a_st: -0.0011532028732286724, bias: -0.46701188655392517}
      inter_leg: {phi_t_st: -0.052357958668773984, phi_il: -0.007940468189824707, phi_k_st: 0.05133135533062694, phi_k_sw: -0.1569480350712337, phi_a_st: 0.05423996417488711, dphi_il: -0.14163813024568192, bias: 0.5002766151735925}
      stance_knee: {phi_k_st: 0.03967709193328159, dphi_k_st: 0.07229381688802229, bias: 0.09066731158207199}
      swing_knee: {phi_k_sw: 0.09153673388654904, dphi_k_sw: 0.015244441768506617, bias: -0.13163749525848373}
      stance_ankle: {phi_b: -0.026131663010054356, phi_k_st: 0.003304986786221837, phi_a_st: 0.028317765193164472, phi_a_sw: 0.10813817080458088, dphi_t_st: -0.07616057352745804, dphi_il: -0.042930345290923266, dphi_k_st: -0.0003883351197020903, dphi_a_st: 0.04523004686942751, dphi_a_sw: 0.004390528935128895, bias: -0.5357311292617963}
      swing_ankle: {phi_a_sw: -0.005088704621864426, dphi_a_sw: -0.031659888535307504, bias: 0.04785153114803474}
      hip_adduction: {phi_a_st: 0.14030514555095633, dphi_a_st: -0.0717449579135911, phi_roll: 0.020325419489015922, phi_yaw: -0.13263932744637896, phi_add: 0.11831125738710505, dphi_roll: 0.109522558929431, dphi_yaw: 0.08621479409211319, dphi_add: -0.12101756184961127, bias: 0.20533127395211173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9865051307115298, inter_leg: 0.9983240078275208, stance_knee: 0.9866494665231986, swing_knee: 0.8597663897957553, stance_ankle: 1.054463960979919, swing_ankle: 0.9943292412813406, hip_adduction: 1.010162357747303}
    pd_gains:
      upper_body: {kp: 36.87811067728378, kd: 1.0994275235178508}
      inter_leg: {kp: 28.042324341608072, kd: 0.1966155789546788}
      stance_knee: {kp: 39.64372899883478, kd: 1.3207863039814682}
      swing_knee: {kp: 2.7774144003511023, kd: 0.11605141088820303}
      stance_ankle: {kp: 34.47153832895795, kd: 0.3654724551755257}
      swing_ankle: {kp: 6.784801168210947, kd: 0.4353470636693292}
      hip_adduction: {kp: 15.511795115844459, kd: 1.0571346975797233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04655378577354095, phi_a_st: -0.17970126833213687, dphi_b: -0.03536660989843906, dphi_k_st: 0.039057453774685606, dphi_k_sw: -0.005112547401075053, dphi_a_st: 0.004538266280322423, bias: -0.4669423104976279}
      inter_leg: {phi_t_st: -0.03197739478960568, phi_il: -0.011038063261139132, phi_k_st: 0.04453967556518238, phi_k_sw: -0.15279244083516272, phi_a_st: 0.0823916847794551, dphi_il: -0.16659818420852665, bias: 0.49343665385003854}
      stance_knee: {phi_k_st: 0.01656657562593853, dphi_k_st: 0.07669201238058156, bias: 0.07231830829726717}
      swing_knee: {phi_k_sw: 0.10273555648302914, dphi_k_sw: -0.027038387346660017, bias: -0.14165934445069214}
      stance_ankle: {phi_b: -0.052365698846796344, phi_k_st: 0.012286141003113302, phi_a_st: 0.014930867094047045, phi_a_sw: 0.11288351981202789, dphi_t_st: -0.04384828461313241, dphi_il: -0.04357583033152945, dphi_k_st: -0.019821390500209694, dphi_a_st: 0.00967473720546082, dphi_a_sw: -0.0027513758994862757, bias: -0.5490124608541487}
      swing_ankle: {phi_a_sw: -0.03623770521097565, dphi_a_sw: -0.06210401338958586, bias: 0.049280396033864915}
      hip_adduction: {phi_a_st: 0.14928548135832234, dphi_a_st: -0.03619331342458553, phi_roll: -0.009773000680845778, phi_yaw: -0.13656209336620362, phi_add: 0.09659428486390627, dphi_roll: 0.12663687755719752, dphi_yaw: 0.0744208888730881, dphi_add: -0.08794556845800665, bias: 0.20905611194566656}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9774416703919441, inter_leg: 1.0381843317496195, stance_knee: 0.9387472288733333, swing_knee: 0.8473946426002765, stance_ankle: 1.0254655946794915, swing_ankle: 1.032502259630915, hip_adduction: 0.9898604319060854}
    pd_gains:
      upper_body: {kp: 36.86899348994367, kd: 1.1039373558862369}
      inter_leg: {kp: 28.04988912079685, kd: 0.19000587750121578}
      stance_knee: {kp: 39.637413822562394, kd: 1.3284927167337588}
      swing_knee: {kp: 2.7836217797899088, kd: 0.11655001852640623}
      stance_ankle: {kp: 34.47270403402182, kd: 0.3886282302775721}
      swing_ankle: {kp: 6.775024517840718, kd: 0.44073447799659254}
      hip_adduction: {kp: 15.52856992152998, kd: 1.0190471398687788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06943574186503909, phi_a_st: -0.18931254620811286, dphi_b: -0.03324746205923142, dphi_k_st: 0.08290114440066917, dphi_k_sw: -0.010700621906341502, dphi_a_st: -0.035618763700482454, bias: -0.4453269183326993}
      inter_leg: {phi_t_st: -0.03601725654768533, phi_il: -0.01243459634409158, phi_k_st: 0.08158552218798916, phi_k_sw: -0.14928591376986874, phi_a_st: 0.048886120965627756, dphi_il: -0.1589938844162863, bias: 0.5090182735089813}
      stance_knee: {phi_k_st: 0.00424081797922701, dphi_k_st: 0.05674322850425621, bias: 0.07408120394448457}
      swing_knee: {phi_k_sw: 0.061844928811387596, dphi_k_sw: -0.013767221610230172, bias: -0.14036921303250607}
      stance_ankle: {phi_b: -0.019721765548604855, phi_k_st: 0.018312663147392955, phi_a_st: 0.03174882267194575, phi_a_sw: 0.12253934696472772, dphi_t_st: -0.07169173510918576, dphi_il: -0.02015170682372509, dphi_k_st: -0.002142890081653034, dphi_a_st: 0.03327419577960333, dphi_a_sw: -0.00947863257705897, bias: -0.5361950851989701}
      swing_ankle: {phi_a_sw: -0.06990456200212733, dphi_a_sw: -0.0360550871701886, bias: 0.03559890119923002}
      hip_adduction: {phi_a_st: 0.17077904306411215, dphi_a_st: -0.05832579504255171, phi_roll: -0.016565023949559738, phi_yaw: -0.11557153624808758, phi_add: 0.10096957145142735, dphi_roll: 0.118813613776889, dphi_yaw: 0.05627248993422977, dphi_add: -0.09159250038754178, bias: 0.20798991141578355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9264967393758798, inter_leg: 1.028470941636066, stance_knee: 1.0071283588545328, swing_knee: 0.814682830052216, stance_ankle: 1.032374678635112, swing_ankle: 1.0075821310726447, hip_adduction: 0.9972668286861407}
    pd_gains:
      upper_body: {kp: 36.844268221404405, kd: 1.1107290220609816}
      inter_leg: {kp: 28.04071598425283, kd: 0.22657364921433737}
      stance_knee: {kp: 39.61210284156086, kd: 1.3198703462626467}
      swing_knee: {kp: 2.7367477162995013, kd: 0.13639245248673157}
      stance_ankle: {kp: 34.45055653733406, kd: 0.4494938365572118}
      swing_ankle: {kp: 6.805430704638268, kd: 0.45427924035820694}
      hip_adduction: {kp: 15.537780859254616, kd: 1.0725292948711926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051681355558092903, phi_a_st: -0.1872402488572708, dphi_b: -0.039633045254317864, dphi_k_st: 0.079139055107422, dphi_k_sw: 0.003467691861699132, dphi_a_st: -0.009944033535179284, bias: -0.4671853372959107}
      inter_leg: {phi_t_st: -0.022382256940645436, phi_il: -0.019469212321956305, phi_k_st: 0.05874873514225252, phi_k_sw: -0.15642082705402846, phi_a_st: 0.06670166397645261, dphi_il: -0.1364879982462547, bias: 0.49150153538868}
      stance_knee: {phi_k_st: 0.02074610308915842, dphi_k_st: 0.03884011330598335, bias: 0.0707255242518453}
      swing_knee: {phi_k_sw: 0.08477907589102943, dphi_k_sw: 0.022556082059168828, bias: -0.1320862201022291}
      stance_ankle: {phi_b: -0.03384803457101077, phi_k_st: 0.03772312091644031, phi_a_st: -0.0015197249230779722, phi_a_sw: 0.1397748134606807, dphi_t_st: -0.07009991708133173, dphi_il: -0.053615501363249045, dphi_k_st: -0.004513021531686128, dphi_a_st: 0.041765198616379416, dphi_a_sw: 0.002367515077551457, bias: -0.5535310359376935}
      swing_ankle: {phi_a_sw: -0.052865091790609095, dphi_a_sw: -0.09415201894214877, bias: 0.06574779228716195}
      hip_adduction: {phi_a_st: 0.1560561147158814, dphi_a_st: -0.04167557832256524, phi_roll: 0.012044686964346275, phi_yaw: -0.12727346606610768, phi_add: 0.12215909771472172, dphi_roll: 0.1035109978851692, dphi_yaw: 0.096896804876484, dphi_add: -0.09134719568033281, bias: 0.16079618552112612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9903583918465889, inter_leg: 1.028049095649751, stance_knee: 0.9344074879712501, swing_knee: 0.8503059971830291, stance_ankle: 1.0618140178571134, swing_ankle: 0.9904121825357844, hip_adduction: 0.9909093050006685}
    pd_gains:
      upper_body: {kp: 36.85229720932325, kd: 1.1099565172557546}
      inter_leg: {kp: 28.03159452890653, kd: 0.2204740891629356}
      stance_knee: {kp: 39.622777799461474, kd: 1.3159171729032721}
      swing_knee: {kp: 2.7333994416038623, kd: 0.10172465559808525}
      stance_ankle: {kp: 34.441003370315954, kd: 0.3932231435407907}
      swing_ankle: {kp: 6.797544413846549, kd: 0.43569871473543115}
      hip_adduction: {kp: 15.534262051267216, kd: 1.0525461386364594}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060153251953241976, phi_a_st: -0.1865805388237064, dphi_b: -0.03556391689589492, dphi_k_st: 0.044331522737651174, dphi_k_sw: -0.008544913463961247, dphi_a_st: 0.006167269406438152, bias: -0.46227651328729746}
      inter_leg: {phi_t_st: -0.0660120714535778, phi_il: -0.0022527396419735803, phi_k_st: 0.04759198096763938, phi_k_sw: -0.15386623664549023, phi_a_st: 0.08320994091109206, dphi_il: -0.16166250604620114, bias: 0.48441773562884927}
      stance_knee: {phi_k_st: -0.005121481107909848, dphi_k_st: 0.042462865967896744, bias: 0.07415904529897359}
      swing_knee: {phi_k_sw: 0.10000111770823213, dphi_k_sw: -0.017622626367268676, bias: -0.12976041866633217}
      stance_ankle: {phi_b: -0.05008712344705049, phi_k_st: 0.013844519505652669, phi_a_st: 0.010771131994319078, phi_a_sw: 0.11843129114047087, dphi_t_st: -0.05962945913974097, dphi_il: -0.033209915834371974, dphi_k_st: 0.0003198126875208632, dphi_a_st: 0.016425318867962023, dphi_a_sw: 0.0014128301071845688, bias: -0.5350793086682525}
      swing_ankle: {phi_a_sw: -0.032942472992910414, dphi_a_sw: -0.060718438014635105, bias: 0.045529762868036276}
      hip_adduction: {phi_a_st: 0.14675591934753401, dphi_a_st: -0.030932683077912748, phi_roll: 0.004829539416238425, phi_yaw: -0.12369599246603621, phi_add: 0.09434352807308506, dphi_roll: 0.11869987051316559, dphi_yaw: 0.08890064358653281, dphi_add: -0.09795721047493132, bias: 0.20661395074771896}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9118822033156444, inter_leg: 1.0772054173624461, stance_knee: 0.9478061942556574, swing_knee: 0.8431342295009222, stance_ankle: 1.0459656311044934, swing_ankle: 0.9836743381408547, hip_adduction: 1.0164220328710083}
    pd_gains:
      upper_body: {kp: 36.86944018923785, kd: 1.1011801210900012}
      inter_leg: {kp: 28.034689997844787, kd: 0.21203612356885945}
      stance_knee: {kp: 39.615416822661885, kd: 1.3399552052505375}
      swing_knee: {kp: 2.7946037366003176, kd: 0.09623185764076095}
      stance_ankle: {kp: 34.466147457920364, kd: 0.38572305322870387}
      swing_ankle: {kp: 6.775089083728116, kd: 0.44385169944400626}
      hip_adduction: {kp: 15.530927039052, kd: 1.0910411266332163}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05694885802160112, phi_a_st: -0.18413059923194958, dphi_b: -0.02604815086430126, dphi_k_st: 0.09339305589632683, dphi_k_sw: -0.014469867638468355, dphi_a_st: 0.0027103578370747117, bias: -0.47720797172060353}
      inter_leg: {phi_t_st: -0.008752504382436362, phi_il: -0.025355055129268694, phi_k_st: 0.05085175864170634, phi_k_sw: -0.1455096211246523, phi_a_st: 0.06147139416623508, dphi_il: -0.1787101275309442, bias: 0.5097885905416998}
      stance_knee: {phi_k_st: 0.023377944211097776, dphi_k_st: 0.058113205598150634, bias: 0.05942336413136039}
      swing_knee: {phi_k_sw: 0.09335282827370517, dphi_k_sw: -0.03800508904128104, bias: -0.13245111930089024}
      stance_ankle: {phi_b: -0.029562345553814005, phi_k_st: 0.01587430083019353, phi_a_st: 0.02855793516543195, phi_a_sw: 0.12078430782329806, dphi_t_st: -0.07387233136569415, dphi_il: -0.051126195175487395, dphi_k_st: -0.011495323774140321, dphi_a_st: -0.006620356842344091, dphi_a_sw: -0.03052918161269247, bias: -0.5181206213728988}
      swing_ankle: {phi_a_sw: -0.0733852013454584, dphi_a_sw: -0.04638245902509149, bias: 0.03755637760475881}
      hip_adduction: {phi_a_st: 0.17322988466145378, dphi_a_st: -0.08127934985966791, phi_roll: -0.005688562116330338, phi_yaw: -0.12571524601760706, phi_add: 0.06890475672833632, dphi_roll: 0.12456762502858805, dphi_yaw: 0.06699210298131984, dphi_add: -0.09864583953582653, bias: 0.16495917516565092}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248694816801876, inter_leg: 1.0408544311069987, stance_knee: 0.9482146899593874, swing_knee: 0.8595576618483582, stance_ankle: 1.0368968237101537, swing_ankle: 1.032876946666233, hip_adduction: 0.9923321471539702}
    pd_gains:
      upper_body: {kp: 36.84789601071088, kd: 1.1150276178799408}
      inter_leg: {kp: 28.015551063476085, kd: 0.2176445976751634}
      stance_knee: {kp: 39.64436453712434, kd: 1.3201416866498468}
      swing_knee: {kp: 2.7861154015962364, kd: 0.11340154769858157}
      stance_ankle: {kp: 34.47134767624971, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.779765220649085, kd: 0.4411593257622442}
      hip_adduction: {kp: 15.54424477367755, kd: 1.085752267531766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0611217802295131, phi_a_st: -0.17363229438044825, dphi_b: -0.03390241537989435, dphi_k_st: 0.0817367598953913, dphi_k_sw: 0.00011756135770595597, dphi_a_st: -0.025173531207760547, bias: -0.4665414691559852}
      inter_leg: {phi_t_st: -0.032411662808254624, phi_il: -0.023318120411967697, phi_k_st: 0.07836909082468768, phi_k_sw: -0.162193858764264, phi_a_st: 0.06226557040982726, dphi_il: -0.1475758756061486, bias: 0.5049592357611185}
      stance_knee: {phi_k_st: 0.027196862660874593, dphi_k_st: 0.033411556208833765, bias: 0.06759293294473136}
      swing_knee: {phi_k_sw: 0.08013216047817359, dphi_k_sw: -0.023951955182334426, bias: -0.13929385006563122}
      stance_ankle: {phi_b: -0.03191572676384261, phi_k_st: 0.01820907994655205, phi_a_st: 0.034194579503620856, phi_a_sw: 0.11664819695296642, dphi_t_st: -0.06584317402969182, dphi_il: -0.0496410775949232, dphi_k_st: 0.0005821027051056398, dphi_a_st: 0.030044628736280377, dphi_a_sw: -0.0033866561038216995, bias: -0.5296512060957516}
      swing_ankle: {phi_a_sw: -0.07013119875684935, dphi_a_sw: -0.07455107576582842, bias: 0.028863181640108503}
      hip_adduction: {phi_a_st: 0.17447437715555858, dphi_a_st: -0.06803163996876593, phi_roll: 0.02699958178865925, phi_yaw: -0.12381623825666571, phi_add: 0.12360887983719492, dphi_roll: 0.11461654199242266, dphi_yaw: 0.05464522435346362, dphi_add: -0.11529564710005694, bias: 0.20915092521257322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9131482679193667, inter_leg: 1.0204822313000579, stance_knee: 1.0154052937061009, swing_knee: 0.8674962229165704, stance_ankle: 1.026488349313399, swing_ankle: 1.0110816227504016, hip_adduction: 1.0013297760000874}
    pd_gains:
      upper_body: {kp: 36.84128857091253, kd: 1.1070413387608182}
      inter_leg: {kp: 28.046500892412958, kd: 0.17854374695689829}
      stance_knee: {kp: 39.60837243897627, kd: 1.3162472121905437}
      swing_knee: {kp: 2.735645445492874, kd: 0.09618657432593027}
      stance_ankle: {kp: 34.46107000310497, kd: 0.4312810975668749}
      swing_ankle: {kp: 6.779741652947285, kd: 0.4710704719305261}
      hip_adduction: {kp: 15.539146217897212, kd: 1.0483477678507966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060954661552121696, phi_a_st: -0.18506523793882232, dphi_b: -0.04657658980467129, dphi_k_st: 0.11209599079658819, dphi_k_sw: -0.004759889944711125, dphi_a_st: -0.013180036775615215, bias: -0.4624525492142826}
      inter_leg: {phi_t_st: -0.03619754176864531, phi_il: -0.029803093218458924, phi_k_st: 0.05005761057183963, phi_k_sw: -0.15565583259137625, phi_a_st: 0.05565335715817077, dphi_il: -0.14497767943982667, bias: 0.5028913176495597}
      stance_knee: {phi_k_st: -0.009696507242966917, dphi_k_st: 0.03251748430581294, bias: 0.0830090534025923}
      swing_knee: {phi_k_sw: 0.0942295780020286, dphi_k_sw: 0.01895271802363621, bias: -0.12998587223207297}
      stance_ankle: {phi_b: -0.024083880033996266, phi_k_st: 0.01614027323132623, phi_a_st: 0.0316860824066377, phi_a_sw: 0.11715620121483027, dphi_t_st: -0.06162458989790889, dphi_il: -0.024644492626685215, dphi_k_st: 0.030508504378565615, dphi_a_st: 0.04007013079822925, dphi_a_sw: 0.009988025882443692, bias: -0.547848817199162}
      swing_ankle: {phi_a_sw: -0.05984708254841915, dphi_a_sw: -0.08693798957196025, bias: 0.06872024763178103}
      hip_adduction: {phi_a_st: 0.16285641247662358, dphi_a_st: -0.03064513606793374, phi_roll: 0.010606368302005644, phi_yaw: -0.13078110455320371, phi_add: 0.0931687527191042, dphi_roll: 0.12199469515848352, dphi_yaw: 0.09321919890360411, dphi_add: -0.12964745644310838, bias: 0.1830487761902333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9418705286420213, inter_leg: 1.0434909439823314, stance_knee: 0.9500372674320374, swing_knee: 0.8592765083649165, stance_ankle: 1.0072936816378895, swing_ankle: 0.9802100238935875, hip_adduction: 1.0047625175354504}
    pd_gains:
      upper_body: {kp: 36.85383557658666, kd: 1.1215586016252732}
      inter_leg: {kp: 28.043284575040648, kd: 0.19249585782089768}
      stance_knee: {kp: 39.64673256224838, kd: 1.2933973655089717}
      swing_knee: {kp: 2.7713710786225443, kd: 0.10064220807341383}
      stance_ankle: {kp: 34.459906581823525, kd: 0.3684193282915335}
      swing_ankle: {kp: 6.788787789804208, kd: 0.4365075660560854}
      hip_adduction: {kp: 15.537042467840307, kd: 1.037248662602408}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050194285635887355, phi_a_st: -0.188410521625934, dphi_b: -0.035767934479275815, dphi_k_st: 0.04357187793335868, dphi_k_sw: -0.011493691888909648, dphi_a_st: -0.01641205143846585, bias: -0.46110568661328866}
      inter_leg: {phi_t_st: -0.04408977688322396, phi_il: -0.012298159783860223, phi_k_st: 0.050714154413709425, phi_k_sw: -0.15687346600056568, phi_a_st: 0.08273956924552849, dphi_il: -0.1822506341719417, bias: 0.4915368190410416}
      stance_knee: {phi_k_st: 0.004426560009026863, dphi_k_st: 0.046308886435779406, bias: 0.059393961589679134}
      swing_knee: {phi_k_sw: 0.10894947060513711, dphi_k_sw: -0.015673627073687302, bias: -0.13956225791235197}
      stance_ankle: {phi_b: -0.04474356137954321, phi_k_st: 0.015363029173481558, phi_a_st: 0.02550455395476034, phi_a_sw: 0.12141916994538399, dphi_t_st: -0.07146759563327426, dphi_il: -0.019817483651036496, dphi_k_st: -0.0054774538042073675, dphi_a_st: 0.0028119782328125814, dphi_a_sw: 0.02302928027557538, bias: -0.538168266960947}
      swing_ankle: {phi_a_sw: -0.02463682365570416, dphi_a_sw: -0.056508714390350774, bias: 0.07349967946901598}
      hip_adduction: {phi_a_st: 0.16133929927953586, dphi_a_st: -0.026176861022259107, phi_roll: -0.009346040118347746, phi_yaw: -0.11274254826979417, phi_add: 0.09592183585391882, dphi_roll: 0.12381958716220912, dphi_yaw: 0.09133166088030018, dphi_add: -0.1221531189680991, bias: 0.20118884519313718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.915386097420684, inter_leg: 1.0391841955216266, stance_knee: 0.9866494665231986, swing_knee: 0.8597663897957553, stance_ankle: 1.0237680492654158, swing_ankle: 1.0072943378797226, hip_adduction: 1.0030822292713224}
    pd_gains:
      upper_body: {kp: 36.87959992094602, kd: 1.1082837020474245}
      inter_leg: {kp: 28.01811521388186, kd: 0.21849793243411042}
      stance_knee: {kp: 39.66183712101858, kd: 1.311293628313347}
      swing_knee: {kp: 2.754915770740176, kd: 0.10906273288566287}
      stance_ankle: {kp: 34.468614829654385, kd: 0.3706229632864138}
      swing_ankle: {kp: 6.795539984022903, kd: 0.4376360564716867}
      hip_adduction: {kp: 15.531281591765898, kd: 1.083283516238586}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05104886212308359, phi_a_st: -0.18922950113223377, dphi_b: -0.03536660989843906, dphi_k_st: 0.0787305218974632, dphi_k_sw: -0.005112547401075053, dphi_a_st: -0.02659602932334142, bias: -0.45802662424046275}
      inter_leg: {phi_t_st: -0.056087673105318474, phi_il: -0.016205425155116665, phi_k_st: 0.059580720441764254, phi_k_sw: -0.1446943870985268, phi_a_st: 0.08900608175726023, dphi_il: -0.16659818420852665, bias: 0.5009979578733458}
      stance_knee: {phi_k_st: 0.0024195931276521296, dphi_k_st: 0.043363679110219135, bias: 0.06998497980182028}
      swing_knee: {phi_k_sw: 0.08415586759215453, dphi_k_sw: 0.030144575130057655, bias: -0.13634003194960587}
      stance_ankle: {phi_b: -0.02212384602991106, phi_k_st: 0.02579483745929145, phi_a_st: 0.023464746756479898, phi_a_sw: 0.12204495670588322, dphi_t_st: -0.04956486907331898, dphi_il: -0.049220489631808424, dphi_k_st: -0.015546147138630777, dphi_a_st: 0.012588059980078073, dphi_a_sw: -0.006390403104985186, bias: -0.5359488451329992}
      swing_ankle: {phi_a_sw: -0.03447279421676076, dphi_a_sw: -0.005976084194433658, bias: 0.060291108595953505}
      hip_adduction: {phi_a_st: 0.17531715769916587, dphi_a_st: -0.031832380606759476, phi_roll: 0.008901828777040821, phi_yaw: -0.11770223352123986, phi_add: 0.11959086215395326, dphi_roll: 0.11651741565647288, dphi_yaw: 0.05103154912892819, dphi_add: -0.12039889869450308, bias: 0.17787802741767716}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0012158833233622, inter_leg: 1.0196654781135048, stance_knee: 0.9870237995349712, swing_knee: 0.8217935170679206, stance_ankle: 1.0142557074530913, swing_ankle: 1.002526481644269, hip_adduction: 1.0108805806310879}
    pd_gains:
      upper_body: {kp: 36.83964825921485, kd: 1.1285752865481178}
      inter_leg: {kp: 28.03385471797274, kd: 0.21453327413252918}
      stance_knee: {kp: 39.63775647668962, kd: 1.3213742851890704}
      swing_knee: {kp: 2.7567272739612085, kd: 0.13614029376324321}
      stance_ankle: {kp: 34.47280757061402, kd: 0.4395528235474847}
      swing_ankle: {kp: 6.796187252216589, kd: 0.4532980107661156}
      hip_adduction: {kp: 15.542073134362596, kd: 1.0488228063920864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04306165915918823, phi_a_st: -0.17677664062803627, dphi_b: -0.0401360568471668, dphi_k_st: 0.09232136576270415, dphi_k_sw: 0.004970873296426896, dphi_a_st: -0.014199985613850835, bias: -0.4676547183862615}
      inter_leg: {phi_t_st: -0.0258581541156855, phi_il: -0.0019424148239408244, phi_k_st: 0.0469179420443193, phi_k_sw: -0.15789806374017973, phi_a_st: 0.06061053700873035, dphi_il: -0.1543537140284005, bias: 0.5039657500185301}
      stance_knee: {phi_k_st: 0.014883369431718975, dphi_k_st: 0.07483925682528265, bias: 0.07032459876961011}
      swing_knee: {phi_k_sw: 0.09047178463895011, dphi_k_sw: 0.03711165798571797, bias: -0.1302457096628258}
      stance_ankle: {phi_b: -0.04289695330440958, phi_k_st: 0.01124262010604312, phi_a_st: 0.02777517286183743, phi_a_sw: 0.11311069690887536, dphi_t_st: -0.05507360057315107, dphi_il: -0.016590280867968748, dphi_k_st: -0.0033045366169600324, dphi_a_st: 0.01974766400613768, dphi_a_sw: 0.015777993702385123, bias: -0.5446501368714355}
      swing_ankle: {phi_a_sw: -0.0522296980280909, dphi_a_sw: -0.033401278582288134, bias: 0.049092066269816464}
      hip_adduction: {phi_a_st: 0.15880054641919275, dphi_a_st: -0.06674712248374787, phi_roll: 0.008004403962455657, phi_yaw: -0.1148216240972355, phi_add: 0.1164446630772646, dphi_roll: 0.1106512075082981, dphi_yaw: 0.1031832857318707, dphi_add: -0.09141874126628936, bias: 0.20670604615692953}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0031640547095375, inter_leg: 1.0064874000431971, stance_knee: 1.0082956022683696, swing_knee: 0.8583104441592662, stance_ankle: 1.0500352429460797, swing_ankle: 1.0294275783180542, hip_adduction: 1.031740185875426}
    pd_gains:
      upper_body: {kp: 36.848584039495975, kd: 1.0730680056631727}
      inter_leg: {kp: 28.0415923424779, kd: 0.17374905470540253}
      stance_knee: {kp: 39.643453906961476, kd: 1.3325144110329177}
      swing_knee: {kp: 2.761519970528633, kd: 0.11125727651249949}
      stance_ankle: {kp: 34.47109960574961, kd: 0.364223996043194}
      swing_ankle: {kp: 6.8043935067304835, kd: 0.44011860763569677}
      hip_adduction: {kp: 15.522853134123812, kd: 1.074987236035557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03879091981952705, phi_a_st: -0.18968164117048286, dphi_b: -0.049205561192597384, dphi_k_st: 0.03834304688654461, dphi_k_sw: -0.012512886100630035, dphi_a_st: -0.008499288234941477, bias: -0.4702294697849604}
      inter_leg: {phi_t_st: -0.00669620227421326, phi_il: -0.014332864238825772, phi_k_st: 0.06302874460279931, phi_k_sw: -0.1430252359440458, phi_a_st: 0.059190363020218344, dphi_il: -0.12326463749989706, bias: 0.4956947230740305}
      stance_knee: {phi_k_st: 0.0007725593023801477, dphi_k_st: 0.09283386872361872, bias: 0.055132175118846105}
      swing_knee: {phi_k_sw: 0.07434514899466013, dphi_k_sw: 0.024016998347050983, bias: -0.13691601850857535}
      stance_ankle: {phi_b: -0.012606566672583738, phi_k_st: 0.019355866694942412, phi_a_st: 0.02139062406326127, phi_a_sw: 0.10353317994676069, dphi_t_st: -0.03369765799723254, dphi_il: -0.028465911807088656, dphi_k_st: -0.01567801450026275, dphi_a_st: 0.0020039733631635444, dphi_a_sw: 0.00025293007459573373, bias: -0.5308262452550527}
      swing_ankle: {phi_a_sw: -0.05884832490001529, dphi_a_sw: -0.010736790127442974, bias: 0.07286621701309773}
      hip_adduction: {phi_a_st: 0.15084542791212155, dphi_a_st: -0.06574935335574462, phi_roll: -0.009690967986507117, phi_yaw: -0.1255417775689589, phi_add: 0.09652754114186733, dphi_roll: 0.11581740556889462, dphi_yaw: 0.051876517599512395, dphi_add: -0.07359277175671994, bias: 0.2032438089883211}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9935047981406628, inter_leg: 0.9962957034758989, stance_knee: 0.9882826638053747, swing_knee: 0.8721268777590776, stance_ankle: 1.0611718424750904, swing_ankle: 0.9705126381069072, hip_adduction: 1.0170818369540753}
    pd_gains:
      upper_body: {kp: 36.87703816358781, kd: 1.1053905551129628}
      inter_leg: {kp: 28.04258691026829, kd: 0.17816264045406732}
      stance_knee: {kp: 39.63335887614568, kd: 1.320435149698905}
      swing_knee: {kp: 2.7784711751877347, kd: 0.10553634811553331}
      stance_ankle: {kp: 34.451047470825266, kd: 0.37602449133939064}
      swing_ankle: {kp: 6.794364917934222, kd: 0.44507905777699946}
      hip_adduction: {kp: 15.52386593976306, kd: 1.0605162199022014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048381751662148975, phi_a_st: -0.19051340115221313, dphi_b: -0.048546015256231055, dphi_k_st: 0.037851255326483715, dphi_k_sw: -0.015409642795247404, dphi_a_st: 0.01205656239928701, bias: -0.4642116048465562}
      inter_leg: {phi_t_st: -0.05796029302156697, phi_il: -0.0055162442716836955, phi_k_st: 0.05807608764798974, phi_k_sw: -0.15409894974279462, phi_a_st: 0.07185368928666436, dphi_il: -0.1714762042929436, bias: 0.4832382098344462}
      stance_knee: {phi_k_st: 0.007262811907278443, dphi_k_st: 0.07095567081167714, bias: 0.0693802044785114}
      swing_knee: {phi_k_sw: 0.08366219714267152, dphi_k_sw: 0.023284762765160227, bias: -0.14678973481381946}
      stance_ankle: {phi_b: -0.029598463929674537, phi_k_st: 0.022638441463066813, phi_a_st: 0.03760211205418681, phi_a_sw: 0.11230829586483548, dphi_t_st: -0.039440956911133175, dphi_il: -0.04078242082042654, dphi_k_st: -0.007289013078686995, dphi_a_st: 0.0016746441849557073, dphi_a_sw: -0.004325339112389306, bias: -0.5471712232287109}
      swing_ankle: {phi_a_sw: -0.05400605130235229, dphi_a_sw: -0.027721154212373693, bias: 0.06711869394104145}
      hip_adduction: {phi_a_st: 0.15809647673468616, dphi_a_st: -0.04010980133943818, phi_roll: -0.01226691837026782, phi_yaw: -0.13802841489606538, phi_add: 0.09504065828635644, dphi_roll: 0.1183023157757217, dphi_yaw: 0.058236155097722564, dphi_add: -0.09446401141897817, bias: 0.21690000966329032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.952357778258477, inter_leg: 1.0514734302146542, stance_knee: 0.9955797089096852, swing_knee: 0.8501762536822901, stance_ankle: 1.0287217931218184, swing_ankle: 1.0017450017257652, hip_adduction: 0.9856757954085378}
    pd_gains:
      upper_body: {kp: 36.87301215662925, kd: 1.1083066159891592}
      inter_leg: {kp: 28.021077301419144, kd: 0.20824529087204777}
      stance_knee: {kp: 39.644868784524185, kd: 1.3118775109170147}
      swing_knee: {kp: 2.779346110964757, kd: 0.11148591956239307}
      stance_ankle: {kp: 34.42448192115104, kd: 0.38083084874475026}
      swing_ankle: {kp: 6.790186151874175, kd: 0.40843194257409676}
      hip_adduction: {kp: 15.496542686966198, kd: 1.0471336245919598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06581332298617946, phi_a_st: -0.1950561072626277, dphi_b: -0.05978142331780221, dphi_k_st: 0.06909676475108914, dphi_k_sw: -0.019390047278524156, dphi_a_st: 0.0056145020185890335, bias: -0.46745778065927895}
      inter_leg: {phi_t_st: -0.017448970907662082, phi_il: -0.005679959209742591, phi_k_st: 0.04582034457527645, phi_k_sw: -0.12054409510129323, phi_a_st: 0.07963256577324004, dphi_il: -0.149166830913624, bias: 0.49175863853236323}
      stance_knee: {phi_k_st: -0.000812503409484861, dphi_k_st: 0.02828138726668155, bias: 0.062399207539379414}
      swing_knee: {phi_k_sw: 0.09495601436867485, dphi_k_sw: 0.015455200293923945, bias: -0.1436302572566398}
      stance_ankle: {phi_b: -0.06480566949492772, phi_k_st: 0.011684788831679754, phi_a_st: 0.030844740424467488, phi_a_sw: 0.11488081245682419, dphi_t_st: -0.07275397151124063, dphi_il: -0.020552997771916846, dphi_k_st: -0.012375815578817909, dphi_a_st: -0.023315527449265083, dphi_a_sw: -0.004476445937338413, bias: -0.5504026170472303}
      swing_ankle: {phi_a_sw: -0.09103868306929291, dphi_a_sw: -0.03804130094278596, bias: 0.04542640143204256}
      hip_adduction: {phi_a_st: 0.14907954761731107, dphi_a_st: -0.04492942593368239, phi_roll: -0.0069936714641718025, phi_yaw: -0.12481491127546887, phi_add: 0.10822009596331877, dphi_roll: 0.12404852181892954, dphi_yaw: 0.06366934667603444, dphi_add: -0.08700949178217546, bias: 0.19603556732381797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9202186539686613, inter_leg: 1.004905807647602, stance_knee: 0.9456418515333638, swing_knee: 0.8507042239520733, stance_ankle: 1.0413993325630027, swing_ankle: 1.0155328453444017, hip_adduction: 1.0019348379499506}
    pd_gains:
      upper_body: {kp: 36.8543968453176, kd: 1.1409707443715624}
      inter_leg: {kp: 28.048655583189603, kd: 0.2250531518429798}
      stance_knee: {kp: 39.61523534325483, kd: 1.3183513897324504}
      swing_knee: {kp: 2.7346786170294255, kd: 0.11395287990966735}
      stance_ankle: {kp: 34.47312413041899, kd: 0.3769914909546754}
      swing_ankle: {kp: 6.792173795104292, kd: 0.44962618527746995}
      hip_adduction: {kp: 15.555354051879672, kd: 1.050351007828511}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05872145442751914, phi_a_st: -0.19544659879514478, dphi_b: -0.04330252389049015, dphi_k_st: 0.11582551110482721, dphi_k_sw: -0.022913598286959123, dphi_a_st: -0.028643879740529496, bias: -0.4731762176700057}
      inter_leg: {phi_t_st: -0.05183198277244565, phi_il: -0.021176269766956295, phi_k_st: 0.06027078362811343, phi_k_sw: -0.16610297126944623, phi_a_st: 0.075953535481485, dphi_il: -0.1555265473354288, bias: 0.4986407565775333}
      stance_knee: {phi_k_st: 0.015205452849721607, dphi_k_st: 0.0315114787471151, bias: 0.08265993562485054}
      swing_knee: {phi_k_sw: 0.08817267317977164, dphi_k_sw: 0.01365856312519406, bias: -0.13201328109937022}
      stance_ankle: {phi_b: -0.0328765820188694, phi_k_st: 0.02622694495081536, phi_a_st: 0.07595409229995477, phi_a_sw: 0.10446142981988835, dphi_t_st: -0.06993091348474827, dphi_il: -0.05123247007328723, dphi_k_st: 0.0049137948953867335, dphi_a_st: 0.0034373445161102233, dphi_a_sw: 0.006117641835440107, bias: -0.5314328103273633}
      swing_ankle: {phi_a_sw: 0.006153292453582811, dphi_a_sw: -0.035025622486779685, bias: 0.06710070691343804}
      hip_adduction: {phi_a_st: 0.15240286322474209, dphi_a_st: -0.029212844690750008, phi_roll: 0.015424712923827317, phi_yaw: -0.1352164773934435, phi_add: 0.11519419365916267, dphi_roll: 0.1295600768242895, dphi_yaw: 0.05315166229274569, dphi_add: -0.07527178509575605, bias: 0.21757324218645846}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 63d32b771796f7f8
