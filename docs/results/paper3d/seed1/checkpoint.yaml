lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 207
generation: 207
evaluations: 31050
generation_rows: 207
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301]
previous_elite_fitness: []
elite_generation: [157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206]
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
    learning_rates: {upper_body: 0.9185504210898519, inter_leg: 1.003877867412196, stance_knee: 1.0294980486572534, swing_knee: 0.9165597685346767, stance_ankle: 1.048053504864882, swing_ankle: 1.0329379839667363, hip_adduction: 0.9969275288427983}
    pd_gains:
      upper_body: {kp: 36.89446499601338, kd: 1.0944300488171619}
      inter_leg: {kp: 28.05720841477545, kd: 0.25580912210550844}
      stance_knee: {kp: 39.56707812030433, kd: 1.3028912374146344}
      swing_knee: {kp: 2.748895318903712, kd: 0.12201706254282073}
      stance_ankle: {kp: 34.412216948425076, kd: 0.40816977984481495}
      swing_ankle: {kp: 6.794781102631512, kd: 0.4259102422695309}
      hip_adduction: {kp: 15.583191641209492, kd: 1.0519065566443326}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06331093025309784, phi_a_st: -0.17030918499930506, dphi_b: -0.028457292244864308, dphi_k_st: 0.061235115603741445, dphi_k_sw: -0.019570890350714288, dphi_a_st: -0.0046312075647669745, bias: -0.4552401510501713}
      inter_leg: {phi_t_st: -0.0069059994001429165, phi_il: -0.004545970549615946, phi_k_st: 0.03328580321572648, phi_k_sw: -0.12046948049940427, phi_a_st: 0.035153510342897876, dphi_il: -0.08242750445006401, bias: 0.5005522798469496}
      stance_knee: {phi_k_st: -0.009772573550336793, dphi_k_st: 0.1255253565727209, bias: 0.07445799932323664}
      swing_knee: {phi_k_sw: 0.022152378345491542, dphi_k_sw: -0.02804365538851208, bias: -0.09185068858599002}
      stance_ankle: {phi_b: -0.046703293594403596, phi_k_st: 0.017653223097434403, phi_a_st: 0.056005808674412, phi_a_sw: 0.1427953480601286, dphi_t_st: -0.001738153483333128, dphi_il: -0.024128569595653904, dphi_k_st: 0.03005478564471977, dphi_a_st: -0.014028121215529862, dphi_a_sw: -0.018962554655292316, bias: -0.5313516853218724}
      swing_ankle: {phi_a_sw: -0.06914770447521583, dphi_a_sw: -0.013105633988098879, bias: 0.05798519604143693}
      hip_adduction: {phi_a_st: 0.1064416504299588, dphi_a_st: -0.08429923969652009, phi_roll: 0.0029963338364316448, phi_yaw: -0.1244041720132143, phi_add: 0.12437341899237195, dphi_roll: 0.07398574705749661, dphi_yaw: 0.06408158674502391, dphi_add: -0.0567856257690325, bias: 0.19519298207737515}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8773921107721894, inter_leg: 0.9984453436696699, stance_knee: 1.0576944811816573, swing_knee: 0.9095292085206994, stance_ankle: 1.0545928972189924, swing_ankle: 1.036233040869482, hip_adduction: 0.9719998352075581}
    pd_gains:
      upper_body: {kp: 36.876994850112595, kd: 1.0830554080723298}
      inter_leg: {kp: 28.04230162247935, kd: 0.23583572473119396}
      stance_knee: {kp: 39.56949241679997, kd: 1.3290871178928307}
      swing_knee: {kp: 2.741986566935682, kd: 0.11974771692402937}
      stance_ankle: {kp: 34.395526879422036, kd: 0.34416077030687114}
      swing_ankle: {kp: 6.728047642655168, kd: 0.41140675202572446}
      hip_adduction: {kp: 15.590204277323458, kd: 1.053720161465707}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06341803965146675, phi_a_st: -0.17216634256389757, dphi_b: -0.04910837851348028, dphi_k_st: 0.08201263604532623, dphi_k_sw: -0.01621792622152733, dphi_a_st: -0.03368922046292257, bias: -0.46462299735153895}
      inter_leg: {phi_t_st: -0.003958563880983531, phi_il: 0.0010474264981141608, phi_k_st: 0.021249722905048903, phi_k_sw: -0.12096706933033267, phi_a_st: 0.040430226420220185, dphi_il: -0.11506606341332287, bias: 0.5191088320136266}
      stance_knee: {phi_k_st: -0.004818505633959795, dphi_k_st: 0.1260146528217609, bias: 0.08082497412560108}
      swing_knee: {phi_k_sw: 0.03269359483695919, dphi_k_sw: 0.0026033027143253363, bias: -0.1237717215994053}
      stance_ankle: {phi_b: -0.04938474010104708, phi_k_st: 0.054881486517982386, phi_a_st: 0.064783708441619, phi_a_sw: 0.12739009305041782, dphi_t_st: 0.021702948294614294, dphi_il: -0.02608669962479035, dphi_k_st: 0.02665148653321144, dphi_a_st: -0.009177919778495032, dphi_a_sw: -0.0032493958266402944, bias: -0.5382815368367015}
      swing_ankle: {phi_a_sw: -0.0770661552728376, dphi_a_sw: -0.040340510011604915, bias: 0.05198555390892158}
      hip_adduction: {phi_a_st: 0.11883475328820191, dphi_a_st: -0.09197178173487612, phi_roll: 0.009714382786094811, phi_yaw: -0.1393805215262328, phi_add: 0.088109937709582, dphi_roll: 0.0824481685449257, dphi_yaw: 0.08443385744200893, dphi_add: -0.05066240157747414, bias: 0.20550071522186694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8748671983475205, inter_leg: 0.99322567840323, stance_knee: 1.032397127609513, swing_knee: 0.8969243307263641, stance_ankle: 1.0333274037264573, swing_ankle: 1.0255451368705268, hip_adduction: 0.9983923401719577}
    pd_gains:
      upper_body: {kp: 36.88962368955341, kd: 1.091904148401137}
      inter_leg: {kp: 28.088322732147823, kd: 0.2209129332619593}
      stance_knee: {kp: 39.52980817171893, kd: 1.286682079260569}
      swing_knee: {kp: 2.730517044084546, kd: 0.11120031066576637}
      stance_ankle: {kp: 34.37369612094093, kd: 0.4032294522961407}
      swing_ankle: {kp: 6.7338474747558505, kd: 0.4210653611072626}
      hip_adduction: {kp: 15.60640901447731, kd: 0.9955530037352981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04858650050150265, phi_a_st: -0.17617206422674186, dphi_b: -0.04744287897285207, dphi_k_st: 0.05835868096085411, dphi_k_sw: -0.013205893612296358, dphi_a_st: -0.0398681525397852, bias: -0.4660798434240649}
      inter_leg: {phi_t_st: 0.003576130800494407, phi_il: 0.04875802543567825, phi_k_st: 0.01708072537777708, phi_k_sw: -0.10314430054422301, phi_a_st: 0.049631859360757334, dphi_il: -0.11765071933086384, bias: 0.5102089301532623}
      stance_knee: {phi_k_st: -0.01464167950571864, dphi_k_st: 0.15003762877591095, bias: 0.06757025458027284}
      swing_knee: {phi_k_sw: 0.051927846911644475, dphi_k_sw: -0.03196612099293796, bias: -0.11971679427708055}
      stance_ankle: {phi_b: -0.03902618488510484, phi_k_st: 0.04383598464420051, phi_a_st: 0.03591166411578186, phi_a_sw: 0.1468892029572535, dphi_t_st: -0.0043442803770282964, dphi_il: -0.01656555811584102, dphi_k_st: 0.03230153120130059, dphi_a_st: 0.031868424231578506, dphi_a_sw: 0.0032088196961230168, bias: -0.5533802203485226}
      swing_ankle: {phi_a_sw: -0.05897887830261044, dphi_a_sw: -0.03389208791635146, bias: 0.0706876444324311}
      hip_adduction: {phi_a_st: 0.12099069193265528, dphi_a_st: -0.0936996285141025, phi_roll: 0.0024507219928832404, phi_yaw: -0.1195253135038575, phi_add: 0.07226127841606597, dphi_roll: 0.10922047416468673, dphi_yaw: 0.0571546276908196, dphi_add: -0.030244686300521663, bias: 0.20062682018028993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8748671983475205, inter_leg: 0.99322567840323, stance_knee: 1.032397127609513, swing_knee: 0.9094667259807088, stance_ankle: 1.0319018593476077, swing_ankle: 1.0255451368705268, hip_adduction: 0.9893235967957608}
    pd_gains:
      upper_body: {kp: 36.878581141126865, kd: 1.0799591506293704}
      inter_leg: {kp: 28.088322732147823, kd: 0.2209129332619593}
      stance_knee: {kp: 39.52032485735805, kd: 1.286682079260569}
      swing_knee: {kp: 2.730517044084546, kd: 0.11120031066576637}
      stance_ankle: {kp: 34.37369612094093, kd: 0.4032294522961407}
      swing_ankle: {kp: 6.7338474747558505, kd: 0.4210653611072626}
      hip_adduction: {kp: 15.599525932250083, kd: 0.9955530037352981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04858650050150265, phi_a_st: -0.18430076310004578, dphi_b: -0.04744287897285207, dphi_k_st: 0.05835868096085411, dphi_k_sw: -0.019584645003920653, dphi_a_st: -0.025058702500381246, bias: -0.4648600905898336}
      inter_leg: {phi_t_st: -0.002996417453853679, phi_il: 0.04875802543567825, phi_k_st: 0.026158573090887965, phi_k_sw: -0.10314430054422301, phi_a_st: 0.049631859360757334, dphi_il: -0.11765071933086384, bias: 0.5102089301532623}
      stance_knee: {phi_k_st: -0.01464167950571864, dphi_k_st: 0.09029662663798342, bias: 0.06757025458027284}
      swing_knee: {phi_k_sw: 0.051927846911644475, dphi_k_sw: -0.016871855022506675, bias: -0.09217819181803066}
      stance_ankle: {phi_b: -0.04268992993053837, phi_k_st: 0.04122859868032012, phi_a_st: 0.03591166411578186, phi_a_sw: 0.13087493412201506, dphi_t_st: -0.0043442803770282964, dphi_il: -0.014369806572331131, dphi_k_st: 0.03230153120130059, dphi_a_st: 0.026922239133977174, dphi_a_sw: -0.0028765856994608496, bias: -0.559621416126091}
      swing_ankle: {phi_a_sw: -0.05897887830261044, dphi_a_sw: -0.04152347327620345, bias: 0.06238386907361509}
      hip_adduction: {phi_a_st: 0.12099069193265528, dphi_a_st: -0.08773184363512643, phi_roll: 0.011306982840079593, phi_yaw: -0.1195253135038575, phi_add: 0.07226127841606597, dphi_roll: 0.10922047416468673, dphi_yaw: 0.056415085267733305, dphi_add: -0.03507686488540474, bias: 0.20062682018028993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8732021319045085, inter_leg: 0.9941429000070957, stance_knee: 1.0292115732586418, swing_knee: 0.9018041823349654, stance_ankle: 1.0383026174348917, swing_ankle: 1.0296176828548842, hip_adduction: 0.9881487934402314}
    pd_gains:
      upper_body: {kp: 36.875476304133656, kd: 1.0771844567621316}
      inter_leg: {kp: 28.088103843332345, kd: 0.2268126088331647}
      stance_knee: {kp: 39.51535163960415, kd: 1.2907608922653315}
      swing_knee: {kp: 2.7182490167432154, kd: 0.11030675980451488}
      stance_ankle: {kp: 34.37012291838676, kd: 0.3972143319310995}
      swing_ankle: {kp: 6.731669066689341, kd: 0.4266710254038542}
      hip_adduction: {kp: 15.602836350608822, kd: 0.9978917503161234}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04939436214486898, phi_a_st: -0.1877468102048733, dphi_b: -0.04346107558827543, dphi_k_st: 0.05825684483894665, dphi_k_sw: -0.02277473758622911, dphi_a_st: -0.025659262638165526, bias: -0.47167119545748826}
      inter_leg: {phi_t_st: -0.005984210579365353, phi_il: 0.05027899086352461, phi_k_st: 0.026360888923401646, phi_k_sw: -0.11461510279736009, phi_a_st: 0.04229487917804427, dphi_il: -0.12307956659049052, bias: 0.5048539373772915}
      stance_knee: {phi_k_st: -0.014624925274123953, dphi_k_st: 0.08662967638810681, bias: 0.06927090058353169}
      swing_knee: {phi_k_sw: 0.05594800038256277, dphi_k_sw: -0.007679051866847388, bias: -0.09053774573220635}
      stance_ankle: {phi_b: -0.043017583234151585, phi_k_st: 0.04804787061985813, phi_a_st: 0.03258735172112103, phi_a_sw: 0.1314410007610643, dphi_t_st: -0.0004896479455786381, dphi_il: -0.0197358297067524, dphi_k_st: 0.03107206582438858, dphi_a_st: 0.028721744601835256, dphi_a_sw: -0.0062159814863775595, bias: -0.5534411774225797}
      swing_ankle: {phi_a_sw: -0.060591609808171965, dphi_a_sw: -0.03655714937457099, bias: 0.05785730579236756}
      hip_adduction: {phi_a_st: 0.11314021700726644, dphi_a_st: -0.08832959349610377, phi_roll: 0.01388870344404778, phi_yaw: -0.12558840720909578, phi_add: 0.06526147515991854, dphi_roll: 0.11071696881964324, dphi_yaw: 0.05250707932576417, dphi_add: -0.029920551371527427, bias: 0.1990958221912006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8794809110829618, inter_leg: 0.9856520917064417, stance_knee: 1.0348629390444795, swing_knee: 0.9137940342764425, stance_ankle: 1.0282567478711984, swing_ankle: 1.0287729158641712, hip_adduction: 0.9803208213041694}
    pd_gains:
      upper_body: {kp: 36.87354117641143, kd: 1.0822087324353746}
      inter_leg: {kp: 28.084231610457053, kd: 0.21545947297225207}
      stance_knee: {kp: 39.51909560149813, kd: 1.2944155216210107}
      swing_knee: {kp: 2.7276609076049936, kd: 0.11749122773921494}
      stance_ankle: {kp: 34.375336600894336, kd: 0.3904801772963606}
      swing_ankle: {kp: 6.7326139168355805, kd: 0.42210818460630695}
      hip_adduction: {kp: 15.60809819799308, kd: 1.0037361053102736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051351234812575974, phi_a_st: -0.19526541005399048, dphi_b: -0.045614895887188214, dphi_k_st: 0.05189701487625467, dphi_k_sw: -0.030060416874822117, dphi_a_st: -0.021953928787914186, bias: -0.47812265672193466}
      inter_leg: {phi_t_st: -0.0054977115122801495, phi_il: 0.05635411377344278, phi_k_st: 0.028841987214411457, phi_k_sw: -0.11458565594167755, phi_a_st: 0.04827034135060141, dphi_il: -0.12054897192053113, bias: 0.5170083057053366}
      stance_knee: {phi_k_st: -0.023060423509814285, dphi_k_st: 0.08658218695199116, bias: 0.06811109423923363}
      swing_knee: {phi_k_sw: 0.061710910179137136, dphi_k_sw: -0.019884333270803953, bias: -0.09184097477095902}
      stance_ankle: {phi_b: -0.03669773580515043, phi_k_st: 0.04740696283218801, phi_a_st: 0.02732449138304077, phi_a_sw: 0.13757800255429925, dphi_t_st: 0.0021321401194282236, dphi_il: -0.01773034611031426, dphi_k_st: 0.040297269032558355, dphi_a_st: 0.02694365866510358, dphi_a_sw: -0.006857160189349809, bias: -0.562409390032238}
      swing_ankle: {phi_a_sw: -0.06518000604286597, dphi_a_sw: -0.03838169755674975, bias: 0.061922374936233336}
      hip_adduction: {phi_a_st: 0.11494099779743852, dphi_a_st: -0.08980349119573611, phi_roll: 0.0022386777517475506, phi_yaw: -0.12544422842067204, phi_add: 0.06323878662392862, dphi_roll: 0.10759543449605385, dphi_yaw: 0.054450599963199176, dphi_add: -0.03560820370549301, bias: 0.2000646807033423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9151850434062571, inter_leg: 1.0033238023085387, stance_knee: 1.0642394147740413, swing_knee: 0.8980789985252053, stance_ankle: 1.0698601202900213, swing_ankle: 1.022914066094619, hip_adduction: 0.9988057099234039}
    pd_gains:
      upper_body: {kp: 36.88284990848282, kd: 1.1075980901701252}
      inter_leg: {kp: 28.04984682323965, kd: 0.2273751555633283}
      stance_knee: {kp: 39.56782805716716, kd: 1.3501203973805023}
      swing_knee: {kp: 2.7146836600223336, kd: 0.12410609200636222}
      stance_ankle: {kp: 34.39849848496615, kd: 0.4020977041986708}
      swing_ankle: {kp: 6.710703742459757, kd: 0.40203755479009673}
      hip_adduction: {kp: 15.59717346678183, kd: 1.0637909261972438}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04936658465073456, phi_a_st: -0.14855076699603195, dphi_b: -0.05480592937851208, dphi_k_st: 0.08076487479852733, dphi_k_sw: -0.009929798620391114, dphi_a_st: -0.016247147719207485, bias: -0.49599327460118514}
      inter_leg: {phi_t_st: -0.013019682942117217, phi_il: 0.0013222485073559917, phi_k_st: 0.023488497446478962, phi_k_sw: -0.1175941121325005, phi_a_st: 0.031848144392358786, dphi_il: -0.10614486154326674, bias: 0.49579282729706475}
      stance_knee: {phi_k_st: 0.030582201043435314, dphi_k_st: 0.09680530409647901, bias: 0.06682089784961107}
      swing_knee: {phi_k_sw: 0.07033164942194345, dphi_k_sw: -0.017841331075425605, bias: -0.12066477114976001}
      stance_ankle: {phi_b: -0.060212199989600916, phi_k_st: 0.0033006258937255256, phi_a_st: 0.04362909005388885, phi_a_sw: 0.11147603615286995, dphi_t_st: 0.015278931555858084, dphi_il: -0.015663557280169126, dphi_k_st: 0.008350352826463129, dphi_a_st: 0.021165846324382103, dphi_a_sw: -0.007996769944763261, bias: -0.5202284389221068}
      swing_ankle: {phi_a_sw: -0.08143280850338518, dphi_a_sw: -0.006461888236804336, bias: 0.05381945277122679}
      hip_adduction: {phi_a_st: 0.12316021268783457, dphi_a_st: -0.07907945949599804, phi_roll: -0.020105965347129003, phi_yaw: -0.08810825891408385, phi_add: 0.13149074981513226, dphi_roll: 0.09533876755047475, dphi_yaw: 0.0683677482097535, dphi_add: -0.04492616469178034, bias: 0.17408169803892656}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276031947433167, inter_leg: 0.9818727840054874, stance_knee: 1.0654316486010695, swing_knee: 0.9060264105189626, stance_ankle: 1.0285150283150055, swing_ankle: 1.0274036589895281, hip_adduction: 1.0100695865999654}
    pd_gains:
      upper_body: {kp: 36.89487041529808, kd: 1.093932154937733}
      inter_leg: {kp: 28.041915802375076, kd: 0.23394101840142062}
      stance_knee: {kp: 39.566968102466646, kd: 1.3180357558221842}
      swing_knee: {kp: 2.742722752190519, kd: 0.12485166848944544}
      stance_ankle: {kp: 34.36437777113091, kd: 0.3894200113665091}
      swing_ankle: {kp: 6.71267783313963, kd: 0.4081980246330187}
      hip_adduction: {kp: 15.632049554787388, kd: 1.0792477412491694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053657967755698505, phi_a_st: -0.16930866530773192, dphi_b: -0.023408786696314222, dphi_k_st: 0.08021790798457032, dphi_k_sw: -0.03352684800370679, dphi_a_st: -0.01770463579732784, bias: -0.4915607581820918}
      inter_leg: {phi_t_st: -0.011481776475877468, phi_il: 0.007037717113535165, phi_k_st: 0.021236039344884057, phi_k_sw: -0.13914660824237987, phi_a_st: 0.04687807905123438, dphi_il: -0.10853960678884839, bias: 0.5114770740680532}
      stance_knee: {phi_k_st: 0.005574458563934637, dphi_k_st: 0.10588734573751012, bias: 0.07485933986093579}
      swing_knee: {phi_k_sw: 0.06363561196911341, dphi_k_sw: -0.017682833976342602, bias: -0.11486964934275831}
      stance_ankle: {phi_b: -0.062502005193876, phi_k_st: 0.03733635701606078, phi_a_st: 0.052687604346723496, phi_a_sw: 0.12791570335825775, dphi_t_st: 0.003257435312838665, dphi_il: -0.037510739024521164, dphi_k_st: 0.05215111022066778, dphi_a_st: -0.016824519586818538, dphi_a_sw: -0.009111582249422042, bias: -0.5537055533212527}
      swing_ankle: {phi_a_sw: -0.0753182419601556, dphi_a_sw: -0.03485888696836575, bias: 0.07876554824740896}
      hip_adduction: {phi_a_st: 0.1299760024518685, dphi_a_st: -0.07935427420404538, phi_roll: -0.013406017751092047, phi_yaw: -0.08847928369215227, phi_add: 0.08743595806503712, dphi_roll: 0.10179147054954134, dphi_yaw: 0.04264302926973962, dphi_add: -0.05595314002434091, bias: 0.19775615511580705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276031947433167, inter_leg: 0.9818727840054874, stance_knee: 1.0654316486010695, swing_knee: 0.9090064781063769, stance_ankle: 1.021670113525925, swing_ankle: 1.0274036589895281, hip_adduction: 1.0100695865999654}
    pd_gains:
      upper_body: {kp: 36.89603857067216, kd: 1.093932154937733}
      inter_leg: {kp: 28.038409505552092, kd: 0.23394101840142062}
      stance_knee: {kp: 39.56926046428604, kd: 1.318535304115917}
      swing_knee: {kp: 2.742722752190519, kd: 0.12485166848944544}
      stance_ankle: {kp: 34.370697825269325, kd: 0.3894200113665091}
      swing_ankle: {kp: 6.71267783313963, kd: 0.4081980246330187}
      hip_adduction: {kp: 15.592366731063388, kd: 1.0792477412491694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0567057894009722, phi_a_st: -0.1735022964337224, dphi_b: -0.029787163120039865, dphi_k_st: 0.08021790798457032, dphi_k_sw: -0.03352684800370679, dphi_a_st: -0.01770463579732784, bias: -0.48474438591362234}
      inter_leg: {phi_t_st: -0.004961535169856215, phi_il: 0.007037717113535165, phi_k_st: 0.021484079384878483, phi_k_sw: -0.13914660824237987, phi_a_st: 0.05110990469675826, dphi_il: -0.10853960678884839, bias: 0.4965199291187277}
      stance_knee: {phi_k_st: 0.0033335248742483083, dphi_k_st: 0.10588734573751012, bias: 0.07485933986093579}
      swing_knee: {phi_k_sw: 0.053592335116516024, dphi_k_sw: -0.017682833976342602, bias: -0.11415537751966137}
      stance_ankle: {phi_b: -0.062502005193876, phi_k_st: 0.03250877320323654, phi_a_st: 0.05138952716478353, phi_a_sw: 0.14417993387708575, dphi_t_st: -0.010046474576354207, dphi_il: -0.037510739024521164, dphi_k_st: 0.04944155673617878, dphi_a_st: 0.004756717622892718, dphi_a_sw: -0.009111582249422042, bias: -0.5537055533212527}
      swing_ankle: {phi_a_sw: -0.0753182419601556, dphi_a_sw: -0.03485888696836575, bias: 0.07876554824740896}
      hip_adduction: {phi_a_st: 0.1299760024518685, dphi_a_st: -0.07130656476255044, phi_roll: 0.006559848539867111, phi_yaw: -0.08847928369215227, phi_add: 0.08383120158714068, dphi_roll: 0.10179147054954134, dphi_yaw: 0.06676402041622329, dphi_add: -0.05595314002434091, bias: 0.19539945031541742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9160311609296317, inter_leg: 1.0537514344836172, stance_knee: 1.057365409258666, swing_knee: 0.9028208701419786, stance_ankle: 1.014637764974142, swing_ankle: 1.0121260982169467, hip_adduction: 0.9886450777031054}
    pd_gains:
      upper_body: {kp: 36.88162610991885, kd: 1.0702274889082712}
      inter_leg: {kp: 28.04620413426861, kd: 0.21708663852738835}
      stance_knee: {kp: 39.583255461369305, kd: 1.3282233628025952}
      swing_knee: {kp: 2.748994156748439, kd: 0.12122382756309477}
      stance_ankle: {kp: 34.41427402034291, kd: 0.38813919041309847}
      swing_ankle: {kp: 6.745720742471742, kd: 0.39084515378506424}
      hip_adduction: {kp: 15.60204443046656, kd: 1.0732951957745533}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07254478635115906, phi_a_st: -0.18015049972139754, dphi_b: -0.023546177223530043, dphi_k_st: 0.09451200045060637, dphi_k_sw: -0.012888495629770118, dphi_a_st: 0.0029746518218881257, bias: -0.44372159728736016}
      inter_leg: {phi_t_st: 0.0073918685183345725, phi_il: -0.01718842951980689, phi_k_st: 0.017115579769511696, phi_k_sw: -0.11276142924136787, phi_a_st: 0.049786690500004824, dphi_il: -0.12153399883225985, bias: 0.5106053286185293}
      stance_knee: {phi_k_st: 0.012556457153157473, dphi_k_st: 0.11013780569970974, bias: 0.07131317575842097}
      swing_knee: {phi_k_sw: -0.0060999643136396345, dphi_k_sw: -0.0127953041340104, bias: -0.0865064916292651}
      stance_ankle: {phi_b: -0.053328251348685934, phi_k_st: 0.03585670245266769, phi_a_st: 0.0482622237717113, phi_a_sw: 0.13762083089821436, dphi_t_st: 0.0015436681836430606, dphi_il: -0.032906075058729334, dphi_k_st: 0.04629756014306702, dphi_a_st: -0.0011816955902077043, dphi_a_sw: -0.007420902888775616, bias: -0.5623373273263981}
      swing_ankle: {phi_a_sw: -0.08471417846438752, dphi_a_sw: -0.020966769953782414, bias: 0.035956122728717316}
      hip_adduction: {phi_a_st: 0.11651769953979227, dphi_a_st: -0.07727865576582059, phi_roll: 0.009371932076542218, phi_yaw: -0.08328861505815108, phi_add: 0.12376301650956832, dphi_roll: 0.061046521553264135, dphi_yaw: 0.06755809199463741, dphi_add: -0.06376268988248286, bias: 0.20154057028145037}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8775886299002532, inter_leg: 0.9953839946972134, stance_knee: 1.0760801937444802, swing_knee: 0.8968716602349863, stance_ankle: 1.030384075864151, swing_ankle: 1.0267148739386645, hip_adduction: 0.9995604907896095}
    pd_gains:
      upper_body: {kp: 36.88538727792045, kd: 1.0898629588236959}
      inter_leg: {kp: 28.06898437221443, kd: 0.19657996842089778}
      stance_knee: {kp: 39.60372220998675, kd: 1.3150668052459538}
      swing_knee: {kp: 2.739968248720372, kd: 0.11396159805592153}
      stance_ankle: {kp: 34.37923861501247, kd: 0.3841290535959217}
      swing_ankle: {kp: 6.736102078379305, kd: 0.3833497240779881}
      hip_adduction: {kp: 15.589835627586556, kd: 0.9744522339614394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0620542922047696, phi_a_st: -0.16185056494132752, dphi_b: -0.02993299154946196, dphi_k_st: 0.09650373507420279, dphi_k_sw: -0.006090093540401052, dphi_a_st: 0.0017350811752112924, bias: -0.45086148941824106}
      inter_leg: {phi_t_st: -0.0014564327503759902, phi_il: 0.01757353112213623, phi_k_st: 0.03666571205223387, phi_k_sw: -0.1473865294084692, phi_a_st: 0.0392734032667707, dphi_il: -0.10933689330254, bias: 0.5124795080921765}
      stance_knee: {phi_k_st: 0.03123624065024029, dphi_k_st: 0.0721409627087347, bias: 0.06578379620904308}
      swing_knee: {phi_k_sw: 0.040106179901853924, dphi_k_sw: -0.015752966740700588, bias: -0.12365284243876462}
      stance_ankle: {phi_b: -0.07060626105753837, phi_k_st: 0.041381008971507156, phi_a_st: 0.07951253163162253, phi_a_sw: 0.13628120341105318, dphi_t_st: 0.019292354543765374, dphi_il: -0.015277672701935564, dphi_k_st: 0.025175513618249327, dphi_a_st: 0.006063159483006267, dphi_a_sw: -0.010421266567746227, bias: -0.5582257263783996}
      swing_ankle: {phi_a_sw: -0.09227401313028483, dphi_a_sw: -0.04784731324273112, bias: 0.06638525132418899}
      hip_adduction: {phi_a_st: 0.10554577036356057, dphi_a_st: -0.07830626131550351, phi_roll: -0.006612174400184873, phi_yaw: -0.08599832094948567, phi_add: 0.08844008502202018, dphi_roll: 0.13230317223994, dphi_yaw: 0.07252552531811748, dphi_add: -0.04780874177953413, bias: 0.17754451749387448}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9285560328680665, inter_leg: 1.0531533292028672, stance_knee: 1.0232414266153593, swing_knee: 0.8690473599549433, stance_ankle: 1.0521751845937934, swing_ankle: 1.0148229903317716, hip_adduction: 0.9927997433835535}
    pd_gains:
      upper_body: {kp: 36.883689955246474, kd: 1.071345944944495}
      inter_leg: {kp: 28.059880032012376, kd: 0.20230631648509956}
      stance_knee: {kp: 39.58020108287238, kd: 1.3272854521669275}
      swing_knee: {kp: 2.752235081556905, kd: 0.11663600463092498}
      stance_ankle: {kp: 34.369599801609596, kd: 0.4187436409391062}
      swing_ankle: {kp: 6.7517522547550985, kd: 0.3913169055763611}
      hip_adduction: {kp: 15.580332446616087, kd: 1.0579400297895207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05074146344224658, phi_a_st: -0.18552406153692208, dphi_b: -0.06042897933775068, dphi_k_st: 0.042122124282355566, dphi_k_sw: 0.009824027349523312, dphi_a_st: 0.002003745145014994, bias: -0.4770976165900116}
      inter_leg: {phi_t_st: -0.019271272987085347, phi_il: 0.0025008178596237266, phi_k_st: 0.017310362425722165, phi_k_sw: -0.1141097698420883, phi_a_st: 0.04713741018107123, dphi_il: -0.14160481723595927, bias: 0.5151094431387265}
      stance_knee: {phi_k_st: 0.004499879546231287, dphi_k_st: 0.09690785651309101, bias: 0.0685366334642681}
      swing_knee: {phi_k_sw: 0.0760071857407579, dphi_k_sw: -0.013893314088226784, bias: -0.12826686880489893}
      stance_ankle: {phi_b: -0.04946298034300463, phi_k_st: 0.044537664669195405, phi_a_st: 0.047844865904402026, phi_a_sw: 0.1105421917744622, dphi_t_st: -0.003054956309491621, dphi_il: -0.02498999803580236, dphi_k_st: 0.04495839173934329, dphi_a_st: 0.008706105570721386, dphi_a_sw: -0.004250203953620999, bias: -0.5575424583345188}
      swing_ankle: {phi_a_sw: -0.04583159331043454, dphi_a_sw: 0.0014312337786598602, bias: 0.056255815190599315}
      hip_adduction: {phi_a_st: 0.0987677286455951, dphi_a_st: -0.08721223150256718, phi_roll: 0.015402961656821756, phi_yaw: -0.0880002758286594, phi_add: 0.12172343587438446, dphi_roll: 0.05762809937924163, dphi_yaw: 0.0875163119713759, dphi_add: -0.07881360546961873, bias: 0.21219212957359346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429531202868586, inter_leg: 1.052264722996763, stance_knee: 1.054237546480137, swing_knee: 0.918581734901142, stance_ankle: 1.029775123463808, swing_ankle: 1.0222764180220862, hip_adduction: 0.9911105352716293}
    pd_gains:
      upper_body: {kp: 36.88013987460859, kd: 1.0788752476640784}
      inter_leg: {kp: 28.059857288920696, kd: 0.1984981422676597}
      stance_knee: {kp: 39.5842919240816, kd: 1.3116218247941107}
      swing_knee: {kp: 2.7598205599100534, kd: 0.10785362464335642}
      stance_ankle: {kp: 34.39855845289554, kd: 0.42240109006450843}
      swing_ankle: {kp: 6.751717599712701, kd: 0.401241743940469}
      hip_adduction: {kp: 15.590258178931622, kd: 1.0587706280245441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05124856167179799, phi_a_st: -0.17831996169342307, dphi_b: -0.049482583637852684, dphi_k_st: 0.04107877318040374, dphi_k_sw: -0.005679342931565147, dphi_a_st: -0.017671836564607114, bias: -0.45522491558104344}
      inter_leg: {phi_t_st: -0.002608684237195771, phi_il: 0.001553173810954369, phi_k_st: 0.04452303777675821, phi_k_sw: -0.08904707862162344, phi_a_st: 0.050912737269481145, dphi_il: -0.09975371804778925, bias: 0.5114021322744083}
      stance_knee: {phi_k_st: 0.0005411408446527989, dphi_k_st: 0.12565363718993589, bias: 0.0660549499596748}
      swing_knee: {phi_k_sw: 0.07369514241423371, dphi_k_sw: -0.028961033076268614, bias: -0.106516000381195}
      stance_ankle: {phi_b: -0.05878560007608911, phi_k_st: 0.02955251646886506, phi_a_st: 0.09111515378541644, phi_a_sw: 0.09482366858473008, dphi_t_st: 0.014983924254761482, dphi_il: -0.022421993063467406, dphi_k_st: 0.032755840997618094, dphi_a_st: 0.01736346327431368, dphi_a_sw: -0.004039252618605753, bias: -0.5542813599588898}
      swing_ankle: {phi_a_sw: -0.04698863196082313, dphi_a_sw: 0.001218357576769676, bias: 0.05559724071802169}
      hip_adduction: {phi_a_st: 0.05868003870523093, dphi_a_st: -0.06850332900354573, phi_roll: 0.015181842698662263, phi_yaw: -0.08539023879271485, phi_add: 0.12127566787617952, dphi_roll: 0.08349893957046166, dphi_yaw: 0.05118913735816425, dphi_add: -0.06766063876938033, bias: 0.20035646396596077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192970592272478, inter_leg: 0.9918797022436951, stance_knee: 1.0772848161168895, swing_knee: 0.8811943895500192, stance_ankle: 1.0148742843666594, swing_ankle: 1.0011429599803867, hip_adduction: 1.0120814465377435}
    pd_gains:
      upper_body: {kp: 36.87147893010875, kd: 1.1089531676320017}
      inter_leg: {kp: 28.044516215015943, kd: 0.20798140549352445}
      stance_knee: {kp: 39.57568834793734, kd: 1.346794025987764}
      swing_knee: {kp: 2.7454997829378707, kd: 0.11782682294300256}
      stance_ankle: {kp: 34.41473799389624, kd: 0.37340580509067905}
      swing_ankle: {kp: 6.719450567477512, kd: 0.39193249846805733}
      hip_adduction: {kp: 15.569831052543803, kd: 1.0710706855988223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06010538503117044, phi_a_st: -0.1674384908743893, dphi_b: -0.03402264758969066, dphi_k_st: 0.050936364579920713, dphi_k_sw: 0.00015397308687103116, dphi_a_st: 0.008949281935921245, bias: -0.4529422906559591}
      inter_leg: {phi_t_st: -0.007320781578109621, phi_il: -0.017138794527193576, phi_k_st: 0.030048211863826637, phi_k_sw: -0.12910102729563883, phi_a_st: 0.054937511197922576, dphi_il: -0.10086164219915547, bias: 0.505396098173887}
      stance_knee: {phi_k_st: 0.011293095479951278, dphi_k_st: 0.12316206021635971, bias: 0.0647748031839916}
      swing_knee: {phi_k_sw: 0.07588714536266049, dphi_k_sw: -0.02435251297219821, bias: -0.09566412640614143}
      stance_ankle: {phi_b: -0.05911042251302797, phi_k_st: 0.05005257380936916, phi_a_st: 0.054492217373672464, phi_a_sw: 0.1031636003442787, dphi_t_st: 0.0018676938341140904, dphi_il: -0.03973299891819329, dphi_k_st: 0.012740263315292547, dphi_a_st: 0.028461480838820403, dphi_a_sw: -0.006447182874194699, bias: -0.5610345076962211}
      swing_ankle: {phi_a_sw: -0.08005016224909556, dphi_a_sw: 0.017046360968473964, bias: 0.05603453791354838}
      hip_adduction: {phi_a_st: 0.15042015757107818, dphi_a_st: -0.09439907877579017, phi_roll: -0.015832289406515578, phi_yaw: -0.09287054191752124, phi_add: 0.12212256510515805, dphi_roll: 0.11898770885678635, dphi_yaw: 0.05194434281278139, dphi_add: -0.05902895486232756, bias: 0.18240070260907246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128793358844407, inter_leg: 0.9804711921007988, stance_knee: 0.9912275480123443, swing_knee: 0.916128953290914, stance_ankle: 1.0562686954686937, swing_ankle: 1.0222805237045296, hip_adduction: 0.9934842225884639}
    pd_gains:
      upper_body: {kp: 36.87318678513594, kd: 1.0911472582397055}
      inter_leg: {kp: 28.04877065721927, kd: 0.20688851742797854}
      stance_knee: {kp: 39.576130710361205, kd: 1.2921573083032232}
      swing_knee: {kp: 2.7386698546020556, kd: 0.11433239981387434}
      stance_ankle: {kp: 34.410146357741574, kd: 0.4483414807821755}
      swing_ankle: {kp: 6.754015109071472, kd: 0.39756107077635583}
      hip_adduction: {kp: 15.552226327053036, kd: 1.0441867578382102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039020571368324805, phi_a_st: -0.16975255368376357, dphi_b: -0.029811067954863598, dphi_k_st: 0.06751799626792745, dphi_k_sw: -0.00010634196514940075, dphi_a_st: 0.01677026477710654, bias: -0.46062318108840417}
      inter_leg: {phi_t_st: -0.009673928674676487, phi_il: -0.0019843600737933604, phi_k_st: 0.034082051569655804, phi_k_sw: -0.1143770395408282, phi_a_st: 0.05410510940109768, dphi_il: -0.10605665419869714, bias: 0.507026362715277}
      stance_knee: {phi_k_st: 0.0032120886063673002, dphi_k_st: 0.12047291111479581, bias: 0.09368392444842828}
      swing_knee: {phi_k_sw: 0.058992148609464806, dphi_k_sw: 0.005030431998289125, bias: -0.14443390018961422}
      stance_ankle: {phi_b: -0.05637338743769243, phi_k_st: 0.027806038918877136, phi_a_st: 0.05539874009078795, phi_a_sw: 0.10305774175655938, dphi_t_st: 0.010720782767132175, dphi_il: -0.004918261762250869, dphi_k_st: 0.008060326844078413, dphi_a_st: 0.00989186635677247, dphi_a_sw: -0.001811046940481532, bias: -0.5472221195721246}
      swing_ankle: {phi_a_sw: -0.0751872880553134, dphi_a_sw: 4.2174432173406294e-05, bias: 0.04285099062914783}
      hip_adduction: {phi_a_st: 0.15376295263001577, dphi_a_st: -0.09060525098816721, phi_roll: 0.016152505853512977, phi_yaw: -0.10108544972946819, phi_add: 0.13050568588027447, dphi_roll: 0.10314418619580676, dphi_yaw: 0.05865231421317919, dphi_add: -0.04796252636949764, bias: 0.18783830778262148}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375897889557064, inter_leg: 1.0059192698187462, stance_knee: 0.9848238748292073, swing_knee: 0.9231039310775264, stance_ankle: 1.0347541615820641, swing_ankle: 1.0008989517411397, hip_adduction: 0.998707684182075}
    pd_gains:
      upper_body: {kp: 36.86261561216147, kd: 1.1055796844461176}
      inter_leg: {kp: 28.048714169277687, kd: 0.22495042093982082}
      stance_knee: {kp: 39.58896527315674, kd: 1.339518932064283}
      swing_knee: {kp: 2.748568697386129, kd: 0.11692677808674122}
      stance_ankle: {kp: 34.39227165551808, kd: 0.37656140856799586}
      swing_ankle: {kp: 6.750214841824614, kd: 0.3984616655617567}
      hip_adduction: {kp: 15.57639485555791, kd: 1.0706912664135515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051818004970641325, phi_a_st: -0.19486742082527062, dphi_b: -0.03661253578362572, dphi_k_st: 0.07014603929728633, dphi_k_sw: 0.012666451793443539, dphi_a_st: 0.007674881497234184, bias: -0.4710974766845382}
      inter_leg: {phi_t_st: -0.009873588634162205, phi_il: 0.0037401511712401173, phi_k_st: 0.022096324548144995, phi_k_sw: -0.140326268828005, phi_a_st: 0.0563004133843267, dphi_il: -0.10356796027391857, bias: 0.5006254118289478}
      stance_knee: {phi_k_st: 0.01327130821404459, dphi_k_st: 0.11948263473724385, bias: 0.07126815575504997}
      swing_knee: {phi_k_sw: 0.07700166980675523, dphi_k_sw: -0.028446629292687105, bias: -0.09403653887506389}
      stance_ankle: {phi_b: -0.06001706977679223, phi_k_st: 0.04027756970286855, phi_a_st: 0.048953466973532034, phi_a_sw: 0.0814959000673955, dphi_t_st: -0.005743030920294871, dphi_il: -0.042551080984731635, dphi_k_st: 0.02869657270814437, dphi_a_st: 0.011279161133237061, dphi_a_sw: -0.0014422434971007154, bias: -0.5601407819696649}
      swing_ankle: {phi_a_sw: -0.08926031628218628, dphi_a_sw: -0.006860993845879286, bias: 0.050060046224885205}
      hip_adduction: {phi_a_st: 0.12359467339864899, dphi_a_st: -0.07747199502301912, phi_roll: 0.03860564988104556, phi_yaw: -0.07979225935336848, phi_add: 0.1386245193036431, dphi_roll: 0.12112614234909498, dphi_yaw: 0.06211272412709397, dphi_add: -0.06721604165634318, bias: 0.19496409195775075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9321525117088518, inter_leg: 0.9952498030109657, stance_knee: 1.071294103451676, swing_knee: 0.9042862617692651, stance_ankle: 1.0169885081381567, swing_ankle: 1.0075846358724128, hip_adduction: 1.0095920972610128}
    pd_gains:
      upper_body: {kp: 36.87127488937146, kd: 1.0819269376876257}
      inter_leg: {kp: 28.0566016868191, kd: 0.2125976134758757}
      stance_knee: {kp: 39.59311044781502, kd: 1.3343290537034267}
      swing_knee: {kp: 2.752639027434384, kd: 0.11786703317618026}
      stance_ankle: {kp: 34.438180042148424, kd: 0.41805986861009997}
      swing_ankle: {kp: 6.7543081176295745, kd: 0.3982810275652614}
      hip_adduction: {kp: 15.53751282989504, kd: 1.0682070809686872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06329429669499793, phi_a_st: -0.20045110050306364, dphi_b: -0.04030797336933605, dphi_k_st: 0.039432493235920255, dphi_k_sw: -0.018413871571559246, dphi_a_st: -0.03623346809491033, bias: -0.4584134546408095}
      inter_leg: {phi_t_st: -0.004516867563737511, phi_il: 0.01617476507008012, phi_k_st: 0.009402484981649747, phi_k_sw: -0.10302057803939696, phi_a_st: 0.061820037413705106, dphi_il: -0.10504487004320857, bias: 0.5096023128049513}
      stance_knee: {phi_k_st: 0.018211854265517503, dphi_k_st: 0.13396264834215688, bias: 0.06339330699359898}
      swing_knee: {phi_k_sw: 0.07843555236824006, dphi_k_sw: -0.025008508952887386, bias: -0.1052561225680628}
      stance_ankle: {phi_b: -0.05428347364870201, phi_k_st: 0.04563201099559817, phi_a_st: 0.05950949702086403, phi_a_sw: 0.12307043803504591, dphi_t_st: 0.00034451024607343693, dphi_il: -0.03239630250896989, dphi_k_st: 0.033740294253559844, dphi_a_st: 0.032437072678342546, dphi_a_sw: -0.0021443389809747554, bias: -0.5620620943695713}
      swing_ankle: {phi_a_sw: -0.059325046190894924, dphi_a_sw: 0.0018418824725926753, bias: 0.040166249464341934}
      hip_adduction: {phi_a_st: 0.1473088640655151, dphi_a_st: -0.10581071300722251, phi_roll: 0.002880317244623452, phi_yaw: -0.10907282445191499, phi_add: 0.11845946379688715, dphi_roll: 0.09581413033257095, dphi_yaw: 0.06285912797580029, dphi_add: -0.06239881381705928, bias: 0.19663831614756033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394814856493684, inter_leg: 0.9728510312709772, stance_knee: 1.0848004903651185, swing_knee: 0.9072233223768612, stance_ankle: 1.061790048651962, swing_ankle: 1.0234076450082439, hip_adduction: 0.9847423653604789}
    pd_gains:
      upper_body: {kp: 36.886650717252785, kd: 1.1107057594403607}
      inter_leg: {kp: 28.041249326873913, kd: 0.2225171274695724}
      stance_knee: {kp: 39.57518568841557, kd: 1.3071714933068757}
      swing_knee: {kp: 2.7410018104410114, kd: 0.11025214699888833}
      stance_ankle: {kp: 34.41321338418395, kd: 0.3739852517104937}
      swing_ankle: {kp: 6.711464676123753, kd: 0.3949067739459714}
      hip_adduction: {kp: 15.550065173810463, kd: 1.0373982914693227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04749440527998656, phi_a_st: -0.19774717913621023, dphi_b: -0.03280598335620905, dphi_k_st: 0.06610917924677188, dphi_k_sw: -0.009943797242596992, dphi_a_st: 0.008686801039065937, bias: -0.46125824532203635}
      inter_leg: {phi_t_st: 0.002417977884044322, phi_il: 0.00692486886885212, phi_k_st: 0.011320748684388595, phi_k_sw: -0.11482015083438418, phi_a_st: 0.04031006596781295, dphi_il: -0.12550695673233597, bias: 0.5292285357708654}
      stance_knee: {phi_k_st: 0.006184144616876466, dphi_k_st: 0.10932232665898833, bias: 0.054262742637913836}
      swing_knee: {phi_k_sw: 0.06772004305627886, dphi_k_sw: -0.013912536190042485, bias: -0.11436015351992473}
      stance_ankle: {phi_b: -0.0423518359545477, phi_k_st: 0.03061860356636384, phi_a_st: 0.06964347910939256, phi_a_sw: 0.10448323440798953, dphi_t_st: -0.016264342268171018, dphi_il: -0.03691915188591408, dphi_k_st: 0.024590659561818915, dphi_a_st: -0.006923227913930955, dphi_a_sw: 0.0025001281454875963, bias: -0.5586168585440934}
      swing_ankle: {phi_a_sw: -0.05509644974102533, dphi_a_sw: -0.04842916462682964, bias: 0.06472452308458267}
      hip_adduction: {phi_a_st: 0.10926775790976549, dphi_a_st: -0.08474155959226495, phi_roll: 0.022837842650341014, phi_yaw: -0.06737676262057231, phi_add: 0.1358997527806144, dphi_roll: 0.08552496240257319, dphi_yaw: 0.031975022125617585, dphi_add: -0.06754694749636395, bias: 0.1953612703759889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9576026989076185, inter_leg: 1.011420898355346, stance_knee: 0.9829743185625258, swing_knee: 0.9145683729921087, stance_ankle: 1.0347587194378813, swing_ankle: 1.0320378337684455, hip_adduction: 0.988918019619768}
    pd_gains:
      upper_body: {kp: 36.870934441979244, kd: 1.1102401711978689}
      inter_leg: {kp: 28.045071990817828, kd: 0.2096823389232509}
      stance_knee: {kp: 39.57273357763575, kd: 1.3303762583134866}
      swing_knee: {kp: 2.7384155035576914, kd: 0.14189867285899338}
      stance_ankle: {kp: 34.40922925950009, kd: 0.40182351707361313}
      swing_ankle: {kp: 6.768699047580027, kd: 0.4017666072146028}
      hip_adduction: {kp: 15.578012560091112, kd: 1.0493874800967502}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07559808914583614, phi_a_st: -0.17659120198528439, dphi_b: -0.04039089760820274, dphi_k_st: 0.07347936024962025, dphi_k_sw: -0.00909293648566976, dphi_a_st: 0.013631835947912537, bias: -0.4581383809024148}
      inter_leg: {phi_t_st: -0.0029674652179028827, phi_il: 0.02500996617071027, phi_k_st: 0.012372966412609356, phi_k_sw: -0.14876359353409216, phi_a_st: 0.019755927321905935, dphi_il: -0.11625751788059058, bias: 0.5232593825946897}
      stance_knee: {phi_k_st: -0.002444297744160012, dphi_k_st: 0.10507868278923678, bias: 0.08257306572015789}
      swing_knee: {phi_k_sw: 0.05882833159318522, dphi_k_sw: -0.010177224285015614, bias: -0.1501146452741109}
      stance_ankle: {phi_b: -0.05071524219820509, phi_k_st: 0.03257495487532284, phi_a_st: 0.046231122816119116, phi_a_sw: 0.0771389054189578, dphi_t_st: 0.011940634832753242, dphi_il: -0.01948141755031032, dphi_k_st: 0.02794579619446987, dphi_a_st: -0.0023927179082314422, dphi_a_sw: 0.004847682475056217, bias: -0.5443397688969924}
      swing_ankle: {phi_a_sw: -0.05976267413993774, dphi_a_sw: -0.004562667912244978, bias: 0.06551637562001518}
      hip_adduction: {phi_a_st: 0.11347078252704686, dphi_a_st: -0.10466727850056966, phi_roll: 0.021533141086326896, phi_yaw: -0.1034214519479012, phi_add: 0.1407851997702848, dphi_roll: 0.11350836438315257, dphi_yaw: 0.08479684197179121, dphi_add: -0.0684987999198381, bias: 0.20033585781996358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457025023212617, inter_leg: 0.9892188529077909, stance_knee: 0.9856407244666299, swing_knee: 0.9063528734727352, stance_ankle: 1.0601018520832677, swing_ankle: 1.0455058816799438, hip_adduction: 0.9875584691163549}
    pd_gains:
      upper_body: {kp: 36.88995255056424, kd: 1.1009874175796641}
      inter_leg: {kp: 28.035747765522228, kd: 0.2091533081676838}
      stance_knee: {kp: 39.57288089132517, kd: 1.2926224890269786}
      swing_knee: {kp: 2.7468963033671057, kd: 0.1433404511442989}
      stance_ankle: {kp: 34.41575689035076, kd: 0.3711487856753016}
      swing_ankle: {kp: 6.752134227315747, kd: 0.3890463107873664}
      hip_adduction: {kp: 15.546901716242457, kd: 1.0481345414753362}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06463981530328376, phi_a_st: -0.201332999044097, dphi_b: -0.03663908701767977, dphi_k_st: 0.04562658141358275, dphi_k_sw: -0.0042319756157731675, dphi_a_st: 0.016505145949331418, bias: -0.4653306472838696}
      inter_leg: {phi_t_st: -0.016656485221379896, phi_il: 0.0008935704951417087, phi_k_st: 0.01997713125191328, phi_k_sw: -0.12276184780418421, phi_a_st: 0.034905024419783874, dphi_il: -0.10837956126351783, bias: 0.5135927189966869}
      stance_knee: {phi_k_st: 0.010818418100475593, dphi_k_st: 0.11003986413536881, bias: 0.04832414051580154}
      swing_knee: {phi_k_sw: 0.07866187570543483, dphi_k_sw: -0.017813696559174443, bias: -0.12148779327630653}
      stance_ankle: {phi_b: -0.054953677578452445, phi_k_st: 0.031130662021146727, phi_a_st: 0.05394349614519766, phi_a_sw: 0.0938710355883523, dphi_t_st: 0.011770798986883779, dphi_il: -0.03251153120654729, dphi_k_st: 0.020649111402969454, dphi_a_st: -0.005176824240653454, dphi_a_sw: 0.0001240697440170386, bias: -0.5546365970782337}
      swing_ankle: {phi_a_sw: -0.0891304179052155, dphi_a_sw: -0.0487588983324091, bias: 0.053366575103866463}
      hip_adduction: {phi_a_st: 0.1168638862684864, dphi_a_st: -0.08444212015573754, phi_roll: 0.023917592613377354, phi_yaw: -0.07388674595695012, phi_add: 0.15060507461327777, dphi_roll: 0.11228017917130122, dphi_yaw: 0.048207085664254606, dphi_add: -0.06590055638565101, bias: 0.19979915349468497}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432682474987295, inter_leg: 0.9647181643004152, stance_knee: 0.9825535678161249, swing_knee: 0.8665245227612143, stance_ankle: 1.0217084536556669, swing_ankle: 1.0008260176760861, hip_adduction: 0.9907547109561915}
    pd_gains:
      upper_body: {kp: 36.88792028249431, kd: 1.112142919129522}
      inter_leg: {kp: 28.033299041053084, kd: 0.21017866103558894}
      stance_knee: {kp: 39.56310796253431, kd: 1.316559865518948}
      swing_knee: {kp: 2.755092753692644, kd: 0.13812090009603084}
      stance_ankle: {kp: 34.39806326209163, kd: 0.39475519069924914}
      swing_ankle: {kp: 6.7733976655984245, kd: 0.4005861174253378}
      hip_adduction: {kp: 15.562670566370231, kd: 1.0499974709237343}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08373032618053379, phi_a_st: -0.20659031454287083, dphi_b: -0.03466228019724479, dphi_k_st: 0.07443001705030082, dphi_k_sw: -0.00868129616735925, dphi_a_st: 0.009717731996661875, bias: -0.4526781999080091}
      inter_leg: {phi_t_st: -0.009778060046093905, phi_il: 0.015394166326829252, phi_k_st: 0.013794080213646922, phi_k_sw: -0.13478547230885896, phi_a_st: 0.036817341709953835, dphi_il: -0.1526214728225542, bias: 0.5308192469776576}
      stance_knee: {phi_k_st: 0.013287106507715394, dphi_k_st: 0.10065594927130117, bias: 0.06606650914676408}
      swing_knee: {phi_k_sw: 0.055061259126912364, dphi_k_sw: -0.021001068743499968, bias: -0.1285458647521684}
      stance_ankle: {phi_b: -0.04864017044083153, phi_k_st: 0.023599904707073963, phi_a_st: 0.05107346714250662, phi_a_sw: 0.07669706382582352, dphi_t_st: -0.0002321974232241239, dphi_il: -0.03816309701510673, dphi_k_st: 0.03908551405266608, dphi_a_st: -0.006563228928183235, dphi_a_sw: 0.0019524920782051898, bias: -0.5655803690321786}
      swing_ankle: {phi_a_sw: -0.05908167503987689, dphi_a_sw: -0.003400410296523624, bias: 0.059230584699511805}
      hip_adduction: {phi_a_st: 0.10228352871020698, dphi_a_st: -0.09839243666136921, phi_roll: 0.01644044856941532, phi_yaw: -0.10501684762468283, phi_add: 0.12032727387177033, dphi_roll: 0.10710906389313089, dphi_yaw: 0.08315270876665179, dphi_add: -0.07501581624405863, bias: 0.18893462518696713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9470941840826951, inter_leg: 1.0008373716548278, stance_knee: 1.0792208031342616, swing_knee: 0.8608429388788476, stance_ankle: 1.02479965856178, swing_ankle: 1.0095060853929918, hip_adduction: 0.985885260676181}
    pd_gains:
      upper_body: {kp: 36.888462545828006, kd: 1.1063875334852848}
      inter_leg: {kp: 28.05161152351381, kd: 0.2050327256143832}
      stance_knee: {kp: 39.565765031994886, kd: 1.2988870319612251}
      swing_knee: {kp: 2.7441376746009545, kd: 0.12977197108844402}
      stance_ankle: {kp: 34.405516630353894, kd: 0.4426422939214518}
      swing_ankle: {kp: 6.761372576196576, kd: 0.4102524500166483}
      hip_adduction: {kp: 15.539687841124465, kd: 1.0437692765787618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0836676545776777, phi_a_st: -0.2048554391459427, dphi_b: -0.03846354958635501, dphi_k_st: 0.058690359664226754, dphi_k_sw: -0.011826866965162813, dphi_a_st: 0.016991024647299968, bias: -0.4677390186498413}
      inter_leg: {phi_t_st: -0.015112610691428052, phi_il: 0.021292679031806337, phi_k_st: -0.003293471235436573, phi_k_sw: -0.12499016080859406, phi_a_st: 0.032658102443528306, dphi_il: -0.1551684967559016, bias: 0.5342760129943596}
      stance_knee: {phi_k_st: 0.0034642365164685423, dphi_k_st: 0.1056307262799208, bias: 0.09213538085171832}
      swing_knee: {phi_k_sw: 0.06025180167526032, dphi_k_sw: 0.00323746919360441, bias: -0.12539815927322284}
      stance_ankle: {phi_b: -0.04488907219941514, phi_k_st: 0.03701001529639669, phi_a_st: 0.036057846474188165, phi_a_sw: 0.07778447324873751, dphi_t_st: 0.002696997990613967, dphi_il: -0.03651418268746777, dphi_k_st: 0.030821709892744437, dphi_a_st: 0.015176872083975237, dphi_a_sw: 0.0009994690293334677, bias: -0.5623286590495624}
      swing_ankle: {phi_a_sw: -0.0670870799585646, dphi_a_sw: -0.04985437832261256, bias: 0.07386078621451293}
      hip_adduction: {phi_a_st: 0.16221225110782617, dphi_a_st: -0.10096588885445393, phi_roll: 0.025187837827408754, phi_yaw: -0.09242827428714734, phi_add: 0.12216940769398187, dphi_roll: 0.09329099190273327, dphi_yaw: 0.07227806464645839, dphi_add: -0.07112089329926362, bias: 0.18571138868396064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233498492977147, inter_leg: 0.9698992572275938, stance_knee: 0.9795559037290106, swing_knee: 0.9031406940283165, stance_ankle: 1.0484668435378481, swing_ankle: 1.0196032227611198, hip_adduction: 0.9958963836081126}
    pd_gains:
      upper_body: {kp: 36.89045082742754, kd: 1.0952161859789218}
      inter_leg: {kp: 28.060302332026783, kd: 0.22204265346491242}
      stance_knee: {kp: 39.57808577817732, kd: 1.2984000637526707}
      swing_knee: {kp: 2.737507075271018, kd: 0.13248771615272198}
      stance_ankle: {kp: 34.44538158020349, kd: 0.37787953351085857}
      swing_ankle: {kp: 6.738048938049067, kd: 0.3902679597396023}
      hip_adduction: {kp: 15.581381567336221, kd: 1.0498780772722638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05262156666420574, phi_a_st: -0.17851013370698715, dphi_b: -0.036626493219381134, dphi_k_st: 0.07078090013602197, dphi_k_sw: -0.017308415523057688, dphi_a_st: 0.007815311620034758, bias: -0.45625224814200216}
      inter_leg: {phi_t_st: -0.01254243146142743, phi_il: -0.007135810177472819, phi_k_st: 0.024125831904949907, phi_k_sw: -0.12370928038288176, phi_a_st: 0.04943262782491415, dphi_il: -0.08267072053981028, bias: 0.5094073608996872}
      stance_knee: {phi_k_st: 0.003816842552915433, dphi_k_st: 0.10657060146932043, bias: 0.06452433802873828}
      swing_knee: {phi_k_sw: 0.05513679992757363, dphi_k_sw: 0.008036789046152229, bias: -0.14355642503649113}
      stance_ankle: {phi_b: -0.0625957247078199, phi_k_st: 0.03329207315118963, phi_a_st: 0.060685264732421876, phi_a_sw: 0.08064310061802368, dphi_t_st: -0.011329337063393731, dphi_il: -0.03906550921420015, dphi_k_st: 0.04698639412813879, dphi_a_st: 0.0031605117595768432, dphi_a_sw: -0.0052723128268663405, bias: -0.555301703935677}
      swing_ankle: {phi_a_sw: -0.07652924373035146, dphi_a_sw: -0.024349202578029357, bias: 0.05867061589072914}
      hip_adduction: {phi_a_st: 0.12126765785831545, dphi_a_st: -0.10482258847070934, phi_roll: 0.01683219011287699, phi_yaw: -0.0963856954582676, phi_add: 0.13051245467528325, dphi_roll: 0.09786478529186547, dphi_yaw: 0.0837729123467747, dphi_add: -0.03154965434520562, bias: 0.18772179445562945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619560340704814, inter_leg: 1.003147731153751, stance_knee: 0.9826099131580068, swing_knee: 0.908461740598084, stance_ankle: 1.017460308492862, swing_ankle: 1.004117124895405, hip_adduction: 0.9931129082752843}
    pd_gains:
      upper_body: {kp: 36.877882906401624, kd: 1.1120007207892897}
      inter_leg: {kp: 28.05438121521883, kd: 0.1950822667926944}
      stance_knee: {kp: 39.576004643965675, kd: 1.312879426983635}
      swing_knee: {kp: 2.729762343000189, kd: 0.131377452710456}
      stance_ankle: {kp: 34.4006669307999, kd: 0.432307848527706}
      swing_ankle: {kp: 6.7302178558567505, kd: 0.4166773021130074}
      hip_adduction: {kp: 15.527991634046243, kd: 1.0557362095430967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04435217359059088, phi_a_st: -0.20799624109733791, dphi_b: -0.025631523063623537, dphi_k_st: 0.05827776078131953, dphi_k_sw: 0.0016354199182009232, dphi_a_st: 0.02382620736172507, bias: -0.4573541428638314}
      inter_leg: {phi_t_st: -0.0028334844311707036, phi_il: 0.013777069691053207, phi_k_st: 0.031709103374644325, phi_k_sw: -0.12810873325846356, phi_a_st: 0.055540973855083935, dphi_il: -0.09314162828403133, bias: 0.5122293555836271}
      stance_knee: {phi_k_st: 0.005232712165765542, dphi_k_st: 0.10854980082078473, bias: 0.06259857216276876}
      swing_knee: {phi_k_sw: 0.07585179685890633, dphi_k_sw: -0.002527346831165419, bias: -0.13169139084314752}
      stance_ankle: {phi_b: -0.043676467944653775, phi_k_st: 0.04562102008901196, phi_a_st: 0.05993928622543535, phi_a_sw: 0.08050613089472544, dphi_t_st: 0.001571900301693985, dphi_il: -0.035538356896294754, dphi_k_st: 0.05079096498885292, dphi_a_st: 0.011827297937197109, dphi_a_sw: 0.006314328872171593, bias: -0.5528266441657529}
      swing_ankle: {phi_a_sw: -0.06364890567302715, dphi_a_sw: -0.061651249922359284, bias: 0.04420168683728683}
      hip_adduction: {phi_a_st: 0.16198801962806136, dphi_a_st: -0.08111726480886457, phi_roll: 0.013999574807711333, phi_yaw: -0.08612527546458013, phi_add: 0.13354542869477581, dphi_roll: 0.105888952453651, dphi_yaw: 0.07230603973588687, dphi_add: -0.021878425419185516, bias: 0.18487936263402063}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612293744555729, inter_leg: 1.0017045975348169, stance_knee: 0.9841036685238883, swing_knee: 0.9141627487555506, stance_ankle: 1.0301500246433544, swing_ankle: 1.004611188949722, hip_adduction: 0.9984767548513707}
    pd_gains:
      upper_body: {kp: 36.87665689971481, kd: 1.1050594230853101}
      inter_leg: {kp: 28.059163863146658, kd: 0.20117774742445488}
      stance_knee: {kp: 39.58132290109742, kd: 1.3095490404535954}
      swing_knee: {kp: 2.7303057451846713, kd: 0.12662026247879074}
      stance_ankle: {kp: 34.44172591089231, kd: 0.42243297915424766}
      swing_ankle: {kp: 6.734097116078337, kd: 0.40101183578629523}
      hip_adduction: {kp: 15.523002857509283, kd: 1.0579568240793462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047394989977571064, phi_a_st: -0.20187493924582578, dphi_b: -0.02557618267184666, dphi_k_st: 0.08703425363530677, dphi_k_sw: -0.006599263613443057, dphi_a_st: 0.02961737934203074, bias: -0.46479449103806303}
      inter_leg: {phi_t_st: -0.011126223439507504, phi_il: 0.01644091057299727, phi_k_st: 0.024879014759305287, phi_k_sw: -0.12787063812224592, phi_a_st: 0.05921479727213895, dphi_il: -0.12273812845900577, bias: 0.5147989905256904}
      stance_knee: {phi_k_st: 0.004453264933781952, dphi_k_st: 0.10688647228672604, bias: 0.0707344855795988}
      swing_knee: {phi_k_sw: 0.058160454801183155, dphi_k_sw: -0.0005287449758543984, bias: -0.14010597855091617}
      stance_ankle: {phi_b: -0.0436584858822904, phi_k_st: 0.029167848029791752, phi_a_st: 0.05960337163734058, phi_a_sw: 0.1228297279876908, dphi_t_st: 0.024406488154763258, dphi_il: -0.03220090861608528, dphi_k_st: 0.05462052904947685, dphi_a_st: 0.009919421426460531, dphi_a_sw: -0.005564270839908944, bias: -0.5421862199429983}
      swing_ankle: {phi_a_sw: -0.07331370423744106, dphi_a_sw: -0.04356589386400786, bias: 0.07171432433404015}
      hip_adduction: {phi_a_st: 0.11045979703958611, dphi_a_st: -0.0762274090115178, phi_roll: 0.014841332855466247, phi_yaw: -0.1087466229618345, phi_add: 0.1337851615098528, dphi_roll: 0.10744752540278754, dphi_yaw: 0.07296351604850154, dphi_add: -0.027206786971644154, bias: 0.18851190458532271}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9734816785508572, inter_leg: 0.9953959498193602, stance_knee: 0.9685925770752589, swing_knee: 0.9075536781983111, stance_ankle: 1.0108535502661398, swing_ankle: 1.0288411599267646, hip_adduction: 0.9963104623286806}
    pd_gains:
      upper_body: {kp: 36.889690109503846, kd: 1.1066117000872369}
      inter_leg: {kp: 28.060886872157056, kd: 0.208952457720822}
      stance_knee: {kp: 39.57542004463273, kd: 1.3165271966800771}
      swing_knee: {kp: 2.7361013852662555, kd: 0.11902620870172208}
      stance_ankle: {kp: 34.415920116201654, kd: 0.3954258085441781}
      swing_ankle: {kp: 6.767459974331482, kd: 0.40849548992037504}
      hip_adduction: {kp: 15.579188788735069, kd: 1.0397458973326448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.028245703618411583, phi_a_st: -0.222850028220979, dphi_b: -0.02680358239928179, dphi_k_st: 0.04997993559746472, dphi_k_sw: -0.02281513441708424, dphi_a_st: 0.01930864120975176, bias: -0.4695627817596774}
      inter_leg: {phi_t_st: -0.016570185645313287, phi_il: -0.013370143138472904, phi_k_st: 0.024418663218524934, phi_k_sw: -0.13160541361764544, phi_a_st: 0.058392414840776743, dphi_il: -0.11848919137125412, bias: 0.5260925641120109}
      stance_knee: {phi_k_st: -0.007538876075601439, dphi_k_st: 0.08509751100003173, bias: 0.06762724162912072}
      swing_knee: {phi_k_sw: 0.08278641612176349, dphi_k_sw: -0.015301081698034232, bias: -0.14011075799040465}
      stance_ankle: {phi_b: -0.06179001873274126, phi_k_st: 0.02168990758750328, phi_a_st: 0.08252545552259932, phi_a_sw: 0.0816601134172725, dphi_t_st: -0.018364257398081715, dphi_il: -0.023488066605551253, dphi_k_st: -0.015478262435038859, dphi_a_st: 0.024356737368605774, dphi_a_sw: 0.0007038176303524142, bias: -0.5601327223202968}
      swing_ankle: {phi_a_sw: -0.0574052263860283, dphi_a_sw: -0.03701277405893512, bias: 0.04895021205063276}
      hip_adduction: {phi_a_st: 0.11394474251420271, dphi_a_st: -0.08959522741597453, phi_roll: 0.0027614192855250014, phi_yaw: -0.08460568364951968, phi_add: 0.12733637139619364, dphi_roll: 0.12363446205138615, dphi_yaw: 0.06831185733551447, dphi_add: -0.05454542213255465, bias: 0.1888209396885189}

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
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.0640333529968824, stance_knee: 0.9700909884667921, swing_knee: 0.9626056973574958, stance_ankle: 1.0206777347469584, swing_ankle: 1.032893213991799, hip_adduction: 1.0030224157834131}
    pd_gains:
      upper_body: {kp: 36.92119477271045, kd: 1.076022004910008}
      inter_leg: {kp: 28.075648351319785, kd: 0.18625340563246306}
      stance_knee: {kp: 39.602923143451534, kd: 1.3148524010502127}
      swing_knee: {kp: 2.7406593176656253, kd: 0.11330458601992027}
      stance_ankle: {kp: 34.416651250581666, kd: 0.352974458631634}
      swing_ankle: {kp: 6.795365592884244, kd: 0.412085236458544}
      hip_adduction: {kp: 15.582036158318608, kd: 1.0270722343060663}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03902293880666752, phi_a_st: -0.20311848133499538, dphi_b: -0.024576430815543587, dphi_k_st: 0.07547490826496697, dphi_k_sw: -0.011154786162924701, dphi_a_st: 0.018872824298271737, bias: -0.4443175454550788}
      inter_leg: {phi_t_st: -0.05822327321737084, phi_il: -0.028979165846025345, phi_k_st: 0.03845792583800576, phi_k_sw: -0.11202076453506711, phi_a_st: 0.01825270253138974, dphi_il: -0.15339787610856723, bias: 0.49252985805146127}
      stance_knee: {phi_k_st: 0.041726488288488614, dphi_k_st: 0.08331550088997297, bias: 0.04500473023883868}
      swing_knee: {phi_k_sw: 0.09240836425711049, dphi_k_sw: 0.005474476210413869, bias: -0.12709591196405529}
      stance_ankle: {phi_b: -0.054852730334097495, phi_k_st: 0.006316093300499636, phi_a_st: 0.05866149155891748, phi_a_sw: 0.11337934797631777, dphi_t_st: -0.018087964901617397, dphi_il: -0.006762227962429852, dphi_k_st: 0.028927935509205496, dphi_a_st: 0.012822443370345278, dphi_a_sw: -0.0028326709536539516, bias: -0.5693377863441729}
      swing_ankle: {phi_a_sw: -0.045431111203629526, dphi_a_sw: -0.056997333349751045, bias: 0.06290652764483486}
      hip_adduction: {phi_a_st: 0.10537453836897026, dphi_a_st: -0.054935533372675587, phi_roll: 0.03698677104653398, phi_yaw: -0.09601449964027135, phi_add: 0.1265102013630412, dphi_roll: 0.14596663566827944, dphi_yaw: 0.03590084292802028, dphi_add: -0.07376915532254422, bias: 0.20411178571206695}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130499236190744, inter_leg: 1.0157022665499016, stance_knee: 0.9801570077989883, swing_knee: 0.9454856128083041, stance_ankle: 1.0406085950320527, swing_ankle: 1.0202190195710557, hip_adduction: 1.0172441081942114}
    pd_gains:
      upper_body: {kp: 36.893055540124806, kd: 1.0916777269745748}
      inter_leg: {kp: 28.077277117993248, kd: 0.21930229174322555}
      stance_knee: {kp: 39.59576126231113, kd: 1.32184979949695}
      swing_knee: {kp: 2.7306514980953827, kd: 0.11176770856697897}
      stance_ankle: {kp: 34.44309829784939, kd: 0.3875754364680924}
      swing_ankle: {kp: 6.80361906992739, kd: 0.41457899706866724}
      hip_adduction: {kp: 15.555250298699915, kd: 1.0246891949387584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05367085410068217, phi_a_st: -0.19333010404398293, dphi_b: -0.03716500394413802, dphi_k_st: 0.060162412801612, dphi_k_sw: -0.020359777779069034, dphi_a_st: 0.0025041653508270176, bias: -0.45967688307891225}
      inter_leg: {phi_t_st: -0.030705212409366987, phi_il: -0.022291029861161764, phi_k_st: 0.07002872659626014, phi_k_sw: -0.13441030478655047, phi_a_st: 0.06322122627888416, dphi_il: -0.14840223134580138, bias: 0.47500829484973955}
      stance_knee: {phi_k_st: 0.021813138841403457, dphi_k_st: 0.08810282710049896, bias: 0.06653971016199256}
      swing_knee: {phi_k_sw: 0.11131254894202268, dphi_k_sw: -0.019568746969553127, bias: -0.12462139123487301}
      stance_ankle: {phi_b: -0.04734276385350742, phi_k_st: 0.023262800181232956, phi_a_st: 0.06489895799587271, phi_a_sw: 0.09497048982990434, dphi_t_st: -0.04076337379308529, dphi_il: -0.0337374446232909, dphi_k_st: 0.0008126003290027568, dphi_a_st: 0.01859662274621545, dphi_a_sw: -0.0009509690148258687, bias: -0.5562025603804537}
      swing_ankle: {phi_a_sw: -0.034952728389889415, dphi_a_sw: -0.06226363354456085, bias: 0.07792405361266092}
      hip_adduction: {phi_a_st: 0.10445750678447617, dphi_a_st: -0.07448930264081773, phi_roll: 0.038426824996457117, phi_yaw: -0.11034084692317048, phi_add: 0.14852722548820255, dphi_roll: 0.12489338829551873, dphi_yaw: 0.012382741111099013, dphi_add: -0.10811531142989841, bias: 0.19816656093855917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9091138390582135, inter_leg: 1.0281366070558136, stance_knee: 0.961702300484896, swing_knee: 0.8327659070204853, stance_ankle: 1.031627110650029, swing_ankle: 1.0215799920062891, hip_adduction: 1.0089909223134055}
    pd_gains:
      upper_body: {kp: 36.871957202996256, kd: 1.097820212145207}
      inter_leg: {kp: 28.065705119828355, kd: 0.21541064405357876}
      stance_knee: {kp: 39.62440280236491, kd: 1.3265671137464048}
      swing_knee: {kp: 2.76115558738364, kd: 0.12062927299444412}
      stance_ankle: {kp: 34.436025345020695, kd: 0.39252377535302013}
      swing_ankle: {kp: 6.787232561818185, kd: 0.4473908955527202}
      hip_adduction: {kp: 15.547198220809243, kd: 1.0417471786808825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057078417971825536, phi_a_st: -0.23023181699711753, dphi_b: -0.04279820235877992, dphi_k_st: 0.06900132603283113, dphi_k_sw: -0.03607366555577082, dphi_a_st: -0.0026091300134283716, bias: -0.45498240690724767}
      inter_leg: {phi_t_st: -0.05569481226432964, phi_il: -0.016359697796746828, phi_k_st: 0.04590088843509071, phi_k_sw: -0.15007742508578115, phi_a_st: 0.03529260498666341, dphi_il: -0.12271687181303283, bias: 0.47784702258261985}
      stance_knee: {phi_k_st: 0.019303896817064434, dphi_k_st: 0.08873577626441057, bias: 0.053662066802034614}
      swing_knee: {phi_k_sw: 0.062167087339865645, dphi_k_sw: -0.036856997554457885, bias: -0.1452919482212287}
      stance_ankle: {phi_b: -0.04548658188995041, phi_k_st: 0.018567043338027236, phi_a_st: 0.03585296349712163, phi_a_sw: 0.10416645625439548, dphi_t_st: -0.062044446725689345, dphi_il: -0.05039711624871398, dphi_k_st: 0.0035608461629740816, dphi_a_st: 0.017682318912275993, dphi_a_sw: -0.007661157049491177, bias: -0.540525409945374}
      swing_ankle: {phi_a_sw: -0.04050081746925129, dphi_a_sw: -0.07596554422960429, bias: 0.056094457281864296}
      hip_adduction: {phi_a_st: 0.10409511868052009, dphi_a_st: -0.03591491190684915, phi_roll: 0.012618063601024571, phi_yaw: -0.11046861558119872, phi_add: 0.14244719562584016, dphi_roll: 0.10880946808171553, dphi_yaw: 0.06804358000926593, dphi_add: -0.0899967098282412, bias: 0.19568875437060865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.07650723170942, stance_knee: 0.9700909884667921, swing_knee: 0.8228107439703115, stance_ankle: 1.0181580729670996, swing_ankle: 1.0446148416227539, hip_adduction: 1.0030224157834131}
    pd_gains:
      upper_body: {kp: 36.92119477271045, kd: 1.076022004910008}
      inter_leg: {kp: 28.054537871514043, kd: 0.18625340563246306}
      stance_knee: {kp: 39.6126374682199, kd: 1.3245867809791412}
      swing_knee: {kp: 2.7740846588821415, kd: 0.09487942057694403}
      stance_ankle: {kp: 34.418976247215596, kd: 0.4041603968815868}
      swing_ankle: {kp: 6.795365592884244, kd: 0.4212432687553042}
      hip_adduction: {kp: 15.56767977399683, kd: 1.0338671271408766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03902293880666752, phi_a_st: -0.1998011751999576, dphi_b: -0.035499413291442995, dphi_k_st: 0.07880926777341779, dphi_k_sw: -0.006736961921211756, dphi_a_st: 0.018872824298271737, bias: -0.4443175454550788}
      inter_leg: {phi_t_st: -0.03367666735169609, phi_il: -0.032946307413775494, phi_k_st: 0.05195576802258324, phi_k_sw: -0.11202076453506711, phi_a_st: 0.027411948087371588, dphi_il: -0.15339787610856723, bias: 0.49268391718331406}
      stance_knee: {phi_k_st: 0.023289468348945068, dphi_k_st: 0.10442681474401376, bias: 0.04500473023883868}
      swing_knee: {phi_k_sw: 0.08846269802256228, dphi_k_sw: -0.02607410023273512, bias: -0.14948466891122303}
      stance_ankle: {phi_b: -0.054852730334097495, phi_k_st: -0.001918697294248884, phi_a_st: 0.04857483115015691, phi_a_sw: 0.11337934797631777, dphi_t_st: -0.051645505956309685, dphi_il: -0.022729166741263736, dphi_k_st: 0.028927935509205496, dphi_a_st: 0.015375803235583442, dphi_a_sw: 0.0002809617814976324, bias: -0.5693377863441729}
      swing_ankle: {phi_a_sw: -0.052557590386638105, dphi_a_sw: -0.07688119575442728, bias: 0.08954739899026762}
      hip_adduction: {phi_a_st: 0.10537453836897026, dphi_a_st: -0.07076111033529635, phi_roll: 0.04367272350259493, phi_yaw: -0.08903837465927097, phi_add: 0.1265102013630412, dphi_roll: 0.14344029979305756, dphi_yaw: 0.0531207271906196, dphi_add: -0.0956420171019111, bias: 0.1641144665480642}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.07650723170942, stance_knee: 0.9688765016796681, swing_knee: 0.8228107439703115, stance_ankle: 1.018740151185148, swing_ankle: 1.0286048330990265, hip_adduction: 1.02459199461785}
    pd_gains:
      upper_body: {kp: 36.8934624336024, kd: 1.110876797316904}
      inter_leg: {kp: 28.054537871514043, kd: 0.19438575406468087}
      stance_knee: {kp: 39.6126374682199, kd: 1.2926282442183383}
      swing_knee: {kp: 2.7740846588821415, kd: 0.09487942057694403}
      stance_ankle: {kp: 34.41697923800685, kd: 0.42072771332390196}
      swing_ankle: {kp: 6.801831788543902, kd: 0.42791249479788773}
      hip_adduction: {kp: 15.56694493107082, kd: 1.0376804208915729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04807918499169154, phi_a_st: -0.20856529352129943, dphi_b: -0.022618500265880324, dphi_k_st: 0.07880926777341779, dphi_k_sw: -0.01582003250757634, dphi_a_st: 0.0021429647325562204, bias: -0.46460650795637487}
      inter_leg: {phi_t_st: -0.03562484630850776, phi_il: -0.01128709606480209, phi_k_st: 0.05195576802258324, phi_k_sw: -0.13761869283629516, phi_a_st: 0.02014519050697363, dphi_il: -0.14893640966131552, bias: 0.4724691741654627}
      stance_knee: {phi_k_st: 0.023289468348945068, dphi_k_st: 0.10095609449655414, bias: 0.07884728410277292}
      swing_knee: {phi_k_sw: 0.09847166328087031, dphi_k_sw: 0.0009542349512669045, bias: -0.14108355617677684}
      stance_ankle: {phi_b: -0.05063453506609292, phi_k_st: 0.025257795406049385, phi_a_st: 0.04335877315485875, phi_a_sw: 0.09662249756431149, dphi_t_st: -0.029516773187588198, dphi_il: -0.022729166741263736, dphi_k_st: 0.032086872384987766, dphi_a_st: 0.03322640243636482, dphi_a_sw: 0.0002809617814976324, bias: -0.5638582974811367}
      swing_ankle: {phi_a_sw: -0.06346089527530563, dphi_a_sw: -0.04603924428952403, bias: 0.0714424667300812}
      hip_adduction: {phi_a_st: 0.12480699436662424, dphi_a_st: -0.07076111033529635, phi_roll: 0.010643399680582564, phi_yaw: -0.0970934266716704, phi_add: 0.16416564581150758, dphi_roll: 0.14451562897796294, dphi_yaw: 0.0531207271906196, dphi_add: -0.0956420171019111, bias: 0.16526678576072726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9757726164100916, inter_leg: 1.0219783672782132, stance_knee: 0.9786172760588492, swing_knee: 0.8392454066616231, stance_ankle: 1.0203529905367195, swing_ankle: 1.0317834273982607, hip_adduction: 1.0148700130976716}
    pd_gains:
      upper_body: {kp: 36.91742166355232, kd: 1.0976185613766227}
      inter_leg: {kp: 28.057738071593977, kd: 0.20150186332961467}
      stance_knee: {kp: 39.634950657971736, kd: 1.2897596138480432}
      swing_knee: {kp: 2.749958514880185, kd: 0.1189663293321897}
      stance_ankle: {kp: 34.44192286709929, kd: 0.3920896128749973}
      swing_ankle: {kp: 6.799552464328933, kd: 0.43247136608502773}
      hip_adduction: {kp: 15.571334770643018, kd: 1.0198715482871177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06670961402429562, phi_a_st: -0.20262528721306247, dphi_b: -0.01874846989296895, dphi_k_st: 0.06253005987222396, dphi_k_sw: 0.010474358069561823, dphi_a_st: -0.015787318276855082, bias: -0.464794714192744}
      inter_leg: {phi_t_st: -0.05341962603125558, phi_il: -0.02554321174098578, phi_k_st: 0.03539539323460431, phi_k_sw: -0.14597080128641526, phi_a_st: 0.02893866535533289, dphi_il: -0.12764286914415798, bias: 0.5067930583446894}
      stance_knee: {phi_k_st: 0.01211966256869921, dphi_k_st: 0.08195213533627597, bias: 0.06638227034561794}
      swing_knee: {phi_k_sw: 0.06188614592586192, dphi_k_sw: -0.010203874068374072, bias: -0.13620524765403688}
      stance_ankle: {phi_b: -0.04145747120143855, phi_k_st: 0.022966548656066035, phi_a_st: 0.059168801925179225, phi_a_sw: 0.1297610596083387, dphi_t_st: -0.04881841357634229, dphi_il: -0.04334235789390088, dphi_k_st: -0.0011379933366644519, dphi_a_st: -0.006812030481927327, dphi_a_sw: 0.00827254104525479, bias: -0.5772228174522298}
      swing_ankle: {phi_a_sw: -0.0815503145548134, dphi_a_sw: -0.051034638698912296, bias: 0.050234162623146186}
      hip_adduction: {phi_a_st: 0.13130892442996944, dphi_a_st: -0.06157062889743858, phi_roll: 0.02334271210906966, phi_yaw: -0.11036508507094239, phi_add: 0.11672763269859783, dphi_roll: 0.15830920439509144, dphi_yaw: 0.04170112013665947, dphi_add: -0.07660802502600107, bias: 0.1751645217630864}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9922204658100711, inter_leg: 1.0092896109702691, stance_knee: 0.9667303226168856, swing_knee: 0.822851928906234, stance_ankle: 1.0307614795506927, swing_ankle: 1.0315575121974478, hip_adduction: 1.017272848870122}
    pd_gains:
      upper_body: {kp: 36.868863303493846, kd: 1.1121273875031028}
      inter_leg: {kp: 28.064476278368062, kd: 0.21611426714721377}
      stance_knee: {kp: 39.63911381907351, kd: 1.3045910559096463}
      swing_knee: {kp: 2.7214959894420154, kd: 0.12733298842055002}
      stance_ankle: {kp: 34.43210995720867, kd: 0.3921905639221845}
      swing_ankle: {kp: 6.7993265231648525, kd: 0.4341843144659422}
      hip_adduction: {kp: 15.548430356466788, kd: 1.0405370323161132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08005818187298117, phi_a_st: -0.1772714300296934, dphi_b: -0.04972158908930348, dphi_k_st: 0.08312741913728942, dphi_k_sw: -0.020579086912682287, dphi_a_st: -0.007229677127619875, bias: -0.46571948276182645}
      inter_leg: {phi_t_st: -0.04152852747431125, phi_il: -0.022829719574205307, phi_k_st: 0.057960695384547636, phi_k_sw: -0.1476105780209094, phi_a_st: 0.0608144662188297, dphi_il: -0.1347779714295147, bias: 0.48024662514309546}
      stance_knee: {phi_k_st: 0.010746815621634358, dphi_k_st: 0.08265101998354343, bias: 0.06526683989218482}
      swing_knee: {phi_k_sw: 0.06433757748653403, dphi_k_sw: -0.018364730017094127, bias: -0.14056558381486764}
      stance_ankle: {phi_b: -0.02938624952060429, phi_k_st: 0.011379841772886003, phi_a_st: 0.02715230287921553, phi_a_sw: 0.10849823694169125, dphi_t_st: -0.052992890097507774, dphi_il: -0.028588199954732413, dphi_k_st: -0.0002567731035909315, dphi_a_st: -0.0009287273027683632, dphi_a_sw: 0.002725888884447302, bias: -0.5491646639235918}
      swing_ankle: {phi_a_sw: -0.041071633418983414, dphi_a_sw: -0.04808150164837845, bias: 0.055882012492271774}
      hip_adduction: {phi_a_st: 0.1392939829999924, dphi_a_st: -0.05846696935803969, phi_roll: 0.018164061855368955, phi_yaw: -0.11166807895884241, phi_add: 0.12433630394486303, dphi_roll: 0.14003873816728282, dphi_yaw: 0.0689493907133881, dphi_add: -0.057398063208420766, bias: 0.16609636342309533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0056818605799476, inter_leg: 1.0037950365661163, stance_knee: 0.9664285684531211, swing_knee: 0.8359004545230985, stance_ankle: 1.0109676075588028, swing_ankle: 1.0301211292706225, hip_adduction: 1.012265012145851}
    pd_gains:
      upper_body: {kp: 36.87949473803493, kd: 1.1003584243369025}
      inter_leg: {kp: 28.075679771797386, kd: 0.22095492953263246}
      stance_knee: {kp: 39.61025653093571, kd: 1.3049535360879676}
      swing_knee: {kp: 2.760192522570973, kd: 0.14393534260260202}
      stance_ankle: {kp: 34.41616138980915, kd: 0.4156426657928983}
      swing_ankle: {kp: 6.7965705098876095, kd: 0.4285903490855719}
      hip_adduction: {kp: 15.523205278645662, kd: 0.9988861118242851}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062061924191519555, phi_a_st: -0.19438526212957627, dphi_b: -0.013187980347149799, dphi_k_st: 0.06758199738964489, dphi_k_sw: -0.02387016833987725, dphi_a_st: -0.007265633005146685, bias: -0.4477775449333622}
      inter_leg: {phi_t_st: -0.049610520773015254, phi_il: -0.027995230759254485, phi_k_st: 0.045172439669843634, phi_k_sw: -0.14474999617377074, phi_a_st: 0.05994349425327006, dphi_il: -0.13833732638372798, bias: 0.4918196750219116}
      stance_knee: {phi_k_st: 0.017449809326392778, dphi_k_st: 0.10149864152661166, bias: 0.041277311962745054}
      swing_knee: {phi_k_sw: 0.08863734873691233, dphi_k_sw: -0.011803814130821476, bias: -0.14293259891054963}
      stance_ankle: {phi_b: -0.044782749101710366, phi_k_st: 0.0005429401385541621, phi_a_st: 0.03159506588321265, phi_a_sw: 0.09980103616479143, dphi_t_st: -0.02412989848438982, dphi_il: -0.05194678596305649, dphi_k_st: 0.03533623808218486, dphi_a_st: 0.010545672816367702, dphi_a_sw: -0.0028272263505294644, bias: -0.5503865722625131}
      swing_ankle: {phi_a_sw: -0.08100096734927469, dphi_a_sw: -0.06617151129576292, bias: 0.06148640880616446}
      hip_adduction: {phi_a_st: 0.09193578921904336, dphi_a_st: -0.05417239823014572, phi_roll: 0.02637325196993779, phi_yaw: -0.09447770882036823, phi_add: 0.13661483704728183, dphi_roll: 0.12989084212018095, dphi_yaw: 0.061273446768725884, dphi_add: -0.08129969489318509, bias: 0.17702580999781942}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221973619317869, inter_leg: 1.0192651286406607, stance_knee: 0.9941588745142227, swing_knee: 0.8096762582725184, stance_ankle: 1.0425192407585997, swing_ankle: 1.011295174740836, hip_adduction: 1.003371725780447}
    pd_gains:
      upper_body: {kp: 36.86451819960257, kd: 1.103036340848816}
      inter_leg: {kp: 28.049050095412053, kd: 0.2183584434840562}
      stance_knee: {kp: 39.615958932939684, kd: 1.279496538018059}
      swing_knee: {kp: 2.7416820606621464, kd: 0.10371583373302608}
      stance_ankle: {kp: 34.40073838183737, kd: 0.3950960818901806}
      swing_ankle: {kp: 6.8006995783492865, kd: 0.4304956726314964}
      hip_adduction: {kp: 15.572066238103384, kd: 1.0316990356595472}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04844323040554126, phi_a_st: -0.16126646848740714, dphi_b: -0.03308259217191732, dphi_k_st: 0.05637371794898763, dphi_k_sw: -0.025577355315227424, dphi_a_st: -0.001244677046195054, bias: -0.45397821790622905}
      inter_leg: {phi_t_st: -0.044760701956363814, phi_il: 0.004006613327027146, phi_k_st: 0.07157287175864535, phi_k_sw: -0.13955096149772303, phi_a_st: 0.05229753587456729, dphi_il: -0.15147839454175746, bias: 0.48439351133728326}
      stance_knee: {phi_k_st: 0.022233367793794007, dphi_k_st: 0.10919129237738634, bias: 0.05824862935620484}
      swing_knee: {phi_k_sw: 0.09092250832122038, dphi_k_sw: -0.029015116189988276, bias: -0.12311224707867817}
      stance_ankle: {phi_b: -0.05570961754959744, phi_k_st: 0.008464893429064231, phi_a_st: 0.06253741361779279, phi_a_sw: 0.07597422341518392, dphi_t_st: -0.037195080660738206, dphi_il: -0.05017673469340588, dphi_k_st: 0.021496210933425824, dphi_a_st: 0.00903551374211196, dphi_a_sw: -0.007801751861449579, bias: -0.5606555022522792}
      swing_ankle: {phi_a_sw: -0.04749706155845801, dphi_a_sw: -0.04555998415501723, bias: 0.08212441592725823}
      hip_adduction: {phi_a_st: 0.09681600721225864, dphi_a_st: -0.04852520664154421, phi_roll: 0.02895255506874232, phi_yaw: -0.09125543565495553, phi_add: 0.15030792829626338, dphi_roll: 0.146327315370771, dphi_yaw: 0.01752361947816886, dphi_add: -0.05103198754626193, bias: 0.1623688562302531}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9918515766852538, inter_leg: 1.0617409526498975, stance_knee: 0.983307664110664, swing_knee: 0.8401482789966926, stance_ankle: 1.0250999566840846, swing_ankle: 1.0354333515192662, hip_adduction: 1.001549660515138}
    pd_gains:
      upper_body: {kp: 36.92482289050292, kd: 1.0798494941371326}
      inter_leg: {kp: 28.067763203352804, kd: 0.1858525315335363}
      stance_knee: {kp: 39.60039510211721, kd: 1.3038060156794749}
      swing_knee: {kp: 2.741808463249062, kd: 0.10627759077989916}
      stance_ankle: {kp: 34.4391098721204, kd: 0.3966495088866333}
      swing_ankle: {kp: 6.790544487185358, kd: 0.4216421249766644}
      hip_adduction: {kp: 15.559048863327167, kd: 1.0415769851470844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06130940018127169, phi_a_st: -0.20237219107325638, dphi_b: -0.03515604958478374, dphi_k_st: 0.0734634102754214, dphi_k_sw: -0.01853771888716644, dphi_a_st: -0.010251894382423446, bias: -0.4698437442385141}
      inter_leg: {phi_t_st: -0.026595060366543875, phi_il: -0.036839393483400346, phi_k_st: 0.048858791391999674, phi_k_sw: -0.15011063755163476, phi_a_st: 0.015173970562994668, dphi_il: -0.13801923776715128, bias: 0.49648633743794257}
      stance_knee: {phi_k_st: 0.0237679191294198, dphi_k_st: 0.08812321168620245, bias: 0.05400283309976842}
      swing_knee: {phi_k_sw: 0.08784667313964506, dphi_k_sw: 0.005323416456888415, bias: -0.14528714361286818}
      stance_ankle: {phi_b: -0.02870013827311238, phi_k_st: 0.023171573312876864, phi_a_st: 0.06593432705276682, phi_a_sw: 0.11797061220320572, dphi_t_st: -0.05625677393124755, dphi_il: -0.03147936801787445, dphi_k_st: 0.03800884299977688, dphi_a_st: -0.007328177657612713, dphi_a_sw: -0.006974844280508768, bias: -0.5318531777868901}
      swing_ankle: {phi_a_sw: -0.04596639008718385, dphi_a_sw: -0.06190750325139921, bias: 0.04779545037876716}
      hip_adduction: {phi_a_st: 0.1373679908152598, dphi_a_st: -0.05592386766691485, phi_roll: 0.04193493440920045, phi_yaw: -0.09883383953351786, phi_add: 0.1324390790213621, dphi_roll: 0.13914005705512802, dphi_yaw: 0.04461320315411746, dphi_add: -0.07569137565744237, bias: 0.17661262258132082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9075990347477888, inter_leg: 1.017812119630387, stance_knee: 0.9733378467501677, swing_knee: 0.9371544754069537, stance_ankle: 1.0448207504406792, swing_ankle: 1.012465612250189, hip_adduction: 1.0235181882728592}
    pd_gains:
      upper_body: {kp: 36.885332866991405, kd: 1.0950996528229737}
      inter_leg: {kp: 28.084490816549916, kd: 0.21769156803205222}
      stance_knee: {kp: 39.60088077401081, kd: 1.321557435615359}
      swing_knee: {kp: 2.7285368926535347, kd: 0.10731870201420808}
      stance_ankle: {kp: 34.4340195415276, kd: 0.3978905299421058}
      swing_ankle: {kp: 6.794393972365673, kd: 0.41316587781622244}
      hip_adduction: {kp: 15.55777516995903, kd: 1.0341818918611696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06161974119884039, phi_a_st: -0.197854484572889, dphi_b: -0.025446415558060948, dphi_k_st: 0.05253199903073553, dphi_k_sw: -0.020642481504684493, dphi_a_st: 0.0007031476988007411, bias: -0.45241928363431144}
      inter_leg: {phi_t_st: -0.04104926294734125, phi_il: -0.021801601718823352, phi_k_st: 0.06811020578095887, phi_k_sw: -0.13040568991661092, phi_a_st: 0.069783364242597, dphi_il: -0.15056198484623218, bias: 0.48074034279807315}
      stance_knee: {phi_k_st: 0.01743992461856642, dphi_k_st: 0.08934601164941523, bias: 0.06503480688176112}
      swing_knee: {phi_k_sw: 0.10428486752749869, dphi_k_sw: -0.022457485230917083, bias: -0.12848178831487705}
      stance_ankle: {phi_b: -0.03314812435838872, phi_k_st: 0.033182148289001186, phi_a_st: 0.06155751278999429, phi_a_sw: 0.10119825723283807, dphi_t_st: -0.04683376395675931, dphi_il: -0.044257381284708776, dphi_k_st: 0.006492228740024159, dphi_a_st: 0.019507589383191533, dphi_a_sw: 0.0023233278973046447, bias: -0.5536911762777491}
      swing_ankle: {phi_a_sw: -0.03275158121572559, dphi_a_sw: -0.0529759285027988, bias: 0.0716772965291554}
      hip_adduction: {phi_a_st: 0.10672453008697395, dphi_a_st: -0.08292457678679711, phi_roll: 0.02737155223301442, phi_yaw: -0.11509823745145455, phi_add: 0.1433105855453459, dphi_roll: 0.11947661341157423, dphi_yaw: 0.013274586840364996, dphi_add: -0.10346335073921119, bias: 0.2066267821604229}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9126460800172259, inter_leg: 1.0035122812293136, stance_knee: 0.963630696991565, swing_knee: 0.9192846366248304, stance_ankle: 1.037460712514078, swing_ankle: 1.0300534039739093, hip_adduction: 1.0050258545246225}
    pd_gains:
      upper_body: {kp: 36.86628362742765, kd: 1.0982195415652474}
      inter_leg: {kp: 28.041310230773266, kd: 0.20226515912818538}
      stance_knee: {kp: 39.61208986115586, kd: 1.283698820091435}
      swing_knee: {kp: 2.752217776451768, kd: 0.10035691929733699}
      stance_ankle: {kp: 34.410129369248885, kd: 0.38876377594472306}
      swing_ankle: {kp: 6.79624740047373, kd: 0.4298648355336303}
      hip_adduction: {kp: 15.56115983367894, kd: 1.0183003703182754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057024511865684205, phi_a_st: -0.19888129875472293, dphi_b: -0.03231336983416215, dphi_k_st: 0.07982049658126064, dphi_k_sw: 0.00682600183546521, dphi_a_st: -0.004098493463184649, bias: -0.44342100263108086}
      inter_leg: {phi_t_st: -0.05642417514285102, phi_il: -0.01504376882858029, phi_k_st: 0.0373477760355015, phi_k_sw: -0.14324341201259524, phi_a_st: 0.051738794543503275, dphi_il: -0.13039042576294116, bias: 0.4821976488243822}
      stance_knee: {phi_k_st: 0.011629034583359635, dphi_k_st: 0.10880131400480189, bias: 0.06901159247608084}
      swing_knee: {phi_k_sw: 0.08904555861065291, dphi_k_sw: -0.007767691955429847, bias: -0.12586312963633706}
      stance_ankle: {phi_b: -0.05174227887005582, phi_k_st: 0.005688601990945186, phi_a_st: 0.06407101198431273, phi_a_sw: 0.12552382237516727, dphi_t_st: -0.028802937024684103, dphi_il: -0.036875135297316904, dphi_k_st: 0.010791131352768542, dphi_a_st: 0.012571586849708891, dphi_a_sw: 0.001777637354320365, bias: -0.5755942113546061}
      swing_ankle: {phi_a_sw: -0.0792378902119555, dphi_a_sw: -0.043123760993991615, bias: 0.05633763294922145}
      hip_adduction: {phi_a_st: 0.1309900607040653, dphi_a_st: -0.0540375613167418, phi_roll: 0.031430240383290356, phi_yaw: -0.1124264041955465, phi_add: 0.13646155228017304, dphi_roll: 0.14720308860744105, dphi_yaw: 0.043662093358131086, dphi_add: -0.0666759074432305, bias: 0.16678890278222977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0057310941725164, inter_leg: 1.0665946065278467, stance_knee: 0.9666759119163623, swing_knee: 0.8343368840534867, stance_ankle: 1.0315129839234523, swing_ankle: 1.0080336941431982, hip_adduction: 0.9935036034878437}
    pd_gains:
      upper_body: {kp: 36.883045542096454, kd: 1.0988957390137222}
      inter_leg: {kp: 28.04822111530218, kd: 0.18607868679324815}
      stance_knee: {kp: 39.62177283850032, kd: 1.3099728304248353}
      swing_knee: {kp: 2.731242311250108, kd: 0.11720629391679853}
      stance_ankle: {kp: 34.439325918411846, kd: 0.39426669074476517}
      swing_ankle: {kp: 6.781449062217383, kd: 0.42930561144506685}
      hip_adduction: {kp: 15.558953381835952, kd: 1.0380620571072068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06408337954583791, phi_a_st: -0.16816712296386005, dphi_b: -0.030192048471741284, dphi_k_st: 0.07361396671576977, dphi_k_sw: -0.02922476562127009, dphi_a_st: -0.003126647479906569, bias: -0.460632666419051}
      inter_leg: {phi_t_st: -0.04851530986743585, phi_il: -0.013801378465732103, phi_k_st: 0.05653833817981914, phi_k_sw: -0.14100223195784573, phi_a_st: 0.05990764737361686, dphi_il: -0.135304615259196, bias: 0.47843817275766853}
      stance_knee: {phi_k_st: 0.02373067106895883, dphi_k_st: 0.08214365680935229, bias: 0.06310646028564257}
      swing_knee: {phi_k_sw: 0.06364579488198467, dphi_k_sw: -0.00965946139538153, bias: -0.14367349911308622}
      stance_ankle: {phi_b: -0.04564424344110889, phi_k_st: 0.011357687988401859, phi_a_st: 0.032226512120295, phi_a_sw: 0.1012400161695744, dphi_t_st: -0.055264976102143794, dphi_il: -0.03197378271881472, dphi_k_st: -0.004511203368118044, dphi_a_st: 0.0014531063687848117, dphi_a_sw: 0.0032384426213028592, bias: -0.5550757368106346}
      swing_ankle: {phi_a_sw: -0.05528628272592309, dphi_a_sw: -0.04760879357282387, bias: 0.0710847151363448}
      hip_adduction: {phi_a_st: 0.12263443377746253, dphi_a_st: -0.050316524216929295, phi_roll: 0.017579480076278978, phi_yaw: -0.10745118554966566, phi_add: 0.12472880082299366, dphi_roll: 0.13414460266149963, dphi_yaw: 0.018691385771168738, dphi_add: -0.09303692404045086, bias: 0.17557214964460036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224846624378586, inter_leg: 0.9972164428104091, stance_knee: 0.9561497525646345, swing_knee: 0.9401998609906463, stance_ankle: 1.0327488919655055, swing_ankle: 1.0314081616504558, hip_adduction: 1.0153293386303388}
    pd_gains:
      upper_body: {kp: 36.9247824503646, kd: 1.0990651049239262}
      inter_leg: {kp: 28.04390556093454, kd: 0.22080416411003947}
      stance_knee: {kp: 39.6200208925036, kd: 1.327460624538245}
      swing_knee: {kp: 2.759574985186872, kd: 0.11661792332037088}
      stance_ankle: {kp: 34.43906816308545, kd: 0.3958969344299475}
      swing_ankle: {kp: 6.789145882374895, kd: 0.40582091820335864}
      hip_adduction: {kp: 15.57469122351092, kd: 1.006859524451251}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0645730647407799, phi_a_st: -0.21282938211401067, dphi_b: -0.047595122282749217, dphi_k_st: 0.038748901953503924, dphi_k_sw: -0.024959497017074443, dphi_a_st: -0.0159354399148584, bias: -0.4673073097862738}
      inter_leg: {phi_t_st: -0.037425782614753836, phi_il: -0.023856630863980197, phi_k_st: 0.04637054325101358, phi_k_sw: -0.13876212624655526, phi_a_st: 0.0290137899626134, dphi_il: -0.14863553299553062, bias: 0.4664262162294816}
      stance_knee: {phi_k_st: 0.011319021371349654, dphi_k_st: 0.07560299538164499, bias: 0.046559117611065355}
      swing_knee: {phi_k_sw: 0.09332738144031054, dphi_k_sw: -0.02181279803835833, bias: -0.13787199490766672}
      stance_ankle: {phi_b: -0.01737948214191583, phi_k_st: 0.039488424671892744, phi_a_st: 0.03852977951832197, phi_a_sw: 0.10843644903771618, dphi_t_st: -0.048181534949306375, dphi_il: -0.049080246610069794, dphi_k_st: 0.008734539513637672, dphi_a_st: 0.004136513156125017, dphi_a_sw: -0.01795778292670962, bias: -0.5383342869769856}
      swing_ankle: {phi_a_sw: -0.025030482709014746, dphi_a_sw: -0.06570950645727693, bias: 0.049260644921215534}
      hip_adduction: {phi_a_st: 0.13083212983421352, dphi_a_st: -0.057862757082720775, phi_roll: 0.040404609392936566, phi_yaw: -0.10336427946737534, phi_add: 0.12841464714351072, dphi_roll: 0.09664614204968311, dphi_yaw: 0.03444050739602363, dphi_add: -0.08062883459321127, bias: 0.1846162977585332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9127674768057097, inter_leg: 1.0373515668622404, stance_knee: 0.9498200860105506, swing_knee: 0.8305166859967593, stance_ankle: 1.021692884402626, swing_ankle: 1.021583916889823, hip_adduction: 1.0155925119288811}
    pd_gains:
      upper_body: {kp: 36.87386660688541, kd: 1.106116213646172}
      inter_leg: {kp: 28.048389687483322, kd: 0.17886293701726136}
      stance_knee: {kp: 39.60485457744716, kd: 1.3226950698880453}
      swing_knee: {kp: 2.7339378638519065, kd: 0.1432022063074703}
      stance_ankle: {kp: 34.425349275982015, kd: 0.4018684770070431}
      swing_ankle: {kp: 6.783600510012905, kd: 0.4160629041034694}
      hip_adduction: {kp: 15.524768851531338, kd: 1.0426516526492193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07140388996076256, phi_a_st: -0.1907522156051303, dphi_b: -0.010960981800912196, dphi_k_st: 0.05453776761740381, dphi_k_sw: -0.009456111560259769, dphi_a_st: 0.008149838247474844, bias: -0.4658223836552495}
      inter_leg: {phi_t_st: -0.054181726669221185, phi_il: -0.016165720207919402, phi_k_st: 0.04711249292309115, phi_k_sw: -0.1438091613311614, phi_a_st: 0.0352014122479642, dphi_il: -0.1551115863865099, bias: 0.47013535257518757}
      stance_knee: {phi_k_st: 0.038181406887814476, dphi_k_st: 0.1077471768227492, bias: 0.051370732835622795}
      swing_knee: {phi_k_sw: 0.0855462359102348, dphi_k_sw: -0.023537205362261244, bias: -0.11867222778374664}
      stance_ankle: {phi_b: -0.04374592834840406, phi_k_st: 0.016556791995417028, phi_a_st: 0.0470561760247641, phi_a_sw: 0.09993137652216577, dphi_t_st: -0.05102785694085877, dphi_il: -0.049181597490983865, dphi_k_st: 0.035414091120709784, dphi_a_st: 0.0091666953364273, dphi_a_sw: -0.017357286784025094, bias: -0.5398251026702062}
      swing_ankle: {phi_a_sw: -0.05691195955491705, dphi_a_sw: -0.06904989980843922, bias: 0.06940765970883243}
      hip_adduction: {phi_a_st: 0.06991267906928017, dphi_a_st: -0.06903683195017561, phi_roll: 0.05391862237177248, phi_yaw: -0.0834661259002843, phi_add: 0.1492571503204446, dphi_roll: 0.1229616191895355, dphi_yaw: 0.05670243643366895, dphi_add: -0.1052994370795834, bias: 0.1709802881996735}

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
    learning_rates: {upper_body: 1.007210803536894, inter_leg: 1.011482474450218, stance_knee: 0.9704609787714651, swing_knee: 0.8231490574742828, stance_ankle: 1.0327117885117503, swing_ankle: 1.0295225080912305, hip_adduction: 1.0079344932517242}
    pd_gains:
      upper_body: {kp: 36.910166168975366, kd: 1.0998579592099071}
      inter_leg: {kp: 28.05200997968884, kd: 0.20822923038049015}
      stance_knee: {kp: 39.61689934762439, kd: 1.3250165468607857}
      swing_knee: {kp: 2.758891400329265, kd: 0.11875876782260732}
      stance_ankle: {kp: 34.4415421193619, kd: 0.3983074168132184}
      swing_ankle: {kp: 6.786906559503044, kd: 0.4491996244383812}
      hip_adduction: {kp: 15.53726239220082, kd: 1.0349976686542834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06609167051312145, phi_a_st: -0.17230090758881889, dphi_b: -0.021538642489559043, dphi_k_st: 0.04196313432607181, dphi_k_sw: -0.02797032466279435, dphi_a_st: 0.0001300484379048233, bias: -0.4571764792209234}
      inter_leg: {phi_t_st: -0.04381661451067431, phi_il: -0.03330375667579268, phi_k_st: 0.052333825422445995, phi_k_sw: -0.15202112339693866, phi_a_st: 0.058051959457946806, dphi_il: -0.14712944681044549, bias: 0.4813847944959145}
      stance_knee: {phi_k_st: 0.02937136109386561, dphi_k_st: 0.11780541800290029, bias: 0.06917881713951694}
      swing_knee: {phi_k_sw: 0.06521909316108761, dphi_k_sw: -0.01446455117191425, bias: -0.13602982426051818}
      stance_ankle: {phi_b: -0.020139128304062195, phi_k_st: 0.019024268759059562, phi_a_st: 0.039242304603327796, phi_a_sw: 0.10437289011241542, dphi_t_st: -0.04937813705624557, dphi_il: -0.04863170164758327, dphi_k_st: 0.0045642301396166055, dphi_a_st: 0.0014339720888422393, dphi_a_sw: -0.017923954659382305, bias: -0.535929783396017}
      swing_ankle: {phi_a_sw: -0.033808776401416184, dphi_a_sw: -0.06207361485828107, bias: 0.05633245568068591}
      hip_adduction: {phi_a_st: 0.11238163920921651, dphi_a_st: -0.05609609527334206, phi_roll: 0.019004545169311923, phi_yaw: -0.0866025132020478, phi_add: 0.12438118693589456, dphi_roll: 0.1414843029765613, dphi_yaw: 0.057310760582154015, dphi_add: -0.08277540918240817, bias: 0.17944368263689012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515874300612255, inter_leg: 1.0126774954935225, stance_knee: 0.9587725979068119, swing_knee: 0.9701079471451851, stance_ankle: 1.044570772696913, swing_ankle: 1.0358339231945488, hip_adduction: 1.0299041902457235}
    pd_gains:
      upper_body: {kp: 36.88113263081034, kd: 1.0913406679527735}
      inter_leg: {kp: 28.06929262433774, kd: 0.21730046868852285}
      stance_knee: {kp: 39.61993746247001, kd: 1.2867881014710372}
      swing_knee: {kp: 2.7548981444839713, kd: 0.10255364732676767}
      stance_ankle: {kp: 34.416771926391334, kd: 0.39556664310493994}
      swing_ankle: {kp: 6.783634220548381, kd: 0.43907908394742307}
      hip_adduction: {kp: 15.580139216833304, kd: 1.0431473888944225}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06167529962740659, phi_a_st: -0.1703458693601895, dphi_b: -0.03251148948023155, dphi_k_st: 0.05474585436946838, dphi_k_sw: -0.039950520305954584, dphi_a_st: 0.0032198862073171794, bias: -0.4336641469057855}
      inter_leg: {phi_t_st: -0.06670015176817803, phi_il: -0.0084893729375463, phi_k_st: 0.054974282259574965, phi_k_sw: -0.12731369636366377, phi_a_st: 0.029423575825716405, dphi_il: -0.12318420931872986, bias: 0.47963025903645506}
      stance_knee: {phi_k_st: 0.02150158047986931, dphi_k_st: 0.11427636979143503, bias: 0.04417251278633457}
      swing_knee: {phi_k_sw: 0.0975926293036318, dphi_k_sw: -0.0190575861013874, bias: -0.1194325672092543}
      stance_ankle: {phi_b: -0.0382540828009514, phi_k_st: 0.0059874828402908045, phi_a_st: 0.05889325519798178, phi_a_sw: 0.10502172812273727, dphi_t_st: -0.056506299741404774, dphi_il: -0.011839848107880704, dphi_k_st: -0.006395013636927816, dphi_a_st: 0.00420432069436137, dphi_a_sw: -0.0006238204269061213, bias: -0.5435990167240051}
      swing_ankle: {phi_a_sw: -0.034661703059861076, dphi_a_sw: -0.047184015014098205, bias: 0.03810055989055853}
      hip_adduction: {phi_a_st: 0.09285599842902184, dphi_a_st: -0.07512411742447901, phi_roll: 0.011663743842688305, phi_yaw: -0.10218710014522168, phi_add: 0.15449577551739638, dphi_roll: 0.14014968151407325, dphi_yaw: 0.021791910277822634, dphi_add: -0.09488465287959341, bias: 0.20187025209557696}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9069794354333237, inter_leg: 1.0234630177478874, stance_knee: 0.9775213454035866, swing_knee: 0.9435491999950859, stance_ankle: 1.0195873031963145, swing_ankle: 1.010805746767745, hip_adduction: 0.9916681463901339}
    pd_gains:
      upper_body: {kp: 36.8764599811837, kd: 1.1062153410844766}
      inter_leg: {kp: 28.074404123328755, kd: 0.22082251371267958}
      stance_knee: {kp: 39.60754340191016, kd: 1.3209150592855041}
      swing_knee: {kp: 2.728145785643173, kd: 0.11662134679341812}
      stance_ankle: {kp: 34.41581663524343, kd: 0.3818769847620005}
      swing_ankle: {kp: 6.708710361129638, kd: 0.4210740455510872}
      hip_adduction: {kp: 15.582855122135381, kd: 0.9984673941915069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055705479047499916, phi_a_st: -0.18965290449653033, dphi_b: -0.031827445615942834, dphi_k_st: 0.05275717659605481, dphi_k_sw: -0.00463766269500291, dphi_a_st: 0.03580309578149856, bias: -0.4378625391139011}
      inter_leg: {phi_t_st: -0.06830069746750671, phi_il: -0.03149401162562154, phi_k_st: 0.0416320603586682, phi_k_sw: -0.10419158006091836, phi_a_st: 0.07192544511312653, dphi_il: -0.1520912824930011, bias: 0.4934236523109414}
      stance_knee: {phi_k_st: 0.024259664149917304, dphi_k_st: 0.11416337208501279, bias: 0.05157910536492848}
      swing_knee: {phi_k_sw: 0.08794485435474937, dphi_k_sw: -0.020627039583357713, bias: -0.13977607708594447}
      stance_ankle: {phi_b: -0.08002944580645664, phi_k_st: 0.017483351914878004, phi_a_st: 0.08774842024993579, phi_a_sw: 0.07574759120230204, dphi_t_st: -0.02130485861904846, dphi_il: -0.03478062417175079, dphi_k_st: 0.011603282598263251, dphi_a_st: 0.016057843017378986, dphi_a_sw: -0.005179875649643764, bias: -0.5480137220703605}
      swing_ankle: {phi_a_sw: -0.051451497396677814, dphi_a_sw: -0.07696838447447642, bias: 0.052850183811534286}
      hip_adduction: {phi_a_st: 0.12036755085009078, dphi_a_st: -0.06681148247148054, phi_roll: 0.0351854739041983, phi_yaw: -0.12001229792607718, phi_add: 0.13322490042703677, dphi_roll: 0.13419529993470178, dphi_yaw: 0.022314487340380974, dphi_add: -0.1038541257373769, bias: 0.20442180138556196}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9183098535248251, inter_leg: 1.0308158310143836, stance_knee: 0.9735795635273324, swing_knee: 0.9484242967970927, stance_ankle: 1.0415019339642402, swing_ankle: 1.0306969366568794, hip_adduction: 1.0240294847887137}
    pd_gains:
      upper_body: {kp: 36.890767328066175, kd: 1.1086518130748058}
      inter_leg: {kp: 28.072984312997974, kd: 0.18374837094945135}
      stance_knee: {kp: 39.598563817962855, kd: 1.3154578336469431}
      swing_knee: {kp: 2.7285442036088745, kd: 0.10764080916384006}
      stance_ankle: {kp: 34.443819151972434, kd: 0.3914905182872283}
      swing_ankle: {kp: 6.782209021438004, kd: 0.4084887187217359}
      hip_adduction: {kp: 15.546029259998582, kd: 1.036994343264987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06819021920133535, phi_a_st: -0.1913826745053779, dphi_b: -0.022626261627662795, dphi_k_st: 0.05525210276755541, dphi_k_sw: -0.013654992268888276, dphi_a_st: -0.006268851484383048, bias: -0.4609087387570027}
      inter_leg: {phi_t_st: -0.043250662650711556, phi_il: -0.029715244580630438, phi_k_st: 0.07249135380228285, phi_k_sw: -0.11821795565653814, phi_a_st: 0.019157673526709735, dphi_il: -0.14979469037041543, bias: 0.47032981211124975}
      stance_knee: {phi_k_st: 0.03278961934034863, dphi_k_st: 0.09653522910118746, bias: 0.07545887075771679}
      swing_knee: {phi_k_sw: 0.09339054806978395, dphi_k_sw: -0.01528303286628113, bias: -0.1260503889127903}
      stance_ankle: {phi_b: -0.02946417659375102, phi_k_st: 0.020014963098018625, phi_a_st: 0.04060961355800233, phi_a_sw: 0.10846558959230634, dphi_t_st: -0.038971048752548275, dphi_il: -0.03184991085556909, dphi_k_st: 0.010284531218169964, dphi_a_st: 0.024163617166056715, dphi_a_sw: 5.368458233836679e-06, bias: -0.5361069723024265}
      swing_ankle: {phi_a_sw: -0.05880441308590269, dphi_a_sw: -0.062365141419165174, bias: 0.059655772542242316}
      hip_adduction: {phi_a_st: 0.09115382546144948, dphi_a_st: -0.07635927893892347, phi_roll: 0.03385502201963359, phi_yaw: -0.11575450111806826, phi_add: 0.14591762795845964, dphi_roll: 0.11529002423468722, dphi_yaw: 0.0009019594456118876, dphi_add: -0.10734186712209623, bias: 0.19797560761020724}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9930124481621464, inter_leg: 1.0327545973374637, stance_knee: 0.9724531328353103, swing_knee: 0.8325477410623142, stance_ankle: 1.0323899544791497, swing_ankle: 1.0228673534308788, hip_adduction: 1.0101191233017084}
    pd_gains:
      upper_body: {kp: 36.87825248918366, kd: 1.0955175959255075}
      inter_leg: {kp: 28.06772525046445, kd: 0.2139843570279272}
      stance_knee: {kp: 39.64113139381646, kd: 1.3234418884279835}
      swing_knee: {kp: 2.746547001040883, kd: 0.12017196353751575}
      stance_ankle: {kp: 34.437939446073294, kd: 0.39158614210561316}
      swing_ankle: {kp: 6.802100265676801, kd: 0.42906572947012117}
      hip_adduction: {kp: 15.55125165232026, kd: 1.048137916972626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07417937293568619, phi_a_st: -0.22299648780945575, dphi_b: -0.04434365200846737, dphi_k_st: 0.06920188727337392, dphi_k_sw: -0.0035464914010383632, dphi_a_st: 0.009094851138629421, bias: -0.4583812594236571}
      inter_leg: {phi_t_st: -0.04613448107751833, phi_il: -0.03215268206847467, phi_k_st: 0.04823053029373626, phi_k_sw: -0.14902421411910552, phi_a_st: 0.030060369080854715, dphi_il: -0.12830757493431008, bias: 0.4795887113693}
      stance_knee: {phi_k_st: 0.05002823623318449, dphi_k_st: 0.07521655338614687, bias: 0.0645461513201252}
      swing_knee: {phi_k_sw: 0.06612303465540824, dphi_k_sw: -0.01954657807585341, bias: -0.1414751324456048}
      stance_ankle: {phi_b: -0.05432424517411727, phi_k_st: 0.007916141840089175, phi_a_st: 0.037575476461177815, phi_a_sw: 0.10689445608019062, dphi_t_st: -0.06334301857268738, dphi_il: -0.03200326264907432, dphi_k_st: -0.007544278747343225, dphi_a_st: 0.002589429013881898, dphi_a_sw: 0.0021453491970378066, bias: -0.5357151291514841}
      swing_ankle: {phi_a_sw: -0.049551150388149154, dphi_a_sw: -0.05190111244625848, bias: 0.06711473630564653}
      hip_adduction: {phi_a_st: 0.13928055935532582, dphi_a_st: -0.052635362949455894, phi_roll: 0.025014486330498603, phi_yaw: -0.08657443211720384, phi_add: 0.12305408606866679, dphi_roll: 0.10793442145564772, dphi_yaw: 0.0676281673798407, dphi_add: -0.0893395061899323, bias: 0.190425287465561}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217936940937427, inter_leg: 1.0704451631617962, stance_knee: 0.9709859127182274, swing_knee: 0.8315466894003037, stance_ankle: 1.0182459137102737, swing_ankle: 1.0362496717836638, hip_adduction: 1.0246759869591908}
    pd_gains:
      upper_body: {kp: 36.88826821590974, kd: 1.1150241017573386}
      inter_leg: {kp: 28.051095091599468, kd: 0.1953515296423899}
      stance_knee: {kp: 39.61111420550128, kd: 1.3240042613683263}
      swing_knee: {kp: 2.779030942093699, kd: 0.09397025866467693}
      stance_ankle: {kp: 34.42143877419132, kd: 0.42140154782173644}
      swing_ankle: {kp: 6.775968221006289, kd: 0.42468012207403777}
      hip_adduction: {kp: 15.559029966319736, kd: 1.0311237739402033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05841942832420001, phi_a_st: -0.19724044794178233, dphi_b: -0.02747766111187403, dphi_k_st: 0.07916195168085578, dphi_k_sw: -0.012416539420301836, dphi_a_st: 0.0025747875735375337, bias: -0.442102807055496}
      inter_leg: {phi_t_st: -0.040931392175835475, phi_il: -0.023575326886341737, phi_k_st: 0.04473775249068039, phi_k_sw: -0.12484773956983469, phi_a_st: 0.03293534344459045, dphi_il: -0.1480302619399537, bias: 0.4738146823957984}
      stance_knee: {phi_k_st: 0.020302747543971496, dphi_k_st: 0.11134430144758561, bias: 0.04090646517946794}
      swing_knee: {phi_k_sw: 0.08482869717131657, dphi_k_sw: -0.019496711006265002, bias: -0.1510364130327502}
      stance_ankle: {phi_b: -0.04880800150590171, phi_k_st: 0.0030593789365687385, phi_a_st: 0.04076263096982265, phi_a_sw: 0.12190126036421557, dphi_t_st: -0.03138822999908901, dphi_il: -0.02471280533701367, dphi_k_st: 0.03162773890558473, dphi_a_st: 0.0003618545676937063, dphi_a_sw: -0.006293362769197, bias: -0.5181892926880233}
      swing_ankle: {phi_a_sw: -0.06285505075627486, dphi_a_sw: -0.06984689534311325, bias: 0.081277040229904}
      hip_adduction: {phi_a_st: 0.09515311727665607, dphi_a_st: -0.07982186610716054, phi_roll: 0.01006880775292146, phi_yaw: -0.08683517624161054, phi_add: 0.14508458525237805, dphi_roll: 0.1256751555694818, dphi_yaw: 0.05267225717710204, dphi_add: -0.10470866148854842, bias: 0.16578141772607558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192551539238429, inter_leg: 0.9861748230167572, stance_knee: 0.9645263056667264, swing_knee: 0.9382105252118002, stance_ankle: 1.0326637845127646, swing_ankle: 1.0223939911618187, hip_adduction: 0.9993189563297673}
    pd_gains:
      upper_body: {kp: 36.900960572632336, kd: 1.120124772201642}
      inter_leg: {kp: 28.066350864725216, kd: 0.193353841983681}
      stance_knee: {kp: 39.62478083231532, kd: 1.3286476610571156}
      swing_knee: {kp: 2.749264972222205, kd: 0.13465278946528447}
      stance_ankle: {kp: 34.44885694679686, kd: 0.3985179640310843}
      swing_ankle: {kp: 6.791461786009339, kd: 0.4192742545700565}
      hip_adduction: {kp: 15.557128812128713, kd: 1.0073924251656328}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06039388926837381, phi_a_st: -0.1919046879567141, dphi_b: -0.01921484797083048, dphi_k_st: 0.05819082768685232, dphi_k_sw: -0.03494860661950703, dphi_a_st: -0.007811404642632781, bias: -0.4721197366589201}
      inter_leg: {phi_t_st: -0.06799359571648982, phi_il: -0.02777330363364591, phi_k_st: 0.05125577471515931, phi_k_sw: -0.1408063655110704, phi_a_st: 0.04243239390595261, dphi_il: -0.13895618095417636, bias: 0.48693602344982745}
      stance_knee: {phi_k_st: 0.019804774974377257, dphi_k_st: 0.07539590700478946, bias: 0.046367195358570513}
      swing_knee: {phi_k_sw: 0.10907121192685974, dphi_k_sw: -0.012642856386812094, bias: -0.11572960968876021}
      stance_ankle: {phi_b: -0.029087375404509768, phi_k_st: 0.033823825553231254, phi_a_st: 0.05010356831856943, phi_a_sw: 0.11105039954692077, dphi_t_st: -0.052200709356367996, dphi_il: -0.03335373923508221, dphi_k_st: 0.014840251721240084, dphi_a_st: 0.019200734344744827, dphi_a_sw: -0.02072814718330205, bias: -0.5698335665247842}
      swing_ankle: {phi_a_sw: -0.024942667239539053, dphi_a_sw: -0.05850268002313239, bias: 0.05290795232355483}
      hip_adduction: {phi_a_st: 0.13828873842364175, dphi_a_st: -0.07160776463695784, phi_roll: 0.04070851767572166, phi_yaw: -0.101952731566844, phi_add: 0.1285612023441186, dphi_roll: 0.12422737459134629, dphi_yaw: 0.03186893272869611, dphi_add: -0.10090182382852887, bias: 0.19716657073750238}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9075698625691929, inter_leg: 1.0332896903634656, stance_knee: 0.9736897431214679, swing_knee: 0.8402509229848741, stance_ankle: 1.031522924573713, swing_ankle: 1.0222676811978368, hip_adduction: 1.0188624967774893}
    pd_gains:
      upper_body: {kp: 36.89159438018693, kd: 1.1068603853056564}
      inter_leg: {kp: 28.0633428737342, kd: 0.18601788548054984}
      stance_knee: {kp: 39.63020310470901, kd: 1.2964099636874784}
      swing_knee: {kp: 2.7288984838924333, kd: 0.11765521146154174}
      stance_ankle: {kp: 34.433979116285855, kd: 0.3926386375450168}
      swing_ankle: {kp: 6.780203473577645, kd: 0.4287646373758261}
      hip_adduction: {kp: 15.551483431671546, kd: 1.0412522839070069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06429445582643385, phi_a_st: -0.1940558327156998, dphi_b: -0.035981642871470654, dphi_k_st: 0.055259140707758406, dphi_k_sw: -0.010013088197690596, dphi_a_st: -0.0188274966360215, bias: -0.45936796991842116}
      inter_leg: {phi_t_st: -0.04814999879133876, phi_il: -0.009745420261170014, phi_k_st: 0.05577447690786746, phi_k_sw: -0.1121555216736921, phi_a_st: 0.022854098785269155, dphi_il: -0.15891067251070082, bias: 0.4727820807652767}
      stance_knee: {phi_k_st: 0.023732229871311062, dphi_k_st: 0.08815726669675684, bias: 0.06339143240936115}
      swing_knee: {phi_k_sw: 0.08834201385107264, dphi_k_sw: -0.02160151777924991, bias: -0.12268293879669101}
      stance_ankle: {phi_b: -0.026723734251016797, phi_k_st: 0.010433291863854789, phi_a_st: 0.036390622847432955, phi_a_sw: 0.11826986419076066, dphi_t_st: -0.05316824229882344, dphi_il: -0.03191618682905736, dphi_k_st: 0.0010976741855489944, dphi_a_st: 0.0036787805833541918, dphi_a_sw: -0.0030806662682492164, bias: -0.5356323860516312}
      swing_ankle: {phi_a_sw: -0.0457708708909515, dphi_a_sw: -0.05502637021350955, bias: 0.05002179701073704}
      hip_adduction: {phi_a_st: 0.14055780486712344, dphi_a_st: -0.06929780782816984, phi_roll: 0.04952312773547715, phi_yaw: -0.11041466526140703, phi_add: 0.14121959663677075, dphi_roll: 0.1458146312693037, dphi_yaw: 0.01475957231008, dphi_add: -0.10322985442042049, bias: 0.1755630056023119}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148577108160093, inter_leg: 1.0327545973374637, stance_knee: 0.9802234243326018, swing_knee: 0.9464948935337857, stance_ankle: 1.0323899544791497, swing_ankle: 1.017370836798524, hip_adduction: 0.9973105022849127}
    pd_gains:
      upper_body: {kp: 36.91027480681327, kd: 1.0955175959255075}
      inter_leg: {kp: 28.052287067843807, kd: 0.22302673502564957}
      stance_knee: {kp: 39.627164530038804, kd: 1.3234418884279835}
      swing_knee: {kp: 2.723473096110849, kd: 0.1175304334148264}
      stance_ankle: {kp: 34.41308373945092, kd: 0.3990709792277389}
      swing_ankle: {kp: 6.788882921848154, kd: 0.4140219432755485}
      hip_adduction: {kp: 15.564122338718265, kd: 1.048137916972626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07795645116213282, phi_a_st: -0.18984472064160565, dphi_b: -0.04347626132044543, dphi_k_st: 0.047237298910361346, dphi_k_sw: 0.0023701109084586394, dphi_a_st: 0.03218709095392175, bias: -0.4583812594236571}
      inter_leg: {phi_t_st: -0.029977170244897777, phi_il: -0.03237650624773727, phi_k_st: 0.04823053029373626, phi_k_sw: -0.12914572081653214, phi_a_st: 0.06486757829609278, dphi_il: -0.14440057842339507, bias: 0.49389086943310034}
      stance_knee: {phi_k_st: 0.05002823623318449, dphi_k_st: 0.11693617351163102, bias: 0.052415938039579626}
      swing_knee: {phi_k_sw: 0.09436578533416054, dphi_k_sw: -0.026920813510326876, bias: -0.13814691280079483}
      stance_ankle: {phi_b: -0.07452835485749426, phi_k_st: 0.020334238278214088, phi_a_st: 0.08233821873371756, phi_a_sw: 0.07648595987020089, dphi_t_st: -0.019695587658156436, dphi_il: -0.03517650031020737, dphi_k_st: -0.005781440428688389, dphi_a_st: 0.013507493089591545, dphi_a_sw: -0.0083276712662119, bias: -0.5357151291514841}
      swing_ankle: {phi_a_sw: -0.05448409537063836, dphi_a_sw: -0.06655226241389527, bias: 0.05781155246056531}
      hip_adduction: {phi_a_st: 0.11719802160849221, dphi_a_st: -0.05823012406004135, phi_roll: 0.025014486330498603, phi_yaw: -0.08657443211720384, phi_add: 0.13434693683009322, dphi_roll: 0.13042203679094866, dphi_yaw: 0.024631526008304365, dphi_add: -0.09886474482485232, bias: 0.19964100829137887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94964416770619, inter_leg: 1.0562097081582962, stance_knee: 0.9729278751533553, swing_knee: 0.9275653384201731, stance_ankle: 1.0401364740495844, swing_ankle: 1.035467748109165, hip_adduction: 1.0266347001645044}
    pd_gains:
      upper_body: {kp: 36.90892424110216, kd: 1.0929792776941913}
      inter_leg: {kp: 28.059872764943385, kd: 0.21134667667007145}
      stance_knee: {kp: 39.59357007120791, kd: 1.3162493023242605}
      swing_knee: {kp: 2.7584888848407556, kd: 0.1056727486875931}
      stance_ankle: {kp: 34.43074009455661, kd: 0.3773009281297351}
      swing_ankle: {kp: 6.79031707556801, kd: 0.4005739375482186}
      hip_adduction: {kp: 15.558207550607174, kd: 1.0443868584529556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06591244166804874, phi_a_st: -0.17766813327452322, dphi_b: -0.023568207930896794, dphi_k_st: 0.05593208650297409, dphi_k_sw: -0.012483549991440116, dphi_a_st: 0.003652088362163036, bias: -0.4394265799454086}
      inter_leg: {phi_t_st: -0.064104346913084, phi_il: -0.004164652228328258, phi_k_st: 0.06502510539710399, phi_k_sw: -0.12873678035916503, phi_a_st: 0.02551304595025742, dphi_il: -0.13520502932260722, bias: 0.467214563932086}
      stance_knee: {phi_k_st: 0.0353699877330819, dphi_k_st: 0.11280779745830552, bias: 0.06713478560544608}
      swing_knee: {phi_k_sw: 0.09554996783196176, dphi_k_sw: -0.019468875278437558, bias: -0.12061111791249735}
      stance_ankle: {phi_b: -0.037067327610556165, phi_k_st: 0.012993391411461875, phi_a_st: 0.04507678969768653, phi_a_sw: 0.09393790335570998, dphi_t_st: -0.04407938344199813, dphi_il: -0.0307637637503304, dphi_k_st: -0.009796012219875848, dphi_a_st: 0.009787189507256025, dphi_a_sw: -0.004946561758785149, bias: -0.5532975653421501}
      swing_ankle: {phi_a_sw: -0.062343262580248235, dphi_a_sw: -0.041006575359582645, bias: 0.051867321956558125}
      hip_adduction: {phi_a_st: 0.09201184863031472, dphi_a_st: -0.05790477949995002, phi_roll: 0.025065764800899944, phi_yaw: -0.11420079212868271, phi_add: 0.14534214575715304, dphi_roll: 0.13451367023933522, dphi_yaw: 0.023063684700861543, dphi_add: -0.09930514004715461, bias: 0.19933391334294476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130175096582388, inter_leg: 1.0204432330179962, stance_knee: 0.9579953940632017, swing_knee: 0.817085506145607, stance_ankle: 1.0144762360068715, swing_ankle: 1.0187549181021018, hip_adduction: 1.0006059812204315}
    pd_gains:
      upper_body: {kp: 36.90776925835259, kd: 1.0996862177089106}
      inter_leg: {kp: 28.04975918867651, kd: 0.21317548064350805}
      stance_knee: {kp: 39.63550327831138, kd: 1.319210489490016}
      swing_knee: {kp: 2.7548178542303545, kd: 0.11916438216599462}
      stance_ankle: {kp: 34.43791852710051, kd: 0.393647342344062}
      swing_ankle: {kp: 6.7917298799843335, kd: 0.45369536469158384}
      hip_adduction: {kp: 15.572203439500539, kd: 1.0050141405837527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060761461869619754, phi_a_st: -0.21013483746333617, dphi_b: -0.02120877449706079, dphi_k_st: 0.04828669719345193, dphi_k_sw: -0.006665118408825077, dphi_a_st: 0.0029382894933187033, bias: -0.46115168951175345}
      inter_leg: {phi_t_st: -0.05210781319931569, phi_il: -0.010229606541162183, phi_k_st: 0.04364919101482913, phi_k_sw: -0.13648273597190355, phi_a_st: 0.02895310375278359, dphi_il: -0.13609266865652153, bias: 0.48976275743828857}
      stance_knee: {phi_k_st: 0.052530276159679215, dphi_k_st: 0.11394591297061153, bias: 0.047648806252400915}
      swing_knee: {phi_k_sw: 0.09984659032099716, dphi_k_sw: -0.0272539220260368, bias: -0.13967895109151296}
      stance_ankle: {phi_b: -0.025442106026378506, phi_k_st: 0.026649455050880105, phi_a_st: 0.03587401884545014, phi_a_sw: 0.10340266679304459, dphi_t_st: -0.054075812623448474, dphi_il: -0.04230231547204307, dphi_k_st: 0.056493682535271, dphi_a_st: 0.0003890072352384071, dphi_a_sw: -0.011390003556157078, bias: -0.5310664068886489}
      swing_ankle: {phi_a_sw: -0.04999099406490155, dphi_a_sw: -0.0685365109211753, bias: 0.05531886897763582}
      hip_adduction: {phi_a_st: 0.1020226281667011, dphi_a_st: -0.05657924367710702, phi_roll: 0.019733579449116665, phi_yaw: -0.09318327010766475, phi_add: 0.1328158104387726, dphi_roll: 0.10324297170563676, dphi_yaw: 0.06643839660260782, dphi_add: -0.07847298063724546, bias: 0.18670540264822238}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9117076535915597, inter_leg: 1.0246947236537571, stance_knee: 0.9685203548108728, swing_knee: 0.942061900018588, stance_ankle: 1.0402011409980707, swing_ankle: 1.0239839018117105, hip_adduction: 1.0262679651813873}
    pd_gains:
      upper_body: {kp: 36.892117212791604, kd: 1.1106663147693785}
      inter_leg: {kp: 28.061400836050318, kd: 0.18880268025804786}
      stance_knee: {kp: 39.591916282481584, kd: 1.3239837051603245}
      swing_knee: {kp: 2.727147130714453, kd: 0.10093099456402273}
      stance_ankle: {kp: 34.433854905650136, kd: 0.3793245726306049}
      swing_ankle: {kp: 6.781856862185334, kd: 0.41416498578114574}
      hip_adduction: {kp: 15.54737926677046, kd: 1.0400727982994593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05371242122969471, phi_a_st: -0.20026591332688132, dphi_b: -0.026583508108579738, dphi_k_st: 0.056458832912953665, dphi_k_sw: -0.010868667547337547, dphi_a_st: -0.01085599031382883, bias: -0.45038243764212965}
      inter_leg: {phi_t_st: -0.05006551378854342, phi_il: -0.012251967049666405, phi_k_st: 0.0538111921881089, phi_k_sw: -0.1170407790014189, phi_a_st: 0.017029959245600402, dphi_il: -0.14983868419234753, bias: 0.47107110003000635}
      stance_knee: {phi_k_st: 0.033411080291620716, dphi_k_st: 0.09328917613854266, bias: 0.07538215842893607}
      swing_knee: {phi_k_sw: 0.09072446487672492, dphi_k_sw: -0.018823665333079144, bias: -0.133650881177958}
      stance_ankle: {phi_b: -0.027716851016102252, phi_k_st: 0.01694151943284479, phi_a_st: 0.047904183688491156, phi_a_sw: 0.10960879784468665, dphi_t_st: -0.03851936853011911, dphi_il: -0.020833608365686054, dphi_k_st: 0.005862331098489508, dphi_a_st: 0.024608350870097245, dphi_a_sw: 0.0007625232054801062, bias: -0.5239969108366506}
      swing_ankle: {phi_a_sw: -0.050772647560549604, dphi_a_sw: -0.06735535405172854, bias: 0.052717955255163415}
      hip_adduction: {phi_a_st: 0.0966888925161885, dphi_a_st: -0.06177224952528141, phi_roll: 0.03452130666045811, phi_yaw: -0.11423744495813347, phi_add: 0.14807641168649693, dphi_roll: 0.11558208133541531, dphi_yaw: 0.008424672743015242, dphi_add: -0.11392880931326134, bias: 0.20117488490507468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9131159572450288, inter_leg: 0.9936627102452933, stance_knee: 0.9627386613264705, swing_knee: 0.9387873306930412, stance_ankle: 1.029084220454052, swing_ankle: 1.0291190927054816, hip_adduction: 0.9941767663892171}
    pd_gains:
      upper_body: {kp: 36.899734312709164, kd: 1.115296640848235}
      inter_leg: {kp: 28.062888212995208, kd: 0.20673550575671387}
      stance_knee: {kp: 39.62268036383014, kd: 1.3317877459290621}
      swing_knee: {kp: 2.7522196968023684, kd: 0.14703809051190092}
      stance_ankle: {kp: 34.41592459937032, kd: 0.40917043282721927}
      swing_ankle: {kp: 6.788963158596766, kd: 0.4166792442060753}
      hip_adduction: {kp: 15.555981305475022, kd: 1.0093849631734868}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07311418426265968, phi_a_st: -0.19216016098241573, dphi_b: -0.020152588903858376, dphi_k_st: 0.05066734058803704, dphi_k_sw: -0.02993552028182686, dphi_a_st: -0.014143680445437214, bias: -0.4664238047584913}
      inter_leg: {phi_t_st: -0.05668082209046899, phi_il: -0.006246854650929425, phi_k_st: 0.05782633931308855, phi_k_sw: -0.13487609858937133, phi_a_st: 0.037470352553625644, dphi_il: -0.14622773682291726, bias: 0.48322510179994893}
      stance_knee: {phi_k_st: 0.01984642586098142, dphi_k_st: 0.12732382308349843, bias: 0.05659922764610665}
      swing_knee: {phi_k_sw: 0.10044443431292958, dphi_k_sw: -0.00501076961453736, bias: -0.129924681481341}
      stance_ankle: {phi_b: -0.03194824598625929, phi_k_st: 0.04448500759756872, phi_a_st: 0.060337228018427544, phi_a_sw: 0.10992156604711784, dphi_t_st: -0.04610781989893843, dphi_il: -0.04043584733978279, dphi_k_st: 0.0072556060958593035, dphi_a_st: 0.02688382685995499, dphi_a_sw: 0.005112059083928749, bias: -0.5616262258904731}
      swing_ankle: {phi_a_sw: -0.02867206449265595, dphi_a_sw: -0.06623299239337149, bias: 0.05368476670772761}
      hip_adduction: {phi_a_st: 0.0991338728665867, dphi_a_st: -0.04506911011770432, phi_roll: 0.014443953006868137, phi_yaw: -0.09516568317459735, phi_add: 0.13173560162950868, dphi_roll: 0.12808217089540036, dphi_yaw: 0.07120294046987069, dphi_add: -0.08626283674287227, bias: 0.16337291369002788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0060590716123547, inter_leg: 1.0099252992037322, stance_knee: 0.9591442320011353, swing_knee: 0.8349197316569626, stance_ankle: 1.03337541237047, swing_ankle: 1.0229045567648947, hip_adduction: 0.9908323458326515}
    pd_gains:
      upper_body: {kp: 36.8664710531602, kd: 1.0923549065998348}
      inter_leg: {kp: 28.068455134679457, kd: 0.2145569112305019}
      stance_knee: {kp: 39.62744313541733, kd: 1.3041329017734988}
      swing_knee: {kp: 2.7456844604799033, kd: 0.11591556016990258}
      stance_ankle: {kp: 34.431394564905936, kd: 0.395908588439894}
      swing_ankle: {kp: 6.791273016157286, kd: 0.4289935421890844}
      hip_adduction: {kp: 15.551744231601534, kd: 1.0308433095639746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.066649550604791, phi_a_st: -0.16543910248381735, dphi_b: -0.0387519963463612, dphi_k_st: 0.07185440246982353, dphi_k_sw: -0.018374777373471596, dphi_a_st: -0.006557282826052272, bias: -0.46551462851291964}
      inter_leg: {phi_t_st: -0.05481888029548042, phi_il: -0.010211045150848768, phi_k_st: 0.062450005638808204, phi_k_sw: -0.15125721071039241, phi_a_st: 0.0604496641056967, dphi_il: -0.1518169515325957, bias: 0.47856281057274136}
      stance_knee: {phi_k_st: 0.024771467720956227, dphi_k_st: 0.08286819173097279, bias: 0.059963895102917254}
      swing_knee: {phi_k_sw: 0.06502689913428046, dphi_k_sw: -0.017220976274589125, bias: -0.13369967324729823}
      stance_ankle: {phi_b: -0.031775679019384453, phi_k_st: 0.02530677257641443, phi_a_st: 0.033606684255505434, phi_a_sw: 0.10721699588601728, dphi_t_st: -0.04542563299963144, dphi_il: -0.030809692322349484, dphi_k_st: 0.0028485371521378994, dphi_a_st: -0.0011710757215150857, dphi_a_sw: -0.00629992518140375, bias: -0.5313482543928572}
      swing_ankle: {phi_a_sw: -0.031755809183739506, dphi_a_sw: -0.05348584995712777, bias: 0.05445387067206007}
      hip_adduction: {phi_a_st: 0.11355736196302799, dphi_a_st: -0.053541400278224176, phi_roll: 0.009045084784104289, phi_yaw: -0.11630625856505183, phi_add: 0.1244320378783708, dphi_roll: 0.1306589265754797, dphi_yaw: 0.060308291103470614, dphi_add: -0.05991370629118108, bias: 0.18249241116029508}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9585658627102328, inter_leg: 1.0041306581593086, stance_knee: 0.9602452202925578, swing_knee: 0.9339289338278248, stance_ankle: 1.007604299275516, swing_ankle: 1.0329793260997389, hip_adduction: 1.0317517781365582}
    pd_gains:
      upper_body: {kp: 36.919028903953446, kd: 1.0910679028955799}
      inter_leg: {kp: 28.05396548286289, kd: 0.22101357000091332}
      stance_knee: {kp: 39.5764524915281, kd: 1.3206089786474786}
      swing_knee: {kp: 2.7617166415906613, kd: 0.14409341491612113}
      stance_ankle: {kp: 34.42591566436386, kd: 0.38432744334214747}
      swing_ankle: {kp: 6.795603872730049, kd: 0.4002927900413011}
      hip_adduction: {kp: 15.527603409052547, kd: 1.0081023883076972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0685465508204254, phi_a_st: -0.18223664439905474, dphi_b: -0.0315513965427455, dphi_k_st: 0.055038153715157606, dphi_k_sw: -0.026257060937081116, dphi_a_st: 0.011563879304555585, bias: -0.44941082317500886}
      inter_leg: {phi_t_st: -0.06013322902716713, phi_il: -0.019170894127654086, phi_k_st: 0.03279830962405063, phi_k_sw: -0.12040226181649234, phi_a_st: 0.021614470470580627, dphi_il: -0.12224605988166169, bias: 0.4867335453683232}
      stance_knee: {phi_k_st: 0.020295471418610146, dphi_k_st: 0.11433591666851693, bias: 0.04997143641872544}
      swing_knee: {phi_k_sw: 0.09958873605793848, dphi_k_sw: 0.0004837544136304067, bias: -0.1307018553101029}
      stance_ankle: {phi_b: -0.044863613145828304, phi_k_st: -0.008315947650537066, phi_a_st: 0.06417702467794739, phi_a_sw: 0.10286017800596269, dphi_t_st: -0.0472177794853214, dphi_il: -0.041448937332770344, dphi_k_st: -0.007664940651206845, dphi_a_st: 0.010353524458568013, dphi_a_sw: -0.005060223926889891, bias: -0.5417148187045909}
      swing_ankle: {phi_a_sw: -0.07334932014468262, dphi_a_sw: -0.043798737596780754, bias: 0.055884654820960944}
      hip_adduction: {phi_a_st: 0.10800783097212382, dphi_a_st: -0.06618443092516942, phi_roll: 0.013555450340637057, phi_yaw: -0.09231495692014721, phi_add: 0.1503422032069564, dphi_roll: 0.14262636722700384, dphi_yaw: 0.021688864692600583, dphi_add: -0.09139917698064082, bias: 0.18232851174552495}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270518454446486, inter_leg: 1.0279892689180998, stance_knee: 0.9644342052718109, swing_knee: 0.9394293430418942, stance_ankle: 1.0340923643335613, swing_ankle: 1.0349163762387295, hip_adduction: 0.9970999461303443}
    pd_gains:
      upper_body: {kp: 36.8786633130925, kd: 1.1134734849765344}
      inter_leg: {kp: 28.06430902140454, kd: 0.21136874848950718}
      stance_knee: {kp: 39.62507512656151, kd: 1.3196518933600458}
      swing_knee: {kp: 2.746827034185139, kd: 0.1228740224297909}
      stance_ankle: {kp: 34.4471412632924, kd: 0.3929869780896697}
      swing_ankle: {kp: 6.807673885196622, kd: 0.40767613948402937}
      hip_adduction: {kp: 15.552266067120634, kd: 1.0403818594197847}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07408863036414895, phi_a_st: -0.17925098087385763, dphi_b: -0.0406622408856974, dphi_k_st: 0.05182980747515941, dphi_k_sw: -0.02440390162459019, dphi_a_st: -0.002704869482493608, bias: -0.4672295724058261}
      inter_leg: {phi_t_st: -0.04797271793884354, phi_il: -0.026529915436346842, phi_k_st: 0.053088889696113174, phi_k_sw: -0.13482709152447492, phi_a_st: 0.05623851064644095, dphi_il: -0.149583917271659, bias: 0.48447458186052583}
      stance_knee: {phi_k_st: 0.014039285528230536, dphi_k_st: 0.07105147465169433, bias: 0.060505493023627094}
      swing_knee: {phi_k_sw: 0.05862689544963442, dphi_k_sw: -0.028404670399346292, bias: -0.15242805461330108}
      stance_ankle: {phi_b: -0.05834444315549935, phi_k_st: 0.041304386445872476, phi_a_st: 0.05783748347632012, phi_a_sw: 0.10664084962761701, dphi_t_st: -0.0654856687009541, dphi_il: -0.03735411801279857, dphi_k_st: 0.006105382125867275, dphi_a_st: 0.02039483128489294, dphi_a_sw: -0.013712543895798108, bias: -0.5377086130321793}
      swing_ankle: {phi_a_sw: -0.024223501359745166, dphi_a_sw: -0.0626575477579052, bias: 0.06317105248170159}
      hip_adduction: {phi_a_st: 0.14088922936753068, dphi_a_st: -0.07405638897191598, phi_roll: 0.04442748944834456, phi_yaw: -0.104235968213352, phi_add: 0.1291965204954634, dphi_roll: 0.1348975634565748, dphi_yaw: 0.07384420853955107, dphi_add: -0.05719727194148134, bias: 0.19226777600209732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129451007509151, inter_leg: 1.023727188337509, stance_knee: 0.9715491330076216, swing_knee: 0.8330348093836604, stance_ankle: 1.0194991820041106, swing_ankle: 1.0391464473181933, hip_adduction: 1.0168312652629596}
    pd_gains:
      upper_body: {kp: 36.875306099747824, kd: 1.093882488798123}
      inter_leg: {kp: 28.038680474021753, kd: 0.18696037903788848}
      stance_knee: {kp: 39.58509203308282, kd: 1.2912271409289167}
      swing_knee: {kp: 2.7676550133029814, kd: 0.10792974516838183}
      stance_ankle: {kp: 34.433518673373236, kd: 0.40280626904672207}
      swing_ankle: {kp: 6.7908490837209765, kd: 0.4541236552250391}
      hip_adduction: {kp: 15.562275140054165, kd: 1.0407506497564583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05772472984011002, phi_a_st: -0.20024240951021424, dphi_b: -0.03263952750257439, dphi_k_st: 0.06772723305740552, dphi_k_sw: -0.02945698705747985, dphi_a_st: 0.007947316036347164, bias: -0.4470657078239482}
      inter_leg: {phi_t_st: -0.03315601692377464, phi_il: -0.042422024287432566, phi_k_st: 0.03262082107305832, phi_k_sw: -0.1533099673964711, phi_a_st: 0.032037083978308574, dphi_il: -0.1285914449813677, bias: 0.5058352601914277}
      stance_knee: {phi_k_st: 0.05136156705934957, dphi_k_st: 0.07808333990417284, bias: 0.045027142919827505}
      swing_knee: {phi_k_sw: 0.1240337684541287, dphi_k_sw: -0.009129289365138054, bias: -0.1474124611980226}
      stance_ankle: {phi_b: -0.03646223827207171, phi_k_st: 0.008778761963744977, phi_a_st: 0.03757402543391113, phi_a_sw: 0.10754862378147756, dphi_t_st: -0.05267251206608326, dphi_il: -0.03784958737005932, dphi_k_st: -0.015932535440128664, dphi_a_st: 0.01367157657353896, dphi_a_sw: -0.012169631360465494, bias: -0.5417686259874939}
      swing_ankle: {phi_a_sw: -0.07107633600678998, dphi_a_sw: -0.057845484879523866, bias: 0.060157081505088}
      hip_adduction: {phi_a_st: 0.1402825096260601, dphi_a_st: -0.05581726806139794, phi_roll: 0.02863191300448434, phi_yaw: -0.12581392831875565, phi_add: 0.15019547839884068, dphi_roll: 0.1397230600447584, dphi_yaw: 0.06022874083450899, dphi_add: -0.07829455483411554, bias: 0.18653418298600685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.905023859329377, inter_leg: 1.0140228688536819, stance_knee: 0.9607029223667667, swing_knee: 0.8346583951891641, stance_ankle: 1.0255130014442368, swing_ankle: 1.0361079311594494, hip_adduction: 0.9966733501480755}
    pd_gains:
      upper_body: {kp: 36.88497154539663, kd: 1.0996167197542337}
      inter_leg: {kp: 28.063120107053905, kd: 0.22019638464671937}
      stance_knee: {kp: 39.618403012676175, kd: 1.309565394294117}
      swing_knee: {kp: 2.738102766603122, kd: 0.10834254464136192}
      stance_ankle: {kp: 34.41199667865249, kd: 0.3586955488635241}
      swing_ankle: {kp: 6.733021482285993, kd: 0.4186877817552077}
      hip_adduction: {kp: 15.585703241509716, kd: 1.0344951403254723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06146283994038335, phi_a_st: -0.19944623223539218, dphi_b: -0.022148662888612412, dphi_k_st: 0.08360380345680433, dphi_k_sw: -0.01901297386842185, dphi_a_st: 0.019675739767213186, bias: -0.44192054602430597}
      inter_leg: {phi_t_st: -0.05953033521009651, phi_il: -0.027610711724843952, phi_k_st: 0.0535137087118494, phi_k_sw: -0.11035194717502854, phi_a_st: 0.04776934428149955, dphi_il: -0.1528313016101934, bias: 0.48852095845775506}
      stance_knee: {phi_k_st: 0.008376404276750257, dphi_k_st: 0.09369531094477455, bias: 0.058272301561238575}
      swing_knee: {phi_k_sw: 0.09753662042095315, dphi_k_sw: -0.025217576943038958, bias: -0.1319200573751693}
      stance_ankle: {phi_b: -0.06696467807515259, phi_k_st: 0.003454043011102825, phi_a_st: 0.08082375902199515, phi_a_sw: 0.07298754924754625, dphi_t_st: -0.008257348835535973, dphi_il: -0.02100843418559961, dphi_k_st: 0.0008265636600942009, dphi_a_st: 0.016002265013553625, dphi_a_sw: 0.0054686199737271415, bias: -0.5407398884166755}
      swing_ankle: {phi_a_sw: -0.04532168502083053, dphi_a_sw: -0.05754280331722023, bias: 0.0549171190635185}
      hip_adduction: {phi_a_st: 0.125111466982478, dphi_a_st: -0.05930572849480361, phi_roll: 0.03918458149542845, phi_yaw: -0.11133514728895567, phi_add: 0.1465596757390231, dphi_roll: 0.14536142916971495, dphi_yaw: 0.03766835388509247, dphi_add: -0.09537014189629323, bias: 0.20125695095075516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.910205614537996, inter_leg: 1.0712006998694081, stance_knee: 0.9716536612144718, swing_knee: 0.8336039636386541, stance_ankle: 1.0018148553183834, swing_ankle: 1.0260205715177624, hip_adduction: 1.017488801670427}
    pd_gains:
      upper_body: {kp: 36.91259756561442, kd: 1.1168659473137337}
      inter_leg: {kp: 28.045595231681528, kd: 0.17891910204031256}
      stance_knee: {kp: 39.57738380838728, kd: 1.2978418262808267}
      swing_knee: {kp: 2.7448484464575964, kd: 0.11186245558978371}
      stance_ankle: {kp: 34.41682565234269, kd: 0.3619400360023369}
      swing_ankle: {kp: 6.727997294929432, kd: 0.41810369590436414}
      hip_adduction: {kp: 15.570605904541981, kd: 1.0486293685133135}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054266161536378116, phi_a_st: -0.15622316416430426, dphi_b: -0.029194668937423864, dphi_k_st: 0.08357305048710237, dphi_k_sw: -0.017198084875421068, dphi_a_st: 0.020292314449561366, bias: -0.44687591867701637}
      inter_leg: {phi_t_st: -0.0483176650598518, phi_il: -0.0033761253953480254, phi_k_st: 0.037571483004210135, phi_k_sw: -0.1423446781242184, phi_a_st: 0.03631404122119612, dphi_il: -0.15654958550205592, bias: 0.49295079183056295}
      stance_knee: {phi_k_st: 0.015286818819356694, dphi_k_st: 0.10542568441093601, bias: 0.07029651602524302}
      swing_knee: {phi_k_sw: 0.09404394213230718, dphi_k_sw: -0.0199221503860728, bias: -0.12632154624643296}
      stance_ankle: {phi_b: -0.061936843564691736, phi_k_st: 0.02089454149680455, phi_a_st: 0.08415211834506978, phi_a_sw: 0.07510532059567407, dphi_t_st: -0.055581567514966124, dphi_il: -0.02882596813102088, dphi_k_st: 0.025445232343676308, dphi_a_st: 0.008760754641765508, dphi_a_sw: 0.01069704486996597, bias: -0.5389194625909053}
      swing_ankle: {phi_a_sw: -0.04568831049265016, dphi_a_sw: -0.06071217878791217, bias: 0.052693018607481865}
      hip_adduction: {phi_a_st: 0.13657935401468202, dphi_a_st: -0.054517217640321025, phi_roll: 0.034599101335694285, phi_yaw: -0.10299980056906524, phi_add: 0.16842206659107864, dphi_roll: 0.13548412775698984, dphi_yaw: 0.04122314373621358, dphi_add: -0.037108404306975463, bias: 0.17822706630381493}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9917350155461291, inter_leg: 1.0233198179484548, stance_knee: 0.9769737932702536, swing_knee: 0.9217582101205576, stance_ankle: 1.0302201864749623, swing_ankle: 1.0231961287684457, hip_adduction: 1.010561847880197}
    pd_gains:
      upper_body: {kp: 36.873953799149824, kd: 1.1062539365290884}
      inter_leg: {kp: 28.062604884327204, kd: 0.19861286633454586}
      stance_knee: {kp: 39.62652922015025, kd: 1.3127926297493178}
      swing_knee: {kp: 2.761289998683437, kd: 0.12122705586137496}
      stance_ankle: {kp: 34.43340271268246, kd: 0.4058794170127607}
      swing_ankle: {kp: 6.7979231916733465, kd: 0.41116270031078905}
      hip_adduction: {kp: 15.552831947324314, kd: 1.0366355711257247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05974365687089661, phi_a_st: -0.2088962434568506, dphi_b: -0.036321539262105185, dphi_k_st: 0.08623453855617197, dphi_k_sw: -0.03660173971105936, dphi_a_st: 0.021376059509054232, bias: -0.45934998613162437}
      inter_leg: {phi_t_st: -0.05625454129604722, phi_il: -0.023020333713854035, phi_k_st: 0.04743326828642029, phi_k_sw: -0.1416466402866727, phi_a_st: 0.04960607383716401, dphi_il: -0.1226251346359082, bias: 0.49515545375307257}
      stance_knee: {phi_k_st: 0.013211559073708115, dphi_k_st: 0.0885301348141981, bias: 0.05638326777323201}
      swing_knee: {phi_k_sw: 0.0530618049191815, dphi_k_sw: -0.0009230036771724782, bias: -0.1485649789149101}
      stance_ankle: {phi_b: -0.04188532885073725, phi_k_st: 0.003251242373342072, phi_a_st: 0.028366111402258254, phi_a_sw: 0.11052300324729593, dphi_t_st: -0.05514772487886243, dphi_il: -0.04078501094236603, dphi_k_st: -0.013513835603154457, dphi_a_st: 0.006321223272238829, dphi_a_sw: -0.0107948374388274, bias: -0.5310266871573789}
      swing_ankle: {phi_a_sw: -0.025402719446941457, dphi_a_sw: -0.051157366860844364, bias: 0.060872455457100995}
      hip_adduction: {phi_a_st: 0.1008520693234659, dphi_a_st: -0.034188004853068256, phi_roll: 0.03588477220852897, phi_yaw: -0.07469674718848854, phi_add: 0.14399295458219644, dphi_roll: 0.12654804879053003, dphi_yaw: 0.06351268331395693, dphi_add: -0.08735155907261512, bias: 0.15910214001655665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450397022406208, inter_leg: 1.0163694105680383, stance_knee: 0.9688376640559108, swing_knee: 0.832602207225024, stance_ankle: 1.019544059229829, swing_ankle: 1.0285641036431894, hip_adduction: 1.0133383880261004}
    pd_gains:
      upper_body: {kp: 36.8709584398518, kd: 1.1153102344951773}
      inter_leg: {kp: 28.060505357137263, kd: 0.19670948235965918}
      stance_knee: {kp: 39.622260832645175, kd: 1.3040973522131536}
      swing_knee: {kp: 2.7555668763991097, kd: 0.11844485577286955}
      stance_ankle: {kp: 34.45089175403548, kd: 0.402251046708567}
      swing_ankle: {kp: 6.790983120659485, kd: 0.44230818393518856}
      hip_adduction: {kp: 15.55909183168353, kd: 1.0474199300971856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07544763447947478, phi_a_st: -0.1737682064774046, dphi_b: -0.033333430110807014, dphi_k_st: 0.04640763351097198, dphi_k_sw: -0.01831684489213051, dphi_a_st: 0.029840720479477705, bias: -0.45636898471069015}
      inter_leg: {phi_t_st: -0.025991038236981092, phi_il: -0.024445676032504367, phi_k_st: 0.051275073162097985, phi_k_sw: -0.1441724170408998, phi_a_st: 0.019350312858166952, dphi_il: -0.11880921962007937, bias: 0.47927122958387675}
      stance_knee: {phi_k_st: 0.02815194511085547, dphi_k_st: 0.1074394194630848, bias: 0.07014880765845687}
      swing_knee: {phi_k_sw: 0.10161610723296499, dphi_k_sw: -0.008376031660872724, bias: -0.14811425507128323}
      stance_ankle: {phi_b: -0.025832433991467417, phi_k_st: 0.023562776262041705, phi_a_st: 0.023303099079223726, phi_a_sw: 0.11599844047543899, dphi_t_st: -0.06668396552562202, dphi_il: -0.023633483150338388, dphi_k_st: -0.007118219563148374, dphi_a_st: 0.02171430331366852, dphi_a_sw: -0.009055308497815273, bias: -0.5489479118645034}
      swing_ankle: {phi_a_sw: -0.06296845354891686, dphi_a_sw: -0.05047500326208872, bias: 0.05651115332152568}
      hip_adduction: {phi_a_st: 0.10315353809422194, dphi_a_st: -0.07139235717845592, phi_roll: 0.03300171034735964, phi_yaw: -0.11581910087810524, phi_add: 0.1533900996142719, dphi_roll: 0.13477284517150934, dphi_yaw: 0.06529224150514767, dphi_add: -0.09215228767951698, bias: 0.1962155868093362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232423214068025, inter_leg: 0.9923767690402582, stance_knee: 0.9549737589978, swing_knee: 0.9540865571187533, stance_ankle: 1.0400339736282171, swing_ankle: 1.0273141733519844, hip_adduction: 1.0038554009003415}
    pd_gains:
      upper_body: {kp: 36.90902405515155, kd: 1.1219792032705065}
      inter_leg: {kp: 28.060697734903407, kd: 0.18891483423269345}
      stance_knee: {kp: 39.624483545098556, kd: 1.3304232755182914}
      swing_knee: {kp: 2.745413010648577, kd: 0.1254153942190901}
      stance_ankle: {kp: 34.450490993151085, kd: 0.3924051688454882}
      swing_ankle: {kp: 6.790113677043987, kd: 0.4097083871223029}
      hip_adduction: {kp: 15.556084008896987, kd: 1.0186339135296623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06954493383078146, phi_a_st: -0.2068560841277095, dphi_b: -0.03408081949272515, dphi_k_st: 0.05769024012601633, dphi_k_sw: -0.02992636226617155, dphi_a_st: -0.011163827542797034, bias: -0.4717049127119819}
      inter_leg: {phi_t_st: -0.059377459992234954, phi_il: -0.03649567173530134, phi_k_st: 0.060836894933721776, phi_k_sw: -0.13911190048648234, phi_a_st: 0.030812261971265104, dphi_il: -0.1530110776180577, bias: 0.4791406032719974}
      stance_knee: {phi_k_st: 0.016104440629248002, dphi_k_st: 0.0764894537681022, bias: 0.05124443310980932}
      swing_knee: {phi_k_sw: 0.10526552661801984, dphi_k_sw: -0.012806443680821785, bias: -0.1267070003640028}
      stance_ankle: {phi_b: -0.03675894971515577, phi_k_st: 0.03466448634031325, phi_a_st: 0.04409878212000668, phi_a_sw: 0.10694558770477125, dphi_t_st: -0.04171744660748929, dphi_il: -0.041970071440294895, dphi_k_st: 0.01739568921778464, dphi_a_st: 0.035944822031638304, dphi_a_sw: -0.01014738587882669, bias: -0.5660897833726758}
      swing_ankle: {phi_a_sw: -0.03420915927728229, dphi_a_sw: -0.0611260224730264, bias: 0.05399071097483024}
      hip_adduction: {phi_a_st: 0.1400729623849333, dphi_a_st: -0.06728770927035709, phi_roll: 0.03643679665505892, phi_yaw: -0.10282525678453099, phi_add: 0.13439968371320843, dphi_roll: 0.12922840082025427, dphi_yaw: 0.03791991202535858, dphi_add: -0.09740367816475899, bias: 0.18577611168681316}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080175917071279, inter_leg: 1.0327545973374637, stance_knee: 0.9681383625394671, swing_knee: 0.817085506145607, stance_ankle: 1.0323899544791497, swing_ankle: 1.0187549181021018, hip_adduction: 1.0101191233017084}
    pd_gains:
      upper_body: {kp: 36.91027480681327, kd: 1.0996862177089106}
      inter_leg: {kp: 28.052287067843807, kd: 0.21317548064350805}
      stance_knee: {kp: 39.63550327831138, kd: 1.3136854362969186}
      swing_knee: {kp: 2.757647171791283, kd: 0.12017196353751575}
      stance_ankle: {kp: 34.43791852710051, kd: 0.39504893873827335}
      swing_ankle: {kp: 6.788882921848154, kd: 0.45369536469158384}
      hip_adduction: {kp: 15.564122338718265, kd: 1.042393856612314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06920589756405035, phi_a_st: -0.22299648780945575, dphi_b: -0.04347626132044543, dphi_k_st: 0.033996916943150136, dphi_k_sw: -0.006665118408825077, dphi_a_st: 0.007558763892026973, bias: -0.46115168951175345}
      inter_leg: {phi_t_st: -0.029977170244897777, phi_il: -0.03215268206847467, phi_k_st: 0.045155125643641415, phi_k_sw: -0.12914572081653214, phi_a_st: 0.02895310375278359, dphi_il: -0.13609266865652153, bias: 0.46983737313977075}
      stance_knee: {phi_k_st: 0.05002823623318449, dphi_k_st: 0.11693617351163102, bias: 0.0482823154252158}
      swing_knee: {phi_k_sw: 0.09179621438854367, dphi_k_sw: -0.026920813510326876, bias: -0.1414751324456048}
      stance_ankle: {phi_b: -0.02056241640403632, phi_k_st: 0.020334238278214088, phi_a_st: 0.037575476461177815, phi_a_sw: 0.1162460517376915, dphi_t_st: -0.046438911262384516, dphi_il: -0.04591412601390731, dphi_k_st: -0.004629390725327543, dphi_a_st: 0.0003890072352384071, dphi_a_sw: -0.0083276712662119, bias: -0.5357151291514841}
      swing_ankle: {phi_a_sw: -0.049551150388149154, dphi_a_sw: -0.05913660578542903, bias: 0.06711473630564653}
      hip_adduction: {phi_a_st: 0.1020226281667011, dphi_a_st: -0.05810157593159987, phi_roll: 0.025014486330498603, phi_yaw: -0.09318327010766475, phi_add: 0.1328158104387726, dphi_roll: 0.10793442145564772, dphi_yaw: 0.05720508742302702, dphi_add: -0.0893395061899323, bias: 0.190425287465561}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9514807305001259, inter_leg: 1.057376401795836, stance_knee: 0.9656342642207681, swing_knee: 0.9248558789451148, stance_ankle: 1.0324106694520976, swing_ankle: 1.0104740347073269, hip_adduction: 1.032980914047292}
    pd_gains:
      upper_body: {kp: 36.88107310210656, kd: 1.0809039749655498}
      inter_leg: {kp: 28.041548241963266, kd: 0.17513505969806029}
      stance_knee: {kp: 39.58603170587381, kd: 1.28708856314704}
      swing_knee: {kp: 2.7242939071688745, kd: 0.10514877088344092}
      stance_ankle: {kp: 34.44907589638499, kd: 0.38889505913240663}
      swing_ankle: {kp: 6.785979888967955, kd: 0.41983755061089656}
      hip_adduction: {kp: 15.561511340251684, kd: 1.0468139206475413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06551492445023276, phi_a_st: -0.1985613613992338, dphi_b: -0.02250131571270187, dphi_k_st: 0.0633277649310329, dphi_k_sw: -0.02297223298989207, dphi_a_st: -0.012836602543953001, bias: -0.4347680304455887}
      inter_leg: {phi_t_st: -0.04938446936678054, phi_il: -0.012417106229762326, phi_k_st: 0.06145290713278148, phi_k_sw: -0.13563605265890175, phi_a_st: 0.03303821813805694, dphi_il: -0.1296331188848891, bias: 0.4773614242305448}
      stance_knee: {phi_k_st: 0.034058484977569206, dphi_k_st: 0.09615549882788978, bias: 0.059654461124281584}
      swing_knee: {phi_k_sw: 0.09534907190677838, dphi_k_sw: -0.018888279217576933, bias: -0.1433419883412743}
      stance_ankle: {phi_b: -0.05150886962643244, phi_k_st: 0.01084208401698308, phi_a_st: 0.04290389560089433, phi_a_sw: 0.09740029154122246, dphi_t_st: -0.05579940766294925, dphi_il: -0.030424910162725746, dphi_k_st: -0.01718078900772949, dphi_a_st: 0.025719402106912415, dphi_a_sw: 0.000959539380418551, bias: -0.5560733618046388}
      swing_ankle: {phi_a_sw: -0.054272418389697735, dphi_a_sw: -0.04629513897072871, bias: 0.0653742677251724}
      hip_adduction: {phi_a_st: 0.10904790309921533, dphi_a_st: -0.059379611075089, phi_roll: 0.01968893224408035, phi_yaw: -0.11157915436396876, phi_add: 0.13669815299444155, dphi_roll: 0.13609327304292895, dphi_yaw: 0.02187271012486493, dphi_add: -0.09685154074420459, bias: 0.17478974815653603}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9079440010914126, inter_leg: 1.0301407926433568, stance_knee: 0.9810105832982039, swing_knee: 0.9545280949044052, stance_ankle: 1.0339674557376575, swing_ankle: 1.0117326914029006, hip_adduction: 1.0059668719543184}
    pd_gains:
      upper_body: {kp: 36.90698622181954, kd: 1.119997903084741}
      inter_leg: {kp: 28.073836362185776, kd: 0.22987029639283255}
      stance_knee: {kp: 39.61427983744767, kd: 1.3154561952139328}
      swing_knee: {kp: 2.727782199723833, kd: 0.12220390196019718}
      stance_ankle: {kp: 34.41590983621697, kd: 0.39000211956609315}
      swing_ankle: {kp: 6.790472346821552, kd: 0.42216292717140885}
      hip_adduction: {kp: 15.589074717375931, kd: 1.0079575342304736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06569463966373539, phi_a_st: -0.19335813232513194, dphi_b: -0.010562410248046323, dphi_k_st: 0.05204366255520953, dphi_k_sw: -0.02875703697916913, dphi_a_st: 0.038755659112035636, bias: -0.4648452006124064}
      inter_leg: {phi_t_st: -0.060406625905176634, phi_il: -0.028035637123858967, phi_k_st: 0.032216103075594665, phi_k_sw: -0.10015249366386157, phi_a_st: 0.06799105684275625, dphi_il: -0.13806639096138007, bias: 0.5001556325614431}
      stance_knee: {phi_k_st: 0.016144431861756348, dphi_k_st: 0.11172004248543398, bias: 0.058264492044596994}
      swing_knee: {phi_k_sw: 0.10650708291939133, dphi_k_sw: -0.003292198457763268, bias: -0.11477974045109678}
      stance_ankle: {phi_b: -0.07478013083875763, phi_k_st: 0.03754083937750784, phi_a_st: 0.08262472560639264, phi_a_sw: 0.11039148382043602, dphi_t_st: -0.016576815128665243, dphi_il: -0.04360512386175992, dphi_k_st: 0.05757784972349418, dphi_a_st: 0.010984975529692619, dphi_a_sw: 0.005112888308691749, bias: -0.5557097171424252}
      swing_ankle: {phi_a_sw: -0.09668165172909796, dphi_a_sw: -0.06353287843690825, bias: 0.057339572052289796}
      hip_adduction: {phi_a_st: 0.10904790853235945, dphi_a_st: -0.05927153767371588, phi_roll: 0.012889436511634681, phi_yaw: -0.08841509286892038, phi_add: 0.12600309735982979, dphi_roll: 0.12536847111271446, dphi_yaw: 0.07123851758952568, dphi_add: -0.08347479958443228, bias: 0.14639367732790684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9595688891969449, inter_leg: 1.0637769943189919, stance_knee: 0.976008507628869, swing_knee: 0.9656745146614739, stance_ankle: 1.0318646669036875, swing_ankle: 1.046023148066373, hip_adduction: 1.0214578646178645}
    pd_gains:
      upper_body: {kp: 36.87964653130731, kd: 1.090819301664898}
      inter_leg: {kp: 28.07634640130411, kd: 0.17877788952840398}
      stance_knee: {kp: 39.58577366798092, kd: 1.3033281736514697}
      swing_knee: {kp: 2.734857551858434, kd: 0.1035102161037001}
      stance_ankle: {kp: 34.43002295985745, kd: 0.39580068520854345}
      swing_ankle: {kp: 6.784525657135326, kd: 0.41873942764625977}
      hip_adduction: {kp: 15.564610816068267, kd: 1.0298012335211368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03758021794978622, phi_a_st: -0.20430132637780712, dphi_b: -0.027099827948274247, dphi_k_st: 0.060663708910169936, dphi_k_sw: -0.017036086667223085, dphi_a_st: 0.01622846716635977, bias: -0.44638650699641463}
      inter_leg: {phi_t_st: -0.05134353783137546, phi_il: -0.006395333930751911, phi_k_st: 0.05743067861614434, phi_k_sw: -0.12956692729489058, phi_a_st: 0.010911127870466986, dphi_il: -0.14008636195931018, bias: 0.5003744428150897}
      stance_knee: {phi_k_st: 0.03045420430812436, dphi_k_st: 0.08634017863711024, bias: 0.06574050336512162}
      swing_knee: {phi_k_sw: 0.09823391858817121, dphi_k_sw: -0.0192449052657239, bias: -0.14021227247232596}
      stance_ankle: {phi_b: -0.05741523118606433, phi_k_st: 0.025766109758973872, phi_a_st: 0.055931901238559685, phi_a_sw: 0.09666303089020885, dphi_t_st: -0.0461307761187041, dphi_il: -0.019677576834921533, dphi_k_st: 0.032692752637609686, dphi_a_st: 0.017051773648368032, dphi_a_sw: 0.0005213057222504084, bias: -0.5627480754295157}
      swing_ankle: {phi_a_sw: -0.05318212385840179, dphi_a_sw: -0.04995348556696003, bias: 0.07337710525791266}
      hip_adduction: {phi_a_st: 0.11353950119832193, dphi_a_st: -0.04537037948996154, phi_roll: 0.03190250254545622, phi_yaw: -0.10083830509065647, phi_add: 0.1385793487481261, dphi_roll: 0.1484728121343692, dphi_yaw: 0.013776597348346097, dphi_add: -0.06928217113190935, bias: 0.18097430766514191}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.961305628177431, inter_leg: 1.0762987384040517, stance_knee: 0.9760307054866904, swing_knee: 0.9425376636831739, stance_ankle: 1.0343463135726296, swing_ankle: 1.0288144285705503, hip_adduction: 1.0160046839488153}
    pd_gains:
      upper_body: {kp: 36.88332015191589, kd: 1.0856195955637964}
      inter_leg: {kp: 28.04907694514576, kd: 0.18792070734135075}
      stance_knee: {kp: 39.58279672895132, kd: 1.3357628741313032}
      swing_knee: {kp: 2.774290975283614, kd: 0.11188047209132121}
      stance_ankle: {kp: 34.418114127351274, kd: 0.4389137701645886}
      swing_ankle: {kp: 6.781509634705039, kd: 0.4194300868495384}
      hip_adduction: {kp: 15.559045796007865, kd: 1.0356409145208223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0603002650074959, phi_a_st: -0.20331344774059223, dphi_b: -0.028029521346907275, dphi_k_st: 0.07395025940463316, dphi_k_sw: -0.002030459128210445, dphi_a_st: 0.005463084115188909, bias: -0.43980365068263577}
      inter_leg: {phi_t_st: -0.036679837862978924, phi_il: -0.01299716577338568, phi_k_st: 0.060281854406615966, phi_k_sw: -0.1254308063627303, phi_a_st: 0.02882647318096587, dphi_il: -0.14393183810073454, bias: 0.47607972176210495}
      stance_knee: {phi_k_st: 0.031550585397266226, dphi_k_st: 0.09980110029699095, bias: 0.06835019110237184}
      swing_knee: {phi_k_sw: 0.08373925419551044, dphi_k_sw: -0.013569481917002224, bias: -0.14391825640380224}
      stance_ankle: {phi_b: -0.05358094005399454, phi_k_st: 0.017270071919456457, phi_a_st: 0.04532746921848163, phi_a_sw: 0.09177891936906463, dphi_t_st: -0.054772532763868106, dphi_il: -0.037707107227724954, dphi_k_st: -0.016831188269555982, dphi_a_st: 0.021153049325952945, dphi_a_sw: 0.002799223875456082, bias: -0.5558474231181452}
      swing_ankle: {phi_a_sw: -0.06488155040311158, dphi_a_sw: -0.044712611978748436, bias: 0.06957422361833626}
      hip_adduction: {phi_a_st: 0.10372883784052728, dphi_a_st: -0.049121609282719074, phi_roll: 0.01276674434589926, phi_yaw: -0.0888691094223437, phi_add: 0.13947072828956256, dphi_roll: 0.13566737683257282, dphi_yaw: 0.009498706402424556, dphi_add: -0.09459101345049105, bias: 0.16795585266189156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406148117984608, inter_leg: 1.0169452934653753, stance_knee: 0.9721894721543776, swing_knee: 0.8262671784151221, stance_ankle: 1.01176570704532, swing_ankle: 1.0321388777295801, hip_adduction: 1.0156990588072867}
    pd_gains:
      upper_body: {kp: 36.86089924254439, kd: 1.1096134342885384}
      inter_leg: {kp: 28.06670286276714, kd: 0.19044380783151169}
      stance_knee: {kp: 39.630502798935694, kd: 1.2991671672059744}
      swing_knee: {kp: 2.7530186165837143, kd: 0.12221821674518021}
      stance_ankle: {kp: 34.442829428399214, kd: 0.4106539237393059}
      swing_ankle: {kp: 6.798774586827951, kd: 0.4441440024446165}
      hip_adduction: {kp: 15.551894903931675, kd: 1.04811620766103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058508247472712986, phi_a_st: -0.16636499079619727, dphi_b: -0.031229710827552187, dphi_k_st: 0.05071235492257898, dphi_k_sw: -0.019309660859331244, dphi_a_st: -0.02264136678531875, bias: -0.45346550534229124}
      inter_leg: {phi_t_st: -0.05193598005351331, phi_il: -0.016479019162466663, phi_k_st: 0.05379166615648101, phi_k_sw: -0.1532800462116726, phi_a_st: 0.04737114029861233, dphi_il: -0.12699079801700505, bias: 0.47477951621677966}
      stance_knee: {phi_k_st: 0.016887894973893855, dphi_k_st: 0.1082957988217612, bias: 0.06390923464053037}
      swing_knee: {phi_k_sw: 0.05413488675591223, dphi_k_sw: -0.0032116061970233097, bias: -0.14256406757186835}
      stance_ankle: {phi_b: -0.03639123206382949, phi_k_st: 0.02014573188759387, phi_a_st: 0.02780153259220146, phi_a_sw: 0.1152373387450934, dphi_t_st: -0.06425452434297767, dphi_il: -0.02505389779376679, dphi_k_st: 0.0043268135849299, dphi_a_st: 0.018085664524256126, dphi_a_sw: -0.0013162654070979184, bias: -0.5317212414907674}
      swing_ankle: {phi_a_sw: -0.04275082163107282, dphi_a_sw: -0.06390495873659659, bias: 0.046856853998345015}
      hip_adduction: {phi_a_st: 0.08521126985489094, dphi_a_st: -0.0840535636564924, phi_roll: 0.03001924128306513, phi_yaw: -0.11018070100414243, phi_add: 0.1164442739691262, dphi_roll: 0.14467522221232892, dphi_yaw: 0.05867900647412103, dphi_add: -0.06007676379669412, bias: 0.19276003904295905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9022298877928946, inter_leg: 1.007848344303334, stance_knee: 0.9647403725687512, swing_knee: 0.831652532964025, stance_ankle: 1.026878940768693, swing_ankle: 1.0279074171531812, hip_adduction: 1.000283164592461}
    pd_gains:
      upper_body: {kp: 36.89240639128134, kd: 1.094645866741956}
      inter_leg: {kp: 28.06182798321089, kd: 0.21798526480741798}
      stance_knee: {kp: 39.62527793397992, kd: 1.3231084169662983}
      swing_knee: {kp: 2.769142566054882, kd: 0.09770411602724091}
      stance_ankle: {kp: 34.414300196158635, kd: 0.426247771433399}
      swing_ankle: {kp: 6.798406478289942, kd: 0.4213873898879526}
      hip_adduction: {kp: 15.548959302815248, kd: 1.0393300607716454}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058921157882885995, phi_a_st: -0.1642952912366777, dphi_b: -0.034546230278176535, dphi_k_st: 0.08323054272869339, dphi_k_sw: 0.005504923317965104, dphi_a_st: 0.0038187147803585546, bias: -0.44974814545738756}
      inter_leg: {phi_t_st: -0.050873267969653184, phi_il: -0.014650311045565993, phi_k_st: 0.06634774181979422, phi_k_sw: -0.15360806037657088, phi_a_st: 0.02814886008498649, dphi_il: -0.15561817314835125, bias: 0.4695603786510391}
      stance_knee: {phi_k_st: 0.025892953894305747, dphi_k_st: 0.08337959349176267, bias: 0.04646614246033985}
      swing_knee: {phi_k_sw: 0.08479790028500285, dphi_k_sw: -0.0016529630609608513, bias: -0.14528746420871677}
      stance_ankle: {phi_b: -0.05601318627188028, phi_k_st: 0.013410201962543122, phi_a_st: 0.028628275455630514, phi_a_sw: 0.12100653339657608, dphi_t_st: -0.055139391581682136, dphi_il: -0.014489469993438328, dphi_k_st: 0.027848155529134878, dphi_a_st: 0.0010882384949599858, dphi_a_sw: 0.0004186880614773089, bias: -0.5170217623392307}
      swing_ankle: {phi_a_sw: -0.036985734391267115, dphi_a_sw: -0.04683191188155151, bias: 0.05466306975452626}
      hip_adduction: {phi_a_st: 0.12674420883938006, dphi_a_st: -0.051391763257447334, phi_roll: 0.013846054113861691, phi_yaw: -0.09591496747865488, phi_add: 0.11907567492735557, dphi_roll: 0.125848878541245, dphi_yaw: 0.054765910246836, dphi_add: -0.062115425647114586, bias: 0.1848000352178218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9133166846714177, inter_leg: 1.0135572065454184, stance_knee: 0.9559542667975902, swing_knee: 0.8332559966415072, stance_ankle: 1.020057858683425, swing_ankle: 1.032893213991799, hip_adduction: 1.0030286518635005}
    pd_gains:
      upper_body: {kp: 36.90174979021432, kd: 1.1092224992196837}
      inter_leg: {kp: 28.069441125339523, kd: 0.19807942361433262}
      stance_knee: {kp: 39.61711325430989, kd: 1.2938836672238263}
      swing_knee: {kp: 2.7479037027030118, kd: 0.11330458601992027}
      stance_ankle: {kp: 34.41475686683175, kd: 0.352974458631634}
      swing_ankle: {kp: 6.779716951871437, kd: 0.412085236458544}
      hip_adduction: {kp: 15.582036158318608, kd: 1.0269177184243432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04541217736256308, phi_a_st: -0.19383180970640065, dphi_b: -0.02870929619501772, dphi_k_st: 0.07021532713695428, dphi_k_sw: -0.008293118710950707, dphi_a_st: 0.018150611654947343, bias: -0.44361327760850233}
      inter_leg: {phi_t_st: -0.05822327321737084, phi_il: -0.02814993734200689, phi_k_st: 0.05301371688131732, phi_k_sw: -0.11202076453506711, phi_a_st: 0.0490478460658491, dphi_il: -0.15339787610856723, bias: 0.5021423418383748}
      stance_knee: {phi_k_st: 0.033027098929745806, dphi_k_st: 0.10127098342038551, bias: 0.058723687739079565}
      swing_knee: {phi_k_sw: 0.09240836425711049, dphi_k_sw: -0.019104218817076992, bias: -0.12297417683216849}
      stance_ankle: {phi_b: -0.05207232576016017, phi_k_st: 0.006316093300499636, phi_a_st: 0.04745526287778673, phi_a_sw: 0.08216811923234899, dphi_t_st: -0.018087964901617397, dphi_il: -0.010497466862125309, dphi_k_st: 0.0010706103216125808, dphi_a_st: 0.012822443370345278, dphi_a_sw: 0.008890774740972903, bias: -0.5400437816939809}
      swing_ankle: {phi_a_sw: -0.05643767346563799, dphi_a_sw: -0.05354559233548362, bias: 0.06616126782804904}
      hip_adduction: {phi_a_st: 0.12265314337751887, dphi_a_st: -0.059399468010260977, phi_roll: 0.01860006394605192, phi_yaw: -0.1120122922744097, phi_add: 0.1227689794099646, dphi_roll: 0.14596663566827944, dphi_yaw: 0.058630469631761495, dphi_add: -0.0956420171019111, bias: 0.20411178571206695}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217816027942433, inter_leg: 0.9955322559234777, stance_knee: 0.9596020457441221, swing_knee: 0.8325477410623142, stance_ankle: 1.0317208384682197, swing_ankle: 1.0311650812313986, hip_adduction: 1.0129582604465113}
    pd_gains:
      upper_body: {kp: 36.902633424895065, kd: 1.11766276957132}
      inter_leg: {kp: 28.060082098381212, kd: 0.19276857246399084}
      stance_knee: {kp: 39.64113139381646, kd: 1.3000076199532506}
      swing_knee: {kp: 2.746547001040883, kd: 0.11851797604447918}
      stance_ankle: {kp: 34.437939446073294, kd: 0.39864182232637363}
      swing_ankle: {kp: 6.802100265676801, kd: 0.4084389344529435}
      hip_adduction: {kp: 15.55125165232026, kd: 1.0377144831393847}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07417937293568619, phi_a_st: -0.20215809564798926, dphi_b: -0.022734490239738468, dphi_k_st: 0.053133056167551936, dphi_k_sw: -0.027647114651319596, dphi_a_st: -0.008622545332040052, bias: -0.46773857896579657}
      inter_leg: {phi_t_st: -0.060859464392919685, phi_il: -0.023551364981725047, phi_k_st: 0.05185803163866131, phi_k_sw: -0.14902421411910552, phi_a_st: 0.05711622378765764, dphi_il: -0.12830757493431008, bias: 0.4805375812251028}
      stance_knee: {phi_k_st: 0.022036890294872012, dphi_k_st: 0.07395398686593882, bias: 0.054468353288334145}
      swing_knee: {phi_k_sw: 0.06612303465540824, dphi_k_sw: -0.01954657807585341, bias: -0.14552205805955584}
      stance_ankle: {phi_b: -0.02969273658324234, phi_k_st: 0.03954902265619587, phi_a_st: 0.021736167435655516, phi_a_sw: 0.10689445608019062, dphi_t_st: -0.04479337570226663, dphi_il: -0.03200326264907432, dphi_k_st: 0.013183777642389625, dphi_a_st: 0.008319191971612037, dphi_a_sw: -0.01267352747685938, bias: -0.5623512957381536}
      swing_ankle: {phi_a_sw: -0.030318276312987915, dphi_a_sw: -0.06774478524416355, bias: 0.05723768060786096}
      hip_adduction: {phi_a_st: 0.13928055935532582, dphi_a_st: -0.06679689909707297, phi_roll: 0.01663848249195672, phi_yaw: -0.10472197064598315, phi_add: 0.1333148072759481, dphi_roll: 0.13574098553942546, dphi_yaw: 0.0676281673798407, dphi_add: -0.05294144049021056, bias: 0.18860570346464706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0000388358197692, inter_leg: 1.0167706376654058, stance_knee: 0.9740544124499821, swing_knee: 0.822435762126832, stance_ankle: 1.0330432303335506, swing_ankle: 1.024776876508007, hip_adduction: 1.013093373868937}
    pd_gains:
      upper_body: {kp: 36.87311675832603, kd: 1.104634749921542}
      inter_leg: {kp: 28.064965381831357, kd: 0.2115074477486061}
      stance_knee: {kp: 39.63299570116052, kd: 1.305014518264284}
      swing_knee: {kp: 2.737557227703901, kd: 0.11625614674278187}
      stance_ankle: {kp: 34.44185199755612, kd: 0.39695091519187853}
      swing_ankle: {kp: 6.795134734719057, kd: 0.4274632607168544}
      hip_adduction: {kp: 15.553340313086737, kd: 1.0430004382901368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05778187368741931, phi_a_st: -0.177760572091288, dphi_b: -0.0366468751344038, dphi_k_st: 0.07729957769073671, dphi_k_sw: -0.030486947472740326, dphi_a_st: -0.0022497337609333912, bias: -0.46081451407798474}
      inter_leg: {phi_t_st: -0.04916117369804709, phi_il: -0.014219299894358857, phi_k_st: 0.04884413089269034, phi_k_sw: -0.1482364865122578, phi_a_st: 0.04932547633630534, dphi_il: -0.13179063926420614, bias: 0.47419011492319957}
      stance_knee: {phi_k_st: 0.017513884700388158, dphi_k_st: 0.08712209843213155, bias: 0.05879335706679277}
      swing_knee: {phi_k_sw: 0.06205955487086502, dphi_k_sw: -0.006288037391401023, bias: -0.14598198488630756}
      stance_ankle: {phi_b: -0.04521660995270553, phi_k_st: 0.014010072915022972, phi_a_st: 0.027972451286892026, phi_a_sw: 0.10617230888009106, dphi_t_st: -0.0552765399176275, dphi_il: -0.031187243595743465, dphi_k_st: -0.0043163937234982465, dphi_a_st: 0.016489670983968262, dphi_a_sw: 0.007476516116252505, bias: -0.5380171595169949}
      swing_ankle: {phi_a_sw: -0.04292885600385557, dphi_a_sw: -0.05361890088313637, bias: 0.0567341349386303}
      hip_adduction: {phi_a_st: 0.1315434494962162, dphi_a_st: -0.03831233836870954, phi_roll: 0.019432057386156436, phi_yaw: -0.11108111304634591, phi_add: 0.13150535239626268, dphi_roll: 0.1348137296197855, dphi_yaw: 0.06458192220487154, dphi_add: -0.05335839299877396, bias: 0.16307123200214713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0000388358197692, inter_leg: 1.020371692188608, stance_knee: 0.9746836034015604, swing_knee: 0.9398705541526521, stance_ankle: 1.0330432303335506, swing_ankle: 1.024776876508007, hip_adduction: 1.0190694114462406}
    pd_gains:
      upper_body: {kp: 36.87311675832603, kd: 1.104634749921542}
      inter_leg: {kp: 28.07219323427274, kd: 0.2115074477486061}
      stance_knee: {kp: 39.63299570116052, kd: 1.305014518264284}
      swing_knee: {kp: 2.737557227703901, kd: 0.11109485747637278}
      stance_ankle: {kp: 34.43186246667059, kd: 0.39695091519187853}
      swing_ankle: {kp: 6.7986563729977965, kd: 0.4274632607168544}
      hip_adduction: {kp: 15.553340313086737, kd: 1.0314899970584777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055493513551576924, phi_a_st: -0.177760572091288, dphi_b: -0.02870929619501772, dphi_k_st: 0.07729957769073671, dphi_k_sw: -0.030486947472740326, dphi_a_st: -0.0022497337609333912, bias: -0.46081451407798474}
      inter_leg: {phi_t_st: -0.03696544258730484, phi_il: -0.014219299894358857, phi_k_st: 0.06942491571645218, phi_k_sw: -0.1482364865122578, phi_a_st: 0.04932547633630534, dphi_il: -0.13179063926420614, bias: 0.47419011492319957}
      stance_knee: {phi_k_st: 0.02484687969051195, dphi_k_st: 0.08712209843213155, bias: 0.06803664109452971}
      swing_knee: {phi_k_sw: 0.06205955487086502, dphi_k_sw: -0.01808001464253297, bias: -0.14598198488630756}
      stance_ankle: {phi_b: -0.037933682092350894, phi_k_st: 0.029286225957854982, phi_a_st: 0.0659389116495462, phi_a_sw: 0.10681756492933245, dphi_t_st: -0.03952783781169512, dphi_il: -0.031187243595743465, dphi_k_st: 0.0010706103216125808, dphi_a_st: 0.028816640988238492, dphi_a_sw: 0.007476516116252505, bias: -0.5380171595169949}
      swing_ankle: {phi_a_sw: -0.04292885600385557, dphi_a_sw: -0.056997333349751045, bias: 0.06426822077234881}
      hip_adduction: {phi_a_st: 0.1315434494962162, dphi_a_st: -0.03831233836870954, phi_roll: 0.029549971158987894, phi_yaw: -0.11565585535978369, phi_add: 0.13150535239626268, dphi_roll: 0.12309385342877165, dphi_yaw: 0.015117908109806863, dphi_add: -0.05335839299877396, bias: 0.16307123200214713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9091572242289161, inter_leg: 1.049772994325425, stance_knee: 0.9528437928688179, swing_knee: 0.8195148051969328, stance_ankle: 1.0228912988857275, swing_ankle: 1.0320507157253944, hip_adduction: 1.0090602264830317}
    pd_gains:
      upper_body: {kp: 36.91271443621772, kd: 1.0951204918819064}
      inter_leg: {kp: 28.05486007617718, kd: 0.2187467748329709}
      stance_knee: {kp: 39.63926610257185, kd: 1.3105669259238866}
      swing_knee: {kp: 2.7624537362393076, kd: 0.0953455916871363}
      stance_ankle: {kp: 34.431109324984625, kd: 0.3979307597776505}
      swing_ankle: {kp: 6.795175134243626, kd: 0.4234893822447127}
      hip_adduction: {kp: 15.566958645923458, kd: 1.042799488480055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05840738675079354, phi_a_st: -0.20734586196988908, dphi_b: -0.027950791995231258, dphi_k_st: 0.06523452234980573, dphi_k_sw: 0.0033347223147929994, dphi_a_st: -0.003059173070761323, bias: -0.46491282995931127}
      inter_leg: {phi_t_st: -0.0562230495701249, phi_il: -0.041269725455961484, phi_k_st: 0.047188280453822805, phi_k_sw: -0.1546322967190213, phi_a_st: 0.02491046359479949, dphi_il: -0.12673048583601954, bias: 0.5102580003004072}
      stance_knee: {phi_k_st: 0.014982226971068326, dphi_k_st: 0.10502627476554084, bias: 0.046239166041994864}
      swing_knee: {phi_k_sw: 0.10532133810833393, dphi_k_sw: -0.014367313078179653, bias: -0.14222696287590336}
      stance_ankle: {phi_b: -0.007352647858223959, phi_k_st: 0.04008601583028626, phi_a_st: 0.032919877896908936, phi_a_sw: 0.10902213337254525, dphi_t_st: -0.044655728064777495, dphi_il: -0.047465844178088634, dphi_k_st: -0.00935988458905131, dphi_a_st: 0.007733494942052491, dphi_a_sw: 0.01002329688910357, bias: -0.579619116747532}
      swing_ankle: {phi_a_sw: -0.05679986458335371, dphi_a_sw: -0.053766474241552696, bias: 0.06136743317729425}
      hip_adduction: {phi_a_st: 0.12196796451794804, dphi_a_st: -0.05127087913744261, phi_roll: 0.029776485441893184, phi_yaw: -0.10362072399854325, phi_add: 0.13692843432200022, dphi_roll: 0.1506679740316459, dphi_yaw: 0.03432995696539429, dphi_add: -0.06322747473852629, bias: 0.16990277872412798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147766948613635, inter_leg: 1.0040289198532508, stance_knee: 0.9711686915960885, swing_knee: 0.8322942813651122, stance_ankle: 1.0241533054464698, swing_ankle: 1.0420594755429804, hip_adduction: 1.0165442859865974}
    pd_gains:
      upper_body: {kp: 36.896245548004586, kd: 1.1142137715294993}
      inter_leg: {kp: 28.05464910458465, kd: 0.21118309678815414}
      stance_knee: {kp: 39.58624903974469, kd: 1.3258639331127953}
      swing_knee: {kp: 2.7463007740089918, kd: 0.10886773655878319}
      stance_ankle: {kp: 34.434709338905904, kd: 0.38912578031712003}
      swing_ankle: {kp: 6.781164125454142, kd: 0.43884355487224075}
      hip_adduction: {kp: 15.551969398446815, kd: 1.026744273283352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05935236210249064, phi_a_st: -0.19652690888827465, dphi_b: -0.029884553259371255, dphi_k_st: 0.06416888820461991, dphi_k_sw: -0.010638847079948834, dphi_a_st: 0.009300486743131395, bias: -0.4471124021895377}
      inter_leg: {phi_t_st: -0.03439389659496818, phi_il: -0.04230304760129933, phi_k_st: 0.030602273301725706, phi_k_sw: -0.14122047141971938, phi_a_st: 0.03338421387869961, dphi_il: -0.1535520539007707, bias: 0.49610850337879403}
      stance_knee: {phi_k_st: 0.047165801586148595, dphi_k_st: 0.0874369810486158, bias: 0.04981207877569738}
      swing_knee: {phi_k_sw: 0.11300452930487778, dphi_k_sw: -0.024332251391565557, bias: -0.11995930033618195}
      stance_ankle: {phi_b: -0.0404385092569623, phi_k_st: 0.025310266983431095, phi_a_st: 0.052513591571768464, phi_a_sw: 0.11433020980457805, dphi_t_st: -0.046464913616934306, dphi_il: -0.010195700437750074, dphi_k_st: 0.02747749600985183, dphi_a_st: 0.009578859627355541, dphi_a_sw: 0.008251213056083881, bias: -0.5720904963745255}
      swing_ankle: {phi_a_sw: -0.05715892522687843, dphi_a_sw: -0.055912756416864606, bias: 0.06439514746689724}
      hip_adduction: {phi_a_st: 0.13431969169670505, dphi_a_st: -0.06538398703713415, phi_roll: 0.017833065792389146, phi_yaw: -0.1269471772788157, phi_add: 0.11620153000042804, dphi_roll: 0.1466086029191789, dphi_yaw: 0.08550215773841649, dphi_add: -0.04410943316181044, bias: 0.18815240336046496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9791754118782393, inter_leg: 1.053101316109629, stance_knee: 0.9652050730726441, swing_knee: 0.9571692423765081, stance_ankle: 1.0180887621963206, swing_ankle: 1.0300534039739093, hip_adduction: 1.008932549801919}
    pd_gains:
      upper_body: {kp: 36.91421992931593, kd: 1.0712055153426117}
      inter_leg: {kp: 28.050942736365474, kd: 0.1930794604132507}
      stance_knee: {kp: 39.59166708261986, kd: 1.2814792692819323}
      swing_knee: {kp: 2.745857233383648, kd: 0.10941568140674016}
      stance_ankle: {kp: 34.42557170652054, kd: 0.40218970859212566}
      swing_ankle: {kp: 6.801831788543902, kd: 0.4298648355336303}
      hip_adduction: {kp: 15.56632278795369, kd: 1.0183003703182754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057024511865684205, phi_a_st: -0.20856529352129943, dphi_b: -0.022618500265880324, dphi_k_st: 0.06776757540506492, dphi_k_sw: 0.00682600183546521, dphi_a_st: -0.004098493463184649, bias: -0.43272456916396945}
      inter_leg: {phi_t_st: -0.05642417514285102, phi_il: -0.01128709606480209, phi_k_st: 0.0464185871092673, phi_k_sw: -0.14324341201259524, phi_a_st: 0.02014519050697363, dphi_il: -0.13039042576294116, bias: 0.5153183036248098}
      stance_knee: {phi_k_st: 0.025203365469104764, dphi_k_st: 0.10095609449655414, bias: 0.06901159247608084}
      swing_knee: {phi_k_sw: 0.09801137053199055, dphi_k_sw: 0.0009542349512669045, bias: -0.1193898496395122}
      stance_ankle: {phi_b: -0.030945743082944302, phi_k_st: 0.03623935672594382, phi_a_st: 0.04335877315485875, phi_a_sw: 0.12552382237516727, dphi_t_st: -0.06568256144236728, dphi_il: -0.036011064501470534, dphi_k_st: 0.032086872384987766, dphi_a_st: 0.018616729044358654, dphi_a_sw: 0.005838153253551156, bias: -0.5638582974811367}
      swing_ankle: {phi_a_sw: -0.0792378902119555, dphi_a_sw: -0.04603924428952403, bias: 0.0714424667300812}
      hip_adduction: {phi_a_st: 0.1309900607040653, dphi_a_st: -0.0540375613167418, phi_roll: 0.0511093671132329, phi_yaw: -0.0970934266716704, phi_add: 0.12689202549131512, dphi_roll: 0.15513819919709124, dphi_yaw: 0.043662093358131086, dphi_add: -0.0666759074432305, bias: 0.16678890278222977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9555238979545839, inter_leg: 1.0726027361415618, stance_knee: 0.9623953547798412, swing_knee: 0.9283838968726329, stance_ankle: 1.0519816208076438, swing_ankle: 1.0142100819571527, hip_adduction: 1.0415041896097461}
    pd_gains:
      upper_body: {kp: 36.915370650860716, kd: 1.091520483203136}
      inter_leg: {kp: 28.05501348122023, kd: 0.20882727389485997}
      stance_knee: {kp: 39.57695692513123, kd: 1.2908208857104453}
      swing_knee: {kp: 2.7574059383788025, kd: 0.11126143425362474}
      stance_ankle: {kp: 34.41891652574692, kd: 0.4003089093929116}
      swing_ankle: {kp: 6.782334220616149, kd: 0.40442085655065385}
      hip_adduction: {kp: 15.549526951147728, kd: 1.0451262121226559}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06693386786046188, phi_a_st: -0.18585958311188214, dphi_b: -0.025678071125579533, dphi_k_st: 0.05292590066609827, dphi_k_sw: -0.04155830487345705, dphi_a_st: 0.003627681829133306, bias: -0.43986127339076264}
      inter_leg: {phi_t_st: -0.06493701039955153, phi_il: -0.011965873032912742, phi_k_st: 0.04021089510831586, phi_k_sw: -0.12867355314861478, phi_a_st: 0.027822752864123175, dphi_il: -0.13775787283221533, bias: 0.4696000378889589}
      stance_knee: {phi_k_st: 0.024687889521835205, dphi_k_st: 0.10371041718050225, bias: 0.04695437998852233}
      swing_knee: {phi_k_sw: 0.09797088772508233, dphi_k_sw: -0.020823068495047687, bias: -0.12315922645041244}
      stance_ankle: {phi_b: -0.050864102998014527, phi_k_st: 0.015377154545333767, phi_a_st: 0.05112282647503072, phi_a_sw: 0.10322946508935998, dphi_t_st: -0.04507683335297948, dphi_il: -0.025756624604424787, dphi_k_st: -0.008985309739295537, dphi_a_st: -0.001911771172789011, dphi_a_sw: 0.0037430777710964046, bias: -0.5501095757915734}
      swing_ankle: {phi_a_sw: -0.05818063666767932, dphi_a_sw: -0.04716655083352377, bias: 0.08839739289511304}
      hip_adduction: {phi_a_st: 0.11089724659377163, dphi_a_st: -0.05636574682533517, phi_roll: 0.01588440300412717, phi_yaw: -0.09954591600479493, phi_add: 0.13507480722972082, dphi_roll: 0.13734743214344128, dphi_yaw: 0.023323505788334167, dphi_add: -0.10027435284778793, bias: 0.18626691223042893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9023451277980539, inter_leg: 1.0713554578119207, stance_knee: 0.9658242695845407, swing_knee: 0.8207483710660068, stance_ankle: 1.0093154893415488, swing_ankle: 1.0296290678940736, hip_adduction: 1.0166757776373219}
    pd_gains:
      upper_body: {kp: 36.91453297144179, kd: 1.083278422282625}
      inter_leg: {kp: 28.05434420157178, kd: 0.18044454441960003}
      stance_knee: {kp: 39.60072815804192, kd: 1.2996605776083492}
      swing_knee: {kp: 2.74317149030635, kd: 0.1174248173255772}
      stance_ankle: {kp: 34.42015844719295, kd: 0.38864319651393064}
      swing_ankle: {kp: 6.79479518160814, kd: 0.4172535956099492}
      hip_adduction: {kp: 15.570416139774109, kd: 1.0328970248236617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03614857124952309, phi_a_st: -0.1633631587455396, dphi_b: -0.018279466501440706, dphi_k_st: 0.0695633428468513, dphi_k_sw: -0.012906309341572287, dphi_a_st: 0.004780901064781638, bias: -0.4457510399645041}
      inter_leg: {phi_t_st: -0.035117369862323944, phi_il: -0.012222430683318672, phi_k_st: 0.037449275579840346, phi_k_sw: -0.13508101967589972, phi_a_st: 0.02326499789699587, dphi_il: -0.1245889055517597, bias: 0.48956211815882505}
      stance_knee: {phi_k_st: 0.037436852564171064, dphi_k_st: 0.07265499819344924, bias: 0.05698296436467011}
      swing_knee: {phi_k_sw: 0.09401011918916904, dphi_k_sw: 0.007951720621102037, bias: -0.12077679108048636}
      stance_ankle: {phi_b: -0.031582910317542484, phi_k_st: 0.022111195387697537, phi_a_st: 0.05821831068801032, phi_a_sw: 0.1053106175590301, dphi_t_st: -0.053992213880595594, dphi_il: -0.03581111707010306, dphi_k_st: 0.031274587383502514, dphi_a_st: 0.02643534427838977, dphi_a_sw: 0.015505463535831335, bias: -0.5446815350308595}
      swing_ankle: {phi_a_sw: -0.05376773491074242, dphi_a_sw: -0.06222061930329229, bias: 0.058785276789496514}
      hip_adduction: {phi_a_st: 0.10297206482951807, dphi_a_st: -0.05777199492113851, phi_roll: 0.03382323442459112, phi_yaw: -0.08631653215843135, phi_add: 0.16995371622158242, dphi_roll: 0.14044734147491533, dphi_yaw: 0.03454270486080601, dphi_add: -0.07194791506517517, bias: 0.1846380227078453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130175096582388, inter_leg: 0.9961425688411073, stance_knee: 0.9579953940632017, swing_knee: 0.8280159754863438, stance_ankle: 1.0144762360068715, swing_ankle: 1.0284010047926533, hip_adduction: 1.0157656620560904}
    pd_gains:
      upper_body: {kp: 36.90776925835259, kd: 1.1118795131208281}
      inter_leg: {kp: 28.069723633054267, kd: 0.17650868097901085}
      stance_knee: {kp: 39.6215393405902, kd: 1.3014373601646785}
      swing_knee: {kp: 2.7436707097238386, kd: 0.11112391592510343}
      stance_ankle: {kp: 34.414511481657115, kd: 0.39484332883122775}
      swing_ankle: {kp: 6.7917298799843335, kd: 0.40881838222720135}
      hip_adduction: {kp: 15.569282149452134, kd: 1.0050141405837527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060761461869619754, phi_a_st: -0.1969013699809634, dphi_b: -0.0200299063440486, dphi_k_st: 0.04828669719345193, dphi_k_sw: -0.03308320466193968, dphi_a_st: 0.0027978824639211127, bias: -0.4632739249234856}
      inter_leg: {phi_t_st: -0.05210781319931569, phi_il: -0.004381195502756681, phi_k_st: 0.04364919101482913, phi_k_sw: -0.14363927446933403, phi_a_st: 0.02638830942838078, dphi_il: -0.12843609071687254, bias: 0.48976275743828857}
      stance_knee: {phi_k_st: 0.01647267622249245, dphi_k_st: 0.11394591297061153, bias: 0.047648806252400915}
      swing_knee: {phi_k_sw: 0.09984659032099716, dphi_k_sw: -0.00505788229552172, bias: -0.12492691000450427}
      stance_ankle: {phi_b: -0.025442106026378506, phi_k_st: 0.025231478086340554, phi_a_st: 0.051719540177667556, phi_a_sw: 0.10748648611646619, dphi_t_st: -0.05815454128031041, dphi_il: -0.03615248859703516, dphi_k_st: 0.056493682535271, dphi_a_st: 0.013236221569502469, dphi_a_sw: 0.012426391230351903, bias: -0.5498681494711128}
      swing_ankle: {phi_a_sw: -0.08799748649108054, dphi_a_sw: -0.0685365109211753, bias: 0.05531886897763582}
      hip_adduction: {phi_a_st: 0.10181761965231899, dphi_a_st: -0.057465748112866685, phi_roll: 0.011562473237204031, phi_yaw: -0.0894269535088007, phi_add: 0.1261523294986928, dphi_roll: 0.14749745861207075, dphi_yaw: 0.028315032994744558, dphi_add: -0.041326551403328034, bias: 0.1751944608544816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401722004188116, inter_leg: 1.011518998346329, stance_knee: 0.960036603105193, swing_knee: 0.8379118848574243, stance_ankle: 1.024000753632285, swing_ankle: 1.0185200461921053, hip_adduction: 1.0391165175176276}
    pd_gains:
      upper_body: {kp: 36.92572217393749, kd: 1.0909047611731333}
      inter_leg: {kp: 28.0507307831832, kd: 0.2040477305333122}
      stance_knee: {kp: 39.59624292856832, kd: 1.3092715927755982}
      swing_knee: {kp: 2.74702206902832, kd: 0.11049238357440132}
      stance_ankle: {kp: 34.40987540976657, kd: 0.40399043151078495}
      swing_ankle: {kp: 6.79104598558268, kd: 0.4302133206208209}
      hip_adduction: {kp: 15.547106457260602, kd: 1.041987546733758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06430895835667001, phi_a_st: -0.17509056184805605, dphi_b: -0.0219594094133662, dphi_k_st: 0.0675251635536886, dphi_k_sw: -0.016867808758975113, dphi_a_st: -0.008997382852360725, bias: -0.4639889988040587}
      inter_leg: {phi_t_st: -0.04983755093943451, phi_il: -0.02017756500152849, phi_k_st: 0.054045089582414385, phi_k_sw: -0.15806164972154116, phi_a_st: 0.057945293350486766, dphi_il: -0.1526818033422944, bias: 0.47522978787927156}
      stance_knee: {phi_k_st: 0.027954709536215833, dphi_k_st: 0.11008660867375208, bias: 0.05492973488532113}
      swing_knee: {phi_k_sw: 0.09759457561654661, dphi_k_sw: 0.008425898890756567, bias: -0.13345249242690302}
      stance_ankle: {phi_b: -0.03881288641055385, phi_k_st: 0.01764995165937458, phi_a_st: 0.04729638847748593, phi_a_sw: 0.10059353026092713, dphi_t_st: -0.056346128625913754, dphi_il: -0.03216723287412604, dphi_k_st: 0.033624245151502134, dphi_a_st: -0.0016901927655360665, dphi_a_sw: -0.01453623051608312, bias: -0.5353946847086412}
      swing_ankle: {phi_a_sw: -0.07461083358614394, dphi_a_sw: -0.04515963527424197, bias: 0.07669671243990422}
      hip_adduction: {phi_a_st: 0.12474173005593608, dphi_a_st: -0.06255120031049421, phi_roll: 0.056131878973627584, phi_yaw: -0.09433563638533776, phi_add: 0.1733368027430663, dphi_roll: 0.12437534811285439, dphi_yaw: 0.07378229450411639, dphi_add: -0.057587483757604245, bias: 0.1790830200892058}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9136198588154061, inter_leg: 1.0278954584846018, stance_knee: 0.9722692775799758, swing_knee: 0.9180922331484416, stance_ankle: 1.0195147454116122, swing_ankle: 1.010307876634704, hip_adduction: 1.0194120758178458}
    pd_gains:
      upper_body: {kp: 36.912456640333225, kd: 1.0896624707234406}
      inter_leg: {kp: 28.046444534847552, kd: 0.21870431274923385}
      stance_knee: {kp: 39.60161527989687, kd: 1.3154276521347905}
      swing_knee: {kp: 2.75977111040806, kd: 0.09490122479442197}
      stance_ankle: {kp: 34.433583216327264, kd: 0.39264365871106977}
      swing_ankle: {kp: 6.7825954483744795, kd: 0.4453620774184088}
      hip_adduction: {kp: 15.575841163740922, kd: 1.0391909985513323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05724180555069371, phi_a_st: -0.16104148752309916, dphi_b: -0.03297142732209923, dphi_k_st: 0.06663290892610303, dphi_k_sw: 0.0041368546359122895, dphi_a_st: -0.0028026515141687993, bias: -0.4555502932770366}
      inter_leg: {phi_t_st: -0.04537137135115654, phi_il: -0.008031280676885882, phi_k_st: 0.08254263146995691, phi_k_sw: -0.1499758577949541, phi_a_st: 0.05701553649229967, dphi_il: -0.15176180201100842, bias: 0.5207792371070232}
      stance_knee: {phi_k_st: 0.04522621086295569, dphi_k_st: 0.0852920444142914, bias: 0.06764177287766027}
      swing_knee: {phi_k_sw: 0.11573202425212223, dphi_k_sw: -0.03298337920939461, bias: -0.11656134564355108}
      stance_ankle: {phi_b: -0.03137600828299482, phi_k_st: 0.02632788954628077, phi_a_st: 0.05201303943073147, phi_a_sw: 0.08640319960741502, dphi_t_st: -0.0557581140795114, dphi_il: -0.04675661915685383, dphi_k_st: -0.016378845381834824, dphi_a_st: 0.02578231840885687, dphi_a_sw: 0.005808670015735286, bias: -0.5600573200782567}
      swing_ankle: {phi_a_sw: -0.07754290124927785, dphi_a_sw: -0.046533180062633385, bias: 0.08775527947123893}
      hip_adduction: {phi_a_st: 0.13550643040032784, dphi_a_st: -0.05270199798760917, phi_roll: 0.035928833232916076, phi_yaw: -0.08705933997828488, phi_add: 0.14442892481263142, dphi_roll: 0.14804341815863978, dphi_yaw: 0.017948972161458812, dphi_add: -0.05872803270739974, bias: 0.21277934432622736}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9118595004824883, inter_leg: 1.0214531889068543, stance_knee: 0.9843599697998867, swing_knee: 0.8352793620908262, stance_ankle: 1.0432401431366358, swing_ankle: 1.0016123409616928, hip_adduction: 0.9999501234562796}
    pd_gains:
      upper_body: {kp: 36.8709995273008, kd: 1.0838598669138086}
      inter_leg: {kp: 28.054971608533442, kd: 0.2165720632020786}
      stance_knee: {kp: 39.61908371415156, kd: 1.3069494507813935}
      swing_knee: {kp: 2.7430577438973134, kd: 0.11621124481976271}
      stance_ankle: {kp: 34.427024979051666, kd: 0.39914873275261326}
      swing_ankle: {kp: 6.804471571501416, kd: 0.42856469532513913}
      hip_adduction: {kp: 15.577125068836217, kd: 1.0385027035628165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06500336691073921, phi_a_st: -0.16482970403564093, dphi_b: -0.029214749830319405, dphi_k_st: 0.053711329537558285, dphi_k_sw: -0.030974796272861312, dphi_a_st: 0.008710432036864212, bias: -0.45279474611064674}
      inter_leg: {phi_t_st: -0.05677739329401377, phi_il: -0.01209296064322447, phi_k_st: 0.07450127225352021, phi_k_sw: -0.13548075258727893, phi_a_st: 0.0605018368107667, dphi_il: -0.1441707095283895, bias: 0.4785663053943395}
      stance_knee: {phi_k_st: 0.05211147388523562, dphi_k_st: 0.0828830178354918, bias: 0.05679097004456854}
      swing_knee: {phi_k_sw: 0.06484646788988523, dphi_k_sw: -0.032205045549891086, bias: -0.12404632995548141}
      stance_ankle: {phi_b: -0.044089424646269824, phi_k_st: 0.027140482105993433, phi_a_st: 0.03415725099438508, phi_a_sw: 0.10488445604527169, dphi_t_st: -0.05442765984613917, dphi_il: -0.044819467903805754, dphi_k_st: -0.0006305429012501279, dphi_a_st: 0.00382056869644085, dphi_a_sw: -0.004368442153456161, bias: -0.5615345105054891}
      swing_ankle: {phi_a_sw: -0.035801544423105916, dphi_a_sw: -0.070800702415387, bias: 0.046606505380094344}
      hip_adduction: {phi_a_st: 0.1190934664194925, dphi_a_st: -0.05196610782027135, phi_roll: 0.030916783995145133, phi_yaw: -0.10802880631297918, phi_add: 0.12464378927305418, dphi_roll: 0.1325611395811884, dphi_yaw: 0.012334022595278354, dphi_add: -0.0542627636024902, bias: 0.19816692923884632}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546664744089128, inter_leg: 1.0212890822221294, stance_knee: 0.9587504398526822, swing_knee: 0.9653632007620158, stance_ankle: 1.0320780295808756, swing_ankle: 1.0080336941431982, hip_adduction: 1.024412203728808}
    pd_gains:
      upper_body: {kp: 36.883045542096454, kd: 1.0846635668838733}
      inter_leg: {kp: 28.069030712821313, kd: 0.1805498368055709}
      stance_knee: {kp: 39.61805247606187, kd: 1.3300059129908333}
      swing_knee: {kp: 2.731242311250108, kd: 0.10703785637354535}
      stance_ankle: {kp: 34.444916244669834, kd: 0.4002976828922892}
      swing_ankle: {kp: 6.781449062217383, kd: 0.4409296540237099}
      hip_adduction: {kp: 15.558953381835952, kd: 1.0428074825886102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06408337954583791, phi_a_st: -0.19087724873858458, dphi_b: -0.03775967837258485, dphi_k_st: 0.052404070225722965, dphi_k_sw: -0.03067484523158306, dphi_a_st: 0.013364603335167308, bias: -0.44221308450177277}
      inter_leg: {phi_t_st: -0.05852138851352213, phi_il: -0.025433337174186943, phi_k_st: 0.04627864698741147, phi_k_sw: -0.13564359214729882, phi_a_st: 0.02332102629696162, dphi_il: -0.135304615259196, bias: 0.4750764260370557}
      stance_knee: {phi_k_st: 0.023953166599784963, dphi_k_st: 0.08923050350276353, bias: 0.06310646028564257}
      swing_knee: {phi_k_sw: 0.09687759959587644, dphi_k_sw: -0.016729153753600078, bias: -0.11869005237328409}
      stance_ankle: {phi_b: -0.04564424344110889, phi_k_st: 0.011357687988401859, phi_a_st: 0.05099120309935265, phi_a_sw: 0.08923135841122132, dphi_t_st: -0.058152138705454264, dphi_il: -0.01642635592525384, dphi_k_st: -0.012294186155532951, dphi_a_st: 0.011825965910939361, dphi_a_sw: -0.010842549613767696, bias: -0.5550757368106346}
      swing_ankle: {phi_a_sw: -0.04548747996121571, dphi_a_sw: -0.04727927626275985, bias: 0.0710847151363448}
      hip_adduction: {phi_a_st: 0.10018660926449753, dphi_a_st: -0.07205921731290264, phi_roll: 0.03315663321454977, phi_yaw: -0.10501837800058361, phi_add: 0.13847852980839906, dphi_roll: 0.13414460266149963, dphi_yaw: 0.018691385771168738, dphi_add: -0.09303692404045086, bias: 0.17811298978708928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9536800321406703, inter_leg: 1.0606405614811474, stance_knee: 0.9595619504355622, swing_knee: 0.8414059824076807, stance_ankle: 1.013472843670918, swing_ankle: 1.0336131705814822, hip_adduction: 1.0181985500385458}
    pd_gains:
      upper_body: {kp: 36.87663054551532, kd: 1.086065151360674}
      inter_leg: {kp: 28.047078257281893, kd: 0.19669784837905724}
      stance_knee: {kp: 39.582293661080676, kd: 1.3301727270014916}
      swing_knee: {kp: 2.7322490940458284, kd: 0.11495460498156707}
      stance_ankle: {kp: 34.446100856676324, kd: 0.3955729298581352}
      swing_ankle: {kp: 6.778043892970804, kd: 0.4363022659497278}
      hip_adduction: {kp: 15.567874018750084, kd: 1.0270430599873581}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05140682945041126, phi_a_st: -0.19549558685218918, dphi_b: -0.028415201101831218, dphi_k_st: 0.06951629789351761, dphi_k_sw: -0.02786745473755344, dphi_a_st: 0.010252781537979627, bias: -0.4463292962107842}
      inter_leg: {phi_t_st: -0.03456270040554332, phi_il: -0.013493416005917459, phi_k_st: 0.05185995793044493, phi_k_sw: -0.1407771780181769, phi_a_st: 0.040178746501734426, dphi_il: -0.14473742271834936, bias: 0.46517174871556305}
      stance_knee: {phi_k_st: 0.041983924502038625, dphi_k_st: 0.08062682266333374, bias: 0.04141868591091031}
      swing_knee: {phi_k_sw: 0.11572630572468764, dphi_k_sw: -0.01095323021218389, bias: -0.1396225560122822}
      stance_ankle: {phi_b: -0.04690011642593419, phi_k_st: 0.022516744470524402, phi_a_st: 0.04019903692034204, phi_a_sw: 0.09438378070693443, dphi_t_st: -0.05316042359391854, dphi_il: -0.046408689286345596, dphi_k_st: 0.03375281981714179, dphi_a_st: 0.023193807732686252, dphi_a_sw: 0.013862802613930681, bias: -0.5477355703630544}
      swing_ankle: {phi_a_sw: -0.06024967142181844, dphi_a_sw: -0.038723491512223235, bias: 0.07660386084255588}
      hip_adduction: {phi_a_st: 0.10349778753451719, dphi_a_st: -0.06087529348714378, phi_roll: 0.017156642398907088, phi_yaw: -0.10351880949601143, phi_add: 0.1445435196991152, dphi_roll: 0.1381569912217727, dphi_yaw: 0.015322720185976389, dphi_add: -0.08767165915639746, bias: 0.17090577345373048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9526629022166385, inter_leg: 1.0658968322247966, stance_knee: 0.9706231484907869, swing_knee: 0.9218922657349736, stance_ankle: 1.039392081340101, swing_ankle: 1.0195498434091868, hip_adduction: 1.023617614227266}
    pd_gains:
      upper_body: {kp: 36.892788764965886, kd: 1.0759995792591823}
      inter_leg: {kp: 28.046080431055874, kd: 0.1888711095439227}
      stance_knee: {kp: 39.5847259863344, kd: 1.2954351903080172}
      swing_knee: {kp: 2.7284064357720887, kd: 0.10536265048670032}
      stance_ankle: {kp: 34.45272793435759, kd: 0.3913708955696117}
      swing_ankle: {kp: 6.782881450152039, kd: 0.41819748674541796}
      hip_adduction: {kp: 15.560249457875551, kd: 1.0475056332713146}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06237249285287137, phi_a_st: -0.19238329220237346, dphi_b: -0.015519784446090049, dphi_k_st: 0.06122920363886404, dphi_k_sw: -0.036017407859316695, dphi_a_st: -0.008035948649702316, bias: -0.44462261705343475}
      inter_leg: {phi_t_st: -0.06018032622734823, phi_il: -0.005891608684013497, phi_k_st: 0.05488620990584467, phi_k_sw: -0.13504848853746254, phi_a_st: 0.03744822160707698, dphi_il: -0.13201694751107024, bias: 0.47604224439018844}
      stance_knee: {phi_k_st: 0.03640400921477662, dphi_k_st: 0.10119593667785381, bias: 0.0690165234330336}
      swing_knee: {phi_k_sw: 0.10151994753932451, dphi_k_sw: -0.015283658495957125, bias: -0.13438799568524404}
      stance_ankle: {phi_b: -0.050910853035470216, phi_k_st: 0.009976645666662301, phi_a_st: 0.04128530367964545, phi_a_sw: 0.0923833697217049, dphi_t_st: -0.05996465720986592, dphi_il: -0.037076166025067615, dphi_k_st: -0.011206292289448406, dphi_a_st: 0.02690837186346997, dphi_a_sw: 0.007659029553960717, bias: -0.5476300349479368}
      swing_ankle: {phi_a_sw: -0.04757884513995354, dphi_a_sw: -0.04738916418104778, bias: 0.07112929250667407}
      hip_adduction: {phi_a_st: 0.10406818959903803, dphi_a_st: -0.04509050121917854, phi_roll: 0.02770465255259808, phi_yaw: -0.10122064198547343, phi_add: 0.13098641284964269, dphi_roll: 0.1341286412058229, dphi_yaw: 0.021489972784675963, dphi_add: -0.10219866876597657, bias: 0.1836607005946162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518857271865699, inter_leg: 1.0154450341629464, stance_knee: 0.9548863577200853, swing_knee: 0.8350475587255373, stance_ankle: 1.0430998279937669, swing_ankle: 1.0316708072574623, hip_adduction: 1.007003215914742}
    pd_gains:
      upper_body: {kp: 36.872920720907594, kd: 1.086893674291688}
      inter_leg: {kp: 28.05446956187113, kd: 0.20865787446168643}
      stance_knee: {kp: 39.584547116234, kd: 1.2989392586301252}
      swing_knee: {kp: 2.7300135470038747, kd: 0.11411114430939262}
      stance_ankle: {kp: 34.43143913557903, kd: 0.386694779594488}
      swing_ankle: {kp: 6.805785240529972, kd: 0.3947851883315466}
      hip_adduction: {kp: 15.547761161347479, kd: 1.0496115085185405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06526186455474024, phi_a_st: -0.18130007548240684, dphi_b: -0.029925330369653714, dphi_k_st: 0.08533803277564025, dphi_k_sw: -0.03246481120287355, dphi_a_st: -0.02171618326392641, bias: -0.46563333131327694}
      inter_leg: {phi_t_st: -0.053447411697353495, phi_il: -0.03003736647112143, phi_k_st: 0.04915901134536721, phi_k_sw: -0.15615550379119722, phi_a_st: 0.0380400763414899, dphi_il: -0.12677081587313602, bias: 0.4640415387983086}
      stance_knee: {phi_k_st: 0.028746394805047995, dphi_k_st: 0.10850052674772609, bias: 0.06434070917898645}
      swing_knee: {phi_k_sw: 0.08986088785945037, dphi_k_sw: -0.0022733477656126854, bias: -0.14598375129175292}
      stance_ankle: {phi_b: -0.042305639891548466, phi_k_st: 0.01775008435163354, phi_a_st: 0.030865196334557116, phi_a_sw: 0.11444864920953894, dphi_t_st: -0.04817040825250404, dphi_il: -0.03649801111627344, dphi_k_st: 0.010427049978774559, dphi_a_st: 0.007317065851627112, dphi_a_sw: 0.003532010797683746, bias: -0.5314627879340438}
      swing_ankle: {phi_a_sw: -0.06476959993106908, dphi_a_sw: -0.05433833695872762, bias: 0.082092329112364}
      hip_adduction: {phi_a_st: 0.13086191307792916, dphi_a_st: -0.0542102491812532, phi_roll: 0.02257853773720953, phi_yaw: -0.09618783265135399, phi_add: 0.12650400351944796, dphi_roll: 0.14588208792927274, dphi_yaw: 0.011414793384737512, dphi_add: -0.0626325254177788, bias: 0.17581254718634134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262908815542552, inter_leg: 0.9928593944417754, stance_knee: 0.981075459601289, swing_knee: 0.8268249614585598, stance_ankle: 1.0164076542196132, swing_ankle: 1.0208230916660086, hip_adduction: 1.0259931083983829}
    pd_gains:
      upper_body: {kp: 36.918934283606895, kd: 1.1217309881624666}
      inter_leg: {kp: 28.077727841644094, kd: 0.2027901074851314}
      stance_knee: {kp: 39.61931917818926, kd: 1.2956177750733058}
      swing_knee: {kp: 2.75175202115413, kd: 0.14304322455725776}
      stance_ankle: {kp: 34.424464317766116, kd: 0.39903083650015314}
      swing_ankle: {kp: 6.783650548073609, kd: 0.42720057950601303}
      hip_adduction: {kp: 15.538657605134157, kd: 0.9978096251734551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06396724128335364, phi_a_st: -0.20276494293457192, dphi_b: -0.018276372968876978, dphi_k_st: 0.0618825428114535, dphi_k_sw: -0.0072695494193305305, dphi_a_st: -0.002502100214300154, bias: -0.4650856470587392}
      inter_leg: {phi_t_st: -0.04913623825166242, phi_il: -0.023162898725311503, phi_k_st: 0.0359574996604549, phi_k_sw: -0.13422232146630236, phi_a_st: 0.01825964417703073, dphi_il: -0.13384632070030913, bias: 0.48219550769751474}
      stance_knee: {phi_k_st: 0.023785214352156612, dphi_k_st: 0.09864390547240953, bias: 0.04768603506881638}
      swing_knee: {phi_k_sw: 0.09660024048524186, dphi_k_sw: 0.004973572490617277, bias: -0.13978035181984894}
      stance_ankle: {phi_b: -0.02290639289266331, phi_k_st: 0.030726722698012437, phi_a_st: 0.04754060582023729, phi_a_sw: 0.09110275796364874, dphi_t_st: -0.06541424912592711, dphi_il: -0.05074758581222316, dphi_k_st: 0.03269858379256308, dphi_a_st: 0.003289230107011363, dphi_a_sw: 0.010527153886179039, bias: -0.5618412411839292}
      swing_ankle: {phi_a_sw: -0.07468513354053385, dphi_a_sw: -0.05311729433216068, bias: 0.0658455415837354}
      hip_adduction: {phi_a_st: 0.12953928122491082, dphi_a_st: -0.03990561704532527, phi_roll: 0.060683526467783896, phi_yaw: -0.09800165431786134, phi_add: 0.15408443781364156, dphi_roll: 0.1440493603452135, dphi_yaw: 0.08370703943412548, dphi_add: -0.102597074854348, bias: 0.1607213943415382}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9182740967568244, inter_leg: 1.0098113064282146, stance_knee: 0.9722712004206933, swing_knee: 0.8280159754863438, stance_ankle: 1.0046037213600303, swing_ankle: 1.0394438953361236, hip_adduction: 1.0157656620560904}
    pd_gains:
      upper_body: {kp: 36.89113392218697, kd: 1.1019076979968014}
      inter_leg: {kp: 28.04974916449101, kd: 0.2026397726639953}
      stance_knee: {kp: 39.58386860893693, kd: 1.3014373601646785}
      swing_knee: {kp: 2.7496353371296633, kd: 0.11112391592510343}
      stance_ankle: {kp: 34.44147506458135, kd: 0.39484332883122775}
      swing_ankle: {kp: 6.78688787805102, kd: 0.41945105710432107}
      hip_adduction: {kp: 15.569282149452134, kd: 1.0340845626611106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048181806596162426, phi_a_st: -0.16293592026570208, dphi_b: -0.031815999931058984, dphi_k_st: 0.0689811605114549, dphi_k_sw: -0.012705633396179746, dphi_a_st: 0.0027978824639211127, bias: -0.45084830511341367}
      inter_leg: {phi_t_st: -0.04781483521892827, phi_il: -0.004381195502756681, phi_k_st: 0.0322306390683614, phi_k_sw: -0.14330825812542228, phi_a_st: 0.0285954852205604, dphi_il: -0.14683261468507125, bias: 0.5045207194723724}
      stance_knee: {phi_k_st: 0.041471526125556324, dphi_k_st: 0.09854873443056021, bias: 0.07048016111233464}
      swing_knee: {phi_k_sw: 0.08910744252842637, dphi_k_sw: -0.018395863334681906, bias: -0.1284652602039034}
      stance_ankle: {phi_b: -0.035964589671518915, phi_k_st: 0.031208605263246175, phi_a_st: 0.0574224719962037, phi_a_sw: 0.10688661827169199, dphi_t_st: -0.05815454128031041, dphi_il: -0.010580309154514652, dphi_k_st: 0.030515331969982032, dphi_a_st: 0.025074062697315793, dphi_a_sw: 0.00940707781937437, bias: -0.5647926762347344}
      swing_ankle: {phi_a_sw: -0.05906803428345579, dphi_a_sw: -0.05575772137773605, bias: 0.06462762746290271}
      hip_adduction: {phi_a_st: 0.13380048921652826, dphi_a_st: -0.056706105785763336, phi_roll: 0.03252853793979035, phi_yaw: -0.0894269535088007, phi_add: 0.11583936590359861, dphi_roll: 0.14305917342188923, dphi_yaw: 0.028315032994744558, dphi_add: -0.04382751660619089, bias: 0.18216266059797545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.020371692188608, stance_knee: 0.9746836034015604, swing_knee: 0.9398705541526521, stance_ankle: 1.031522924573713, swing_ankle: 1.0338047283936116, hip_adduction: 1.0190694114462406}
    pd_gains:
      upper_body: {kp: 36.88844209157425, kd: 1.090688690012453}
      inter_leg: {kp: 28.07219323427274, kd: 0.21930577941084492}
      stance_knee: {kp: 39.63020310470901, kd: 1.2964099636874784}
      swing_knee: {kp: 2.7297804272216326, kd: 0.11765521146154174}
      stance_ankle: {kp: 34.43186246667059, kd: 0.3926386375450168}
      swing_ankle: {kp: 6.799763019865247, kd: 0.4287646373758261}
      hip_adduction: {kp: 15.557470396361335, kd: 1.0314899970584777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055493513551576924, phi_a_st: -0.16037750375625487, dphi_b: -0.02870929619501772, dphi_k_st: 0.08187657777106165, dphi_k_sw: -0.01771536850440945, dphi_a_st: -0.0188274966360215, bias: -0.45936796991842116}
      inter_leg: {phi_t_st: -0.04814999879133876, phi_il: -0.01571181468586383, phi_k_st: 0.05577447690786746, phi_k_sw: -0.13288151388762753, phi_a_st: 0.046045680467705005, dphi_il: -0.13367002588583016, bias: 0.4727820807652767}
      stance_knee: {phi_k_st: 0.022658918454518832, dphi_k_st: 0.09073815282864511, bias: 0.06339143240936115}
      swing_knee: {phi_k_sw: 0.10718236070525083, dphi_k_sw: -0.0004109514124626609, bias: -0.1418251639730722}
      stance_ankle: {phi_b: -0.037933682092350894, phi_k_st: 0.021189310360559516, phi_a_st: 0.0659389116495462, phi_a_sw: 0.10681756492933245, dphi_t_st: -0.05316824229882344, dphi_il: -0.03191618682905736, dphi_k_st: 0.0010976741855489944, dphi_a_st: 0.028816640988238492, dphi_a_sw: -0.004657798240444008, bias: -0.5356323860516312}
      swing_ankle: {phi_a_sw: -0.034541577731964805, dphi_a_sw: -0.05502637021350955, bias: 0.06426822077234881}
      hip_adduction: {phi_a_st: 0.14055780486712344, dphi_a_st: -0.05732396899337453, phi_roll: 0.029549971158987894, phi_yaw: -0.11041466526140703, phi_add: 0.14524245813964157, dphi_roll: 0.1458146312693037, dphi_yaw: 0.05860021812666744, dphi_add: -0.0644007354843706, bias: 0.1755630056023119}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9131125332327295, inter_leg: 1.0173893008863222, stance_knee: 0.976287105691757, swing_knee: 0.8127419572948664, stance_ankle: 1.0171728509834372, swing_ankle: 1.0141004688331519, hip_adduction: 1.0097986215991697}
    pd_gains:
      upper_body: {kp: 36.87523973541542, kd: 1.1014949089077473}
      inter_leg: {kp: 28.056610900619784, kd: 0.21292494535517}
      stance_knee: {kp: 39.641881683739584, kd: 1.3227590775006381}
      swing_knee: {kp: 2.7250894980567293, kd: 0.12364380371559824}
      stance_ankle: {kp: 34.415660895987116, kd: 0.37560249348332525}
      swing_ankle: {kp: 6.783214171794415, kd: 0.4563540430843595}
      hip_adduction: {kp: 15.58476791050219, kd: 1.0435412296555606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05109409768071946, phi_a_st: -0.2096898377914036, dphi_b: -0.04745848235600049, dphi_k_st: 0.04660187592642753, dphi_k_sw: -0.004442202677809936, dphi_a_st: 0.03143887252277375, bias: -0.453839118432972}
      inter_leg: {phi_t_st: -0.07359665886485277, phi_il: -0.03853284898158145, phi_k_st: 0.046422246815498065, phi_k_sw: -0.10411763589364681, phi_a_st: 0.022416441108986572, dphi_il: -0.13591939516907212, bias: 0.4923301107790287}
      stance_knee: {phi_k_st: 0.05842084295956277, dphi_k_st: 0.11160352039565392, bias: 0.04991408343992903}
      swing_knee: {phi_k_sw: 0.08971303409752801, dphi_k_sw: -0.03588882861866512, bias: -0.13958619093700902}
      stance_ankle: {phi_b: -0.015564259487215881, phi_k_st: 0.028958070606605307, phi_a_st: 0.03442695187816359, phi_a_sw: 0.11065347565824014, dphi_t_st: -0.0419967647930078, dphi_il: -0.04529307922999461, dphi_k_st: 0.004355100946152993, dphi_a_st: 0.0014039694689110494, dphi_a_sw: -0.007132685432396071, bias: -0.5476926733071138}
      swing_ankle: {phi_a_sw: -0.044171744728380834, dphi_a_sw: -0.07431348504757328, bias: 0.0753528338984405}
      hip_adduction: {phi_a_st: 0.11546573821359446, dphi_a_st: -0.06274793375984017, phi_roll: 0.030475657439895193, phi_yaw: -0.12287067482716475, phi_add: 0.13466348863929456, dphi_roll: 0.10371408886758952, dphi_yaw: 0.028484114141020426, dphi_add: -0.0946771475007792, bias: 0.20377386265051023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115844970201396, inter_leg: 1.0111590718431656, stance_knee: 0.9536781823288555, swing_knee: 0.8296217113279216, stance_ankle: 1.0127011276492324, swing_ankle: 1.0383669550849708, hip_adduction: 1.0014234001819478}
    pd_gains:
      upper_body: {kp: 36.898405865900166, kd: 1.109286187830258}
      inter_leg: {kp: 28.062933040917105, kd: 0.19589976750367086}
      stance_knee: {kp: 39.58822482595231, kd: 1.2946959618769531}
      swing_knee: {kp: 2.7427145068770282, kd: 0.10767034382428353}
      stance_ankle: {kp: 34.434455044565105, kd: 0.3905144051771752}
      swing_ankle: {kp: 6.78485705181012, kd: 0.4487445276937747}
      hip_adduction: {kp: 15.553551476521271, kd: 1.0248117882701773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04426582987621968, phi_a_st: -0.19762423661257467, dphi_b: -0.028182917088096775, dphi_k_st: 0.07168396617096982, dphi_k_sw: -0.003861879335646635, dphi_a_st: 0.002110156357724111, bias: -0.4469825660117951}
      inter_leg: {phi_t_st: -0.04102560690308901, phi_il: -0.0384160575582033, phi_k_st: 0.02433099319707314, phi_k_sw: -0.1428643163973276, phi_a_st: 0.00988870918833001, dphi_il: -0.14084264144498596, bias: 0.5116213904230373}
      stance_knee: {phi_k_st: 0.03111831358297798, dphi_k_st: 0.0916234127701785, bias: 0.047894407396664965}
      swing_knee: {phi_k_sw: 0.09561989147895565, dphi_k_sw: -0.017834972107449963, bias: -0.13193626238346876}
      stance_ankle: {phi_b: -0.061263399030267875, phi_k_st: 0.018400490029995577, phi_a_st: 0.05405328406543144, phi_a_sw: 0.0943059910144852, dphi_t_st: -0.05666367275793005, dphi_il: -0.0009862653634130896, dphi_k_st: 0.021226398083399375, dphi_a_st: 0.009160630676909398, dphi_a_sw: 0.004706486366956499, bias: -0.5522470875289973}
      swing_ankle: {phi_a_sw: -0.06590968880414912, dphi_a_sw: -0.05686238137286149, bias: 0.05355388981673935}
      hip_adduction: {phi_a_st: 0.09560806958137388, dphi_a_st: -0.06314502441922287, phi_roll: 0.01906958819529645, phi_yaw: -0.10232881209583991, phi_add: 0.1233492069076636, dphi_roll: 0.14472650359531086, dphi_yaw: 0.06458680689791998, dphi_add: -0.047620041320220956, bias: 0.18417378918782826}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9930124481621464, inter_leg: 1.0173651720962897, stance_knee: 0.9724531328353103, swing_knee: 0.8325477410623142, stance_ankle: 1.0248335373244661, swing_ankle: 1.0292714949396327, hip_adduction: 1.0063641780578072}
    pd_gains:
      upper_body: {kp: 36.87825248918366, kd: 1.1106574410644012}
      inter_leg: {kp: 28.064378033560324, kd: 0.21396936152736276}
      stance_knee: {kp: 39.62503375259556, kd: 1.3000076199532506}
      swing_knee: {kp: 2.758968138279798, kd: 0.11612617506677181}
      stance_ankle: {kp: 34.4477155936935, kd: 0.40099603949372004}
      swing_ankle: {kp: 6.7908912443297975, kd: 0.4462795578267216}
      hip_adduction: {kp: 15.55125165232026, kd: 1.0453933925096413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07417937293568619, phi_a_st: -0.18183155562329056, dphi_b: -0.04434365200846737, dphi_k_st: 0.06920188727337392, dphi_k_sw: -0.027647114651319596, dphi_a_st: -0.01115940460165352, bias: -0.4485974622991612}
      inter_leg: {phi_t_st: -0.04613448107751833, phi_il: -0.01883645073199423, phi_k_st: 0.04760722719428609, phi_k_sw: -0.14887062563359924, phi_a_st: 0.018617087285931574, dphi_il: -0.12830757493431008, bias: 0.47418132802617385}
      stance_knee: {phi_k_st: 0.022036890294872012, dphi_k_st: 0.11335899594588401, bias: 0.0645461513201252}
      swing_knee: {phi_k_sw: 0.06612303465540824, dphi_k_sw: -0.005417919006561022, bias: -0.14552205805955584}
      stance_ankle: {phi_b: -0.022222596112543156, phi_k_st: 0.021536091951081807, phi_a_st: 0.030614022676122052, phi_a_sw: 0.10689445608019062, dphi_t_st: -0.06334301857268738, dphi_il: -0.03200326264907432, dphi_k_st: 0.0006447837650633073, dphi_a_st: 0.008319191971612037, dphi_a_sw: -0.010907063450823982, bias: -0.5419188289866852}
      swing_ankle: {phi_a_sw: -0.06534552517836749, dphi_a_sw: -0.052428800480778456, bias: 0.04126525825613471}
      hip_adduction: {phi_a_st: 0.09920429443349676, dphi_a_st: -0.07357219028614248, phi_roll: 0.028739321404450333, phi_yaw: -0.1032977655297896, phi_add: 0.15255268318671705, dphi_roll: 0.13574098553942546, dphi_yaw: 0.06605363924320937, dphi_add: -0.05294144049021056, bias: 0.19182561133990841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9079614568407874, inter_leg: 1.0469218585347546, stance_knee: 0.9626141406757983, swing_knee: 0.8369682683732919, stance_ankle: 1.025138697337058, swing_ankle: 1.0313942187374372, hip_adduction: 1.0053037806493066}
    pd_gains:
      upper_body: {kp: 36.91625848757103, kd: 1.1279638289503202}
      inter_leg: {kp: 28.05305417222249, kd: 0.1974265042913929}
      stance_knee: {kp: 39.59280076366008, kd: 1.2777410845314903}
      swing_knee: {kp: 2.7512888941557274, kd: 0.14770431927968306}
      stance_ankle: {kp: 34.422202833603215, kd: 0.4008033644745835}
      swing_ankle: {kp: 6.774779298224462, kd: 0.4322439616466429}
      hip_adduction: {kp: 15.536526714460937, kd: 0.9898630753824067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07296701672351702, phi_a_st: -0.19848678865316943, dphi_b: -0.017941571740834, dphi_k_st: 0.054786090050599846, dphi_k_sw: 0.005680334009124451, dphi_a_st: 0.004659363801525967, bias: -0.46470389137374485}
      inter_leg: {phi_t_st: -0.0634479323282317, phi_il: -0.016345777310131506, phi_k_st: 0.04186069816467437, phi_k_sw: -0.14413779405933738, phi_a_st: 0.02557508020432781, dphi_il: -0.13831290173246635, bias: 0.5215910302466039}
      stance_knee: {phi_k_st: 0.01310442102112981, dphi_k_st: 0.12620694960096196, bias: 0.06239337933675704}
      swing_knee: {phi_k_sw: 0.09830633567801807, dphi_k_sw: -0.003952650134428096, bias: -0.12071530682678051}
      stance_ankle: {phi_b: -0.0382382567937227, phi_k_st: 0.035534294069992735, phi_a_st: 0.041177483606747035, phi_a_sw: 0.10385850055488396, dphi_t_st: -0.050956425115486786, dphi_il: -0.03793850109027174, dphi_k_st: -0.00684209476792758, dphi_a_st: 0.020368042630254317, dphi_a_sw: 0.011314488969819597, bias: -0.5501159578657739}
      swing_ankle: {phi_a_sw: -0.08818931896019333, dphi_a_sw: -0.06270133691687453, bias: 0.056209354368563016}
      hip_adduction: {phi_a_st: 0.13701358644751974, dphi_a_st: -0.045962322468825374, phi_roll: 0.01213519952123871, phi_yaw: -0.0959397968059106, phi_add: 0.12725074680413706, dphi_roll: 0.15141080822171915, dphi_yaw: 0.07645282842014384, dphi_add: -0.08711260382617568, bias: 0.16441475115236417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0057310941725164, inter_leg: 1.010265545412119, stance_knee: 0.9579953940632017, swing_knee: 0.8343368840534867, stance_ankle: 1.0315129839234523, swing_ankle: 1.020244680370337, hip_adduction: 0.9935036034878437}
    pd_gains:
      upper_body: {kp: 36.87050435867541, kd: 1.122556629945385}
      inter_leg: {kp: 28.069723633054267, kd: 0.2151384942410034}
      stance_knee: {kp: 39.62177283850032, kd: 1.319210489490016}
      swing_knee: {kp: 2.7459585166223435, kd: 0.14401780849428422}
      stance_ankle: {kp: 34.41888198020749, kd: 0.397523483729662}
      swing_ankle: {kp: 6.7917298799843335, kd: 0.40881838222720135}
      hip_adduction: {kp: 15.532273560457634, kd: 1.041076828593542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060761461869619754, phi_a_st: -0.1969013699809634, dphi_b: -0.030192048471741284, dphi_k_st: 0.04828669719345193, dphi_k_sw: -0.03308320466193968, dphi_a_st: -0.003126647479906569, bias: -0.460632666419051}
      inter_leg: {phi_t_st: -0.04851530986743585, phi_il: -0.010229606541162183, phi_k_st: 0.04364919101482913, phi_k_sw: -0.1468456951825714, phi_a_st: 0.05990764737361686, dphi_il: -0.13770108996505773, bias: 0.48976275743828857}
      stance_knee: {phi_k_st: 0.02373067106895883, dphi_k_st: 0.11394591297061153, bias: 0.047648806252400915}
      swing_knee: {phi_k_sw: 0.09984659032099716, dphi_k_sw: -0.00505788229552172, bias: -0.12492691000450427}
      stance_ankle: {phi_b: -0.04492417830209189, phi_k_st: 0.029059978649413783, phi_a_st: 0.032226512120295, phi_a_sw: 0.10340266679304459, dphi_t_st: -0.05252618586437425, dphi_il: -0.04230231547204307, dphi_k_st: 0.056493682535271, dphi_a_st: 0.013236221569502469, dphi_a_sw: -0.007944490690906839, bias: -0.5337416027045505}
      swing_ankle: {phi_a_sw: -0.08799748649108054, dphi_a_sw: -0.0685365109211753, bias: 0.05274424961004021}
      hip_adduction: {phi_a_st: 0.10181761965231899, dphi_a_st: -0.05210435855951035, phi_roll: 0.011562473237204031, phi_yaw: -0.10745118554966566, phi_add: 0.1261523294986928, dphi_roll: 0.13070503473927766, dphi_yaw: 0.0646083703154825, dphi_add: -0.05395750679423785, bias: 0.16852383585966974}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9212341514402718, inter_leg: 1.0083415638297675, stance_knee: 0.9578222026460587, swing_knee: 0.8319799680068604, stance_ankle: 1.0190501556840579, swing_ankle: 1.036820167583135, hip_adduction: 1.0017125728261167}
    pd_gains:
      upper_body: {kp: 36.90584936134137, kd: 1.1107649045232537}
      inter_leg: {kp: 28.06838247085599, kd: 0.1872384228785349}
      stance_knee: {kp: 39.6319338929562, kd: 1.296473333873488}
      swing_knee: {kp: 2.7504423616632576, kd: 0.14622569374364006}
      stance_ankle: {kp: 34.44270134407666, kd: 0.40835088681626364}
      swing_ankle: {kp: 6.791416821751155, kd: 0.4032171390982791}
      hip_adduction: {kp: 15.556216868469702, kd: 1.0457145331153066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05732136915467754, phi_a_st: -0.16904280742883618, dphi_b: -0.032689611939483804, dphi_k_st: 0.05375702849250321, dphi_k_sw: -0.022067558786203027, dphi_a_st: 0.02359543719289191, bias: -0.44333842719518624}
      inter_leg: {phi_t_st: -0.05332994261313649, phi_il: -0.021572616981538936, phi_k_st: 0.04280909382653885, phi_k_sw: -0.1372424544957129, phi_a_st: 0.01008026654558259, dphi_il: -0.13640082067425746, bias: 0.4777045877278408}
      stance_knee: {phi_k_st: 0.011610121040789016, dphi_k_st: 0.11329412304407928, bias: 0.069810686651675}
      swing_knee: {phi_k_sw: 0.09215570816648747, dphi_k_sw: -0.0036598966033057744, bias: -0.1460838089597986}
      stance_ankle: {phi_b: -0.02040201550231687, phi_k_st: 0.021787649418998647, phi_a_st: 0.032334297582950824, phi_a_sw: 0.1130866718874938, dphi_t_st: -0.07233115071694714, dphi_il: -0.023644445575598545, dphi_k_st: 0.055440568991706414, dphi_a_st: 0.021529890890302918, dphi_a_sw: -0.01137978986472567, bias: -0.5473995261496621}
      swing_ankle: {phi_a_sw: -0.05815859517692519, dphi_a_sw: -0.05557720229045037, bias: 0.05098560371261281}
      hip_adduction: {phi_a_st: 0.10072351988689, dphi_a_st: -0.07372867709584109, phi_roll: 0.012421845736367992, phi_yaw: -0.10534848651324566, phi_add: 0.16183319837614185, dphi_roll: 0.14444456488459098, dphi_yaw: 0.06530672638255706, dphi_add: -0.07171036906221206, bias: 0.1738388016772006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9105022478921033, inter_leg: 1.0356106514315992, stance_knee: 0.9812758011486892, swing_knee: 0.8202067932594197, stance_ankle: 1.0186651034663743, swing_ankle: 1.0286627072329824, hip_adduction: 0.9935050086688803}
    pd_gains:
      upper_body: {kp: 36.87475079831983, kd: 1.1256701325280052}
      inter_leg: {kp: 28.05944760237208, kd: 0.1961357239075086}
      stance_knee: {kp: 39.61094836689839, kd: 1.3317748497394428}
      swing_knee: {kp: 2.753495018015225, kd: 0.1455404924804665}
      stance_ankle: {kp: 34.42382179948839, kd: 0.3746905641414568}
      swing_ankle: {kp: 6.721609080364704, kd: 0.4135661608536805}
      hip_adduction: {kp: 15.535591058649237, kd: 1.0057002345745818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0473221343931763, phi_a_st: -0.20623242956952875, dphi_b: -0.0190544778060193, dphi_k_st: 0.055220102658537114, dphi_k_sw: -0.035027422497013704, dphi_a_st: 0.0044265618009610205, bias: -0.4353709902813369}
      inter_leg: {phi_t_st: -0.059639919507007935, phi_il: -0.03940452344209993, phi_k_st: 0.05728246440738522, phi_k_sw: -0.10554255863973129, phi_a_st: 0.03794456964769472, dphi_il: -0.15771652679475562, bias: 0.49601868516538544}
      stance_knee: {phi_k_st: 0.007948287986801587, dphi_k_st: 0.11540105807192426, bias: 0.048565223159415825}
      swing_knee: {phi_k_sw: 0.09821629902188166, dphi_k_sw: -0.013447486613553201, bias: -0.14804128888847312}
      stance_ankle: {phi_b: -0.06877661639833957, phi_k_st: 0.028431541884227505, phi_a_st: 0.054387419010326316, phi_a_sw: 0.08702708561255407, dphi_t_st: -0.015326032085763676, dphi_il: -0.038988473920414796, dphi_k_st: -0.0010239637239529212, dphi_a_st: 0.012991194273960088, dphi_a_sw: -0.010130198720518567, bias: -0.5456382560814804}
      swing_ankle: {phi_a_sw: -0.0973188507593421, dphi_a_sw: -0.06301311553704324, bias: 0.0508517942411037}
      hip_adduction: {phi_a_st: 0.12109515737488254, dphi_a_st: -0.05858045621437282, phi_roll: 0.028434816956632247, phi_yaw: -0.12365374632340354, phi_add: 0.12896956289925385, dphi_roll: 0.13162607024970333, dphi_yaw: 0.07083222870188145, dphi_add: -0.10233630809786957, bias: 0.19703266576062495}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080175917071279, inter_leg: 1.0204432330179962, stance_knee: 0.9652050730726441, swing_knee: 0.817085506145607, stance_ankle: 1.0246682099873372, swing_ankle: 1.0187549181021018, hip_adduction: 1.012573678307721}
    pd_gains:
      upper_body: {kp: 36.92195423433146, kd: 1.0982195415652474}
      inter_leg: {kp: 28.05919306420086, kd: 0.21317548064350805}
      stance_knee: {kp: 39.59166708261986, kd: 1.2814792692819323}
      swing_knee: {kp: 2.7589718739484907, kd: 0.10035691929733699}
      stance_ankle: {kp: 34.42557170652054, kd: 0.39504893873827335}
      swing_ankle: {kp: 6.773668831925799, kd: 0.45369536469158384}
      hip_adduction: {kp: 15.572203439500539, kd: 1.0183003703182754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057024511865684205, phi_a_st: -0.19820693665660283, dphi_b: -0.030160571941918398, dphi_k_st: 0.03717437439918819, dphi_k_sw: 0.00682600183546521, dphi_a_st: 0.007558763892026973, bias: -0.43272456916396945}
      inter_leg: {phi_t_st: -0.03794825582857306, phi_il: -0.01504376882858029, phi_k_st: 0.045155125643641415, phi_k_sw: -0.14324341201259524, phi_a_st: 0.02895310375278359, dphi_il: -0.13609266865652153, bias: 0.46983737313977075}
      stance_knee: {phi_k_st: 0.011629034583359635, dphi_k_st: 0.10818964299612037, bias: 0.06901159247608084}
      swing_knee: {phi_k_sw: 0.09801137053199055, dphi_k_sw: -0.0272539220260368, bias: -0.1193898496395122}
      stance_ankle: {phi_b: -0.015325740265003334, phi_k_st: 0.026649455050880105, phi_a_st: 0.03587401884545014, phi_a_sw: 0.12552382237516727, dphi_t_st: -0.046438911262384516, dphi_il: -0.036875135297316904, dphi_k_st: -0.004629390725327543, dphi_a_st: 0.0003890072352384071, dphi_a_sw: 0.005838153253551156, bias: -0.5755942113546061}
      swing_ankle: {phi_a_sw: -0.0792378902119555, dphi_a_sw: -0.05913660578542903, bias: 0.05633763294922145}
      hip_adduction: {phi_a_st: 0.1309900607040653, dphi_a_st: -0.0540375613167418, phi_roll: 0.031430240383290356, phi_yaw: -0.1124264041955465, phi_add: 0.1328158104387726, dphi_roll: 0.15513819919709124, dphi_yaw: 0.06643839660260782, dphi_add: -0.0666759074432305, bias: 0.16678890278222977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9966633989792235, inter_leg: 1.0111157950590532, stance_knee: 0.9759046654599451, swing_knee: 0.8353101967735389, stance_ankle: 1.0291976306723936, swing_ankle: 1.0170053681049116, hip_adduction: 0.9952202104211256}
    pd_gains:
      upper_body: {kp: 36.868208445284445, kd: 1.094664013144236}
      inter_leg: {kp: 28.065155047834796, kd: 0.21218799402169056}
      stance_knee: {kp: 39.61615265366387, kd: 1.3149516883399348}
      swing_knee: {kp: 2.7498488555869844, kd: 0.11795817563194139}
      stance_ankle: {kp: 34.42563161458628, kd: 0.39909245873651217}
      swing_ankle: {kp: 6.793306999003099, kd: 0.4324924294499712}
      hip_adduction: {kp: 15.547766472500413, kd: 1.0320508514542237}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05765653509382567, phi_a_st: -0.17034023912440663, dphi_b: -0.03696167081095674, dphi_k_st: 0.06605003179201421, dphi_k_sw: -0.022780109714445825, dphi_a_st: -0.011420886459416836, bias: -0.4620776063653358}
      inter_leg: {phi_t_st: -0.06033227768185277, phi_il: -0.021325396480002794, phi_k_st: 0.050841319428619254, phi_k_sw: -0.1462713287785238, phi_a_st: 0.054637951823983705, dphi_il: -0.1418971606146064, bias: 0.4736192501316646}
      stance_knee: {phi_k_st: 0.025542283339218083, dphi_k_st: 0.09357244832485938, bias: 0.06324974719237772}
      swing_knee: {phi_k_sw: 0.06360637530284567, dphi_k_sw: -0.01414477663294084, bias: -0.1327559516735631}
      stance_ankle: {phi_b: -0.05556701977891629, phi_k_st: 0.017851445981973496, phi_a_st: 0.033263804035013736, phi_a_sw: 0.10918160196485083, dphi_t_st: -0.04497069012104464, dphi_il: -0.030731064817483934, dphi_k_st: -0.008763897134133284, dphi_a_st: -0.003784376397962786, dphi_a_sw: -0.009101687221654567, bias: -0.532175050653058}
      swing_ankle: {phi_a_sw: -0.05105044084459395, dphi_a_sw: -0.04082230673783762, bias: 0.05583988925768822}
      hip_adduction: {phi_a_st: 0.12346704234857059, dphi_a_st: -0.05452494610377003, phi_roll: 0.010675003681090166, phi_yaw: -0.1017121879346354, phi_add: 0.12781675484532165, dphi_roll: 0.13434036123212884, dphi_yaw: 0.07202451451566119, dphi_add: -0.047863849848991995, bias: 0.16823792898206472}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9069710019028424, inter_leg: 0.9932897992533838, stance_knee: 0.9602440175636704, swing_knee: 0.9453683711858621, stance_ankle: 1.0255934924295715, swing_ankle: 1.0239898135603975, hip_adduction: 0.9977167624676598}
    pd_gains:
      upper_body: {kp: 36.91116554166484, kd: 1.11418192914127}
      inter_leg: {kp: 28.0605557662222, kd: 0.17946620025621185}
      stance_knee: {kp: 39.62664884859866, kd: 1.3251930086854782}
      swing_knee: {kp: 2.7564464288354853, kd: 0.1337045463802179}
      stance_ankle: {kp: 34.44653403706893, kd: 0.4021121609572459}
      swing_ankle: {kp: 6.786661819684448, kd: 0.41051751080214427}
      hip_adduction: {kp: 15.562193260357853, kd: 1.0113534493126817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060849098493891925, phi_a_st: -0.2051920251368545, dphi_b: -0.028140029464903314, dphi_k_st: 0.05150733260354449, dphi_k_sw: -0.02529235946564611, dphi_a_st: -0.008010333217749787, bias: -0.4644514865797865}
      inter_leg: {phi_t_st: -0.06501503376310347, phi_il: -0.026929769265993848, phi_k_st: 0.0519446500285648, phi_k_sw: -0.13555377094491614, phi_a_st: 0.02595590219322101, dphi_il: -0.15824186729898693, bias: 0.4849619707360222}
      stance_knee: {phi_k_st: 0.014874864486206655, dphi_k_st: 0.0801947274076868, bias: 0.04780447741339063}
      swing_knee: {phi_k_sw: 0.09987227856956837, dphi_k_sw: -0.014589196018008267, bias: -0.12288159870877569}
      stance_ankle: {phi_b: -0.038444976031250286, phi_k_st: 0.036983500044392076, phi_a_st: 0.045888526699707194, phi_a_sw: 0.10516043070983679, dphi_t_st: -0.05245787911574913, dphi_il: -0.031222294808826982, dphi_k_st: 0.004691046492354795, dphi_a_st: 0.029574021270806005, dphi_a_sw: -0.013541704815305984, bias: -0.5601056652626624}
      swing_ankle: {phi_a_sw: -0.02521674020805349, dphi_a_sw: -0.07209626582054889, bias: 0.05155657300725486}
      hip_adduction: {phi_a_st: 0.13217205464316623, dphi_a_st: -0.0698359143947421, phi_roll: 0.040267874512278715, phi_yaw: -0.09722621096387309, phi_add: 0.13489556342439285, dphi_roll: 0.13688608916838202, dphi_yaw: 0.04558279711006428, dphi_add: -0.09022016586341114, bias: 0.18633022717140588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9075698625691929, inter_leg: 1.0173651720962897, stance_knee: 0.9736897431214679, swing_knee: 0.9530664289213349, stance_ankle: 1.0288600955022562, swing_ankle: 1.0292714949396327, hip_adduction: 1.0063641780578072}
    pd_gains:
      upper_body: {kp: 36.86379530233101, kd: 1.1106574410644012}
      inter_leg: {kp: 28.064378033560324, kd: 0.18601788548054984}
      stance_knee: {kp: 39.602338988003936, kd: 1.3132791054915096}
      swing_knee: {kp: 2.758968138279798, kd: 0.10974022404777165}
      stance_ankle: {kp: 34.433979116285855, kd: 0.40099603949372004}
      swing_ankle: {kp: 6.7908912443297975, kd: 0.4462795578267216}
      hip_adduction: {kp: 15.561369123332147, kd: 1.0412522839070069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07301219048432578, phi_a_st: -0.1940558327156998, dphi_b: -0.031366147986949124, dphi_k_st: 0.055259140707758406, dphi_k_sw: -0.022992685855750414, dphi_a_st: 0.008117113047146584, bias: -0.4485974622991612}
      inter_leg: {phi_t_st: -0.027111250450688212, phi_il: -0.009745420261170014, phi_k_st: 0.04846453966778692, phi_k_sw: -0.1121555216736921, phi_a_st: 0.022854098785269155, dphi_il: -0.12717067569733143, bias: 0.47120329710622316}
      stance_knee: {phi_k_st: 0.023732229871311062, dphi_k_st: 0.0906602054916717, bias: 0.07117801473571753}
      swing_knee: {phi_k_sw: 0.08834201385107264, dphi_k_sw: -0.005417919006561022, bias: -0.14285846751800477}
      stance_ankle: {phi_b: -0.022222596112543156, phi_k_st: 0.021536091951081807, phi_a_st: 0.036390622847432955, phi_a_sw: 0.1101497156129384, dphi_t_st: -0.065136791608226, dphi_il: -0.036581308177405, dphi_k_st: 0.000717524046381418, dphi_a_st: 0.016983140442959982, dphi_a_sw: -0.00836534933815285, bias: -0.5436138254771488}
      swing_ankle: {phi_a_sw: -0.06534552517836749, dphi_a_sw: -0.052428800480778456, bias: 0.07257045184172917}
      hip_adduction: {phi_a_st: 0.09920429443349676, dphi_a_st: -0.06929780782816984, phi_roll: 0.028739321404450333, phi_yaw: -0.1032977655297896, phi_add: 0.14121959663677075, dphi_roll: 0.1255776460430092, dphi_yaw: 0.01475957231008, dphi_add: -0.10322985442042049, bias: 0.19182561133990841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9120754254913684, inter_leg: 1.0102615173971246, stance_knee: 0.974669535239334, swing_knee: 0.8174607856424336, stance_ankle: 1.0344671503336622, swing_ankle: 1.0340703119881443, hip_adduction: 1.0228742845764887}
    pd_gains:
      upper_body: {kp: 36.88990488180515, kd: 1.0978534354441931}
      inter_leg: {kp: 28.07382950644742, kd: 0.20864274544090716}
      stance_knee: {kp: 39.62213006462212, kd: 1.303186747442683}
      swing_knee: {kp: 2.774512201533873, kd: 0.11748460410659346}
      stance_ankle: {kp: 34.44574381568371, kd: 0.4255825432924787}
      swing_ankle: {kp: 6.795506418475183, kd: 0.4290737099003861}
      hip_adduction: {kp: 15.560648031347466, kd: 1.0418566388569093}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06268623420220837, phi_a_st: -0.20074676911515615, dphi_b: -0.034041852922712675, dphi_k_st: 0.07875589664259051, dphi_k_sw: -0.008319726967923926, dphi_a_st: 0.0009336445974825372, bias: -0.45742829088359577}
      inter_leg: {phi_t_st: -0.0477306017617552, phi_il: -0.02121198285643903, phi_k_st: 0.04667089058701975, phi_k_sw: -0.10880151657476327, phi_a_st: 0.025107686365673565, dphi_il: -0.13040711387342155, bias: 0.47342150169245617}
      stance_knee: {phi_k_st: 0.022537891670113108, dphi_k_st: 0.08660179445384128, bias: 0.06276731365839174}
      swing_knee: {phi_k_sw: 0.062244172992425545, dphi_k_sw: -0.006110226280623735, bias: -0.15101778234746904}
      stance_ankle: {phi_b: -0.05015531196215429, phi_k_st: 0.011302596071119376, phi_a_st: 0.04962657300370641, phi_a_sw: 0.10386430954041218, dphi_t_st: -0.06382519055263192, dphi_il: -0.020425704540696192, dphi_k_st: 0.02888982441968659, dphi_a_st: 0.017499973095822324, dphi_a_sw: 0.009188421743580887, bias: -0.522875884347259}
      swing_ankle: {phi_a_sw: -0.05805944014232557, dphi_a_sw: -0.07822534822356055, bias: 0.08803273866851145}
      hip_adduction: {phi_a_st: 0.08313643407505568, dphi_a_st: -0.029679431287721283, phi_roll: 0.01801609749368636, phi_yaw: -0.09332028078437775, phi_add: 0.14017047334294921, dphi_roll: 0.12686079912487003, dphi_yaw: 0.04401137989410225, dphi_add: -0.09355748580566738, bias: 0.1601750973433948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9152570345688166, inter_leg: 1.0651823594838672, stance_knee: 0.9636248130632215, swing_knee: 0.8199609864794174, stance_ankle: 1.005221855859518, swing_ankle: 1.0274171094362048, hip_adduction: 1.006392232468985}
    pd_gains:
      upper_body: {kp: 36.90239954042746, kd: 1.1096016986966497}
      inter_leg: {kp: 28.059884882739016, kd: 0.1772972131060193}
      stance_knee: {kp: 39.62675959784345, kd: 1.3014579247872686}
      swing_knee: {kp: 2.7403998877753923, kd: 0.11023289171925783}
      stance_ankle: {kp: 34.42176379017279, kd: 0.4069647343291392}
      swing_ankle: {kp: 6.783024416611287, kd: 0.4413135605249683}
      hip_adduction: {kp: 15.55409222340068, kd: 1.0476983026986129}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04522557799464804, phi_a_st: -0.16215197227155667, dphi_b: -0.03244067773048199, dphi_k_st: 0.07577617135283271, dphi_k_sw: -0.017676203618536616, dphi_a_st: 0.030184001280662034, bias: -0.4537732035564206}
      inter_leg: {phi_t_st: -0.02215105078672492, phi_il: -0.004966892904249988, phi_k_st: 0.051758344066223344, phi_k_sw: -0.14909154933099533, phi_a_st: 0.028733953735968508, dphi_il: -0.1239406434464221, bias: 0.4782522938233266}
      stance_knee: {phi_k_st: 0.029046368302156105, dphi_k_st: 0.0944480526281658, bias: 0.07062297687504504}
      swing_knee: {phi_k_sw: 0.10172026872437043, dphi_k_sw: 0.00364154354640477, bias: -0.14783165642315854}
      stance_ankle: {phi_b: -0.024705954889967758, phi_k_st: 0.023854480000280554, phi_a_st: 0.029362001512683294, phi_a_sw: 0.10948391833866725, dphi_t_st: -0.06329281669737126, dphi_il: -0.0221297984860105, dphi_k_st: 0.03221200510236304, dphi_a_st: 0.02273399142316816, dphi_a_sw: 0.013011958561038607, bias: -0.536165458889296}
      swing_ankle: {phi_a_sw: -0.0593319679829186, dphi_a_sw: -0.06589497342688966, bias: 0.05371645215021348}
      hip_adduction: {phi_a_st: 0.13147093037602484, dphi_a_st: -0.05550722140541149, phi_roll: 0.033662866642512806, phi_yaw: -0.10070242971060925, phi_add: 0.15357760759856778, dphi_roll: 0.11812271689376364, dphi_yaw: 0.07031707958652615, dphi_add: -0.09592300778190635, bias: 0.19028946410906927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0118873095959993, inter_leg: 0.9806773378893926, stance_knee: 0.9614651786362187, swing_knee: 0.8313817510501117, stance_ankle: 1.0301859957262036, swing_ankle: 1.017607214873269, hip_adduction: 0.9943154527970894}
    pd_gains:
      upper_body: {kp: 36.88074866379676, kd: 1.1053898000021283}
      inter_leg: {kp: 28.06815978508711, kd: 0.19686184784783553}
      stance_knee: {kp: 39.6242159914833, kd: 1.337591914723551}
      swing_knee: {kp: 2.7534127423056245, kd: 0.14564583070961015}
      stance_ankle: {kp: 34.425508143374955, kd: 0.4020583754932511}
      swing_ankle: {kp: 6.789796607158289, kd: 0.41716639982333054}
      hip_adduction: {kp: 15.533631079975772, kd: 0.999378402799888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06630576883111268, phi_a_st: -0.1657749228882236, dphi_b: -0.03230065224951595, dphi_k_st: 0.07794410474474703, dphi_k_sw: -0.02998980005284515, dphi_a_st: -0.010421587903017303, bias: -0.4570114486315101}
      inter_leg: {phi_t_st: -0.04508997607411352, phi_il: -0.00038489008653800217, phi_k_st: 0.035851978874139184, phi_k_sw: -0.1460890719852866, phi_a_st: 0.03241339106158841, dphi_il: -0.12745817187133238, bias: 0.48239448711773536}
      stance_knee: {phi_k_st: 0.02466119426571311, dphi_k_st: 0.12408060069269641, bias: 0.060036222734049266}
      swing_knee: {phi_k_sw: 0.05883796439030745, dphi_k_sw: -0.0034907783712132554, bias: -0.1455853211949794}
      stance_ankle: {phi_b: -0.0282734910183356, phi_k_st: 0.021355838948720132, phi_a_st: 0.03493293321144245, phi_a_sw: 0.09943522928216848, dphi_t_st: -0.048224814687615206, dphi_il: -0.03373163718062146, dphi_k_st: 0.001345748831097387, dphi_a_st: 0.010734263825730783, dphi_a_sw: -0.0107023197584567, bias: -0.5572029410679238}
      swing_ankle: {phi_a_sw: -0.09552576968837251, dphi_a_sw: -0.05161348939959355, bias: 0.05253237865278263}
      hip_adduction: {phi_a_st: 0.09626438644797813, dphi_a_st: -0.044076672298299646, phi_roll: 0.019372867068674856, phi_yaw: -0.10779135133552817, phi_add: 0.12774555280846475, dphi_roll: 0.12532860445100102, dphi_yaw: 0.08255957309107764, dphi_add: -0.08682684051800328, bias: 0.15216794729110247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9167753602724671, inter_leg: 1.0237526661893546, stance_knee: 0.9813501405899658, swing_knee: 0.9289770266634608, stance_ankle: 1.0470824551693905, swing_ankle: 1.0171955065963363, hip_adduction: 1.020232109079117}
    pd_gains:
      upper_body: {kp: 36.924298024642546, kd: 1.08534722845829}
      inter_leg: {kp: 28.06254511314183, kd: 0.21704032565120082}
      stance_knee: {kp: 39.58928731538397, kd: 1.3223142791600537}
      swing_knee: {kp: 2.7297657325613236, kd: 0.1080925878386615}
      stance_ankle: {kp: 34.435622392138235, kd: 0.4019039474373148}
      swing_ankle: {kp: 6.784845727565526, kd: 0.40899698138845586}
      hip_adduction: {kp: 15.558090401447474, kd: 1.0355963019775238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06750786359342066, phi_a_st: -0.19134039057315455, dphi_b: -0.020428048755541744, dphi_k_st: 0.04582454812424762, dphi_k_sw: -0.01688678595844399, dphi_a_st: -0.004992207551424482, bias: -0.46131841906229115}
      inter_leg: {phi_t_st: -0.04166535140510256, phi_il: -0.011043155041916046, phi_k_st: 0.0407765488706809, phi_k_sw: -0.12833802457156812, phi_a_st: 0.0762203964398692, dphi_il: -0.14482087053617562, bias: 0.46865835598956485}
      stance_knee: {phi_k_st: 0.026011735802125402, dphi_k_st: 0.08903332636637382, bias: 0.04996877493164413}
      swing_knee: {phi_k_sw: 0.09994979604282814, dphi_k_sw: -0.017932428097431393, bias: -0.1240288058660592}
      stance_ankle: {phi_b: -0.0410154530189647, phi_k_st: 0.013845852673799399, phi_a_st: 0.06836916356331456, phi_a_sw: 0.10057028910203296, dphi_t_st: -0.041292350421347206, dphi_il: -0.04606488848626766, dphi_k_st: 0.003999072831627094, dphi_a_st: 0.03331866196445087, dphi_a_sw: 0.008372423648487731, bias: -0.5544788051658766}
      swing_ankle: {phi_a_sw: -0.027725976499445856, dphi_a_sw: -0.039565037745568486, bias: 0.07106079108299249}
      hip_adduction: {phi_a_st: 0.10395352958764052, dphi_a_st: -0.05667839200081173, phi_roll: 0.03403549716488194, phi_yaw: -0.08633374849363974, phi_add: 0.14206694853656976, dphi_roll: 0.12640578662842583, dphi_yaw: 0.01904802394351773, dphi_add: -0.10284929500392892, bias: 0.2058050997558568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9071945549310911, inter_leg: 1.019014345978324, stance_knee: 0.9708919592908769, swing_knee: 0.8313755722959002, stance_ankle: 1.018664192535449, swing_ankle: 1.0296414330503822, hip_adduction: 1.0074655997917912}
    pd_gains:
      upper_body: {kp: 36.88078694716773, kd: 1.1007036882658012}
      inter_leg: {kp: 28.073186581209736, kd: 0.17700856116793104}
      stance_knee: {kp: 39.621035602390585, kd: 1.3325245260591345}
      swing_knee: {kp: 2.7576794515036616, kd: 0.11233156909336775}
      stance_ankle: {kp: 34.41625346979882, kd: 0.3553837131841026}
      swing_ankle: {kp: 6.787683345676356, kd: 0.4130911613437745}
      hip_adduction: {kp: 15.584000785420482, kd: 1.036933473203176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042291489602226916, phi_a_st: -0.19396921591371916, dphi_b: -0.020528377998567895, dphi_k_st: 0.07488578651202335, dphi_k_sw: -0.019698811951392437, dphi_a_st: 0.018659036458382936, bias: -0.44926145445371807}
      inter_leg: {phi_t_st: -0.053768685580743984, phi_il: -0.029780324310744483, phi_k_st: 0.046136415358121075, phi_k_sw: -0.14057318629830406, phi_a_st: 0.053627589842031705, dphi_il: -0.13408269757202732, bias: 0.4926573631496368}
      stance_knee: {phi_k_st: 0.02850472453038481, dphi_k_st: 0.0935648762214116, bias: 0.06405297415531894}
      swing_knee: {phi_k_sw: 0.09558354826261051, dphi_k_sw: -0.017548324100767534, bias: -0.12530581059970955}
      stance_ankle: {phi_b: -0.0626995068404449, phi_k_st: 0.009118366210220887, phi_a_st: 0.07765264481818403, phi_a_sw: 0.08313013035064518, dphi_t_st: -0.05984830956399036, dphi_il: -0.03134903742814108, dphi_k_st: 0.0037290739794335163, dphi_a_st: 0.019919984309681203, dphi_a_sw: 0.0036119086385237673, bias: -0.5325885406124132}
      swing_ankle: {phi_a_sw: -0.04939893544834881, dphi_a_sw: -0.06792223890322034, bias: 0.04155525785014351}
      hip_adduction: {phi_a_st: 0.1228106052313339, dphi_a_st: -0.08059149660898554, phi_roll: 0.04178777397306653, phi_yaw: -0.1059857465803796, phi_add: 0.11140266657246334, dphi_roll: 0.13822370586667945, dphi_yaw: 0.031024599630529844, dphi_add: -0.09832767341954478, bias: 0.18538414914190762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9117616911963051, inter_leg: 1.05656102846853, stance_knee: 0.9737355639039071, swing_knee: 0.9419677269310961, stance_ankle: 0.996963158377583, swing_ankle: 1.0317373375454952, hip_adduction: 1.019686884107229}
    pd_gains:
      upper_body: {kp: 36.892142172331155, kd: 1.1087955499204638}
      inter_leg: {kp: 28.063709089736808, kd: 0.1806029941324318}
      stance_knee: {kp: 39.59836182951151, kd: 1.298328201644753}
      swing_knee: {kp: 2.726369052575998, kd: 0.1117428467963287}
      stance_ankle: {kp: 34.430821513305574, kd: 0.3966223064014847}
      swing_ankle: {kp: 6.7827184203403315, kd: 0.4151528042793865}
      hip_adduction: {kp: 15.553733955738082, kd: 1.0483649524094578}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06702402546111627, phi_a_st: -0.1963090158460442, dphi_b: -0.018403622732254103, dphi_k_st: 0.07802952880816869, dphi_k_sw: -0.01437146027550347, dphi_a_st: -0.0023787607257788547, bias: -0.4549058928623841}
      inter_leg: {phi_t_st: -0.035212790981053864, phi_il: 0.004297760550702089, phi_k_st: 0.06674733152710982, phi_k_sw: -0.10954902976045315, phi_a_st: 0.008618671649039502, dphi_il: -0.1178221338502823, bias: 0.46554550525830224}
      stance_knee: {phi_k_st: 0.034102709934693116, dphi_k_st: 0.08703537879711078, bias: 0.07066521583641822}
      swing_knee: {phi_k_sw: 0.08712347899962454, dphi_k_sw: -0.015789219832595923, bias: -0.12454651148830104}
      stance_ankle: {phi_b: -0.04463166601744134, phi_k_st: 0.015990150342321006, phi_a_st: 0.06263449242072851, phi_a_sw: 0.11068592898784041, dphi_t_st: -0.06008447183292103, dphi_il: -0.03912613821979297, dphi_k_st: 0.02711781667501723, dphi_a_st: 0.02896187437790319, dphi_a_sw: -0.006137710126705785, bias: -0.5272009377624316}
      swing_ankle: {phi_a_sw: -0.05834064363002922, dphi_a_sw: -0.06622694619309073, bias: 0.05847086866330868}
      hip_adduction: {phi_a_st: 0.07987430058421661, dphi_a_st: -0.07364855851232681, phi_roll: 0.03232866153998768, phi_yaw: -0.10942223014444231, phi_add: 0.16037485468379212, dphi_roll: 0.1255068770098784, dphi_yaw: -0.0010219188940430533, dphi_add: -0.10106478918544813, bias: 0.17856066029732529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9819248937740505, inter_leg: 1.0137727319625003, stance_knee: 0.96420487819612, swing_knee: 0.8449466196757714, stance_ankle: 1.0330936337404426, swing_ankle: 1.0307777651986427, hip_adduction: 1.0111921668660109}
    pd_gains:
      upper_body: {kp: 36.86758481782067, kd: 1.1014084012591288}
      inter_leg: {kp: 28.060903185025122, kd: 0.2124287580431072}
      stance_knee: {kp: 39.58792281069784, kd: 1.2845608350158393}
      swing_knee: {kp: 2.730473977311726, kd: 0.0986269349289841}
      stance_ankle: {kp: 34.43505172263596, kd: 0.3870285400980238}
      swing_ankle: {kp: 6.769080833996297, kd: 0.42687266806307816}
      hip_adduction: {kp: 15.556035932409596, kd: 1.0140419655964592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050117367897720644, phi_a_st: -0.18916307350954023, dphi_b: -0.031434693597350384, dphi_k_st: 0.07401478138279086, dphi_k_sw: 0.001770472911105928, dphi_a_st: 0.002925875349851916, bias: -0.4234064933098561}
      inter_leg: {phi_t_st: -0.05364055128318818, phi_il: -0.018508828895664558, phi_k_st: 0.037451245588732744, phi_k_sw: -0.13864053370287593, phi_a_st: 0.02815564415966905, dphi_il: -0.14262638713252007, bias: 0.47134318893943483}
      stance_knee: {phi_k_st: 0.0041740908627619176, dphi_k_st: 0.08543752729012981, bias: 0.07451504897479111}
      swing_knee: {phi_k_sw: 0.09741087113519585, dphi_k_sw: -0.003158640862216802, bias: -0.13819147814153546}
      stance_ankle: {phi_b: -0.04492461603697731, phi_k_st: 0.04805104438291842, phi_a_st: 0.023267042945539794, phi_a_sw: 0.12056200661555784, dphi_t_st: -0.05783792578685944, dphi_il: -0.03708558523090108, dphi_k_st: -0.008184478331451818, dphi_a_st: 0.024016638747660576, dphi_a_sw: 0.0011642420525475247, bias: -0.5290877690363154}
      swing_ankle: {phi_a_sw: -0.0790720376161423, dphi_a_sw: -0.03899307253035133, bias: 0.05652602706428946}
      hip_adduction: {phi_a_st: 0.14206130169956818, dphi_a_st: -0.05562452157857145, phi_roll: 0.011031153807041977, phi_yaw: -0.1152414748782754, phi_add: 0.12520655922154253, dphi_roll: 0.14609098800425835, dphi_yaw: 0.03221561952939895, dphi_add: -0.0625697786747278, bias: 0.1726244571553168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217816027942433, inter_leg: 0.9955322559234777, stance_knee: 0.9722712004206933, swing_knee: 0.8327547392922512, stance_ankle: 1.019913914375096, swing_ankle: 1.0394438953361236, hip_adduction: 1.0002377322738083}
    pd_gains:
      upper_body: {kp: 36.902633424895065, kd: 1.1019076979968014}
      inter_leg: {kp: 28.060082098381212, kd: 0.2026397726639953}
      stance_knee: {kp: 39.6229776490348, kd: 1.3234632390640217}
      swing_knee: {kp: 2.7496353371296633, kd: 0.1353148463195068}
      stance_ankle: {kp: 34.44883217819118, kd: 0.39370085102869956}
      swing_ankle: {kp: 6.78688787805102, kd: 0.4084389344529435}
      hip_adduction: {kp: 15.5529013890921, kd: 1.0340845626611106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054628539060126366, phi_a_st: -0.20215809564798926, dphi_b: -0.031815999931058984, dphi_k_st: 0.0689811605114549, dphi_k_sw: -0.012705633396179746, dphi_a_st: 0.006765960717607483, bias: -0.46773857896579657}
      inter_leg: {phi_t_st: -0.060859464392919685, phi_il: -0.024884283875596973, phi_k_st: 0.0322306390683614, phi_k_sw: -0.13514119900683016, phi_a_st: 0.03147707910913114, dphi_il: -0.14683261468507125, bias: 0.4805375812251028}
      stance_knee: {phi_k_st: 0.041471526125556324, dphi_k_st: 0.07395398686593882, bias: 0.054468353288334145}
      swing_knee: {phi_k_sw: 0.10721964720308524, dphi_k_sw: -0.018395863334681906, bias: -0.11611861662544333}
      stance_ankle: {phi_b: -0.02969273658324234, phi_k_st: 0.031208605263246175, phi_a_st: 0.046933676939981454, phi_a_sw: 0.10881628735377634, dphi_t_st: -0.04974255964862299, dphi_il: -0.010580309154514652, dphi_k_st: 0.013183777642389625, dphi_a_st: 0.007492318557393043, dphi_a_sw: 0.00940707781937437, bias: -0.5623512957381536}
      swing_ankle: {phi_a_sw: -0.06233027004466777, dphi_a_sw: -0.06774478524416355, bias: 0.05723768060786096}
      hip_adduction: {phi_a_st: 0.1389757056802708, dphi_a_st: -0.056706105785763336, phi_roll: 0.02078079778983363, phi_yaw: -0.10472197064598315, phi_add: 0.1333148072759481, dphi_roll: 0.13099051593816724, dphi_yaw: 0.032837348504532404, dphi_add: -0.09119751460863663, bias: 0.18216266059797545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928265087122867, inter_leg: 1.0370209509881279, stance_knee: 0.9733944333343041, swing_knee: 0.9491274833788006, stance_ankle: 1.0438726439890165, swing_ankle: 1.0263157341815683, hip_adduction: 1.0216142604117626}
    pd_gains:
      upper_body: {kp: 36.89319569668446, kd: 1.110959362661279}
      inter_leg: {kp: 28.09270340632627, kd: 0.1861039056299956}
      stance_knee: {kp: 39.59093506153241, kd: 1.3237928405067394}
      swing_knee: {kp: 2.7239358022941467, kd: 0.10714884565836784}
      stance_ankle: {kp: 34.42620425330966, kd: 0.3968651326313886}
      swing_ankle: {kp: 6.787514657885764, kd: 0.404052737578472}
      hip_adduction: {kp: 15.54985215724173, kd: 1.0391664566441323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06143802485290842, phi_a_st: -0.19344366561293105, dphi_b: -0.01189456634613186, dphi_k_st: 0.0610356799005586, dphi_k_sw: -0.009026219844699947, dphi_a_st: -0.001859866170418045, bias: -0.4502757180669248}
      inter_leg: {phi_t_st: -0.03325697161188925, phi_il: -0.026079649497877295, phi_k_st: 0.06637539011714562, phi_k_sw: -0.1002992879936429, phi_a_st: 0.017689234383611592, dphi_il: -0.1518086974698767, bias: 0.47090658999277935}
      stance_knee: {phi_k_st: 0.03307158184520358, dphi_k_st: 0.09612123505959567, bias: 0.07784936645537607}
      swing_knee: {phi_k_sw: 0.09858803559177848, dphi_k_sw: -0.004869738159789068, bias: -0.12520254932336408}
      stance_ankle: {phi_b: -0.023526828861995627, phi_k_st: 0.01697787629340309, phi_a_st: 0.046942912227301924, phi_a_sw: 0.10821533339789065, dphi_t_st: -0.040708364095777806, dphi_il: -0.042132618562790464, dphi_k_st: 0.0007485292489488619, dphi_a_st: 0.01891908261203215, dphi_a_sw: -0.001965725545423691, bias: -0.5341278307551178}
      swing_ankle: {phi_a_sw: -0.054801002342206494, dphi_a_sw: -0.07047921131614868, bias: 0.05642441390344479}
      hip_adduction: {phi_a_st: 0.0784986983018758, dphi_a_st: -0.07590363737820575, phi_roll: 0.040023265094535604, phi_yaw: -0.11056166062969416, phi_add: 0.1546137592327799, dphi_roll: 0.10872158316531895, dphi_yaw: 0.003216134142757742, dphi_add: -0.09998117623018211, bias: 0.20510444676247452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917712438483563, inter_leg: 1.0093745580447218, stance_knee: 0.9704946821731972, swing_knee: 0.8246535725136354, stance_ankle: 1.0351805242115006, swing_ankle: 1.0194879493144682, hip_adduction: 1.0152166092128445}
    pd_gains:
      upper_body: {kp: 36.89935147964775, kd: 1.110375396889346}
      inter_leg: {kp: 28.070172289106615, kd: 0.1947697787730697}
      stance_knee: {kp: 39.63706547482746, kd: 1.3042849918999726}
      swing_knee: {kp: 2.741442312280029, kd: 0.1506964843231865}
      stance_ankle: {kp: 34.42186998619805, kd: 0.39798476767090685}
      swing_ankle: {kp: 6.798809044107724, kd: 0.4196979795601361}
      hip_adduction: {kp: 15.539209355975482, kd: 1.0380531499519428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05731258938695732, phi_a_st: -0.20711570284055084, dphi_b: -0.03614752972781722, dphi_k_st: 0.08723705491307177, dphi_k_sw: -0.03239909587596374, dphi_a_st: -0.011261109695148293, bias: -0.45603366539997114}
      inter_leg: {phi_t_st: -0.0605376251403063, phi_il: -0.000466184173083586, phi_k_st: 0.03828801988731106, phi_k_sw: -0.14233904110245912, phi_a_st: 0.04740769540569666, dphi_il: -0.12645105532932122, bias: 0.4818096930056158}
      stance_knee: {phi_k_st: 0.01251505606493535, dphi_k_st: 0.08278975231218107, bias: 0.05494081388033069}
      swing_knee: {phi_k_sw: 0.05824792616304648, dphi_k_sw: 0.001372780117257633, bias: -0.12275359905286919}
      stance_ankle: {phi_b: -0.04986842672921434, phi_k_st: 0.03368151602421588, phi_a_st: 0.04677843701662262, phi_a_sw: 0.10473175298316101, dphi_t_st: -0.05467809952286123, dphi_il: -0.03350741948617655, dphi_k_st: -0.0035782816431773282, dphi_a_st: 0.014754004665785473, dphi_a_sw: 0.013535332675699696, bias: -0.5333140766731863}
      swing_ankle: {phi_a_sw: -0.08752653386442137, dphi_a_sw: -0.038758132773857285, bias: 0.05246631295501445}
      hip_adduction: {phi_a_st: 0.13040661987793528, dphi_a_st: -0.04127670249457458, phi_roll: 0.012697701286121939, phi_yaw: -0.08994871314847341, phi_add: 0.137215436905601, dphi_roll: 0.13646039530694754, dphi_yaw: 0.06786579948334762, dphi_add: -0.08306697552884022, bias: 0.1629208523926374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9182740967568244, inter_leg: 1.07650723170942, stance_knee: 0.9688765016796681, swing_knee: 0.8327547392922512, stance_ankle: 1.019913914375096, swing_ankle: 1.030941104776739, hip_adduction: 1.02459199461785}
    pd_gains:
      upper_body: {kp: 36.8934624336024, kd: 1.1019076979968014}
      inter_leg: {kp: 28.054537871514043, kd: 0.2026397726639953}
      stance_knee: {kp: 39.58386860893693, kd: 1.3245867809791412}
      swing_knee: {kp: 2.7496353371296633, kd: 0.10840751249357748}
      stance_ankle: {kp: 34.418976247215596, kd: 0.42072771332390196}
      swing_ankle: {kp: 6.780628697276196, kd: 0.42791249479788773}
      hip_adduction: {kp: 15.56694493107082, kd: 1.0338671271408766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054628539060126366, phi_a_st: -0.1998011751999576, dphi_b: -0.031815999931058984, dphi_k_st: 0.07880926777341779, dphi_k_sw: -0.006736961921211756, dphi_a_st: 0.0021429647325562204, bias: -0.44616920667776894}
      inter_leg: {phi_t_st: -0.03562484630850776, phi_il: -0.04088106228565537, phi_k_st: 0.0322306390683614, phi_k_sw: -0.14330825812542228, phi_a_st: 0.0285954852205604, dphi_il: -0.14683261468507125, bias: 0.4724691741654627}
      stance_knee: {phi_k_st: 0.041471526125556324, dphi_k_st: 0.10442681474401376, bias: 0.046228402841792554}
      swing_knee: {phi_k_sw: 0.08846269802256228, dphi_k_sw: -0.02607410023273512, bias: -0.11611861662544333}
      stance_ankle: {phi_b: -0.039541994615961445, phi_k_st: -0.001918697294248884, phi_a_st: 0.046933676939981454, phi_a_sw: 0.11629825358374507, dphi_t_st: -0.04974255964862299, dphi_il: -0.010580309154514652, dphi_k_st: 0.030515331969982032, dphi_a_st: -0.005795316774745799, dphi_a_sw: 0.0002809617814976324, bias: -0.5200692427903546}
      swing_ankle: {phi_a_sw: -0.06233027004466777, dphi_a_sw: -0.05575772137773605, bias: 0.08954739899026762}
      hip_adduction: {phi_a_st: 0.09379312809161529, dphi_a_st: -0.07076111033529635, phi_roll: 0.02078079778983363, phi_yaw: -0.08903837465927097, phi_add: 0.14184935942883806, dphi_roll: 0.1325848735456518, dphi_yaw: 0.08806866018588436, dphi_add: -0.04382751660619089, bias: 0.17218509269945875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9114394613534089, inter_leg: 1.0075823232751833, stance_knee: 0.966106097000499, swing_knee: 0.9577888944182589, stance_ankle: 1.0170153691710282, swing_ankle: 1.0337795690104397, hip_adduction: 1.0016286668107872}
    pd_gains:
      upper_body: {kp: 36.88586162537285, kd: 1.1055755353314147}
      inter_leg: {kp: 28.069911298334016, kd: 0.18404521853427747}
      stance_knee: {kp: 39.6049099097426, kd: 1.3357753394103296}
      swing_knee: {kp: 2.771792979957834, kd: 0.11050918785336256}
      stance_ankle: {kp: 34.423957420599976, kd: 0.3978256750952658}
      swing_ankle: {kp: 6.783703644344138, kd: 0.44158459240838344}
      hip_adduction: {kp: 15.587572937292238, kd: 1.040065846727222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0521294425912121, phi_a_st: -0.17504303880380087, dphi_b: -0.029850802900195428, dphi_k_st: 0.054703453032436365, dphi_k_sw: -0.01651256712509457, dphi_a_st: 0.019273028740805956, bias: -0.43408416590108717}
      inter_leg: {phi_t_st: -0.022317213627441105, phi_il: -0.03075724559563678, phi_k_st: 0.04127966826280259, phi_k_sw: -0.1303493615199044, phi_a_st: 0.024194898434290412, dphi_il: -0.11852724844176848, bias: 0.4769942532691118}
      stance_knee: {phi_k_st: 0.02540938699230829, dphi_k_st: 0.08869545338692994, bias: 0.058320370130131916}
      swing_knee: {phi_k_sw: 0.0942793563038684, dphi_k_sw: -0.020130868363640163, bias: -0.11804216733870083}
      stance_ankle: {phi_b: -0.03704622584579202, phi_k_st: 0.0028810634338748142, phi_a_st: 0.035073202583129716, phi_a_sw: 0.10710673462845072, dphi_t_st: -0.0674573703509634, dphi_il: -0.016965537505877155, dphi_k_st: -0.00831457925359961, dphi_a_st: 0.018524451680392143, dphi_a_sw: -0.010201446452185613, bias: -0.5344758291350542}
      swing_ankle: {phi_a_sw: -0.049051376082526243, dphi_a_sw: -0.05700834697703247, bias: 0.040729681332140326}
      hip_adduction: {phi_a_st: 0.09699406913423081, dphi_a_st: -0.0632948585336187, phi_roll: 0.035614415068709576, phi_yaw: -0.10691372224590526, phi_add: 0.10599033509354089, dphi_roll: 0.13810739952508802, dphi_yaw: 0.06266619693396357, dphi_add: -0.10932838489321996, bias: 0.19210198075108192}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9075698625691929, inter_leg: 1.0332896903634656, stance_knee: 0.9736897431214679, swing_knee: 0.9530664289213349, stance_ankle: 1.0288600955022562, swing_ankle: 1.0222676811978368, hip_adduction: 1.0188624967774893}
    pd_gains:
      upper_body: {kp: 36.89159438018693, kd: 1.1054375349683312}
      inter_leg: {kp: 28.066008127246356, kd: 0.18601788548054984}
      stance_knee: {kp: 39.602338988003936, kd: 1.3132791054915096}
      swing_knee: {kp: 2.7288984838924333, kd: 0.10974022404777165}
      stance_ankle: {kp: 34.433979116285855, kd: 0.39493631981713306}
      swing_ankle: {kp: 6.780203473577645, kd: 0.41447352555705796}
      hip_adduction: {kp: 15.560593844373937, kd: 1.0412522839070069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06093644123889413, phi_a_st: -0.1940558327156998, dphi_b: -0.03231933184991979, dphi_k_st: 0.055259140707758406, dphi_k_sw: -0.010013088197690596, dphi_a_st: 0.008117113047146584, bias: -0.4632178958949395}
      inter_leg: {phi_t_st: -0.028573963938054683, phi_il: -0.009745420261170014, phi_k_st: 0.04846453966778692, phi_k_sw: -0.1121555216736921, phi_a_st: 0.022854098785269155, dphi_il: -0.15891067251070082, bias: 0.47120329710622316}
      stance_knee: {phi_k_st: 0.023732229871311062, dphi_k_st: 0.0906602054916717, bias: 0.07309710384182569}
      swing_knee: {phi_k_sw: 0.08834201385107264, dphi_k_sw: -0.02160151777924991, bias: -0.12268293879669101}
      stance_ankle: {phi_b: -0.026723734251016797, phi_k_st: 0.010433291863854789, phi_a_st: 0.036390622847432955, phi_a_sw: 0.10553404036680743, dphi_t_st: -0.05668783025229764, dphi_il: -0.036581308177405, dphi_k_st: 0.000717524046381418, dphi_a_st: 0.016983140442959982, dphi_a_sw: -0.00836534933815285, bias: -0.5436138254771488}
      swing_ankle: {phi_a_sw: -0.06214303723318106, dphi_a_sw: -0.06166917355075649, bias: 0.07257045184172917}
      hip_adduction: {phi_a_st: 0.07728053124076882, dphi_a_st: -0.06929780782816984, phi_roll: 0.04952312773547715, phi_yaw: -0.11896575777891268, phi_add: 0.14121959663677075, dphi_roll: 0.1255776460430092, dphi_yaw: 0.01475957231008, dphi_add: -0.10322985442042049, bias: 0.20078572155437976}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.07650723170942, stance_knee: 0.9688765016796681, swing_knee: 0.8228107439703115, stance_ankle: 1.0181580729670996, swing_ankle: 1.030941104776739, hip_adduction: 1.02459199461785}
    pd_gains:
      upper_body: {kp: 36.8934624336024, kd: 1.110876797316904}
      inter_leg: {kp: 28.054537871514043, kd: 0.19438575406468087}
      stance_knee: {kp: 39.6126374682199, kd: 1.3245867809791412}
      swing_knee: {kp: 2.7740846588821415, kd: 0.09487942057694403}
      stance_ankle: {kp: 34.418976247215596, kd: 0.42072771332390196}
      swing_ankle: {kp: 6.780628697276196, kd: 0.42791249479788773}
      hip_adduction: {kp: 15.56694493107082, kd: 1.0338671271408766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059316420587002254, phi_a_st: -0.1998011751999576, dphi_b: -0.035499413291442995, dphi_k_st: 0.07880926777341779, dphi_k_sw: -0.006736961921211756, dphi_a_st: 0.0021429647325562204, bias: -0.4443175454550788}
      inter_leg: {phi_t_st: -0.03562484630850776, phi_il: -0.019108630260679868, phi_k_st: 0.05195576802258324, phi_k_sw: -0.11202076453506711, phi_a_st: 0.027411948087371588, dphi_il: -0.15339787610856723, bias: 0.4724691741654627}
      stance_knee: {phi_k_st: 0.023289468348945068, dphi_k_st: 0.10442681474401376, bias: 0.046228402841792554}
      swing_knee: {phi_k_sw: 0.08846269802256228, dphi_k_sw: -0.02607410023273512, bias: -0.14948466891122303}
      stance_ankle: {phi_b: -0.05063453506609292, phi_k_st: -0.001918697294248884, phi_a_st: 0.04857483115015691, phi_a_sw: 0.11629825358374507, dphi_t_st: -0.029516773187588198, dphi_il: -0.022729166741263736, dphi_k_st: 0.025655012403606382, dphi_a_st: -0.005795316774745799, dphi_a_sw: 0.0002809617814976324, bias: -0.5200692427903546}
      swing_ankle: {phi_a_sw: -0.06346089527530563, dphi_a_sw: -0.07688119575442728, bias: 0.08954739899026762}
      hip_adduction: {phi_a_st: 0.09379312809161529, dphi_a_st: -0.07076111033529635, phi_roll: 0.010643399680582564, phi_yaw: -0.08903837465927097, phi_add: 0.14184935942883806, dphi_roll: 0.1325848735456518, dphi_yaw: 0.0531207271906196, dphi_add: -0.0956420171019111, bias: 0.17218509269945875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9153798948335493, inter_leg: 1.0168359495461914, stance_knee: 0.9631628840655958, swing_knee: 0.826610494890325, stance_ankle: 1.0283861789552173, swing_ankle: 1.0373711256561509, hip_adduction: 1.0055511446771443}
    pd_gains:
      upper_body: {kp: 36.91307896685407, kd: 1.1043225418319824}
      inter_leg: {kp: 28.05809227093895, kd: 0.18247195083232476}
      stance_knee: {kp: 39.6169329425825, kd: 1.3357501657162845}
      swing_knee: {kp: 2.7547530028208556, kd: 0.10291128352590947}
      stance_ankle: {kp: 34.425061729244014, kd: 0.397218739408873}
      swing_ankle: {kp: 6.773325773561019, kd: 0.4472767115633005}
      hip_adduction: {kp: 15.58437718074039, kd: 1.0447650686733554}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054391866280948144, phi_a_st: -0.17224363160344108, dphi_b: -0.03351898442681877, dphi_k_st: 0.035792784081522665, dphi_k_sw: -0.004876668846201644, dphi_a_st: 0.006660573092149754, bias: -0.44050524390000345}
      inter_leg: {phi_t_st: -0.026049308361876505, phi_il: -0.03046863578342343, phi_k_st: 0.04777761848006204, phi_k_sw: -0.11774130731841928, phi_a_st: 0.022861837119927068, dphi_il: -0.1416662282699103, bias: 0.4849238129463044}
      stance_knee: {phi_k_st: 0.02411448900378692, dphi_k_st: 0.09240777625889049, bias: 0.060426793737496924}
      swing_knee: {phi_k_sw: 0.09838269333911139, dphi_k_sw: -0.02145368223907354, bias: -0.11442073599439255}
      stance_ankle: {phi_b: -0.04396185286642993, phi_k_st: 0.0054613988108170326, phi_a_st: 0.029195362219804795, phi_a_sw: 0.10903672584999916, dphi_t_st: -0.03848720648555766, dphi_il: -0.02257762259553381, dphi_k_st: -0.010285909459883771, dphi_a_st: 0.009597999550375571, dphi_a_sw: -0.007201808003192425, bias: -0.5275235933158197}
      swing_ankle: {phi_a_sw: -0.043586769822925364, dphi_a_sw: -0.06400454552597747, bias: 0.0741292275467039}
      hip_adduction: {phi_a_st: 0.10091217987593759, dphi_a_st: -0.07605221372995973, phi_roll: 0.025152782219860177, phi_yaw: -0.08132700782534973, phi_add: 0.13198484519134054, dphi_roll: 0.10507921795995206, dphi_yaw: 0.06893978032010437, dphi_add: -0.101904214410884, bias: 0.19746764542927886}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222763962137855, inter_leg: 1.0219835997156703, stance_knee: 0.9879533561740745, swing_knee: 0.8128874206088667, stance_ankle: 1.0459254628074917, swing_ankle: 1.0150042197426252, hip_adduction: 1.0137386658287786}
    pd_gains:
      upper_body: {kp: 36.87756136780379, kd: 1.0820485639959097}
      inter_leg: {kp: 28.04161211838603, kd: 0.21121297427928196}
      stance_knee: {kp: 39.6157876184722, kd: 1.3229909933511625}
      swing_knee: {kp: 2.7203573832593086, kd: 0.1022302848007133}
      stance_ankle: {kp: 34.43057431397832, kd: 0.3949813000226666}
      swing_ankle: {kp: 6.808523470407929, kd: 0.4327034631892804}
      hip_adduction: {kp: 15.569786943381581, kd: 1.0336396732689601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05045399478490123, phi_a_st: -0.16833887856214333, dphi_b: -0.02721351577503117, dphi_k_st: 0.06294545859851344, dphi_k_sw: -0.025866953653728222, dphi_a_st: 0.005297346647931036, bias: -0.46233465229579723}
      inter_leg: {phi_t_st: -0.048946239344723176, phi_il: -0.0010450803255177585, phi_k_st: 0.06943034415441204, phi_k_sw: -0.14751348634703507, phi_a_st: 0.058794417033687825, dphi_il: -0.15074770047890332, bias: 0.4766213660620398}
      stance_knee: {phi_k_st: 0.04568801278603885, dphi_k_st: 0.09225920932276033, bias: 0.06403392969292324}
      swing_knee: {phi_k_sw: 0.11422981118233232, dphi_k_sw: -0.02693677238411027, bias: -0.12421929705586587}
      stance_ankle: {phi_b: -0.04134025655603968, phi_k_st: 0.03499351928381949, phi_a_st: 0.06934041964284543, phi_a_sw: 0.08846598059985283, dphi_t_st: -0.051177184167277734, dphi_il: -0.04350484510723499, dphi_k_st: -0.003705816817244925, dphi_a_st: 0.04054096370868151, dphi_a_sw: -0.009871046003600987, bias: -0.5645923382352178}
      swing_ankle: {phi_a_sw: -0.03215656589970702, dphi_a_sw: -0.06832138991035847, bias: 0.07642741701244302}
      hip_adduction: {phi_a_st: 0.08861868157864272, dphi_a_st: -0.07784218778106007, phi_roll: 0.026891186492681934, phi_yaw: -0.07957972816646598, phi_add: 0.15551328529851752, dphi_roll: 0.1505931857627543, dphi_yaw: 0.013711305851974404, dphi_add: -0.04922859541180371, bias: 0.20942695783834842}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.020371692188608, stance_knee: 0.9752895652415963, swing_knee: 0.8402509229848741, stance_ankle: 1.0386159433354587, swing_ankle: 1.0338047283936116, hip_adduction: 1.0103103976393475}
    pd_gains:
      upper_body: {kp: 36.8642849828329, kd: 1.1068603853056564}
      inter_leg: {kp: 28.07219323427274, kd: 0.21930577941084492}
      stance_knee: {kp: 39.63020310470901, kd: 1.2964099636874784}
      swing_knee: {kp: 2.7291389797009113, kd: 0.11109485747637278}
      stance_ankle: {kp: 34.43186246667059, kd: 0.39303498938119164}
      swing_ankle: {kp: 6.799763019865247, kd: 0.4287646373758261}
      hip_adduction: {kp: 15.551483431671546, kd: 1.0314899970584777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055493513551576924, phi_a_st: -0.16037750375625487, dphi_b: -0.035981642871470654, dphi_k_st: 0.08187657777106165, dphi_k_sw: -0.02463168234733777, dphi_a_st: 0.0026740101229925, bias: -0.45936796991842116}
      inter_leg: {phi_t_st: -0.03696544258730484, phi_il: -0.03204946109111809, phi_k_st: 0.05577447690786746, phi_k_sw: -0.13288151388762753, phi_a_st: 0.046045680467705005, dphi_il: -0.13367002588583016, bias: 0.4727820807652767}
      stance_knee: {phi_k_st: 0.022658918454518832, dphi_k_st: 0.08815726669675684, bias: 0.06803664109452971}
      swing_knee: {phi_k_sw: 0.10718236070525083, dphi_k_sw: -0.01808001464253297, bias: -0.1418251639730722}
      stance_ankle: {phi_b: -0.037933682092350894, phi_k_st: 0.029286225957854982, phi_a_st: 0.02716048252926801, phi_a_sw: 0.10681756492933245, dphi_t_st: -0.05316824229882344, dphi_il: -0.03476857742925293, dphi_k_st: 0.0010976741855489944, dphi_a_st: 0.0036787805833541918, dphi_a_sw: -0.004657798240444008, bias: -0.5550525820426364}
      swing_ankle: {phi_a_sw: -0.0457708708909515, dphi_a_sw: -0.05502637021350955, bias: 0.05002179701073704}
      hip_adduction: {phi_a_st: 0.09672344220346563, dphi_a_st: -0.072311723145729, phi_roll: 0.029549971158987894, phi_yaw: -0.11041466526140703, phi_add: 0.1260145504200795, dphi_roll: 0.12309385342877165, dphi_yaw: 0.05860021812666744, dphi_add: -0.0644007354843706, bias: 0.20207945622587004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0057310941725164, inter_leg: 1.010265545412119, stance_knee: 0.9802234243326018, swing_knee: 0.8343368840534867, stance_ankle: 1.0315129839234523, swing_ankle: 1.017370836798524, hip_adduction: 0.9935036034878437}
    pd_gains:
      upper_body: {kp: 36.87050435867541, kd: 1.0988957390137222}
      inter_leg: {kp: 28.06795374814731, kd: 0.2151384942410034}
      stance_knee: {kp: 39.62177283850032, kd: 1.3186572025194843}
      swing_knee: {kp: 2.723473096110849, kd: 0.1175304334148264}
      stance_ankle: {kp: 34.41308373945092, kd: 0.397523483729662}
      swing_ankle: {kp: 6.796841665104581, kd: 0.4140219432755485}
      hip_adduction: {kp: 15.587288322277848, kd: 1.0045161620348564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06357657093198935, phi_a_st: -0.16816712296386005, dphi_b: -0.03083226092569586, dphi_k_st: 0.07361396671576977, dphi_k_sw: 0.0023701109084586394, dphi_a_st: -0.003126647479906569, bias: -0.460632666419051}
      inter_leg: {phi_t_st: -0.06640003269279039, phi_il: -0.013801378465732103, phi_k_st: 0.05653833817981914, phi_k_sw: -0.1468456951825714, phi_a_st: 0.05990764737361686, dphi_il: -0.1522064497662494, bias: 0.47843817275766853}
      stance_knee: {phi_k_st: 0.02373067106895883, dphi_k_st: 0.1086994192353998, bias: 0.052415938039579626}
      swing_knee: {phi_k_sw: 0.06364579488198467, dphi_k_sw: -0.01583417424889858, bias: -0.14367349911308622}
      stance_ankle: {phi_b: -0.07452835485749426, phi_k_st: 0.02119809113172013, phi_a_st: 0.08233821873371756, phi_a_sw: 0.07648595987020089, dphi_t_st: -0.05252618586437425, dphi_il: -0.03517650031020737, dphi_k_st: -0.004511203368118044, dphi_a_st: 0.0014531063687848117, dphi_a_sw: -0.007015292717437188, bias: -0.5519992509347584}
      swing_ankle: {phi_a_sw: -0.05448409537063836, dphi_a_sw: -0.06655226241389527, bias: 0.05274424961004021}
      hip_adduction: {phi_a_st: 0.12263443377746253, dphi_a_st: -0.05210435855951035, phi_roll: 0.010323303594120804, phi_yaw: -0.11712402686575431, phi_add: 0.12472880082299366, dphi_roll: 0.13042203679094866, dphi_yaw: 0.024631526008304365, dphi_add: -0.05395750679423785, bias: 0.19964100829137887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463364561617377, inter_leg: 1.0711712885756235, stance_knee: 0.9486112325067301, swing_knee: 0.9385849246256459, stance_ankle: 1.033727205884374, swing_ankle: 1.0065068847147882, hip_adduction: 1.018174245688422}
    pd_gains:
      upper_body: {kp: 36.915822937165316, kd: 1.1049715834451552}
      inter_leg: {kp: 28.052162874466184, kd: 0.21173174905946066}
      stance_knee: {kp: 39.58102294504587, kd: 1.2903595185978753}
      swing_knee: {kp: 2.7242378860778778, kd: 0.09796608321184655}
      stance_ankle: {kp: 34.42771581562054, kd: 0.3940992769141113}
      swing_ankle: {kp: 6.786437628176403, kd: 0.41379864818127593}
      hip_adduction: {kp: 15.553816942115628, kd: 1.0203115413238282}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06242979541308194, phi_a_st: -0.20284796093491256, dphi_b: -0.028786145143566977, dphi_k_st: 0.0689940538196696, dphi_k_sw: -0.024235701006924872, dphi_a_st: -0.009134754118094656, bias: -0.4286785724175911}
      inter_leg: {phi_t_st: -0.052935270568510426, phi_il: -0.010710615849594202, phi_k_st: 0.034044545052628494, phi_k_sw: -0.1421831732084929, phi_a_st: 0.04172969263474962, dphi_il: -0.13648548011284647, bias: 0.465563953329962}
      stance_knee: {phi_k_st: 0.011923644383343575, dphi_k_st: 0.08200118425428397, bias: 0.06381578270389412}
      swing_knee: {phi_k_sw: 0.09659081370045816, dphi_k_sw: -0.004778127632866187, bias: -0.13771200924882218}
      stance_ankle: {phi_b: -0.03551548741389304, phi_k_st: 0.030593093056306305, phi_a_st: 0.0725531290562165, phi_a_sw: 0.12389308796683851, dphi_t_st: -0.058282034536076055, dphi_il: -0.03396771025791658, dphi_k_st: -0.003659460933385192, dphi_a_st: 0.01775872980661556, dphi_a_sw: 0.0021545168338552322, bias: -0.5566672170867996}
      swing_ankle: {phi_a_sw: -0.07485036462694307, dphi_a_sw: -0.04193469083059191, bias: 0.06545025498409779}
      hip_adduction: {phi_a_st: 0.13493803336755728, dphi_a_st: -0.05151756201620033, phi_roll: 0.0321423775881995, phi_yaw: -0.10391647544271378, phi_add: 0.12242094315823644, dphi_roll: 0.15340366403677863, dphi_yaw: 0.04025033374237186, dphi_add: -0.06378102330069059, bias: 0.17215984044937765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9019498581768446, inter_leg: 1.0181553367144032, stance_knee: 0.9666297474094886, swing_knee: 0.8286067892785658, stance_ankle: 1.004480513998388, swing_ankle: 1.0387463777438128, hip_adduction: 1.0005532560844435}
    pd_gains:
      upper_body: {kp: 36.88792501228628, kd: 1.105908673172117}
      inter_leg: {kp: 28.059928786222162, kd: 0.19312154769534515}
      stance_knee: {kp: 39.577790631510005, kd: 1.3214902807201983}
      swing_knee: {kp: 2.7524993902330372, kd: 0.10325159134175695}
      stance_ankle: {kp: 34.43881119287988, kd: 0.3982293047940262}
      swing_ankle: {kp: 6.783989082933397, kd: 0.4418593657775391}
      hip_adduction: {kp: 15.555020694097461, kd: 1.018011476977462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06504520461548681, phi_a_st: -0.20141056663286533, dphi_b: -0.031636454992601, dphi_k_st: 0.06581656633751364, dphi_k_sw: -0.008824757869515558, dphi_a_st: 0.0025961215838570134, bias: -0.4403294159842632}
      inter_leg: {phi_t_st: -0.04659442459921124, phi_il: -0.048785734353486, phi_k_st: 0.0349519818233961, phi_k_sw: -0.1442430019965415, phi_a_st: 0.012412992960647885, dphi_il: -0.14856228287588719, bias: 0.5017040223877846}
      stance_knee: {phi_k_st: 0.04494342407648917, dphi_k_st: 0.08618279327564018, bias: 0.043598076019148606}
      swing_knee: {phi_k_sw: 0.10185482113857132, dphi_k_sw: -0.023806001620995762, bias: -0.1159079376790243}
      stance_ankle: {phi_b: -0.038247820544981194, phi_k_st: 0.03212830428759004, phi_a_st: 0.04745905187935669, phi_a_sw: 0.10521537652453017, dphi_t_st: -0.04984935480438274, dphi_il: -0.007300800938948153, dphi_k_st: 0.034415352683080734, dphi_a_st: 0.005862590590809269, dphi_a_sw: 0.004483269149965616, bias: -0.5707052222486491}
      swing_ankle: {phi_a_sw: -0.05299299894276851, dphi_a_sw: -0.05965497389102645, bias: 0.05240973811556131}
      hip_adduction: {phi_a_st: 0.14512882378250896, dphi_a_st: -0.0631226672785835, phi_roll: 0.0179820184697471, phi_yaw: -0.10348794581177952, phi_add: 0.11483014129869397, dphi_roll: 0.15272662269526915, dphi_yaw: 0.08792640677638425, dphi_add: -0.0555443193931932, bias: 0.18263118291945657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9090257251445037, inter_leg: 0.9805112836478599, stance_knee: 0.9712709868884567, swing_knee: 0.8408618287001242, stance_ankle: 1.0279397325987094, swing_ankle: 1.032097831894307, hip_adduction: 0.9991904092650468}
    pd_gains:
      upper_body: {kp: 36.88243445601216, kd: 1.1295578647277997}
      inter_leg: {kp: 28.067835232653376, kd: 0.17905998164944165}
      stance_knee: {kp: 39.624850543024536, kd: 1.32247244241471}
      swing_knee: {kp: 2.7457510044180236, kd: 0.14564391622261014}
      stance_ankle: {kp: 34.41514072896387, kd: 0.4039881939317367}
      swing_ankle: {kp: 6.7921189807846005, kd: 0.4133278251173565}
      hip_adduction: {kp: 15.531955995281674, kd: 1.0483912884561968}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058471345061916695, phi_a_st: -0.17417333839265722, dphi_b: -0.03614481145417719, dphi_k_st: 0.05084908732932633, dphi_k_sw: -0.021169705001602507, dphi_a_st: 0.0011974937036427792, bias: -0.45986951361706535}
      inter_leg: {phi_t_st: -0.054793636845564965, phi_il: -0.0248801997576839, phi_k_st: 0.04788651052817892, phi_k_sw: -0.136837871264589, phi_a_st: 0.0392455504935619, dphi_il: -0.12449571317248857, bias: 0.48307617365833244}
      stance_knee: {phi_k_st: 0.027153819102929355, dphi_k_st: 0.09582304741979247, bias: 0.04283699864862265}
      swing_knee: {phi_k_sw: 0.08705300863319469, dphi_k_sw: -0.00647456789997378, bias: -0.11565195098678115}
      stance_ankle: {phi_b: -0.03775396003184607, phi_k_st: 0.018099960695249107, phi_a_st: 0.029890514656626843, phi_a_sw: 0.11200202962967014, dphi_t_st: -0.047605705643790484, dphi_il: -0.015593454043525546, dphi_k_st: -0.005449177449029741, dphi_a_st: 0.011583982024817462, dphi_a_sw: -0.010183413044174588, bias: -0.5578681973036093}
      swing_ankle: {phi_a_sw: -0.09144689548554863, dphi_a_sw: -0.0529178780638961, bias: 0.03732048961251546}
      hip_adduction: {phi_a_st: 0.09671768212501312, dphi_a_st: -0.08216058520198782, phi_roll: 0.04175868512275096, phi_yaw: -0.11321249602205918, phi_add: 0.10557857204187877, dphi_roll: 0.1322233444764732, dphi_yaw: 0.06925108584450448, dphi_add: -0.10424221765347733, bias: 0.181982938809881}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413173824203335, inter_leg: 1.0240018743896524, stance_knee: 0.9652050730726441, swing_knee: 0.8391343182273573, stance_ankle: 1.0303258912323108, swing_ankle: 1.0306044783322557, hip_adduction: 1.008932549801919}
    pd_gains:
      upper_body: {kp: 36.91421992931593, kd: 1.1048446889512087}
      inter_leg: {kp: 28.05919306420086, kd: 0.20226515912818538}
      stance_knee: {kp: 39.63541820332955, kd: 1.2814792692819323}
      swing_knee: {kp: 2.752217776451768, kd: 0.119168073129256}
      stance_ankle: {kp: 34.438995713178635, kd: 0.39720584024916916}
      swing_ankle: {kp: 6.773668831925799, kd: 0.4298648355336303}
      hip_adduction: {kp: 15.577110079063702, kd: 1.0183003703182754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06717116496347093, phi_a_st: -0.19820693665660283, dphi_b: -0.030160571941918398, dphi_k_st: 0.06776757540506492, dphi_k_sw: 0.00682600183546521, dphi_a_st: -0.004098493463184649, bias: -0.43272456916396945}
      inter_leg: {phi_t_st: -0.05642417514285102, phi_il: -0.022964031160664564, phi_k_st: 0.053399040661971424, phi_k_sw: -0.14324341201259524, phi_a_st: 0.03020226599176181, dphi_il: -0.13039042576294116, bias: 0.47919228034947914}
      stance_knee: {phi_k_st: 0.01760050269665231, dphi_k_st: 0.08584250212664493, bias: 0.06901159247608084}
      swing_knee: {phi_k_sw: 0.0988941226665741, dphi_k_sw: -0.010248257226891648, bias: -0.14942595262855815}
      stance_ankle: {phi_b: -0.030945743082944302, phi_k_st: 0.023938509638855073, phi_a_st: 0.06407101198431273, phi_a_sw: 0.12552382237516727, dphi_t_st: -0.06324939047411421, dphi_il: -0.036875135297316904, dphi_k_st: -0.00046980041434087046, dphi_a_st: 0.018616729044358654, dphi_a_sw: -0.013445611912418727, bias: -0.535384317228618}
      swing_ankle: {phi_a_sw: -0.0792378902119555, dphi_a_sw: -0.040510688877406914, bias: 0.05321745645622869}
      hip_adduction: {phi_a_st: 0.0979121934248192, dphi_a_st: -0.07407233676388154, phi_roll: 0.03627238579941759, phi_yaw: -0.1124264041955465, phi_add: 0.1457823092780072, dphi_roll: 0.15513819919709124, dphi_yaw: 0.06929429128389161, dphi_add: -0.10038564549332156, bias: 0.16678890278222977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9059324202914152, inter_leg: 1.0173184142579101, stance_knee: 0.9633981239293328, swing_knee: 0.9426113419690793, stance_ankle: 1.0220434233713127, swing_ankle: 1.030234559918814, hip_adduction: 1.0016049062800032}
    pd_gains:
      upper_body: {kp: 36.90261318491367, kd: 1.0924995847013126}
      inter_leg: {kp: 28.068539315445467, kd: 0.22224057416080045}
      stance_knee: {kp: 39.62460771440887, kd: 1.3112435590259552}
      swing_knee: {kp: 2.7561670534833937, kd: 0.14135174472206175}
      stance_ankle: {kp: 34.41899392159219, kd: 0.35944604101402766}
      swing_ankle: {kp: 6.721765246033178, kd: 0.41678836083904874}
      hip_adduction: {kp: 15.560846576262305, kd: 1.008814201645513}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06190756975836785, phi_a_st: -0.18978432286322508, dphi_b: -0.01642588328451078, dphi_k_st: 0.08031214414105148, dphi_k_sw: -0.03490410856835062, dphi_a_st: -0.005639628780309197, bias: -0.43901626509028113}
      inter_leg: {phi_t_st: -0.056758920844952127, phi_il: -0.02357483324544132, phi_k_st: 0.05987453782702851, phi_k_sw: -0.1370303244219894, phi_a_st: 0.029108128213271706, dphi_il: -0.14362227824136903, bias: 0.4838621768231289}
      stance_knee: {phi_k_st: 0.010816284007600109, dphi_k_st: 0.10487289498518822, bias: 0.07140683397484669}
      swing_knee: {phi_k_sw: 0.089232457871703, dphi_k_sw: -0.02045890451055922, bias: -0.12726297610983742}
      stance_ankle: {phi_b: -0.06930283328014117, phi_k_st: 0.030756380862369894, phi_a_st: 0.047996675672072525, phi_a_sw: 0.0835626625641521, dphi_t_st: -0.0435923953200993, dphi_il: -0.03986412463750857, dphi_k_st: 0.013253692699377873, dphi_a_st: 0.024126378520511055, dphi_a_sw: 0.0009816766988750766, bias: -0.5677825003132961}
      swing_ankle: {phi_a_sw: -0.05767760683435275, dphi_a_sw: -0.07753831599614977, bias: 0.05634527521934985}
      hip_adduction: {phi_a_st: 0.13172210822077143, dphi_a_st: -0.046943819136770946, phi_roll: 0.03544151347471637, phi_yaw: -0.11160037890931196, phi_add: 0.13116644460942584, dphi_roll: 0.1459570852455693, dphi_yaw: 0.04207402347029536, dphi_add: -0.1024323502235934, bias: 0.20266332751098157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.91460495955409, inter_leg: 1.0290248076854323, stance_knee: 0.9728984184992787, swing_knee: 0.9582419070508835, stance_ankle: 1.03008293002045, swing_ankle: 1.0167637319754905, hip_adduction: 1.001296363190361}
    pd_gains:
      upper_body: {kp: 36.88772101535153, kd: 1.109083119671738}
      inter_leg: {kp: 28.072660374671397, kd: 0.18322891279128434}
      stance_knee: {kp: 39.613862431899605, kd: 1.3066396627234007}
      swing_knee: {kp: 2.7626999928666485, kd: 0.10817411228602962}
      stance_ankle: {kp: 34.434757528561896, kd: 0.404284091609996}
      swing_ankle: {kp: 6.778928684461355, kd: 0.4066405383369238}
      hip_adduction: {kp: 15.567279287921522, kd: 1.0387894648292115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04650907856075664, phi_a_st: -0.17693642908340304, dphi_b: -0.036311849334295605, dphi_k_st: 0.05699729253005989, dphi_k_sw: -0.016412137165229095, dphi_a_st: 0.003949969868579319, bias: -0.4631378478207428}
      inter_leg: {phi_t_st: -0.018023871646727488, phi_il: -0.016121402045729382, phi_k_st: 0.04981825912807251, phi_k_sw: -0.1408693923783945, phi_a_st: 0.025263582039102315, dphi_il: -0.16067173020180478, bias: 0.47485609459878525}
      stance_knee: {phi_k_st: 0.024966462965819117, dphi_k_st: 0.09416495230022834, bias: 0.07783321624260868}
      swing_knee: {phi_k_sw: 0.09135952332525349, dphi_k_sw: -0.012172223503821616, bias: -0.1226652453271768}
      stance_ankle: {phi_b: -0.025128372690139785, phi_k_st: 0.01284415679351593, phi_a_st: 0.040106383531845945, phi_a_sw: 0.10846555983536416, dphi_t_st: -0.059932027222338535, dphi_il: -0.02266663778809415, dphi_k_st: -0.009740040230811825, dphi_a_st: 0.008057121079410907, dphi_a_sw: -0.015311912791352442, bias: -0.5329187846001803}
      swing_ankle: {phi_a_sw: -0.06259158257075828, dphi_a_sw: -0.06152868458652407, bias: 0.04416632834364327}
      hip_adduction: {phi_a_st: 0.0802477889905198, dphi_a_st: -0.06317470799677445, phi_roll: 0.04683014752612196, phi_yaw: -0.11421360293192132, phi_add: 0.1437020864309804, dphi_roll: 0.13891962645154798, dphi_yaw: 0.012440208763331646, dphi_add: -0.1109658221010017, bias: 0.19687087562787126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9137892084474545, inter_leg: 0.9991627969547432, stance_knee: 0.9496217237724733, swing_knee: 0.9653632007620158, stance_ankle: 1.0117453317957648, swing_ankle: 1.032244918430973, hip_adduction: 1.0177405214937754}
    pd_gains:
      upper_body: {kp: 36.88408659670385, kd: 1.1062500194784093}
      inter_leg: {kp: 28.069030712821313, kd: 0.1805498368055709}
      stance_knee: {kp: 39.61524072466432, kd: 1.3300059129908333}
      swing_knee: {kp: 2.761283845121714, kd: 0.10703785637354535}
      stance_ankle: {kp: 34.420933663355484, kd: 0.4233246183171718}
      swing_ankle: {kp: 6.791468558746921, kd: 0.4409296540237099}
      hip_adduction: {kp: 15.527942776269253, kd: 1.0428074825886102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051317590651659764, phi_a_st: -0.17103399886988618, dphi_b: -0.012470805498942028, dphi_k_st: 0.05557118353048836, dphi_k_sw: -0.013255154181642963, dphi_a_st: 0.007671123703893912, bias: -0.44649989821851144}
      inter_leg: {phi_t_st: -0.0534984755919072, phi_il: -0.0163683871853037, phi_k_st: 0.04627864698741147, phi_k_sw: -0.13564359214729882, phi_a_st: 0.02487198603744364, dphi_il: -0.1196715833151952, bias: 0.4837335902886195}
      stance_knee: {phi_k_st: 0.023953166599784963, dphi_k_st: 0.10981051540825536, bias: 0.06109885234133315}
      swing_knee: {phi_k_sw: 0.09132303784196642, dphi_k_sw: -0.009828637763382803, bias: -0.11869005237328409}
      stance_ankle: {phi_b: -0.047771503058557103, phi_k_st: 0.006600365343600057, phi_a_st: 0.07295391106093198, phi_a_sw: 0.10661232565875535, dphi_t_st: -0.026637796349341637, dphi_il: -0.04858907660509634, dphi_k_st: -0.009131018220517585, dphi_a_st: 0.011825965910939361, dphi_a_sw: -0.010842549613767696, bias: -0.552314794517566}
      swing_ankle: {phi_a_sw: -0.07845280322541223, dphi_a_sw: -0.06567589373682503, bias: 0.06176993578112999}
      hip_adduction: {phi_a_st: 0.10018660926449753, dphi_a_st: -0.05886421348178935, phi_roll: 0.013357037759240102, phi_yaw: -0.10808283761684263, phi_add: 0.13736258420913194, dphi_roll: 0.15320139799410146, dphi_yaw: 0.06388515333088106, dphi_add: -0.10180550268775428, bias: 0.1926240153865941}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9319810902225294, inter_leg: 0.9834697549272967, stance_knee: 0.963715580047596, swing_knee: 0.9460331589764422, stance_ankle: 1.0128611648422754, swing_ankle: 1.0239020331103175, hip_adduction: 0.9915868041405639}
    pd_gains:
      upper_body: {kp: 36.906437429274455, kd: 1.1145552213185312}
      inter_leg: {kp: 28.07605393028382, kd: 0.20039263802708435}
      stance_knee: {kp: 39.625841908964645, kd: 1.3259064872998148}
      swing_knee: {kp: 2.7556319108389156, kd: 0.14961796049545775}
      stance_ankle: {kp: 34.452303955690724, kd: 0.39330599636362684}
      swing_ankle: {kp: 6.79610898755911, kd: 0.4071645177756623}
      hip_adduction: {kp: 15.54991658170074, kd: 0.9993478096003292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07300028777998359, phi_a_st: -0.209589515479276, dphi_b: -0.028078534861486114, dphi_k_st: 0.05012963276183873, dphi_k_sw: -0.013223410339685453, dphi_a_st: 0.006849502693583375, bias: -0.4658352015654446}
      inter_leg: {phi_t_st: -0.057519883882807, phi_il: -0.03112876942286092, phi_k_st: 0.03552719084372459, phi_k_sw: -0.14962921429925563, phi_a_st: 0.03848315809654768, dphi_il: -0.129027807998135, bias: 0.48802998821824456}
      stance_knee: {phi_k_st: 0.009631982187951145, dphi_k_st: 0.11901562685204578, bias: 0.05633979435090036}
      swing_knee: {phi_k_sw: 0.1093889920597689, dphi_k_sw: -0.004927264014687363, bias: -0.11228038915513794}
      stance_ankle: {phi_b: -0.021976074744725967, phi_k_st: 0.025833967889858298, phi_a_st: 0.04965852410891584, phi_a_sw: 0.11098637881583917, dphi_t_st: -0.03600975518787302, dphi_il: -0.04058632664642017, dphi_k_st: 0.059773320591002446, dphi_a_st: 0.029883986286047305, dphi_a_sw: 0.01082988168538428, bias: -0.5602979959173794}
      swing_ankle: {phi_a_sw: -0.08684900026007837, dphi_a_sw: -0.056656808996907976, bias: 0.05937324599069129}
      hip_adduction: {phi_a_st: 0.13580373992233732, dphi_a_st: -0.041464040998289035, phi_roll: 0.03666030203958733, phi_yaw: -0.1087075936512377, phi_add: 0.12361240048127357, dphi_roll: 0.13443191771060967, dphi_yaw: 0.036734618201852705, dphi_add: -0.08241770800723149, bias: 0.18103609999668743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157301831676177, inter_leg: 1.0020225399657088, stance_knee: 0.9774210832037702, swing_knee: 0.9649345447363438, stance_ankle: 1.0163354052933038, swing_ankle: 1.0324533127439595, hip_adduction: 1.0036688685766713}
    pd_gains:
      upper_body: {kp: 36.89040448032004, kd: 1.1015415086294578}
      inter_leg: {kp: 28.069291530476193, kd: 0.2080195179937183}
      stance_knee: {kp: 39.61294252623359, kd: 1.321939418451604}
      swing_knee: {kp: 2.761609543129895, kd: 0.11019333413048403}
      stance_ankle: {kp: 34.44305307921695, kd: 0.3874350409743453}
      swing_ankle: {kp: 6.799320568720547, kd: 0.4488988872311497}
      hip_adduction: {kp: 15.550367006395764, kd: 1.0410630914711696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05445022069607461, phi_a_st: -0.19543767674494275, dphi_b: -0.04198892055131608, dphi_k_st: 0.05051043841079042, dphi_k_sw: -0.0046394210257951, dphi_a_st: 0.01333975797389024, bias: -0.4436729211053408}
      inter_leg: {phi_t_st: -0.03668075215774312, phi_il: -0.03450736663731101, phi_k_st: 0.027932308414047757, phi_k_sw: -0.14348462786621738, phi_a_st: 0.01846845020752327, dphi_il: -0.11228586744021656, bias: 0.4908777812987247}
      stance_knee: {phi_k_st: 0.015949393214564005, dphi_k_st: 0.1007720796589899, bias: 0.061133088587534926}
      swing_knee: {phi_k_sw: 0.0997191051238915, dphi_k_sw: -0.025546790662430964, bias: -0.1113728660227983}
      stance_ankle: {phi_b: -0.041872152700258986, phi_k_st: 0.008624509062529562, phi_a_st: 0.03493489184424629, phi_a_sw: 0.10514496568503419, dphi_t_st: -0.05769365666613416, dphi_il: -0.015094382349706415, dphi_k_st: 0.029745468226460136, dphi_a_st: 0.009626002166643059, dphi_a_sw: -0.017828780286093988, bias: -0.5261400026463126}
      swing_ankle: {phi_a_sw: -0.060048334551425483, dphi_a_sw: -0.054017566238040264, bias: 0.06321961655567068}
      hip_adduction: {phi_a_st: 0.13967416891471707, dphi_a_st: -0.0721937916092252, phi_roll: 0.03177826083009054, phi_yaw: -0.10806350746652459, phi_add: 0.1112943708754521, dphi_roll: 0.14328896376194966, dphi_yaw: 0.06155392076326298, dphi_add: -0.10649252592647208, bias: 0.18297548274169576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9123218583358143, inter_leg: 1.0284360034017614, stance_knee: 0.9674194689023473, swing_knee: 0.941984030389036, stance_ankle: 1.0472892434949903, swing_ankle: 1.027211626566372, hip_adduction: 1.0112070159200357}
    pd_gains:
      upper_body: {kp: 36.8745865695047, kd: 1.1139036546578298}
      inter_leg: {kp: 28.079858787391334, kd: 0.1793002089930345}
      stance_knee: {kp: 39.599772970734, kd: 1.3291897368751937}
      swing_knee: {kp: 2.7621366641041516, kd: 0.13736816842279131}
      stance_ankle: {kp: 34.433166974043225, kd: 0.4226886506265579}
      swing_ankle: {kp: 6.792142279924773, kd: 0.409147125495947}
      hip_adduction: {kp: 15.553814708472649, kd: 1.0391668848299027}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07411967073274249, phi_a_st: -0.19716576188451695, dphi_b: -0.02586555418719877, dphi_k_st: 0.06092112467121581, dphi_k_sw: -0.008854237687407304, dphi_a_st: 0.006274815873013287, bias: -0.4431129490097741}
      inter_leg: {phi_t_st: -0.05797523204053412, phi_il: -0.013487720494994773, phi_k_st: 0.0630922651589014, phi_k_sw: -0.128825829975581, phi_a_st: 0.02006403399565012, dphi_il: -0.15313880711702701, bias: 0.47192915921559714}
      stance_knee: {phi_k_st: 0.03518513050239526, dphi_k_st: 0.1087061304240462, bias: 0.047738441060512025}
      swing_knee: {phi_k_sw: 0.09086298437008913, dphi_k_sw: -0.02287328060537738, bias: -0.11922012980238993}
      stance_ankle: {phi_b: -0.05436218671971322, phi_k_st: 0.023777694030276554, phi_a_st: 0.045784600260073804, phi_a_sw: 0.10670581753839936, dphi_t_st: -0.0473044336123472, dphi_il: -0.049116171307415246, dphi_k_st: 0.043750718605373724, dphi_a_st: 0.012782579938216132, dphi_a_sw: 0.0035292038846530625, bias: -0.5333449199836641}
      swing_ankle: {phi_a_sw: -0.08485758690233325, dphi_a_sw: -0.05977049645645737, bias: 0.06891985928126364}
      hip_adduction: {phi_a_st: 0.08212120726164837, dphi_a_st: -0.07188079730432807, phi_roll: 0.006183060516113252, phi_yaw: -0.10900189141295737, phi_add: 0.12825459057510888, dphi_roll: 0.11305142029880093, dphi_yaw: 0.0514787111384549, dphi_add: -0.07847322341700037, bias: 0.20838653268936227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446134377543585, inter_leg: 1.0223746639213658, stance_knee: 0.9667686312579314, swing_knee: 0.8466695275607223, stance_ankle: 1.0159015499814146, swing_ankle: 1.0288612329925912, hip_adduction: 0.9983968436973962}
    pd_gains:
      upper_body: {kp: 36.875530080230234, kd: 1.0972591336220534}
      inter_leg: {kp: 28.069922785923264, kd: 0.20793336398994122}
      stance_knee: {kp: 39.63769748223181, kd: 1.3034244716279728}
      swing_knee: {kp: 2.752713255470276, kd: 0.12043346681974415}
      stance_ankle: {kp: 34.44168447367804, kd: 0.40734171039714934}
      swing_ankle: {kp: 6.786932166153091, kd: 0.4353406955510028}
      hip_adduction: {kp: 15.544219524564705, kd: 1.0502900144926748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06864908746568212, phi_a_st: -0.1771447493627556, dphi_b: -0.033058286313017694, dphi_k_st: 0.05004375291916267, dphi_k_sw: -0.014854984949897482, dphi_a_st: 0.022387979977929743, bias: -0.4680892960985327}
      inter_leg: {phi_t_st: -0.050521970169141964, phi_il: -0.03621166249578506, phi_k_st: 0.04737170217090261, phi_k_sw: -0.15239989177432525, phi_a_st: 0.02887267590748943, dphi_il: -0.13352493256161022, bias: 0.5040713538296384}
      stance_knee: {phi_k_st: 0.012662612514427109, dphi_k_st: 0.10752229442459824, bias: 0.05654050565005686}
      swing_knee: {phi_k_sw: 0.10579414532191575, dphi_k_sw: -0.013938298296798081, bias: -0.15298842060755782}
      stance_ankle: {phi_b: -0.028562926129016654, phi_k_st: 0.005693182005537256, phi_a_st: 0.04490665114218592, phi_a_sw: 0.11402170686235706, dphi_t_st: -0.06418621385333591, dphi_il: -0.025702446251877085, dphi_k_st: 0.006207613202855778, dphi_a_st: 0.012514381587921643, dphi_a_sw: -0.004869583477094601, bias: -0.5334103344414838}
      swing_ankle: {phi_a_sw: -0.060978346053343034, dphi_a_sw: -0.05682664870859972, bias: 0.07098422879875728}
      hip_adduction: {phi_a_st: 0.09581533181695391, dphi_a_st: -0.07432286422951273, phi_roll: 0.01733848410041508, phi_yaw: -0.10894458544265252, phi_add: 0.13930584370950727, dphi_roll: 0.1461812014460207, dphi_yaw: 0.06077210761115856, dphi_add: -0.10326116158506328, bias: 0.20898820575551844}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0077905352023195, inter_leg: 1.0295664071585522, stance_knee: 0.9774770306568465, swing_knee: 0.94883926757699, stance_ankle: 1.0374152184024448, swing_ankle: 1.021389479338471, hip_adduction: 1.0257795440083417}
    pd_gains:
      upper_body: {kp: 36.86571022163917, kd: 1.0900426474180565}
      inter_leg: {kp: 28.073258034785077, kd: 0.21163926942269476}
      stance_knee: {kp: 39.62931537614029, kd: 1.3205815503564602}
      swing_knee: {kp: 2.7512087798117615, kd: 0.12029119915779525}
      stance_ankle: {kp: 34.431856684797204, kd: 0.3898252807365553}
      swing_ankle: {kp: 6.794551474298496, kd: 0.42861952070644505}
      hip_adduction: {kp: 15.563126221201829, kd: 1.0319911633601113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05691366378770511, phi_a_st: -0.19154231394280477, dphi_b: -0.037394277149184675, dphi_k_st: 0.07776105321126475, dphi_k_sw: -0.03184772147299542, dphi_a_st: -0.009898384473682936, bias: -0.4589557023957735}
      inter_leg: {phi_t_st: -0.04273693834834309, phi_il: -0.01421114110896763, phi_k_st: 0.05656811166676613, phi_k_sw: -0.13570938814722153, phi_a_st: 0.055824454716914496, dphi_il: -0.1523629286624631, bias: 0.4682518942015279}
      stance_knee: {phi_k_st: 0.025312987799555806, dphi_k_st: 0.08224394267499588, bias: 0.07154672204915512}
      swing_knee: {phi_k_sw: 0.1129851267727939, dphi_k_sw: -0.017201023403788356, bias: -0.13145538771281765}
      stance_ankle: {phi_b: -0.048491343442488094, phi_k_st: 0.026067940351759362, phi_a_st: 0.05536180283295264, phi_a_sw: 0.11435205443597178, dphi_t_st: -0.06027776387644471, dphi_il: -0.03535860017883176, dphi_k_st: -0.007711880678727766, dphi_a_st: 0.0013521442452685678, dphi_a_sw: -0.003775055946100739, bias: -0.5502259316698852}
      swing_ankle: {phi_a_sw: -0.046008320403451076, dphi_a_sw: -0.04666435516774797, bias: 0.06396092402451087}
      hip_adduction: {phi_a_st: 0.1219811905139879, dphi_a_st: -0.05489312084296195, phi_roll: 0.010021990886080967, phi_yaw: -0.11194321274081682, phi_add: 0.12364487324413656, dphi_roll: 0.12297242820222974, dphi_yaw: 0.013251504235109221, dphi_add: -0.09740894795219483, bias: 0.2033077080736238}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147671464625724, inter_leg: 0.984765061350674, stance_knee: 0.960818046621091, swing_knee: 0.9140219651341612, stance_ankle: 1.0236308088947415, swing_ankle: 1.0249181895926507, hip_adduction: 1.0005658922484266}
    pd_gains:
      upper_body: {kp: 36.91708533993856, kd: 1.1225182420023985}
      inter_leg: {kp: 28.055071076732478, kd: 0.2057060370213726}
      stance_knee: {kp: 39.60624972443466, kd: 1.2889207677925822}
      swing_knee: {kp: 2.748901231487909, kd: 0.1426982198209702}
      stance_ankle: {kp: 34.41814270351404, kd: 0.39753873541533324}
      swing_ankle: {kp: 6.776646355286375, kd: 0.4244148491862939}
      hip_adduction: {kp: 15.553744526135722, kd: 0.9993451222137646}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05081462050925258, phi_a_st: -0.20156258945658598, dphi_b: -0.024367776966379717, dphi_k_st: 0.05250270558824221, dphi_k_sw: 0.007104591350220269, dphi_a_st: -0.0029371127875094678, bias: -0.42319305754630887}
      inter_leg: {phi_t_st: -0.06511120511747172, phi_il: -0.0035164373332561994, phi_k_st: 0.036477504147125334, phi_k_sw: -0.13711003895662174, phi_a_st: 0.0459883143974079, dphi_il: -0.11788891002526708, bias: 0.5034116443321052}
      stance_knee: {phi_k_st: 0.013150287135664586, dphi_k_st: 0.11819248202516829, bias: 0.0705281554449069}
      swing_knee: {phi_k_sw: 0.10219694435283257, dphi_k_sw: 0.0031143274344763655, bias: -0.12586962097018184}
      stance_ankle: {phi_b: -0.028625288555826547, phi_k_st: 0.02726059473794279, phi_a_st: 0.059298987129447145, phi_a_sw: 0.12513779290505775, dphi_t_st: -0.05441307345211506, dphi_il: -0.0308425919887065, dphi_k_st: -0.001771340887945736, dphi_a_st: 0.027357169866643695, dphi_a_sw: -0.0054726173784473, bias: -0.5591964408001501}
      swing_ankle: {phi_a_sw: -0.08966061653499335, dphi_a_sw: -0.04560193469585033, bias: 0.05595535559073223}
      hip_adduction: {phi_a_st: 0.1020755396491646, dphi_a_st: -0.0496105663183581, phi_roll: 0.03248698695466719, phi_yaw: -0.09865668525270341, phi_add: 0.128754624235011, dphi_roll: 0.13890244134642146, dphi_yaw: 0.04920014019583723, dphi_add: -0.0757140059792384, bias: 0.16421017192777673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148475181970455, inter_leg: 1.0323014094877436, stance_knee: 0.9736728501378052, swing_knee: 0.8322072952407568, stance_ankle: 1.038834262775627, swing_ankle: 1.0254598706745017, hip_adduction: 0.9963466876292211}
    pd_gains:
      upper_body: {kp: 36.88554561947833, kd: 1.1063595009171838}
      inter_leg: {kp: 28.08056951172464, kd: 0.2065317302313573}
      stance_knee: {kp: 39.618082899602804, kd: 1.3185014688269172}
      swing_knee: {kp: 2.7566087109311406, kd: 0.10609740195721058}
      stance_ankle: {kp: 34.42376910764409, kd: 0.39915107944509426}
      swing_ankle: {kp: 6.782674963861573, kd: 0.42837219415551664}
      hip_adduction: {kp: 15.560852341258247, kd: 1.0601758678385842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07679050685783194, phi_a_st: -0.16849906337090817, dphi_b: -0.047950138709009965, dphi_k_st: 0.057583162831616644, dphi_k_sw: -0.017459040009398945, dphi_a_st: 0.007256892653571663, bias: -0.43221601382286573}
      inter_leg: {phi_t_st: -0.039964524289636504, phi_il: -0.025850545131818694, phi_k_st: 0.04803907908285073, phi_k_sw: -0.12824898128340867, phi_a_st: 0.021040108146234544, dphi_il: -0.11844850319884757, bias: 0.47917280624468855}
      stance_knee: {phi_k_st: 0.04677292034208963, dphi_k_st: 0.11763401603140226, bias: 0.052948649787254914}
      swing_knee: {phi_k_sw: 0.09134316158087331, dphi_k_sw: -0.02290809049691111, bias: -0.14455015594894238}
      stance_ankle: {phi_b: -0.015827969330587954, phi_k_st: 0.02502647798512565, phi_a_st: 0.03856640244413451, phi_a_sw: 0.12280600707334538, dphi_t_st: -0.05675859320122064, dphi_il: -0.012065031978030605, dphi_k_st: -0.008372473744668034, dphi_a_st: 0.015448156818275612, dphi_a_sw: -0.014282424460300095, bias: -0.5348713795930643}
      swing_ankle: {phi_a_sw: -0.05949147384111171, dphi_a_sw: -0.05531726691871605, bias: 0.03602362205428532}
      hip_adduction: {phi_a_st: 0.11020524456398637, dphi_a_st: -0.05849418237049837, phi_roll: 0.03330116760090753, phi_yaw: -0.08111549094529585, phi_add: 0.1101958790077501, dphi_roll: 0.13428833869237705, dphi_yaw: 0.050183701560213574, dphi_add: -0.08336693754266826, bias: 0.18653318586150566}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9160260726985595, inter_leg: 1.022499149595218, stance_knee: 0.9674715732527341, swing_knee: 0.9657688144378586, stance_ankle: 1.0357113800323066, swing_ankle: 1.0186617028174634, hip_adduction: 0.998260285711392}
    pd_gains:
      upper_body: {kp: 36.888313746647604, kd: 1.1084033306777383}
      inter_leg: {kp: 28.075287069178017, kd: 0.17750303471595885}
      stance_knee: {kp: 39.61619016450151, kd: 1.3286980702841413}
      swing_knee: {kp: 2.7549864761210694, kd: 0.0961755975175867}
      stance_ankle: {kp: 34.430661264124296, kd: 0.4108537635590476}
      swing_ankle: {kp: 6.790749888268271, kd: 0.43991247078376977}
      hip_adduction: {kp: 15.589339815196464, kd: 1.0425822434081224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05269099087485579, phi_a_st: -0.1693716229195521, dphi_b: -0.04027909993567222, dphi_k_st: 0.058091416147715756, dphi_k_sw: -0.015241932701495944, dphi_a_st: 0.016463699991686086, bias: -0.44935592978247757}
      inter_leg: {phi_t_st: -0.02868807742449792, phi_il: -0.02765717681967953, phi_k_st: 0.041633739737250236, phi_k_sw: -0.13546340553756073, phi_a_st: 0.027962457025651297, dphi_il: -0.12121366374259437, bias: 0.48549941062157637}
      stance_knee: {phi_k_st: 0.03201809939577642, dphi_k_st: 0.08425067240550685, bias: 0.05854195511630656}
      swing_knee: {phi_k_sw: 0.08606694538317915, dphi_k_sw: -0.006904855585956512, bias: -0.1058270400456527}
      stance_ankle: {phi_b: -0.03864200779071416, phi_k_st: 0.008836404176786371, phi_a_st: 0.029698180506241092, phi_a_sw: 0.1155029002635748, dphi_t_st: -0.06618671627721766, dphi_il: -0.01569795031543385, dphi_k_st: -0.010865514295530145, dphi_a_st: 0.02248688865931007, dphi_a_sw: -0.019313276994707883, bias: -0.5389623000058938}
      swing_ankle: {phi_a_sw: -0.05020378353099416, dphi_a_sw: -0.05529680775704887, bias: 0.03931458897254146}
      hip_adduction: {phi_a_st: 0.10176411636978419, dphi_a_st: -0.07801439606954716, phi_roll: 0.037970216762661484, phi_yaw: -0.11668748517327635, phi_add: 0.11317985561807914, dphi_roll: 0.13521150812301927, dphi_yaw: 0.061080144495628014, dphi_add: -0.09883256489795532, bias: 0.19626026371200334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129190064510586, inter_leg: 1.0327545973374637, stance_knee: 0.9681383625394671, swing_knee: 0.8280888158654854, stance_ankle: 1.0323899544791497, swing_ankle: 1.0446148416227539, hip_adduction: 1.0101191233017084}
    pd_gains:
      upper_body: {kp: 36.92119477271045, kd: 1.076022004910008}
      inter_leg: {kp: 28.075648351319785, kd: 0.18625340563246306}
      stance_knee: {kp: 39.627164530038804, kd: 1.3234418884279835}
      swing_knee: {kp: 2.757647171791283, kd: 0.11295689786554333}
      stance_ankle: {kp: 34.416651250581666, kd: 0.4041603968815868}
      swing_ankle: {kp: 6.795365592884244, kd: 0.4212432687553042}
      hip_adduction: {kp: 15.56767977399683, kd: 1.048137916972626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03902293880666752, phi_a_st: -0.22299648780945575, dphi_b: -0.024576430815543587, dphi_k_st: 0.033996916943150136, dphi_k_sw: -0.0035464914010383632, dphi_a_st: 0.018872824298271737, bias: -0.4583812594236571}
      inter_leg: {phi_t_st: -0.029977170244897777, phi_il: -0.03215268206847467, phi_k_st: 0.04823053029373626, phi_k_sw: -0.13912847906606854, phi_a_st: 0.01825270253138974, dphi_il: -0.14440057842339507, bias: 0.49268391718331406}
      stance_knee: {phi_k_st: 0.041726488288488614, dphi_k_st: 0.11693617351163102, bias: 0.05468255997016888}
      swing_knee: {phi_k_sw: 0.09336430743148896, dphi_k_sw: -0.026920813510326876, bias: -0.1324846344771793}
      stance_ankle: {phi_b: -0.054852730334097495, phi_k_st: 0.019482231740587597, phi_a_st: 0.037575476461177815, phi_a_sw: 0.1162460517376915, dphi_t_st: -0.04393200871269092, dphi_il: -0.04921122692415177, dphi_k_st: -0.005781440428688389, dphi_a_st: 0.002589429013881898, dphi_a_sw: 7.784972394661235e-05, bias: -0.5357151291514841}
      swing_ankle: {phi_a_sw: -0.049551150388149154, dphi_a_sw: -0.0669017285782373, bias: 0.06290652764483486}
      hip_adduction: {phi_a_st: 0.10531389584270708, dphi_a_st: -0.05426835013241179, phi_roll: 0.04367272350259493, phi_yaw: -0.08657443211720384, phi_add: 0.1265102013630412, dphi_roll: 0.10793442145564772, dphi_yaw: 0.05720508742302702, dphi_add: -0.07376915532254422, bias: 0.190425287465561}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9127003001399909, inter_leg: 0.9883910598851001, stance_knee: 0.9494065546100529, swing_knee: 0.8326821210469955, stance_ankle: 1.0195715480342835, swing_ankle: 1.0198558464427836, hip_adduction: 1.012701175833175}
    pd_gains:
      upper_body: {kp: 36.910790883760896, kd: 1.1182985833876136}
      inter_leg: {kp: 28.079714278949215, kd: 0.20732032693654956}
      stance_knee: {kp: 39.61110121102087, kd: 1.3281789920704181}
      swing_knee: {kp: 2.750109209764278, kd: 0.14591575572108004}
      stance_ankle: {kp: 34.40905110932122, kd: 0.3968987637860499}
      swing_ankle: {kp: 6.798123198599951, kd: 0.4155987449096388}
      hip_adduction: {kp: 15.536417624648017, kd: 0.9949362513003664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06163415428725766, phi_a_st: -0.20472841010681783, dphi_b: -0.02236654661045026, dphi_k_st: 0.05067702739423177, dphi_k_sw: -0.025335906040621362, dphi_a_st: 0.004234814240333663, bias: -0.4591888870723207}
      inter_leg: {phi_t_st: -0.05407840901559856, phi_il: 0.0021852788241753067, phi_k_st: 0.03085232153039099, phi_k_sw: -0.14171599478598648, phi_a_st: 0.04117946344697627, dphi_il: -0.12828241406254154, bias: 0.5035415153685845}
      stance_knee: {phi_k_st: 0.02076117686236272, dphi_k_st: 0.1167399058012774, bias: 0.052400535707300064}
      swing_knee: {phi_k_sw: 0.10444431462833784, dphi_k_sw: -0.00567130178508017, bias: -0.12349684517424561}
      stance_ankle: {phi_b: -0.03862987534563807, phi_k_st: 0.030046835532443684, phi_a_st: 0.04172146893803156, phi_a_sw: 0.10262560516015712, dphi_t_st: -0.05750692998622165, dphi_il: -0.03593959478231458, dphi_k_st: 0.058635053768923244, dphi_a_st: 0.0011060573372237668, dphi_a_sw: 0.010548684338737933, bias: -0.5642870365385599}
      swing_ankle: {phi_a_sw: -0.09660683999392071, dphi_a_sw: -0.058937658158432965, bias: 0.05775887399469298}
      hip_adduction: {phi_a_st: 0.11456811833938987, dphi_a_st: -0.04195821960191845, phi_roll: 0.001834412973696806, phi_yaw: -0.09327692021434195, phi_add: 0.13141615094461492, dphi_roll: 0.14001009614994725, dphi_yaw: 0.07695788428776265, dphi_add: -0.0911506081755891, bias: 0.15231792679596462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9177361589426701, inter_leg: 1.070779203347661, stance_knee: 0.9573922914192039, swing_knee: 0.9703282212057279, stance_ankle: 1.0275869941220426, swing_ankle: 1.0469243688710603, hip_adduction: 1.003068854446276}
    pd_gains:
      upper_body: {kp: 36.930134321091884, kd: 1.0755356798410656}
      inter_leg: {kp: 28.06073974919259, kd: 0.22603030835802754}
      stance_knee: {kp: 39.60187135524705, kd: 1.3126765511519574}
      swing_knee: {kp: 2.7475728609322085, kd: 0.11630920207032497}
      stance_ankle: {kp: 34.415782646527134, kd: 0.40296529592870667}
      swing_ankle: {kp: 6.802582062937313, kd: 0.4239767872623691}
      hip_adduction: {kp: 15.569941743079273, kd: 1.030836497848882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04666903623250659, phi_a_st: -0.2018636595038223, dphi_b: -0.034759056335440304, dphi_k_st: 0.0670026122308213, dphi_k_sw: -0.014226388937837535, dphi_a_st: 0.021236142374205215, bias: -0.4566112236444877}
      inter_leg: {phi_t_st: -0.06656869025697675, phi_il: -0.025508250198138297, phi_k_st: 0.05518493236041417, phi_k_sw: -0.13625657502928173, phi_a_st: 0.02145320036974109, dphi_il: -0.12764714290663876, bias: 0.49616985868929814}
      stance_knee: {phi_k_st: 0.04138092375338715, dphi_k_st: 0.1017827585351639, bias: 0.05046902934624117}
      swing_knee: {phi_k_sw: 0.09961667893350572, dphi_k_sw: 0.006517379121548754, bias: -0.12787862472430092}
      stance_ankle: {phi_b: -0.07478700435026049, phi_k_st: 0.011064728115937788, phi_a_st: 0.06982737337743385, phi_a_sw: 0.11683965515178614, dphi_t_st: -0.0502655013093763, dphi_il: -0.012428798083731162, dphi_k_st: 0.030307420880546197, dphi_a_st: 0.012761661364636242, dphi_a_sw: 0.0031542878341094113, bias: -0.5660770004121974}
      swing_ankle: {phi_a_sw: -0.05068385892073636, dphi_a_sw: -0.0637406108355366, bias: 0.04747456078890455}
      hip_adduction: {phi_a_st: 0.10140577042825771, dphi_a_st: -0.04945197639796152, phi_roll: 0.035008792277345345, phi_yaw: -0.10133911397544017, phi_add: 0.13821172983498844, dphi_roll: 0.1419309859897226, dphi_yaw: 0.034790545611942336, dphi_add: -0.09165100490179626, bias: 0.16943349351454992}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9755689844803394, inter_leg: 1.0590013651536287, stance_knee: 0.9699061160896101, swing_knee: 0.922706526763399, stance_ankle: 1.0082257923638567, swing_ankle: 1.0339047065776383, hip_adduction: 1.0116402405113034}
    pd_gains:
      upper_body: {kp: 36.927079931111415, kd: 1.1006885453883763}
      inter_leg: {kp: 28.056787031782676, kd: 0.19851186665587167}
      stance_knee: {kp: 39.58585367044006, kd: 1.284516823594868}
      swing_knee: {kp: 2.7509108508242135, kd: 0.09378000498028842}
      stance_ankle: {kp: 34.42405211352521, kd: 0.3955769556457081}
      swing_ankle: {kp: 6.776132854947375, kd: 0.4368148799169918}
      hip_adduction: {kp: 15.563507236483607, kd: 1.0116497152940944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059693060937972636, phi_a_st: -0.2001169295676164, dphi_b: -0.038196488926457786, dphi_k_st: 0.07096878440038566, dphi_k_sw: 0.009353204569214279, dphi_a_st: 0.0012429993363591105, bias: -0.43813701818052164}
      inter_leg: {phi_t_st: -0.05496383091998427, phi_il: -0.01976297037975693, phi_k_st: 0.04671076861035063, phi_k_sw: -0.14527878057315916, phi_a_st: 0.042278804109620594, dphi_il: -0.12228554716190672, bias: 0.5214028440883202}
      stance_knee: {phi_k_st: 0.00665262594948907, dphi_k_st: 0.08262504263829193, bias: 0.07104888285895454}
      swing_knee: {phi_k_sw: 0.09735714171654429, dphi_k_sw: -0.002755200703336815, bias: -0.11842000254604634}
      stance_ankle: {phi_b: -0.033311999521652445, phi_k_st: 0.028030249798549133, phi_a_st: 0.06344315150229013, phi_a_sw: 0.13054995979524422, dphi_t_st: -0.05549829008875983, dphi_il: -0.035967600321688546, dphi_k_st: -0.0005513626871549998, dphi_a_st: 0.01917072886217748, dphi_a_sw: -7.834548203708262e-05, bias: -0.5815865751620836}
      swing_ankle: {phi_a_sw: -0.08201474860674214, dphi_a_sw: -0.046678897986813954, bias: 0.05448801262440167}
      hip_adduction: {phi_a_st: 0.12932144395393802, dphi_a_st: -0.055574184697254156, phi_roll: 0.03361897207169115, phi_yaw: -0.1109667904403606, phi_add: 0.13411526286095196, dphi_roll: 0.15158553099469485, dphi_yaw: 0.036216054735705584, dphi_add: -0.06539906099086562, bias: 0.1746947849043289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0001240000820404, inter_leg: 1.0030926865673933, stance_knee: 0.9669829446189816, swing_knee: 0.9557728302372603, stance_ankle: 1.031420712548164, swing_ankle: 1.0214344077236657, hip_adduction: 0.9911166445964233}
    pd_gains:
      upper_body: {kp: 36.913058602484824, kd: 1.1018352873253383}
      inter_leg: {kp: 28.062566574724972, kd: 0.18310023301334188}
      stance_knee: {kp: 39.623275985104016, kd: 1.3093733803193013}
      swing_knee: {kp: 2.738136842285686, kd: 0.1148092945908318}
      stance_ankle: {kp: 34.438734060467645, kd: 0.4036075363860929}
      swing_ankle: {kp: 6.803128328409634, kd: 0.42279746034089294}
      hip_adduction: {kp: 15.544720516495598, kd: 1.030282852993649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04416295821757975, phi_a_st: -0.2000464091174538, dphi_b: -0.039264626393372574, dphi_k_st: 0.07209891732717259, dphi_k_sw: -0.03049861892981798, dphi_a_st: -0.007454614669151207, bias: -0.45543080887389775}
      inter_leg: {phi_t_st: -0.058744446826414, phi_il: -0.01585268389479064, phi_k_st: 0.039542080482467816, phi_k_sw: -0.13429484431562025, phi_a_st: 0.01888538898440949, dphi_il: -0.1421549491667267, bias: 0.46340799974933955}
      stance_knee: {phi_k_st: 0.0240512449756086, dphi_k_st: 0.08240566220600988, bias: 0.058810050816846864}
      swing_knee: {phi_k_sw: 0.09793664943249775, dphi_k_sw: -0.0010495918509147752, bias: -0.14211614690977759}
      stance_ankle: {phi_b: -0.04772464036574703, phi_k_st: 0.016265784644607865, phi_a_st: 0.059951749799208295, phi_a_sw: 0.10293046830425022, dphi_t_st: -0.04853306013490372, dphi_il: -0.02387315353498371, dphi_k_st: 0.032893659784763274, dphi_a_st: -0.0008974604782891094, dphi_a_sw: -0.00474193395371948, bias: -0.5683305351980739}
      swing_ankle: {phi_a_sw: -0.05765314815729889, dphi_a_sw: -0.04910054905645353, bias: 0.06874720281748553}
      hip_adduction: {phi_a_st: 0.1208178317218275, dphi_a_st: -0.05337136618739123, phi_roll: 0.0121684297168108, phi_yaw: -0.1079100097762491, phi_add: 0.1304480028991841, dphi_roll: 0.1458170835358245, dphi_yaw: 0.03498781633559185, dphi_add: -0.04632037733519805, bias: 0.176852781926455}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168010599879538, inter_leg: 0.996104233186165, stance_knee: 0.9653927933450713, swing_knee: 0.8358948199980151, stance_ankle: 1.0125816440756437, swing_ankle: 1.0353553323812181, hip_adduction: 1.006048964375819}
    pd_gains:
      upper_body: {kp: 36.90925061813099, kd: 1.1072354074045867}
      inter_leg: {kp: 28.051165952923203, kd: 0.20644218601984216}
      stance_knee: {kp: 39.6188880573678, kd: 1.319142390637269}
      swing_knee: {kp: 2.7627418266528543, kd: 0.14413338808151122}
      stance_ankle: {kp: 34.417693468073956, kd: 0.42038269476751794}
      swing_ankle: {kp: 6.790007252477848, kd: 0.4265819812119958}
      hip_adduction: {kp: 15.538621687980582, kd: 1.0009658833469115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06136517340551169, phi_a_st: -0.19209985782112457, dphi_b: -0.026522829888767883, dphi_k_st: 0.060108616502520286, dphi_k_sw: -0.023606121820975136, dphi_a_st: 0.011433811169986489, bias: -0.4659893590790267}
      inter_leg: {phi_t_st: -0.05608713424921131, phi_il: -0.014955443544491024, phi_k_st: 0.049357272685179636, phi_k_sw: -0.14528291035799074, phi_a_st: 0.022552335023106933, dphi_il: -0.13834655111136998, bias: 0.49410961991651736}
      stance_knee: {phi_k_st: 0.009804587628778496, dphi_k_st: 0.10678509373436162, bias: 0.05040355025474549}
      swing_knee: {phi_k_sw: 0.08299446325416157, dphi_k_sw: -0.004219561993779562, bias: -0.13441038393465182}
      stance_ankle: {phi_b: -0.04769325848353466, phi_k_st: 0.03356097157181563, phi_a_st: 0.07385919110953254, phi_a_sw: 0.1068991779392829, dphi_t_st: -0.02775330449678566, dphi_il: -0.03504141882342571, dphi_k_st: 0.04174759226680206, dphi_a_st: 0.009413739174539946, dphi_a_sw: -0.00254289554920475, bias: -0.5569881074063281}
      swing_ankle: {phi_a_sw: -0.08771904021597472, dphi_a_sw: -0.06993567775558925, bias: 0.05469785144325089}
      hip_adduction: {phi_a_st: 0.09960409666406253, dphi_a_st: -0.041867191587955654, phi_roll: 0.014156394809464365, phi_yaw: -0.08294367667076417, phi_add: 0.14539691587685513, dphi_roll: 0.15112803696692098, dphi_yaw: 0.07161757427912838, dphi_add: -0.07605696417062273, bias: 0.1637859567628659}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410307264588599, inter_leg: 1.0633240262425063, stance_knee: 0.9630407634196915, swing_knee: 0.9313716594452673, stance_ankle: 1.032444783684726, swing_ankle: 0.9989903240189257, hip_adduction: 1.0294660119804215}
    pd_gains:
      upper_body: {kp: 36.87955811233546, kd: 1.085096694391652}
      inter_leg: {kp: 28.04388428857479, kd: 0.1861685764957719}
      stance_knee: {kp: 39.57636755527836, kd: 1.2958016018515202}
      swing_knee: {kp: 2.7331699279788606, kd: 0.11328968481749102}
      stance_ankle: {kp: 34.45149033972689, kd: 0.4043255902072996}
      swing_ankle: {kp: 6.778331380018595, kd: 0.4181384353650205}
      hip_adduction: {kp: 15.562190971288521, kd: 1.041269564588482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0695517367394221, phi_a_st: -0.1906651867906264, dphi_b: -0.028904463120349624, dphi_k_st: 0.04972953425676876, dphi_k_sw: -0.036533591228988437, dphi_a_st: -0.008246204547926206, bias: -0.4425595387916574}
      inter_leg: {phi_t_st: -0.05581798823927297, phi_il: -0.021049904137580726, phi_k_st: 0.04858099355000873, phi_k_sw: -0.13409648064373858, phi_a_st: 0.02803491114443818, dphi_il: -0.13737636006438447, bias: 0.4692570007348299}
      stance_knee: {phi_k_st: 0.04471661735538639, dphi_k_st: 0.09864462709060225, bias: 0.06484141137657977}
      swing_knee: {phi_k_sw: 0.10034072806611959, dphi_k_sw: -0.014118987274199385, bias: -0.12838562728485522}
      stance_ankle: {phi_b: -0.05198144221031843, phi_k_st: 0.010407549892501675, phi_a_st: 0.044952399139313676, phi_a_sw: 0.09162211847831395, dphi_t_st: -0.056069080506484535, dphi_il: -0.03596052678162868, dphi_k_st: -0.016139169198212955, dphi_a_st: 0.0133440358559303, dphi_a_sw: -0.004792335126057888, bias: -0.5596082294883074}
      swing_ankle: {phi_a_sw: -0.052462957352888674, dphi_a_sw: -0.0465264696862166, bias: 0.06903823605888379}
      hip_adduction: {phi_a_st: 0.10794984718267175, dphi_a_st: -0.048691102745984496, phi_roll: 0.019768473858680257, phi_yaw: -0.08991514486980264, phi_add: 0.134688517917231, dphi_roll: 0.13433822528447187, dphi_yaw: 0.021724332801693207, dphi_add: -0.10270989331369598, bias: 0.17273511562039442}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230465834897384, inter_leg: 1.0026838117485015, stance_knee: 0.9489810214092684, swing_knee: 0.829637012671875, stance_ankle: 1.0178074838466324, swing_ankle: 1.0217070746182446, hip_adduction: 1.0234165948938718}
    pd_gains:
      upper_body: {kp: 36.898756756920854, kd: 1.1085081286768668}
      inter_leg: {kp: 28.05205428291981, kd: 0.213979604302575}
      stance_knee: {kp: 39.627254450701784, kd: 1.3298443621119116}
      swing_knee: {kp: 2.757357111549277, kd: 0.13546680798108965}
      stance_ankle: {kp: 34.42277279070014, kd: 0.3970999201603748}
      swing_ankle: {kp: 6.786220443417203, kd: 0.4121055763127569}
      hip_adduction: {kp: 15.532304998327138, kd: 1.003130706721543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06133901206589423, phi_a_st: -0.18120214162729922, dphi_b: -0.010293427773019679, dphi_k_st: 0.05527688642308756, dphi_k_sw: -0.027404370152902452, dphi_a_st: 0.0008135697472004492, bias: -0.45168487535531154}
      inter_leg: {phi_t_st: -0.05200567447401761, phi_il: -0.01053363686029037, phi_k_st: 0.04859399042594795, phi_k_sw: -0.13780782457362584, phi_a_st: 0.022462779029884247, dphi_il: -0.15426613985954105, bias: 0.48941107655334143}
      stance_knee: {phi_k_st: 0.028876387894956612, dphi_k_st: 0.07582771052607327, bias: 0.0412956594598307}
      swing_knee: {phi_k_sw: 0.11151652686717699, dphi_k_sw: -0.024041074109032605, bias: -0.12691448035987676}
      stance_ankle: {phi_b: -0.05192959914459244, phi_k_st: 0.002910233913338225, phi_a_st: 0.07050583999393588, phi_a_sw: 0.10714767770800572, dphi_t_st: -0.03584101438496212, dphi_il: -0.029464740149930033, dphi_k_st: 0.04490329897878621, dphi_a_st: 0.028853714092808083, dphi_a_sw: -0.015439746836123052, bias: -0.5671628483251838}
      swing_ankle: {phi_a_sw: -0.02300596348547316, dphi_a_sw: -0.06378555734561077, bias: 0.06112260658602186}
      hip_adduction: {phi_a_st: 0.09787233752305831, dphi_a_st: -0.0708350651637403, phi_roll: 0.017498356545509554, phi_yaw: -0.09984562384465295, phi_add: 0.13138752939472834, dphi_roll: 0.15361168925522622, dphi_yaw: 0.05393438912856147, dphi_add: -0.09272248908127402, bias: 0.18462897265596492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189117980583923, inter_leg: 0.9991627969547432, stance_knee: 0.9496217237724733, swing_knee: 0.8314854102901629, stance_ankle: 1.019913914375096, swing_ankle: 1.032244918430973, hip_adduction: 1.0177405214937754}
    pd_gains:
      upper_body: {kp: 36.87021093653807, kd: 1.1019076979968014}
      inter_leg: {kp: 28.05116970398104, kd: 0.21187754744002038}
      stance_knee: {kp: 39.61524072466432, kd: 1.3229721037677982}
      swing_knee: {kp: 2.7496353371296633, kd: 0.10840751249357748}
      stance_ankle: {kp: 34.420933663355484, kd: 0.4233246183171718}
      swing_ankle: {kp: 6.78688787805102, kd: 0.4228671988550724}
      hip_adduction: {kp: 15.527942776269253, kd: 1.006259641915076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07015366811316917, phi_a_st: -0.19642729408910783, dphi_b: -0.031815999931058984, dphi_k_st: 0.04139416419900872, dphi_k_sw: -0.012705633396179746, dphi_a_st: 0.007671123703893912, bias: -0.44616920667776894}
      inter_leg: {phi_t_st: -0.0534984755919072, phi_il: -0.04088106228565537, phi_k_st: 0.04916804090234606, phi_k_sw: -0.14026570177041967, phi_a_st: 0.02487198603744364, dphi_il: -0.14683261468507125, bias: 0.491331710443447}
      stance_knee: {phi_k_st: 0.03495015587522318, dphi_k_st: 0.10981051540825536, bias: 0.045030049878386824}
      swing_knee: {phi_k_sw: 0.09132303784196642, dphi_k_sw: -0.00251440554440103, bias: -0.11611861662544333}
      stance_ankle: {phi_b: -0.047771503058557103, phi_k_st: 0.031208605263246175, phi_a_st: 0.07295391106093198, phi_a_sw: 0.10688661827169199, dphi_t_st: -0.026637796349341637, dphi_il: -0.010580309154514652, dphi_k_st: 0.030515331969982032, dphi_a_st: 0.005584809626878513, dphi_a_sw: 0.00940707781937437, bias: -0.552314794517566}
      swing_ankle: {phi_a_sw: -0.07845280322541223, dphi_a_sw: -0.05575772137773605, bias: 0.06462762746290271}
      hip_adduction: {phi_a_st: 0.09925183634398539, dphi_a_st: -0.056706105785763336, phi_roll: 0.02078079778983363, phi_yaw: -0.08531276357878151, phi_add: 0.13736258420913194, dphi_roll: 0.15320139799410146, dphi_yaw: 0.04904721182666433, dphi_add: -0.08059199243399376, bias: 0.18216266059797545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.912003847371295, inter_leg: 1.0119799244748384, stance_knee: 0.9599176375878854, swing_knee: 0.910393501749271, stance_ankle: 1.0193355336791963, swing_ankle: 1.0346385584240974, hip_adduction: 1.006741689662995}
    pd_gains:
      upper_body: {kp: 36.881363681285514, kd: 1.1024406730754595}
      inter_leg: {kp: 28.077230484414127, kd: 0.18502517705330168}
      stance_knee: {kp: 39.61384746785807, kd: 1.2803294649125077}
      swing_knee: {kp: 2.7419737901263557, kd: 0.11236240234913979}
      stance_ankle: {kp: 34.42659426765524, kd: 0.39180196281315705}
      swing_ankle: {kp: 6.775713915454275, kd: 0.43064739763528215}
      hip_adduction: {kp: 15.58447576281644, kd: 1.041224475076064}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05566791865587181, phi_a_st: -0.1959775798724058, dphi_b: -0.036087886055063814, dphi_k_st: 0.07053019048791402, dphi_k_sw: 0.011554645948028009, dphi_a_st: 0.01949372314186433, bias: -0.44063679003956846}
      inter_leg: {phi_t_st: -0.030671731902192204, phi_il: -0.022253735006652932, phi_k_st: 0.0357098978650229, phi_k_sw: -0.13056673690086557, phi_a_st: 0.027709535249620363, dphi_il: -0.12492494819666422, bias: 0.4892962162381554}
      stance_knee: {phi_k_st: 0.01266592012584808, dphi_k_st: 0.08397667697128264, bias: 0.06940855887168126}
      swing_knee: {phi_k_sw: 0.10015529242684426, dphi_k_sw: -0.006122081064029742, bias: -0.11771867531631125}
      stance_ankle: {phi_b: -0.028141815653906672, phi_k_st: 0.03862277118163928, phi_a_st: 0.03593061925847094, phi_a_sw: 0.11261488505285987, dphi_t_st: -0.06075554739956907, dphi_il: -0.03423093547160514, dphi_k_st: 0.0003803558675087326, dphi_a_st: 0.011447443797706222, dphi_a_sw: 0.009387522467740668, bias: -0.5797852336099547}
      swing_ankle: {phi_a_sw: -0.08096158874479827, dphi_a_sw: -0.0646241413839177, bias: 0.051650804852499815}
      hip_adduction: {phi_a_st: 0.10217028409829841, dphi_a_st: -0.0717464720292102, phi_roll: 0.03735290699183576, phi_yaw: -0.11651805181422929, phi_add: 0.1133897803362417, dphi_roll: 0.13795641312343804, dphi_yaw: 0.044643063255253204, dphi_add: -0.10244232520971354, bias: 0.17058876958377914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9418348236585449, inter_leg: 1.0504592673123005, stance_knee: 0.978182818725094, swing_knee: 0.9522145599178329, stance_ankle: 1.0169119720566475, swing_ankle: 1.031169393972073, hip_adduction: 1.0312299163695953}
    pd_gains:
      upper_body: {kp: 36.91726695300826, kd: 1.0736659594728286}
      inter_leg: {kp: 28.056652530256365, kd: 0.18394383777596535}
      stance_knee: {kp: 39.59802184930421, kd: 1.2942173807073887}
      swing_knee: {kp: 2.747774977280775, kd: 0.0993043773307282}
      stance_ankle: {kp: 34.41572349137726, kd: 0.40569819397300905}
      swing_ankle: {kp: 6.801011122954903, kd: 0.43170280580214154}
      hip_adduction: {kp: 15.569119861021068, kd: 1.0429649294786316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04568922446408891, phi_a_st: -0.2089406137026152, dphi_b: -0.020505058177741627, dphi_k_st: 0.0572213265479294, dphi_k_sw: -0.012309465593870824, dphi_a_st: -0.009317803726720853, bias: -0.4655942540044943}
      inter_leg: {phi_t_st: -0.04578733994352316, phi_il: -0.011892390577349725, phi_k_st: 0.04698118204716133, phi_k_sw: -0.1340129356344769, phi_a_st: 0.02667931509790982, dphi_il: -0.14873689642992574, bias: 0.4877732447180232}
      stance_knee: {phi_k_st: 0.026645473682620487, dphi_k_st: 0.10444477293319433, bias: 0.0731929038682605}
      swing_knee: {phi_k_sw: 0.09809173452656701, dphi_k_sw: 0.001194181094194714, bias: -0.13759756670837084}
      stance_ankle: {phi_b: -0.029214447197534008, phi_k_st: 0.01497539604053964, phi_a_st: 0.04088328083223402, phi_a_sw: 0.09058489569625879, dphi_t_st: -0.07166905439610953, dphi_il: -0.040205067394634246, dphi_k_st: 0.028107656161271442, dphi_a_st: 0.037390500884601316, dphi_a_sw: 0.01039712935159127, bias: -0.5605597214097786}
      swing_ankle: {phi_a_sw: -0.07033907136600091, dphi_a_sw: -0.03838914750338295, bias: 0.07390388189296372}
      hip_adduction: {phi_a_st: 0.11730468208791865, dphi_a_st: -0.06370725529335329, phi_roll: 0.05581955093377197, phi_yaw: -0.09794273581516241, phi_add: 0.15543948332641944, dphi_roll: 0.14575750617004712, dphi_yaw: 0.08360743705076598, dphi_add: -0.08878975919038322, bias: 0.16985322001434072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9209530892978537, inter_leg: 1.0314997201283398, stance_knee: 0.9577092105262065, swing_knee: 0.8293570574345933, stance_ankle: 1.0164348048066423, swing_ankle: 1.016135233865516, hip_adduction: 1.0027334811757178}
    pd_gains:
      upper_body: {kp: 36.90647603097379, kd: 1.1229904463327571}
      inter_leg: {kp: 28.067585080453558, kd: 0.2062425836083014}
      stance_knee: {kp: 39.61459545079768, kd: 1.32114531170009}
      swing_knee: {kp: 2.7500388511384126, kd: 0.1576881344852847}
      stance_ankle: {kp: 34.41654674366033, kd: 0.3965220918221144}
      swing_ankle: {kp: 6.721567310155698, kd: 0.4126623529227096}
      hip_adduction: {kp: 15.582722211088148, kd: 1.0112020929564753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05241166155680723, phi_a_st: -0.18167723532350355, dphi_b: -0.020692505343777527, dphi_k_st: 0.049304729985500784, dphi_k_sw: 0.015035337290363276, dphi_a_st: 0.003291547558503837, bias: -0.44219240906240015}
      inter_leg: {phi_t_st: -0.05042638453896903, phi_il: 0.0007175542419081736, phi_k_st: 0.05448280890781734, phi_k_sw: -0.13455638505132694, phi_a_st: 0.039189841718869446, dphi_il: -0.16392074997886438, bias: 0.5017159786213846}
      stance_knee: {phi_k_st: 0.01239383222041079, dphi_k_st: 0.11981493534457925, bias: 0.04900311523929394}
      swing_knee: {phi_k_sw: 0.10281414647274596, dphi_k_sw: -0.017567377339659247, bias: -0.13653346329971494}
      stance_ankle: {phi_b: -0.033243140976778884, phi_k_st: 0.022439325459781615, phi_a_st: 0.09114240120836614, phi_a_sw: 0.10450679415408835, dphi_t_st: -0.016853886900761346, dphi_il: -0.030758703900525493, dphi_k_st: 0.004700342347709819, dphi_a_st: 0.004724235943648703, dphi_a_sw: 0.00662842350918237, bias: -0.5530602070308585}
      swing_ankle: {phi_a_sw: -0.08740261306916809, dphi_a_sw: -0.06406152365256182, bias: 0.053897368841088145}
      hip_adduction: {phi_a_st: 0.1133444370689168, dphi_a_st: -0.047051940994846844, phi_roll: 0.042975647080301944, phi_yaw: -0.09567469782786901, phi_add: 0.13831058162552112, dphi_roll: 0.14390882567325605, dphi_yaw: 0.03256355725980041, dphi_add: -0.09038250241228243, bias: 0.15489324300515592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9090946654806947, inter_leg: 1.0715728647640008, stance_knee: 0.9573091064574235, swing_knee: 0.927859597754681, stance_ankle: 1.0444385216017507, swing_ankle: 1.0243304000210536, hip_adduction: 1.0324410589678055}
    pd_gains:
      upper_body: {kp: 36.925531196065144, kd: 1.0934745671419768}
      inter_leg: {kp: 28.05813944871201, kd: 0.2092993118317476}
      stance_knee: {kp: 39.61255134641492, kd: 1.2972934305993173}
      swing_knee: {kp: 2.7490971729786264, kd: 0.08503907803890356}
      stance_ankle: {kp: 34.41275566912386, kd: 0.4228629234329001}
      swing_ankle: {kp: 6.77942321570826, kd: 0.4261864305045893}
      hip_adduction: {kp: 15.543620567410052, kd: 1.0305580469189832}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062236011437884216, phi_a_st: -0.19891562396647938, dphi_b: -0.031804935492973335, dphi_k_st: 0.05328119373034866, dphi_k_sw: -0.011165725705808337, dphi_a_st: 0.010666219543307612, bias: -0.43806231474369667}
      inter_leg: {phi_t_st: -0.05607852461644514, phi_il: -0.011611412728157067, phi_k_st: 0.032643183674351706, phi_k_sw: -0.13670031463994017, phi_a_st: 0.04185733473803807, dphi_il: -0.16086163667117642, bias: 0.47623479214041076}
      stance_knee: {phi_k_st: 0.029751832987017827, dphi_k_st: 0.11118242644283302, bias: 0.053375670984769516}
      swing_knee: {phi_k_sw: 0.07894334723686479, dphi_k_sw: -0.021821857496383927, bias: -0.12188511364716198}
      stance_ankle: {phi_b: -0.0565491742438165, phi_k_st: 0.0055812820572599155, phi_a_st: 0.046138554382244124, phi_a_sw: 0.09154053212215385, dphi_t_st: -0.04811150852289134, dphi_il: -0.028852722151307283, dphi_k_st: -0.009505989364579994, dphi_a_st: -0.007326398629209266, dphi_a_sw: 0.008637742596358142, bias: -0.5206879580204395}
      swing_ankle: {phi_a_sw: -0.061826286094374544, dphi_a_sw: -0.05129725756850113, bias: 0.09094332640460182}
      hip_adduction: {phi_a_st: 0.09343552411922236, dphi_a_st: -0.07228852118557097, phi_roll: 0.019491484007031667, phi_yaw: -0.1055771174998184, phi_add: 0.14391493288639207, dphi_roll: 0.13904491664608368, dphi_yaw: 0.014167350381054863, dphi_add: -0.10137270503756761, bias: 0.17592633639812988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148448273117523, inter_leg: 1.0141727735591874, stance_knee: 0.9779839955171812, swing_knee: 0.8103246950917892, stance_ankle: 1.031298220420502, swing_ankle: 1.0155576012715195, hip_adduction: 1.0069271526531094}
    pd_gains:
      upper_body: {kp: 36.90092470871594, kd: 1.1188470634986705}
      inter_leg: {kp: 28.046781849373005, kd: 0.19793590973796468}
      stance_knee: {kp: 39.605619592478604, kd: 1.326508980258173}
      swing_knee: {kp: 2.7551769048683723, kd: 0.135090272402237}
      stance_ankle: {kp: 34.43041006066085, kd: 0.39934595848672805}
      swing_ankle: {kp: 6.782384297427564, kd: 0.4299430395808717}
      hip_adduction: {kp: 15.55238892980335, kd: 1.0291221230789052}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0492849504477343, phi_a_st: -0.19815874099698944, dphi_b: -0.023145339669698804, dphi_k_st: 0.04873382956419302, dphi_k_sw: -0.019693347587744697, dphi_a_st: -0.007408596639057813, bias: -0.46037871883470327}
      inter_leg: {phi_t_st: -0.048498079737340063, phi_il: -0.028645950467789803, phi_k_st: 0.0538229094547366, phi_k_sw: -0.13161248628290367, phi_a_st: 0.029038116483677552, dphi_il: -0.1411126950056743, bias: 0.4857642741843402}
      stance_knee: {phi_k_st: 0.012614002148359962, dphi_k_st: 0.09372018293864154, bias: 0.06922685549098044}
      swing_knee: {phi_k_sw: 0.1032225515831441, dphi_k_sw: -0.006909662056511293, bias: -0.12123777595871536}
      stance_ankle: {phi_b: -0.029924320439608586, phi_k_st: 0.031342928093562636, phi_a_st: 0.04923075852774422, phi_a_sw: 0.08965807167671454, dphi_t_st: -0.04884748349685935, dphi_il: -0.030478221204419752, dphi_k_st: -0.012366016176758575, dphi_a_st: 0.022496000303067178, dphi_a_sw: -0.014126482864249754, bias: -0.5599246061462265}
      swing_ankle: {phi_a_sw: -0.04118302755476102, dphi_a_sw: -0.060483306802330175, bias: 0.07464795941696255}
      hip_adduction: {phi_a_st: 0.13685387461219728, dphi_a_st: -0.07195211181039628, phi_roll: 0.03203407446370311, phi_yaw: -0.10649314296638, phi_add: 0.15264657965759015, dphi_roll: 0.13835419946319646, dphi_yaw: 0.037223976696827775, dphi_add: -0.08704417705667424, bias: 0.2044910094371185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9459843378983496, inter_leg: 1.014438875057322, stance_knee: 0.9695056612076076, swing_knee: 0.8270858813242385, stance_ankle: 1.0163702443611027, swing_ankle: 1.0240902166941404, hip_adduction: 1.0059760261046695}
    pd_gains:
      upper_body: {kp: 36.87450502650734, kd: 1.1021184102390746}
      inter_leg: {kp: 28.05547108130452, kd: 0.19730039517020728}
      stance_knee: {kp: 39.59958703561808, kd: 1.326270935770992}
      swing_knee: {kp: 2.7467810003722044, kd: 0.11182579699949323}
      stance_ankle: {kp: 34.444601808094035, kd: 0.40698939162442216}
      swing_ankle: {kp: 6.785328724349087, kd: 0.4224480377957957}
      hip_adduction: {kp: 15.554371675582017, kd: 1.041237652319281}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05806875803328991, phi_a_st: -0.19274197789419925, dphi_b: -0.026545826759187194, dphi_k_st: 0.05150683055951118, dphi_k_sw: -0.02226782321258971, dphi_a_st: 0.005403801806107727, bias: -0.4512036437441597}
      inter_leg: {phi_t_st: -0.04874619966026025, phi_il: -0.04146193902949018, phi_k_st: 0.030299635097949047, phi_k_sw: -0.14584028652553166, phi_a_st: 0.01282529735010685, dphi_il: -0.1435517462175248, bias: 0.5043348744737232}
      stance_knee: {phi_k_st: 0.022586866416513834, dphi_k_st: 0.07780895229267401, bias: 0.06073628321252359}
      swing_knee: {phi_k_sw: 0.10003569034266915, dphi_k_sw: -0.016902523242272153, bias: -0.1172909641657968}
      stance_ankle: {phi_b: -0.031696076428566075, phi_k_st: 0.03719645986132278, phi_a_st: 0.045043669877952816, phi_a_sw: 0.1105423431337189, dphi_t_st: -0.05012070732264256, dphi_il: -0.008160908954610385, dphi_k_st: -0.02046267036102034, dphi_a_st: -0.0018682583040255957, dphi_a_sw: 0.008124823413833013, bias: -0.5699195750073779}
      swing_ankle: {phi_a_sw: -0.07736498108055329, dphi_a_sw: -0.05759586815814698, bias: 0.06830494206976741}
      hip_adduction: {phi_a_st: 0.12912689822353224, dphi_a_st: -0.06127703703309058, phi_roll: 0.020998880842526282, phi_yaw: -0.08480810410941124, phi_add: 0.12104962942630315, dphi_roll: 0.145600997684476, dphi_yaw: 0.09173896909385848, dphi_add: -0.08058755854670852, bias: 0.1838356671703644}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9146282765880461, inter_leg: 1.0105273071012897, stance_knee: 0.9675994979387977, swing_knee: 0.824271438834394, stance_ankle: 1.0226929668562863, swing_ankle: 1.0278180668270656, hip_adduction: 1.0194720054351618}
    pd_gains:
      upper_body: {kp: 36.8989279825119, kd: 1.0979873997667724}
      inter_leg: {kp: 28.050399469091573, kd: 0.1906931546844278}
      stance_knee: {kp: 39.619312174139246, kd: 1.3288944071185103}
      swing_knee: {kp: 2.772703124905884, kd: 0.1171034571642031}
      stance_ankle: {kp: 34.44958716873511, kd: 0.3828771325764627}
      swing_ankle: {kp: 6.783408322428481, kd: 0.439582947988461}
      hip_adduction: {kp: 15.556034008813523, kd: 1.030182869990924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0577402937450891, phi_a_st: -0.192754658462982, dphi_b: -0.030641166781084556, dphi_k_st: 0.07839301006099038, dphi_k_sw: -0.0035487323709306705, dphi_a_st: 0.01340043398275674, bias: -0.43882278927925583}
      inter_leg: {phi_t_st: -0.031170033502304843, phi_il: -0.025257944304104784, phi_k_st: 0.050655593006174095, phi_k_sw: -0.1184662835354072, phi_a_st: 0.02048802793907997, dphi_il: -0.15139328609070596, bias: 0.5045158526552787}
      stance_knee: {phi_k_st: 0.044164674427926716, dphi_k_st: 0.07243256764911447, bias: 0.043691086044098215}
      swing_knee: {phi_k_sw: 0.10984604181121306, dphi_k_sw: -0.01570999516268108, bias: -0.1123932046191751}
      stance_ankle: {phi_b: -0.04973400600605332, phi_k_st: -0.0059353682870943135, phi_a_st: 0.061133037099810945, phi_a_sw: 0.10480854131354625, dphi_t_st: -0.0506742877425853, dphi_il: -0.012580838926298694, dphi_k_st: 0.028075558506621835, dphi_a_st: 0.01009948987821601, dphi_a_sw: 0.0008308671869609788, bias: -0.5725973358386481}
      swing_ankle: {phi_a_sw: -0.06480653135462189, dphi_a_sw: -0.07165036555471839, bias: 0.06422207869093752}
      hip_adduction: {phi_a_st: 0.13875025204994815, dphi_a_st: -0.06765380880557895, phi_roll: 0.007532229224988913, phi_yaw: -0.07944867733765325, phi_add: 0.12198822495938624, dphi_roll: 0.14249701366392248, dphi_yaw: 0.049624825675748406, dphi_add: -0.041639115676687696, bias: 0.18056132076526102}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9738623148931779, inter_leg: 1.0249931828487475, stance_knee: 0.9684827532664912, swing_knee: 0.8327049444186485, stance_ankle: 1.0191399653942759, swing_ankle: 1.022042983392803, hip_adduction: 1.0206385008993606}
    pd_gains:
      upper_body: {kp: 36.87343536188005, kd: 1.1127069903581348}
      inter_leg: {kp: 28.057362587888786, kd: 0.20716056171962433}
      stance_knee: {kp: 39.63057086833344, kd: 1.2786459294950059}
      swing_knee: {kp: 2.7435076021556446, kd: 0.11689483592429598}
      stance_ankle: {kp: 34.42909396928672, kd: 0.3955152417281051}
      swing_ankle: {kp: 6.775991507437539, kd: 0.4323133185954876}
      hip_adduction: {kp: 15.561617787365439, kd: 1.0181563173374473}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07581857195006818, phi_a_st: -0.20515150737145915, dphi_b: -0.03203334904747182, dphi_k_st: 0.07614986844291846, dphi_k_sw: 0.009744546873622912, dphi_a_st: -0.004243534201356558, bias: -0.4560749829993443}
      inter_leg: {phi_t_st: -0.04131333909939746, phi_il: -0.022196248712006317, phi_k_st: 0.056854620021604296, phi_k_sw: -0.1537582760012389, phi_a_st: 0.028200321410164514, dphi_il: -0.13486455316355556, bias: 0.46802583498016215}
      stance_knee: {phi_k_st: 0.017088843547446837, dphi_k_st: 0.07488721536963355, bias: 0.06873271131327735}
      swing_knee: {phi_k_sw: 0.059223280420561554, dphi_k_sw: -0.0035398202188288317, bias: -0.11953286667554541}
      stance_ankle: {phi_b: -0.023582977825521767, phi_k_st: 0.029813198745357112, phi_a_st: 0.057301706479794566, phi_a_sw: 0.11009906025513344, dphi_t_st: -0.06242508252279395, dphi_il: -0.033653857667399506, dphi_k_st: -0.000708218925280702, dphi_a_st: 0.01061674640403791, dphi_a_sw: 0.013046633239305407, bias: -0.5438554596650907}
      swing_ankle: {phi_a_sw: -0.08514933201647802, dphi_a_sw: -0.05042586428501648, bias: 0.05795957655193721}
      hip_adduction: {phi_a_st: 0.13204527326784504, dphi_a_st: -0.04839991005346092, phi_roll: 0.015599609572623165, phi_yaw: -0.09985849965473288, phi_add: 0.1359010114707075, dphi_roll: 0.13564235467525965, dphi_yaw: 0.06426329062574741, dphi_add: -0.06794164459034022, bias: 0.16302873380841704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9173110892304386, inter_leg: 1.0135859091910602, stance_knee: 0.9663356102580799, swing_knee: 0.8351715403593828, stance_ankle: 1.018102501628471, swing_ankle: 1.0281574940593545, hip_adduction: 0.9961648955563719}
    pd_gains:
      upper_body: {kp: 36.888384877732356, kd: 1.0983524225987733}
      inter_leg: {kp: 28.065376657312815, kd: 0.22404577559679859}
      stance_knee: {kp: 39.61833921257998, kd: 1.3176109220629113}
      swing_knee: {kp: 2.747744144734132, kd: 0.10684240987098224}
      stance_ankle: {kp: 34.42061648950813, kd: 0.35624183352887234}
      swing_ankle: {kp: 6.727241865832282, kd: 0.41049373903305025}
      hip_adduction: {kp: 15.582134162926206, kd: 1.0231916836663073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05959264157770133, phi_a_st: -0.2005503541734652, dphi_b: -0.02645244006770156, dphi_k_st: 0.08170848010664414, dphi_k_sw: -0.01251245995112344, dphi_a_st: 0.01930407431282084, bias: -0.4426122973649355}
      inter_leg: {phi_t_st: -0.053609722797892986, phi_il: -0.03150188855376202, phi_k_st: 0.05035814970692378, phi_k_sw: -0.11742456077863388, phi_a_st: 0.05089508477149027, dphi_il: -0.1555696311434925, bias: 0.4949830595037825}
      stance_knee: {phi_k_st: 0.008435531859743557, dphi_k_st: 0.10320719271109677, bias: 0.05719691698918455}
      swing_knee: {phi_k_sw: 0.09578217882331494, dphi_k_sw: -0.013741300818434934, bias: -0.1318119163427019}
      stance_ankle: {phi_b: -0.07679610776064406, phi_k_st: 0.0027344375320717262, phi_a_st: 0.07010637848539564, phi_a_sw: 0.08171056965679169, dphi_t_st: -0.0200706371995059, dphi_il: -0.028354307368262856, dphi_k_st: 0.007068125709833104, dphi_a_st: 0.011481341684603057, dphi_a_sw: -0.005636050961892019, bias: -0.5410893268895305}
      swing_ankle: {phi_a_sw: -0.058257173406196724, dphi_a_sw: -0.05916571177398639, bias: 0.05107137534558474}
      hip_adduction: {phi_a_st: 0.12047519673476977, dphi_a_st: -0.06093546377515528, phi_roll: 0.03845028105271561, phi_yaw: -0.11072853853919759, phi_add: 0.143980602040091, dphi_roll: 0.13219619371268898, dphi_yaw: 0.04517132831055401, dphi_add: -0.0956105403917615, bias: 0.20157754496479816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561563091635844, inter_leg: 1.0770459326714057, stance_knee: 0.9643420457773136, swing_knee: 0.9372708323784782, stance_ankle: 1.0114702150121857, swing_ankle: 1.035143849236988, hip_adduction: 1.0240690569249968}
    pd_gains:
      upper_body: {kp: 36.889629975422814, kd: 1.0927280793015306}
      inter_leg: {kp: 28.048621311643814, kd: 0.18851570086386565}
      stance_knee: {kp: 39.583879181743264, kd: 1.3219838883809576}
      swing_knee: {kp: 2.767526181392635, kd: 0.10913243977830751}
      stance_ankle: {kp: 34.437099524778795, kd: 0.3943366934350844}
      swing_ankle: {kp: 6.771871947130774, kd: 0.42345649849708544}
      hip_adduction: {kp: 15.564728341614703, kd: 1.0321033213388928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06246660414092651, phi_a_st: -0.19225534409941153, dphi_b: -0.033084793004190254, dphi_k_st: 0.07262358132554222, dphi_k_sw: -0.009918301462722351, dphi_a_st: -0.011223602962103452, bias: -0.44757751813885954}
      inter_leg: {phi_t_st: -0.06844922578829953, phi_il: -0.016870910118455807, phi_k_st: 0.039765085362737686, phi_k_sw: -0.14146282277590716, phi_a_st: 0.01774682398597381, dphi_il: -0.13700952537781766, bias: 0.46896401790080294}
      stance_knee: {phi_k_st: 0.021841657602439713, dphi_k_st: 0.10348295949658151, bias: 0.07278653550756607}
      swing_knee: {phi_k_sw: 0.09767813642688429, dphi_k_sw: -0.022440773989808416, bias: -0.14301245573863375}
      stance_ankle: {phi_b: -0.047935957995230226, phi_k_st: -0.0028920711541478216, phi_a_st: 0.04994053029075229, phi_a_sw: 0.08951976925877297, dphi_t_st: -0.05519757229721317, dphi_il: -0.025352377116418016, dphi_k_st: -0.014557421071633998, dphi_a_st: -0.018779342745173386, dphi_a_sw: -0.004857040383820352, bias: -0.5160968102545089}
      swing_ankle: {phi_a_sw: -0.05755684742041651, dphi_a_sw: -0.040805078372563176, bias: 0.08287468185776195}
      hip_adduction: {phi_a_st: 0.09508024043421494, dphi_a_st: -0.07116858491441164, phi_roll: 0.010043810306931624, phi_yaw: -0.10446269678402796, phi_add: 0.13709446178715645, dphi_roll: 0.13392402358697642, dphi_yaw: 0.01696384755698423, dphi_add: -0.0908760503275891, bias: 0.171776702966622}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163294359514423, inter_leg: 0.9998279152522596, stance_knee: 0.9610204019734065, swing_knee: 0.8399095464201854, stance_ankle: 1.0353755800281577, swing_ankle: 1.0174277967291903, hip_adduction: 1.000381441144186}
    pd_gains:
      upper_body: {kp: 36.8647733918967, kd: 1.1251628558652729}
      inter_leg: {kp: 28.06868449575258, kd: 0.20761241779551234}
      stance_knee: {kp: 39.60865618064094, kd: 1.325513409295421}
      swing_knee: {kp: 2.752241657757477, kd: 0.10670047938873584}
      stance_ankle: {kp: 34.41498977908049, kd: 0.3883316186981598}
      swing_ankle: {kp: 6.804225394792473, kd: 0.4092207557693303}
      hip_adduction: {kp: 15.541597408130881, kd: 1.0029716345320026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06915665612194775, phi_a_st: -0.19369977707450797, dphi_b: -0.018105835768825136, dphi_k_st: 0.08637648197054389, dphi_k_sw: -0.022277100753775946, dphi_a_st: -0.01013227479732363, bias: -0.45489797897534695}
      inter_leg: {phi_t_st: -0.037988803490567956, phi_il: -0.017382565344914374, phi_k_st: 0.031826731639551104, phi_k_sw: -0.10799576880373776, phi_a_st: 0.04589499957229992, dphi_il: -0.15939446630329487, bias: 0.47989702234599513}
      stance_knee: {phi_k_st: 0.025102586808667723, dphi_k_st: 0.11096909127129727, bias: 0.059414403047213384}
      swing_knee: {phi_k_sw: 0.09092384993228145, dphi_k_sw: -0.009867660095821582, bias: -0.12433696791338492}
      stance_ankle: {phi_b: -0.05955296546764652, phi_k_st: 0.029981864358511332, phi_a_st: 0.06430385138837717, phi_a_sw: 0.08726900810563934, dphi_t_st: -0.022333635267958257, dphi_il: -0.029064290850517878, dphi_k_st: 0.013185889187188467, dphi_a_st: 0.010789207517314107, dphi_a_sw: 0.004085522012546158, bias: -0.5584399776435812}
      swing_ankle: {phi_a_sw: -0.05247672861173899, dphi_a_sw: -0.055318668775835717, bias: 0.06882285437744606}
      hip_adduction: {phi_a_st: 0.1079792317082724, dphi_a_st: -0.047502226041845876, phi_roll: 0.006210162105205545, phi_yaw: -0.09130783054079261, phi_add: 0.1275514749002449, dphi_roll: 0.14972503052879005, dphi_yaw: 0.06938692647482089, dphi_add: -0.08839330910542731, bias: 0.15352923412729857}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9912588498419173, inter_leg: 0.9974032399021076, stance_knee: 0.968458494947551, swing_knee: 0.8296386643243803, stance_ankle: 1.0280432982064356, swing_ankle: 1.0296310609992203, hip_adduction: 1.0038904599932776}
    pd_gains:
      upper_body: {kp: 36.857154096985234, kd: 1.1157816659127653}
      inter_leg: {kp: 28.064175445971074, kd: 0.20919181516256163}
      stance_knee: {kp: 39.62617325808465, kd: 1.3017213564439944}
      swing_knee: {kp: 2.7279904596712594, kd: 0.11090932318605952}
      stance_ankle: {kp: 34.433352423864044, kd: 0.40671228889160194}
      swing_ankle: {kp: 6.793803235452567, kd: 0.4280002019681051}
      hip_adduction: {kp: 15.556936551235706, kd: 1.0408311852179242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07130346266956168, phi_a_st: -0.15640872590160224, dphi_b: -0.03937747526836462, dphi_k_st: 0.0838133949808398, dphi_k_sw: -0.022793530632315907, dphi_a_st: -0.0026682013622575398, bias: -0.4609850639605051}
      inter_leg: {phi_t_st: -0.05297598133879554, phi_il: -0.034104167797097, phi_k_st: 0.060783433174609436, phi_k_sw: -0.14789102910754517, phi_a_st: 0.0649471824669079, dphi_il: -0.12612124679360212, bias: 0.47246059470891255}
      stance_knee: {phi_k_st: 0.020637042961673437, dphi_k_st: 0.08066187000697783, bias: 0.0644594245185368}
      swing_knee: {phi_k_sw: 0.060904636314477706, dphi_k_sw: -0.004260227276606551, bias: -0.13972904583773282}
      stance_ankle: {phi_b: -0.028434011793529994, phi_k_st: 0.02201839521144473, phi_a_st: 0.03282025213006743, phi_a_sw: 0.11462979366373956, dphi_t_st: -0.0501182422974074, dphi_il: -0.03253345908874884, dphi_k_st: 0.005602153718189312, dphi_a_st: -0.00075271090870271, dphi_a_sw: -0.011342881550865248, bias: -0.5385947218874404}
      swing_ankle: {phi_a_sw: -0.046577955096837036, dphi_a_sw: -0.049272401657526124, bias: 0.04208308717734232}
      hip_adduction: {phi_a_st: 0.14018731984480862, dphi_a_st: -0.05553856031437706, phi_roll: 0.021130253118068733, phi_yaw: -0.11320325186490107, phi_add: 0.12795109579362018, dphi_roll: 0.15020935282343859, dphi_yaw: 0.05893742807348608, dphi_add: -0.06277659496811447, bias: 0.18008202590885955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9126460800172259, inter_leg: 1.0332896903634656, stance_knee: 0.963630696991565, swing_knee: 0.9530664289213349, stance_ankle: 1.0288600955022562, swing_ankle: 1.0222676811978368, hip_adduction: 1.0050258545246225}
    pd_gains:
      upper_body: {kp: 36.86628362742765, kd: 1.1123928875205071}
      inter_leg: {kp: 28.066008127246356, kd: 0.2073580196784632}
      stance_knee: {kp: 39.602338988003936, kd: 1.3132791054915096}
      swing_knee: {kp: 2.7288984838924333, kd: 0.10974022404777165}
      stance_ankle: {kp: 34.433979116285855, kd: 0.39493631981713306}
      swing_ankle: {kp: 6.79624740047373, kd: 0.41447352555705796}
      hip_adduction: {kp: 15.560593844373937, kd: 1.0242173409989943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06093644123889413, phi_a_st: -0.19888129875472293, dphi_b: -0.03231933184991979, dphi_k_st: 0.055259140707758406, dphi_k_sw: -0.019848569730006427, dphi_a_st: 0.008117113047146584, bias: -0.4632178958949395}
      inter_leg: {phi_t_st: -0.03233719836489074, phi_il: -0.009745420261170014, phi_k_st: 0.04846453966778692, phi_k_sw: -0.1048886088363336, phi_a_st: 0.051738794543503275, dphi_il: -0.15891067251070082, bias: 0.4821976488243822}
      stance_knee: {phi_k_st: 0.023732229871311062, dphi_k_st: 0.10880131400480189, bias: 0.06211377916254395}
      swing_knee: {phi_k_sw: 0.08904555861065291, dphi_k_sw: -0.02438466157789025, bias: -0.12586312963633706}
      stance_ankle: {phi_b: -0.026723734251016797, phi_k_st: 0.005688601990945186, phi_a_st: 0.06766705521053008, phi_a_sw: 0.08292099133005396, dphi_t_st: -0.05668783025229764, dphi_il: -0.036581308177405, dphi_k_st: 0.000717524046381418, dphi_a_st: 0.016983140442959982, dphi_a_sw: -0.00836534933815285, bias: -0.5529155428908876}
      swing_ankle: {phi_a_sw: -0.050787243177330035, dphi_a_sw: -0.06166917355075649, bias: 0.06156899596072835}
      hip_adduction: {phi_a_st: 0.07728053124076882, dphi_a_st: -0.04942511785144186, phi_roll: 0.04952312773547715, phi_yaw: -0.09445023203823724, phi_add: 0.13646155228017304, dphi_roll: 0.14720308860744105, dphi_yaw: 0.01475957231008, dphi_add: -0.10322985442042049, bias: 0.16239345619908485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308640706547211, inter_leg: 1.0218896411970275, stance_knee: 0.9704584542224864, swing_knee: 0.8275446749262947, stance_ankle: 1.0365677449309738, swing_ankle: 1.0181742110694914, hip_adduction: 1.0066401148072932}
    pd_gains:
      upper_body: {kp: 36.892258772700025, kd: 1.1108198476819533}
      inter_leg: {kp: 28.077285700656038, kd: 0.22053183066877005}
      stance_knee: {kp: 39.60422134873435, kd: 1.3112860061052787}
      swing_knee: {kp: 2.7262810617581996, kd: 0.11157704509541327}
      stance_ankle: {kp: 34.45168214216738, kd: 0.40294577640338003}
      swing_ankle: {kp: 6.7847470274215835, kd: 0.44507304983625096}
      hip_adduction: {kp: 15.559282324809478, kd: 1.0325902855641884}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07225163532662862, phi_a_st: -0.19918463888873902, dphi_b: -0.024800411981455786, dphi_k_st: 0.04833991928827247, dphi_k_sw: -0.02638331083452141, dphi_a_st: -0.0024688703373747234, bias: -0.4490159906640476}
      inter_leg: {phi_t_st: -0.038967699668031985, phi_il: -0.020544463155359568, phi_k_st: 0.07030028247494664, phi_k_sw: -0.15415137981743787, phi_a_st: 0.012998221876446515, dphi_il: -0.12997437179174906, bias: 0.4721153944317101}
      stance_knee: {phi_k_st: 0.025518492515319704, dphi_k_st: 0.11167450759198333, bias: 0.07174554952221514}
      swing_knee: {phi_k_sw: 0.10250254684595658, dphi_k_sw: 0.0007716536846768748, bias: -0.12635084860412968}
      stance_ankle: {phi_b: -0.026002582291284902, phi_k_st: 0.021357495034631288, phi_a_st: 0.07213781224233096, phi_a_sw: 0.10215422864308121, dphi_t_st: -0.03490507243865465, dphi_il: -0.03324364394638582, dphi_k_st: -0.006254194567290482, dphi_a_st: 0.01145776087313721, dphi_a_sw: -0.006886408161371798, bias: -0.5456328844271904}
      swing_ankle: {phi_a_sw: -0.034870879452837004, dphi_a_sw: -0.05187969298962433, bias: 0.05611190245458938}
      hip_adduction: {phi_a_st: 0.0929719185779898, dphi_a_st: -0.0780601554761469, phi_roll: 0.03347622130013044, phi_yaw: -0.1004838295284893, phi_add: 0.15564228998103435, dphi_roll: 0.14473099044920212, dphi_yaw: 0.016054616532314672, dphi_add: -0.0927239819139668, bias: 0.19353031080218658}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246397094655315, inter_leg: 0.9915167650650485, stance_knee: 0.9628126420152147, swing_knee: 0.8287736859083318, stance_ankle: 1.0231274000611847, swing_ankle: 1.0175059409608798, hip_adduction: 1.0129825219259145}
    pd_gains:
      upper_body: {kp: 36.90259128608073, kd: 1.1297976736881534}
      inter_leg: {kp: 28.048800039031704, kd: 0.20829897270106826}
      stance_knee: {kp: 39.61578077162216, kd: 1.3332584556780138}
      swing_knee: {kp: 2.7645822657895662, kd: 0.1437526862666122}
      stance_ankle: {kp: 34.41627216057851, kd: 0.42357800819821906}
      swing_ankle: {kp: 6.790673322357347, kd: 0.424245739926023}
      hip_adduction: {kp: 15.54082568277775, kd: 1.0032172354443063}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06539130243473376, phi_a_st: -0.18791034218936722, dphi_b: -0.013694352429709695, dphi_k_st: 0.041620537958870635, dphi_k_sw: -0.03594592635559036, dphi_a_st: 0.002563277324971693, bias: -0.46598684381124916}
      inter_leg: {phi_t_st: -0.0404219064211702, phi_il: -0.02307778637995953, phi_k_st: 0.05307680357096872, phi_k_sw: -0.13554166743958732, phi_a_st: 0.04006559489064658, dphi_il: -0.16527561460262868, bias: 0.49984520803871896}
      stance_knee: {phi_k_st: 0.00663099844775922, dphi_k_st: 0.10536992591070801, bias: 0.0449952799124145}
      swing_knee: {phi_k_sw: 0.10265845276230999, dphi_k_sw: -0.002747720353845161, bias: -0.12035791824463933}
      stance_ankle: {phi_b: -0.037903358492740846, phi_k_st: 0.0420146021124032, phi_a_st: 0.03529562753604305, phi_a_sw: 0.11379036437028339, dphi_t_st: -0.030379770463247628, dphi_il: -0.04763569045485176, dphi_k_st: 0.037492283853531296, dphi_a_st: -0.006693683577948099, dphi_a_sw: 0.012248224389379288, bias: -0.5622508099829515}
      swing_ankle: {phi_a_sw: -0.09899307480019211, dphi_a_sw: -0.06179125944021258, bias: 0.04634954087440935}
      hip_adduction: {phi_a_st: 0.11174251857385786, dphi_a_st: -0.06324935331683158, phi_roll: 0.004401165617059355, phi_yaw: -0.09207120310119593, phi_add: 0.14449435597627414, dphi_roll: 0.1646410596634111, dphi_yaw: 0.05092485355067561, dphi_add: -0.07889021048788789, bias: 0.16042660908314024}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372859417921041, inter_leg: 1.0678344773071964, stance_knee: 0.9687739133921631, swing_knee: 0.9595588754319186, stance_ankle: 1.0172190973176036, swing_ankle: 1.0449029907337748, hip_adduction: 1.0083653965807549}
    pd_gains:
      upper_body: {kp: 36.866621484432336, kd: 1.075829525107386}
      inter_leg: {kp: 28.075203317152923, kd: 0.20742560903619542}
      stance_knee: {kp: 39.60250708087787, kd: 1.2990617772895845}
      swing_knee: {kp: 2.7506690102121536, kd: 0.12160284710451001}
      stance_ankle: {kp: 34.44420046047492, kd: 0.40783118652956213}
      swing_ankle: {kp: 6.792818804786388, kd: 0.43865030506326647}
      hip_adduction: {kp: 15.574675478039197, kd: 1.0498668739812373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041838117174998316, phi_a_st: -0.19179407305449772, dphi_b: -0.027224571466216298, dphi_k_st: 0.05534786423226375, dphi_k_sw: -0.007102292581435854, dphi_a_st: 0.01866694865936528, bias: -0.44173666319457905}
      inter_leg: {phi_t_st: -0.025338876307543865, phi_il: -0.022142240728046058, phi_k_st: 0.055745228727489465, phi_k_sw: -0.13123936989115223, phi_a_st: 0.01485698284818581, dphi_il: -0.1452835441187284, bias: 0.4709228955017844}
      stance_knee: {phi_k_st: 0.04344966350408094, dphi_k_st: 0.1108458552920577, bias: 0.04138813088689023}
      swing_knee: {phi_k_sw: 0.09704389322412654, dphi_k_sw: 0.0014706968148244324, bias: -0.14474992043759985}
      stance_ankle: {phi_b: -0.04126579391196625, phi_k_st: 0.029920358243220025, phi_a_st: 0.05736885663307502, phi_a_sw: 0.11458607869843027, dphi_t_st: -0.056530451781814844, dphi_il: -0.010419535574034217, dphi_k_st: 0.030396527916067034, dphi_a_st: 0.015223631019946955, dphi_a_sw: -0.001465844999797758, bias: -0.5350798229754814}
      swing_ankle: {phi_a_sw: -0.05343001736440906, dphi_a_sw: -0.052408340923085606, bias: 0.053830599332455126}
      hip_adduction: {phi_a_st: 0.09940836448688706, dphi_a_st: -0.07290948168226583, phi_roll: 0.04430761382968574, phi_yaw: -0.09732744197786132, phi_add: 0.1474589475521931, dphi_roll: 0.14242696664963145, dphi_yaw: 0.0674895354035641, dphi_add: -0.07438067102132134, bias: 0.19993568269985715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546664744089128, inter_leg: 1.0665946065278467, stance_knee: 0.9740544124499821, swing_knee: 0.822435762126832, stance_ankle: 1.0330432303335506, swing_ankle: 1.0080336941431982, hip_adduction: 1.024412203728808}
    pd_gains:
      upper_body: {kp: 36.883045542096454, kd: 1.104634749921542}
      inter_leg: {kp: 28.04822111530218, kd: 0.2115074477486061}
      stance_knee: {kp: 39.58291400778342, kd: 1.2917671915615614}
      swing_knee: {kp: 2.731242311250108, kd: 0.11625614674278187}
      stance_ankle: {kp: 34.44185199755612, kd: 0.39426669074476517}
      swing_ankle: {kp: 6.795134734719057, kd: 0.4197369151457855}
      hip_adduction: {kp: 15.558953381835952, kd: 1.0380620571072068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05778187368741931, phi_a_st: -0.177760572091288, dphi_b: -0.027822830144004652, dphi_k_st: 0.07729957769073671, dphi_k_sw: -0.03067484523158306, dphi_a_st: -0.0022497337609333912, bias: -0.44221308450177277}
      inter_leg: {phi_t_st: -0.04916117369804709, phi_il: -0.014219299894358857, phi_k_st: 0.04604262472752348, phi_k_sw: -0.1482364865122578, phi_a_st: 0.04932547633630534, dphi_il: -0.135304615259196, bias: 0.47419011492319957}
      stance_knee: {phi_k_st: 0.017513884700388158, dphi_k_st: 0.08712209843213155, bias: 0.06310646028564257}
      swing_knee: {phi_k_sw: 0.09687759959587644, dphi_k_sw: -0.016729153753600078, bias: -0.14598198488630756}
      stance_ankle: {phi_b: -0.04564424344110889, phi_k_st: 0.011357687988401859, phi_a_st: 0.027972451286892026, phi_a_sw: 0.08923135841122132, dphi_t_st: -0.0552765399176275, dphi_il: -0.037124265849847814, dphi_k_st: -0.012294186155532951, dphi_a_st: 0.025251221082169303, dphi_a_sw: 0.0032384426213028592, bias: -0.5380171595169949}
      swing_ankle: {phi_a_sw: -0.05528628272592309, dphi_a_sw: -0.04727927626275985, bias: 0.0567341349386303}
      hip_adduction: {phi_a_st: 0.1046345211685403, dphi_a_st: -0.050316524216929295, phi_roll: 0.017579480076278978, phi_yaw: -0.10501837800058361, phi_add: 0.13150535239626268, dphi_roll: 0.1348137296197855, dphi_yaw: 0.06458192220487154, dphi_add: -0.05335839299877396, bias: 0.17811298978708928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9905107411000286, inter_leg: 1.0150354445083263, stance_knee: 0.9759969101118912, swing_knee: 0.8415759887633031, stance_ankle: 1.03058824305539, swing_ankle: 1.0360270172100827, hip_adduction: 1.0012876225410619}
    pd_gains:
      upper_body: {kp: 36.86263688813007, kd: 1.1071228856987219}
      inter_leg: {kp: 28.066880860708284, kd: 0.21321855148459443}
      stance_knee: {kp: 39.634438613232135, kd: 1.2863758400340244}
      swing_knee: {kp: 2.729158189490771, kd: 0.1183908395656391}
      stance_ankle: {kp: 34.438085427233595, kd: 0.38472603936624905}
      swing_ankle: {kp: 6.79566663906296, kd: 0.41859974509904124}
      hip_adduction: {kp: 15.55095988919457, kd: 1.0424933288619216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0582254204654391, phi_a_st: -0.1613484867499565, dphi_b: -0.0416691238606441, dphi_k_st: 0.07436572018828333, dphi_k_sw: -0.023287759430921554, dphi_a_st: -0.01903586239788627, bias: -0.464701285180647}
      inter_leg: {phi_t_st: -0.05009883305391974, phi_il: -0.02984254268424222, phi_k_st: 0.05014910585752784, phi_k_sw: -0.1524830150386411, phi_a_st: 0.05388724644116724, dphi_il: -0.1302612754089473, bias: 0.4747198030253105}
      stance_knee: {phi_k_st: 0.02094803448557704, dphi_k_st: 0.08258897028420785, bias: 0.06507667512399354}
      swing_knee: {phi_k_sw: 0.06177872707419296, dphi_k_sw: 0.006483150514107713, bias: -0.14051126661571636}
      stance_ankle: {phi_b: -0.041058533412482015, phi_k_st: 0.012130007930597524, phi_a_st: 0.023298682338683506, phi_a_sw: 0.11442190469480945, dphi_t_st: -0.06092725254259857, dphi_il: -0.033398126183824435, dphi_k_st: 0.0007044204276943416, dphi_a_st: -0.0008089722779780284, dphi_a_sw: 0.001169317368507206, bias: -0.5264291650867564}
      swing_ankle: {phi_a_sw: -0.05669874649752041, dphi_a_sw: -0.05785695735493565, bias: 0.057393825327365124}
      hip_adduction: {phi_a_st: 0.1375616321530517, dphi_a_st: -0.05673355950643003, phi_roll: 0.02766220893418279, phi_yaw: -0.11045091656439981, phi_add: 0.12325102852287029, dphi_roll: 0.14784965563929356, dphi_yaw: 0.04657860499780198, dphi_add: -0.05886576562223649, bias: 0.17904985751274832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107863550156656, inter_leg: 1.0173651720962897, stance_knee: 0.9682967620433073, swing_knee: 0.8284401730875919, stance_ankle: 1.0181580729670996, swing_ankle: 1.0292714949396327, hip_adduction: 1.0063641780578072}
    pd_gains:
      upper_body: {kp: 36.86379530233101, kd: 1.110876797316904}
      inter_leg: {kp: 28.064378033560324, kd: 0.1903385726759636}
      stance_knee: {kp: 39.62503375259556, kd: 1.3036130837513038}
      swing_knee: {kp: 2.7740846588821415, kd: 0.11612617506677181}
      stance_ankle: {kp: 34.4477155936935, kd: 0.40099603949372004}
      swing_ankle: {kp: 6.7908912443297975, kd: 0.4462795578267216}
      hip_adduction: {kp: 15.561369123332147, kd: 1.0453933925096413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059316420587002254, phi_a_st: -0.1998011751999576, dphi_b: -0.031366147986949124, dphi_k_st: 0.07880926777341779, dphi_k_sw: -0.022992685855750414, dphi_a_st: 0.0258529438533998, bias: -0.4443175454550788}
      inter_leg: {phi_t_st: -0.027111250450688212, phi_il: -0.01883645073199423, phi_k_st: 0.05195576802258324, phi_k_sw: -0.11202076453506711, phi_a_st: 0.027411948087371588, dphi_il: -0.12717067569733143, bias: 0.47418132802617385}
      stance_knee: {phi_k_st: 0.02706330892651421, dphi_k_st: 0.10442681474401376, bias: 0.046228402841792554}
      swing_knee: {phi_k_sw: 0.09753293710853961, dphi_k_sw: -0.02607410023273512, bias: -0.14948466891122303}
      stance_ankle: {phi_b: -0.05063453506609292, phi_k_st: -0.001918697294248884, phi_a_st: 0.030614022676122052, phi_a_sw: 0.11629825358374507, dphi_t_st: -0.029516773187588198, dphi_il: -0.022729166741263736, dphi_k_st: 0.025655012403606382, dphi_a_st: -0.005795316774745799, dphi_a_sw: 0.0002809617814976324, bias: -0.5419188289866852}
      swing_ankle: {phi_a_sw: -0.06534552517836749, dphi_a_sw: -0.07688119575442728, bias: 0.0522479704607221}
      hip_adduction: {phi_a_st: 0.09920429443349676, dphi_a_st: -0.07076111033529635, phi_roll: 0.028739321404450333, phi_yaw: -0.1032977655297896, phi_add: 0.15255268318671705, dphi_roll: 0.1325848735456518, dphi_yaw: 0.06605363924320937, dphi_add: -0.0956420171019111, bias: 0.19182561133990841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0025602045839048, inter_leg: 1.0204645746712577, stance_knee: 0.9667277374125763, swing_knee: 0.8288754061071795, stance_ankle: 1.0390595430574823, swing_ankle: 1.028593891977054, hip_adduction: 1.0016661949427974}
    pd_gains:
      upper_body: {kp: 36.86780845571183, kd: 1.1018647622226139}
      inter_leg: {kp: 28.06454753284518, kd: 0.21755764260242888}
      stance_knee: {kp: 39.61368507021798, kd: 1.3164440539692621}
      swing_knee: {kp: 2.7451083690045124, kd: 0.11193333118341504}
      stance_ankle: {kp: 34.44594605168411, kd: 0.4027147537209723}
      swing_ankle: {kp: 6.70657153290943, kd: 0.4378880100668318}
      hip_adduction: {kp: 15.585001572876571, kd: 1.0428697647990597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05501822891775958, phi_a_st: -0.16760279281739937, dphi_b: -0.030909516208415297, dphi_k_st: 0.05073269270496475, dphi_k_sw: -0.001047744981549267, dphi_a_st: 0.035690321289151374, bias: -0.4387419017066235}
      inter_leg: {phi_t_st: -0.06571990030978328, phi_il: -0.034256385678370194, phi_k_st: 0.05156424217476925, phi_k_sw: -0.117368558571977, phi_a_st: 0.0682413342308327, dphi_il: -0.14097167290526125, bias: 0.482161700149168}
      stance_knee: {phi_k_st: 0.029336144228115466, dphi_k_st: 0.10847567985847462, bias: 0.0590254596447132}
      swing_knee: {phi_k_sw: 0.0846440865436, dphi_k_sw: -0.005660898513689774, bias: -0.1380700819111747}
      stance_ankle: {phi_b: -0.041585298804168835, phi_k_st: 0.02963239640798511, phi_a_st: 0.07683215661630889, phi_a_sw: 0.09780504812871357, dphi_t_st: -0.052838546760463304, dphi_il: -0.037634201747162845, dphi_k_st: -0.003984190765048231, dphi_a_st: 0.005567517757242745, dphi_a_sw: -0.0045475803461913645, bias: -0.5430479353486825}
      swing_ankle: {phi_a_sw: -0.04079465262472884, dphi_a_sw: -0.042831523647301376, bias: 0.05718455784082198}
      hip_adduction: {phi_a_st: 0.12654983083494714, dphi_a_st: -0.056368478984874515, phi_roll: 0.03870254337543274, phi_yaw: -0.1177651078020712, phi_add: 0.13019390983466628, dphi_roll: 0.13028264449652535, dphi_yaw: 0.027157987370050235, dphi_add: -0.05831541235841585, bias: 0.173596875548153}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9236938201199983, inter_leg: 1.0199536704505026, stance_knee: 0.9682981261362262, swing_knee: 0.8267988524945933, stance_ankle: 1.0196357338538962, swing_ankle: 1.0421326603578742, hip_adduction: 1.0199639019555038}
    pd_gains:
      upper_body: {kp: 36.89000364442508, kd: 1.0928632019984863}
      inter_leg: {kp: 28.04390160963481, kd: 0.20238832782017313}
      stance_knee: {kp: 39.58831708846509, kd: 1.3267200155224446}
      swing_knee: {kp: 2.746884866668316, kd: 0.10551678842773544}
      stance_ankle: {kp: 34.431517335761484, kd: 0.38899695960179936}
      swing_ankle: {kp: 6.784267744778215, kd: 0.4436773802130845}
      hip_adduction: {kp: 15.54101876678916, kd: 1.0322646059132443}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05969170415773223, phi_a_st: -0.1976459828071666, dphi_b: -0.03157504065365021, dphi_k_st: 0.06868954567746634, dphi_k_sw: -0.009104309350248934, dphi_a_st: 0.00819315816342552, bias: -0.4503591099455301}
      inter_leg: {phi_t_st: -0.03303572526959394, phi_il: -0.04272715353444798, phi_k_st: 0.03709508297050795, phi_k_sw: -0.1510714568508452, phi_a_st: 0.025916195497790458, dphi_il: -0.14903042744054298, bias: 0.5075707606253923}
      stance_knee: {phi_k_st: 0.03926094623546465, dphi_k_st: 0.0728478995511367, bias: 0.04401094366416066}
      swing_knee: {phi_k_sw: 0.11466396863154275, dphi_k_sw: -0.015821243813242465, bias: -0.11244550788657545}
      stance_ankle: {phi_b: -0.04525951087808038, phi_k_st: 0.025187338385674864, phi_a_st: 0.04510504631421348, phi_a_sw: 0.10450411282819459, dphi_t_st: -0.053562246505880644, dphi_il: -0.01774411140426758, dphi_k_st: 0.024741046609943633, dphi_a_st: 0.006665265305089884, dphi_a_sw: 0.012366716160147524, bias: -0.5710456930999799}
      swing_ankle: {phi_a_sw: -0.06226151331826961, dphi_a_sw: -0.058897227152952036, bias: 0.07278972128929842}
      hip_adduction: {phi_a_st: 0.1459512438131664, dphi_a_st: -0.0496673076945849, phi_roll: 0.011809256976302735, phi_yaw: -0.11710230221129046, phi_add: 0.12328798960882388, dphi_roll: 0.1411468578055051, dphi_yaw: 0.08474203133328358, dphi_add: -0.04477933476694914, bias: 0.18504432668951384}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080175917071279, inter_leg: 0.9899696650188684, stance_knee: 0.9601981657498299, swing_knee: 0.817085506145607, stance_ankle: 1.0176422170182273, swing_ankle: 1.0195883984570746, hip_adduction: 1.012573678307721}
    pd_gains:
      upper_body: {kp: 36.92195423433146, kd: 1.0996862177089106}
      inter_leg: {kp: 28.04975918867651, kd: 0.20094519252090984}
      stance_knee: {kp: 39.63550327831138, kd: 1.3306451995587025}
      swing_knee: {kp: 2.750214543673728, kd: 0.11916438216599462}
      stance_ankle: {kp: 34.43791852710051, kd: 0.3963495704582913}
      swing_ankle: {kp: 6.79509823546662, kd: 0.41284511542011143}
      hip_adduction: {kp: 15.535848905994875, kd: 1.042393856612314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06920589756405035, phi_a_st: -0.1985543523298905, dphi_b: -0.04103670966048306, dphi_k_st: 0.03717437439918819, dphi_k_sw: -0.03210725285476927, dphi_a_st: -0.0006167537859946442, bias: -0.4621458643795138}
      inter_leg: {phi_t_st: -0.05591581644688743, phi_il: -0.0018996575061845933, phi_k_st: 0.045155125643641415, phi_k_sw: -0.1372207224205198, phi_a_st: 0.02895310375278359, dphi_il: -0.13609266865652153, bias: 0.5000994002694675}
      stance_knee: {phi_k_st: 0.013311512867080192, dphi_k_st: 0.10818964299612037, bias: 0.04776191862531208}
      swing_knee: {phi_k_sw: 0.10244581896858426, dphi_k_sw: -0.0272539220260368, bias: -0.13967895109151296}
      stance_ankle: {phi_b: -0.031045027172888342, phi_k_st: 0.026649455050880105, phi_a_st: 0.044206436125026644, phi_a_sw: 0.10882508669278117, dphi_t_st: -0.046438911262384516, dphi_il: -0.04002862275374589, dphi_k_st: -0.004629390725327543, dphi_a_st: 0.0003890072352384071, dphi_a_sw: -0.011390003556157078, bias: -0.5573176862398908}
      swing_ankle: {phi_a_sw: -0.09182806541548123, dphi_a_sw: -0.062350918621744446, bias: 0.05231943262451528}
      hip_adduction: {phi_a_st: 0.10617022940693355, dphi_a_st: -0.04607110498749116, phi_roll: 0.012931623226434924, phi_yaw: -0.09318327010766475, phi_add: 0.13082785353852083, dphi_roll: 0.1467828400560611, dphi_yaw: 0.06643839660260782, dphi_add: -0.09553332209249098, bias: 0.15525285575580453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9151032094042394, inter_leg: 1.0012306527329853, stance_knee: 0.9552275125137595, swing_knee: 0.8315196951022413, stance_ankle: 1.0222055286924556, swing_ankle: 1.0225935582396417, hip_adduction: 0.9972474882061073}
    pd_gains:
      upper_body: {kp: 36.90827809697219, kd: 1.1252086125729956}
      inter_leg: {kp: 28.048626832836877, kd: 0.19562841276754395}
      stance_knee: {kp: 39.609609469931094, kd: 1.2766900642599677}
      swing_knee: {kp: 2.7580109612049526, kd: 0.10868888009192564}
      stance_ankle: {kp: 34.42316929751671, kd: 0.3906834424612197}
      swing_ankle: {kp: 6.792738422542072, kd: 0.4109116872482027}
      hip_adduction: {kp: 15.558117282134228, kd: 1.0111461273631355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05455850085843811, phi_a_st: -0.194762008806773, dphi_b: -0.02393200067276451, dphi_k_st: 0.048134918837103, dphi_k_sw: -0.018959240895261843, dphi_a_st: 0.0033174421631734547, bias: -0.4648419343212854}
      inter_leg: {phi_t_st: -0.049036077095978806, phi_il: -0.005908360175327822, phi_k_st: 0.06625434671824385, phi_k_sw: -0.10659427835156586, phi_a_st: 0.033034283236653944, dphi_il: -0.14301958085343264, bias: 0.4808303021790009}
      stance_knee: {phi_k_st: 0.0004309841723096272, dphi_k_st: 0.11353856603693907, bias: 0.06005839997523572}
      swing_knee: {phi_k_sw: 0.08841325857826986, dphi_k_sw: 0.005094948243710321, bias: -0.12108180230043285}
      stance_ankle: {phi_b: -0.02782681508276946, phi_k_st: 0.0013105035475726194, phi_a_st: 0.07046116440072318, phi_a_sw: 0.08147933945558447, dphi_t_st: -0.04841832689792973, dphi_il: -0.017936451563604804, dphi_k_st: 0.011734696478073578, dphi_a_st: 0.008966944685230236, dphi_a_sw: -0.010396541110939923, bias: -0.5537305665062611}
      swing_ankle: {phi_a_sw: -0.09230803309363675, dphi_a_sw: -0.042842167688336714, bias: 0.06543017957896931}
      hip_adduction: {phi_a_st: 0.10704181812486546, dphi_a_st: -0.04946005374336598, phi_roll: 0.030959412596007072, phi_yaw: -0.09247144037465596, phi_add: 0.13396031694625138, dphi_roll: 0.14977834937675133, dphi_yaw: 0.04809458124586989, dphi_add: -0.08730241371739367, bias: 0.1716519157753024}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457122002510859, inter_leg: 1.0240314543224707, stance_knee: 0.9597188136505236, swing_knee: 0.9665984105408043, stance_ankle: 1.0295959554477307, swing_ankle: 1.0326798025074349, hip_adduction: 1.014485411306856}
    pd_gains:
      upper_body: {kp: 36.92507783030498, kd: 1.1028564128229537}
      inter_leg: {kp: 28.0735755497911, kd: 0.18496051623240767}
      stance_knee: {kp: 39.63253382672889, kd: 1.299338900902015}
      swing_knee: {kp: 2.732588482450669, kd: 0.11201231757075654}
      stance_ankle: {kp: 34.41915100324686, kd: 0.40738601085965276}
      swing_ankle: {kp: 6.792813704245741, kd: 0.43338377051976107}
      hip_adduction: {kp: 15.566675067002526, kd: 1.0305551311185126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0375663577831434, phi_a_st: -0.20577956203104172, dphi_b: -0.031750840611264305, dphi_k_st: 0.061319731983472285, dphi_k_sw: -0.02902677596216454, dphi_a_st: -0.022426594349090518, bias: -0.446800972247759}
      inter_leg: {phi_t_st: -0.053309466820183296, phi_il: -0.03627621598019826, phi_k_st: 0.06690920789918656, phi_k_sw: -0.13779253682538026, phi_a_st: 0.027480933361408964, dphi_il: -0.1332082013033267, bias: 0.4717946583770147}
      stance_knee: {phi_k_st: 0.0222839016607888, dphi_k_st: 0.08760723258445288, bias: 0.045928058947662144}
      swing_knee: {phi_k_sw: 0.05156751191883355, dphi_k_sw: -0.0016150999552304245, bias: -0.12395840188103535}
      stance_ankle: {phi_b: -0.05902343616536003, phi_k_st: 0.021643629331184442, phi_a_st: 0.027870205996345532, phi_a_sw: 0.12734043950094975, dphi_t_st: -0.04794954581664723, dphi_il: -0.027052920815888302, dphi_k_st: 0.02798218890896039, dphi_a_st: 0.01720332095155137, dphi_a_sw: 0.0023506204739832974, bias: -0.5329116381324555}
      swing_ankle: {phi_a_sw: -0.05690713102848294, dphi_a_sw: -0.06513671795100097, bias: 0.060760705816201674}
      hip_adduction: {phi_a_st: 0.1060797714669591, dphi_a_st: -0.06438476415470969, phi_roll: 0.015981563559904415, phi_yaw: -0.0956866418253906, phi_add: 0.13037671913952903, dphi_roll: 0.13658877574568806, dphi_yaw: 0.034851325855058415, dphi_add: -0.07956360047873463, bias: 0.17921294408571162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219557285625135, inter_leg: 1.010265545412119, stance_knee: 0.9666759119163623, swing_knee: 0.8343368840534867, stance_ankle: 1.0315129839234523, swing_ankle: 1.0259435178467542, hip_adduction: 0.9935036034878437}
    pd_gains:
      upper_body: {kp: 36.87148603217603, kd: 1.0846119224861186}
      inter_leg: {kp: 28.049361957541006, kd: 0.2151384942410034}
      stance_knee: {kp: 39.60978331450129, kd: 1.3099728304248353}
      swing_knee: {kp: 2.7217064029363676, kd: 0.11720629391679853}
      stance_ankle: {kp: 34.439325918411846, kd: 0.397523483729662}
      swing_ankle: {kp: 6.8059379891572505, kd: 0.433317918420361}
      hip_adduction: {kp: 15.551173603371225, kd: 1.041076828593542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06357657093198935, phi_a_st: -0.16426285777919775, dphi_b: -0.030192048471741284, dphi_k_st: 0.057081191688880734, dphi_k_sw: -0.02922476562127009, dphi_a_st: 0.001874266101348788, bias: -0.4636282483335476}
      inter_leg: {phi_t_st: -0.04851530986743585, phi_il: -0.0036998104265129946, phi_k_st: 0.07640140379398795, phi_k_sw: -0.1468456951825714, phi_a_st: 0.05990764737361686, dphi_il: -0.14679425001666863, bias: 0.47688025279560564}
      stance_knee: {phi_k_st: 0.02373067106895883, dphi_k_st: 0.08523873901601235, bias: 0.0640119434455242}
      swing_knee: {phi_k_sw: 0.11156083747967166, dphi_k_sw: -0.030707745635311125, bias: -0.12538815336886103}
      stance_ankle: {phi_b: -0.03654711805198499, phi_k_st: 0.02119809113172013, phi_a_st: 0.032226512120295, phi_a_sw: 0.1012400161695744, dphi_t_st: -0.05252618586437425, dphi_il: -0.03197378271881472, dphi_k_st: -0.01252685675227494, dphi_a_st: 0.03570993756914127, dphi_a_sw: -0.007440213779694042, bias: -0.5664045082780464}
      swing_ankle: {phi_a_sw: -0.04094483731411685, dphi_a_sw: -0.04760879357282387, bias: 0.08067744288795642}
      hip_adduction: {phi_a_st: 0.12263443377746253, dphi_a_st: -0.07339158706970966, phi_roll: 0.010323303594120804, phi_yaw: -0.08546737150780118, phi_add: 0.12472880082299366, dphi_roll: 0.1452135324680712, dphi_yaw: 0.01823851074169503, dphi_add: -0.05395750679423785, bias: 0.20528204959222568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9099468929140725, inter_leg: 1.0245362713289212, stance_knee: 0.9445860201138815, swing_knee: 0.8244258728463446, stance_ankle: 1.032827364642043, swing_ankle: 1.0235730272842958, hip_adduction: 1.0151029850515574}
    pd_gains:
      upper_body: {kp: 36.90700548115378, kd: 1.0987358063580166}
      inter_leg: {kp: 28.051133692820553, kd: 0.21494008539501747}
      stance_knee: {kp: 39.607187854920575, kd: 1.3083470911624058}
      swing_knee: {kp: 2.7653196105060003, kd: 0.15033840803566742}
      stance_ankle: {kp: 34.40827043743405, kd: 0.40167801869627484}
      swing_ankle: {kp: 6.806205122862884, kd: 0.4428945607271094}
      hip_adduction: {kp: 15.539691098558784, kd: 1.0382750349942218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07313600806795269, phi_a_st: -0.20667779405754927, dphi_b: -0.025638105554022877, dphi_k_st: 0.04132003558944401, dphi_k_sw: -0.03250771773970727, dphi_a_st: 0.010988764514240506, bias: -0.4656029358135405}
      inter_leg: {phi_t_st: -0.027471346448797646, phi_il: -0.0015315712600012755, phi_k_st: 0.040790498633829025, phi_k_sw: -0.13661402926303406, phi_a_st: 0.035335845875913485, dphi_il: -0.134614399197737, bias: 0.5012380578240239}
      stance_knee: {phi_k_st: 0.009952927860076777, dphi_k_st: 0.1191428084790288, bias: 0.043107498079545066}
      swing_knee: {phi_k_sw: 0.08716168457780302, dphi_k_sw: -0.026275433565116652, bias: -0.14412017115043368}
      stance_ankle: {phi_b: -0.014895032443794722, phi_k_st: 0.0328576166717198, phi_a_st: 0.02840817412335492, phi_a_sw: 0.10492842604959321, dphi_t_st: -0.044917173606767155, dphi_il: -0.04660518278636258, dphi_k_st: -0.001271535568852249, dphi_a_st: 0.008006868545962859, dphi_a_sw: -0.020106904960950595, bias: -0.565819147229651}
      swing_ankle: {phi_a_sw: -0.05006328647884573, dphi_a_sw: -0.057550859365672336, bias: 0.07106538264456219}
      hip_adduction: {phi_a_st: 0.10489762908930457, dphi_a_st: -0.05299425496922035, phi_roll: 0.023570073000365562, phi_yaw: -0.09495578251748148, phi_add: 0.12740558499609977, dphi_roll: 0.10334223180962405, dphi_yaw: 0.07497957183400422, dphi_add: -0.08120816212340513, bias: 0.18950262056528527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148577108160093, inter_leg: 1.0274636531110342, stance_knee: 0.9596020457441221, swing_knee: 0.9443346447105215, stance_ankle: 1.0233947957141785, swing_ankle: 1.017370836798524, hip_adduction: 1.0002377322738083}
    pd_gains:
      upper_body: {kp: 36.87273768105798, kd: 1.103575180439091}
      inter_leg: {kp: 28.071501595784486, kd: 0.22302673502564957}
      stance_knee: {kp: 39.610789713655244, kd: 1.3186572025194843}
      swing_knee: {kp: 2.723473096110849, kd: 0.1175304334148264}
      stance_ankle: {kp: 34.44883217819118, kd: 0.39864182232637363}
      swing_ankle: {kp: 6.714016515114104, kd: 0.4140219432755485}
      hip_adduction: {kp: 15.587288322277848, kd: 1.0045161620348564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06755911881026679, phi_a_st: -0.20215809564798926, dphi_b: -0.03083226092569586, dphi_k_st: 0.047237298910361346, dphi_k_sw: 0.0023701109084586394, dphi_a_st: 0.03218709095392175, bias: -0.4401594898265063}
      inter_leg: {phi_t_st: -0.060859464392919685, phi_il: -0.024884283875596973, phi_k_st: 0.05426215650410632, phi_k_sw: -0.10455054152393219, phi_a_st: 0.03147707910913114, dphi_il: -0.14969322934442483, bias: 0.4805375812251028}
      stance_knee: {phi_k_st: 0.01478024209196533, dphi_k_st: 0.1086994192353998, bias: 0.054468353288334145}
      swing_knee: {phi_k_sw: 0.10721964720308524, dphi_k_sw: -0.017590981147380422, bias: -0.13814691280079483}
      stance_ankle: {phi_b: -0.02969273658324234, phi_k_st: 0.03954902265619587, phi_a_st: 0.05179512789900498, phi_a_sw: 0.07648595987020089, dphi_t_st: -0.04479337570226663, dphi_il: -0.03517650031020737, dphi_k_st: 0.013183777642389625, dphi_a_st: 0.013507493089591545, dphi_a_sw: -0.01267352747685938, bias: -0.5519992509347584}
      swing_ankle: {phi_a_sw: -0.05448409537063836, dphi_a_sw: -0.06655226241389527, bias: 0.05723768060786096}
      hip_adduction: {phi_a_st: 0.11719802160849221, dphi_a_st: -0.05823012406004135, phi_roll: 0.034812487792457596, phi_yaw: -0.11712402686575431, phi_add: 0.1333148072759481, dphi_roll: 0.13042203679094866, dphi_yaw: 0.032837348504532404, dphi_add: -0.09119751460863663, bias: 0.19964100829137887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0000388358197692, inter_leg: 1.0167706376654058, stance_knee: 0.9714993155234385, swing_knee: 0.9436030313083013, stance_ankle: 1.0330432303335506, swing_ankle: 1.024776876508007, hip_adduction: 1.013093373868937}
    pd_gains:
      upper_body: {kp: 36.89511163006291, kd: 1.104634749921542}
      inter_leg: {kp: 28.064965381831357, kd: 0.1854899157991791}
      stance_knee: {kp: 39.63299570116052, kd: 1.305014518264284}
      swing_knee: {kp: 2.720539734543351, kd: 0.10650646901910743}
      stance_ankle: {kp: 34.44185199755612, kd: 0.3904375496270742}
      swing_ankle: {kp: 6.782951441455978, kd: 0.4274632607168544}
      hip_adduction: {kp: 15.555194121652091, kd: 1.0408015358577896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05778187368741931, phi_a_st: -0.177760572091288, dphi_b: -0.02397658670889541, dphi_k_st: 0.05750044253372268, dphi_k_sw: -0.010199120486818605, dphi_a_st: -0.00476795223166832, bias: -0.46081451407798474}
      inter_leg: {phi_t_st: -0.04916117369804709, phi_il: -0.014219299894358857, phi_k_st: 0.06333085769622437, phi_k_sw: -0.10862250112022356, phi_a_st: 0.04932547633630534, dphi_il: -0.15044811773960898, bias: 0.47419011492319957}
      stance_knee: {phi_k_st: 0.017513884700388158, dphi_k_st: 0.08712209843213155, bias: 0.06917544054149488}
      swing_knee: {phi_k_sw: 0.09298214098209896, dphi_k_sw: -0.014456012130378216, bias: -0.12242155101404231}
      stance_ankle: {phi_b: -0.029378160016014135, phi_k_st: 0.014010072915022972, phi_a_st: 0.04997847503403666, phi_a_sw: 0.10980869062144717, dphi_t_st: -0.0552765399176275, dphi_il: -0.031187243595743465, dphi_k_st: -0.0043163937234982465, dphi_a_st: 0.016489670983968262, dphi_a_sw: -0.005381609021929271, bias: -0.5380171595169949}
      swing_ankle: {phi_a_sw: -0.04292885600385557, dphi_a_sw: -0.05361890088313637, bias: 0.052137661738202064}
      hip_adduction: {phi_a_st: 0.1315434494962162, dphi_a_st: -0.07280336313352326, phi_roll: 0.035464232134236565, phi_yaw: -0.11108111304634591, phi_add: 0.1493558292550534, dphi_roll: 0.1348137296197855, dphi_yaw: 0.0038671469679901448, dphi_add: -0.10279155095915953, bias: 0.1996217858767754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9176754746652737, inter_leg: 0.9899557174135246, stance_knee: 0.9584329924632902, swing_knee: 0.9358351557305797, stance_ankle: 1.0500883261538752, swing_ankle: 1.0298600465079735, hip_adduction: 1.0005889338210314}
    pd_gains:
      upper_body: {kp: 36.89408012289527, kd: 1.1193026698833888}
      inter_leg: {kp: 28.063742879620353, kd: 0.19079750667213716}
      stance_knee: {kp: 39.626044751342825, kd: 1.3280434213973138}
      swing_knee: {kp: 2.7188298514110296, kd: 0.1376250877145647}
      stance_ankle: {kp: 34.43477717092966, kd: 0.4007207550019613}
      swing_ankle: {kp: 6.790701434827169, kd: 0.40687693153721355}
      hip_adduction: {kp: 15.560510574559153, kd: 1.0392473111863278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05674162600800996, phi_a_st: -0.19357804387659994, dphi_b: -0.03150562416777114, dphi_k_st: 0.05608256027629859, dphi_k_sw: -0.03199966710789871, dphi_a_st: -0.009348488022345279, bias: -0.4573067019769195}
      inter_leg: {phi_t_st: -0.05553254970749974, phi_il: -0.027393715808217985, phi_k_st: 0.059080616745482296, phi_k_sw: -0.10146745940894845, phi_a_st: 0.015018636377301503, dphi_il: -0.15050356640313634, bias: 0.48464088647935266}
      stance_knee: {phi_k_st: 0.010941038799611056, dphi_k_st: 0.0858047641960814, bias: 0.06360283451346477}
      swing_knee: {phi_k_sw: 0.10525773317770964, dphi_k_sw: -0.007250608520191468, bias: -0.11423829194904873}
      stance_ankle: {phi_b: -0.028139501453440855, phi_k_st: 0.022378883394700257, phi_a_st: 0.05166553693772089, phi_a_sw: 0.10740644351596128, dphi_t_st: -0.042234118422508335, dphi_il: -0.03608921289242602, dphi_k_st: 0.008281449233841717, dphi_a_st: 0.024976788451040205, dphi_a_sw: -0.013105274074573032, bias: -0.5420845582576397}
      swing_ankle: {phi_a_sw: -0.029388490160374838, dphi_a_sw: -0.055572244605561774, bias: 0.04852831537839589}
      hip_adduction: {phi_a_st: 0.13596865332754135, dphi_a_st: -0.07659219457401764, phi_roll: 0.029595496993989646, phi_yaw: -0.11019083417811634, phi_add: 0.15616984635121267, dphi_roll: 0.13329818678980065, dphi_yaw: -0.0014601852954350377, dphi_add: -0.09995605017320049, bias: 0.1983246237491975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531551804553158, inter_leg: 1.059243846657356, stance_knee: 0.972335345604877, swing_knee: 0.9561787171407733, stance_ankle: 1.020308905671962, swing_ankle: 1.0463384926794728, hip_adduction: 0.9994653618988409}
    pd_gains:
      upper_body: {kp: 36.918976532011726, kd: 1.0774597376906947}
      inter_leg: {kp: 28.077940892157585, kd: 0.18401107181275447}
      stance_knee: {kp: 39.60854287770727, kd: 1.2988215344726182}
      swing_knee: {kp: 2.725176427301603, kd: 0.11043415373568208}
      stance_ankle: {kp: 34.41556289670451, kd: 0.40059385504378375}
      swing_ankle: {kp: 6.787498448251847, kd: 0.42233675805690674}
      hip_adduction: {kp: 15.563394013699268, kd: 1.036048154471293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04073813749866528, phi_a_st: -0.20366403203662117, dphi_b: -0.024022929878453315, dphi_k_st: 0.06110087822484911, dphi_k_sw: -0.023603918723105233, dphi_a_st: 0.017824244186886544, bias: -0.4496081358734066}
      inter_leg: {phi_t_st: -0.029892999885032603, phi_il: -0.036008445482602056, phi_k_st: 0.03540867345553561, phi_k_sw: -0.14780566451177676, phi_a_st: 0.01941884323352065, dphi_il: -0.12214601977465378, bias: 0.49001757916234373}
      stance_knee: {phi_k_st: 0.049473700360547795, dphi_k_st: 0.08386728800231812, bias: 0.03892297411569841}
      swing_knee: {phi_k_sw: 0.09206561275692458, dphi_k_sw: 0.0020464523042217487, bias: -0.1335781967355146}
      stance_ankle: {phi_b: -0.05634519302391747, phi_k_st: 0.012438621411410666, phi_a_st: 0.06129401830493791, phi_a_sw: 0.11396662045737538, dphi_t_st: -0.05425580327745026, dphi_il: -0.001630037062450706, dphi_k_st: 0.02985189356485689, dphi_a_st: 0.020145486130740995, dphi_a_sw: 0.0005482707421865754, bias: -0.5665526943193349}
      swing_ankle: {phi_a_sw: -0.05212538484371809, dphi_a_sw: -0.05902743010709517, bias: 0.06262115714181689}
      hip_adduction: {phi_a_st: 0.11023004296290137, dphi_a_st: -0.0517769035286608, phi_roll: 0.03800648769543231, phi_yaw: -0.09891175170838516, phi_add: 0.12511634747472902, dphi_roll: 0.13983424199719238, dphi_yaw: 0.0344555902149154, dphi_add: -0.07827362669515917, bias: 0.1677552560500884}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174857855130676, inter_leg: 1.015771048548199, stance_knee: 0.9527117874402067, swing_knee: 0.9653059388443622, stance_ankle: 1.0312401781158669, swing_ankle: 1.0337012999161364, hip_adduction: 1.0064082578273699}
    pd_gains:
      upper_body: {kp: 36.909383813570116, kd: 1.120085308428109}
      inter_leg: {kp: 28.073475780734885, kd: 0.1999665308332308}
      stance_knee: {kp: 39.617036500202204, kd: 1.3285349523286678}
      swing_knee: {kp: 2.7682304542665617, kd: 0.10648767956381089}
      stance_ankle: {kp: 34.436467173454915, kd: 0.39728869278307105}
      swing_ankle: {kp: 6.79640413908147, kd: 0.4489259544908724}
      hip_adduction: {kp: 15.538410209406537, kd: 1.0363219936645778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07524687470669758, phi_a_st: -0.19751321812510406, dphi_b: -0.024448180305486043, dphi_k_st: 0.04086501975442221, dphi_k_sw: -0.03532056546133192, dphi_a_st: -0.01229136420645145, bias: -0.43557959138993596}
      inter_leg: {phi_t_st: -0.032463347688554474, phi_il: -0.024760754767293603, phi_k_st: 0.033359534334835475, phi_k_sw: -0.14029127054004276, phi_a_st: 0.016150848064074935, dphi_il: -0.12246235765406495, bias: 0.4997725039131004}
      stance_knee: {phi_k_st: 0.02420764823443421, dphi_k_st: 0.0901885287244457, bias: 0.04556709599734142}
      swing_knee: {phi_k_sw: 0.10246210809092916, dphi_k_sw: -0.013213250268383828, bias: -0.12435652284864408}
      stance_ankle: {phi_b: -0.03113526823820187, phi_k_st: 0.027482715998428532, phi_a_st: 0.04478469543029841, phi_a_sw: 0.10699281376244672, dphi_t_st: -0.04722836820784317, dphi_il: -0.04159432485889383, dphi_k_st: -0.01978756056690479, dphi_a_st: 0.007978970943556686, dphi_a_sw: -0.01424145866004857, bias: -0.5590084340738922}
      swing_ankle: {phi_a_sw: -0.09442161827310652, dphi_a_sw: -0.06225433121849115, bias: 0.0499448404934069}
      hip_adduction: {phi_a_st: 0.10843667300247462, dphi_a_st: -0.04613419939961509, phi_roll: 0.007352680700945639, phi_yaw: -0.09488242238326168, phi_add: 0.10622186051571947, dphi_roll: 0.14714126766917313, dphi_yaw: 0.06392943805396321, dphi_add: -0.10681585699158605, bias: 0.18614501172165912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950201045990032, inter_leg: 1.0704518732782153, stance_knee: 0.962320054052129, swing_knee: 0.9639345312187138, stance_ankle: 1.0206655346515898, swing_ankle: 1.0477100631634888, hip_adduction: 1.009261289128332}
    pd_gains:
      upper_body: {kp: 36.91913183266568, kd: 1.0765533886712106}
      inter_leg: {kp: 28.07953058676483, kd: 0.18946780870484178}
      stance_knee: {kp: 39.60804356423982, kd: 1.3079038062959203}
      swing_knee: {kp: 2.736904602560917, kd: 0.11082507844286167}
      stance_ankle: {kp: 34.41013630369329, kd: 0.39589489406658623}
      swing_ankle: {kp: 6.791378977430215, kd: 0.41988053116597385}
      hip_adduction: {kp: 15.57064706018751, kd: 1.0267442455430522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03679042677803066, phi_a_st: -0.20230533593461722, dphi_b: -0.029832040211413762, dphi_k_st: 0.05832990618055696, dphi_k_sw: -0.014611337868076876, dphi_a_st: 0.017571147418518486, bias: -0.45445540081243785}
      inter_leg: {phi_t_st: -0.026782186376026876, phi_il: -0.040833379116024235, phi_k_st: 0.04290808065405824, phi_k_sw: -0.14659201170576253, phi_a_st: 0.01986679316749484, dphi_il: -0.13375601078099494, bias: 0.48670456585605754}
      stance_knee: {phi_k_st: 0.03923931880350309, dphi_k_st: 0.08196362784157543, bias: 0.04299611809770356}
      swing_knee: {phi_k_sw: 0.09876931572792123, dphi_k_sw: 0.006215132280307538, bias: -0.13075063545570603}
      stance_ankle: {phi_b: -0.05060536131088669, phi_k_st: 0.027190475963526792, phi_a_st: 0.054811428428420794, phi_a_sw: 0.12335451835878825, dphi_t_st: -0.05634538869559365, dphi_il: -0.0051331456384727065, dphi_k_st: 0.031631282797482785, dphi_a_st: 0.01654447345937071, dphi_a_sw: 0.0038515173167755624, bias: -0.5713128052394517}
      swing_ankle: {phi_a_sw: -0.052727449792522196, dphi_a_sw: -0.05668980717851586, bias: 0.05350027716403801}
      hip_adduction: {phi_a_st: 0.10233186975557709, dphi_a_st: -0.05203789815929137, phi_roll: 0.05105899418618525, phi_yaw: -0.09356076675443077, phi_add: 0.1240188090450004, dphi_roll: 0.1472169612042267, dphi_yaw: 0.026131121044989287, dphi_add: -0.07423472496291753, bias: 0.16789132362784934}

winners:
  {}
winner_tournament_mean:
  {}
checksum: d1d593c77ae5e47e
