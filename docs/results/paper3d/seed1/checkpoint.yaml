lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 228
generation: 228
evaluations: 34200
generation_rows: 228
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638]
previous_elite_fitness: []
elite_generation: [178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227]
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
    learning_rates: {upper_body: 0.9240505543577735, inter_leg: 1.0123797182496446, stance_knee: 0.9876106007488973, swing_knee: 0.8540525233557049, stance_ankle: 1.038557768270829, swing_ankle: 1.014650264209449, hip_adduction: 1.0066008773763282}
    pd_gains:
      upper_body: {kp: 36.8627856504625, kd: 1.1192342262644506}
      inter_leg: {kp: 28.04276978311347, kd: 0.20130302219853877}
      stance_knee: {kp: 39.635087800074956, kd: 1.3181567435713673}
      swing_knee: {kp: 2.745153016772043, kd: 0.1060587527447709}
      stance_ankle: {kp: 34.449378189103044, kd: 0.3775784016111808}
      swing_ankle: {kp: 6.787418442945767, kd: 0.44616031175353976}
      hip_adduction: {kp: 15.529806014137156, kd: 1.054318587394974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0578345134950281, phi_a_st: -0.1641094594781041, dphi_b: -0.04211430285314914, dphi_k_st: 0.060986866387397316, dphi_k_sw: -0.01567794875561909, dphi_a_st: -0.013704885390300901, bias: -0.4559045243689172}
      inter_leg: {phi_t_st: -0.04607236268371971, phi_il: 0.005807416133252888, phi_k_st: 0.04124856897020684, phi_k_sw: -0.14442184635077251, phi_a_st: 0.053865792616050144, dphi_il: -0.15806836663868168, bias: 0.47893712632067337}
      stance_knee: {phi_k_st: 0.024075727948978023, dphi_k_st: 0.05103204012741267, bias: 0.06764529945700842}
      swing_knee: {phi_k_sw: 0.08190738528311142, dphi_k_sw: 0.01194649671673998, bias: -0.14103514744403928}
      stance_ankle: {phi_b: -0.04093122033064694, phi_k_st: 0.022077950708760622, phi_a_st: 0.011962865683070794, phi_a_sw: 0.09680436394565943, dphi_t_st: -0.059774918768786024, dphi_il: -0.04378876944864932, dphi_k_st: 0.021249767440893692, dphi_a_st: 0.011483950342479234, dphi_a_sw: 0.0007640370378506232, bias: -0.5358572431205959}
      swing_ankle: {phi_a_sw: -0.06039090952449899, dphi_a_sw: -0.05428923877359932, bias: 0.06192087796260582}
      hip_adduction: {phi_a_st: 0.15826069643903307, dphi_a_st: -0.041212452119581244, phi_roll: -0.01126492539920832, phi_yaw: -0.1210564146735011, phi_add: 0.09980091271212253, dphi_roll: 0.10135695132710518, dphi_yaw: 0.07133632575805496, dphi_add: -0.09021841588599894, bias: 0.20598584821490462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166317601443876, inter_leg: 1.0350840394669925, stance_knee: 0.9368988947002577, swing_knee: 0.8435866952987235, stance_ankle: 1.0391460905464405, swing_ankle: 1.0136759497158299, hip_adduction: 0.9962402957271492}
    pd_gains:
      upper_body: {kp: 36.868060564962825, kd: 1.11728351812746}
      inter_leg: {kp: 28.036907528643177, kd: 0.19783898963228191}
      stance_knee: {kp: 39.639393497420485, kd: 1.2969657178842353}
      swing_knee: {kp: 2.7683869833398624, kd: 0.10180744982536397}
      stance_ankle: {kp: 34.463289033026086, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.787899185043076, kd: 0.4300145601824751}
      hip_adduction: {kp: 15.517212477847846, kd: 1.0346429893303708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04682142073808106, phi_a_st: -0.18702345136511517, dphi_b: -0.04960148323772876, dphi_k_st: 0.07998431367237999, dphi_k_sw: -0.013020057917102307, dphi_a_st: -0.007982660880822645, bias: -0.46003029935728174}
      inter_leg: {phi_t_st: -0.03540856363082892, phi_il: -0.00956423941387053, phi_k_st: 0.04843485913262828, phi_k_sw: -0.14372292798752775, phi_a_st: 0.07076371698403464, dphi_il: -0.16579717078741693, bias: 0.4905594601958958}
      stance_knee: {phi_k_st: 0.009504637277166775, dphi_k_st: 0.03962833229355652, bias: 0.06366818489291555}
      swing_knee: {phi_k_sw: 0.09185252675579401, dphi_k_sw: -0.022275986611146065, bias: -0.12785955430604132}
      stance_ankle: {phi_b: -0.04086854101694249, phi_k_st: 0.011913427553200174, phi_a_st: 0.016430885894448608, phi_a_sw: 0.10258801128313036, dphi_t_st: -0.057530591093377936, dphi_il: -0.022061088883015483, dphi_k_st: 0.0037367700584596875, dphi_a_st: 0.010094276702389954, dphi_a_sw: 0.016644549527716195, bias: -0.5471194885552886}
      swing_ankle: {phi_a_sw: -0.039412255688903206, dphi_a_sw: -0.06895547141593475, bias: 0.06922340288621746}
      hip_adduction: {phi_a_st: 0.13127707012073622, dphi_a_st: -0.04334249958881892, phi_roll: -0.022030527152153288, phi_yaw: -0.1349482868037067, phi_add: 0.10310623772682866, dphi_roll: 0.11156366787526377, dphi_yaw: 0.07709005592940245, dphi_add: -0.09248153228702627, bias: 0.20680705797908222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9131963145422861, inter_leg: 1.001028036091078, stance_knee: 0.9792259457404333, swing_knee: 0.842884888997249, stance_ankle: 1.0618131863912437, swing_ankle: 1.0012766871928596, hip_adduction: 1.0288347263702062}
    pd_gains:
      upper_body: {kp: 36.86377146956687, kd: 1.085399188563382}
      inter_leg: {kp: 28.04545950820703, kd: 0.2058803457297662}
      stance_knee: {kp: 39.64381336095539, kd: 1.2994730158709287}
      swing_knee: {kp: 2.7782494449170874, kd: 0.10897010775274055}
      stance_ankle: {kp: 34.46727748316033, kd: 0.4001587887776489}
      swing_ankle: {kp: 6.765131913153163, kd: 0.4463297780943231}
      hip_adduction: {kp: 15.543020771878288, kd: 1.0155686255129743}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05704540147803993, phi_a_st: -0.17732860615219354, dphi_b: -0.039551982766118605, dphi_k_st: 0.07713190163492213, dphi_k_sw: -0.02692908323416241, dphi_a_st: -0.01834997084627007, bias: -0.45661816767815766}
      inter_leg: {phi_t_st: -0.05678887176956708, phi_il: -0.010927660652995403, phi_k_st: 0.029596748765544068, phi_k_sw: -0.14797059271255344, phi_a_st: 0.06681955146065172, dphi_il: -0.16279143070798935, bias: 0.5035166827934162}
      stance_knee: {phi_k_st: 0.005146875832424984, dphi_k_st: 0.04667056515227295, bias: 0.07585881131129062}
      swing_knee: {phi_k_sw: 0.07383776987782056, dphi_k_sw: -0.0008963345845600982, bias: -0.13326186002637297}
      stance_ankle: {phi_b: -0.03734675913247513, phi_k_st: 0.013149559951744914, phi_a_st: 0.018300624528538173, phi_a_sw: 0.12006266254875583, dphi_t_st: -0.06112715195487543, dphi_il: -0.048904848475685325, dphi_k_st: 0.0070530189799324974, dphi_a_st: 0.018516863823078662, dphi_a_sw: 0.0055903504557441, bias: -0.5366054864056595}
      swing_ankle: {phi_a_sw: -0.05756322356737191, dphi_a_sw: -0.03778544699989263, bias: 0.06405721787692102}
      hip_adduction: {phi_a_st: 0.14537431767029343, dphi_a_st: -0.08060316238782585, phi_roll: 0.0005157875387685401, phi_yaw: -0.11320158093559683, phi_add: 0.09877694590457013, dphi_roll: 0.17308272854246015, dphi_yaw: 0.07101616800545596, dphi_add: -0.09097364816380617, bias: 0.18520702276314088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9815489022860358, inter_leg: 0.9939415248874076, stance_knee: 1.0096877637368111, swing_knee: 0.8262752360068993, stance_ankle: 1.0191497090336008, swing_ankle: 1.027034858578159, hip_adduction: 1.0078135213223478}
    pd_gains:
      upper_body: {kp: 36.84954550290397, kd: 1.1107943459837784}
      inter_leg: {kp: 28.046141269694893, kd: 0.18218005332075968}
      stance_knee: {kp: 39.65705293315896, kd: 1.3265967097039768}
      swing_knee: {kp: 2.7688538386822668, kd: 0.12209576243209229}
      stance_ankle: {kp: 34.460688343176066, kd: 0.3798030202537099}
      swing_ankle: {kp: 6.694034381027947, kd: 0.4715773260403651}
      hip_adduction: {kp: 15.525890978657648, kd: 1.0614078119792867}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06023348233212565, phi_a_st: -0.18068254416005886, dphi_b: -0.023858678169060177, dphi_k_st: 0.04681808733284266, dphi_k_sw: -0.013028022325694145, dphi_a_st: 0.0016685979164959724, bias: -0.44276512981950095}
      inter_leg: {phi_t_st: -0.05899357544369898, phi_il: -0.007635896631677719, phi_k_st: 0.08293941549668073, phi_k_sw: -0.1532423704620888, phi_a_st: 0.059780170480691765, dphi_il: -0.15376771245589982, bias: 0.4877577121164677}
      stance_knee: {phi_k_st: -0.008628311490931583, dphi_k_st: 0.05474412476045332, bias: 0.07709080166331857}
      swing_knee: {phi_k_sw: 0.06421184388886617, dphi_k_sw: -0.018432427100155063, bias: -0.140310491991847}
      stance_ankle: {phi_b: -0.03186383116486521, phi_k_st: 0.019247726164309316, phi_a_st: 0.022278563968665774, phi_a_sw: 0.11357900389055223, dphi_t_st: -0.010219642791602875, dphi_il: -0.03648572338034724, dphi_k_st: 0.0299908300059816, dphi_a_st: 0.020290682506272834, dphi_a_sw: 0.0055682332179987516, bias: -0.5181271532473912}
      swing_ankle: {phi_a_sw: -0.05613107757072166, dphi_a_sw: -0.056322733130842614, bias: 0.022422470690851553}
      hip_adduction: {phi_a_st: 0.15136466639295112, dphi_a_st: -0.07170190387054964, phi_roll: 0.005207076782599903, phi_yaw: -0.13370626664120505, phi_add: 0.10478240442616961, dphi_roll: 0.13236561892500293, dphi_yaw: 0.08129835543840241, dphi_add: -0.10257579564119834, bias: 0.20399365151592358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9970523197258094, inter_leg: 1.07968362571068, stance_knee: 0.9938491047431359, swing_knee: 0.8602902699873103, stance_ankle: 1.0490478022233207, swing_ankle: 1.0203559222770942, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.87078043862768, kd: 1.1206857648246025}
      inter_leg: {kp: 28.104896520095494, kd: 0.21356044039161837}
      stance_knee: {kp: 39.64752008435355, kd: 1.3167380089365235}
      swing_knee: {kp: 2.7357056250072826, kd: 0.10101670914813658}
      stance_ankle: {kp: 34.492849692295415, kd: 0.4088888779419102}
      swing_ankle: {kp: 6.81180392403595, kd: 0.419963430164533}
      hip_adduction: {kp: 15.535442542869239, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06081252985675444, phi_a_st: -0.194101813369522, dphi_b: -0.034112401175809236, dphi_k_st: 0.07743223729271348, dphi_k_sw: -0.023626147507779534, dphi_a_st: 0.0008355565983253935, bias: -0.46057767264051824}
      inter_leg: {phi_t_st: -0.02901710860241949, phi_il: -0.008409247421876577, phi_k_st: 0.054791217595660545, phi_k_sw: -0.15142499111073246, phi_a_st: 0.05534714555769299, dphi_il: -0.12266114651455486, bias: 0.4895510217893141}
      stance_knee: {phi_k_st: 0.023848145745962265, dphi_k_st: 0.062490642299507876, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.08742346489477244, dphi_k_sw: -0.027050911614212584, bias: -0.1402388968525843}
      stance_ankle: {phi_b: -0.0251076999052821, phi_k_st: 0.01876928882838505, phi_a_st: 0.06970590673628214, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.06816023653425632, dphi_il: -0.04134507301338508, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.017441757501389394, dphi_a_sw: -0.011581866788661835, bias: -0.522260822945431}
      swing_ankle: {phi_a_sw: -0.0729431638281858, dphi_a_sw: -0.013018646035010708, bias: 0.03868427504771856}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.07335602314146265, phi_roll: -0.016067945841269755, phi_yaw: -0.12211227481490644, phi_add: 0.06532829122425973, dphi_roll: 0.10708176983387246, dphi_yaw: 0.08932993173104194, dphi_add: -0.09367783418108704, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9153871340469187, inter_leg: 0.9940298129166157, stance_knee: 1.0118319853425175, swing_knee: 0.834743289298456, stance_ankle: 1.0131251334153943, swing_ankle: 1.0211835248221925, hip_adduction: 1.0026523030960948}
    pd_gains:
      upper_body: {kp: 36.84849489640379, kd: 1.1176506273649414}
      inter_leg: {kp: 28.033654361683293, kd: 0.18254520889808454}
      stance_knee: {kp: 39.65198594403686, kd: 1.2994186717880711}
      swing_knee: {kp: 2.7636073001846637, kd: 0.10216497153754706}
      stance_ankle: {kp: 34.452567728324794, kd: 0.3823237016932172}
      swing_ankle: {kp: 6.692458828891985, kd: 0.420382402338345}
      hip_adduction: {kp: 15.5279041037645, kd: 1.0814432613776468}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061826052140296475, phi_a_st: -0.17428391335537302, dphi_b: -0.04680811212841261, dphi_k_st: 0.05227818370370263, dphi_k_sw: -0.006590200759899336, dphi_a_st: -0.009057195229120133, bias: -0.44700330244935055}
      inter_leg: {phi_t_st: -0.04276199148149526, phi_il: -0.008036526523109641, phi_k_st: 0.04568706013467037, phi_k_sw: -0.15182528575041587, phi_a_st: 0.066148236805506, dphi_il: -0.15520342082921082, bias: 0.5027378611061243}
      stance_knee: {phi_k_st: 0.020757803334557748, dphi_k_st: 0.05640101897438243, bias: 0.05830052696687497}
      swing_knee: {phi_k_sw: 0.08175434048934688, dphi_k_sw: -0.013737224548295991, bias: -0.1300920976323716}
      stance_ankle: {phi_b: -0.033063141962774066, phi_k_st: 0.024118534263282386, phi_a_st: 0.02372077305146556, phi_a_sw: 0.11836307256451488, dphi_t_st: -0.018659243687449277, dphi_il: -0.023821784824285257, dphi_k_st: 0.028116315081196913, dphi_a_st: -0.009342447155283137, dphi_a_sw: 0.003320634133195891, bias: -0.5537088517977695}
      swing_ankle: {phi_a_sw: -0.038789222631993706, dphi_a_sw: -0.06768933538871547, bias: 0.06105952803145748}
      hip_adduction: {phi_a_st: 0.15787078374055216, dphi_a_st: -0.04546884507470362, phi_roll: 0.006199160330637071, phi_yaw: -0.12474393867807423, phi_add: 0.10715516576367434, dphi_roll: 0.1315744707162542, dphi_yaw: 0.0839951832947589, dphi_add: -0.08046618499374496, bias: 0.20581509813270005}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 1.0792523985581886, stance_knee: 1.0090225939187654, swing_knee: 0.8495149059654366, stance_ankle: 1.0451731941025424, swing_ankle: 1.0139524154879698, hip_adduction: 1.007969165069178}
    pd_gains:
      upper_body: {kp: 36.858741389205846, kd: 1.1196686686063795}
      inter_leg: {kp: 28.038456568616688, kd: 0.2147759556289183}
      stance_knee: {kp: 39.63749386437055, kd: 1.3236450625240697}
      swing_knee: {kp: 2.769660688513383, kd: 0.11040761465921824}
      stance_ankle: {kp: 34.486517940429245, kd: 0.4397404439520816}
      swing_ankle: {kp: 6.80967668733582, kd: 0.45091728288385285}
      hip_adduction: {kp: 15.524430827517579, kd: 1.072252579622323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.19176826379814121, dphi_b: -0.03676542148586543, dphi_k_st: 0.09037936184980175, dphi_k_sw: -0.006295447345293799, dphi_a_st: -0.004012469808590919, bias: -0.46864300292192657}
      inter_leg: {phi_t_st: -0.028647320375944904, phi_il: -0.002875717732723258, phi_k_st: 0.052882343901724645, phi_k_sw: -0.14922923905588042, phi_a_st: 0.051615362039212506, dphi_il: -0.14378499439527836, bias: 0.4912378550824255}
      stance_knee: {phi_k_st: 0.026100873021770547, dphi_k_st: 0.06006230911103457, bias: 0.05981496350113818}
      swing_knee: {phi_k_sw: 0.0903391459890245, dphi_k_sw: -0.029882425267441833, bias: -0.14122767278849652}
      stance_ankle: {phi_b: -0.03449291487584899, phi_k_st: 0.020967324581468147, phi_a_st: 0.06954206680640432, phi_a_sw: 0.12027840850076778, dphi_t_st: -0.0589952300443514, dphi_il: -0.03930036805966276, dphi_k_st: 0.030061840332176612, dphi_a_st: 0.03989171992558242, dphi_a_sw: -0.002542290558996926, bias: -0.5409875158183557}
      swing_ankle: {phi_a_sw: -0.06979858407571456, dphi_a_sw: -0.00842139159773235, bias: 0.04176970968890789}
      hip_adduction: {phi_a_st: 0.16404376722919192, dphi_a_st: -0.0698810798722248, phi_roll: -0.017313854394917515, phi_yaw: -0.12847560401713679, phi_add: 0.08786713651929345, dphi_roll: 0.10603730059101259, dphi_yaw: 0.07576636698435754, dphi_add: -0.09432272649272816, bias: 0.1684774956550054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273807247475723, inter_leg: 1.0379643864645822, stance_knee: 0.9956449708963941, swing_knee: 0.8574331712315424, stance_ankle: 1.0241652115288904, swing_ankle: 1.0181314889047182, hip_adduction: 0.9940271345783104}
    pd_gains:
      upper_body: {kp: 36.86891896476099, kd: 1.1228471377189375}
      inter_leg: {kp: 28.04607790768798, kd: 0.20818039997324625}
      stance_knee: {kp: 39.633278107839175, kd: 1.310749840573995}
      swing_knee: {kp: 2.7711552436768527, kd: 0.11522142782099647}
      stance_ankle: {kp: 34.462269103055526, kd: 0.3627808807240685}
      swing_ankle: {kp: 6.788422684965054, kd: 0.4469045672959515}
      hip_adduction: {kp: 15.525310433433868, kd: 1.0430012458100726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06370093770178147, phi_a_st: -0.1813547286969979, dphi_b: -0.054616104901553685, dphi_k_st: 0.08025665633672134, dphi_k_sw: -0.011019001618086105, dphi_a_st: -0.01641822132841918, bias: -0.46754324277960235}
      inter_leg: {phi_t_st: -0.049336679778473586, phi_il: -0.0081521487796276, phi_k_st: 0.05980884768671622, phi_k_sw: -0.15248793089552037, phi_a_st: 0.06285269726800369, dphi_il: -0.15480970193025057, bias: 0.48698092539195126}
      stance_knee: {phi_k_st: 0.015506979492338294, dphi_k_st: 0.08406838390481038, bias: 0.06821489607685828}
      swing_knee: {phi_k_sw: 0.09130813320485404, dphi_k_sw: -0.028195974007234892, bias: -0.13855283865104795}
      stance_ankle: {phi_b: -0.04378408332335708, phi_k_st: 0.013097643238737572, phi_a_st: 0.025142963647114117, phi_a_sw: 0.10384309455309618, dphi_t_st: -0.04987207965341171, dphi_il: -0.0417789094713421, dphi_k_st: 0.026384107223525653, dphi_a_st: 0.03273654577563634, dphi_a_sw: 0.011432338495146348, bias: -0.5237556661668552}
      swing_ankle: {phi_a_sw: -0.06663157788491325, dphi_a_sw: -0.03438973966425464, bias: 0.05276942126092107}
      hip_adduction: {phi_a_st: 0.1554824409691502, dphi_a_st: -0.02734549468689014, phi_roll: -0.016103198371905027, phi_yaw: -0.10664290247971295, phi_add: 0.08930701935292751, dphi_roll: 0.12097778534078184, dphi_yaw: 0.05781818877389509, dphi_add: -0.08464884701981268, bias: 0.20213405905230203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148180127480126, inter_leg: 1.0290325195823424, stance_knee: 0.9331008030535284, swing_knee: 0.8499360942564691, stance_ankle: 1.0445014691906562, swing_ankle: 1.0174616310344773, hip_adduction: 0.9965607066751185}
    pd_gains:
      upper_body: {kp: 36.86079344085701, kd: 1.1045203229177771}
      inter_leg: {kp: 28.052335880734287, kd: 0.2225848699618051}
      stance_knee: {kp: 39.644508455337466, kd: 1.315187759228223}
      swing_knee: {kp: 2.737340666321986, kd: 0.09819944559165729}
      stance_ankle: {kp: 34.48918483565832, kd: 0.44346526440249423}
      swing_ankle: {kp: 6.754979068967788, kd: 0.4595939276576446}
      hip_adduction: {kp: 15.50975559316582, kd: 1.035042367091544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05225210166686014, phi_a_st: -0.1811170558937436, dphi_b: -0.045543535031748884, dphi_k_st: 0.08749468032335077, dphi_k_sw: -0.0029449903412613688, dphi_a_st: -0.01873523119600976, bias: -0.4617840053494675}
      inter_leg: {phi_t_st: -0.031360407045918456, phi_il: -0.005770038525597326, phi_k_st: 0.05487964984723689, phi_k_sw: -0.14987302035001904, phi_a_st: 0.04590840988738789, dphi_il: -0.14060960655348506, bias: 0.4858332469603645}
      stance_knee: {phi_k_st: 0.030891489024198415, dphi_k_st: 0.027051969607261077, bias: 0.08620315440860414}
      swing_knee: {phi_k_sw: 0.09102082995408785, dphi_k_sw: -0.031548894538059924, bias: -0.1419718719620315}
      stance_ankle: {phi_b: -0.040088150295034645, phi_k_st: 0.020129681675269566, phi_a_st: 0.015719274641077786, phi_a_sw: 0.1045931026565967, dphi_t_st: -0.05890724990589445, dphi_il: -0.0232317862397668, dphi_k_st: 0.007914030863185846, dphi_a_st: 0.011053690113607845, dphi_a_sw: -0.0034597653372042177, bias: -0.544889196365726}
      swing_ankle: {phi_a_sw: -0.06700616771738627, dphi_a_sw: -0.009911694716036826, bias: 0.055672346423109295}
      hip_adduction: {phi_a_st: 0.1715329423259373, dphi_a_st: -0.016828459119157573, phi_roll: 0.046996468982949985, phi_yaw: -0.15045627273120218, phi_add: 0.09879367520687053, dphi_roll: 0.096625668312594, dphi_yaw: 0.07017621113011571, dphi_add: -0.08594272345003923, bias: 0.16087952382461176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 1.0025938310867526, stance_knee: 0.9839898374331703, swing_knee: 0.853487819942132, stance_ankle: 1.0387766433632986, swing_ankle: 1.0085933753660536, hip_adduction: 0.9946187485995238}
    pd_gains:
      upper_body: {kp: 36.86488669471932, kd: 1.101178397033623}
      inter_leg: {kp: 28.054405743825704, kd: 0.20307022021860976}
      stance_knee: {kp: 39.6267136680065, kd: 1.3150528298512971}
      swing_knee: {kp: 2.779851914999234, kd: 0.10189206012331364}
      stance_ankle: {kp: 34.451144970873315, kd: 0.373494997892948}
      swing_ankle: {kp: 6.778868172599411, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.533362237409278, kd: 1.0593179222972136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05839578129133497, phi_a_st: -0.19176826379814121, dphi_b: -0.036140125439037316, dphi_k_st: 0.06209503210062361, dphi_k_sw: -0.01020180658436833, dphi_a_st: -0.007883373721273384, bias: -0.4610648813462341}
      inter_leg: {phi_t_st: -0.04848913371761778, phi_il: 0.006216341070400586, phi_k_st: 0.05644078787733802, phi_k_sw: -0.1504639852920946, phi_a_st: 0.05667067097555854, dphi_il: -0.12244527545100285, bias: 0.4781884757753989}
      stance_knee: {phi_k_st: 0.021335479435815423, dphi_k_st: 0.07528150670168739, bias: 0.06526013822149467}
      swing_knee: {phi_k_sw: 0.0859619800393215, dphi_k_sw: -0.03973898200941474, bias: -0.1276585130023935}
      stance_ankle: {phi_b: -0.06444302073395787, phi_k_st: 0.009284468545689647, phi_a_st: 0.02637618670127785, phi_a_sw: 0.10358591155642434, dphi_t_st: -0.03487324299210047, dphi_il: -0.03759140763304306, dphi_k_st: 0.020355156459177667, dphi_a_st: 0.016285710872140997, dphi_a_sw: 0.008376829241921362, bias: -0.5259586244170307}
      swing_ankle: {phi_a_sw: -0.060793393851579815, dphi_a_sw: -0.03539923599504392, bias: 0.04394270174904311}
      hip_adduction: {phi_a_st: 0.1176344200771742, dphi_a_st: -0.05573445853071469, phi_roll: 0.06435399895180381, phi_yaw: -0.1264223424092054, phi_add: 0.09468738294500226, dphi_roll: 0.12741858298768594, dphi_yaw: 0.06609439323763192, dphi_add: -0.0810242775135318, bias: 0.19065407273776963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9144401406296427, inter_leg: 1.024387335910533, stance_knee: 0.9365874213743919, swing_knee: 0.8441686955276063, stance_ankle: 1.0419487025451823, swing_ankle: 1.0231511904292885, hip_adduction: 0.9991998760777576}
    pd_gains:
      upper_body: {kp: 36.873197789080116, kd: 1.1208509685031132}
      inter_leg: {kp: 28.03550951169448, kd: 0.21157274506316706}
      stance_knee: {kp: 39.64226611576791, kd: 1.319240978261604}
      swing_knee: {kp: 2.7358522338739713, kd: 0.1274358512148002}
      stance_ankle: {kp: 34.465066528272786, kd: 0.4398550929600447}
      swing_ankle: {kp: 6.784244949645709, kd: 0.4288994623506945}
      hip_adduction: {kp: 15.530403084276779, kd: 1.0218253221559228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04147275177442768, phi_a_st: -0.18530653699688626, dphi_b: -0.03734735849664247, dphi_k_st: 0.08807147407064815, dphi_k_sw: -0.008801229520922861, dphi_a_st: -0.01418219008748884, bias: -0.4754160810168047}
      inter_leg: {phi_t_st: -0.04327894234047116, phi_il: -0.019460721503265388, phi_k_st: 0.042299753986384234, phi_k_sw: -0.16711634376455728, phi_a_st: 0.05192452204025554, dphi_il: -0.16126097209637463, bias: 0.493965227164806}
      stance_knee: {phi_k_st: 0.0053673821488492875, dphi_k_st: 0.09461450554370168, bias: 0.08125700129536235}
      swing_knee: {phi_k_sw: 0.093799998831523, dphi_k_sw: 0.033574202208044635, bias: -0.1277333982978668}
      stance_ankle: {phi_b: -0.0386079390606098, phi_k_st: 0.01750696619358133, phi_a_st: 0.07269967509324957, phi_a_sw: 0.10968121715226778, dphi_t_st: -0.06891111187114532, dphi_il: -0.025136366084249854, dphi_k_st: -0.005046557525835987, dphi_a_st: 0.03712298326523882, dphi_a_sw: -0.004242422158352287, bias: -0.5289762154791514}
      swing_ankle: {phi_a_sw: -0.043144600213922135, dphi_a_sw: -0.06806087831296767, bias: 0.048998776620638895}
      hip_adduction: {phi_a_st: 0.14726920709433075, dphi_a_st: -0.0436073563572971, phi_roll: 0.03922759542870737, phi_yaw: -0.13786822245726427, phi_add: 0.098791210570604, dphi_roll: 0.10652085793243755, dphi_yaw: 0.07402159919137291, dphi_add: -0.1294249579589413, bias: 0.18784090897380648}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9845276987847154, inter_leg: 1.002323193602, stance_knee: 1.0013520447768343, swing_knee: 0.8258796142093405, stance_ankle: 1.0127477784626415, swing_ankle: 1.0318840613356919, hip_adduction: 1.0077414600913999}
    pd_gains:
      upper_body: {kp: 36.85783446432892, kd: 1.1202840994261969}
      inter_leg: {kp: 28.03844668221881, kd: 0.18198502117533039}
      stance_knee: {kp: 39.66065792271693, kd: 1.3324816344233386}
      swing_knee: {kp: 2.7585497878324077, kd: 0.12714541146005418}
      stance_ankle: {kp: 34.46613495336879, kd: 0.3855089961816414}
      swing_ankle: {kp: 6.7011714012407175, kd: 0.47248406451833425}
      hip_adduction: {kp: 15.513010832846485, kd: 1.0615121092828381}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056103353245437575, phi_a_st: -0.18035842518139164, dphi_b: -0.03265285286225319, dphi_k_st: 0.0502425359868194, dphi_k_sw: -0.01661977496979052, dphi_a_st: 0.006806997710247835, bias: -0.4539827202380107}
      inter_leg: {phi_t_st: -0.05349026789853596, phi_il: -0.007686026762677535, phi_k_st: 0.07698378294980639, phi_k_sw: -0.15345106237229267, phi_a_st: 0.05659256730282197, dphi_il: -0.1487023623327755, bias: 0.500903475204291}
      stance_knee: {phi_k_st: 0.002268248378275714, dphi_k_st: 0.059600478795034814, bias: 0.07273870376636865}
      swing_knee: {phi_k_sw: 0.06735195613764029, dphi_k_sw: -0.018567781108440384, bias: -0.14610058010189414}
      stance_ankle: {phi_b: -0.034501419131096535, phi_k_st: 0.012698522823882024, phi_a_st: 0.022471605500001584, phi_a_sw: 0.11365700917562226, dphi_t_st: -0.01789921617796093, dphi_il: -0.019199505092868854, dphi_k_st: 0.022960521359058197, dphi_a_st: 0.017623201047965612, dphi_a_sw: 0.002541814782512304, bias: -0.5207378921089392}
      swing_ankle: {phi_a_sw: -0.05187944512915686, dphi_a_sw: -0.052220121959375976, bias: 0.039727808708302954}
      hip_adduction: {phi_a_st: 0.15020022835384944, dphi_a_st: -0.07886020727087495, phi_roll: 0.007663315125284029, phi_yaw: -0.13415407825874764, phi_add: 0.1014725494673996, dphi_roll: 0.1382729800544886, dphi_yaw: 0.0753833137100351, dphi_add: -0.10575697913579804, bias: 0.20943978017469028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0043700214386546, inter_leg: 1.0408258822551362, stance_knee: 0.925631436009476, swing_knee: 0.8611420189568472, stance_ankle: 1.0218966372519225, swing_ankle: 1.0271683041456061, hip_adduction: 1.0018579195498427}
    pd_gains:
      upper_body: {kp: 36.86994429002024, kd: 1.1017187581797736}
      inter_leg: {kp: 28.040843684846546, kd: 0.20288361297005944}
      stance_knee: {kp: 39.63917992115767, kd: 1.3064440694627677}
      swing_knee: {kp: 2.7737899439888682, kd: 0.11257772624621815}
      stance_ankle: {kp: 34.45629170958857, kd: 0.37329447735911786}
      swing_ankle: {kp: 6.765836489564231, kd: 0.4294440364030233}
      hip_adduction: {kp: 15.52762513041743, kd: 1.0466211752434924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0651371026764959, phi_a_st: -0.1823709647224464, dphi_b: -0.062258464891843, dphi_k_st: 0.0827781335304601, dphi_k_sw: -0.021843084736860554, dphi_a_st: -0.01568984097297451, bias: -0.4568485022921541}
      inter_leg: {phi_t_st: -0.04509958116095794, phi_il: -0.010645047672739067, phi_k_st: 0.057122245281409335, phi_k_sw: -0.1595841432191281, phi_a_st: 0.05473353606772549, dphi_il: -0.15397972985114416, bias: 0.48170919610260543}
      stance_knee: {phi_k_st: 0.0026409478456769792, dphi_k_st: 0.08106341879685733, bias: 0.06647652588517135}
      swing_knee: {phi_k_sw: 0.08346159030464413, dphi_k_sw: -0.026221617406544034, bias: -0.13277718376636657}
      stance_ankle: {phi_b: -0.042592050746459977, phi_k_st: 0.023228028832363988, phi_a_st: 0.031917657031324216, phi_a_sw: 0.10555355798998188, dphi_t_st: -0.059512067091602304, dphi_il: -0.03348276634537588, dphi_k_st: 0.023959907713744226, dphi_a_st: 0.0030326352460143032, dphi_a_sw: 0.013631142262618285, bias: -0.5414888522070317}
      swing_ankle: {phi_a_sw: -0.06961158908626212, dphi_a_sw: -0.030760301495244228, bias: 0.04991554404358606}
      hip_adduction: {phi_a_st: 0.13567310682901965, dphi_a_st: -0.02394921539452982, phi_roll: 0.0032312590104611114, phi_yaw: -0.12978009892237727, phi_add: 0.11188952863657901, dphi_roll: 0.12267715631481839, dphi_yaw: 0.077102493621153, dphi_add: -0.08867705580531017, bias: 0.17912834984876738}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926932568753112, inter_leg: 0.9981565136993601, stance_knee: 0.9780745255336319, swing_knee: 0.8563767355130213, stance_ankle: 1.0377552572813162, swing_ankle: 1.0111812076263462, hip_adduction: 0.9921308522666286}
    pd_gains:
      upper_body: {kp: 36.87803533927867, kd: 1.10259810837004}
      inter_leg: {kp: 28.040219162535326, kd: 0.20001557230860934}
      stance_knee: {kp: 39.632404251761606, kd: 1.307409815205282}
      swing_knee: {kp: 2.7438197721508693, kd: 0.1204723821727219}
      stance_ankle: {kp: 34.45773201164338, kd: 0.37428039173378963}
      swing_ankle: {kp: 6.798952552556228, kd: 0.4313646970623443}
      hip_adduction: {kp: 15.525810503455608, kd: 1.0693139979932353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05750097330805355, phi_a_st: -0.16659860299004592, dphi_b: -0.025235386269103835, dphi_k_st: 0.0557081630801723, dphi_k_sw: -0.012683909467041714, dphi_a_st: -0.009043643541580984, bias: -0.4647280983120788}
      inter_leg: {phi_t_st: -0.044310670898362804, phi_il: 0.002590306960856277, phi_k_st: 0.04573844921263833, phi_k_sw: -0.15004202234979447, phi_a_st: 0.04193807248174316, dphi_il: -0.15842676279422102, bias: 0.4779484158682827}
      stance_knee: {phi_k_st: 0.031745975128497445, dphi_k_st: 0.07783401300209525, bias: 0.07195845770720262}
      swing_knee: {phi_k_sw: 0.0800400717102371, dphi_k_sw: 0.0066267640007258415, bias: -0.12546705009468087}
      stance_ankle: {phi_b: -0.0576440016943547, phi_k_st: 0.00328944212681942, phi_a_st: 0.026396921223092788, phi_a_sw: 0.08960240931217048, dphi_t_st: -0.021289429282238703, dphi_il: -0.03330762692963198, dphi_k_st: 0.022960892672511394, dphi_a_st: 0.0034548877156182854, dphi_a_sw: 0.002716385003118333, bias: -0.541585521721667}
      swing_ankle: {phi_a_sw: -0.060215650515025095, dphi_a_sw: -0.03583168138375821, bias: 0.055637654413526576}
      hip_adduction: {phi_a_st: 0.15415224051113574, dphi_a_st: -0.05328110531794997, phi_roll: 0.05844430194014594, phi_yaw: -0.12841051107578205, phi_add: 0.11385992190550277, dphi_roll: 0.09222348759802626, dphi_yaw: 0.06563997511222354, dphi_add: -0.08334068222570407, bias: 0.18279578579373257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313224488656012, inter_leg: 1.0015720894108167, stance_knee: 0.9877334180479416, swing_knee: 0.8576762537598399, stance_ankle: 1.056948450588505, swing_ankle: 0.991826308627631, hip_adduction: 0.9873301400151377}
    pd_gains:
      upper_body: {kp: 36.85677390457771, kd: 1.1024069142591237}
      inter_leg: {kp: 28.039288782191615, kd: 0.20925626284558063}
      stance_knee: {kp: 39.62588339382528, kd: 1.2944721216493698}
      swing_knee: {kp: 2.7406772904532235, kd: 0.09498016789280372}
      stance_ankle: {kp: 34.463758897068445, kd: 0.38309556651007404}
      swing_ankle: {kp: 6.782866460228032, kd: 0.4332798091158545}
      hip_adduction: {kp: 15.531562863734948, kd: 1.066398004029941}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05967659564603186, phi_a_st: -0.17745614816898192, dphi_b: -0.04806980115650634, dphi_k_st: 0.0635888466991911, dphi_k_sw: -0.012905562051469689, dphi_a_st: -0.012497269054600892, bias: -0.4632317129110229}
      inter_leg: {phi_t_st: -0.04939261660910385, phi_il: -0.013713978418051238, phi_k_st: 0.04547789820195034, phi_k_sw: -0.1399266365469803, phi_a_st: 0.05323700240441753, dphi_il: -0.15122625250380997, bias: 0.49494568855093396}
      stance_knee: {phi_k_st: 0.029681331124349456, dphi_k_st: 0.08002590170529686, bias: 0.05468852631597625}
      swing_knee: {phi_k_sw: 0.10318843484382668, dphi_k_sw: 1.1316995080152322e-05, bias: -0.15224042482048958}
      stance_ankle: {phi_b: -0.03500605673911042, phi_k_st: 0.02137324527818843, phi_a_st: 0.024987939301097346, phi_a_sw: 0.09038581261900978, dphi_t_st: -0.027491795399441417, dphi_il: -0.03314585564649768, dphi_k_st: -0.02222734984636203, dphi_a_st: 0.002523512147385344, dphi_a_sw: 0.008673094301182729, bias: -0.5439984088271603}
      swing_ankle: {phi_a_sw: -0.055391600631310926, dphi_a_sw: -0.05077791073247058, bias: 0.03733932654079666}
      hip_adduction: {phi_a_st: 0.14660000443111346, dphi_a_st: -0.04443664636819224, phi_roll: 0.06332895698378935, phi_yaw: -0.13015659563062962, phi_add: 0.10688818235412963, dphi_roll: 0.09764501730262191, dphi_yaw: 0.06690122637544958, dphi_add: -0.0886902345917197, bias: 0.1920525579336003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205346282458693, inter_leg: 1.0350840394669925, stance_knee: 0.9855663562604683, swing_knee: 0.8495149059654366, stance_ankle: 1.0451731941025424, swing_ankle: 1.0047951677595426, hip_adduction: 1.0138542310991763}
    pd_gains:
      upper_body: {kp: 36.86574949867232, kd: 1.1196686686063795}
      inter_leg: {kp: 28.04382446782411, kd: 0.19783898963228191}
      stance_knee: {kp: 39.640322507185374, kd: 1.2957142947162292}
      swing_knee: {kp: 2.7730506029347026, kd: 0.11791387935604837}
      stance_ankle: {kp: 34.463289033026086, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.767092839765423, kd: 0.417432109039046}
      hip_adduction: {kp: 15.536459383678663, kd: 1.0346429893303708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04682142073808106, phi_a_st: -0.18702345136511517, dphi_b: -0.04960148323772876, dphi_k_st: 0.08724734668711356, dphi_k_sw: -0.01362686420306206, dphi_a_st: -0.023091780566291548, bias: -0.4593387756164025}
      inter_leg: {phi_t_st: -0.028647320375944904, phi_il: -0.01357050522995123, phi_k_st: 0.037297043386812265, phi_k_sw: -0.16464317287960253, phi_a_st: 0.0697396221251267, dphi_il: -0.16579717078741693, bias: 0.5005345657229896}
      stance_knee: {phi_k_st: 0.0015718284749127107, dphi_k_st: 0.053365237500850385, bias: 0.06960889496896037}
      swing_knee: {phi_k_sw: 0.08469810157348077, dphi_k_sw: -0.02927739187630122, bias: -0.13935551562799203}
      stance_ankle: {phi_b: -0.02720191853725084, phi_k_st: 0.00846558325447061, phi_a_st: 0.024027147470005703, phi_a_sw: 0.10829363489602015, dphi_t_st: -0.05781578907345245, dphi_il: -0.022061088883015483, dphi_k_st: 0.0037367700584596875, dphi_a_st: 0.011826246190328212, dphi_a_sw: -0.009405979866633031, bias: -0.5266826197506145}
      swing_ankle: {phi_a_sw: -0.04670734588985883, dphi_a_sw: -0.06895547141593475, bias: 0.061842256705174535}
      hip_adduction: {phi_a_st: 0.13127707012073622, dphi_a_st: -0.050100460573324616, phi_roll: -0.00012708035529084873, phi_yaw: -0.1349482868037067, phi_add: 0.11056083723781927, dphi_roll: 0.10603730059101259, dphi_yaw: 0.07576636698435754, dphi_add: -0.09248153228702627, bias: 0.1721668608608157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9941458923599218, inter_leg: 1.0294966620493493, stance_knee: 0.931951152173296, swing_knee: 0.8539550486050782, stance_ankle: 1.0320819408927497, swing_ankle: 1.0248393701479168, hip_adduction: 0.9955425670591325}
    pd_gains:
      upper_body: {kp: 36.864309976674214, kd: 1.1135644232764381}
      inter_leg: {kp: 28.05029413000767, kd: 0.21229663041817207}
      stance_knee: {kp: 39.6494321414559, kd: 1.3143983772641976}
      swing_knee: {kp: 2.780759240355059, kd: 0.11793009572897933}
      stance_ankle: {kp: 34.463860188481675, kd: 0.35787577219353955}
      swing_ankle: {kp: 6.767794487019046, kd: 0.43060075408940773}
      hip_adduction: {kp: 15.531425470064589, kd: 1.0459659040262108}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06855162617450149, phi_a_st: -0.18451396687683777, dphi_b: -0.06126491317102416, dphi_k_st: 0.08506936371924223, dphi_k_sw: -0.0245430046825265, dphi_a_st: -0.005553825121131444, bias: -0.45379168926636926}
      inter_leg: {phi_t_st: -0.06103343431402471, phi_il: -0.014539830246984946, phi_k_st: 0.06041981782185504, phi_k_sw: -0.1671807035006919, phi_a_st: 0.06523981795915294, dphi_il: -0.14580582904001527, bias: 0.4927523560249478}
      stance_knee: {phi_k_st: 0.0020005488940113367, dphi_k_st: 0.09183833083458365, bias: 0.07092952607775688}
      swing_knee: {phi_k_sw: 0.08333825922886105, dphi_k_sw: -0.03220421759205914, bias: -0.1346517989550874}
      stance_ankle: {phi_b: -0.04711078445720762, phi_k_st: 0.01523229325185652, phi_a_st: 0.024555963838669738, phi_a_sw: 0.10134761909071628, dphi_t_st: -0.05625392059516189, dphi_il: -0.035817173157499445, dphi_k_st: 0.031810161388209926, dphi_a_st: 0.015307371414602738, dphi_a_sw: 0.011543705530519475, bias: -0.5345439848919996}
      swing_ankle: {phi_a_sw: -0.06822052169324613, dphi_a_sw: -0.03800772215336715, bias: 0.05478028501494742}
      hip_adduction: {phi_a_st: 0.12573158494566075, dphi_a_st: -0.0274868048039493, phi_roll: 0.005366839724936815, phi_yaw: -0.1304749911533799, phi_add: 0.11349156833441167, dphi_roll: 0.1151056687121825, dphi_yaw: 0.07335718347576271, dphi_add: -0.08927007431427306, bias: 0.1881957289136923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9970523197258094, inter_leg: 1.0350840394669925, stance_knee: 0.9368988947002577, swing_knee: 0.8602902699873103, stance_ankle: 1.0384770387325164, swing_ankle: 1.0136759497158299, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.87078043862768, kd: 1.1206857648246025}
      inter_leg: {kp: 28.036907528643177, kd: 0.19783898963228191}
      stance_knee: {kp: 39.639393497420485, kd: 1.3176718875940885}
      swing_knee: {kp: 2.7357056250072826, kd: 0.11791387935604837}
      stance_ankle: {kp: 34.463289033026086, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.81180392403595, kd: 0.4300145601824751}
      hip_adduction: {kp: 15.535442542869239, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06081252985675444, phi_a_st: -0.18702345136511517, dphi_b: -0.04960148323772876, dphi_k_st: 0.08724734668711356, dphi_k_sw: -0.023626147507779534, dphi_a_st: 0.0008355565983253935, bias: -0.46003029935728174}
      inter_leg: {phi_t_st: -0.03540856363082892, phi_il: -0.008409247421876577, phi_k_st: 0.054791217595660545, phi_k_sw: -0.15142499111073246, phi_a_st: 0.05014657280535401, dphi_il: -0.16579717078741693, bias: 0.4895510217893141}
      stance_knee: {phi_k_st: 0.009504637277166775, dphi_k_st: 0.08462104293782943, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.06037727258600778, dphi_k_sw: -0.02927739187630122, bias: -0.13403732279468206}
      stance_ankle: {phi_b: -0.03294040555963259, phi_k_st: 0.01876928882838505, phi_a_st: 0.024027147470005703, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.06816023653425632, dphi_il: -0.04134507301338508, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.010094276702389954, dphi_a_sw: -0.011581866788661835, bias: -0.522260822945431}
      swing_ankle: {phi_a_sw: -0.0729431638281858, dphi_a_sw: -0.06895547141593475, bias: 0.03868427504771856}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.01767211626477945, phi_roll: 0.011460988077712023, phi_yaw: -0.1349482868037067, phi_add: 0.10310623772682866, dphi_roll: 0.10708176983387246, dphi_yaw: 0.08932993173104194, dphi_add: -0.09367783418108704, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920289077443458, inter_leg: 0.9884908974845719, stance_knee: 0.9733313076855261, swing_knee: 0.8522244366916193, stance_ankle: 1.0297031023416274, swing_ankle: 1.0153718869048265, hip_adduction: 1.0155594613093377}
    pd_gains:
      upper_body: {kp: 36.876152593031385, kd: 1.081934695106299}
      inter_leg: {kp: 28.038476605855074, kd: 0.20663391964032535}
      stance_knee: {kp: 39.64898579186025, kd: 1.2946040562764562}
      swing_knee: {kp: 2.7725633148654896, kd: 0.1016924253301686}
      stance_ankle: {kp: 34.47149551016828, kd: 0.3949325705362194}
      swing_ankle: {kp: 6.785520737348934, kd: 0.4491892636494779}
      hip_adduction: {kp: 15.53263239362899, kd: 1.0324402238268242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490498421915917, phi_a_st: -0.1831175554655871, dphi_b: -0.047429271044077646, dphi_k_st: 0.07382382760015817, dphi_k_sw: -0.019097029900571938, dphi_a_st: -0.017976914260326916, bias: -0.45526898130785437}
      inter_leg: {phi_t_st: -0.02782459034227403, phi_il: -0.009969293406962345, phi_k_st: 0.04701726239901309, phi_k_sw: -0.15322752862354047, phi_a_st: 0.06809913841481867, dphi_il: -0.14464511485705878, bias: 0.5001507775061296}
      stance_knee: {phi_k_st: 0.009310267777995238, dphi_k_st: 0.05896384292990306, bias: 0.07257452555700054}
      swing_knee: {phi_k_sw: 0.08214523777310437, dphi_k_sw: -0.003666684548552326, bias: -0.13535293426440725}
      stance_ankle: {phi_b: -0.023403873466515783, phi_k_st: 0.017002404549108383, phi_a_st: 0.018801211801266496, phi_a_sw: 0.1230900892392787, dphi_t_st: -0.05919236255730223, dphi_il: -0.043921370753656735, dphi_k_st: 0.014813692980674788, dphi_a_st: 0.018137791579421997, dphi_a_sw: 0.01286871860531914, bias: -0.5427242096651461}
      swing_ankle: {phi_a_sw: -0.0589922115550654, dphi_a_sw: -0.04249320261246538, bias: 0.06359390780076225}
      hip_adduction: {phi_a_st: 0.15372709967909287, dphi_a_st: -0.09626441957754091, phi_roll: 0.00237404629759092, phi_yaw: -0.11902082876231888, phi_add: 0.09113215916998418, dphi_roll: 0.1723125071490254, dphi_yaw: 0.08014724499736925, dphi_add: -0.10332682491095116, bias: 0.2046776914123582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.004847703201356, inter_leg: 1.0778127006924632, stance_knee: 0.9903929916312361, swing_knee: 0.852179852393685, stance_ankle: 1.0436935942694527, swing_ankle: 1.0039157545778166, hip_adduction: 1.0008901519021558}
    pd_gains:
      upper_body: {kp: 36.859764818161395, kd: 1.0975721999963612}
      inter_leg: {kp: 28.039708595579864, kd: 0.21132392724333937}
      stance_knee: {kp: 39.61944890877446, kd: 1.3112967996097504}
      swing_knee: {kp: 2.7421463211265418, kd: 0.10043317597540667}
      stance_ankle: {kp: 34.49027252278213, kd: 0.3739492055296634}
      swing_ankle: {kp: 6.806923900181693, kd: 0.459684832838047}
      hip_adduction: {kp: 15.52570836989967, kd: 1.0685288122846273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0685362715271923, phi_a_st: -0.19555548208051188, dphi_b: -0.03867043549934346, dphi_k_st: 0.056692019708658746, dphi_k_sw: -0.006501419923734864, dphi_a_st: -0.016913806147426616, bias: -0.45800376297215195}
      inter_leg: {phi_t_st: -0.046514318002226676, phi_il: -0.01285145930154741, phi_k_st: 0.05964390764704965, phi_k_sw: -0.14190372941875357, phi_a_st: 0.051091929258609434, dphi_il: -0.14818249013653234, bias: 0.5079812833645966}
      stance_knee: {phi_k_st: 0.024872791274167114, dphi_k_st: 0.03498017546930873, bias: 0.07500987544632758}
      swing_knee: {phi_k_sw: 0.09178092119776886, dphi_k_sw: -0.028476503807494547, bias: -0.14127067914586536}
      stance_ankle: {phi_b: -0.06914674307115469, phi_k_st: 0.005369386551477325, phi_a_st: 0.06674245130374468, phi_a_sw: 0.1250856856607316, dphi_t_st: -0.03865445981272197, dphi_il: -0.027612549229540564, dphi_k_st: -0.007119638699251969, dphi_a_st: 0.013621002198757812, dphi_a_sw: 0.0012058924636439861, bias: -0.5434265527260996}
      swing_ankle: {phi_a_sw: -0.07348187116027247, dphi_a_sw: -0.03388786137275648, bias: 0.05574546194142214}
      hip_adduction: {phi_a_st: 0.1623903377883916, dphi_a_st: -0.05661484350414403, phi_roll: 0.03471194243060477, phi_yaw: -0.13227128214192543, phi_add: 0.11877747859141077, dphi_roll: 0.0906715232166546, dphi_yaw: 0.074044504207051, dphi_add: -0.08742122673744941, bias: 0.18292340706359675}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234960312788576, inter_leg: 0.9907930450505794, stance_knee: 0.9427008640902613, swing_knee: 0.8514455148220935, stance_ankle: 1.051392279691635, swing_ankle: 1.0106701170524117, hip_adduction: 1.0136012761923914}
    pd_gains:
      upper_body: {kp: 36.87927439455815, kd: 1.1079846072007191}
      inter_leg: {kp: 28.037985907744414, kd: 0.21671240591928112}
      stance_knee: {kp: 39.63012129087377, kd: 1.3194838907102626}
      swing_knee: {kp: 2.7579552649881647, kd: 0.09134829819840341}
      stance_ankle: {kp: 34.47767668264411, kd: 0.3910879795655924}
      swing_ankle: {kp: 6.7933779533329535, kd: 0.4582571217083471}
      hip_adduction: {kp: 15.537097020976859, kd: 1.0646523256586689}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05280959080593534, phi_a_st: -0.18524603781829485, dphi_b: -0.0380838319908269, dphi_k_st: 0.04839448914989278, dphi_k_sw: -0.01499752793740525, dphi_a_st: 0.003032371981456298, bias: -0.4619595240198374}
      inter_leg: {phi_t_st: -0.05075282445982418, phi_il: -0.020036002625698705, phi_k_st: 0.040745685184113145, phi_k_sw: -0.1490808451729692, phi_a_st: 0.06300520578689012, dphi_il: -0.1732007037101203, bias: 0.4949261647359638}
      stance_knee: {phi_k_st: 0.014357078330343349, dphi_k_st: 0.058956457292368855, bias: 0.05327170040547341}
      swing_knee: {phi_k_sw: 0.09179448900481381, dphi_k_sw: -0.012076693395787694, bias: -0.13819270908514267}
      stance_ankle: {phi_b: -0.028530202551221538, phi_k_st: 0.01914771353770604, phi_a_st: 0.027366271535288894, phi_a_sw: 0.12562993275512924, dphi_t_st: -0.05284268000643917, dphi_il: -0.043930920254943995, dphi_k_st: 0.0038494512593965045, dphi_a_st: 0.005225342003107785, dphi_a_sw: -0.0029531678880560398, bias: -0.5302498514977159}
      swing_ankle: {phi_a_sw: -0.037126174357324876, dphi_a_sw: -0.06867056163783371, bias: 0.06889447793679257}
      hip_adduction: {phi_a_st: 0.1165711416918168, dphi_a_st: -0.045209473122866044, phi_roll: 0.00999977876914372, phi_yaw: -0.1341683002447272, phi_add: 0.08939941206174551, dphi_roll: 0.1283199349866045, dphi_yaw: 0.07764392496030409, dphi_add: -0.09661122436624481, bias: 0.2053491614646387}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9239868504187725, inter_leg: 0.9929842348261994, stance_knee: 0.9923087046012617, swing_knee: 0.8290809165672857, stance_ankle: 1.0387372663838843, swing_ankle: 1.0061045067960173, hip_adduction: 1.0094304528296623}
    pd_gains:
      upper_body: {kp: 36.84627740840892, kd: 1.1080739863462563}
      inter_leg: {kp: 28.03801226650965, kd: 0.177056948836971}
      stance_knee: {kp: 39.638204689399124, kd: 1.315394260205119}
      swing_knee: {kp: 2.759235186124823, kd: 0.12151821777413864}
      stance_ankle: {kp: 34.46633226950666, kd: 0.38278311912080154}
      swing_ankle: {kp: 6.693732745339196, kd: 0.44149699910399015}
      hip_adduction: {kp: 15.511400253533962, kd: 1.0706431245577384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059698584777591684, phi_a_st: -0.18707925501263797, dphi_b: -0.038235978597690075, dphi_k_st: 0.03982847213944, dphi_k_sw: -0.007305434613024006, dphi_a_st: -0.011823795700706876, bias: -0.4349892718642681}
      inter_leg: {phi_t_st: -0.04318381946130507, phi_il: 0.0016182325197442449, phi_k_st: 0.06890770141706432, phi_k_sw: -0.14431149030070753, phi_a_st: 0.0714762150171992, dphi_il: -0.14106248193232515, bias: 0.49063347965542736}
      stance_knee: {phi_k_st: -0.00695035700936951, dphi_k_st: 0.06026576745180042, bias: 0.07078134180082568}
      swing_knee: {phi_k_sw: 0.09482666486808558, dphi_k_sw: -0.020517721777979094, bias: -0.146942304124481}
      stance_ankle: {phi_b: -0.03196553352000458, phi_k_st: 0.020119086908794374, phi_a_st: 0.01970336549909956, phi_a_sw: 0.11836560393285142, dphi_t_st: -0.019874378868385403, dphi_il: -0.020441920152300185, dphi_k_st: 0.03123199420811231, dphi_a_st: 0.022311849215233815, dphi_a_sw: -0.007330635975083329, bias: -0.5168803261389187}
      swing_ankle: {phi_a_sw: -0.044877340134310224, dphi_a_sw: -0.03806386928117427, bias: 0.03780495729952319}
      hip_adduction: {phi_a_st: 0.1501339998783159, dphi_a_st: -0.06659750971798294, phi_roll: 0.028369066774193968, phi_yaw: -0.10326125704616544, phi_add: 0.09720448385517803, dphi_roll: 0.1320726132387855, dphi_yaw: 0.08836828071174321, dphi_add: -0.11081581637142984, bias: 0.20865351392085732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.993222836548354, inter_leg: 1.0804999054196995, stance_knee: 1.008832789220734, swing_knee: 0.8666250420567951, stance_ankle: 1.052171827326449, swing_ankle: 0.9987207434490617, hip_adduction: 1.010749917719761}
    pd_gains:
      upper_body: {kp: 36.8633887024059, kd: 1.1137743972065017}
      inter_leg: {kp: 28.05544010238714, kd: 0.2088086602911969}
      stance_knee: {kp: 39.64084625767738, kd: 1.3224087663378736}
      swing_knee: {kp: 2.7845419159565536, kd: 0.09836589679451713}
      stance_ankle: {kp: 34.45186319736669, kd: 0.4434146114240129}
      swing_ankle: {kp: 6.781633471031903, kd: 0.44412503249864}
      hip_adduction: {kp: 15.528204187926825, kd: 1.06468968294461}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06714167399531622, phi_a_st: -0.18825739964365043, dphi_b: -0.03692328212296714, dphi_k_st: 0.06726038628783082, dphi_k_sw: -0.017838613928068753, dphi_a_st: 0.0006344541691434189, bias: -0.4720580371959124}
      inter_leg: {phi_t_st: -0.03254961431520713, phi_il: -0.013290746624649553, phi_k_st: 0.06693144252189945, phi_k_sw: -0.1509485222267068, phi_a_st: 0.054636863200989184, dphi_il: -0.1150745036826316, bias: 0.5055894082860579}
      stance_knee: {phi_k_st: -0.002114340063827533, dphi_k_st: 0.05318154066594296, bias: 0.06838842251404367}
      swing_knee: {phi_k_sw: 0.07722473677276626, dphi_k_sw: -0.04422190484160288, bias: -0.14885408983577153}
      stance_ankle: {phi_b: -0.03134848139518513, phi_k_st: 0.005565798079320295, phi_a_st: 0.016870591052798225, phi_a_sw: 0.10879314027052782, dphi_t_st: -0.05544293704587102, dphi_il: -0.04999544466980636, dphi_k_st: -0.0166057106441395, dphi_a_st: 0.0214587938888792, dphi_a_sw: 0.01386769859199001, bias: -0.5242709574927064}
      swing_ankle: {phi_a_sw: -0.07874135341240493, dphi_a_sw: -0.031944695004838625, bias: 0.041723478245576116}
      hip_adduction: {phi_a_st: 0.15671305015361925, dphi_a_st: -0.0688929591777872, phi_roll: 0.044817402523519845, phi_yaw: -0.11080061899059201, phi_add: 0.09379305573359216, dphi_roll: 0.13464896343833174, dphi_yaw: 0.08004589944956601, dphi_add: -0.0920640806902574, bias: 0.1725653698042507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9209535060044809, inter_leg: 1.0088642403683388, stance_knee: 0.9871108224228589, swing_knee: 0.8588569234843881, stance_ankle: 1.0308384754662108, swing_ankle: 1.016866007915047, hip_adduction: 1.0108637268578546}
    pd_gains:
      upper_body: {kp: 36.855711483903114, kd: 1.123710329023758}
      inter_leg: {kp: 28.039675669548775, kd: 0.20299255337537928}
      stance_knee: {kp: 39.63646752295723, kd: 1.322378432285421}
      swing_knee: {kp: 2.763934706308478, kd: 0.11420956488717868}
      stance_ankle: {kp: 34.47062848366757, kd: 0.3922037467015022}
      swing_ankle: {kp: 6.787373270730903, kd: 0.4447069664914023}
      hip_adduction: {kp: 15.527077263850236, kd: 1.0219690005137352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058555477058517685, phi_a_st: -0.19021571200075504, dphi_b: -0.03643717289321795, dphi_k_st: 0.06652982293950413, dphi_k_sw: -0.021149647383625205, dphi_a_st: -0.018336617250321825, bias: -0.46714755022791404}
      inter_leg: {phi_t_st: -0.05786968596481435, phi_il: 0.005253511124361682, phi_k_st: 0.04321988027458687, phi_k_sw: -0.14503102131881523, phi_a_st: 0.07183915560219567, dphi_il: -0.1448431008229729, bias: 0.49572136331171457}
      stance_knee: {phi_k_st: 0.01637459454791899, dphi_k_st: 0.0467124203779623, bias: 0.06925196968839899}
      swing_knee: {phi_k_sw: 0.09403141286131586, dphi_k_sw: -0.02082161686523474, bias: -0.13462002275581786}
      stance_ankle: {phi_b: -0.03462733694744097, phi_k_st: 0.011768481784418593, phi_a_st: 0.026716544003189194, phi_a_sw: 0.09129253256192436, dphi_t_st: -0.05970848003617521, dphi_il: -0.037085622405364914, dphi_k_st: -0.0031341313832224066, dphi_a_st: -0.009548392143543395, dphi_a_sw: -0.01773840245654945, bias: -0.5404047782823054}
      swing_ankle: {phi_a_sw: -0.059487435003411984, dphi_a_sw: -0.03488060190166864, bias: 0.06618663593558527}
      hip_adduction: {phi_a_st: 0.161346688552549, dphi_a_st: -0.04631993580156717, phi_roll: -0.009634274453159435, phi_yaw: -0.11603440972987883, phi_add: 0.09745969579574702, dphi_roll: 0.0977095288529061, dphi_yaw: 0.07822348817339557, dphi_add: -0.0920938940620365, bias: 0.20568089955296504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213967171999033, inter_leg: 0.9932558070871726, stance_knee: 0.9802844784548412, swing_knee: 0.8389849244653148, stance_ankle: 1.0385161717732663, swing_ankle: 1.0166194098517685, hip_adduction: 1.0064626295415156}
    pd_gains:
      upper_body: {kp: 36.862251575696966, kd: 1.1125532844932087}
      inter_leg: {kp: 28.043949265803327, kd: 0.21349734384853594}
      stance_knee: {kp: 39.63711962895793, kd: 1.3193515499428463}
      swing_knee: {kp: 2.765935447621437, kd: 0.11653429121367008}
      stance_ankle: {kp: 34.45302443897046, kd: 0.37458527772155226}
      swing_ankle: {kp: 6.796289432843513, kd: 0.42724591838231185}
      hip_adduction: {kp: 15.517472383071501, kd: 1.0688463335614133}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051574519201554696, phi_a_st: -0.18232192051399773, dphi_b: -0.032938672126001795, dphi_k_st: 0.07984865837169898, dphi_k_sw: -0.006239270267405039, dphi_a_st: -0.008979460524015319, bias: -0.46055276934727785}
      inter_leg: {phi_t_st: -0.02886405927110458, phi_il: 0.01288051214676061, phi_k_st: 0.04875524660754404, phi_k_sw: -0.14540271888403183, phi_a_st: 0.06257873482249338, dphi_il: -0.15195744106293474, bias: 0.47843102240724067}
      stance_knee: {phi_k_st: 0.030146993914458412, dphi_k_st: 0.06014634309175303, bias: 0.0566323082187845}
      swing_knee: {phi_k_sw: 0.0872921632300531, dphi_k_sw: -0.027532656576942566, bias: -0.14381146136560283}
      stance_ankle: {phi_b: -0.039738226811070934, phi_k_st: -0.018162515850843986, phi_a_st: 0.03154483433391857, phi_a_sw: 0.11902453889396745, dphi_t_st: -0.0390905511288341, dphi_il: -0.03855769828561911, dphi_k_st: 0.012270179341960449, dphi_a_st: 0.015104244848273728, dphi_a_sw: 0.0016157230358866143, bias: -0.548229177058283}
      swing_ankle: {phi_a_sw: -0.04122731560886763, dphi_a_sw: -0.04733402021291748, bias: 0.03009142479299479}
      hip_adduction: {phi_a_st: 0.11918020629415578, dphi_a_st: -0.036821031267345775, phi_roll: 0.06501674181860606, phi_yaw: -0.1119057990894119, phi_add: 0.09113458638135745, dphi_roll: 0.11515101687873659, dphi_yaw: 0.07538238085821954, dphi_add: -0.0855582023972933, bias: 0.1655959976482568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361839373361251, inter_leg: 1.0283173457664545, stance_knee: 1.0043833286663806, swing_knee: 0.865102485187282, stance_ankle: 1.034245511943473, swing_ankle: 0.9799568925069522, hip_adduction: 1.0005588463851394}
    pd_gains:
      upper_body: {kp: 36.84245941943004, kd: 1.103290475383649}
      inter_leg: {kp: 28.05892968765496, kd: 0.20464783985019344}
      stance_knee: {kp: 39.64444305409235, kd: 1.319082813598523}
      swing_knee: {kp: 2.7453927451790228, kd: 0.10439077075040316}
      stance_ankle: {kp: 34.45881656379248, kd: 0.37553726429417517}
      swing_ankle: {kp: 6.774691630220636, kd: 0.4427947043423901}
      hip_adduction: {kp: 15.53020581624659, kd: 1.0814845376026625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05014330993803641, phi_a_st: -0.1998289082325456, dphi_b: -0.023472948154916764, dphi_k_st: 0.07265020267920927, dphi_k_sw: -0.011059695015672805, dphi_a_st: -0.012334107257738116, bias: -0.4655408190499865}
      inter_leg: {phi_t_st: -0.03383701672538233, phi_il: -0.013196229835396048, phi_k_st: 0.042450345951108824, phi_k_sw: -0.14903055236078108, phi_a_st: 0.060142529141447555, dphi_il: -0.1681316117279149, bias: 0.5046691747142668}
      stance_knee: {phi_k_st: 0.02064281757038105, dphi_k_st: 0.04628272469323354, bias: 0.0642043713747808}
      swing_knee: {phi_k_sw: 0.08169331111050271, dphi_k_sw: -0.04017647125847562, bias: -0.13651123696994827}
      stance_ankle: {phi_b: -0.02611695579835408, phi_k_st: 0.00966388284338021, phi_a_st: 0.003170577805996751, phi_a_sw: 0.10736939322863781, dphi_t_st: -0.05724981263144956, dphi_il: -0.025286777440484305, dphi_k_st: -0.003609241182217816, dphi_a_st: -0.011434973721350442, dphi_a_sw: 0.02073414363931103, bias: -0.543284418629555}
      swing_ankle: {phi_a_sw: -0.03780805049978533, dphi_a_sw: -0.04173934592262438, bias: 0.03747587590864853}
      hip_adduction: {phi_a_st: 0.1246255784474937, dphi_a_st: -0.02808631126760762, phi_roll: 0.03435519098329792, phi_yaw: -0.11465644841852907, phi_add: 0.07768461915579088, dphi_roll: 0.10116675847073708, dphi_yaw: 0.06672049000332557, dphi_add: -0.07153797229178846, bias: 0.18286222661916346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917920685188366, inter_leg: 1.0031691266069194, stance_knee: 0.9891366186293992, swing_knee: 0.8262648467390066, stance_ankle: 1.0384388586944782, swing_ankle: 0.9973706863952803, hip_adduction: 1.0062195192108259}
    pd_gains:
      upper_body: {kp: 36.85259929949221, kd: 1.1147561243839523}
      inter_leg: {kp: 28.034899263687326, kd: 0.21726927960870485}
      stance_knee: {kp: 39.62475317131836, kd: 1.2996131965799271}
      swing_knee: {kp: 2.773565559480003, kd: 0.0995620435321923}
      stance_ankle: {kp: 34.46341231045096, kd: 0.3422792488334815}
      swing_ankle: {kp: 6.790514876931726, kd: 0.4241128454081964}
      hip_adduction: {kp: 15.51113533231758, kd: 1.0790552716710307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05910253010445435, phi_a_st: -0.19571799331468762, dphi_b: -0.04725793505208974, dphi_k_st: 0.07858371675817992, dphi_k_sw: -0.018364118964086535, dphi_a_st: -0.01717668122577545, bias: -0.45345228328789805}
      inter_leg: {phi_t_st: -0.04645880557192594, phi_il: -0.009325468512260153, phi_k_st: 0.05360449474899125, phi_k_sw: -0.15434982431245692, phi_a_st: 0.06895122798478855, dphi_il: -0.16336711903005027, bias: 0.4942660876546}
      stance_knee: {phi_k_st: 0.023106641927446762, dphi_k_st: 0.04438336515700375, bias: 0.06331897423086488}
      swing_knee: {phi_k_sw: 0.09470000270013908, dphi_k_sw: -0.020421041350652855, bias: -0.1297133571349136}
      stance_ankle: {phi_b: -0.04615645613892471, phi_k_st: 0.01607912631090091, phi_a_st: 0.019500510356963166, phi_a_sw: 0.09990136360465529, dphi_t_st: -0.05523464724040706, dphi_il: -0.028335670391085446, dphi_k_st: 0.0020712447880681367, dphi_a_st: -0.009003214177529747, dphi_a_sw: 0.02208499449920074, bias: -0.5527552304613482}
      swing_ankle: {phi_a_sw: -0.03795884054048303, dphi_a_sw: -0.06282870656376888, bias: 0.06023599630252029}
      hip_adduction: {phi_a_st: 0.15926467441604192, dphi_a_st: -0.039954778139392286, phi_roll: -0.023028557926604087, phi_yaw: -0.11914563459442062, phi_add: 0.1057179901241956, dphi_roll: 0.12334934243926647, dphi_yaw: 0.07592400259242067, dphi_add: -0.07311095527451499, bias: 0.20697399469560018}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273807247475723, inter_leg: 1.0088275954511856, stance_knee: 0.9874272478153705, swing_knee: 0.8495149059654366, stance_ankle: 1.016928343560984, swing_ankle: 1.0139524154879698, hip_adduction: 1.0178199836718569}
    pd_gains:
      upper_body: {kp: 36.863258522967975, kd: 1.1228471377189375}
      inter_leg: {kp: 28.04143330906129, kd: 0.1948291998315805}
      stance_knee: {kp: 39.64299584429394, kd: 1.324693026376163}
      swing_knee: {kp: 2.769660688513383, kd: 0.11040761465921824}
      stance_ankle: {kp: 34.47295339605177, kd: 0.36427944488714525}
      swing_ankle: {kp: 6.788422684965054, kd: 0.4361764305194622}
      hip_adduction: {kp: 15.525310433433868, kd: 1.072252579622323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.1876225008237057, dphi_b: -0.03676542148586543, dphi_k_st: 0.08044228464122102, dphi_k_sw: -0.01362686420306206, dphi_a_st: -0.004012469808590919, bias: -0.46754324277960235}
      inter_leg: {phi_t_st: -0.048177219762270254, phi_il: -0.002875717732723258, phi_k_st: 0.0382462411038494, phi_k_sw: -0.15248793089552037, phi_a_st: 0.06285269726800369, dphi_il: -0.15823680151435718, bias: 0.49999480025568727}
      stance_knee: {phi_k_st: 0.015506979492338294, dphi_k_st: 0.05219822703229627, bias: 0.0773705841022554}
      swing_knee: {phi_k_sw: 0.09130813320485404, dphi_k_sw: -0.03295517168006233, bias: -0.13855283865104795}
      stance_ankle: {phi_b: -0.02947234226997514, phi_k_st: 0.020967324581468147, phi_a_st: 0.03171433298819961, phi_a_sw: 0.12027840850076778, dphi_t_st: -0.05781578907345245, dphi_il: -0.03930036805966276, dphi_k_st: 0.030061840332176612, dphi_a_st: 0.03273654577563634, dphi_a_sw: -0.002542290558996926, bias: -0.5462882354502846}
      swing_ankle: {phi_a_sw: -0.05112423629233402, dphi_a_sw: -0.06164481676007434, bias: 0.03746404757343276}
      hip_adduction: {phi_a_st: 0.1256621992041644, dphi_a_st: -0.05284795204362506, phi_roll: -0.017313854394917515, phi_yaw: -0.12847560401713679, phi_add: 0.08786713651929345, dphi_roll: 0.10603730059101259, dphi_yaw: 0.05781818877389509, dphi_add: -0.10218242819890222, bias: 0.1684774956550054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256547039212979, inter_leg: 1.0132915520231887, stance_knee: 0.9885375763742013, swing_knee: 0.8558395123953588, stance_ankle: 1.032396151742846, swing_ankle: 0.9989846342824812, hip_adduction: 1.01134997688144}
    pd_gains:
      upper_body: {kp: 36.84685055117129, kd: 1.0983419916362802}
      inter_leg: {kp: 28.060394671033958, kd: 0.20211715942334393}
      stance_knee: {kp: 39.64764901255527, kd: 1.3283470001232875}
      swing_knee: {kp: 2.7726173049952796, kd: 0.10481272275184483}
      stance_ankle: {kp: 34.45799440819483, kd: 0.3799734147759344}
      swing_ankle: {kp: 6.774205253061783, kd: 0.41572278078950786}
      hip_adduction: {kp: 15.527330050350015, kd: 1.0653833032446682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04737908906428617, phi_a_st: -0.19017173001494342, dphi_b: -0.029048302588502023, dphi_k_st: 0.08387631152257392, dphi_k_sw: -0.02066631319823461, dphi_a_st: -0.022588928379699207, bias: -0.45173605252706023}
      inter_leg: {phi_t_st: -0.026587483171641824, phi_il: -0.0017572136302477586, phi_k_st: 0.05894203156327327, phi_k_sw: -0.1488382177356145, phi_a_st: 0.07145050355024815, dphi_il: -0.16982503185820685, bias: 0.5040238082509617}
      stance_knee: {phi_k_st: 0.023214754467044754, dphi_k_st: 0.0560580279875498, bias: 0.06901877875891438}
      swing_knee: {phi_k_sw: 0.08203555151238118, dphi_k_sw: -0.04550060303464556, bias: -0.13453531883838232}
      stance_ankle: {phi_b: -0.027068543826079202, phi_k_st: -0.001667192501501276, phi_a_st: 0.013001499343096379, phi_a_sw: 0.11822928948996154, dphi_t_st: -0.054906268488119817, dphi_il: -0.021466503198501935, dphi_k_st: 0.0022802727583186716, dphi_a_st: 0.015361964047907921, dphi_a_sw: 0.011167368647667533, bias: -0.5258355710319713}
      swing_ankle: {phi_a_sw: -0.0335209624548165, dphi_a_sw: -0.04901979734062567, bias: 0.06766699642860177}
      hip_adduction: {phi_a_st: 0.14317878116497992, dphi_a_st: -0.050456593928932376, phi_roll: -0.002158790674723193, phi_yaw: -0.12053616484111945, phi_add: 0.11500755720557614, dphi_roll: 0.11221631838685052, dphi_yaw: 0.07396579932160487, dphi_add: -0.07755979655678412, bias: 0.18043789368081764}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232978039204042, inter_leg: 1.0008936497817622, stance_knee: 0.9370603923053915, swing_knee: 0.849233878358527, stance_ankle: 1.0435875420986174, swing_ankle: 0.9811590298093414, hip_adduction: 0.9882606677370046}
    pd_gains:
      upper_body: {kp: 36.86353478446587, kd: 1.0996226405715916}
      inter_leg: {kp: 28.04054629970239, kd: 0.20083139147315593}
      stance_knee: {kp: 39.64075536853, kd: 1.316522710972961}
      swing_knee: {kp: 2.774535189014123, kd: 0.11456363999034282}
      stance_ankle: {kp: 34.440399122490646, kd: 0.3664794343383851}
      swing_ankle: {kp: 6.776944436904662, kd: 0.4353672873052385}
      hip_adduction: {kp: 15.517893848835499, kd: 1.0546284858311656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05388647341336822, phi_a_st: -0.18496664337813792, dphi_b: -0.0426983782636878, dphi_k_st: 0.08538542036508756, dphi_k_sw: -0.019825391135469703, dphi_a_st: -0.004305224325558891, bias: -0.47256023343925924}
      inter_leg: {phi_t_st: -0.032890012430591434, phi_il: 0.010000526492575714, phi_k_st: 0.060723410983924565, phi_k_sw: -0.15393149178251891, phi_a_st: 0.07548310514253234, dphi_il: -0.1658419371029415, bias: 0.49799113109469184}
      stance_knee: {phi_k_st: 0.0018820946658635283, dphi_k_st: 0.07310286197263283, bias: 0.07380286975315767}
      swing_knee: {phi_k_sw: 0.08466624951873755, dphi_k_sw: 0.01489935971647491, bias: -0.12584815210200406}
      stance_ankle: {phi_b: -0.04954771319372866, phi_k_st: -0.004563332910049176, phi_a_st: 0.0175601133608273, phi_a_sw: 0.10786565835026862, dphi_t_st: -0.04755946810383378, dphi_il: -0.04559395644153461, dphi_k_st: 0.019458270735423378, dphi_a_st: 0.008090751210247157, dphi_a_sw: 0.007380801135103943, bias: -0.5402482367359017}
      swing_ankle: {phi_a_sw: -0.03928150307359334, dphi_a_sw: -0.042525762957502225, bias: 0.05987120679840131}
      hip_adduction: {phi_a_st: 0.14282784185733668, dphi_a_st: -0.027645862696081925, phi_roll: -0.002107067811231029, phi_yaw: -0.12373037245748267, phi_add: 0.11431677651796034, dphi_roll: 0.12653808826783727, dphi_yaw: 0.07175479340896306, dphi_add: -0.08850481530153421, bias: 0.21700317217356774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920443226582186, inter_leg: 0.9971278121125415, stance_knee: 0.9822823826241951, swing_knee: 0.8436637405436432, stance_ankle: 1.0309269219952428, swing_ankle: 1.0078392426697065, hip_adduction: 1.0265276455183028}
    pd_gains:
      upper_body: {kp: 36.86859158295139, kd: 1.0795162210880558}
      inter_leg: {kp: 28.03085167334534, kd: 0.20884634341896205}
      stance_knee: {kp: 39.62552692735639, kd: 1.316678249494204}
      swing_knee: {kp: 2.763415565336062, kd: 0.11421256912424588}
      stance_ankle: {kp: 34.45841937252721, kd: 0.3821246352598779}
      swing_ankle: {kp: 6.8058661377289775, kd: 0.44272407883456366}
      hip_adduction: {kp: 15.522568303643055, kd: 1.0639431035790987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059345604739183516, phi_a_st: -0.17795579685176904, dphi_b: -0.04857510527296047, dphi_k_st: 0.06524093736117285, dphi_k_sw: -0.024598479047715137, dphi_a_st: -0.01794474071342865, bias: -0.4661127189988105}
      inter_leg: {phi_t_st: -0.04430086944404348, phi_il: 0.006802654334958811, phi_k_st: 0.03211480518622205, phi_k_sw: -0.1500013174645599, phi_a_st: 0.044866900633673754, dphi_il: -0.16611145033123667, bias: 0.4960201282454799}
      stance_knee: {phi_k_st: 0.007638574502475877, dphi_k_st: 0.08629163852182836, bias: 0.0641799199261163}
      swing_knee: {phi_k_sw: 0.08137677106606757, dphi_k_sw: -0.0006129627922875744, bias: -0.1309084463374821}
      stance_ankle: {phi_b: -0.035002741528967256, phi_k_st: 0.006220396730316037, phi_a_st: 0.01819371559270835, phi_a_sw: 0.10432249092414143, dphi_t_st: -0.053265056581226385, dphi_il: -0.04735583799794319, dphi_k_st: -0.021313399890789855, dphi_a_st: 0.010563312095786563, dphi_a_sw: 0.0021908134482311117, bias: -0.5405580115217127}
      swing_ankle: {phi_a_sw: -0.06314616901344618, dphi_a_sw: -0.038582392862662504, bias: 0.04472867407045968}
      hip_adduction: {phi_a_st: 0.15688106653808853, dphi_a_st: -0.09522708192680937, phi_roll: 0.008010468705660488, phi_yaw: -0.12150171644121088, phi_add: 0.09776261864453421, dphi_roll: 0.1001756464303015, dphi_yaw: 0.06748718760951165, dphi_add: -0.0971223079731497, bias: 0.20247210816238548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9113237060668276, inter_leg: 1.0332724222216205, stance_knee: 0.934545873028518, swing_knee: 0.8547949129572219, stance_ankle: 1.0384486313456662, swing_ankle: 0.983109218505417, hip_adduction: 0.9977663421844104}
    pd_gains:
      upper_body: {kp: 36.8602486559712, kd: 1.1099788651409237}
      inter_leg: {kp: 28.038139685294514, kd: 0.21603418174464742}
      stance_knee: {kp: 39.63084272833116, kd: 1.310710056323205}
      swing_knee: {kp: 2.775331017453496, kd: 0.10816516274105303}
      stance_ankle: {kp: 34.45950276189033, kd: 0.3505107458615213}
      swing_ankle: {kp: 6.7686936124520525, kd: 0.4297909610075512}
      hip_adduction: {kp: 15.520325018852677, kd: 1.077898456764829}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060717662419178704, phi_a_st: -0.18413187786858737, dphi_b: -0.04348368636030193, dphi_k_st: 0.0764549175560245, dphi_k_sw: -0.01436058131980715, dphi_a_st: -0.015112852980338303, bias: -0.4561360595688931}
      inter_leg: {phi_t_st: -0.04850119192901114, phi_il: -0.02047205155318783, phi_k_st: 0.06185011082636411, phi_k_sw: -0.1445186314878097, phi_a_st: 0.05793925661113967, dphi_il: -0.15196404253740964, bias: 0.4863873491331398}
      stance_knee: {phi_k_st: -0.0004033101348505679, dphi_k_st: 0.03962912892878699, bias: 0.07447403850375095}
      swing_knee: {phi_k_sw: 0.08909198787872397, dphi_k_sw: -0.04250029891882694, bias: -0.13502118961017062}
      stance_ankle: {phi_b: -0.03998474561304622, phi_k_st: 0.01598399523449714, phi_a_st: 0.026130769023040578, phi_a_sw: 0.11554146346505509, dphi_t_st: -0.0577426353357328, dphi_il: -0.03287406755662177, dphi_k_st: 0.01399113854765263, dphi_a_st: 0.020403483016031173, dphi_a_sw: 0.00769618877051215, bias: -0.5409852740645104}
      swing_ankle: {phi_a_sw: -0.03751967495253605, dphi_a_sw: -0.03981893057126095, bias: 0.06981321463526362}
      hip_adduction: {phi_a_st: 0.1607448602507498, dphi_a_st: -0.035071935174180335, phi_roll: -0.007670432825827291, phi_yaw: -0.12942515785394926, phi_add: 0.09941566200670482, dphi_roll: 0.1186244904451955, dphi_yaw: 0.06401710616193818, dphi_add: -0.07995641013657971, bias: 0.20533085488188368}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9985011991345957, inter_leg: 0.9970885664411163, stance_knee: 1.0055558293480455, swing_knee: 0.8279748857168289, stance_ankle: 1.0236853371620205, swing_ankle: 1.0205868571137366, hip_adduction: 0.9980363652020088}
    pd_gains:
      upper_body: {kp: 36.837488871997266, kd: 1.1203968723789803}
      inter_leg: {kp: 28.032893782165722, kd: 0.18805416150665388}
      stance_knee: {kp: 39.65554621316642, kd: 1.3193054717971133}
      swing_knee: {kp: 2.766635540131707, kd: 0.10010603871958511}
      stance_ankle: {kp: 34.46078263932345, kd: 0.4101738701330758}
      swing_ankle: {kp: 6.7833524906397376, kd: 0.44851562449373505}
      hip_adduction: {kp: 15.541210939552473, kd: 1.0569112774199083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049114116555168966, phi_a_st: -0.19212463536506127, dphi_b: -0.03324807942475511, dphi_k_st: 0.07320898338397863, dphi_k_sw: -0.00756064093228585, dphi_a_st: 0.008155366562500599, bias: -0.45725181306097407}
      inter_leg: {phi_t_st: -0.04459720827421917, phi_il: -0.0014855279698751476, phi_k_st: 0.07581275723204818, phi_k_sw: -0.14457415227629775, phi_a_st: 0.05065363008123683, dphi_il: -0.15346638776978264, bias: 0.4922580765878374}
      stance_knee: {phi_k_st: -0.0070528083173012086, dphi_k_st: 0.060846837108861476, bias: 0.07439639202717292}
      swing_knee: {phi_k_sw: 0.08462676135242196, dphi_k_sw: -0.018876750990192422, bias: -0.14869809773380555}
      stance_ankle: {phi_b: -0.021862480271492214, phi_k_st: 0.017358251434500947, phi_a_st: 0.025297270719273943, phi_a_sw: 0.10989035464514707, dphi_t_st: -0.0695351778068352, dphi_il: -0.030436187910451717, dphi_k_st: 0.03061882557361588, dphi_a_st: 0.011199509161220566, dphi_a_sw: 0.018115830369381886, bias: -0.522948124788384}
      swing_ankle: {phi_a_sw: -0.05956690523017186, dphi_a_sw: -0.06338215641711481, bias: 0.04471478825354189}
      hip_adduction: {phi_a_st: 0.14535992934006547, dphi_a_st: -0.07309147699719377, phi_roll: 0.0005112012245296715, phi_yaw: -0.11641180484086587, phi_add: 0.09206850898191327, dphi_roll: 0.1281159814531896, dphi_yaw: 0.0700232254639553, dphi_add: -0.08495421580275363, bias: 0.1696972832097181}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9113111843596327, inter_leg: 0.9909902510862931, stance_knee: 0.9721410913864126, swing_knee: 0.838555349861784, stance_ankle: 1.0625204504102375, swing_ankle: 1.0243064582975572, hip_adduction: 0.9918007464497448}
    pd_gains:
      upper_body: {kp: 36.844660623170974, kd: 1.0769387399291617}
      inter_leg: {kp: 28.027530921184113, kd: 0.1981100093256021}
      stance_knee: {kp: 39.65422820500776, kd: 1.3250462983510107}
      swing_knee: {kp: 2.7648932161300532, kd: 0.11028141507746803}
      stance_ankle: {kp: 34.47320946017452, kd: 0.38744911109768315}
      swing_ankle: {kp: 6.782344386796131, kd: 0.44335946063258896}
      hip_adduction: {kp: 15.515879552825867, kd: 1.0629073916196612}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04863828453222998, phi_a_st: -0.18292057493196034, dphi_b: -0.028399670279378047, dphi_k_st: 0.05612548488557617, dphi_k_sw: -0.017916481000180586, dphi_a_st: -0.02217757963021703, bias: -0.4609918310230669}
      inter_leg: {phi_t_st: -0.05424624290923235, phi_il: -0.015484603248960203, phi_k_st: 0.07680839799478005, phi_k_sw: -0.14586244322369354, phi_a_st: 0.04213060749814537, dphi_il: -0.1554557119867597, bias: 0.4957546609610766}
      stance_knee: {phi_k_st: 0.005741683833569812, dphi_k_st: 0.05251729703213453, bias: 0.053000117317701094}
      swing_knee: {phi_k_sw: 0.07129506225310112, dphi_k_sw: -0.010862344286425263, bias: -0.12711329385918388}
      stance_ankle: {phi_b: -0.030314636332779213, phi_k_st: 0.01010003123885657, phi_a_st: 0.03620929714496575, phi_a_sw: 0.08354709348609603, dphi_t_st: -0.005658395616656096, dphi_il: -0.04952152033023374, dphi_k_st: 0.03613286750613699, dphi_a_st: 0.013339943582593565, dphi_a_sw: 0.0056156525040408295, bias: -0.5263904438361775}
      swing_ankle: {phi_a_sw: -0.06141239863642214, dphi_a_sw: -0.04991674889638654, bias: 0.0694195723538169}
      hip_adduction: {phi_a_st: 0.1485457994222188, dphi_a_st: -0.08961041189229259, phi_roll: 0.00039795350091270117, phi_yaw: -0.128474595686782, phi_add: 0.09015268027876677, dphi_roll: 0.13042564802542286, dphi_yaw: 0.07742021557541695, dphi_add: -0.0959578606562097, bias: 0.20341951949819123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9348890217445986, inter_leg: 1.0404037923504945, stance_knee: 0.9354955865066988, swing_knee: 0.8442731568664931, stance_ankle: 1.0435331552567244, swing_ankle: 1.0144678704024204, hip_adduction: 0.9821238670280116}
    pd_gains:
      upper_body: {kp: 36.86681284445664, kd: 1.1096369271060313}
      inter_leg: {kp: 28.036492218436234, kd: 0.19433297361823246}
      stance_knee: {kp: 39.63086790839103, kd: 1.3278975405046551}
      swing_knee: {kp: 2.774144511552874, kd: 0.11589416871157737}
      stance_ankle: {kp: 34.46285691199838, kd: 0.3893199063024524}
      swing_ankle: {kp: 6.76645083546924, kd: 0.42009645344652696}
      hip_adduction: {kp: 15.533877849998495, kd: 1.0278872328677442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05508789398177334, phi_a_st: -0.1832431141870326, dphi_b: -0.04279898963615916, dphi_k_st: 0.08833400389349183, dphi_k_sw: -0.00871460536874298, dphi_a_st: -0.0239860331219248, bias: -0.4576033548462987}
      inter_leg: {phi_t_st: -0.043525677900528185, phi_il: -0.012851964939091692, phi_k_st: 0.045223343107947914, phi_k_sw: -0.16451218852885224, phi_a_st: 0.05097826725233813, dphi_il: -0.16595631222468632, bias: 0.48015019673347964}
      stance_knee: {phi_k_st: 0.007846102644167696, dphi_k_st: 0.07385878549922512, bias: 0.07547567640262053}
      swing_knee: {phi_k_sw: 0.06327418371252456, dphi_k_sw: -0.04610537220343188, bias: -0.12783299244663784}
      stance_ankle: {phi_b: -0.047897782591421356, phi_k_st: 0.017576153088717295, phi_a_st: 0.03223556222864225, phi_a_sw: 0.11242809164938705, dphi_t_st: -0.06316754827484487, dphi_il: -0.04405470499159742, dphi_k_st: -0.0007033278742104433, dphi_a_st: 0.012404352871094055, dphi_a_sw: 0.014234266051503092, bias: -0.544487235464787}
      swing_ankle: {phi_a_sw: -0.050184538031275656, dphi_a_sw: -0.07630444431493502, bias: 0.06240127384543584}
      hip_adduction: {phi_a_st: 0.13751136876805356, dphi_a_st: -0.022752649209635576, phi_roll: -0.005430492689804391, phi_yaw: -0.13703439371751666, phi_add: 0.10518131867044618, dphi_roll: 0.11855890018878797, dphi_yaw: 0.07010915405668071, dphi_add: -0.09193039927626823, bias: 0.2096198835535945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0087629360266193, inter_leg: 1.0361682553855807, stance_knee: 0.9360258050875622, swing_knee: 0.85207464766395, stance_ankle: 1.0542718558236648, swing_ankle: 1.0138956656834641, hip_adduction: 0.9991765061863698}
    pd_gains:
      upper_body: {kp: 36.86149744137545, kd: 1.1041274448882672}
      inter_leg: {kp: 28.026331639733915, kd: 0.19634475657016207}
      stance_knee: {kp: 39.63813897432251, kd: 1.2964389499058586}
      swing_knee: {kp: 2.7730015159382218, kd: 0.12415900413320141}
      stance_ankle: {kp: 34.455327702686844, kd: 0.37365581413652116}
      swing_ankle: {kp: 6.770346394870736, kd: 0.4382001735043618}
      hip_adduction: {kp: 15.515241978348467, kd: 1.0230073886095612}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046803423281325106, phi_a_st: -0.16495702368727236, dphi_b: -0.04585512225973637, dphi_k_st: 0.0723527866817742, dphi_k_sw: -0.02387956807240959, dphi_a_st: -0.032679961608867665, bias: -0.45441234152308785}
      inter_leg: {phi_t_st: -0.03616868258031819, phi_il: -0.013001754042453857, phi_k_st: 0.04885956769357286, phi_k_sw: -0.16545697400265336, phi_a_st: 0.06190959598073322, dphi_il: -0.15074340903323136, bias: 0.4897790800766298}
      stance_knee: {phi_k_st: 0.02669394434227357, dphi_k_st: 0.06103174720146964, bias: 0.05916731909007462}
      swing_knee: {phi_k_sw: 0.10024057798466159, dphi_k_sw: -0.034995046572575794, bias: -0.1296955490656846}
      stance_ankle: {phi_b: -0.03274810990026038, phi_k_st: 0.025882429643737718, phi_a_st: 0.025641045462400893, phi_a_sw: 0.09018407707634238, dphi_t_st: -0.02145355271377926, dphi_il: -0.021917565175708757, dphi_k_st: 0.0059695366543262764, dphi_a_st: 0.017082542517121286, dphi_a_sw: 0.02263692918563784, bias: -0.5467972568383973}
      swing_ankle: {phi_a_sw: -0.05020286437291843, dphi_a_sw: -0.062363917019203415, bias: 0.058778011889107244}
      hip_adduction: {phi_a_st: 0.12799607764941737, dphi_a_st: -0.018027617415335585, phi_roll: 0.016017487594085257, phi_yaw: -0.14365637954002847, phi_add: 0.11032892394850162, dphi_roll: 0.10064141384186538, dphi_yaw: 0.08054598598012391, dphi_add: -0.10990462931333088, bias: 0.17588651180769985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9851812746608198, inter_leg: 1.0096139814995988, stance_knee: 1.002885177717721, swing_knee: 0.8379028317263012, stance_ankle: 1.0413694219713168, swing_ankle: 1.0218812356445475, hip_adduction: 0.9915981443722958}
    pd_gains:
      upper_body: {kp: 36.84032164871411, kd: 1.1241635451778575}
      inter_leg: {kp: 28.035032950297886, kd: 0.19281977085155982}
      stance_knee: {kp: 39.637672016887656, kd: 1.3200901159964105}
      swing_knee: {kp: 2.758647801479378, kd: 0.11648508849338969}
      stance_ankle: {kp: 34.471881320421, kd: 0.3839179517574068}
      swing_ankle: {kp: 6.772596940219769, kd: 0.4689179300034593}
      hip_adduction: {kp: 15.51700506326348, kd: 1.0573254685842706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053106332194659656, phi_a_st: -0.18404147199896467, dphi_b: -0.03626926630999973, dphi_k_st: 0.04448120368930162, dphi_k_sw: -0.005661026885172945, dphi_a_st: 0.0009931820442080504, bias: -0.4670285230856904}
      inter_leg: {phi_t_st: -0.036095371011801554, phi_il: -0.015394698783072477, phi_k_st: 0.04880797839388202, phi_k_sw: -0.14575590385810955, phi_a_st: 0.06325257519021024, dphi_il: -0.1593147192287364, bias: 0.48915361786560224}
      stance_knee: {phi_k_st: -0.00745675354512569, dphi_k_st: 0.08081669020058513, bias: 0.07294779147655649}
      swing_knee: {phi_k_sw: 0.06888919522737799, dphi_k_sw: -0.023284903178847675, bias: -0.13826007880274446}
      stance_ankle: {phi_b: -0.032695724497817234, phi_k_st: 0.015802198162225396, phi_a_st: 0.014179118301485414, phi_a_sw: 0.11459713907476514, dphi_t_st: -0.02639507951956449, dphi_il: -0.028665209531113435, dphi_k_st: 0.03155604004417847, dphi_a_st: 0.011182578747590044, dphi_a_sw: 0.005611643283070823, bias: -0.5234969559633579}
      swing_ankle: {phi_a_sw: -0.05482389811391979, dphi_a_sw: -0.058057697959775174, bias: 0.03118314137791394}
      hip_adduction: {phi_a_st: 0.1318798651755542, dphi_a_st: -0.08103899247716921, phi_roll: -6.659913225738221e-05, phi_yaw: -0.1324167363403972, phi_add: 0.0937131708086786, dphi_roll: 0.140712390794015, dphi_yaw: 0.07140503517201113, dphi_add: -0.09789720990451864, bias: 0.17012392498732704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0037276004196598, inter_leg: 1.0379643864645822, stance_knee: 0.9877334180479416, swing_knee: 0.8574331712315424, stance_ankle: 1.041383051895997, swing_ankle: 1.0202881273907227, hip_adduction: 0.9873301400151377}
    pd_gains:
      upper_body: {kp: 36.86891896476099, kd: 1.1022173819759509}
      inter_leg: {kp: 28.04607790768798, kd: 0.2048596508821096}
      stance_knee: {kp: 39.632199239343784, kd: 1.310749840573995}
      swing_knee: {kp: 2.779777599226154, kd: 0.11522142782099647}
      stance_ankle: {kp: 34.46242730420089, kd: 0.3627808807240685}
      swing_ankle: {kp: 6.804983782746951, kd: 0.4333196070006568}
      hip_adduction: {kp: 15.531811899478297, kd: 1.066398004029941}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05967659564603186, phi_a_st: -0.16677350394883855, dphi_b: -0.054616104901553685, dphi_k_st: 0.08025665633672134, dphi_k_sw: -0.01566998700207719, dphi_a_st: -0.011073383997066071, bias: -0.4564960700411234}
      inter_leg: {phi_t_st: -0.049336679778473586, phi_il: -0.01617990663038715, phi_k_st: 0.05980884768671622, phi_k_sw: -0.15569591701031577, phi_a_st: 0.05465453035540155, dphi_il: -0.15122625250380997, bias: 0.48698092539195126}
      stance_knee: {phi_k_st: 0.03006063151061102, dphi_k_st: 0.08002590170529686, bias: 0.06853135338224428}
      swing_knee: {phi_k_sw: 0.09134342352276206, dphi_k_sw: -0.028195974007234892, bias: -0.13164403808493555}
      stance_ankle: {phi_b: -0.04378408332335708, phi_k_st: 0.012929572592035494, phi_a_st: 0.024987939301097346, phi_a_sw: 0.10384309455309618, dphi_t_st: -0.027491795399441417, dphi_il: -0.03314585564649768, dphi_k_st: 0.030428930800366794, dphi_a_st: 0.002523512147385344, dphi_a_sw: 0.011432338495146348, bias: -0.5348652398096917}
      swing_ankle: {phi_a_sw: -0.06663157788491325, dphi_a_sw: -0.0350243904705417, bias: 0.05276942126092107}
      hip_adduction: {phi_a_st: 0.14660000443111346, dphi_a_st: -0.05079057488040231, phi_roll: 0.06332895698378935, phi_yaw: -0.13099544361788, phi_add: 0.11295589334623345, dphi_roll: 0.12097778534078184, dphi_yaw: 0.06690122637544958, dphi_add: -0.0886902345917197, bias: 0.1889847255443769}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0086222045612938, inter_leg: 0.97186134957793, stance_knee: 0.9816719832215272, swing_knee: 0.8423491462951209, stance_ankle: 1.0545938674606303, swing_ankle: 0.9967347521492342, hip_adduction: 0.9912001048540879}
    pd_gains:
      upper_body: {kp: 36.85923233008624, kd: 1.1075605389771095}
      inter_leg: {kp: 28.035763437416225, kd: 0.20120405979435568}
      stance_knee: {kp: 39.62664733618705, kd: 1.2892250388495403}
      swing_knee: {kp: 2.7376792744145537, kd: 0.09700608454040581}
      stance_ankle: {kp: 34.46029258700573, kd: 0.37586739790588225}
      swing_ankle: {kp: 6.779013107703192, kd: 0.4138307788271534}
      hip_adduction: {kp: 15.53050563508245, kd: 1.014517518433132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049916131974456435, phi_a_st: -0.181003553863362, dphi_b: -0.05253700995939835, dphi_k_st: 0.062011155843209355, dphi_k_sw: -0.02235475403653254, dphi_a_st: -0.02343269815100309, bias: -0.45574906620342875}
      inter_leg: {phi_t_st: -0.037725831339823455, phi_il: -0.008869437774866578, phi_k_st: 0.04520450279302283, phi_k_sw: -0.13586006299018913, phi_a_st: 0.06363723550726783, dphi_il: -0.14197484434946603, bias: 0.49170683835518936}
      stance_knee: {phi_k_st: 0.020628799589404584, dphi_k_st: 0.059648633304565504, bias: 0.050953367151131794}
      swing_knee: {phi_k_sw: 0.1042210871622692, dphi_k_sw: 0.006417676486376518, bias: -0.14931523314293288}
      stance_ankle: {phi_b: -0.03707553745154838, phi_k_st: 0.02427055892923817, phi_a_st: 0.033702027970141525, phi_a_sw: 0.09394412591541403, dphi_t_st: -0.0360615638050525, dphi_il: -0.03222351174669123, dphi_k_st: -0.02167426965524576, dphi_a_st: 0.01353802459677998, dphi_a_sw: 0.0073662434879755755, bias: -0.5212828278293141}
      swing_ankle: {phi_a_sw: -0.058960112758236045, dphi_a_sw: -0.043220515152901214, bias: 0.03625821814436959}
      hip_adduction: {phi_a_st: 0.13441775250153976, dphi_a_st: -0.041276793956095015, phi_roll: 0.05756566203305173, phi_yaw: -0.13977492334869518, phi_add: 0.11465600535248306, dphi_roll: 0.12070922988261494, dphi_yaw: 0.07186821864384968, dphi_add: -0.1086509476875292, bias: 0.18858975153164714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9832828626369893, inter_leg: 0.9960862370975215, stance_knee: 1.009940680618372, swing_knee: 0.8355987814092548, stance_ankle: 1.0203476123183552, swing_ankle: 0.9978444252926718, hip_adduction: 1.0031436858251472}
    pd_gains:
      upper_body: {kp: 36.8400728569498, kd: 1.1224602982680256}
      inter_leg: {kp: 28.036351605661782, kd: 0.21700733875160105}
      stance_knee: {kp: 39.66085854129727, kd: 1.3231789809131862}
      swing_knee: {kp: 2.7772899649916347, kd: 0.12298746558118036}
      stance_ankle: {kp: 34.46130423104966, kd: 0.38427297828143286}
      swing_ankle: {kp: 6.789002237772803, kd: 0.42288271901087054}
      hip_adduction: {kp: 15.505704187904364, kd: 1.0749526196916828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05701765874740737, phi_a_st: -0.19061887403308786, dphi_b: -0.044447773564998135, dphi_k_st: 0.05948333473731534, dphi_k_sw: -0.005655772680494932, dphi_a_st: -1.774061341838426e-05, bias: -0.4553524701108512}
      inter_leg: {phi_t_st: -0.058428925800512815, phi_il: -0.02053350388339272, phi_k_st: 0.07238904563676263, phi_k_sw: -0.14223271757753891, phi_a_st: 0.06180630434853354, dphi_il: -0.14616914682553905, bias: 0.4936009454345024}
      stance_knee: {phi_k_st: -0.007768931417328386, dphi_k_st: 0.057623047180284305, bias: 0.05821071137121943}
      swing_knee: {phi_k_sw: 0.0614151621319651, dphi_k_sw: -0.018826209981406637, bias: -0.1372271394806635}
      stance_ankle: {phi_b: -0.044727951442301635, phi_k_st: 0.014265937621540287, phi_a_st: 0.026125708487987308, phi_a_sw: 0.11215605699989982, dphi_t_st: -0.05698543213367657, dphi_il: -0.02555558487732054, dphi_k_st: 0.027387208294748056, dphi_a_st: 0.0168358065348391, dphi_a_sw: 0.004433956717347771, bias: -0.5550601651870767}
      swing_ankle: {phi_a_sw: -0.05908881469862022, dphi_a_sw: -0.052224216421929606, bias: 0.02861484012931692}
      hip_adduction: {phi_a_st: 0.1436968184167038, dphi_a_st: -0.06804129380230872, phi_roll: -0.001428240762040638, phi_yaw: -0.11106722075091296, phi_add: 0.10847011181802554, dphi_roll: 0.10963954862445949, dphi_yaw: 0.06285993447848297, dphi_add: -0.0713095643983101, bias: 0.20372478184554557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9829289604109297, inter_leg: 1.0004234785924517, stance_knee: 0.9898339691700547, swing_knee: 0.8532617983004288, stance_ankle: 1.023998530786089, swing_ankle: 1.0188910144386367, hip_adduction: 1.0011274964823822}
    pd_gains:
      upper_body: {kp: 36.85992414425478, kd: 1.1172082649038313}
      inter_leg: {kp: 28.031061212488854, kd: 0.19491172504660703}
      stance_knee: {kp: 39.635105479977675, kd: 1.3223184344693397}
      swing_knee: {kp: 2.751999363384495, kd: 0.10089488592740982}
      stance_ankle: {kp: 34.45542961332933, kd: 0.37229809789233004}
      swing_ankle: {kp: 6.807692250420243, kd: 0.4357859755537661}
      hip_adduction: {kp: 15.536078435829161, kd: 1.0552487127846923}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040710315992126135, phi_a_st: -0.19663992423762397, dphi_b: -0.03498973039402795, dphi_k_st: 0.07117123772285998, dphi_k_sw: -0.017831330544382552, dphi_a_st: -0.006084114581676714, bias: -0.4732066732087386}
      inter_leg: {phi_t_st: -0.056077903360928785, phi_il: 0.018191549673221025, phi_k_st: 0.06216047969461487, phi_k_sw: -0.1342130513590046, phi_a_st: 0.06343074308541569, dphi_il: -0.16967555480342472, bias: 0.5081716366663688}
      stance_knee: {phi_k_st: 0.026261704228795438, dphi_k_st: 0.08101223597384062, bias: 0.08232231933466233}
      swing_knee: {phi_k_sw: 0.1075695470499991, dphi_k_sw: 0.0029977858312123917, bias: -0.14017524283144697}
      stance_ankle: {phi_b: -0.043862466339709735, phi_k_st: 0.011915871752360889, phi_a_st: 0.021338272122102726, phi_a_sw: 0.10399283040262892, dphi_t_st: -0.01887567877195765, dphi_il: -0.02344684366834219, dphi_k_st: 0.038874192801516064, dphi_a_st: -0.0007124658140253068, dphi_a_sw: 0.01431551856768162, bias: -0.5268491903991073}
      swing_ankle: {phi_a_sw: -0.06390229386393823, dphi_a_sw: -0.03797985799542704, bias: 0.05412677349150818}
      hip_adduction: {phi_a_st: 0.13734890120736618, dphi_a_st: -0.0604050770590142, phi_roll: 0.012655552194789999, phi_yaw: -0.12566714576598365, phi_add: 0.10657691752087972, dphi_roll: 0.08624537469250934, dphi_yaw: 0.08425690550337389, dphi_add: -0.08882593311470968, bias: 0.21229258505278453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214367071803476, inter_leg: 1.0156481729181268, stance_knee: 0.9946111698545171, swing_knee: 0.8587879527067791, stance_ankle: 1.027639114462693, swing_ankle: 1.015842599793606, hip_adduction: 0.998855668680977}
    pd_gains:
      upper_body: {kp: 36.868959339035804, kd: 1.119526051459455}
      inter_leg: {kp: 28.03606719703491, kd: 0.2237391421005044}
      stance_knee: {kp: 39.637992308298436, kd: 1.3139404121754934}
      swing_knee: {kp: 2.7707548051976887, kd: 0.10166768180919092}
      stance_ankle: {kp: 34.45721452088708, kd: 0.3811667171736102}
      swing_ankle: {kp: 6.784834497893011, kd: 0.42073836338556614}
      hip_adduction: {kp: 15.541590859589073, kd: 1.0673321936623708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06869131667873823, phi_a_st: -0.19632958068285444, dphi_b: -0.03735970410421734, dphi_k_st: 0.06815256065440334, dphi_k_sw: -0.020705238115676466, dphi_a_st: 0.02007978139453357, bias: -0.45153019834654456}
      inter_leg: {phi_t_st: -0.025156711539399444, phi_il: -0.008867918394534198, phi_k_st: 0.05739894504673218, phi_k_sw: -0.1358334051114924, phi_a_st: 0.047705823753557496, dphi_il: -0.15250751966532305, bias: 0.5006376539214628}
      stance_knee: {phi_k_st: 0.001627856786307635, dphi_k_st: 0.0841105575832174, bias: 0.07785455879689675}
      swing_knee: {phi_k_sw: 0.09848690538829673, dphi_k_sw: -0.03551393137069892, bias: -0.11945343012555733}
      stance_ankle: {phi_b: -0.037671210676748716, phi_k_st: 0.023023999927173303, phi_a_st: 0.05883778902686653, phi_a_sw: 0.13291949018712837, dphi_t_st: -0.06111666151573145, dphi_il: -0.03750048332051383, dphi_k_st: -0.006112211421486701, dphi_a_st: 0.02407508530723367, dphi_a_sw: 0.007254289651870495, bias: -0.5212832191510602}
      swing_ankle: {phi_a_sw: -0.06520658250153157, dphi_a_sw: -0.0499266002376476, bias: 0.04391627583716802}
      hip_adduction: {phi_a_st: 0.14936830661819103, dphi_a_st: -0.07341648806436823, phi_roll: -0.010458429583890434, phi_yaw: -0.1127504664032462, phi_add: 0.09696937440550478, dphi_roll: 0.09835640848594773, dphi_yaw: 0.06724921168600297, dphi_add: -0.0850860242779506, bias: 0.2011214841765957}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248325261729082, inter_leg: 0.9639607719598655, stance_knee: 0.9874272478153705, swing_knee: 0.8484222589027827, stance_ankle: 1.056948450588505, swing_ankle: 1.0139524154879698, hip_adduction: 0.9976315208658303}
    pd_gains:
      upper_body: {kp: 36.863258522967975, kd: 1.1024069142591237}
      inter_leg: {kp: 28.039288782191615, kd: 0.20925626284558063}
      stance_knee: {kp: 39.64299584429394, kd: 1.2944721216493698}
      swing_knee: {kp: 2.7442952609454614, kd: 0.09498016789280372}
      stance_ankle: {kp: 34.47295339605177, kd: 0.38309556651007404}
      swing_ankle: {kp: 6.775008747509093, kd: 0.4095428189008436}
      hip_adduction: {kp: 15.530218423226156, kd: 1.072252579622323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.17745614816898192, dphi_b: -0.03676542148586543, dphi_k_st: 0.08044228464122102, dphi_k_sw: -0.01362686420306206, dphi_a_st: -0.004012469808590919, bias: -0.4505633340904158}
      inter_leg: {phi_t_st: -0.04412363182251365, phi_il: -0.002875717732723258, phi_k_st: 0.04547789820195034, phi_k_sw: -0.1399266365469803, phi_a_st: 0.06721257580441267, dphi_il: -0.14600006303362584, bias: 0.49494568855093396}
      stance_knee: {phi_k_st: 0.029681331124349456, dphi_k_st: 0.06006230911103457, bias: 0.05468852631597625}
      swing_knee: {phi_k_sw: 0.10318843484382668, dphi_k_sw: -0.024798365336529914, bias: -0.15224042482048958}
      stance_ankle: {phi_b: -0.03449291487584899, phi_k_st: 0.02137324527818843, phi_a_st: 0.03171433298819961, phi_a_sw: 0.12027840850076778, dphi_t_st: -0.05781578907345245, dphi_il: -0.02954030917061424, dphi_k_st: 0.030061840332176612, dphi_a_st: 0.011826246190328212, dphi_a_sw: -0.002542290558996926, bias: -0.5462882354502846}
      swing_ankle: {phi_a_sw: -0.0416701274135329, dphi_a_sw: -0.05077791073247058, bias: 0.03746404757343276}
      hip_adduction: {phi_a_st: 0.12582412803082915, dphi_a_st: -0.03489783626491538, phi_roll: 0.06250230553402686, phi_yaw: -0.12847560401713679, phi_add: 0.08786713651929345, dphi_roll: 0.12113358244748529, dphi_yaw: 0.07626591985746825, dphi_add: -0.11713407511361548, bias: 0.1920525579336003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9858992217982103, inter_leg: 1.038559466724201, stance_knee: 1.003928082693953, swing_knee: 0.8590815867216596, stance_ankle: 1.017695020939352, swing_ankle: 1.022902245059956, hip_adduction: 0.9864048247121207}
    pd_gains:
      upper_body: {kp: 36.84642449748479, kd: 1.1132421857080297}
      inter_leg: {kp: 28.04470909045614, kd: 0.17038869776761092}
      stance_knee: {kp: 39.65095752385487, kd: 1.3268112787833386}
      swing_knee: {kp: 2.762513428028491, kd: 0.128565935721186}
      stance_ankle: {kp: 34.470176432738555, kd: 0.3823551005664154}
      swing_ankle: {kp: 6.7767601367263195, kd: 0.4302316301701155}
      hip_adduction: {kp: 15.53835755429327, kd: 1.057146375150491}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052022596813023264, phi_a_st: -0.17750255646455054, dphi_b: -0.060280107744256864, dphi_k_st: 0.04887886947562131, dphi_k_sw: -0.026322755441046907, dphi_a_st: 0.0041771077381429185, bias: -0.44022493438557636}
      inter_leg: {phi_t_st: -0.051472866984875736, phi_il: -0.00023307836968411606, phi_k_st: 0.05825518614490488, phi_k_sw: -0.14619078091063983, phi_a_st: 0.0563971342866232, dphi_il: -0.15391365634460444, bias: 0.49966581645497693}
      stance_knee: {phi_k_st: 0.0052096203252457824, dphi_k_st: 0.08292248695134363, bias: 0.06672191829614275}
      swing_knee: {phi_k_sw: 0.06640863714624495, dphi_k_sw: -0.011715631909146935, bias: -0.14793321374983923}
      stance_ankle: {phi_b: -0.03198424387103598, phi_k_st: 0.017405922374092036, phi_a_st: 0.02618600631975096, phi_a_sw: 0.10879360112649983, dphi_t_st: -0.022833486408152782, dphi_il: -0.04324520773702378, dphi_k_st: 0.034808538144178114, dphi_a_st: 0.007209895199639598, dphi_a_sw: 0.01743286435755762, bias: -0.5168460491625276}
      swing_ankle: {phi_a_sw: -0.05620392994033078, dphi_a_sw: -0.06131721773526876, bias: 0.030997857872436998}
      hip_adduction: {phi_a_st: 0.12264882767014681, dphi_a_st: -0.03359022769925401, phi_roll: 0.005052783006096147, phi_yaw: -0.1308059494438769, phi_add: 0.10746406149996858, dphi_roll: 0.12431464887673829, dphi_yaw: 0.07365759645476969, dphi_add: -0.09827720946645715, bias: 0.20424732430540993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0043652107575005, inter_leg: 1.0372603856162053, stance_knee: 0.9339852886749551, swing_knee: 0.8521162740367489, stance_ankle: 1.0303345142611773, swing_ankle: 1.025966746526437, hip_adduction: 1.0077390281963692}
    pd_gains:
      upper_body: {kp: 36.84563810718832, kd: 1.1057737853939065}
      inter_leg: {kp: 28.043477231977803, kd: 0.20326904405265653}
      stance_knee: {kp: 39.644233129676486, kd: 1.3087332772963478}
      swing_knee: {kp: 2.7721945025634698, kd: 0.11638570208863834}
      stance_ankle: {kp: 34.474090855537426, kd: 0.3923815152650778}
      swing_ankle: {kp: 6.770130783189602, kd: 0.43260200540931}
      hip_adduction: {kp: 15.537804692220256, kd: 1.0526748690632841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05372048829385132, phi_a_st: -0.17699902815979907, dphi_b: -0.03392817477085516, dphi_k_st: 0.07316983437271717, dphi_k_sw: -0.016617841665153912, dphi_a_st: 0.002934191150600182, bias: -0.4605993644868673}
      inter_leg: {phi_t_st: -0.03444721570888493, phi_il: -0.030740682925024597, phi_k_st: 0.07511490128295789, phi_k_sw: -0.17309920141498653, phi_a_st: 0.05895320935927289, dphi_il: -0.1773824473873855, bias: 0.47562514408338175}
      stance_knee: {phi_k_st: -0.010105839206886905, dphi_k_st: 0.05559827103877216, bias: 0.06259937664990609}
      swing_knee: {phi_k_sw: 0.09780259235777959, dphi_k_sw: -0.012355603712701585, bias: -0.12497374164706367}
      stance_ankle: {phi_b: -0.02692764209744636, phi_k_st: 0.027377827796009977, phi_a_st: 0.025930166604151678, phi_a_sw: 0.08897734121705565, dphi_t_st: -0.05608116733528172, dphi_il: -0.05099742562062414, dphi_k_st: 0.021475853739602323, dphi_a_st: 0.00896770905388604, dphi_a_sw: -0.010625619650285896, bias: -0.5381804715700668}
      swing_ankle: {phi_a_sw: -0.03315623255812317, dphi_a_sw: -0.026332105321575865, bias: 0.049288563805999094}
      hip_adduction: {phi_a_st: 0.13859478631231878, dphi_a_st: -0.036787604879068604, phi_roll: -0.003393072994943741, phi_yaw: -0.13889105020920517, phi_add: 0.1073591541637781, dphi_roll: 0.11572538989753403, dphi_yaw: 0.0750379408512434, dphi_add: -0.08281504326633178, bias: 0.21301101837471367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371202489396525, inter_leg: 1.015209298203101, stance_knee: 0.992748271487205, swing_knee: 0.8525016161258133, stance_ankle: 1.0465775617968547, swing_ankle: 0.9750314212371096, hip_adduction: 1.0092333334120693}
    pd_gains:
      upper_body: {kp: 36.86035753569521, kd: 1.1218176438535412}
      inter_leg: {kp: 28.035798159665656, kd: 0.20663278147563727}
      stance_knee: {kp: 39.64647798634722, kd: 1.323006839417385}
      swing_knee: {kp: 2.7676455281485155, kd: 0.10295733948192473}
      stance_ankle: {kp: 34.45594887998959, kd: 0.3647142198173767}
      swing_ankle: {kp: 6.773203867273963, kd: 0.445613586694112}
      hip_adduction: {kp: 15.520722480572504, kd: 1.0812680802978751}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062021723271897845, phi_a_st: -0.20244154685545204, dphi_b: -0.03372632106648311, dphi_k_st: 0.08206903470211721, dphi_k_sw: -0.009013736656979169, dphi_a_st: -0.020856800176662683, bias: -0.4626759770990198}
      inter_leg: {phi_t_st: -0.03573363775392707, phi_il: -0.0083899119333191, phi_k_st: 0.05307485948156485, phi_k_sw: -0.14555144452223404, phi_a_st: 0.07434545771572705, dphi_il: -0.1604090905371578, bias: 0.5066570475291967}
      stance_knee: {phi_k_st: 0.026504677523091474, dphi_k_st: 0.04592774166093137, bias: 0.05766780837096032}
      swing_knee: {phi_k_sw: 0.0920473851269536, dphi_k_sw: -0.03929394524502846, bias: -0.1394807764852879}
      stance_ankle: {phi_b: -0.030226433354825437, phi_k_st: 0.01643244806982631, phi_a_st: 0.0337833471062296, phi_a_sw: 0.11863920451282253, dphi_t_st: -0.05998746595924616, dphi_il: -0.02337145191278089, dphi_k_st: 0.035533262990536864, dphi_a_st: 0.015299408882960193, dphi_a_sw: 0.009873982567853755, bias: -0.5455271010853517}
      swing_ankle: {phi_a_sw: -0.038078198143868806, dphi_a_sw: -0.03824798729012905, bias: 0.03608017042087199}
      hip_adduction: {phi_a_st: 0.11549569468813738, dphi_a_st: -0.03747627993009671, phi_roll: 0.036451088055383156, phi_yaw: -0.13315605704504774, phi_add: 0.08485435039736068, dphi_roll: 0.10384413871260931, dphi_yaw: 0.06995367824415805, dphi_add: -0.0921331279213051, bias: 0.16930128741055298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 0.9971028936317892, stance_knee: 0.9986816748951648, swing_knee: 0.858523991849348, stance_ankle: 1.0189804249597056, swing_ankle: 1.0306593655273975, hip_adduction: 1.0015738194193555}
    pd_gains:
      upper_body: {kp: 36.8591634138057, kd: 1.1118691281940516}
      inter_leg: {kp: 28.054405743825704, kd: 0.21439423721031792}
      stance_knee: {kp: 39.63402934296423, kd: 1.3250669966027906}
      swing_knee: {kp: 2.779851914999234, kd: 0.07015478721536457}
      stance_ankle: {kp: 34.4519728781291, kd: 0.40725024257493386}
      swing_ankle: {kp: 6.778868172599411, kd: 0.4454194355628692}
      hip_adduction: {kp: 15.533362237409278, kd: 1.0703196404301127}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04754733966284929, phi_a_st: -0.17354854485167373, dphi_b: -0.025749323506502546, dphi_k_st: 0.04214468732160564, dphi_k_sw: -0.013008106500477516, dphi_a_st: 0.0031924940789374197, bias: -0.4532236980932689}
      inter_leg: {phi_t_st: -0.029289324682966186, phi_il: -0.005606337262052151, phi_k_st: 0.05420817146779662, phi_k_sw: -0.1534979679065761, phi_a_st: 0.05667067097555854, dphi_il: -0.12244527545100285, bias: 0.512661758678583}
      stance_knee: {phi_k_st: -0.0035570557359251233, dphi_k_st: 0.06079803786144472, bias: 0.07532249761294914}
      swing_knee: {phi_k_sw: 0.08282220772327317, dphi_k_sw: -0.03973898200941474, bias: -0.14566861631042644}
      stance_ankle: {phi_b: -0.026526619543284502, phi_k_st: 0.018403236782771837, phi_a_st: 0.018148114912207382, phi_a_sw: 0.0727713692409099, dphi_t_st: -0.06592138060918863, dphi_il: -0.018316098378619694, dphi_k_st: -0.019521246870320967, dphi_a_st: 0.0042292125278242405, dphi_a_sw: 0.013423087183017605, bias: -0.5403905938478909}
      swing_ankle: {phi_a_sw: -0.019120495754005557, dphi_a_sw: -0.06659793426990726, bias: 0.050796975007331976}
      hip_adduction: {phi_a_st: 0.11886500719611846, dphi_a_st: -0.04463875156340324, phi_roll: -0.0032799014302867377, phi_yaw: -0.11311727557257548, phi_add: 0.09439987386866655, dphi_roll: 0.12025153199034153, dphi_yaw: 0.06800490268749078, dphi_add: -0.0810242775135318, bias: 0.21063328998250955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0091011105439882, inter_leg: 1.0778678450748767, stance_knee: 0.9899259344536501, swing_knee: 0.8590176463647138, stance_ankle: 1.0492104155668571, swing_ankle: 1.0178304280695152, hip_adduction: 0.9977915381289351}
    pd_gains:
      upper_body: {kp: 36.86496005626405, kd: 1.120789677310964}
      inter_leg: {kp: 28.050850088258088, kd: 0.22228938931588646}
      stance_knee: {kp: 39.64084695923817, kd: 1.3045281761011962}
      swing_knee: {kp: 2.7881199905984397, kd: 0.09626562751618609}
      stance_ankle: {kp: 34.443947926149, kd: 0.3895369781289219}
      swing_ankle: {kp: 6.777317547359077, kd: 0.4448044139153515}
      hip_adduction: {kp: 15.527376136080935, kd: 1.0686844438021188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05399606351193151, phi_a_st: -0.19018401138633198, dphi_b: -0.03560868524951317, dphi_k_st: 0.06868206714339654, dphi_k_sw: -0.006759440496547227, dphi_a_st: 0.01495464161661408, bias: -0.4538254787976507}
      inter_leg: {phi_t_st: -0.026907224387048186, phi_il: -0.005300547391317865, phi_k_st: 0.05985680732869789, phi_k_sw: -0.14223572827256414, phi_a_st: 0.05197422639747271, dphi_il: -0.12179098448774303, bias: 0.5049473041345872}
      stance_knee: {phi_k_st: -0.0051107075592601876, dphi_k_st: 0.046020306538794416, bias: 0.07831775204242876}
      swing_knee: {phi_k_sw: 0.08309790712988474, dphi_k_sw: -0.04101711581144847, bias: -0.14666209499928945}
      stance_ankle: {phi_b: -0.024798914533339784, phi_k_st: 0.00786739775558829, phi_a_st: 0.014754566509711525, phi_a_sw: 0.10823135268630767, dphi_t_st: -0.07000518638743497, dphi_il: -0.04161816068529627, dphi_k_st: -0.019391374915071105, dphi_a_st: 0.024335163824319272, dphi_a_sw: 0.015679843187447837, bias: -0.5312691692108078}
      swing_ankle: {phi_a_sw: -0.0776332041010947, dphi_a_sw: -0.026876735946733052, bias: 0.042033169838969466}
      hip_adduction: {phi_a_st: 0.12299462656972697, dphi_a_st: -0.05927875017027731, phi_roll: -0.003549568862716948, phi_yaw: -0.11080826751174043, phi_add: 0.09078656669680334, dphi_roll: 0.12539052092126343, dphi_yaw: 0.07498502885058164, dphi_add: -0.07462535851774192, bias: 0.1753003536579265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9970523197258094, inter_leg: 1.005988004736704, stance_knee: 0.9938491047431359, swing_knee: 0.8522196725317687, stance_ankle: 1.0435928828531993, swing_ankle: 1.0203559222770942, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.85681951954872, kd: 1.116619172720627}
      inter_leg: {kp: 28.104896520095494, kd: 0.21356044039161837}
      stance_knee: {kp: 39.64752008435355, kd: 1.3167380089365235}
      swing_knee: {kp: 2.7692043379706988, kd: 0.10194485058172938}
      stance_ankle: {kp: 34.492849692295415, kd: 0.4088888779419102}
      swing_ankle: {kp: 6.793458055799296, kd: 0.4380877997167427}
      hip_adduction: {kp: 15.529857560271822, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056772545155446656, phi_a_st: -0.194101813369522, dphi_b: -0.034112401175809236, dphi_k_st: 0.05674230137180006, dphi_k_sw: -0.013455920842074578, dphi_a_st: 0.0008355565983253935, bias: -0.46161236644631376}
      inter_leg: {phi_t_st: -0.039541177177023275, phi_il: -0.008409247421876577, phi_k_st: 0.04529641972720045, phi_k_sw: -0.1477574721185348, phi_a_st: 0.05534714555769299, dphi_il: -0.12266114651455486, bias: 0.5066770550956429}
      stance_knee: {phi_k_st: 0.023848145745962265, dphi_k_st: 0.04994653100974543, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.08742346489477244, dphi_k_sw: -0.027050911614212584, bias: -0.1402388968525843}
      stance_ankle: {phi_b: -0.04404936053797297, phi_k_st: 0.01876928882838505, phi_a_st: 0.007256656157555944, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.06915280770360463, dphi_il: -0.04134507301338508, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.017441757501389394, dphi_a_sw: 0.0027896869271362553, bias: -0.522260822945431}
      swing_ankle: {phi_a_sw: -0.0564040994331558, dphi_a_sw: -0.013018646035010708, bias: 0.06498008883276948}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.04767384606619098, phi_roll: -0.013344604780234836, phi_yaw: -0.12211227481490644, phi_add: 0.11455458679960236, dphi_roll: 0.10708176983387246, dphi_yaw: 0.08932993173104194, dphi_add: -0.09367783418108704, bias: 0.2029722532680105}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213429088275947, inter_leg: 1.0000196919718027, stance_knee: 0.9864955776434581, swing_knee: 0.8482334038675112, stance_ankle: 1.0526238974082562, swing_ankle: 1.0022410329368714, hip_adduction: 1.007123743764426}
    pd_gains:
      upper_body: {kp: 36.86920199954569, kd: 1.1117024081690967}
      inter_leg: {kp: 28.036077674790107, kd: 0.21381158667312977}
      stance_knee: {kp: 39.63657581800003, kd: 1.316368658826622}
      swing_knee: {kp: 2.7475877703006866, kd: 0.09364316992460237}
      stance_ankle: {kp: 34.44460414561821, kd: 0.43808049685982103}
      swing_ankle: {kp: 6.8118955208470995, kd: 0.4548620540480962}
      hip_adduction: {kp: 15.517943907449709, kd: 1.0587504460467276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06483340263496534, phi_a_st: -0.1568643971841701, dphi_b: -0.036826659537603244, dphi_k_st: 0.09572161089526657, dphi_k_sw: -0.020378308743458314, dphi_a_st: -0.009709388274704054, bias: -0.4561852115834377}
      inter_leg: {phi_t_st: -0.04256374498828562, phi_il: 0.0007179449946214042, phi_k_st: 0.05710744066081906, phi_k_sw: -0.15140192718955853, phi_a_st: 0.05361208151497816, dphi_il: -0.15718577760584032, bias: 0.4784832751939241}
      stance_knee: {phi_k_st: 0.016340361201295193, dphi_k_st: 0.07643432570077197, bias: 0.07062901790294596}
      swing_knee: {phi_k_sw: 0.09902870165005656, dphi_k_sw: -0.03245946171481915, bias: -0.1434296706998698}
      stance_ankle: {phi_b: -0.061196564847355285, phi_k_st: 0.0027333653180942686, phi_a_st: 0.064259971101676, phi_a_sw: 0.12545838310920207, dphi_t_st: -0.04127343585542103, dphi_il: -0.02837958828918388, dphi_k_st: 0.020446495876348753, dphi_a_st: 0.024460517340718246, dphi_a_sw: -0.0007969440381948778, bias: -0.5478040370664776}
      swing_ankle: {phi_a_sw: -0.06839276663108602, dphi_a_sw: -0.0019006159056795093, bias: 0.04852830260656149}
      hip_adduction: {phi_a_st: 0.15909152503888077, dphi_a_st: -0.07568119091558785, phi_roll: 0.061102675083211905, phi_yaw: -0.1313369416965286, phi_add: 0.1214994822438882, dphi_roll: 0.08769677979784554, dphi_yaw: 0.07027364919143324, dphi_add: -0.09290610183467433, bias: 0.1820400255631405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9910289103499714, inter_leg: 1.0359401848917655, stance_knee: 0.9988345637194351, swing_knee: 0.8635975654737617, stance_ankle: 1.0302973437728753, swing_ankle: 1.0265151276803532, hip_adduction: 1.0082927010611846}
    pd_gains:
      upper_body: {kp: 36.873718562762384, kd: 1.0989502941813312}
      inter_leg: {kp: 28.109964816648866, kd: 0.21055740747143978}
      stance_knee: {kp: 39.64816842226465, kd: 1.3138731088247817}
      swing_knee: {kp: 2.7394141108745576, kd: 0.11144525769514889}
      stance_ankle: {kp: 34.489051317440556, kd: 0.41073321893958553}
      swing_ankle: {kp: 6.787531426459175, kd: 0.44269880497320035}
      hip_adduction: {kp: 15.53703048065207, kd: 1.0542823071539742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05835692033071268, phi_a_st: -0.18114991596878913, dphi_b: -0.03310775704167499, dphi_k_st: 0.08576085870287532, dphi_k_sw: -0.021120947421815688, dphi_a_st: 0.0012805227769346512, bias: -0.4687942358646713}
      inter_leg: {phi_t_st: -0.03434474245340041, phi_il: -0.014561003852613, phi_k_st: 0.07676918372647355, phi_k_sw: -0.16794639519916738, phi_a_st: 0.05542481724517886, dphi_il: -0.17385788767338475, bias: 0.49751413242830234}
      stance_knee: {phi_k_st: 0.02689578143044293, dphi_k_st: 0.04740037735931088, bias: 0.05954814089440462}
      swing_knee: {phi_k_sw: 0.09732959887033987, dphi_k_sw: -0.033113987320318526, bias: -0.1200476189622608}
      stance_ankle: {phi_b: -0.022974884116031102, phi_k_st: 0.028087830370447618, phi_a_st: 0.06891825871141857, phi_a_sw: 0.10526141082306767, dphi_t_st: -0.04462540256121646, dphi_il: -0.04196509378643715, dphi_k_st: -0.005616963569251187, dphi_a_st: 0.011330626140730974, dphi_a_sw: -0.0005298293470515983, bias: -0.510473169823254}
      swing_ankle: {phi_a_sw: -0.03931841765411696, dphi_a_sw: -0.02010530434063386, bias: 0.02805606663906275}
      hip_adduction: {phi_a_st: 0.10889523225408615, dphi_a_st: -0.07151975253635642, phi_roll: -0.00459313386172202, phi_yaw: -0.13755706836983078, phi_add: 0.10487440090265598, dphi_roll: 0.10781498114172922, dphi_yaw: 0.0797011006634138, dphi_add: -0.08067279808638725, bias: 0.1603163893613458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333122670986533, inter_leg: 1.0282114772596154, stance_knee: 0.9718083861345483, swing_knee: 0.8516080787417227, stance_ankle: 1.067333817791868, swing_ankle: 0.9816633526187704, hip_adduction: 0.9987362898111553}
    pd_gains:
      upper_body: {kp: 36.846441994520895, kd: 1.1076829199380196}
      inter_leg: {kp: 28.04998960328208, kd: 0.21030160566052666}
      stance_knee: {kp: 39.6472313892737, kd: 1.2983379972808884}
      swing_knee: {kp: 2.747823225966684, kd: 0.09620957939958594}
      stance_ankle: {kp: 34.47248631149081, kd: 0.3760641344804177}
      swing_ankle: {kp: 6.785358028343281, kd: 0.4384454812058576}
      hip_adduction: {kp: 15.538442199097847, kd: 1.0196265060982304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06427603643556878, phi_a_st: -0.1926809647041167, dphi_b: -0.02333387776908187, dphi_k_st: 0.08069316069203492, dphi_k_sw: -0.002842988741226817, dphi_a_st: -0.021425375265814013, bias: -0.4642716451791992}
      inter_leg: {phi_t_st: -0.05451472435918667, phi_il: -0.023673965828080925, phi_k_st: 0.0381602851427137, phi_k_sw: -0.14721737220400272, phi_a_st: 0.07124493819411337, dphi_il: -0.15248797800045924, bias: 0.5072122790891385}
      stance_knee: {phi_k_st: 0.012852048672862559, dphi_k_st: 0.040983276023598754, bias: 0.07562839247228784}
      swing_knee: {phi_k_sw: 0.08287671039100915, dphi_k_sw: -0.034090592142238085, bias: -0.14370567593595643}
      stance_ankle: {phi_b: -0.01881765336350552, phi_k_st: 0.02318503342569151, phi_a_st: 0.018707677351168205, phi_a_sw: 0.12293869959224155, dphi_t_st: -0.055877024130230435, dphi_il: -0.02225509760608406, dphi_k_st: 0.0037845617159409893, dphi_a_st: 0.006186175664148864, dphi_a_sw: 0.0169535887275115, bias: -0.5493882723646907}
      swing_ankle: {phi_a_sw: -0.04681088792168188, dphi_a_sw: -0.024303369710647144, bias: 0.06264050075307323}
      hip_adduction: {phi_a_st: 0.15473891361523404, dphi_a_st: -0.03662802893725696, phi_roll: 0.007957690401917187, phi_yaw: -0.1162475342321987, phi_add: 0.1015913593260909, dphi_roll: 0.11082354099587233, dphi_yaw: 0.07431339716726004, dphi_add: -0.09563935613678246, bias: 0.19407142298002542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9874638284735632, inter_leg: 0.9993926494073053, stance_knee: 0.9792126603218548, swing_knee: 0.8524818037447032, stance_ankle: 1.0365742456631046, swing_ankle: 1.0316551193846788, hip_adduction: 1.010487109930266}
    pd_gains:
      upper_body: {kp: 36.85267365335268, kd: 1.1148370820718096}
      inter_leg: {kp: 28.04033443249054, kd: 0.186138827310189}
      stance_knee: {kp: 39.63721889953779, kd: 1.3173730908361625}
      swing_knee: {kp: 2.7641053605054915, kd: 0.10868728221138936}
      stance_ankle: {kp: 34.44741529518274, kd: 0.3770712051957947}
      swing_ankle: {kp: 6.69972507518058, kd: 0.4243016264594053}
      hip_adduction: {kp: 15.52525996830449, kd: 1.0869838739393758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047962421289336525, phi_a_st: -0.17521846866591403, dphi_b: -0.04121923134601225, dphi_k_st: 0.04038832608715322, dphi_k_sw: -0.012860416479834786, dphi_a_st: -0.006400326332953337, bias: -0.4576644474393861}
      inter_leg: {phi_t_st: -0.07000976487196084, phi_il: 0.011716502013286277, phi_k_st: 0.05581515917439393, phi_k_sw: -0.14438948260316037, phi_a_st: 0.051243397074619196, dphi_il: -0.1853257459002585, bias: 0.4799158264954819}
      stance_knee: {phi_k_st: 0.0227095783565354, dphi_k_st: 0.06695426070771661, bias: 0.06456292234499977}
      swing_knee: {phi_k_sw: 0.0960077059514245, dphi_k_sw: -0.009692977627600038, bias: -0.12189568808767916}
      stance_ankle: {phi_b: -0.053125238776198916, phi_k_st: -0.0032786687018859823, phi_a_st: 0.0284235097418205, phi_a_sw: 0.10039414214460426, dphi_t_st: -0.04195822675598235, dphi_il: -0.016657714607057103, dphi_k_st: 0.022757272602536027, dphi_a_st: 0.01320135455667087, dphi_a_sw: -0.001802535974022283, bias: -0.536169684708389}
      swing_ankle: {phi_a_sw: -0.053280425237739064, dphi_a_sw: -0.04119053916162032, bias: 0.053383661687084194}
      hip_adduction: {phi_a_st: 0.1180436051385518, dphi_a_st: -0.06033314915794163, phi_roll: 0.0042011223999662345, phi_yaw: -0.1302300633984064, phi_add: 0.09322913761279475, dphi_roll: 0.09107552820203, dphi_yaw: 0.06991164929055003, dphi_add: -0.08052737539386523, bias: 0.21090440737035537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0081019775925273, inter_leg: 0.9639607719598655, stance_knee: 0.9910794315370444, swing_knee: 0.8484222589027827, stance_ankle: 1.0374087819379074, swing_ankle: 1.0069688536663106, hip_adduction: 0.9941916962740445}
    pd_gains:
      upper_body: {kp: 36.869024021276914, kd: 1.1136533890326543}
      inter_leg: {kp: 28.039288782191615, kd: 0.20925626284558063}
      stance_knee: {kp: 39.62588339382528, kd: 1.3104891292651677}
      swing_knee: {kp: 2.7442952609454614, kd: 0.10952311745776054}
      stance_ankle: {kp: 34.463758897068445, kd: 0.38309556651007404}
      swing_ankle: {kp: 6.776339962565356, kd: 0.4095428189008436}
      hip_adduction: {kp: 15.531562863734948, kd: 1.0655751999768797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06574754296947743, phi_a_st: -0.18988201801426688, dphi_b: -0.03694288388524589, dphi_k_st: 0.0635888466991911, dphi_k_sw: -0.01809824159691828, dphi_a_st: -0.03175188908707271, bias: -0.4505633340904158}
      inter_leg: {phi_t_st: -0.04412363182251365, phi_il: -0.01811296355494377, phi_k_st: 0.053607923033006495, phi_k_sw: -0.1399266365469803, phi_a_st: 0.053691303367886495, dphi_il: -0.14600006303362584, bias: 0.49494568855093396}
      stance_knee: {phi_k_st: 0.005966154013334851, dphi_k_st: 0.0540551749839108, bias: 0.06667563114466278}
      swing_knee: {phi_k_sw: 0.09493341193278258, dphi_k_sw: 1.1316995080152322e-05, bias: -0.12091686838353577}
      stance_ankle: {phi_b: -0.03500605673911042, phi_k_st: 0.010173631185336022, phi_a_st: 0.0638851110216466, phi_a_sw: 0.12782182314076443, dphi_t_st: -0.03660242517331119, dphi_il: -0.02954030917061424, dphi_k_st: 0.015606697969943305, dphi_a_st: 0.010552496900468444, dphi_a_sw: -0.005891390322966654, bias: -0.5228170156687829}
      swing_ankle: {phi_a_sw: -0.061002441510424825, dphi_a_sw: -0.05077791073247058, bias: 0.03881695442843461}
      hip_adduction: {phi_a_st: 0.14561893202679402, dphi_a_st: -0.07396204963123293, phi_roll: -0.015187307619890681, phi_yaw: -0.14311088166761554, phi_add: 0.11523665985075454, dphi_roll: 0.09421141471711808, dphi_yaw: 0.07626591985746825, dphi_add: -0.11713407511361548, bias: 0.1920525579336003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163096956296826, inter_leg: 1.045055801974195, stance_knee: 0.9461480811987715, swing_knee: 0.8418170914682681, stance_ankle: 1.033065467195513, swing_ankle: 1.0115169656894794, hip_adduction: 0.9921951056462179}
    pd_gains:
      upper_body: {kp: 36.86529231351464, kd: 1.113786306747446}
      inter_leg: {kp: 28.036773816086733, kd: 0.19348937419632714}
      stance_knee: {kp: 39.639588182276285, kd: 1.3230287191056602}
      swing_knee: {kp: 2.7668035341972113, kd: 0.11416078427197603}
      stance_ankle: {kp: 34.45900710544011, kd: 0.3930738330447317}
      swing_ankle: {kp: 6.773898423195429, kd: 0.43923703064349134}
      hip_adduction: {kp: 15.504473157470278, kd: 1.0351185703484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04153353781433754, phi_a_st: -0.19004295288389758, dphi_b: -0.05268253918628499, dphi_k_st: 0.08216388843585411, dphi_k_sw: -0.016067332218237935, dphi_a_st: -0.02700403313081157, bias: -0.4639538843808877}
      inter_leg: {phi_t_st: -0.0363612182312275, phi_il: -0.008450256720800485, phi_k_st: 0.0544766609417914, phi_k_sw: -0.17359063713384204, phi_a_st: 0.04756126390126773, dphi_il: -0.16370141297774687, bias: 0.48626697615156733}
      stance_knee: {phi_k_st: 0.013476262670589451, dphi_k_st: 0.0879129565469131, bias: 0.07881810590152079}
      swing_knee: {phi_k_sw: 0.06203757277097305, dphi_k_sw: -0.030764512173504045, bias: -0.1361579666236112}
      stance_ankle: {phi_b: -0.03128553338912099, phi_k_st: 0.016077788987258593, phi_a_st: 0.015612879677178311, phi_a_sw: 0.09757074052815344, dphi_t_st: -0.054696941003360776, dphi_il: -0.014584707045810712, dphi_k_st: 0.005921519431902302, dphi_a_st: 0.0031671000563158313, dphi_a_sw: 0.021076403957672598, bias: -0.5548100077462169}
      swing_ankle: {phi_a_sw: -0.04603165637537144, dphi_a_sw: -0.0643014550558902, bias: 0.05537617450531354}
      hip_adduction: {phi_a_st: 0.12409347750218304, dphi_a_st: -0.02132821654687918, phi_roll: 0.012040456620523738, phi_yaw: -0.13528567640702707, phi_add: 0.09384535009592104, dphi_roll: 0.09518057515952884, dphi_yaw: 0.07458080740837425, dphi_add: -0.09151158989374618, bias: 0.17479144665068133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290104645301149, inter_leg: 1.0062242522208695, stance_knee: 0.9354184553153725, swing_knee: 0.8618969703329933, stance_ankle: 1.0269888618595293, swing_ankle: 1.0214577272958392, hip_adduction: 1.001167407024764}
    pd_gains:
      upper_body: {kp: 36.86474104577071, kd: 1.1052206533536868}
      inter_leg: {kp: 28.04719716815592, kd: 0.2049489707044854}
      stance_knee: {kp: 39.64246888798044, kd: 1.3031642068468636}
      swing_knee: {kp: 2.779245127314075, kd: 0.11596961714187616}
      stance_ankle: {kp: 34.46993029614446, kd: 0.3890371926529377}
      swing_ankle: {kp: 6.803457647833896, kd: 0.43161122711478944}
      hip_adduction: {kp: 15.544985433338425, kd: 1.0566166153492107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04707732260316508, phi_a_st: -0.17649668367407573, dphi_b: -0.03229802499709317, dphi_k_st: 0.05990031511518514, dphi_k_sw: -0.01552420117104761, dphi_a_st: -0.0007428148740859187, bias: -0.47367600407894234}
      inter_leg: {phi_t_st: -0.04467812666780941, phi_il: -0.013966304333915637, phi_k_st: 0.06723461600633257, phi_k_sw: -0.16201883948583676, phi_a_st: 0.06703482003947456, dphi_il: -0.16391567658271955, bias: 0.4815495445561124}
      stance_knee: {phi_k_st: 0.0004322648718392526, dphi_k_st: 0.07538625611560228, bias: 0.06541731892328072}
      swing_knee: {phi_k_sw: 0.09938610369721969, dphi_k_sw: -0.011432648073001636, bias: -0.12388659484077644}
      stance_ankle: {phi_b: -0.03133903652433941, phi_k_st: 0.015068700702449487, phi_a_st: 0.014904461796057984, phi_a_sw: 0.10276755361699268, dphi_t_st: -0.05360052096329513, dphi_il: -0.048721887852532925, dphi_k_st: 0.034496244421653006, dphi_a_st: 0.017284404659219994, dphi_a_sw: -0.0114074957211739, bias: -0.5421973776329498}
      swing_ankle: {phi_a_sw: -0.06421366791742002, dphi_a_sw: -0.02978643838613794, bias: 0.04727094661543544}
      hip_adduction: {phi_a_st: 0.13492311340235236, dphi_a_st: -0.04685948625993046, phi_roll: -0.00296685295546577, phi_yaw: -0.13882092084394965, phi_add: 0.11019792198740255, dphi_roll: 0.10409904424622354, dphi_yaw: 0.06356060049855797, dphi_add: -0.08439571717137533, bias: 0.17966896087923306}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9831889501213458, inter_leg: 0.9970127000544121, stance_knee: 0.9877334180479416, swing_knee: 0.826141148203979, stance_ankle: 1.0167951153304229, swing_ankle: 1.0242120815158666, hip_adduction: 0.9873301400151377}
    pd_gains:
      upper_body: {kp: 36.8482852934332, kd: 1.1004474436694782}
      inter_leg: {kp: 28.04539684808828, kd: 0.18108254602410728}
      stance_knee: {kp: 39.632199239343784, kd: 1.330022945393284}
      swing_knee: {kp: 2.761765172070019, kd: 0.12337369241966029}
      stance_ankle: {kp: 34.46242730420089, kd: 0.3722113132203069}
      swing_ankle: {kp: 6.695277155657352, kd: 0.4659103772419802}
      hip_adduction: {kp: 15.51965009316707, kd: 1.060746135203187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057292337797208125, phi_a_st: -0.16677350394883855, dphi_b: -0.03457693152350862, dphi_k_st: 0.04978280411840184, dphi_k_sw: -0.010037891439852335, dphi_a_st: 0.0034436230066283097, bias: -0.4632317129110229}
      inter_leg: {phi_t_st: -0.05072419159675718, phi_il: 0.00327806439436104, phi_k_st: 0.07554125272949541, phi_k_sw: -0.147784936261075, phi_a_st: 0.05323700240441753, dphi_il: -0.15305316630500065, bias: 0.4926486057873148}
      stance_knee: {phi_k_st: -0.0066839379102611495, dphi_k_st: 0.0577187163804173, bias: 0.06853135338224428}
      swing_knee: {phi_k_sw: 0.08138206359914316, dphi_k_sw: 0.008444587879360272, bias: -0.13082887727088788}
      stance_ankle: {phi_b: -0.05816237724599576, phi_k_st: 0.019179657491934933, phi_a_st: 0.024987939301097346, phi_a_sw: 0.09551005769830519, dphi_t_st: -0.02024075207722947, dphi_il: -0.03314585564649768, dphi_k_st: 0.030428930800366794, dphi_a_st: 0.002523512147385344, dphi_a_sw: 0.003437732703419641, bias: -0.5176553622561357}
      swing_ankle: {phi_a_sw: -0.05558717873072312, dphi_a_sw: -0.06041666254570639, bias: 0.05907736501116039}
      hip_adduction: {phi_a_st: 0.14660000443111346, dphi_a_st: -0.05079057488040231, phi_roll: 0.002376417651295166, phi_yaw: -0.13015659563062962, phi_add: 0.09668956034551834, dphi_roll: 0.09764501730262191, dphi_yaw: 0.06690122637544958, dphi_add: -0.0886902345917197, bias: 0.20651240428397175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9773704746983266, inter_leg: 1.003097314025556, stance_knee: 1.0059552022376692, swing_knee: 0.8287481068046425, stance_ankle: 1.0257522053714827, swing_ankle: 1.0304480025123934, hip_adduction: 1.0091477220360447}
    pd_gains:
      upper_body: {kp: 36.853039035247605, kd: 1.1077864880087533}
      inter_leg: {kp: 28.024521447923913, kd: 0.18617075221736096}
      stance_knee: {kp: 39.6505838124558, kd: 1.3364383341752393}
      swing_knee: {kp: 2.7619991160779906, kd: 0.1219885959672233}
      stance_ankle: {kp: 34.45477181917707, kd: 0.380804792019565}
      swing_ankle: {kp: 6.689513705551178, kd: 0.46345580644275153}
      hip_adduction: {kp: 15.517611561179125, kd: 1.0599876284494183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057562026697018515, phi_a_st: -0.18408205559229593, dphi_b: -0.03360973454037268, dphi_k_st: 0.04087575138179675, dphi_k_sw: -3.6009040786134927e-07, dphi_a_st: -0.0011689086904585365, bias: -0.4416900949315311}
      inter_leg: {phi_t_st: -0.05044091758412936, phi_il: -0.012954610280119232, phi_k_st: 0.06795053459285366, phi_k_sw: -0.15338131518726664, phi_a_st: 0.05665470023943334, dphi_il: -0.15800518536067631, bias: 0.49463867659736255}
      stance_knee: {phi_k_st: -0.0060377204805869954, dphi_k_st: 0.058315029340815276, bias: 0.07066713465855086}
      swing_knee: {phi_k_sw: 0.05535339651853873, dphi_k_sw: -0.013943624518097508, bias: -0.14577340116839077}
      stance_ankle: {phi_b: -0.03404693223785701, phi_k_st: 0.02189798653598284, phi_a_st: 0.018881992128025764, phi_a_sw: 0.11273519201921978, dphi_t_st: -0.020553041410338767, dphi_il: -0.02086598949351004, dphi_k_st: 0.028234152446759544, dphi_a_st: 0.015848556596344314, dphi_a_sw: 0.0033770320201878053, bias: -0.5063249732909957}
      swing_ankle: {phi_a_sw: -0.0568190115981244, dphi_a_sw: -0.057045279823879934, bias: 0.04282570417741009}
      hip_adduction: {phi_a_st: 0.14846245218509863, dphi_a_st: -0.07487127763670266, phi_roll: 0.00804760565062312, phi_yaw: -0.1252949120635714, phi_add: 0.09564049873071107, dphi_roll: 0.13644050706601962, dphi_yaw: 0.07745167474996136, dphi_add: -0.10868804817916804, bias: 0.20843113586097606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9980428812757537, inter_leg: 1.075090953260686, stance_knee: 0.9886592695379531, swing_knee: 0.8626356922115856, stance_ankle: 1.0221043279505366, swing_ankle: 1.016928549519441, hip_adduction: 1.000381560308839}
    pd_gains:
      upper_body: {kp: 36.86973384513482, kd: 1.103268347627821}
      inter_leg: {kp: 28.093901924870966, kd: 0.21824485991953124}
      stance_knee: {kp: 39.6318719600777, kd: 1.3147000476176318}
      swing_knee: {kp: 2.7805552744778876, kd: 0.11088736494064261}
      stance_ankle: {kp: 34.485373772327584, kd: 0.35487149804046964}
      swing_ankle: {kp: 6.7762575142993775, kd: 0.4248131904548484}
      hip_adduction: {kp: 15.53208812228091, kd: 1.0693466743137436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05709434993679796, phi_a_st: -0.18184863402325685, dphi_b: -0.050419712854039914, dphi_k_st: 0.06440526343800336, dphi_k_sw: -0.011679871546151173, dphi_a_st: -0.010386355746628158, bias: -0.4622859847109633}
      inter_leg: {phi_t_st: -0.05771999408561766, phi_il: -0.03018657527690423, phi_k_st: 0.05835216110864668, phi_k_sw: -0.16061086896494595, phi_a_st: 0.0460386318675326, dphi_il: -0.15678093378624935, bias: 0.48268200259350263}
      stance_knee: {phi_k_st: 0.013099759380766492, dphi_k_st: 0.0827302136877103, bias: 0.060546270500282134}
      swing_knee: {phi_k_sw: 0.09008307792821747, dphi_k_sw: -0.01872656741081751, bias: -0.13512789817255358}
      stance_ankle: {phi_b: -0.053593655657494875, phi_k_st: 0.01922908379039431, phi_a_st: 0.024221256832355795, phi_a_sw: 0.11053822016910472, dphi_t_st: -0.050272168377173056, dphi_il: -0.04032221265681629, dphi_k_st: 0.02256074042889583, dphi_a_st: 0.00998964213778637, dphi_a_sw: -0.0034717063700327715, bias: -0.5245969544173292}
      swing_ankle: {phi_a_sw: -0.06473122848714577, dphi_a_sw: -0.03143008005592521, bias: 0.052475335188150854}
      hip_adduction: {phi_a_st: 0.1293656377414554, dphi_a_st: -0.07757657730754584, phi_roll: 0.0027583906676690553, phi_yaw: -0.13509281487385516, phi_add: 0.09880383643208707, dphi_roll: 0.1216279647010376, dphi_yaw: 0.07584686148438254, dphi_add: -0.07976874208096839, bias: 0.20502976175937188}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9291369428757509, inter_leg: 1.034906174063898, stance_knee: 1.0043695936634631, swing_knee: 0.8730229916499574, stance_ankle: 1.0436987878276272, swing_ankle: 0.9810076030569405, hip_adduction: 1.0044198897664312}
    pd_gains:
      upper_body: {kp: 36.844739290283655, kd: 1.1091768103442894}
      inter_leg: {kp: 28.0619843192351, kd: 0.20476224824824327}
      stance_knee: {kp: 39.64180849710785, kd: 1.3291325363420476}
      swing_knee: {kp: 2.7398650987887003, kd: 0.09166572658473056}
      stance_ankle: {kp: 34.44984066428696, kd: 0.3769623035655988}
      swing_ankle: {kp: 6.780813953873026, kd: 0.44978008456979085}
      hip_adduction: {kp: 15.534861333733373, kd: 1.07633926135061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06081682318301876, phi_a_st: -0.2050440214014265, dphi_b: -0.0392269222550998, dphi_k_st: 0.09277505394200485, dphi_k_sw: -0.005434191573396181, dphi_a_st: -0.022069763925363577, bias: -0.4688233279872521}
      inter_leg: {phi_t_st: -0.023990801604503082, phi_il: -0.016607998471673414, phi_k_st: 0.048817404721590546, phi_k_sw: -0.14563180001931703, phi_a_st: 0.0636054453530277, dphi_il: -0.16389528629224695, bias: 0.5040269471239059}
      stance_knee: {phi_k_st: 0.022764311902625126, dphi_k_st: 0.05116675424562409, bias: 0.07395886621617682}
      swing_knee: {phi_k_sw: 0.08246780871069961, dphi_k_sw: -0.043070705519206116, bias: -0.14027435035332178}
      stance_ankle: {phi_b: -0.022060686650424995, phi_k_st: 0.026116244621007388, phi_a_st: 0.005658083530751379, phi_a_sw: 0.11423792688852887, dphi_t_st: -0.057624507435834936, dphi_il: -0.025086415518656383, dphi_k_st: -0.006003964468385759, dphi_a_st: -0.014939680632546935, dphi_a_sw: 0.009080998398451265, bias: -0.5391481407471554}
      swing_ankle: {phi_a_sw: -0.04604584789560996, dphi_a_sw: -0.03204229592026398, bias: 0.03790794480657688}
      hip_adduction: {phi_a_st: 0.1353162297613758, dphi_a_st: -0.0414160462818926, phi_roll: 0.021338823475631367, phi_yaw: -0.10917210016536698, phi_add: 0.08134306663389716, dphi_roll: 0.11494750128049581, dphi_yaw: 0.057506083887231406, dphi_add: -0.08056231126692324, bias: 0.17430538151299546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9958247884112595, inter_leg: 0.9941379276528258, stance_knee: 0.9782258433196899, swing_knee: 0.8557270930095033, stance_ankle: 1.0344109399023946, swing_ankle: 1.0231192906839035, hip_adduction: 1.0071509596602295}
    pd_gains:
      upper_body: {kp: 36.84694991435834, kd: 1.1186300867818648}
      inter_leg: {kp: 28.02520812039834, kd: 0.21122924099417664}
      stance_knee: {kp: 39.628515029686135, kd: 1.2941968121153689}
      swing_knee: {kp: 2.764672320601757, kd: 0.09879231274312694}
      stance_ankle: {kp: 34.461215511461454, kd: 0.3471652813774455}
      swing_ankle: {kp: 6.7869299478892415, kd: 0.4495357438425997}
      hip_adduction: {kp: 15.530293902489259, kd: 1.0828981074165973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06853891399410526, phi_a_st: -0.19322430523971065, dphi_b: -0.022234842908280573, dphi_k_st: 0.08730791197954614, dphi_k_sw: -0.016456640956278214, dphi_a_st: -2.080307997944235e-05, bias: -0.4229848806945577}
      inter_leg: {phi_t_st: -0.05927420167138875, phi_il: -0.016367937618543597, phi_k_st: 0.06246501931452611, phi_k_sw: -0.15838350575006485, phi_a_st: 0.044120310466045476, dphi_il: -0.19215037704213683, bias: 0.4959846497640679}
      stance_knee: {phi_k_st: 0.01755114372232433, dphi_k_st: 0.04257426701683758, bias: 0.06662924481638283}
      swing_knee: {phi_k_sw: 0.08881683287812182, dphi_k_sw: -0.010477675900333605, bias: -0.1284319569001859}
      stance_ankle: {phi_b: -0.04183951977405096, phi_k_st: 0.016909575479351496, phi_a_st: 0.02114965935765011, phi_a_sw: 0.11267044904752059, dphi_t_st: -0.050887179104154356, dphi_il: -0.016419566427931045, dphi_k_st: 0.03193501198796077, dphi_a_st: -0.013340916220299124, dphi_a_sw: 0.006411291005913386, bias: -0.5400180787918956}
      swing_ankle: {phi_a_sw: -0.023179056657048898, dphi_a_sw: -0.06669397123511041, bias: 0.055250606110385674}
      hip_adduction: {phi_a_st: 0.17079816576989248, dphi_a_st: -0.03574534834538643, phi_roll: 0.005386960612792684, phi_yaw: -0.12204351550539744, phi_add: 0.09494112231791602, dphi_roll: 0.12122777859875301, dphi_yaw: 0.07412082335080937, dphi_add: -0.07828459702685188, bias: 0.2014005252635125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325111149128412, inter_leg: 1.028619007672736, stance_knee: 1.0021987186292034, swing_knee: 0.8540525233557049, stance_ankle: 1.0247370300033056, swing_ankle: 0.9834510078900729, hip_adduction: 1.0007230087773378}
    pd_gains:
      upper_body: {kp: 36.86121627839515, kd: 1.1071339818740487}
      inter_leg: {kp: 28.041149140235966, kd: 0.20130302219853877}
      stance_knee: {kp: 39.64053228569063, kd: 1.3237081761984935}
      swing_knee: {kp: 2.744278389213632, kd: 0.1060587527447709}
      stance_ankle: {kp: 34.4624182238767, kd: 0.3896467010895401}
      swing_ankle: {kp: 6.776342411283202, kd: 0.44629676029708104}
      hip_adduction: {kp: 15.530475365363046, kd: 1.031277523581483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05777640876603274, phi_a_st: -0.2022519875911006, dphi_b: -0.03403886467221594, dphi_k_st: 0.08421841683340285, dphi_k_sw: -0.012415957128109972, dphi_a_st: -0.013704885390300901, bias: -0.4559045243689172}
      inter_leg: {phi_t_st: -0.02893664946228662, phi_il: -0.01089427400890168, phi_k_st: 0.04490385422009817, phi_k_sw: -0.14990674706469628, phi_a_st: 0.06632872242342797, dphi_il: -0.14930799724901558, bias: 0.5068075784800601}
      stance_knee: {phi_k_st: 0.008783614813455794, dphi_k_st: 0.05103204012741267, bias: 0.06675657528176833}
      swing_knee: {phi_k_sw: 0.07726559645962199, dphi_k_sw: -0.027760055217366915, bias: -0.14103514744403928}
      stance_ankle: {phi_b: -0.02382288047798964, phi_k_st: 0.018347877120013886, phi_a_st: 0.011962865683070794, phi_a_sw: 0.1122539876264266, dphi_t_st: -0.059774918768786024, dphi_il: -0.024658163614012785, dphi_k_st: -0.006104668295090269, dphi_a_st: 0.022997592983504317, dphi_a_sw: 0.013316948220829747, bias: -0.5358572431205959}
      swing_ankle: {phi_a_sw: -0.04285130406906303, dphi_a_sw: -0.03594173826571792, bias: 0.039378346021826785}
      hip_adduction: {phi_a_st: 0.15826069643903307, dphi_a_st: -0.03479799582790528, phi_roll: -0.01126492539920832, phi_yaw: -0.11383247677556219, phi_add: 0.09980091271212253, dphi_roll: 0.10135695132710518, dphi_yaw: 0.06293750015563632, dphi_add: -0.09021841588599894, bias: 0.20598584821490462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276108124281338, inter_leg: 1.014194800796429, stance_knee: 0.994950437389104, swing_knee: 0.8530328152307787, stance_ankle: 1.0223949921198796, swing_ankle: 1.006795514327046, hip_adduction: 1.0150113745906668}
    pd_gains:
      upper_body: {kp: 36.865492163684664, kd: 1.1163362468815226}
      inter_leg: {kp: 28.040265661789537, kd: 0.19687152744227693}
      stance_knee: {kp: 39.64043871843427, kd: 1.3082710472233763}
      swing_knee: {kp: 2.770004145062215, kd: 0.10201806156341213}
      stance_ankle: {kp: 34.471011465524015, kd: 0.38865445573489643}
      swing_ankle: {kp: 6.783987251062341, kd: 0.43957945354840716}
      hip_adduction: {kp: 15.530933352228, kd: 1.0404072782120943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062161411235159045, phi_a_st: -0.17170704598576436, dphi_b: -0.034275422962590646, dphi_k_st: 0.05777704615983715, dphi_k_sw: -0.015752394993200233, dphi_a_st: -0.008301770034108775, bias: -0.4738781919193272}
      inter_leg: {phi_t_st: -0.01765530684952325, phi_il: 0.005305321214925196, phi_k_st: 0.04148212401565314, phi_k_sw: -0.14451571908846134, phi_a_st: 0.07367662289792559, dphi_il: -0.14892460635497443, bias: 0.49515855824335203}
      stance_knee: {phi_k_st: 0.010083093339457026, dphi_k_st: 0.05272568780805537, bias: 0.07194881488374141}
      swing_knee: {phi_k_sw: 0.094486859332236, dphi_k_sw: -0.026834758058139715, bias: -0.1465073947970384}
      stance_ankle: {phi_b: -0.04326715636789648, phi_k_st: 0.02430430635301503, phi_a_st: 0.00502900563336961, phi_a_sw: 0.09881553138106111, dphi_t_st: -0.06574490103003174, dphi_il: -0.0437151991762258, dphi_k_st: -0.00015949351987759597, dphi_a_st: 0.013961384720079469, dphi_a_sw: 0.012473421230983665, bias: -0.5347285611361423}
      swing_ankle: {phi_a_sw: -0.060820588444912574, dphi_a_sw: -0.04661849390483116, bias: 0.070053131484104}
      hip_adduction: {phi_a_st: 0.16616982540974254, dphi_a_st: -0.04333327779934259, phi_roll: -0.009805393098762173, phi_yaw: -0.11477067326451318, phi_add: 0.09666195072472025, dphi_roll: 0.10439703129922603, dphi_yaw: 0.06331490092099613, dphi_add: -0.08524478342591021, bias: 0.19287318998124003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.010683149799442, inter_leg: 1.0434191736720344, stance_knee: 0.9318190624261518, swing_knee: 0.8364819674168554, stance_ankle: 1.0581539792501353, swing_ankle: 1.0161138068917515, hip_adduction: 1.005931449187417}
    pd_gains:
      upper_body: {kp: 36.85211983619499, kd: 1.0977755086961811}
      inter_leg: {kp: 28.05048210115753, kd: 0.21942519224694318}
      stance_knee: {kp: 39.64831315200408, kd: 1.3114188079680744}
      swing_knee: {kp: 2.7737593092409814, kd: 0.1117998419512631}
      stance_ankle: {kp: 34.46082653269076, kd: 0.3939862481234997}
      swing_ankle: {kp: 6.778919301993155, kd: 0.4312389717950229}
      hip_adduction: {kp: 15.533669208867696, kd: 1.058321565226428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06754978709173387, phi_a_st: -0.17221241384695116, dphi_b: -0.033729719300000294, dphi_k_st: 0.0803113622264783, dphi_k_sw: -0.02204000180439345, dphi_a_st: 0.005138658968265149, bias: -0.4639205145456466}
      inter_leg: {phi_t_st: -0.04378056329446679, phi_il: -0.017521745155826572, phi_k_st: 0.037771936474309785, phi_k_sw: -0.16042400061372936, phi_a_st: 0.05219350020328761, dphi_il: -0.14894960422547748, bias: 0.47454908330043233}
      stance_knee: {phi_k_st: -0.0016069394888778479, dphi_k_st: 0.06084247386643539, bias: 0.06340088501221433}
      swing_knee: {phi_k_sw: 0.07449017340495692, dphi_k_sw: -0.01339360700223113, bias: -0.12705725813905044}
      stance_ankle: {phi_b: -0.03694749793060441, phi_k_st: 0.008315830847411667, phi_a_st: 0.020863581047484786, phi_a_sw: 0.11563911091747714, dphi_t_st: -0.049603119226495254, dphi_il: -0.049590122913981335, dphi_k_st: 0.02686748927699335, dphi_a_st: 0.015516716551795455, dphi_a_sw: 0.003703189702809919, bias: -0.5273260810850813}
      swing_ankle: {phi_a_sw: -0.026635524618441937, dphi_a_sw: -0.03283664744055327, bias: 0.05466628958683478}
      hip_adduction: {phi_a_st: 0.1342446092326529, dphi_a_st: -0.08892320360537181, phi_roll: 0.0033633060643208125, phi_yaw: -0.1319281522532193, phi_add: 0.09605476669079578, dphi_roll: 0.17884427738799843, dphi_yaw: 0.060508573720133144, dphi_add: -0.101159911053427, bias: 0.18983736297532958}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0021456217399132, inter_leg: 1.0364076525984407, stance_knee: 0.9859613758585645, swing_knee: 0.8490195378891137, stance_ankle: 1.032979418686317, swing_ankle: 1.0180874490926684, hip_adduction: 1.0079690216995032}
    pd_gains:
      upper_body: {kp: 36.85641070236269, kd: 1.1017539204321074}
      inter_leg: {kp: 28.047574944580095, kd: 0.19235851178059474}
      stance_knee: {kp: 39.64323034029319, kd: 1.3233182183026824}
      swing_knee: {kp: 2.7633366282661957, kd: 0.11202111434448146}
      stance_ankle: {kp: 34.46558193374635, kd: 0.3895916135239448}
      swing_ankle: {kp: 6.7849634966351005, kd: 0.4311627639072199}
      hip_adduction: {kp: 15.541318679373173, kd: 1.0381851271108564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056840261703041774, phi_a_st: -0.18434923352184782, dphi_b: -0.03538721863805244, dphi_k_st: 0.07828671262757488, dphi_k_sw: -0.015752213957698675, dphi_a_st: 0.003464376038728083, bias: -0.4665994345988229}
      inter_leg: {phi_t_st: -0.03281778733052471, phi_il: -0.019142002247857767, phi_k_st: 0.04741837628892984, phi_k_sw: -0.1613310452939603, phi_a_st: 0.06341169139707302, dphi_il: -0.1422434238232648, bias: 0.5016112086790128}
      stance_knee: {phi_k_st: -0.00678371865710257, dphi_k_st: 0.0564601510539718, bias: 0.0618634856190849}
      swing_knee: {phi_k_sw: 0.09425079069274508, dphi_k_sw: -0.011583261071896625, bias: -0.14197352497044724}
      stance_ankle: {phi_b: -0.03598467931849782, phi_k_st: 0.01577614140767203, phi_a_st: 0.02415394083895244, phi_a_sw: 0.09970541299086001, dphi_t_st: -0.05363671360156788, dphi_il: -0.029183671427828406, dphi_k_st: 0.020267813238021667, dphi_a_st: -0.004757300284630769, dphi_a_sw: -0.004064773827472868, bias: -0.54229086167188}
      swing_ankle: {phi_a_sw: -0.03597577137734125, dphi_a_sw: -0.03166466442161826, bias: 0.07234045982746538}
      hip_adduction: {phi_a_st: 0.15311873064734263, dphi_a_st: -0.04572355406979754, phi_roll: 0.02667506868192908, phi_yaw: -0.13573042975089017, phi_add: 0.10201731981348357, dphi_roll: 0.11169332699149187, dphi_yaw: 0.0697231541629273, dphi_add: -0.11314587820107282, bias: 0.2145084507323176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0036176328803494, inter_leg: 1.051187265743304, stance_knee: 0.9250249834477166, swing_knee: 0.854172077458034, stance_ankle: 1.0420912397288569, swing_ankle: 1.0131270974449418, hip_adduction: 0.9974267033305165}
    pd_gains:
      upper_body: {kp: 36.8649451111076, kd: 1.1046927511465057}
      inter_leg: {kp: 28.038963700174456, kd: 0.2191239718057316}
      stance_knee: {kp: 39.627651471766896, kd: 1.320162834840398}
      swing_knee: {kp: 2.7754998538195848, kd: 0.11766952736054129}
      stance_ankle: {kp: 34.469333481407205, kd: 0.3502252198753674}
      swing_ankle: {kp: 6.764436827399676, kd: 0.44115308773516493}
      hip_adduction: {kp: 15.536334888466246, kd: 1.0413368987051628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07114094793791108, phi_a_st: -0.18859879800496215, dphi_b: -0.03838979962516749, dphi_k_st: 0.07939091466408207, dphi_k_sw: -0.0012668998135933543, dphi_a_st: -0.005577498658754916, bias: -0.46655169972927063}
      inter_leg: {phi_t_st: -0.021211615184205238, phi_il: -0.007598376600747284, phi_k_st: 0.058984535504288615, phi_k_sw: -0.15034856519260945, phi_a_st: 0.0402707334337908, dphi_il: -0.14627227116615193, bias: 0.4873372885666792}
      stance_knee: {phi_k_st: -0.009659407301888457, dphi_k_st: 0.06402679353675426, bias: 0.06650239440961402}
      swing_knee: {phi_k_sw: 0.09361785042013475, dphi_k_sw: -0.042355235030001076, bias: -0.13782020497286712}
      stance_ankle: {phi_b: -0.031042991100532987, phi_k_st: 0.014664770687146946, phi_a_st: 0.01904308107630323, phi_a_sw: 0.11159075637527571, dphi_t_st: -0.050067405610396756, dphi_il: -0.044154796974599744, dphi_k_st: 0.015495742763756024, dphi_a_st: 0.0029135143968911995, dphi_a_sw: 0.004374314549596713, bias: -0.546546237404458}
      swing_ankle: {phi_a_sw: -0.0439676825568797, dphi_a_sw: -0.04951106268744191, bias: 0.03918460993569495}
      hip_adduction: {phi_a_st: 0.12420756753247313, dphi_a_st: -0.026082585344030917, phi_roll: 0.009053390289068576, phi_yaw: -0.1247681053566388, phi_add: 0.09234775947873537, dphi_roll: 0.1284518943437472, dphi_yaw: 0.07482137618211591, dphi_add: -0.09446157352128542, bias: 0.16831749922038872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230545826793655, inter_leg: 1.0123797182496446, stance_knee: 0.9839898374331703, swing_knee: 0.8540525233557049, stance_ankle: 1.0387766433632986, swing_ankle: 1.0099347723661967, hip_adduction: 0.9946187485995238}
    pd_gains:
      upper_body: {kp: 36.86121627839515, kd: 1.1192342262644506}
      inter_leg: {kp: 28.045857008488397, kd: 0.20130302219853877}
      stance_knee: {kp: 39.635087800074956, kd: 1.3150528298512971}
      swing_knee: {kp: 2.74384409495612, kd: 0.1060587527447709}
      stance_ankle: {kp: 34.4624182238767, kd: 0.373494997892948}
      swing_ankle: {kp: 6.787418442945767, kd: 0.44616031175353976}
      hip_adduction: {kp: 15.529806014137156, kd: 1.031277523581483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05809907766282953, phi_a_st: -0.1762287557993021, dphi_b: -0.04070433040520383, dphi_k_st: 0.060986866387397316, dphi_k_sw: -0.016247345667908263, dphi_a_st: -0.013704885390300901, bias: -0.4610648813462341}
      inter_leg: {phi_t_st: -0.04848913371761778, phi_il: 0.006216341070400586, phi_k_st: 0.04124856897020684, phi_k_sw: -0.14442184635077251, phi_a_st: 0.049011775722570435, dphi_il: -0.16084417319309224, bias: 0.4781884757753989}
      stance_knee: {phi_k_st: 0.021335479435815423, dphi_k_st: 0.05103204012741267, bias: 0.06764529945700842}
      swing_knee: {phi_k_sw: 0.08813845563002803, dphi_k_sw: -0.027760055217366915, bias: -0.14103514744403928}
      stance_ankle: {phi_b: -0.04093122033064694, phi_k_st: 0.022077950708760622, phi_a_st: 0.011962865683070794, phi_a_sw: 0.10358591155642434, dphi_t_st: -0.059774918768786024, dphi_il: -0.03761255982815509, dphi_k_st: -0.007342167723719761, dphi_a_st: 0.022997592983504317, dphi_a_sw: 0.014937015801591406, bias: -0.5358572431205959}
      swing_ankle: {phi_a_sw: -0.060793393851579815, dphi_a_sw: -0.03539923599504392, bias: 0.06192087796260582}
      hip_adduction: {phi_a_st: 0.14183055590295032, dphi_a_st: -0.0553304573093479, phi_roll: -0.01126492539920832, phi_yaw: -0.11383247677556219, phi_add: 0.09980091271212253, dphi_roll: 0.10135695132710518, dphi_yaw: 0.06293750015563632, dphi_add: -0.09021841588599894, bias: 0.20598584821490462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 1.0792523985581886, stance_knee: 0.9986816748951648, swing_knee: 0.8510390566527264, stance_ankle: 1.0387766433632986, swing_ankle: 1.0085933753660536, hip_adduction: 1.0038927289549133}
    pd_gains:
      upper_body: {kp: 36.8634940463065, kd: 1.1268125883716713}
      inter_leg: {kp: 28.054405743825704, kd: 0.21439423721031792}
      stance_knee: {kp: 39.6267136680065, kd: 1.3122914529649212}
      swing_knee: {kp: 2.779851914999234, kd: 0.10189206012331364}
      stance_ankle: {kp: 34.4519728781291, kd: 0.40725024257493386}
      swing_ankle: {kp: 6.778868172599411, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.521909863406984, kd: 1.0703196404301127}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05839578129133497, phi_a_st: -0.19027095634018695, dphi_b: -0.036140125439037316, dphi_k_st: 0.06632825729803687, dphi_k_sw: -0.01020180658436833, dphi_a_st: 0.0031924940789374197, bias: -0.4532236980932689}
      inter_leg: {phi_t_st: -0.029289324682966186, phi_il: 0.008448708681487388, phi_k_st: 0.05644078787733802, phi_k_sw: -0.14812803325057602, phi_a_st: 0.049011775722570435, dphi_il: -0.12244527545100285, bias: 0.4781884757753989}
      stance_knee: {phi_k_st: -0.0035570557359251233, dphi_k_st: 0.05138877046146737, bias: 0.06526013822149467}
      swing_knee: {phi_k_sw: 0.08282220772327317, dphi_k_sw: -0.03973898200941474, bias: -0.12695180147291873}
      stance_ankle: {phi_b: -0.03465777255178746, phi_k_st: 0.015088860476667498, phi_a_st: 0.018148114912207382, phi_a_sw: 0.10358591155642434, dphi_t_st: -0.06592138060918863, dphi_il: -0.04661278825818407, dphi_k_st: -0.019521246870320967, dphi_a_st: 0.016285710872140997, dphi_a_sw: 0.013423087183017605, bias: -0.5259586244170307}
      swing_ankle: {phi_a_sw: -0.06979858407571456, dphi_a_sw: -0.031212673465532005, bias: 0.05264587519671176}
      hip_adduction: {phi_a_st: 0.1176344200771742, dphi_a_st: -0.0553304573093479, phi_roll: -0.007038787246049862, phi_yaw: -0.11311727557257548, phi_add: 0.1022793640125489, dphi_roll: 0.09460185562012957, dphi_yaw: 0.07597933861409992, dphi_add: -0.0810242775135318, bias: 0.16871637608970363}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 1.0551662060849334, stance_knee: 1.0090225939187654, swing_knee: 0.860649004698336, stance_ankle: 1.0498235696641107, swing_ankle: 0.9997838589228136, hip_adduction: 1.007969165069178}
    pd_gains:
      upper_body: {kp: 36.86744540934424, kd: 1.1139017872484231}
      inter_leg: {kp: 28.050878174672047, kd: 0.20789678645392318}
      stance_knee: {kp: 39.63749386437055, kd: 1.3113101076186686}
      swing_knee: {kp: 2.7402565764593256, kd: 0.10842627868069157}
      stance_ankle: {kp: 34.45945020575559, kd: 0.4397404439520816}
      swing_ankle: {kp: 6.769442367008051, kd: 0.41792226497071333}
      hip_adduction: {kp: 15.524430827517579, kd: 1.0703099002863767}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060028722314947186, phi_a_st: -0.18187191152251564, dphi_b: -0.044996961426065143, dphi_k_st: 0.08444663754599378, dphi_k_sw: -0.006295447345293799, dphi_a_st: -0.020597840634145322, bias: -0.46864300292192657}
      inter_leg: {phi_t_st: -0.029289324682966186, phi_il: -0.008877669611478591, phi_k_st: 0.055392300102151355, phi_k_sw: -0.14922923905588042, phi_a_st: 0.051615362039212506, dphi_il: -0.1682827985017243, bias: 0.4939431456903205}
      stance_knee: {phi_k_st: 0.026100873021770547, dphi_k_st: 0.08292824580845576, bias: 0.07527239608526676}
      swing_knee: {phi_k_sw: 0.09079385073146587, dphi_k_sw: -0.045110762087391974, bias: -0.14122767278849652}
      stance_ankle: {phi_b: -0.037358092170114085, phi_k_st: 0.012776524570497872, phi_a_st: 0.024007325744779064, phi_a_sw: 0.12290508298953567, dphi_t_st: -0.0589952300443514, dphi_il: -0.02931129119058719, dphi_k_st: 0.018879722118884026, dphi_a_st: 0.007194786286295577, dphi_a_sw: 0.0072327363168966635, bias: -0.5409875158183557}
      swing_ankle: {phi_a_sw: -0.057905529783717546, dphi_a_sw: -0.047598009521849546, bias: 0.038995656032157135}
      hip_adduction: {phi_a_st: 0.16404376722919192, dphi_a_st: -0.03492177836993744, phi_roll: 0.002334881951325658, phi_yaw: -0.1326442545068452, phi_add: 0.10912167926400573, dphi_roll: 0.09329538580748549, dphi_yaw: 0.08072711235037072, dphi_add: -0.07870308965140217, bias: 0.18277247665171933}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9964981822214745, inter_leg: 1.0805348525807388, stance_knee: 0.9973805196868131, swing_knee: 0.8509393164617718, stance_ankle: 1.0298890745409515, swing_ankle: 1.0140634317930204, hip_adduction: 1.0083574667959319}
    pd_gains:
      upper_body: {kp: 36.86891913050997, kd: 1.0966549740796525}
      inter_leg: {kp: 28.02696678465443, kd: 0.21192354064597896}
      stance_knee: {kp: 39.63984703261158, kd: 1.332400814392491}
      swing_knee: {kp: 2.747039820463021, kd: 0.1049748184942796}
      stance_ankle: {kp: 34.44374825575155, kd: 0.4007089429388688}
      swing_ankle: {kp: 6.7848281538658, kd: 0.4556757900425306}
      hip_adduction: {kp: 15.53031913604094, kd: 1.0753456720571388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05617279658769254, phi_a_st: -0.1978652644997615, dphi_b: -0.03739515727618568, dphi_k_st: 0.07987582697900134, dphi_k_sw: -0.007727722240164262, dphi_a_st: -0.0008866544028656269, bias: -0.4487072845922157}
      inter_leg: {phi_t_st: -0.05734919865016855, phi_il: -0.004443170590166962, phi_k_st: 0.051582975539180835, phi_k_sw: -0.14655252702363006, phi_a_st: 0.05144164754259411, dphi_il: -0.12446854557182292, bias: 0.4985995370438926}
      stance_knee: {phi_k_st: 0.032417640112486566, dphi_k_st: 0.045901253998232985, bias: 0.07376606077398021}
      swing_knee: {phi_k_sw: 0.09063516388032856, dphi_k_sw: 0.03135186379423602, bias: -0.1366279315720661}
      stance_ankle: {phi_b: -0.03216831741573207, phi_k_st: 0.0032828040285885485, phi_a_st: 0.07884090131587644, phi_a_sw: 0.11384481269461232, dphi_t_st: -0.06864215365563414, dphi_il: -0.03259729392149859, dphi_k_st: -0.007464934574176558, dphi_a_st: 0.03627008495919428, dphi_a_sw: 0.010766206246831894, bias: -0.5286591782376447}
      swing_ankle: {phi_a_sw: 0.0021201530876458355, dphi_a_sw: -0.08023505120982882, bias: 0.04810012429865645}
      hip_adduction: {phi_a_st: 0.15276285378823326, dphi_a_st: -0.029768054181748126, phi_roll: -0.005110871785169321, phi_yaw: -0.13734781551958544, phi_add: 0.10625701835574358, dphi_roll: 0.10253239111999521, dphi_yaw: 0.07368371760614328, dphi_add: -0.126498711547403, bias: 0.17060538441871537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9827767082148826, inter_leg: 0.9898321207867307, stance_knee: 0.9702480432525081, swing_knee: 0.8456923699827308, stance_ankle: 1.0316288971381742, swing_ankle: 1.0233812390185095, hip_adduction: 1.0069515931003001}
    pd_gains:
      upper_body: {kp: 36.85877681231087, kd: 1.1045226095183243}
      inter_leg: {kp: 28.03131109080374, kd: 0.18592518342046366}
      stance_knee: {kp: 39.63713170644489, kd: 1.3229554412307174}
      swing_knee: {kp: 2.7561230581229856, kd: 0.07016855701521689}
      stance_ankle: {kp: 34.43193799592898, kd: 0.3871155975362662}
      swing_ankle: {kp: 6.713856291123903, kd: 0.45376561973958685}
      hip_adduction: {kp: 15.529174904844696, kd: 1.061934195768636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0425160175215621, phi_a_st: -0.17673700335651055, dphi_b: -0.04227526249128385, dphi_k_st: 0.03988125692423149, dphi_k_sw: 0.01560805902054882, dphi_a_st: -0.019822938887379894, bias: -0.4291233924555367}
      inter_leg: {phi_t_st: -0.05137725366668669, phi_il: -0.027943762355259666, phi_k_st: 0.07276337312358196, phi_k_sw: -0.13015506824342465, phi_a_st: 0.05779223146089365, dphi_il: -0.18083432480190462, bias: 0.5180616067038813}
      stance_knee: {phi_k_st: 0.0047415815388846955, dphi_k_st: 0.057343413188538486, bias: 0.07738677053592254}
      swing_knee: {phi_k_sw: 0.1051122006343569, dphi_k_sw: -0.006151716178353553, bias: -0.14617207576352342}
      stance_ankle: {phi_b: -0.045564580730894054, phi_k_st: 0.016572654039245346, phi_a_st: 0.02562293764674859, phi_a_sw: 0.09286303527865206, dphi_t_st: -0.015547475288789114, dphi_il: -0.02122408055171571, dphi_k_st: 0.03458218761571722, dphi_a_st: -0.0013601808324188991, dphi_a_sw: 0.009282915132693605, bias: -0.5178172836068189}
      swing_ankle: {phi_a_sw: -0.02028914198461247, dphi_a_sw: -0.051211775115073035, bias: 0.04777075105806354}
      hip_adduction: {phi_a_st: 0.12613585758329993, dphi_a_st: -0.07776984230378933, phi_roll: 0.009567495127701851, phi_yaw: -0.12402884569205644, phi_add: 0.09061769894386602, dphi_roll: 0.11824207680157885, dphi_yaw: 0.08742247104622079, dphi_add: -0.09274686770682658, bias: 0.21462292521028317}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231074116777419, inter_leg: 1.0425669942890887, stance_knee: 0.9330775307563529, swing_knee: 0.8480986754514692, stance_ankle: 1.025892336685202, swing_ankle: 1.016195554865938, hip_adduction: 1.0067945467446129}
    pd_gains:
      upper_body: {kp: 36.88026159886749, kd: 1.119079077911475}
      inter_leg: {kp: 28.045306609266696, kd: 0.23204656161406442}
      stance_knee: {kp: 39.643869713617676, kd: 1.326655769923611}
      swing_knee: {kp: 2.7791563330750564, kd: 0.11664376137720013}
      stance_ankle: {kp: 34.47530582425712, kd: 0.38342170148089816}
      swing_ankle: {kp: 6.782183696598462, kd: 0.4379096910746433}
      hip_adduction: {kp: 15.538532248679395, kd: 1.0401547612571533}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06531411250587416, phi_a_st: -0.18570815824388703, dphi_b: -0.051471674601339897, dphi_k_st: 0.08335219256646739, dphi_k_sw: 0.0011783926190589659, dphi_a_st: 0.001508849282313953, bias: -0.4548374132656557}
      inter_leg: {phi_t_st: -0.016801188841117736, phi_il: -0.015396088808838977, phi_k_st: 0.0379322687799341, phi_k_sw: -0.1549370217725655, phi_a_st: 0.06106679570320476, dphi_il: -0.13819547498038098, bias: 0.47705314252176273}
      stance_knee: {phi_k_st: 0.007000346499273845, dphi_k_st: 0.09019485358104681, bias: 0.06054527194660426}
      swing_knee: {phi_k_sw: 0.09495821392978149, dphi_k_sw: -0.028029548081198213, bias: -0.13509084343463984}
      stance_ankle: {phi_b: -0.04959077944841203, phi_k_st: 0.019511707987301032, phi_a_st: 0.06779708389416493, phi_a_sw: 0.095769302884054, dphi_t_st: -0.048279630614276196, dphi_il: -0.04575074950606692, dphi_k_st: 0.03205664336920412, dphi_a_st: 0.014140015929825457, dphi_a_sw: -0.010797135400773112, bias: -0.528942306538994}
      swing_ankle: {phi_a_sw: -0.06959822994982094, dphi_a_sw: -0.04159951508697052, bias: 0.07295882104093682}
      hip_adduction: {phi_a_st: 0.1270862176686762, dphi_a_st: -0.04929418359050171, phi_roll: -0.01536487668844328, phi_yaw: -0.1396543979834197, phi_add: 0.11079497867503903, dphi_roll: 0.1131583055850153, dphi_yaw: 0.07267445360680859, dphi_add: -0.08382277390419479, bias: 0.18941822860058294}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330636964139857, inter_leg: 1.0025938310867526, stance_knee: 0.9839898374331703, swing_knee: 0.853487819942132, stance_ankle: 1.0387766433632986, swing_ankle: 1.0085933753660536, hip_adduction: 0.9946187485995238}
    pd_gains:
      upper_body: {kp: 36.86574949867232, kd: 1.1196686686063795}
      inter_leg: {kp: 28.045857008488397, kd: 0.20673634395291618}
      stance_knee: {kp: 39.640322507185374, kd: 1.2957142947162292}
      swing_knee: {kp: 2.7730506029347026, kd: 0.11506357726761834}
      stance_ankle: {kp: 34.475338942730886, kd: 0.3818527420739089}
      swing_ankle: {kp: 6.767092839765423, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.536459383678663, kd: 1.072252579622323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05746839548141633, phi_a_st: -0.1876225008237057, dphi_b: -0.04070433040520383, dphi_k_st: 0.07305069344159457, dphi_k_sw: -0.01362686420306206, dphi_a_st: -0.007883373721273384, bias: -0.4593387756164025}
      inter_leg: {phi_t_st: -0.028647320375944904, phi_il: -0.002875717732723258, phi_k_st: 0.037297043386812265, phi_k_sw: -0.14815064830129163, phi_a_st: 0.049011775722570435, dphi_il: -0.1243019912569911, bias: 0.5005345657229896}
      stance_knee: {phi_k_st: 0.021335479435815423, dphi_k_st: 0.07528150670168739, bias: 0.07749175122588223}
      swing_knee: {phi_k_sw: 0.08469810157348077, dphi_k_sw: 0.01242600964966771, bias: -0.1276585130023935}
      stance_ankle: {phi_b: -0.02720191853725084, phi_k_st: -0.004603609501206466, phi_a_st: 0.02637618670127785, phi_a_sw: 0.11962371263925901, dphi_t_st: -0.03487324299210047, dphi_il: -0.03759140763304306, dphi_k_st: 0.020355156459177667, dphi_a_st: 0.011826246190328212, dphi_a_sw: -0.009405979866633031, bias: -0.5266826197506145}
      swing_ankle: {phi_a_sw: -0.060793393851579815, dphi_a_sw: -0.05794980771432963, bias: 0.061842256705174535}
      hip_adduction: {phi_a_st: 0.14183055590295032, dphi_a_st: -0.050100460573324616, phi_roll: -0.00012708035529084873, phi_yaw: -0.1264223424092054, phi_add: 0.11056083723781927, dphi_roll: 0.092835678912741, dphi_yaw: 0.06609439323763192, dphi_add: -0.09432272649272816, bias: 0.19021940398769133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247435053680813, inter_leg: 1.0081715068150259, stance_knee: 0.9891802205822683, swing_knee: 0.8496129891138877, stance_ankle: 1.0288258727200403, swing_ankle: 1.009260965912574, hip_adduction: 1.0142996602248877}
    pd_gains:
      upper_body: {kp: 36.85548612941511, kd: 1.1034347578386638}
      inter_leg: {kp: 28.045867951778153, kd: 0.19164751500132476}
      stance_knee: {kp: 39.64806703875217, kd: 1.31212545332915}
      swing_knee: {kp: 2.7467121508966437, kd: 0.10282381169489632}
      stance_ankle: {kp: 34.44538310602918, kd: 0.3781537908322196}
      swing_ankle: {kp: 6.80033385001014, kd: 0.45150109888209516}
      hip_adduction: {kp: 15.523415550383367, kd: 1.055088742613299}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036310457640709295, phi_a_st: -0.1910045787917828, dphi_b: -0.038341286442937786, dphi_k_st: 0.08950426436024048, dphi_k_sw: -0.011647776340400758, dphi_a_st: -0.012857416061216737, bias: -0.46213834047769614}
      inter_leg: {phi_t_st: -0.04964953400982372, phi_il: -0.01989276327192246, phi_k_st: 0.045452766695154495, phi_k_sw: -0.14386777374120516, phi_a_st: 0.05562758591592733, dphi_il: -0.1375168292065418, bias: 0.4832327845459584}
      stance_knee: {phi_k_st: 0.0339561460194475, dphi_k_st: 0.04435809182977503, bias: 0.05519640536612159}
      swing_knee: {phi_k_sw: 0.08212151215518251, dphi_k_sw: 0.014918889986415818, bias: -0.13987957245331778}
      stance_ankle: {phi_b: -0.0551368759254746, phi_k_st: -0.002881146633708081, phi_a_st: 0.025496072440537424, phi_a_sw: 0.10942087559873022, dphi_t_st: -0.06705186344351245, dphi_il: -0.026689765807685804, dphi_k_st: -0.014068937267356012, dphi_a_st: 0.04032359947102464, dphi_a_sw: -0.004280439493788332, bias: -0.527938326128868}
      swing_ankle: {phi_a_sw: 0.00829006941665458, dphi_a_sw: -0.051881367192462204, bias: 0.042397721979069825}
      hip_adduction: {phi_a_st: 0.1539151971417182, dphi_a_st: -0.04866001156289886, phi_roll: 0.045243231784250874, phi_yaw: -0.12026505589212146, phi_add: 0.10856390131464073, dphi_roll: 0.08538268580725322, dphi_yaw: 0.06422877075185181, dphi_add: -0.12364642148870778, bias: 0.18442197983542746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9861202845972807, inter_leg: 1.0816268173286916, stance_knee: 1.0029699003541575, swing_knee: 0.850783328684447, stance_ankle: 1.049622220906162, swing_ankle: 1.0093953076002566, hip_adduction: 1.0147213704885913}
    pd_gains:
      upper_body: {kp: 36.86396876825415, kd: 1.1249620397968678}
      inter_leg: {kp: 28.035315621632286, kd: 0.20323134541131335}
      stance_knee: {kp: 39.63789021486989, kd: 1.3113616522443967}
      swing_knee: {kp: 2.776868944887855, kd: 0.10814163488157653}
      stance_ankle: {kp: 34.45202782613363, kd: 0.388062855554547}
      swing_ankle: {kp: 6.811789638066947, kd: 0.44022309383151365}
      hip_adduction: {kp: 15.523459223357543, kd: 1.0427385303161043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05685172814447518, phi_a_st: -0.175322246310313, dphi_b: -0.03663826926621563, dphi_k_st: 0.09367605149111484, dphi_k_sw: -0.015536828692220943, dphi_a_st: -0.02082539004695808, bias: -0.4649169902699634}
      inter_leg: {phi_t_st: -0.03090159931792481, phi_il: -0.009293944680116552, phi_k_st: 0.04732672633517803, phi_k_sw: -0.14948259505706635, phi_a_st: 0.05704235067403597, dphi_il: -0.15024233920454894, bias: 0.5013755409980194}
      stance_knee: {phi_k_st: 0.007816416376407832, dphi_k_st: 0.027679932386811313, bias: 0.07048150011519165}
      swing_knee: {phi_k_sw: 0.09365887701379554, dphi_k_sw: -0.019290953262439292, bias: -0.13753629994044592}
      stance_ankle: {phi_b: -0.03894466622186772, phi_k_st: 0.02591099788676072, phi_a_st: 0.07176126282956319, phi_a_sw: 0.0954662261116975, dphi_t_st: -0.07031891365966628, dphi_il: -0.029512416195802485, dphi_k_st: -0.011091087220860534, dphi_a_st: 0.047673535750110546, dphi_a_sw: 0.008949156604317226, bias: -0.5377772649284112}
      swing_ankle: {phi_a_sw: -0.07263007153211835, dphi_a_sw: -0.004952202096812507, bias: 0.03294426118222206}
      hip_adduction: {phi_a_st: 0.15383012159444379, dphi_a_st: -0.050909214138381315, phi_roll: 0.03671409566024902, phi_yaw: -0.10679783857225107, phi_add: 0.09074173340239655, dphi_roll: 0.09764892745580606, dphi_yaw: 0.07668660817906606, dphi_add: -0.10066978565735156, bias: 0.1818922192447151}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9133104137705291, inter_leg: 1.0227689139046527, stance_knee: 1.0136045206649882, swing_knee: 0.8526273143275048, stance_ankle: 1.0342253431096309, swing_ankle: 1.0064452300304896, hip_adduction: 1.0111688390708697}
    pd_gains:
      upper_body: {kp: 36.853670626609016, kd: 1.106980468955053}
      inter_leg: {kp: 28.023317514024047, kd: 0.21474375863383244}
      stance_knee: {kp: 39.637715337882184, kd: 1.3193110973613864}
      swing_knee: {kp: 2.7387201813771798, kd: 0.09593738617220365}
      stance_ankle: {kp: 34.460613904330366, kd: 0.44482981991088855}
      swing_ankle: {kp: 6.782093572340513, kd: 0.45039971573368887}
      hip_adduction: {kp: 15.531758825650348, kd: 1.0743581858076532}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0461246676672745, phi_a_st: -0.17661952188362737, dphi_b: -0.03879036473972157, dphi_k_st: 0.09701710954480093, dphi_k_sw: 0.0035456026273146214, dphi_a_st: -0.023593741984399452, bias: -0.4628346522336908}
      inter_leg: {phi_t_st: -0.05096355291385899, phi_il: -0.023917280749900297, phi_k_st: 0.05190878009830356, phi_k_sw: -0.15685349387422698, phi_a_st: 0.055683100868499084, dphi_il: -0.13970164231310642, bias: 0.5107074774200687}
      stance_knee: {phi_k_st: 0.03191334977200433, dphi_k_st: 0.02587619045904816, bias: 0.07624582938963362}
      swing_knee: {phi_k_sw: 0.0854277982478394, dphi_k_sw: 0.022288133068238042, bias: -0.14280364816367588}
      stance_ankle: {phi_b: -0.04133652428578502, phi_k_st: 0.00915861144119932, phi_a_st: 0.07628449595339241, phi_a_sw: 0.12185166580171053, dphi_t_st: -0.06990585554159637, dphi_il: -0.040850855871220226, dphi_k_st: -0.005310580033176191, dphi_a_st: 0.03713804596986627, dphi_a_sw: -0.0006191221025466047, bias: -0.5325621509449016}
      swing_ankle: {phi_a_sw: -0.0016035248358189174, dphi_a_sw: -0.07996825871708123, bias: 0.04703846350033137}
      hip_adduction: {phi_a_st: 0.14476766801236815, dphi_a_st: -0.03651483144609327, phi_roll: 0.03549201857413062, phi_yaw: -0.1370871204040253, phi_add: 0.1159506122045697, dphi_roll: 0.11031296976868186, dphi_yaw: 0.08042279257081175, dphi_add: -0.12319996817620192, bias: 0.1815755970831134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927609408350952, inter_leg: 1.006868341260001, stance_knee: 0.9976286715566878, swing_knee: 0.8616246607889082, stance_ankle: 1.0509179253832852, swing_ankle: 1.0118917251479091, hip_adduction: 1.0093593126234468}
    pd_gains:
      upper_body: {kp: 36.858195503179296, kd: 1.1224312731550827}
      inter_leg: {kp: 28.038739590189802, kd: 0.21323097718065218}
      stance_knee: {kp: 39.63470220407863, kd: 1.3154124618587748}
      swing_knee: {kp: 2.752398243641301, kd: 0.10941935127123756}
      stance_ankle: {kp: 34.46854348865152, kd: 0.3824192766390633}
      swing_ankle: {kp: 6.790156691933435, kd: 0.4496666676914853}
      hip_adduction: {kp: 15.533174894453316, kd: 1.0295007402430008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048534568351008646, phi_a_st: -0.1859828694326647, dphi_b: -0.03591886616505167, dphi_k_st: 0.08177438941384924, dphi_k_sw: -0.015501125689411442, dphi_a_st: -0.0006617819739342962, bias: -0.46414589016213986}
      inter_leg: {phi_t_st: -0.01910373212082659, phi_il: -0.005179850460279332, phi_k_st: 0.0502966329358291, phi_k_sw: -0.14607368755626848, phi_a_st: 0.07290253279634701, dphi_il: -0.14680185995666498, bias: 0.49675760666213215}
      stance_knee: {phi_k_st: 0.010884772899701724, dphi_k_st: 0.054541858450379045, bias: 0.0686686239239337}
      swing_knee: {phi_k_sw: 0.08729518682725906, dphi_k_sw: -0.02221196775962725, bias: -0.14336108385526522}
      stance_ankle: {phi_b: -0.021619089213922908, phi_k_st: 0.01745928648465169, phi_a_st: 0.00455807917498387, phi_a_sw: 0.09484360937118456, dphi_t_st: -0.06026926981819721, dphi_il: -0.037719638520705, dphi_k_st: -0.007689839718619532, dphi_a_st: 0.0067178021085417695, dphi_a_sw: 0.01118598281451012, bias: -0.5366330845281658}
      swing_ankle: {phi_a_sw: -0.047145672594525935, dphi_a_sw: -0.06337081760026515, bias: 0.06170178244601116}
      hip_adduction: {phi_a_st: 0.15764917710361667, dphi_a_st: -0.04820196822359921, phi_roll: -0.008922649889416573, phi_yaw: -0.1305912762876896, phi_add: 0.11672886426898414, dphi_roll: 0.11036933926019556, dphi_yaw: 0.07648596564392827, dphi_add: -0.08557768217934023, bias: 0.2075371843036548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9997449205878218, inter_leg: 1.0803870750909212, stance_knee: 1.0098853300830237, swing_knee: 0.8559124815657677, stance_ankle: 1.0541014906338917, swing_ankle: 1.005295119137247, hip_adduction: 1.002555759533919}
    pd_gains:
      upper_body: {kp: 36.853882172168156, kd: 1.1186868844493103}
      inter_leg: {kp: 28.05266183548576, kd: 0.21853757766027837}
      stance_knee: {kp: 39.638131734103496, kd: 1.3271361781572226}
      swing_knee: {kp: 2.73230064063021, kd: 0.09970254110053055}
      stance_ankle: {kp: 34.48155916912255, kd: 0.4373640617036711}
      swing_ankle: {kp: 6.812082235415862, kd: 0.44494864041063614}
      hip_adduction: {kp: 15.517683410930262, kd: 1.058609859441798}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059094530406011626, phi_a_st: -0.19620697684636937, dphi_b: -0.032402027128479206, dphi_k_st: 0.08561515168311383, dphi_k_sw: -0.007794103050998465, dphi_a_st: -0.028350516339748312, bias: -0.47102852051505506}
      inter_leg: {phi_t_st: -0.027726148839892283, phi_il: -0.015970325870441775, phi_k_st: 0.057174368543462584, phi_k_sw: -0.15609879445489466, phi_a_st: 0.04454496191060526, dphi_il: -0.14461963784276596, bias: 0.5024772347760135}
      stance_knee: {phi_k_st: 0.026590227785797893, dphi_k_st: 0.037153500245963714, bias: 0.06960571161161426}
      swing_knee: {phi_k_sw: 0.08719941295003344, dphi_k_sw: -0.02534990985185343, bias: -0.14314586083466757}
      stance_ankle: {phi_b: -0.03713539760751624, phi_k_st: 0.010215026883893053, phi_a_st: 0.07282948813581058, phi_a_sw: 0.12193367114290844, dphi_t_st: -0.0516982588548168, dphi_il: -0.04405555540623183, dphi_k_st: 0.004395924672763087, dphi_a_st: 0.043791378065967786, dphi_a_sw: 0.0032780383790272823, bias: -0.5410056881780835}
      swing_ankle: {phi_a_sw: -0.06444006979872537, dphi_a_sw: -0.008174102708026992, bias: 0.038713416665697636}
      hip_adduction: {phi_a_st: 0.1665775529394153, dphi_a_st: -0.06679021272359131, phi_roll: 0.03260522208988722, phi_yaw: -0.12696592974238238, phi_add: 0.09762647831010365, dphi_roll: 0.09474363283999362, dphi_yaw: 0.07694224894758625, dphi_add: -0.09602885398816534, bias: 0.17964665552729617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269008300285213, inter_leg: 1.0123797182496446, stance_knee: 1.0021987186292034, swing_knee: 0.8425559864524783, stance_ankle: 1.0247370300033056, swing_ankle: 1.0101963117922121, hip_adduction: 1.0169082581698834}
    pd_gains:
      upper_body: {kp: 36.86121627839515, kd: 1.1192342262644506}
      inter_leg: {kp: 28.04569595873276, kd: 0.20130302219853877}
      stance_knee: {kp: 39.63982947662197, kd: 1.3082993907971385}
      swing_knee: {kp: 2.7693467408514927, kd: 0.1060587527447709}
      stance_ankle: {kp: 34.4624182238767, kd: 0.38850503685155957}
      swing_ankle: {kp: 6.797377062354811, kd: 0.44616031175353976}
      hip_adduction: {kp: 15.529692914288912, kd: 1.0362101668866477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058798997415696753, phi_a_st: -0.1761388619983471, dphi_b: -0.03656963449636105, dphi_k_st: 0.060986866387397316, dphi_k_sw: -0.012415957128109972, dphi_a_st: -0.012379672593817977, bias: -0.4559045243689172}
      inter_leg: {phi_t_st: -0.048864657999319994, phi_il: -0.005532795968008339, phi_k_st: 0.04124856897020684, phi_k_sw: -0.14442184635077251, phi_a_st: 0.07364107172750578, dphi_il: -0.14930799724901558, bias: 0.4990455584442182}
      stance_knee: {phi_k_st: 0.006434872425611316, dphi_k_st: 0.05103204012741267, bias: 0.06635328420910015}
      swing_knee: {phi_k_sw: 0.08813845563002803, dphi_k_sw: -0.03259717392319202, bias: -0.12074454426305098}
      stance_ankle: {phi_b: -0.0442083828449989, phi_k_st: 0.022077950708760622, phi_a_st: 0.014671505163968679, phi_a_sw: 0.09680436394565943, dphi_t_st: -0.06721646010063456, dphi_il: -0.03477681398020964, dphi_k_st: -0.007342167723719761, dphi_a_st: 0.022997592983504317, dphi_a_sw: 0.014937015801591406, bias: -0.544867862471587}
      swing_ankle: {phi_a_sw: -0.06039090952449899, dphi_a_sw: -0.05428923877359932, bias: 0.06192087796260582}
      hip_adduction: {phi_a_st: 0.15826069643903307, dphi_a_st: -0.041212452119581244, phi_roll: -0.01126492539920832, phi_yaw: -0.11522339413153508, phi_add: 0.10423745807142806, dphi_roll: 0.10135695132710518, dphi_yaw: 0.06293750015563632, dphi_add: -0.09021841588599894, bias: 0.20709661118653436}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9942147909753782, inter_leg: 0.9834845956743611, stance_knee: 0.9773265623671347, swing_knee: 0.8380492820339789, stance_ankle: 1.0157850830163144, swing_ankle: 1.0167686039820858, hip_adduction: 1.0221529315670057}
    pd_gains:
      upper_body: {kp: 36.85492991214881, kd: 1.1127453341565858}
      inter_leg: {kp: 28.03776054194176, kd: 0.17189600784462192}
      stance_knee: {kp: 39.63018157556076, kd: 1.3272357759602815}
      swing_knee: {kp: 2.7587235716267173, kd: 0.06681949880921223}
      stance_ankle: {kp: 34.46613294150113, kd: 0.3873538284594643}
      swing_ankle: {kp: 6.704018493958948, kd: 0.4586913103457941}
      hip_adduction: {kp: 15.538998520951937, kd: 1.0476629448396857}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050687524428207426, phi_a_st: -0.18530385591436996, dphi_b: -0.03431500807987661, dphi_k_st: 0.03830149009845172, dphi_k_sw: 0.0139615974180304, dphi_a_st: 0.004654729189273652, bias: -0.42689053196252114}
      inter_leg: {phi_t_st: -0.05695880992951813, phi_il: -0.02718212231924021, phi_k_st: 0.07321365493247228, phi_k_sw: -0.16071776728256817, phi_a_st: 0.04228973990382711, dphi_il: -0.19122347677936036, bias: 0.5120466393133863}
      stance_knee: {phi_k_st: -0.005673009308505757, dphi_k_st: 0.06053047560472569, bias: 0.08467738691638851}
      swing_knee: {phi_k_sw: 0.11131521987142912, dphi_k_sw: -0.020244502699244316, bias: -0.13936095521026054}
      stance_ankle: {phi_b: -0.04387335502219582, phi_k_st: 0.017925442581352972, phi_a_st: 0.027219205134234065, phi_a_sw: 0.06798158148676343, dphi_t_st: -0.012632633053969881, dphi_il: -0.021556927262203714, dphi_k_st: 0.02330003045944306, dphi_a_st: 0.005938286573774445, dphi_a_sw: 0.0033737151249293527, bias: -0.5384539528578123}
      swing_ankle: {phi_a_sw: -0.009690499721025932, dphi_a_sw: -0.062162679867831985, bias: 0.044286477366165714}
      hip_adduction: {phi_a_st: 0.1289857278621452, dphi_a_st: -0.04732584710155044, phi_roll: 0.00782118915442295, phi_yaw: -0.13489332516435393, phi_add: 0.09546736365806109, dphi_roll: 0.11785781163250969, dphi_yaw: 0.06813658972569356, dphi_add: -0.1030842632086834, bias: 0.21438627193676627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9970523197258094, inter_leg: 1.07968362571068, stance_knee: 1.011381927318767, swing_knee: 0.8602902699873103, stance_ankle: 1.0311501757636437, swing_ankle: 1.0203559222770942, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.87078043862768, kd: 1.1047340063188926}
      inter_leg: {kp: 28.03749108099492, kd: 0.21356044039161837}
      stance_knee: {kp: 39.64625901746858, kd: 1.3255344953347896}
      swing_knee: {kp: 2.7357056250072826, kd: 0.09997666638391445}
      stance_ankle: {kp: 34.492849692295415, kd: 0.438445183227532}
      swing_ankle: {kp: 6.81180392403595, kd: 0.419963430164533}
      hip_adduction: {kp: 15.530164947367718, kd: 1.073530448756894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03914271550811337, phi_a_st: -0.194101813369522, dphi_b: -0.034112401175809236, dphi_k_st: 0.09443416742393819, dphi_k_sw: -0.0022849978051079686, dphi_a_st: 0.0008355565983253935, bias: -0.4651221450561433}
      inter_leg: {phi_t_st: -0.0521767325479609, phi_il: -0.02131781958719016, phi_k_st: 0.054791217595660545, phi_k_sw: -0.1520075249236774, phi_a_st: 0.05037632700409066, dphi_il: -0.12266114651455486, bias: 0.4895510217893141}
      stance_knee: {phi_k_st: 0.023848145745962265, dphi_k_st: 0.062490642299507876, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.09119475884920691, dphi_k_sw: 0.023981826723898664, bias: -0.13731556755570465}
      stance_ankle: {phi_b: -0.032825518134310935, phi_k_st: 0.01876928882838505, phi_a_st: 0.07655961067602349, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.06595202435025393, dphi_il: -0.04134507301338508, dphi_k_st: -0.007702772729763949, dphi_a_st: 0.017441757501389394, dphi_a_sw: -0.011581866788661835, bias: -0.522260822945431}
      swing_ankle: {phi_a_sw: -0.0729431638281858, dphi_a_sw: -0.08011537651359592, bias: 0.0525545968198334}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.07335602314146265, phi_roll: 0.040295325757321976, phi_yaw: -0.12211227481490644, phi_add: 0.11016950209211568, dphi_roll: 0.10423453578398763, dphi_yaw: 0.08932993173104194, dphi_add: -0.12636090811302253, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230545826793655, inter_leg: 1.0123797182496446, stance_knee: 1.0021987186292034, swing_knee: 0.8540525233557049, stance_ankle: 1.0247370300033056, swing_ankle: 1.0099347723661967, hip_adduction: 1.0178199836718569}
    pd_gains:
      upper_body: {kp: 36.86121627839515, kd: 1.1192342262644506}
      inter_leg: {kp: 28.041149140235966, kd: 0.20130302219853877}
      stance_knee: {kp: 39.635087800074956, kd: 1.296524487180561}
      swing_knee: {kp: 2.7711552436768527, kd: 0.10820866852251083}
      stance_ankle: {kp: 34.4624182238767, kd: 0.3868094318925642}
      swing_ankle: {kp: 6.787418442945767, kd: 0.4469045672959515}
      hip_adduction: {kp: 15.529806014137156, kd: 1.031277523581483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061352995249459724, phi_a_st: -0.1762287557993021, dphi_b: -0.03656963449636105, dphi_k_st: 0.07389404570203667, dphi_k_sw: -0.012415957128109972, dphi_a_st: -0.013704885390300901, bias: -0.46754324277960235}
      inter_leg: {phi_t_st: -0.0313259567193941, phi_il: 0.0011787233823469141, phi_k_st: 0.04124856897020684, phi_k_sw: -0.14442184635077251, phi_a_st: 0.0667016589445532, dphi_il: -0.15823680151435718, bias: 0.49999480025568727}
      stance_knee: {phi_k_st: 0.008783614813455794, dphi_k_st: 0.05103204012741267, bias: 0.06764529945700842}
      swing_knee: {phi_k_sw: 0.08813845563002803, dphi_k_sw: -0.027760055217366915, bias: -0.13855283865104795}
      stance_ankle: {phi_b: -0.04093122033064694, phi_k_st: 0.013097643238737572, phi_a_st: 0.011962865683070794, phi_a_sw: 0.09508813686448114, dphi_t_st: -0.059774918768786024, dphi_il: -0.04204400089093287, dphi_k_st: -0.007342167723719761, dphi_a_st: 0.022997592983504317, dphi_a_sw: 0.014937015801591406, bias: -0.5358572431205959}
      swing_ankle: {phi_a_sw: -0.05112423629233402, dphi_a_sw: -0.05428923877359932, bias: 0.06272311087569628}
      hip_adduction: {phi_a_st: 0.15826069643903307, dphi_a_st: -0.041212452119581244, phi_roll: -0.016103198371905027, phi_yaw: -0.10664290247971295, phi_add: 0.09980091271212253, dphi_roll: 0.1157095132824259, dphi_yaw: 0.06293750015563632, dphi_add: -0.10218242819890222, bias: 0.20598584821490462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330636964139857, inter_leg: 1.0025938310867526, stance_knee: 0.9368988947002577, swing_knee: 0.8435866952987235, stance_ankle: 1.0384770387325164, swing_ankle: 1.0085933753660536, hip_adduction: 0.9962402957271492}
    pd_gains:
      upper_body: {kp: 36.868060564962825, kd: 1.1197499859110638}
      inter_leg: {kp: 28.031704292356412, kd: 0.20294485105252083}
      stance_knee: {kp: 39.639393497420485, kd: 1.3122914529649212}
      swing_knee: {kp: 2.7742744301989455, kd: 0.09584920036221138}
      stance_ankle: {kp: 34.463289033026086, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.803587346873397, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.51026373516213, kd: 1.0346429893303708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05809907766282953, phi_a_st: -0.18702345136511517, dphi_b: -0.04960148323772876, dphi_k_st: 0.08724734668711356, dphi_k_sw: -0.013989133883874304, dphi_a_st: -0.023091780566291548, bias: -0.46003029935728174}
      inter_leg: {phi_t_st: -0.04848913371761778, phi_il: 0.008448708681487388, phi_k_st: 0.05644078787733802, phi_k_sw: -0.1504639852920946, phi_a_st: 0.049011775722570435, dphi_il: -0.16596622913807818, bias: 0.4781884757753989}
      stance_knee: {phi_k_st: 0.021602898408382698, dphi_k_st: 0.08462104293782943, bias: 0.06526013822149467}
      swing_knee: {phi_k_sw: 0.0859619800393215, dphi_k_sw: 0.01242600964966771, bias: -0.13403732279468206}
      stance_ankle: {phi_b: -0.03294040555963259, phi_k_st: 0.015088860476667498, phi_a_st: 0.024027147470005703, phi_a_sw: 0.10829363489602015, dphi_t_st: -0.03487324299210047, dphi_il: -0.03759140763304306, dphi_k_st: -0.016746034498816856, dphi_a_st: 0.010874560545730848, dphi_a_sw: 0.008376829241921362, bias: -0.5471194885552886}
      swing_ankle: {phi_a_sw: -0.04670734588985883, dphi_a_sw: -0.03889112551139321, bias: 0.05424943566230516}
      hip_adduction: {phi_a_st: 0.13127707012073622, dphi_a_st: -0.0553304573093479, phi_roll: -0.007038787246049862, phi_yaw: -0.1264223424092054, phi_add: 0.10310623772682866, dphi_roll: 0.09460185562012957, dphi_yaw: 0.07709005592940245, dphi_add: -0.08899773296892742, bias: 0.20081071193527936}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9177285281294789, inter_leg: 1.004827330886478, stance_knee: 0.9407244083653159, swing_knee: 0.8475236630389359, stance_ankle: 1.0526181190388724, swing_ankle: 1.01503265731088, hip_adduction: 1.01666076375849}
    pd_gains:
      upper_body: {kp: 36.881738620708056, kd: 1.1217403946537872}
      inter_leg: {kp: 28.03981415333475, kd: 0.22042864659483624}
      stance_knee: {kp: 39.62648550762612, kd: 1.3255720946888419}
      swing_knee: {kp: 2.7589946976650834, kd: 0.11289068069016567}
      stance_ankle: {kp: 34.479588157072115, kd: 0.37862706716614924}
      swing_ankle: {kp: 6.789353388963426, kd: 0.4074967379751061}
      hip_adduction: {kp: 15.528160339485428, kd: 1.0768477752474128}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04430402431381819, phi_a_st: -0.18685228795635453, dphi_b: -0.03939174350753481, dphi_k_st: 0.08095831559339949, dphi_k_sw: -0.015020157645493323, dphi_a_st: 0.004886324602315465, bias: -0.46908349997571613}
      inter_leg: {phi_t_st: -0.030060581111111012, phi_il: -0.004757931919132015, phi_k_st: 0.03970513489023479, phi_k_sw: -0.15678691024567826, phi_a_st: 0.06587359396453121, dphi_il: -0.13322198622161244, bias: 0.5026075090550144}
      stance_knee: {phi_k_st: 0.021779262307724492, dphi_k_st: 0.048743404216211914, bias: 0.06098340153089445}
      swing_knee: {phi_k_sw: 0.09544432100345193, dphi_k_sw: -0.02813834933290766, bias: -0.13336760927383712}
      stance_ankle: {phi_b: -0.029269056986100436, phi_k_st: 0.01704387247965734, phi_a_st: 0.06312916930667822, phi_a_sw: 0.13198212903094456, dphi_t_st: -0.05051463646030057, dphi_il: -0.04872522166791827, dphi_k_st: 0.007019568777508416, dphi_a_st: 0.009516308846828934, dphi_a_sw: -0.015484285971658608, bias: -0.5325288738313744}
      swing_ankle: {phi_a_sw: -0.04569244280900189, dphi_a_sw: -0.06635606921349635, bias: 0.07685091460815298}
      hip_adduction: {phi_a_st: 0.11810024189342652, dphi_a_st: -0.0521063785899133, phi_roll: -0.01622452804596063, phi_yaw: -0.12188008242029535, phi_add: 0.10491711806285058, dphi_roll: 0.1038345340623841, dphi_yaw: 0.06652622146992498, dphi_add: -0.09816664768257437, bias: 0.17495657345024007}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9846870550110485, inter_leg: 0.9872895772491701, stance_knee: 0.9712709941747086, swing_knee: 0.8255203151107963, stance_ankle: 1.0331595833996494, swing_ankle: 1.0240814921162529, hip_adduction: 0.9941956055759689}
    pd_gains:
      upper_body: {kp: 36.84239216706792, kd: 1.1050115573846402}
      inter_leg: {kp: 28.03134329959203, kd: 0.19745215486894677}
      stance_knee: {kp: 39.66185173665334, kd: 1.3189895856323184}
      swing_knee: {kp: 2.7635679989237847, kd: 0.1001063458710797}
      stance_ankle: {kp: 34.47267971613264, kd: 0.3909373737323388}
      swing_ankle: {kp: 6.68688915224161, kd: 0.454550551160836}
      hip_adduction: {kp: 15.518937895511796, kd: 1.0624028239997791}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05439885832711922, phi_a_st: -0.17218416160243558, dphi_b: -0.0357799470879168, dphi_k_st: 0.05269076786834713, dphi_k_sw: -0.020387815434166057, dphi_a_st: 0.0119895445515986, bias: -0.4463886344185141}
      inter_leg: {phi_t_st: -0.048199198215393674, phi_il: -0.015190647053497161, phi_k_st: 0.07612477166723158, phi_k_sw: -0.1191796795496463, phi_a_st: 0.06642173624384294, dphi_il: -0.17260290555942653, bias: 0.5141561053621798}
      stance_knee: {phi_k_st: 0.005450120109399666, dphi_k_st: 0.059450047915760154, bias: 0.058986284664121445}
      swing_knee: {phi_k_sw: 0.06724671994159838, dphi_k_sw: -0.003246147401929732, bias: -0.13928851493242958}
      stance_ankle: {phi_b: -0.0344666530355155, phi_k_st: 0.0015655934355758901, phi_a_st: 0.029547683239126477, phi_a_sw: 0.0802122856025571, dphi_t_st: -0.014247916835967244, dphi_il: -0.03728293052851386, dphi_k_st: 0.026733401399766946, dphi_a_st: 0.0017529616059961508, dphi_a_sw: -0.006726065502564894, bias: -0.5335313470608634}
      swing_ankle: {phi_a_sw: -0.05697788817015433, dphi_a_sw: -0.06565602053650635, bias: 0.03358342240702915}
      hip_adduction: {phi_a_st: 0.12211542879040863, dphi_a_st: -0.07114626586351541, phi_roll: 0.010647676258718439, phi_yaw: -0.13387596496786838, phi_add: 0.08887630399107584, dphi_roll: 0.12785338674606114, dphi_yaw: 0.0811410793590076, dphi_add: -0.09295356774763128, bias: 0.2057423629242434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93742498780821, inter_leg: 1.0060094385085148, stance_knee: 0.9849801593102838, swing_knee: 0.844500678283857, stance_ankle: 1.0348801135396408, swing_ankle: 1.0071644702829494, hip_adduction: 0.9977199347090593}
    pd_gains:
      upper_body: {kp: 36.8653339458518, kd: 1.1177093160329312}
      inter_leg: {kp: 28.031163973741023, kd: 0.20317550345190338}
      stance_knee: {kp: 39.62735462823741, kd: 1.3107619944152762}
      swing_knee: {kp: 2.774406366588456, kd: 0.09250324442557978}
      stance_ankle: {kp: 34.44786060298162, kd: 0.36891502821532907}
      swing_ankle: {kp: 6.803096321593964, kd: 0.4382649736771883}
      hip_adduction: {kp: 15.529483740237467, kd: 1.0554814491512672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05398543500098001, phi_a_st: -0.18973817869972062, dphi_b: -0.04506760167732072, dphi_k_st: 0.06636725225245405, dphi_k_sw: -0.017207099334539917, dphi_a_st: 0.00011725766093694315, bias: -0.47031842666827384}
      inter_leg: {phi_t_st: -0.03848159395763409, phi_il: 0.00906606403705268, phi_k_st: 0.057597109576811335, phi_k_sw: -0.15323761705581734, phi_a_st: 0.05349834444640795, dphi_il: -0.15917573622969056, bias: 0.46873064849863577}
      stance_knee: {phi_k_st: 0.012679312711741896, dphi_k_st: 0.07888046455254796, bias: 0.07212876585196622}
      swing_knee: {phi_k_sw: 0.08281415336300194, dphi_k_sw: 0.018924653433367026, bias: -0.12277766226290647}
      stance_ankle: {phi_b: -0.028731488554327535, phi_k_st: 0.015470160372021476, phi_a_st: 0.02671060947574454, phi_a_sw: 0.10995079856928508, dphi_t_st: -0.045272546790831064, dphi_il: -0.03537831988501668, dphi_k_st: -0.016513265885561523, dphi_a_st: 0.006348731214972998, dphi_a_sw: -0.0005034911452846975, bias: -0.5335704306622405}
      swing_ankle: {phi_a_sw: -0.060465591870981605, dphi_a_sw: -0.04195931365263639, bias: 0.045298728309958826}
      hip_adduction: {phi_a_st: 0.13160069481116227, dphi_a_st: -0.05202128083468739, phi_roll: -0.002571823429584514, phi_yaw: -0.1256609694746585, phi_add: 0.10381690124846894, dphi_roll: 0.08974427674552127, dphi_yaw: 0.0701429654660039, dphi_add: -0.08299245986079866, bias: 0.19798584282632595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9732512047399833, inter_leg: 0.9843682036926688, stance_knee: 0.9717317755983165, swing_knee: 0.8225242099612061, stance_ankle: 1.0298364323585978, swing_ankle: 1.0268159147686704, hip_adduction: 1.0055952362014386}
    pd_gains:
      upper_body: {kp: 36.84736131850268, kd: 1.1069516126333852}
      inter_leg: {kp: 28.03095489518258, kd: 0.19529601320525003}
      stance_knee: {kp: 39.65665486599791, kd: 1.320775572402906}
      swing_knee: {kp: 2.769705519470254, kd: 0.08893525528177443}
      stance_ankle: {kp: 34.46366298267126, kd: 0.38322505134201423}
      swing_ankle: {kp: 6.701409619187334, kd: 0.4614418262669067}
      hip_adduction: {kp: 15.521141460081687, kd: 1.0639041831024794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05628718991146336, phi_a_st: -0.1670207998979229, dphi_b: -0.039217716697566754, dphi_k_st: 0.04242153515660151, dphi_k_sw: -0.016547188378343607, dphi_a_st: 0.016315560823782757, bias: -0.44807270929387005}
      inter_leg: {phi_t_st: -0.04552319250814348, phi_il: -0.01814647872098526, phi_k_st: 0.0758613219722277, phi_k_sw: -0.1235376857788029, phi_a_st: 0.058960254075169284, dphi_il: -0.1807505932794096, bias: 0.5095909179315781}
      stance_knee: {phi_k_st: 0.005283576738141148, dphi_k_st: 0.07476036758707104, bias: 0.0520752597955397}
      swing_knee: {phi_k_sw: 0.0715563544763211, dphi_k_sw: -0.015739205929565493, bias: -0.14712193197464932}
      stance_ankle: {phi_b: -0.028483262766601975, phi_k_st: 0.011945546474579133, phi_a_st: 0.028218193129698328, phi_a_sw: 0.08471239574630451, dphi_t_st: -0.0034823791626129117, dphi_il: -0.03756753028679759, dphi_k_st: 0.0316338617138864, dphi_a_st: 0.009380361392246921, dphi_a_sw: 0.006123126689283375, bias: -0.5259082469549095}
      swing_ankle: {phi_a_sw: -0.04979957880864462, dphi_a_sw: -0.06869518804433616, bias: 0.033890211394431574}
      hip_adduction: {phi_a_st: 0.12890382714473572, dphi_a_st: -0.07024166389835813, phi_roll: 0.008439363691961627, phi_yaw: -0.12807694926423452, phi_add: 0.08838296653916813, dphi_roll: 0.13112172079076048, dphi_yaw: 0.07787912700096948, dphi_add: -0.10069675019032691, bias: 0.21059827841513146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0019615557350001, inter_leg: 1.058811268931585, stance_knee: 0.9235028972538325, swing_knee: 0.8432692100997109, stance_ankle: 1.0377202493567204, swing_ankle: 1.008310623250405, hip_adduction: 0.9985918988312017}
    pd_gains:
      upper_body: {kp: 36.86066820278357, kd: 1.1085981761920451}
      inter_leg: {kp: 28.06291780157195, kd: 0.20625523313061603}
      stance_knee: {kp: 39.62475053679999, kd: 1.309989501457396}
      swing_knee: {kp: 2.7708449784775637, kd: 0.10893816460428472}
      stance_ankle: {kp: 34.4567917608716, kd: 0.37544623256359844}
      swing_ankle: {kp: 6.771926182170929, kd: 0.4129622729027829}
      hip_adduction: {kp: 15.526907675686145, kd: 1.0474028467346481}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07015088658601604, phi_a_st: -0.18478959900937547, dphi_b: -0.035733163343706006, dphi_k_st: 0.08859009093085839, dphi_k_sw: -0.009243436619642265, dphi_a_st: -0.010057671866313839, bias: -0.46773562415291897}
      inter_leg: {phi_t_st: -0.048172376458670535, phi_il: -0.015657956942748283, phi_k_st: 0.04864204750877021, phi_k_sw: -0.15833412832175056, phi_a_st: 0.03163021509890751, dphi_il: -0.1680838802624389, bias: 0.49212537066698187}
      stance_knee: {phi_k_st: 0.0020142567592068587, dphi_k_st: 0.08265763068325371, bias: 0.07570284599946808}
      swing_knee: {phi_k_sw: 0.08076152714144645, dphi_k_sw: -0.05397375752957778, bias: -0.13836095306102916}
      stance_ankle: {phi_b: -0.032379013656479515, phi_k_st: 0.006230880320347657, phi_a_st: 0.03154181826687665, phi_a_sw: 0.10491528495134564, dphi_t_st: -0.050446550766963236, dphi_il: -0.029747157071691465, dphi_k_st: 0.02310370497909385, dphi_a_st: -0.0010259911485428295, dphi_a_sw: 0.006485010118408966, bias: -0.5317894954609326}
      swing_ankle: {phi_a_sw: -0.05366016458781041, dphi_a_sw: -0.04233469270108343, bias: 0.040251662812766646}
      hip_adduction: {phi_a_st: 0.13403537267129303, dphi_a_st: -0.03447492058831463, phi_roll: 0.0025631998208621603, phi_yaw: -0.10889368643498619, phi_add: 0.11298381611160707, dphi_roll: 0.1285386453525278, dphi_yaw: 0.05094514124584261, dphi_add: -0.07048086953493835, bias: 0.19730498092889637}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0021456217399132, inter_leg: 0.9970127000544121, stance_knee: 0.9378054262340397, swing_knee: 0.8490195378891137, stance_ankle: 1.0167951153304229, swing_ankle: 1.0242120815158666, hip_adduction: 1.0038586584465183}
    pd_gains:
      upper_body: {kp: 36.8482852934332, kd: 1.1087038597245114}
      inter_leg: {kp: 28.03503662280681, kd: 0.210617168466967}
      stance_knee: {kp: 39.65566207834423, kd: 1.3094831937284037}
      swing_knee: {kp: 2.761765172070019, kd: 0.11202111434448146}
      stance_ankle: {kp: 34.468513535606, kd: 0.3835873027130783}
      swing_ankle: {kp: 6.695277155657352, kd: 0.4311627639072199}
      hip_adduction: {kp: 15.51998118511055, kd: 1.060746135203187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057292337797208125, phi_a_st: -0.18434923352184782, dphi_b: -0.02632044670755187, dphi_k_st: 0.07828671262757488, dphi_k_sw: -0.010037891439852335, dphi_a_st: 0.0034436230066283097, bias: -0.4668638647238705}
      inter_leg: {phi_t_st: -0.05072419159675718, phi_il: -0.008093362642937729, phi_k_st: 0.07546561008767279, phi_k_sw: -0.15005383017436394, phi_a_st: 0.05460141612030467, dphi_il: -0.1746174251306625, bias: 0.48281108598701833}
      stance_knee: {phi_k_st: -0.00678371865710257, dphi_k_st: 0.0577187163804173, bias: 0.0618634856190849}
      swing_knee: {phi_k_sw: 0.09693401744128478, dphi_k_sw: -0.016788260271676906, bias: -0.12570314105212207}
      stance_ankle: {phi_b: -0.0337698775371436, phi_k_st: 0.015681566438975086, phi_a_st: 0.023613766161778797, phi_a_sw: 0.097027521168035, dphi_t_st: -0.05363671360156788, dphi_il: -0.05473320087096246, dphi_k_st: 0.025372507798339904, dphi_a_st: 0.01247261434324925, dphi_a_sw: -0.004064773827472868, bias: -0.5176553622561357}
      swing_ankle: {phi_a_sw: -0.05798171180854112, dphi_a_sw: -0.031845286787072706, bias: 0.03284142977078687}
      hip_adduction: {phi_a_st: 0.13550944017409833, dphi_a_st: -0.04572355406979754, phi_roll: -0.0036653076368750293, phi_yaw: -0.1325651968674274, phi_add: 0.09668956034551834, dphi_roll: 0.11169332699149187, dphi_yaw: 0.0697231541629273, dphi_add: -0.10142388706230202, bias: 0.2145084507323176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277255977312905, inter_leg: 1.0102698796303473, stance_knee: 0.9904473134578444, swing_knee: 0.8576094167627104, stance_ankle: 1.0228340567757728, swing_ankle: 1.0266841718428505, hip_adduction: 0.9975253117851939}
    pd_gains:
      upper_body: {kp: 36.87644067825992, kd: 1.1294298407910883}
      inter_leg: {kp: 28.040085761209642, kd: 0.1893648901460285}
      stance_knee: {kp: 39.632525287793385, kd: 1.2979271801631922}
      swing_knee: {kp: 2.769782880017756, kd: 0.10196404320849582}
      stance_ankle: {kp: 34.464583452469995, kd: 0.39254749140064094}
      swing_ankle: {kp: 6.781944487541653, kd: 0.45634064092674}
      hip_adduction: {kp: 15.528741935602756, kd: 1.0187047394812012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06676430872888678, phi_a_st: -0.16866209201407376, dphi_b: -0.03709116248079249, dphi_k_st: 0.06751879866216647, dphi_k_sw: -0.008671876514421573, dphi_a_st: -0.016000331148318978, bias: -0.4546693062956354}
      inter_leg: {phi_t_st: -0.060440494051806, phi_il: -0.010226043082045257, phi_k_st: 0.0388142315715664, phi_k_sw: -0.15565638192003795, phi_a_st: 0.06159335756600189, dphi_il: -0.1651609193808543, bias: 0.502709701037162}
      stance_knee: {phi_k_st: 0.024305659482514202, dphi_k_st: 0.049311598145268386, bias: 0.06689709148548867}
      swing_knee: {phi_k_sw: 0.0983153167176747, dphi_k_sw: -0.04038420957573737, bias: -0.14081889543286652}
      stance_ankle: {phi_b: -0.03581539592030568, phi_k_st: 0.0190838493675866, phi_a_st: 0.01996539022920457, phi_a_sw: 0.10122208582360649, dphi_t_st: -0.048786877314572215, dphi_il: -0.045144216761846476, dphi_k_st: -0.0037927053886405966, dphi_a_st: 0.03874399389402705, dphi_a_sw: 0.00474993789397283, bias: -0.5173809081419553}
      swing_ankle: {phi_a_sw: -0.0492621188981796, dphi_a_sw: -0.06597098001739687, bias: 0.06126323870759148}
      hip_adduction: {phi_a_st: 0.15609324858681475, dphi_a_st: -0.060909182075270185, phi_roll: -0.00991238606402302, phi_yaw: -0.10857189146346322, phi_add: 0.08745731717889012, dphi_roll: 0.12290283377601463, dphi_yaw: 0.06205646314924361, dphi_add: -0.10126256505028773, bias: 0.20155765957972782}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273270239745495, inter_leg: 1.0077511882078554, stance_knee: 0.998385553864358, swing_knee: 0.8412089308031807, stance_ankle: 1.050279581791859, swing_ankle: 1.027037036667508, hip_adduction: 1.013148222517537}
    pd_gains:
      upper_body: {kp: 36.86529342925779, kd: 1.1171179469025423}
      inter_leg: {kp: 28.0420313298283, kd: 0.21755170477168884}
      stance_knee: {kp: 39.63179839135459, kd: 1.3187797740619693}
      swing_knee: {kp: 2.7747591466631354, kd: 0.10739198100451373}
      stance_ankle: {kp: 34.476608921859096, kd: 0.3704640289988213}
      swing_ankle: {kp: 6.763810789653132, kd: 0.43248940558740123}
      hip_adduction: {kp: 15.527093412516917, kd: 1.0730768473706256}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05882987890242231, phi_a_st: -0.18106513392261367, dphi_b: -0.03519130264144041, dphi_k_st: 0.08391806393433962, dphi_k_sw: -0.01329569889768993, dphi_a_st: -0.005112144518382289, bias: -0.46028951446026367}
      inter_leg: {phi_t_st: -0.03616090413079659, phi_il: -0.007139987720548034, phi_k_st: 0.05312861964142003, phi_k_sw: -0.14768746053033444, phi_a_st: 0.06803194213470272, dphi_il: -0.14889577069374485, bias: 0.490194759129049}
      stance_knee: {phi_k_st: 0.014032469815218154, dphi_k_st: 0.059139314621797286, bias: 0.06765715162256208}
      swing_knee: {phi_k_sw: 0.0954288661368972, dphi_k_sw: -0.02642115399135186, bias: -0.13574649453736978}
      stance_ankle: {phi_b: -0.0354305161593118, phi_k_st: 0.022443918123626276, phi_a_st: 0.03569065462403933, phi_a_sw: 0.1260880070548481, dphi_t_st: -0.05688452721004121, dphi_il: -0.044823299230496605, dphi_k_st: 0.030765132432519354, dphi_a_st: 0.006661706855704608, dphi_a_sw: -0.005925813513744603, bias: -0.5492726452118106}
      swing_ankle: {phi_a_sw: -0.04007890763265594, dphi_a_sw: -0.03841447894514896, bias: 0.03078804830259181}
      hip_adduction: {phi_a_st: 0.1338224870824305, dphi_a_st: -0.04260775228261994, phi_roll: -0.026848202978629408, phi_yaw: -0.12163349397313544, phi_add: 0.08196076823327464, dphi_roll: 0.11010125289897484, dphi_yaw: 0.07782219564501801, dphi_add: -0.1018674702287207, bias: 0.16123912927063608}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206893528882987, inter_leg: 1.0360051602471234, stance_knee: 1.0167874957479155, swing_knee: 0.8438895356034947, stance_ankle: 1.0291964991480458, swing_ankle: 0.9852467794971813, hip_adduction: 0.9944700485097782}
    pd_gains:
      upper_body: {kp: 36.84955263929535, kd: 1.1112926196676216}
      inter_leg: {kp: 28.047270992852013, kd: 0.2214006645638466}
      stance_knee: {kp: 39.625882453993114, kd: 1.3301286848920466}
      swing_knee: {kp: 2.7783338016455517, kd: 0.09899420313680214}
      stance_ankle: {kp: 34.46069371591952, kd: 0.3493993491716355}
      swing_ankle: {kp: 6.771798445491846, kd: 0.43272168370741915}
      hip_adduction: {kp: 15.522157953297299, kd: 1.07612449037522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05540489064800088, phi_a_st: -0.18618239930049077, dphi_b: -0.03693576448138679, dphi_k_st: 0.0920678450873825, dphi_k_sw: -0.012321943439561512, dphi_a_st: -0.01989697364613542, bias: -0.4582157416908546}
      inter_leg: {phi_t_st: -0.05297433636204259, phi_il: -0.022104872712653788, phi_k_st: 0.059597799902554684, phi_k_sw: -0.1494073498231006, phi_a_st: 0.05235184943907115, dphi_il: -0.13527762460419923, bias: 0.5063602752673237}
      stance_knee: {phi_k_st: -0.004031992160089723, dphi_k_st: 0.041216746950831495, bias: 0.07216021617750935}
      swing_knee: {phi_k_sw: 0.08905504328566397, dphi_k_sw: -0.035719741455737024, bias: -0.12485647737328846}
      stance_ankle: {phi_b: -0.046763343386685946, phi_k_st: 0.01632158072009407, phi_a_st: 0.017966930213283543, phi_a_sw: 0.11484114455030693, dphi_t_st: -0.06206345580570403, dphi_il: -0.05111906890690616, dphi_k_st: -0.0013265678427164859, dphi_a_st: 0.03893690240580837, dphi_a_sw: 0.008273908430966474, bias: -0.5453925327340153}
      swing_ankle: {phi_a_sw: -0.026902149600625272, dphi_a_sw: -0.07429819291547347, bias: 0.06791774631118536}
      hip_adduction: {phi_a_st: 0.1605738175636844, dphi_a_st: -0.036794061477055495, phi_roll: -0.006377127099131288, phi_yaw: -0.13278870051792957, phi_add: 0.10875431583929329, dphi_roll: 0.11418474941295854, dphi_yaw: 0.07441304277372263, dphi_add: -0.07615823742172304, bias: 0.2101138418768169}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.003383920030095, inter_leg: 1.0359540394125757, stance_knee: 0.9346006325573174, swing_knee: 0.8509567020909904, stance_ankle: 1.0317397628023965, swing_ankle: 1.0278197365483184, hip_adduction: 1.0107409067584159}
    pd_gains:
      upper_body: {kp: 36.850338221721145, kd: 1.1034083314497647}
      inter_leg: {kp: 28.03924486144492, kd: 0.21245028093598395}
      stance_knee: {kp: 39.63504104798598, kd: 1.3195866244818049}
      swing_knee: {kp: 2.7628349214158723, kd: 0.10643811605205296}
      stance_ankle: {kp: 34.466406212262356, kd: 0.36543542761972014}
      swing_ankle: {kp: 6.779325042232185, kd: 0.42397475657517336}
      hip_adduction: {kp: 15.539172484047352, kd: 1.0462776382385903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06691608696125059, phi_a_st: -0.1932660037097041, dphi_b: -0.05013314950376201, dphi_k_st: 0.08172714517433426, dphi_k_sw: -0.021330633641530483, dphi_a_st: 0.0016913802668181844, bias: -0.4682317863820741}
      inter_leg: {phi_t_st: -0.05384797820498497, phi_il: -0.009474619110601152, phi_k_st: 0.07324471976500209, phi_k_sw: -0.14661322588278197, phi_a_st: 0.04947207886738424, dphi_il: -0.18093947898318707, bias: 0.48232299162732306}
      stance_knee: {phi_k_st: -0.006778276088311015, dphi_k_st: 0.08443211054837911, bias: 0.06051644751221577}
      swing_knee: {phi_k_sw: 0.0856784089644396, dphi_k_sw: -0.010650484050919057, bias: -0.12676479243491942}
      stance_ankle: {phi_b: -0.04022169139327178, phi_k_st: 0.01671810493221809, phi_a_st: 0.026360270156984125, phi_a_sw: 0.10063923864322218, dphi_t_st: -0.045922894963242644, dphi_il: -0.053601123946187545, dphi_k_st: 0.0219897665939878, dphi_a_st: 0.012604639570941, dphi_a_sw: 0.013135709403312244, bias: -0.5340195860664059}
      swing_ankle: {phi_a_sw: -0.03924443465632975, dphi_a_sw: -0.028719128881698412, bias: 0.056271942977129716}
      hip_adduction: {phi_a_st: 0.1302975864338703, dphi_a_st: -0.02879884146433989, phi_roll: -0.00664346015093625, phi_yaw: -0.14083653717949196, phi_add: 0.11444453922865422, dphi_roll: 0.11801931733862352, dphi_yaw: 0.07964019145165813, dphi_add: -0.08169607888606932, bias: 0.18937542187319445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243625908605198, inter_leg: 1.0177496082242188, stance_knee: 0.9854357071367404, swing_knee: 0.8417596189502964, stance_ankle: 1.0312867965037178, swing_ankle: 1.0026776119891587, hip_adduction: 1.0062806696103859}
    pd_gains:
      upper_body: {kp: 36.857952168803784, kd: 1.1202933566478772}
      inter_leg: {kp: 28.04210039615056, kd: 0.2000237752527388}
      stance_knee: {kp: 39.641622818334596, kd: 1.3238815154630483}
      swing_knee: {kp: 2.7661937193352237, kd: 0.10412382531064868}
      stance_ankle: {kp: 34.474511916410364, kd: 0.3849477591199687}
      swing_ankle: {kp: 6.786897038835543, kd: 0.4365172732782484}
      hip_adduction: {kp: 15.527960017485269, kd: 1.0330672798355414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053889619308218166, phi_a_st: -0.1992427486790539, dphi_b: -0.03557267644261286, dphi_k_st: 0.07988464882095711, dphi_k_sw: -0.012970146492043307, dphi_a_st: -0.014522911574557724, bias: -0.4636028050568286}
      inter_leg: {phi_t_st: -0.04309063966349558, phi_il: -0.011081023009219412, phi_k_st: 0.04846343584829926, phi_k_sw: -0.16528923491377773, phi_a_st: 0.05476150408985464, dphi_il: -0.14411085861448883, bias: 0.5073995747172783}
      stance_knee: {phi_k_st: 0.011346843378138186, dphi_k_st: 0.04382819353601729, bias: 0.06039772896504694}
      swing_knee: {phi_k_sw: 0.09938245384072675, dphi_k_sw: -0.02021366106117728, bias: -0.14077629824310608}
      stance_ankle: {phi_b: -0.032346821518063666, phi_k_st: 0.0101957224644132, phi_a_st: 0.020349986621832235, phi_a_sw: 0.09696530988868005, dphi_t_st: -0.07372434201075981, dphi_il: -0.0377299867707942, dphi_k_st: 0.006827897525083432, dphi_a_st: -0.0058524043731298415, dphi_a_sw: 0.011472791719419138, bias: -0.5383744606941954}
      swing_ankle: {phi_a_sw: -0.048853372070498696, dphi_a_sw: -0.060142233565403665, bias: 0.0653890586547388}
      hip_adduction: {phi_a_st: 0.16060909669361276, dphi_a_st: -0.04159896992049762, phi_roll: -0.017093727342499553, phi_yaw: -0.11559536007455824, phi_add: 0.11297481508615201, dphi_roll: 0.10785043811676834, dphi_yaw: 0.08598264404944718, dphi_add: -0.11087169772607419, bias: 0.2092167982524282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263505737018507, inter_leg: 1.0048894252067313, stance_knee: 0.9967951338280284, swing_knee: 0.8438003617703452, stance_ankle: 1.0183639451670596, swing_ankle: 1.0169786844180757, hip_adduction: 1.0112792917168485}
    pd_gains:
      upper_body: {kp: 36.85713861947079, kd: 1.109024583284588}
      inter_leg: {kp: 28.04770593690931, kd: 0.1968342558922455}
      stance_knee: {kp: 39.630905060027864, kd: 1.3141293158953267}
      swing_knee: {kp: 2.7377944885479546, kd: 0.10977303752048238}
      stance_ankle: {kp: 34.468314146246115, kd: 0.37911823488134916}
      swing_ankle: {kp: 6.7960673793069315, kd: 0.4445957160985406}
      hip_adduction: {kp: 15.534728630368113, kd: 1.0389748583674092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06060331606026259, phi_a_st: -0.17710180821659863, dphi_b: -0.03447235622055937, dphi_k_st: 0.06513959983491185, dphi_k_sw: -0.015799409930809253, dphi_a_st: -0.01041254696571794, bias: -0.46347873552805785}
      inter_leg: {phi_t_st: -0.03082429735952487, phi_il: 0.01051823913006715, phi_k_st: 0.060871861720338816, phi_k_sw: -0.14984152632329018, phi_a_st: 0.0750382773739009, dphi_il: -0.15149787227227463, bias: 0.49579101782504303}
      stance_knee: {phi_k_st: 0.019074904948826375, dphi_k_st: 0.044587633815296845, bias: 0.0743924193292295}
      swing_knee: {phi_k_sw: 0.08409831556889069, dphi_k_sw: -0.02728836166350968, bias: -0.14023136508769624}
      stance_ankle: {phi_b: -0.04272517834901858, phi_k_st: -0.006994457679137728, phi_a_st: 0.024271493342495627, phi_a_sw: 0.10750073423413957, dphi_t_st: -0.061855803247431604, dphi_il: -0.030375293700729947, dphi_k_st: -0.006615342879346475, dphi_a_st: 0.017638299123792393, dphi_a_sw: 0.01621568518973586, bias: -0.5374569661946756}
      swing_ankle: {phi_a_sw: -0.06242557950900885, dphi_a_sw: -0.05424292947584093, bias: 0.06390173618477853}
      hip_adduction: {phi_a_st: 0.14200791398019783, dphi_a_st: -0.05185154071560996, phi_roll: -0.00939660703619934, phi_yaw: -0.11257121231348224, phi_add: 0.0959446052402924, dphi_roll: 0.09656514485823596, dphi_yaw: 0.06089908118714634, dphi_add: -0.07674898937239265, bias: 0.20112076699818998}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372984249480356, inter_leg: 0.9922303563448692, stance_knee: 0.9754349289026254, swing_knee: 0.8367578670735965, stance_ankle: 1.028402028980372, swing_ankle: 0.9853596919095926, hip_adduction: 1.0004576635913727}
    pd_gains:
      upper_body: {kp: 36.8616921604361, kd: 1.1093342164382358}
      inter_leg: {kp: 28.026482745518475, kd: 0.18245558330285405}
      stance_knee: {kp: 39.64870081249768, kd: 1.3198434064800155}
      swing_knee: {kp: 2.754966047622177, kd: 0.10022249346559586}
      stance_ankle: {kp: 34.458876076369485, kd: 0.38282870321973406}
      swing_ankle: {kp: 6.705767828580797, kd: 0.44440955062811377}
      hip_adduction: {kp: 15.524807746237533, kd: 1.0731227524960887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053826557294003825, phi_a_st: -0.187654548205172, dphi_b: -0.0344627136077862, dphi_k_st: 0.08506869510562058, dphi_k_sw: -0.011130584152759068, dphi_a_st: -0.01800204007979531, bias: -0.4577519632865895}
      inter_leg: {phi_t_st: -0.021285520834157582, phi_il: -0.010534711788538651, phi_k_st: 0.06695839873044668, phi_k_sw: -0.1491812491199716, phi_a_st: 0.06362007568053336, dphi_il: -0.19527574191795494, bias: 0.5068100669679473}
      stance_knee: {phi_k_st: -0.006837988172961897, dphi_k_st: 0.07054910497203663, bias: 0.07738018366239513}
      swing_knee: {phi_k_sw: 0.10924048188228577, dphi_k_sw: -0.04175952050761757, bias: -0.14222015736492918}
      stance_ankle: {phi_b: -0.04438872483954739, phi_k_st: 0.01483503781185941, phi_a_st: 0.028584036511155413, phi_a_sw: 0.11453541395848513, dphi_t_st: -0.021323613773484167, dphi_il: -0.01898461660084444, dphi_k_st: 0.025962533980378608, dphi_a_st: 0.008739598685788387, dphi_a_sw: 0.00241097993930823, bias: -0.5519204396490358}
      swing_ankle: {phi_a_sw: -0.038652795602419084, dphi_a_sw: -0.041421576906600255, bias: 0.030912736519883292}
      hip_adduction: {phi_a_st: 0.1244926817826538, dphi_a_st: -0.0291177071350049, phi_roll: 0.005396049070713742, phi_yaw: -0.12897394969468845, phi_add: 0.08759407416773131, dphi_roll: 0.12185340100583891, dphi_yaw: 0.06322038264752408, dphi_add: -0.09285509137959999, bias: 0.17050975022823012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9077806235186229, inter_leg: 1.0350840394669925, stance_knee: 0.9876106007488973, swing_knee: 0.8498272509264081, stance_ankle: 1.0384770387325164, swing_ankle: 1.0136759497158299, hip_adduction: 0.9962402957271492}
    pd_gains:
      upper_body: {kp: 36.8627856504625, kd: 1.1199629741969657}
      inter_leg: {kp: 28.04276978311347, kd: 0.19783898963228191}
      stance_knee: {kp: 39.639393497420485, kd: 1.3181567435713673}
      swing_knee: {kp: 2.7683869833398624, kd: 0.11296876668516075}
      stance_ankle: {kp: 34.449378189103044, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.768947972513, kd: 0.42229515997010253}
      hip_adduction: {kp: 15.51026373516213, kd: 1.0346429893303708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0578345134950281, phi_a_st: -0.1641094594781041, dphi_b: -0.04211430285314914, dphi_k_st: 0.08724734668711356, dphi_k_sw: -0.013989133883874304, dphi_a_st: -0.006357178244169209, bias: -0.46003029935728174}
      inter_leg: {phi_t_st: -0.04607236268371971, phi_il: 0.005807416133252888, phi_k_st: 0.04843485913262828, phi_k_sw: -0.15155403207625553, phi_a_st: 0.053865792616050144, dphi_il: -0.15806836663868168, bias: 0.4905594601958958}
      stance_knee: {phi_k_st: 0.024075727948978023, dphi_k_st: 0.08462104293782943, bias: 0.06086366057436643}
      swing_knee: {phi_k_sw: 0.08190738528311142, dphi_k_sw: 0.01194649671673998, bias: -0.13403732279468206}
      stance_ankle: {phi_b: -0.0531939673531219, phi_k_st: -0.004828373557506468, phi_a_st: 0.024027147470005703, phi_a_sw: 0.10829363489602015, dphi_t_st: -0.04359049802048387, dphi_il: -0.022061088883015483, dphi_k_st: 0.0037367700584596875, dphi_a_st: 0.011483950342479234, dphi_a_sw: 0.016644549527716195, bias: -0.5471194885552886}
      swing_ankle: {phi_a_sw: -0.04670734588985883, dphi_a_sw: -0.06895547141593475, bias: 0.056738230017483036}
      hip_adduction: {phi_a_st: 0.13127707012073622, dphi_a_st: -0.01767211626477945, phi_roll: 0.06609703573159642, phi_yaw: -0.1349482868037067, phi_add: 0.10724090878181455, dphi_roll: 0.09222619282214528, dphi_yaw: 0.07709005592940245, dphi_add: -0.09248153228702627, bias: 0.1721668608608157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234960312788576, inter_leg: 0.9975209545265369, stance_knee: 0.9427008640902613, swing_knee: 0.8514455148220935, stance_ankle: 1.051392279691635, swing_ankle: 1.0106701170524117, hip_adduction: 1.0091253731405687}
    pd_gains:
      upper_body: {kp: 36.856130799255936, kd: 1.11728351812746}
      inter_leg: {kp: 28.034331782675018, kd: 0.21671240591928112}
      stance_knee: {kp: 39.63012129087377, kd: 1.3266334810278384}
      swing_knee: {kp: 2.7669179193349427, kd: 0.10180744982536397}
      stance_ankle: {kp: 34.46501625798058, kd: 0.34696072376430503}
      swing_ankle: {kp: 6.7933779533329535, kd: 0.42581591770818966}
      hip_adduction: {kp: 15.537097020976859, kd: 1.08014665825426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049475296336620164, phi_a_st: -0.18524603781829485, dphi_b: -0.041294187700796264, dphi_k_st: 0.07794763760060074, dphi_k_sw: -0.013020057917102307, dphi_a_st: -0.007982660880822645, bias: -0.4619595240198374}
      inter_leg: {phi_t_st: -0.04760522904162526, phi_il: -0.0029937373085040316, phi_k_st: 0.05318670536452394, phi_k_sw: -0.14372292798752775, phi_a_st: 0.06300520578689012, dphi_il: -0.12642892052164598, bias: 0.4929388074217247}
      stance_knee: {phi_k_st: 0.017718552976659592, dphi_k_st: 0.03962833229355652, bias: 0.05870687347325524}
      swing_knee: {phi_k_sw: 0.09179448900481381, dphi_k_sw: -0.02233963713113799, bias: -0.13819270908514267}
      stance_ankle: {phi_b: -0.028530202551221538, phi_k_st: 0.011913427553200174, phi_a_st: 0.06738250130361365, phi_a_sw: 0.12562993275512924, dphi_t_st: -0.05284268000643917, dphi_il: -0.025341480650839802, dphi_k_st: -0.009136318747685827, dphi_a_st: 0.011937193762639513, dphi_a_sw: 0.012568571427233777, bias: -0.5302498514977159}
      swing_ankle: {phi_a_sw: -0.039412255688903206, dphi_a_sw: -0.06448522469006117, bias: 0.06922340288621746}
      hip_adduction: {phi_a_st: 0.16276823918118083, dphi_a_st: -0.045209473122866044, phi_roll: -0.022030527152153288, phi_yaw: -0.12211886090911514, phi_add: 0.10786970259693598, dphi_roll: 0.10704982674369615, dphi_yaw: 0.06976917118571331, dphi_add: -0.09661122436624481, bias: 0.17167480997766374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0037276004196598, inter_leg: 1.0379643864645822, stance_knee: 0.924452838973469, swing_knee: 0.8495149059654366, stance_ankle: 1.0451731941025424, swing_ankle: 1.0202881273907227, hip_adduction: 1.0138542310991763}
    pd_gains:
      upper_body: {kp: 36.86891896476099, kd: 1.1022173819759509}
      inter_leg: {kp: 28.038456568616688, kd: 0.20818039997324625}
      stance_knee: {kp: 39.64299584429394, kd: 1.324693026376163}
      swing_knee: {kp: 2.769660688513383, kd: 0.11040761465921824}
      stance_ankle: {kp: 34.46539380167382, kd: 0.36427944488714525}
      swing_ankle: {kp: 6.773818728007738, kd: 0.4361764305194622}
      hip_adduction: {kp: 15.530218423226156, kd: 1.0430012458100726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.1876225008237057, dphi_b: -0.054616104901553685, dphi_k_st: 0.08025665633672134, dphi_k_sw: -0.01566998700207719, dphi_a_st: -0.004012469808590919, bias: -0.45950313402457593}
      inter_leg: {phi_t_st: -0.049336679778473586, phi_il: -0.002875717732723258, phi_k_st: 0.05006403050620608, phi_k_sw: -0.14815064830129163, phi_a_st: 0.05465453035540155, dphi_il: -0.15480970193025057, bias: 0.4912378550824255}
      stance_knee: {phi_k_st: 0.0017402158635831117, dphi_k_st: 0.06006230911103457, bias: 0.06821489607685828}
      swing_knee: {phi_k_sw: 0.09134342352276206, dphi_k_sw: -0.028195974007234892, bias: -0.13935551562799203}
      stance_ankle: {phi_b: -0.03449291487584899, phi_k_st: 0.012929572592035494, phi_a_st: 0.025142963647114117, phi_a_sw: 0.12027840850076778, dphi_t_st: -0.05781578907345245, dphi_il: -0.03930036805966276, dphi_k_st: 0.030061840332176612, dphi_a_st: 0.011826246190328212, dphi_a_sw: -0.002542290558996926, bias: -0.5348652398096917}
      swing_ankle: {phi_a_sw: -0.06663157788491325, dphi_a_sw: -0.03438973966425464, bias: 0.03746404757343276}
      hip_adduction: {phi_a_st: 0.13075146607416172, dphi_a_st: -0.03489783626491538, phi_roll: 0.0030757531102303306, phi_yaw: -0.13099544361788, phi_add: 0.08786713651929345, dphi_roll: 0.12097778534078184, dphi_yaw: 0.07685886611540267, dphi_add: -0.09432272649272816, bias: 0.1889847255443769}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9922687060858147, inter_leg: 0.9971028936317892, stance_knee: 0.9938491047431359, swing_knee: 0.856633927463874, stance_ankle: 1.0189804249597056, swing_ankle: 1.0203559222770942, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.87078043862768, kd: 1.1206857648246025}
      inter_leg: {kp: 28.104896520095494, kd: 0.17049777264466534}
      stance_knee: {kp: 39.63402934296423, kd: 1.3250669966027906}
      swing_knee: {kp: 2.7645787576354524, kd: 0.07015478721536457}
      stance_ankle: {kp: 34.47057113311796, kd: 0.3853191803517165}
      swing_ankle: {kp: 6.81180392403595, kd: 0.45238513530842944}
      hip_adduction: {kp: 15.535442542869239, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04754733966284929, phi_a_st: -0.194101813369522, dphi_b: -0.034112401175809236, dphi_k_st: 0.07743223729271348, dphi_k_sw: -0.013008106500477516, dphi_a_st: 0.0011001503948713668, bias: -0.420984929899643}
      inter_leg: {phi_t_st: -0.02901710860241949, phi_il: -0.02374030274891864, phi_k_st: 0.07198066683470929, phi_k_sw: -0.15142499111073246, phi_a_st: 0.05534714555769299, dphi_il: -0.1884146800856283, bias: 0.512661758678583}
      stance_knee: {phi_k_st: 0.006322442213061812, dphi_k_st: 0.062490642299507876, bias: 0.06563024645047419}
      swing_knee: {phi_k_sw: 0.10404784481894723, dphi_k_sw: -0.027050911614212584, bias: -0.1402388968525843}
      stance_ankle: {phi_b: -0.040245701760418355, phi_k_st: 0.01876928882838505, phi_a_st: 0.02684776705573851, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.024229397734534728, dphi_il: -0.04134507301338508, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.017441757501389394, dphi_a_sw: -0.011581866788661835, bias: -0.522260822945431}
      swing_ankle: {phi_a_sw: -0.019120495754005557, dphi_a_sw: -0.06659793426990726, bias: 0.050796975007331976}
      hip_adduction: {phi_a_st: 0.11886500719611846, dphi_a_st: -0.04463875156340324, phi_roll: -0.016067945841269755, phi_yaw: -0.12211227481490644, phi_add: 0.09439987386866655, dphi_roll: 0.12025153199034153, dphi_yaw: 0.08932993173104194, dphi_add: -0.09162664491212007, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0032643197230804, inter_leg: 1.0443273983024701, stance_knee: 0.9256857953682466, swing_knee: 0.8590579766722942, stance_ankle: 1.0225535610446748, swing_ankle: 1.0168754988999877, hip_adduction: 0.9948981637798143}
    pd_gains:
      upper_body: {kp: 36.860364648065534, kd: 1.0997884860046472}
      inter_leg: {kp: 28.052291092070245, kd: 0.20391900503100868}
      stance_knee: {kp: 39.6428446651738, kd: 1.31317258358977}
      swing_knee: {kp: 2.7766505253793485, kd: 0.11994377854031371}
      stance_ankle: {kp: 34.467598080472854, kd: 0.36176863191802777}
      swing_ankle: {kp: 6.770444903296711, kd: 0.4279398024985048}
      hip_adduction: {kp: 15.529808983179139, kd: 1.0353544375393655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061133079480677, phi_a_st: -0.19085720919193186, dphi_b: -0.052399477750994614, dphi_k_st: 0.08096102714079807, dphi_k_sw: -0.02843847845272613, dphi_a_st: -0.007667339839651347, bias: -0.44138436290993843}
      inter_leg: {phi_t_st: -0.04213448069458752, phi_il: -0.0061882669291016025, phi_k_st: 0.05412718859667912, phi_k_sw: -0.15633418346940245, phi_a_st: 0.058783588448400016, dphi_il: -0.15034714452733172, bias: 0.49061528295186446}
      stance_knee: {phi_k_st: -0.008853615389741765, dphi_k_st: 0.07969695891339522, bias: 0.06033781105649573}
      swing_knee: {phi_k_sw: 0.08506838959915666, dphi_k_sw: -0.031674260071315234, bias: -0.13083961954859993}
      stance_ankle: {phi_b: -0.06299642939985345, phi_k_st: 0.011606611602557129, phi_a_st: 0.025811226882442757, phi_a_sw: 0.10091878325278891, dphi_t_st: -0.0573564056401893, dphi_il: -0.0404211271341104, dphi_k_st: 0.030487401729393494, dphi_a_st: 0.008853772947244327, dphi_a_sw: 0.018459042797473603, bias: -0.5356370002469673}
      swing_ankle: {phi_a_sw: -0.06717131607185628, dphi_a_sw: -0.024293246742564313, bias: 0.05249077421072862}
      hip_adduction: {phi_a_st: 0.1270861289435878, dphi_a_st: -0.027040115063312803, phi_roll: 0.008841864787363485, phi_yaw: -0.1339843917632597, phi_add: 0.11911487157180713, dphi_roll: 0.11792436490805733, dphi_yaw: 0.08202932270650805, dphi_add: -0.08539700473739147, bias: 0.18119204871046102}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0079603617218982, inter_leg: 1.0120755834578001, stance_knee: 0.984746785960433, swing_knee: 0.8572436459192104, stance_ankle: 1.051000025860197, swing_ankle: 1.0043292583565935, hip_adduction: 1.0178222403879185}
    pd_gains:
      upper_body: {kp: 36.872822638710126, kd: 1.1171803866825807}
      inter_leg: {kp: 28.04286914874438, kd: 0.2088967178559381}
      stance_knee: {kp: 39.63259774411041, kd: 1.2944057136374871}
      swing_knee: {kp: 2.773919345682109, kd: 0.10626443206865854}
      stance_ankle: {kp: 34.473147295841244, kd: 0.4404649716295398}
      swing_ankle: {kp: 6.8138210222335855, kd: 0.4412436052989754}
      hip_adduction: {kp: 15.53189518614034, kd: 1.0694498390911182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06063373040817375, phi_a_st: -0.1930146008238557, dphi_b: -0.03448151834790656, dphi_k_st: 0.09135919329616567, dphi_k_sw: -0.014511871180326956, dphi_a_st: -0.022413191204964246, bias: -0.4607941545608584}
      inter_leg: {phi_t_st: -0.028536638686172334, phi_il: -0.008672623237911143, phi_k_st: 0.05475187380660833, phi_k_sw: -0.14789193645469886, phi_a_st: 0.05648517010655049, dphi_il: -0.12327013664950218, bias: 0.5037930634398273}
      stance_knee: {phi_k_st: -0.0049361263162115325, dphi_k_st: 0.03684979999510227, bias: 0.0702527445120235}
      swing_knee: {phi_k_sw: 0.08069886007579084, dphi_k_sw: -0.031614206618196854, bias: -0.1384571065096002}
      stance_ankle: {phi_b: -0.02208455835916272, phi_k_st: 0.007692349789177583, phi_a_st: 0.06194009912644869, phi_a_sw: 0.12732115968792987, dphi_t_st: -0.06132987045090874, dphi_il: -0.02406044931523152, dphi_k_st: 0.00025269308697780865, dphi_a_st: 0.009985796497839232, dphi_a_sw: 0.010658313798585981, bias: -0.5253945238875376}
      swing_ankle: {phi_a_sw: -0.044997276858291975, dphi_a_sw: -0.05055615985413767, bias: 0.07066778493160222}
      hip_adduction: {phi_a_st: 0.1623696077675432, dphi_a_st: -0.046593959984667935, phi_roll: -3.178937192566014e-06, phi_yaw: -0.1178648623522357, phi_add: 0.10916101009725027, dphi_roll: 0.09144772780169096, dphi_yaw: 0.0828952041334037, dphi_add: -0.08970056224500049, bias: 0.19081574069806517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240505543577735, inter_leg: 1.038067436427292, stance_knee: 0.9349536975865274, swing_knee: 0.8498272509264081, stance_ankle: 1.0307006398272185, swing_ankle: 0.9880445280017699, hip_adduction: 1.0066008773763282}
    pd_gains:
      upper_body: {kp: 36.854191221801116, kd: 1.1068246323204307}
      inter_leg: {kp: 28.03791718940505, kd: 0.21817531256555525}
      stance_knee: {kp: 39.63497367032124, kd: 1.3150528298512971}
      swing_knee: {kp: 2.774565599791574, kd: 0.11296876668516075}
      stance_ankle: {kp: 34.449378189103044, kd: 0.3528303814092741}
      swing_ankle: {kp: 6.798751743086208, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.52344319129629, kd: 1.0788373294979638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0578345134950281, phi_a_st: -0.18500391233191502, dphi_b: -0.04187775130817098, dphi_k_st: 0.08519641419005558, dphi_k_sw: -0.01567794875561909, dphi_a_st: -0.0151932922204444, bias: -0.4610648813462341}
      inter_leg: {phi_t_st: -0.043359255289299674, phi_il: 0.005807416133252888, phi_k_st: 0.0540215472729536, phi_k_sw: -0.15131959011616422, phi_a_st: 0.053865792616050144, dphi_il: -0.14510381806038525, bias: 0.47893712632067337}
      stance_knee: {phi_k_st: 0.024075727948978023, dphi_k_st: 0.04463959040396743, bias: 0.06086366057436643}
      swing_knee: {phi_k_sw: 0.08190738528311142, dphi_k_sw: 0.01194649671673998, bias: -0.1276585130023935}
      stance_ankle: {phi_b: -0.046974435519987943, phi_k_st: 0.010956758943253663, phi_a_st: 0.025520748454175107, phi_a_sw: 0.1115001054553645, dphi_t_st: -0.04359049802048387, dphi_il: -0.04378876944864932, dphi_k_st: 0.020355156459177667, dphi_a_st: 0.011483950342479234, dphi_a_sw: 0.0007640370378506232, bias: -0.526895970032814}
      swing_ankle: {phi_a_sw: -0.05911958317940972, dphi_a_sw: -0.041004851786225885, bias: 0.056738230017483036}
      hip_adduction: {phi_a_st: 0.13234248598665865, dphi_a_st: -0.030667786164513766, phi_roll: -0.0033983399229625486, phi_yaw: -0.1264223424092054, phi_add: 0.10724090878181455, dphi_roll: 0.09222619282214528, dphi_yaw: 0.0706993007863996, dphi_add: -0.08308782068404118, bias: 0.19205416366241262}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9138117062825537, inter_leg: 0.9989461332051588, stance_knee: 0.9879349047177399, swing_knee: 0.8307034167803905, stance_ankle: 1.0370986168581535, swing_ankle: 0.9954219973070294, hip_adduction: 1.001584625776547}
    pd_gains:
      upper_body: {kp: 36.853257901248526, kd: 1.1201258733785058}
      inter_leg: {kp: 28.030083108800902, kd: 0.21277486905360782}
      stance_knee: {kp: 39.621596020057204, kd: 1.2903048157112538}
      swing_knee: {kp: 2.7634202374053647, kd: 0.10473237020485858}
      stance_ankle: {kp: 34.47205724500837, kd: 0.35438993261144175}
      swing_ankle: {kp: 6.789190613384433, kd: 0.42430562066294886}
      hip_adduction: {kp: 15.523916643257515, kd: 1.0876403116708855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06325761110061175, phi_a_st: -0.1915293193347551, dphi_b: -0.04048452473532243, dphi_k_st: 0.08906164383658799, dphi_k_sw: -0.013475368579694452, dphi_a_st: -0.014582622547947673, bias: -0.4590697682426687}
      inter_leg: {phi_t_st: -0.04131800081994673, phi_il: 0.001222195588866987, phi_k_st: 0.04720793834446513, phi_k_sw: -0.14378404085974178, phi_a_st: 0.06513534994907112, dphi_il: -0.1630922329268638, bias: 0.4911335175316031}
      stance_knee: {phi_k_st: 0.02035170593232426, dphi_k_st: 0.03826615360266435, bias: 0.060498516894443695}
      swing_knee: {phi_k_sw: 0.0888111781138903, dphi_k_sw: -0.027715119082694188, bias: -0.1296496961791354}
      stance_ankle: {phi_b: -0.037617037908578774, phi_k_st: 0.016315115034125017, phi_a_st: 0.01057899187623557, phi_a_sw: 0.10105510384092782, dphi_t_st: -0.05073577561807542, dphi_il: -0.023624914817842804, dphi_k_st: -0.006175002226406098, dphi_a_st: -0.014187448093666762, dphi_a_sw: 0.0105086015952254, bias: -0.5505628576489762}
      swing_ankle: {phi_a_sw: -0.03949883746545216, dphi_a_sw: -0.0542624328339622, bias: 0.06927407702690486}
      hip_adduction: {phi_a_st: 0.1622628105083157, dphi_a_st: -0.044598205676142665, phi_roll: -0.013332825778589592, phi_yaw: -0.12394524004461581, phi_add: 0.1067049846249018, dphi_roll: 0.11333760701326659, dphi_yaw: 0.07676151582280881, dphi_add: -0.06995364526994095, bias: 0.20667025151558224}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.987155031278623, inter_leg: 1.040588737430986, stance_knee: 0.9202220209366618, swing_knee: 0.8385528294408375, stance_ankle: 1.0232536006008013, swing_ankle: 1.021103522883925, hip_adduction: 1.0177617016689287}
    pd_gains:
      upper_body: {kp: 36.852930110442244, kd: 1.1096222635217228}
      inter_leg: {kp: 28.049298683813344, kd: 0.20166965868234502}
      stance_knee: {kp: 39.643058954681194, kd: 1.3241476694355512}
      swing_knee: {kp: 2.7737168828423426, kd: 0.06961471770678412}
      stance_ankle: {kp: 34.46919910452957, kd: 0.37314024382200683}
      swing_ankle: {kp: 6.774324377057965, kd: 0.43494122476954067}
      hip_adduction: {kp: 15.523334317713479, kd: 1.0544362474154032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06263810771035695, phi_a_st: -0.17807201772789674, dphi_b: -0.030153628228126006, dphi_k_st: 0.07011538191397898, dphi_k_sw: -0.017013489731332095, dphi_a_st: -0.01227150764041504, bias: -0.45950556250718066}
      inter_leg: {phi_t_st: -0.04445277498632592, phi_il: -0.02180579817792276, phi_k_st: 0.062148532441159164, phi_k_sw: -0.1320287728565753, phi_a_st: 0.06198744807873551, dphi_il: -0.19916539395170485, bias: 0.4918756984606843}
      stance_knee: {phi_k_st: -0.008421885488779193, dphi_k_st: 0.07979485406150728, bias: 0.08355161555991279}
      swing_knee: {phi_k_sw: 0.09590561323998209, dphi_k_sw: -0.01183079206391253, bias: -0.14737298879300437}
      stance_ankle: {phi_b: -0.045764177676552595, phi_k_st: 0.023498971972173543, phi_a_st: 0.02841953202104478, phi_a_sw: 0.10554835702706528, dphi_t_st: -0.021833670846183238, dphi_il: -0.020053218477065284, dphi_k_st: 0.020571709202088374, dphi_a_st: -0.0017949695112836545, dphi_a_sw: 0.007746078981790836, bias: -0.5386502352158197}
      swing_ankle: {phi_a_sw: -0.06197979519851068, dphi_a_sw: -0.06675177683612288, bias: 0.05523054414287262}
      hip_adduction: {phi_a_st: 0.12925517148832275, dphi_a_st: -0.06984622795534765, phi_roll: 0.017839556444980198, phi_yaw: -0.13953304137309083, phi_add: 0.11538635644352405, dphi_roll: 0.12431095667632679, dphi_yaw: 0.07920545222323683, dphi_add: -0.08661511492180354, bias: 0.19155582363396798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9179763893705264, inter_leg: 1.017790820158215, stance_knee: 1.021579874344067, swing_knee: 0.8287118356615731, stance_ankle: 1.034292233747993, swing_ankle: 1.0282336558695626, hip_adduction: 1.0012469776640305}
    pd_gains:
      upper_body: {kp: 36.84898925977507, kd: 1.1036661885486434}
      inter_leg: {kp: 28.030196130850555, kd: 0.2110841337023441}
      stance_knee: {kp: 39.65952215753889, kd: 1.316713302250062}
      swing_knee: {kp: 2.7694762662288506, kd: 0.09474096749090088}
      stance_ankle: {kp: 34.46646362867202, kd: 0.4339329196490064}
      swing_ankle: {kp: 6.786497919598717, kd: 0.4585223417236887}
      hip_adduction: {kp: 15.52656627742194, kd: 1.0686861111981798}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03676708838561798, phi_a_st: -0.1712319457167426, dphi_b: -0.04814574835730729, dphi_k_st: 0.0507092766239668, dphi_k_sw: -0.008502105397183855, dphi_a_st: 0.012736274434470727, bias: -0.4678538610038695}
      inter_leg: {phi_t_st: -0.04553187382414073, phi_il: -0.01585552767043428, phi_k_st: 0.07838811437912921, phi_k_sw: -0.11980802029428711, phi_a_st: 0.05902499686305562, dphi_il: -0.15157581716046398, bias: 0.5028491338952475}
      stance_knee: {phi_k_st: -0.0008458447559262826, dphi_k_st: 0.055892710223959446, bias: 0.05363474238622412}
      swing_knee: {phi_k_sw: 0.06485705153495104, dphi_k_sw: 0.027909460997988855, bias: -0.14424217821746527}
      stance_ankle: {phi_b: -0.03241993965418939, phi_k_st: 0.01126900572745948, phi_a_st: 0.07594681079173651, phi_a_sw: 0.1144181792092606, dphi_t_st: -0.010191753654940232, dphi_il: -0.03726276690532813, dphi_k_st: 0.03707852019375351, dphi_a_st: 0.034780854821467554, dphi_a_sw: -0.009277641976120125, bias: -0.5224161802254287}
      swing_ankle: {phi_a_sw: -0.051564190409905376, dphi_a_sw: -0.0744317500658049, bias: 0.04811682009867259}
      hip_adduction: {phi_a_st: 0.12329369644265063, dphi_a_st: -0.03919767584095541, phi_roll: 0.03590846913493128, phi_yaw: -0.12986185887375223, phi_add: 0.10897785912431424, dphi_roll: 0.10423154524813796, dphi_yaw: 0.07167128399093636, dphi_add: -0.1305392500194507, bias: 0.20444326721452388}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9957414813020248, inter_leg: 0.9991638974124225, stance_knee: 0.9785454186900858, swing_knee: 0.8604016087942385, stance_ankle: 1.0198138994763435, swing_ankle: 1.029435933653991, hip_adduction: 0.9931911371979059}
    pd_gains:
      upper_body: {kp: 36.859954192598536, kd: 1.1092505312310748}
      inter_leg: {kp: 28.023359650347416, kd: 0.17390402961648108}
      stance_knee: {kp: 39.62903097436902, kd: 1.3290305173211945}
      swing_knee: {kp: 2.757821678655659, kd: 0.0754206580213795}
      stance_ankle: {kp: 34.46738056581835, kd: 0.37984527280114017}
      swing_ankle: {kp: 6.694067499813374, kd: 0.45061671773804574}
      hip_adduction: {kp: 15.527720609097926, kd: 1.0793407608633572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039407588825636476, phi_a_st: -0.16926719010932642, dphi_b: -0.02281547078584835, dphi_k_st: 0.0368964671543871, dphi_k_sw: -0.010240194407305942, dphi_a_st: 0.004386670621111513, bias: -0.4204478735619371}
      inter_leg: {phi_t_st: -0.06136671300249025, phi_il: -0.01780331077449267, phi_k_st: 0.0637732194487249, phi_k_sw: -0.14872370222340328, phi_a_st: 0.043981684092265855, dphi_il: -0.17989499149672028, bias: 0.5219590576597235}
      stance_knee: {phi_k_st: 0.0009689781075725521, dphi_k_st: 0.06021456029356399, bias: 0.06151615442064469}
      swing_knee: {phi_k_sw: 0.09862728109516375, dphi_k_sw: -0.014083213250162938, bias: -0.15086988773742668}
      stance_ankle: {phi_b: -0.04205512502414023, phi_k_st: 0.02313972433427363, phi_a_st: 0.03536911542157614, phi_a_sw: 0.06449815651225116, dphi_t_st: -0.01935616799518208, dphi_il: -0.019448952922462202, dphi_k_st: 0.022736314406625328, dphi_a_st: 0.010442463353588272, dphi_a_sw: -0.001047615476999453, bias: -0.5331802457248551}
      swing_ankle: {phi_a_sw: -0.02126460911555942, dphi_a_sw: -0.06827943605191836, bias: 0.05699535093190069}
      hip_adduction: {phi_a_st: 0.12251908783481434, dphi_a_st: -0.04504719302733505, phi_roll: 0.006627795675495063, phi_yaw: -0.1307416177739705, phi_add: 0.09840387322067946, dphi_roll: 0.1197337673346549, dphi_yaw: 0.06573563168321538, dphi_add: -0.09189000234756499, bias: 0.209501567527284}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9202189889265785, inter_leg: 1.0792523985581886, stance_knee: 1.0090225939187654, swing_knee: 0.860649004698336, stance_ankle: 1.0307006398272185, swing_ankle: 0.9880445280017699, hip_adduction: 1.007969165069178}
    pd_gains:
      upper_body: {kp: 36.854191221801116, kd: 1.1139017872484231}
      inter_leg: {kp: 28.03791718940505, kd: 0.21817531256555525}
      stance_knee: {kp: 39.63497367032124, kd: 1.3150528298512971}
      swing_knee: {kp: 2.7402565764593256, kd: 0.10683052869878767}
      stance_ankle: {kp: 34.46407579603136, kd: 0.3528303814092741}
      swing_ankle: {kp: 6.772354534178817, kd: 0.45091728288385285}
      hip_adduction: {kp: 15.522883621720794, kd: 1.0703099002863767}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060028722314947186, phi_a_st: -0.18500391233191502, dphi_b: -0.04187775130817098, dphi_k_st: 0.09037936184980175, dphi_k_sw: -0.006295447345293799, dphi_a_st: -0.0151932922204444, bias: -0.4610648813462341}
      inter_leg: {phi_t_st: -0.043359255289299674, phi_il: -0.013930696377036943, phi_k_st: 0.05644078787733802, phi_k_sw: -0.14922923905588042, phi_a_st: 0.051615362039212506, dphi_il: -0.14510381806038525, bias: 0.506346417641951}
      stance_knee: {phi_k_st: 0.0005139267983043376, dphi_k_st: 0.03469410585298054, bias: 0.07167113615028346}
      swing_knee: {phi_k_sw: 0.09079385073146587, dphi_k_sw: -0.03471273309556681, bias: -0.14122767278849652}
      stance_ankle: {phi_b: -0.037358092170114085, phi_k_st: 0.012959125241695096, phi_a_st: 0.02637618670127785, phi_a_sw: 0.12290508298953567, dphi_t_st: -0.0589952300443514, dphi_il: -0.04119271317938293, dphi_k_st: -0.010560149000077075, dphi_a_st: 0.03989171992558242, dphi_a_sw: 0.008376829241921362, bias: -0.5409875158183557}
      swing_ankle: {phi_a_sw: -0.03991647646286861, dphi_a_sw: -0.03539923599504392, bias: 0.04176970968890789}
      hip_adduction: {phi_a_st: 0.15507585689691517, dphi_a_st: -0.030667786164513766, phi_roll: 0.040072369247636, phi_yaw: -0.1326442545068452, phi_add: 0.10835643104894939, dphi_roll: 0.11736150365356085, dphi_yaw: 0.0706993007863996, dphi_add: -0.08569987966680756, bias: 0.20892111536085536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.002338346388071, inter_leg: 1.0562228579175867, stance_knee: 0.9235718974800179, swing_knee: 0.8350022003703879, stance_ankle: 1.0425655805117722, swing_ankle: 1.0169098983882994, hip_adduction: 0.9957333785574292}
    pd_gains:
      upper_body: {kp: 36.87357633396749, kd: 1.1054713012248758}
      inter_leg: {kp: 28.046975443230323, kd: 0.2103563139075906}
      stance_knee: {kp: 39.63346263145692, kd: 1.315767901428353}
      swing_knee: {kp: 2.7666354472328023, kd: 0.1032033096491037}
      stance_ankle: {kp: 34.450940766266704, kd: 0.3694371475751842}
      swing_ankle: {kp: 6.767941349773223, kd: 0.4171725463020366}
      hip_adduction: {kp: 15.540558998961146, kd: 1.044131573365782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07345339091973177, phi_a_st: -0.1759195603023304, dphi_b: -0.039311362811708425, dphi_k_st: 0.08712224823798867, dphi_k_sw: -0.005413366951745784, dphi_a_st: -0.00840245050776692, bias: -0.4682916186331337}
      inter_leg: {phi_t_st: -0.05038950218915264, phi_il: -0.010495034743975205, phi_k_st: 0.054699587882904764, phi_k_sw: -0.15885330751594678, phi_a_st: 0.044193483645379186, dphi_il: -0.1688667353928659, bias: 0.49508636434525805}
      stance_knee: {phi_k_st: 0.0019303268290970896, dphi_k_st: 0.08212215284002104, bias: 0.07365397315638005}
      swing_knee: {phi_k_sw: 0.08218133472642812, dphi_k_sw: -0.05096962011324518, bias: -0.12943963467051411}
      stance_ankle: {phi_b: -0.0350551882823006, phi_k_st: 0.0037338651301740706, phi_a_st: 0.026325146755009365, phi_a_sw: 0.10503643152084137, dphi_t_st: -0.04888406331897006, dphi_il: -0.033859855642676545, dphi_k_st: 0.02940754164192358, dphi_a_st: 0.010212949729037456, dphi_a_sw: 0.009182042044175064, bias: -0.5162554053714243}
      swing_ankle: {phi_a_sw: -0.056507159791636834, dphi_a_sw: -0.05156671509468219, bias: 0.047007905941550826}
      hip_adduction: {phi_a_st: 0.13393703559146583, dphi_a_st: -0.0420813180381318, phi_roll: 0.006325681593910323, phi_yaw: -0.11916649263875369, phi_add: 0.10780632997395677, dphi_roll: 0.12879666859164277, dphi_yaw: 0.05686971765623044, dphi_add: -0.07704376395343597, bias: 0.19300880514518332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9112722873742366, inter_leg: 0.9998278082016842, stance_knee: 0.9707177844525295, swing_knee: 0.8377801242431991, stance_ankle: 1.0607454370742424, swing_ankle: 1.008007071241294, hip_adduction: 1.0292264477898678}
    pd_gains:
      upper_body: {kp: 36.87885385986438, kd: 1.085190201610475}
      inter_leg: {kp: 28.045259524065994, kd: 0.21086711646123443}
      stance_knee: {kp: 39.64560219384997, kd: 1.2996625161389443}
      swing_knee: {kp: 2.7725142568718897, kd: 0.10266176970983486}
      stance_ankle: {kp: 34.47016098509978, kd: 0.3838643037555812}
      swing_ankle: {kp: 6.775567994566687, kd: 0.43699849400234897}
      hip_adduction: {kp: 15.54350911215232, kd: 1.0170662550575422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057591045874220474, phi_a_st: -0.1816827233211518, dphi_b: -0.036347839851571605, dphi_k_st: 0.08048225929947737, dphi_k_sw: -0.02986345545287759, dphi_a_st: -0.02315569705299842, bias: -0.4604677648005467}
      inter_leg: {phi_t_st: -0.05333329601085497, phi_il: -0.020613563305930924, phi_k_st: 0.03846439989357715, phi_k_sw: -0.14324220096520307, phi_a_st: 0.065084715846211, dphi_il: -0.1597816150092413, bias: 0.49816554523991907}
      stance_knee: {phi_k_st: 0.01905701323872717, dphi_k_st: 0.045164689807521176, bias: 0.07480181547339974}
      swing_knee: {phi_k_sw: 0.07864667861492464, dphi_k_sw: -0.00401995489991823, bias: -0.1295736810475489}
      stance_ankle: {phi_b: -0.040572785221167015, phi_k_st: -0.0016876034994771317, phi_a_st: 0.026615461588296797, phi_a_sw: 0.11764564001935644, dphi_t_st: -0.06609557978207789, dphi_il: -0.04519150747819866, dphi_k_st: 0.0036938473240554527, dphi_a_st: 0.01323849200533359, dphi_a_sw: 0.012783296832858032, bias: -0.538593352624644}
      swing_ankle: {phi_a_sw: -0.05470885096878338, dphi_a_sw: -0.036415410509261094, bias: 0.06796401091280202}
      hip_adduction: {phi_a_st: 0.1625302860476824, dphi_a_st: -0.0767117847520357, phi_roll: -0.006963600741312773, phi_yaw: -0.12687480763742895, phi_add: 0.09225836746402824, dphi_roll: 0.17731773748365465, dphi_yaw: 0.07862606292587515, dphi_add: -0.09451321392455193, bias: 0.18633434882317781}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0085468834435425, inter_leg: 1.086048245788304, stance_knee: 1.0076362447639875, swing_knee: 0.8606100020882931, stance_ankle: 1.050863352327572, swing_ankle: 0.9978414285542988, hip_adduction: 1.0164966229750414}
    pd_gains:
      upper_body: {kp: 36.856274295659496, kd: 1.1003952510754949}
      inter_leg: {kp: 28.036390224109986, kd: 0.2110373746511179}
      stance_knee: {kp: 39.64450854652843, kd: 1.3233859427611827}
      swing_knee: {kp: 2.7329622109027776, kd: 0.09630336003460654}
      stance_ankle: {kp: 34.48594039322844, kd: 0.437174221207353}
      swing_ankle: {kp: 6.80946342919246, kd: 0.45161171683517715}
      hip_adduction: {kp: 15.525481827420961, kd: 1.0746893886930833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0642257280604928, phi_a_st: -0.1894764186612574, dphi_b: -0.038375054890147746, dphi_k_st: 0.09044952368411029, dphi_k_sw: -0.015014485691907258, dphi_a_st: -0.021257344222225878, bias: -0.47249450003930643}
      inter_leg: {phi_t_st: -0.03264490418402104, phi_il: -0.017408780214554827, phi_k_st: 0.06137789765952028, phi_k_sw: -0.14005740872240913, phi_a_st: 0.05464267368991836, dphi_il: -0.13941323888749532, bias: 0.5002802073437155}
      stance_knee: {phi_k_st: 0.019266988693206, dphi_k_st: 0.02677875586205207, bias: 0.081229819293887}
      swing_knee: {phi_k_sw: 0.08688591380179064, dphi_k_sw: -0.03187142794205878, bias: -0.13191579463617673}
      stance_ankle: {phi_b: -0.03814361266435977, phi_k_st: 0.017801965767312456, phi_a_st: 0.07494061890380134, phi_a_sw: 0.12381032316887186, dphi_t_st: -0.06454148657199078, dphi_il: -0.039109931557621255, dphi_k_st: -0.005377115975152056, dphi_a_st: 0.04217917627797287, dphi_a_sw: 0.008351009433016376, bias: -0.5443121766707156}
      swing_ankle: {phi_a_sw: -0.071209306059874, dphi_a_sw: -0.005984554478259254, bias: 0.04559105438039718}
      hip_adduction: {phi_a_st: 0.1680551126554869, dphi_a_st: -0.06576124696314854, phi_roll: 0.041962232596978816, phi_yaw: -0.14078194711590547, phi_add: 0.10514747814172662, dphi_roll: 0.09647079065635518, dphi_yaw: 0.08017790979050224, dphi_add: -0.0938099207248089, bias: 0.18018731375527036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.004958341235706, inter_leg: 1.037027429215693, stance_knee: 0.9728849467580831, swing_knee: 0.8566086376817498, stance_ankle: 1.0201230560891832, swing_ankle: 0.9932235779036143, hip_adduction: 0.9913183864799203}
    pd_gains:
      upper_body: {kp: 36.85687589583295, kd: 1.1055658538852344}
      inter_leg: {kp: 28.028261208596092, kd: 0.21709003647825648}
      stance_knee: {kp: 39.63685698111433, kd: 1.3090372336009626}
      swing_knee: {kp: 2.7621818022729214, kd: 0.06595369353827617}
      stance_ankle: {kp: 34.47677151289929, kd: 0.35244930654200257}
      swing_ankle: {kp: 6.767546740394389, kd: 0.4417702005541421}
      hip_adduction: {kp: 15.526519079564281, kd: 1.0779556633098522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050205769302962985, phi_a_st: -0.18573635753294898, dphi_b: -0.04107370051551717, dphi_k_st: 0.043902795809769544, dphi_k_sw: -0.006960868426538588, dphi_a_st: 0.0061268516356584694, bias: -0.42807644040932}
      inter_leg: {phi_t_st: -0.07108906790025372, phi_il: -0.022689470922807344, phi_k_st: 0.06788500668870998, phi_k_sw: -0.15512193900252635, phi_a_st: 0.05612692643355885, dphi_il: -0.15645490027245623, bias: 0.48811015219973825}
      stance_knee: {phi_k_st: 0.0049413947917290105, dphi_k_st: 0.05787690809080472, bias: 0.07345587115489281}
      swing_knee: {phi_k_sw: 0.10649065152463198, dphi_k_sw: -0.006065485414317457, bias: -0.14931332493923458}
      stance_ankle: {phi_b: -0.038246834534642414, phi_k_st: 0.018137803810277794, phi_a_st: 0.027100290634531166, phi_a_sw: 0.11450660190647206, dphi_t_st: -0.019080280404728506, dphi_il: -0.0445382893223376, dphi_k_st: 0.026963191849074773, dphi_a_st: 0.014301702132739236, dphi_a_sw: 0.0003789699831525128, bias: -0.5407689567494031}
      swing_ankle: {phi_a_sw: -0.018115263870026533, dphi_a_sw: -0.035160858538343186, bias: 0.046193335508792156}
      hip_adduction: {phi_a_st: 0.15721906421115653, dphi_a_st: -0.05420146580506857, phi_roll: -0.006934936404735357, phi_yaw: -0.1225014418344565, phi_add: 0.10210501947085707, dphi_roll: 0.11737407795323296, dphi_yaw: 0.07159358216287058, dphi_add: -0.09071604618400161, bias: 0.20634722052229237}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247114904703472, inter_leg: 1.0386251565256468, stance_knee: 0.9275405741480054, swing_knee: 0.8487762565419844, stance_ankle: 1.0328660740157922, swing_ankle: 0.9789901816242549, hip_adduction: 0.9946358325887561}
    pd_gains:
      upper_body: {kp: 36.84610242155171, kd: 1.1067467651735141}
      inter_leg: {kp: 28.039510054607213, kd: 0.22143842829631605}
      stance_knee: {kp: 39.64270103735934, kd: 1.3146154473401237}
      swing_knee: {kp: 2.7784050732677996, kd: 0.10911793137305031}
      stance_ankle: {kp: 34.46703379287263, kd: 0.3524351899469055}
      swing_ankle: {kp: 6.766317185437287, kd: 0.42987167355235445}
      hip_adduction: {kp: 15.524450144379065, kd: 1.0809202626256904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05497276147740663, phi_a_st: -0.18645451956054165, dphi_b: -0.04123664024069095, dphi_k_st: 0.07862983117929087, dphi_k_sw: -0.006923837363816264, dphi_a_st: -0.014736563849490163, bias: -0.4581210050153579}
      inter_leg: {phi_t_st: -0.04802893298345138, phi_il: -0.015039193049866312, phi_k_st: 0.05783072258732878, phi_k_sw: -0.14471660486256804, phi_a_st: 0.06122472522537038, dphi_il: -0.15395271486421222, bias: 0.4880391816985946}
      stance_knee: {phi_k_st: -0.004569065420894207, dphi_k_st: 0.038527987742307215, bias: 0.08042370945009632}
      swing_knee: {phi_k_sw: 0.08103228817596235, dphi_k_sw: -0.03162967262913321, bias: -0.12475654711399596}
      stance_ankle: {phi_b: -0.04851350566331753, phi_k_st: 0.01569097409464823, phi_a_st: 0.03132824593211271, phi_a_sw: 0.11146704588792822, dphi_t_st: -0.06578954190397295, dphi_il: -0.03579178772901893, dphi_k_st: 0.018141710608561977, dphi_a_st: 0.005868082227378414, dphi_a_sw: 0.001987594471780418, bias: -0.55173454833151}
      swing_ankle: {phi_a_sw: -0.042300896205107005, dphi_a_sw: -0.03247178325465756, bias: 0.05917785508829481}
      hip_adduction: {phi_a_st: 0.1566081365519635, dphi_a_st: -0.03290973924882158, phi_roll: -0.011717323279731436, phi_yaw: -0.12236883650085566, phi_add: 0.0987832089779558, dphi_roll: 0.12080172243619242, dphi_yaw: 0.07066364996319187, dphi_add: -0.08342727439772653, bias: 0.2098490979644062}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0104580567615058, inter_leg: 1.0151866791672473, stance_knee: 1.011381927318767, swing_knee: 0.8630632929360572, stance_ankle: 1.0374087819379074, swing_ankle: 1.0069688536663106, hip_adduction: 1.0112177063584504}
    pd_gains:
      upper_body: {kp: 36.856871469859215, kd: 1.1136533890326543}
      inter_leg: {kp: 28.100193142072975, kd: 0.21082434721985796}
      stance_knee: {kp: 39.632096407065646, kd: 1.3255344953347896}
      swing_knee: {kp: 2.74371164563341, kd: 0.10952311745776054}
      stance_ankle: {kp: 34.490970369793416, kd: 0.37192019594112147}
      swing_ankle: {kp: 6.783572997679274, kd: 0.45229121072738643}
      hip_adduction: {kp: 15.530164947367718, kd: 1.073530448756894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03914271550811337, phi_a_st: -0.18402104412614262, dphi_b: -0.04201755820840783, dphi_k_st: 0.09443416742393819, dphi_k_sw: -0.0022849978051079686, dphi_a_st: -0.017724376383022444, bias: -0.4650208925535064}
      inter_leg: {phi_t_st: -0.0521767325479609, phi_il: -0.01811296355494377, phi_k_st: 0.051012329910350096, phi_k_sw: -0.1388980393287874, phi_a_st: 0.05037632700409066, dphi_il: -0.14913283421087414, bias: 0.49913978112582597}
      stance_knee: {phi_k_st: 0.029992512408232908, dphi_k_st: 0.027009280415866102, bias: 0.07771599168188799}
      swing_knee: {phi_k_sw: 0.09119475884920691, dphi_k_sw: 0.023981826723898664, bias: -0.12091686838353577}
      stance_ankle: {phi_b: -0.031142560265396725, phi_k_st: 0.015255093262064734, phi_a_st: 0.0638851110216466, phi_a_sw: 0.11654612124764932, dphi_t_st: -0.06595202435025393, dphi_il: -0.039903864627392316, dphi_k_st: 0.015606697969943305, dphi_a_st: 0.03867966225081797, dphi_a_sw: -0.00025589751664622205, bias: -0.534088331905007}
      swing_ankle: {phi_a_sw: -0.0015449749700248367, dphi_a_sw: -0.03859879603146341, bias: 0.03881695442843461}
      hip_adduction: {phi_a_st: 0.15522479114503795, dphi_a_st: -0.07396204963123293, phi_roll: -0.015187307619890681, phi_yaw: -0.13340415087284002, phi_add: 0.1008245200195065, dphi_roll: 0.10423453578398763, dphi_yaw: 0.06373106211443268, dphi_add: -0.12636090811302253, bias: 0.1856969576204501}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9190155817656177, inter_leg: 1.0103846982211533, stance_knee: 0.9321691841070714, swing_knee: 0.8453594700414603, stance_ankle: 1.0416149648002226, swing_ankle: 1.003969904794548, hip_adduction: 1.0077257754123712}
    pd_gains:
      upper_body: {kp: 36.84966747703664, kd: 1.1230228564095568}
      inter_leg: {kp: 28.045263410856368, kd: 0.19047105436769154}
      stance_knee: {kp: 39.63533959770267, kd: 1.2966497629196323}
      swing_knee: {kp: 2.7702712324038528, kd: 0.09760725366034312}
      stance_ankle: {kp: 34.467269107356564, kd: 0.3736086199244077}
      swing_ankle: {kp: 6.797528363608503, kd: 0.4358074379815815}
      hip_adduction: {kp: 15.521685958330497, kd: 1.034108487362606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07039091804670987, phi_a_st: -0.16629081903917767, dphi_b: -0.0455198814642482, dphi_k_st: 0.05050110831293814, dphi_k_sw: -0.002579375061794233, dphi_a_st: -0.019240121238249523, bias: -0.4678273543371988}
      inter_leg: {phi_t_st: -0.028793891366108174, phi_il: -0.009050136876960456, phi_k_st: 0.05022323744809885, phi_k_sw: -0.1527638539970256, phi_a_st: 0.07625327210353977, dphi_il: -0.1721470156646266, bias: 0.49770040270678406}
      stance_knee: {phi_k_st: 0.00526376548575827, dphi_k_st: 0.058457450749556585, bias: 0.073245419595965}
      swing_knee: {phi_k_sw: 0.054129892589098325, dphi_k_sw: -0.033249524046457174, bias: -0.12032565386352771}
      stance_ankle: {phi_b: -0.03613475777058337, phi_k_st: -0.004142443358948618, phi_a_st: 0.006001742271553703, phi_a_sw: 0.09969646295040187, dphi_t_st: -0.0759224293306077, dphi_il: -0.043313778301747104, dphi_k_st: 0.004596060524149214, dphi_a_st: -0.00996477332434044, dphi_a_sw: -0.00041119581703329263, bias: -0.5351619285006446}
      swing_ankle: {phi_a_sw: -0.06675771080382054, dphi_a_sw: -0.05840595059050011, bias: 0.07288686546436873}
      hip_adduction: {phi_a_st: 0.15169144674854532, dphi_a_st: -0.047969738132984226, phi_roll: -0.018087367397370158, phi_yaw: -0.10928057905825124, phi_add: 0.10640796573881682, dphi_roll: 0.09970790145477343, dphi_yaw: 0.05897278415452451, dphi_add: -0.08999851735467415, bias: 0.20937035212931607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9179127889030934, inter_leg: 1.0026748600852204, stance_knee: 1.0032167022388336, swing_knee: 0.8310330999493276, stance_ankle: 1.0137810822624236, swing_ankle: 0.9987162445129946, hip_adduction: 1.0095153418829854}
    pd_gains:
      upper_body: {kp: 36.85218370469209, kd: 1.1050216047804808}
      inter_leg: {kp: 28.03413151388058, kd: 0.20495176575118573}
      stance_knee: {kp: 39.647742657335684, kd: 1.3213517834639636}
      swing_knee: {kp: 2.7467864750924704, kd: 0.12194949099199812}
      stance_ankle: {kp: 34.46451247811969, kd: 0.3826686549462971}
      swing_ankle: {kp: 6.686684363873995, kd: 0.45492639867070195}
      hip_adduction: {kp: 15.534617669064518, kd: 1.070704225937889}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0556020030620385, phi_a_st: -0.17991085537596035, dphi_b: -0.03114421483449728, dphi_k_st: 0.05768551427287132, dphi_k_sw: -0.011443980816853303, dphi_a_st: -0.01586749416528777, bias: -0.4683703197461626}
      inter_leg: {phi_t_st: -0.053508467235615934, phi_il: -0.02839442068222621, phi_k_st: 0.04934286426158079, phi_k_sw: -0.15132190489379807, phi_a_st: 0.0462079201848133, dphi_il: -0.15114207288206957, bias: 0.4962586720529157}
      stance_knee: {phi_k_st: -0.006105023680196711, dphi_k_st: 0.056794618986462514, bias: 0.07742002424126054}
      swing_knee: {phi_k_sw: 0.09502379161919385, dphi_k_sw: -0.017283341243511118, bias: -0.14350938713243624}
      stance_ankle: {phi_b: -0.03143419191024308, phi_k_st: 0.02223623612216261, phi_a_st: 0.08309634584368907, phi_a_sw: 0.11983770848547053, dphi_t_st: -0.01018607156397912, dphi_il: -0.023158639972805976, dphi_k_st: 0.0233759721089736, dphi_a_st: 0.007588662654777327, dphi_a_sw: 0.0015758707125035803, bias: -0.5345173028978707}
      swing_ankle: {phi_a_sw: -0.061287081158198954, dphi_a_sw: -0.054167146555683054, bias: 0.053536772358862166}
      hip_adduction: {phi_a_st: 0.14874036563595952, dphi_a_st: -0.06881597569792913, phi_roll: -0.0033412498418464486, phi_yaw: -0.13057066645857143, phi_add: 0.10232882754774113, dphi_roll: 0.1277174923453734, dphi_yaw: 0.07146404573683794, dphi_add: -0.12533782046268077, bias: 0.209886023908955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0134964820986887, inter_leg: 1.0793337466542536, stance_knee: 1.0144818345032791, swing_knee: 0.8626443547246975, stance_ankle: 1.038810822396547, swing_ankle: 1.0107873641317746, hip_adduction: 0.9986496149503487}
    pd_gains:
      upper_body: {kp: 36.8718774234762, kd: 1.1086880184579488}
      inter_leg: {kp: 28.038115653319743, kd: 0.2033841035855677}
      stance_knee: {kp: 39.633087106744654, kd: 1.3122144361871413}
      swing_knee: {kp: 2.7438011129039643, kd: 0.11447599686930333}
      stance_ankle: {kp: 34.49016061244136, kd: 0.3650201971966909}
      swing_ankle: {kp: 6.786374833589741, kd: 0.40904203497646124}
      hip_adduction: {kp: 15.545795713366175, kd: 1.067108948629621}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04667250011216736, phi_a_st: -0.18348507093682864, dphi_b: -0.037061251245960394, dphi_k_st: 0.061309641544597324, dphi_k_sw: -0.00390369264604018, dphi_a_st: 0.014208451331170952, bias: -0.46559775278923066}
      inter_leg: {phi_t_st: -0.05607993870762374, phi_il: -0.021153435524757985, phi_k_st: 0.05113055101826636, phi_k_sw: -0.16687501619255302, phi_a_st: 0.057174552626411884, dphi_il: -0.15252310611539346, bias: 0.49689510608537396}
      stance_knee: {phi_k_st: 0.03460768939103641, dphi_k_st: 0.03274293102661441, bias: 0.08034028253681569}
      swing_knee: {phi_k_sw: 0.09636460469806303, dphi_k_sw: 0.019515244585936228, bias: -0.11384380538647493}
      stance_ankle: {phi_b: -0.03209701201831624, phi_k_st: 0.01384638591705323, phi_a_st: 0.0670199819685573, phi_a_sw: 0.13237681379263772, dphi_t_st: -0.06458318746533748, dphi_il: -0.03610687077848001, dphi_k_st: -0.0067496290235789, dphi_a_st: 0.04083402051523039, dphi_a_sw: 0.0036502467974801962, bias: -0.5313148137624638}
      swing_ankle: {phi_a_sw: -0.0033490853603822908, dphi_a_sw: -0.037367959886910926, bias: 0.03744456221085915}
      hip_adduction: {phi_a_st: 0.14922085874853647, dphi_a_st: -0.032331060251963084, phi_roll: 0.04209329774555082, phi_yaw: -0.14076305950455084, phi_add: 0.09277884981149431, dphi_roll: 0.09531137691028072, dphi_yaw: 0.061498037638972894, dphi_add: -0.09051528507644008, bias: 0.18121580781736837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240505543577735, inter_leg: 1.07968362571068, stance_knee: 0.9876106007488973, swing_knee: 0.8498272509264081, stance_ankle: 1.038557768270829, swing_ankle: 1.014650264209449, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.8627856504625, kd: 1.1068246323204307}
      inter_leg: {kp: 28.104896520095494, kd: 0.19516068878627155}
      stance_knee: {kp: 39.64752008435355, kd: 1.3181567435713673}
      swing_knee: {kp: 2.745153016772043, kd: 0.11296876668516075}
      stance_ankle: {kp: 34.449378189103044, kd: 0.3775784016111808}
      swing_ankle: {kp: 6.81180392403595, kd: 0.419963430164533}
      hip_adduction: {kp: 15.52344319129629, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0578345134950281, phi_a_st: -0.194101813369522, dphi_b: -0.04211430285314914, dphi_k_st: 0.07743223729271348, dphi_k_sw: -0.01567794875561909, dphi_a_st: -0.006357178244169209, bias: -0.4589472605639335}
      inter_leg: {phi_t_st: -0.02901710860241949, phi_il: 0.005807416133252888, phi_k_st: 0.0540215472729536, phi_k_sw: -0.15155403207625553, phi_a_st: 0.05534714555769299, dphi_il: -0.12266114651455486, bias: 0.4895510217893141}
      stance_knee: {phi_k_st: 0.024075727948978023, dphi_k_st: 0.062490642299507876, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.08742346489477244, dphi_k_sw: 0.01194649671673998, bias: -0.12456844824126517}
      stance_ankle: {phi_b: -0.0251076999052821, phi_k_st: 0.01876928882838505, phi_a_st: 0.025520748454175107, phi_a_sw: 0.10405271842049318, dphi_t_st: -0.06816023653425632, dphi_il: -0.04378876944864932, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.017441757501389394, dphi_a_sw: -0.011581866788661835, bias: -0.526895970032814}
      swing_ankle: {phi_a_sw: -0.0729431638281858, dphi_a_sw: -0.041004851786225885, bias: 0.03868427504771856}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.054701497509884706, phi_roll: 0.06609703573159642, phi_yaw: -0.12211227481490644, phi_add: 0.10724090878181455, dphi_roll: 0.09222619282214528, dphi_yaw: 0.08932993173104194, dphi_add: -0.09367783418108704, bias: 0.19205416366241262}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255498679177514, inter_leg: 1.0071807265836612, stance_knee: 0.9851337377681245, swing_knee: 0.8351591136802288, stance_ankle: 1.0423477057646948, swing_ankle: 1.0122411014935726, hip_adduction: 1.0129826132913493}
    pd_gains:
      upper_body: {kp: 36.8557383180912, kd: 1.120000665397681}
      inter_leg: {kp: 28.030241203339557, kd: 0.19686379371818374}
      stance_knee: {kp: 39.61869606767458, kd: 1.324760758867616}
      swing_knee: {kp: 2.766227180850569, kd: 0.11109014167311053}
      stance_ankle: {kp: 34.45607181962061, kd: 0.384057652145059}
      swing_ankle: {kp: 6.796675029256822, kd: 0.43229593055006577}
      hip_adduction: {kp: 15.527482997323732, kd: 1.0777980860964829}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04935770556026633, phi_a_st: -0.18470677331768984, dphi_b: -0.04269721717074767, dphi_k_st: 0.08403348620441935, dphi_k_sw: -0.013841835503531429, dphi_a_st: -0.011802422177459956, bias: -0.4708588622158102}
      inter_leg: {phi_t_st: -0.048087024914124005, phi_il: -0.007128578218088285, phi_k_st: 0.05041340580276198, phi_k_sw: -0.13735448022640365, phi_a_st: 0.07617518035118558, dphi_il: -0.16074043711626576, bias: 0.4982326521254833}
      stance_knee: {phi_k_st: -0.00037505447332472023, dphi_k_st: 0.044269843098088076, bias: 0.07263275784992254}
      swing_knee: {phi_k_sw: 0.08843430365725641, dphi_k_sw: -0.03477520556255301, bias: -0.1258257566542207}
      stance_ankle: {phi_b: -0.04600685263811924, phi_k_st: 0.0027137837389919, phi_a_st: 0.025786752683773076, phi_a_sw: 0.09786192835896308, dphi_t_st: -0.057247426389565516, dphi_il: -0.030160012948193215, dphi_k_st: -0.008737393858138357, dphi_a_st: -0.000846566742001011, dphi_a_sw: 0.0050559560869915116, bias: -0.5442417262632631}
      swing_ankle: {phi_a_sw: -0.04754861103436036, dphi_a_sw: -0.05672370800628296, bias: 0.0732323699442247}
      hip_adduction: {phi_a_st: 0.1648773030489425, dphi_a_st: -0.03547126066710732, phi_roll: -0.027277460975828286, phi_yaw: -0.11736194446018551, phi_add: 0.11150861901364201, dphi_roll: 0.11509311424914298, dphi_yaw: 0.07657507600146223, dphi_add: -0.09338117063005524, bias: 0.21170072149281693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286910259401557, inter_leg: 1.0038571734654382, stance_knee: 1.0005420635304574, swing_knee: 0.8527820314366423, stance_ankle: 1.0380981782682266, swing_ankle: 1.0102126559201745, hip_adduction: 1.008753658085299}
    pd_gains:
      upper_body: {kp: 36.864772247091366, kd: 1.1117452329161375}
      inter_leg: {kp: 28.046070437600857, kd: 0.2027883803808536}
      stance_knee: {kp: 39.6472450415982, kd: 1.3148607877529348}
      swing_knee: {kp: 2.769671472226903, kd: 0.10162413347555802}
      stance_ankle: {kp: 34.45068748524058, kd: 0.37618610694343935}
      swing_ankle: {kp: 6.789559888222238, kd: 0.4334485790978582}
      hip_adduction: {kp: 15.53217701501272, kd: 1.0375257073250654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06356603086175482, phi_a_st: -0.16978032856651723, dphi_b: -0.03265212549535339, dphi_k_st: 0.06237695314105657, dphi_k_sw: -0.015854966270649216, dphi_a_st: -0.012228218022843634, bias: -0.4634052865920802}
      inter_leg: {phi_t_st: -0.0372290970865453, phi_il: 0.009739232199535515, phi_k_st: 0.03908064430417407, phi_k_sw: -0.1512355150894793, phi_a_st: 0.0660332077896657, dphi_il: -0.14927105073215982, bias: 0.47280364776315176}
      stance_knee: {phi_k_st: 0.008985883648365982, dphi_k_st: 0.04945306720372456, bias: 0.0725573347075285}
      swing_knee: {phi_k_sw: 0.0841487867707656, dphi_k_sw: -0.0262505809818207, bias: -0.1427568275190712}
      stance_ankle: {phi_b: -0.058609544349089424, phi_k_st: -0.0045560821174223335, phi_a_st: 0.02649730600990764, phi_a_sw: 0.09896867541358269, dphi_t_st: -0.02941264311541077, dphi_il: -0.038896493062379786, dphi_k_st: -0.010504979982749428, dphi_a_st: 0.028790149750275513, dphi_a_sw: 0.015603772264929396, bias: -0.532990118824426}
      swing_ankle: {phi_a_sw: -0.05675883798299992, dphi_a_sw: -0.05775510039329696, bias: 0.057572237338431344}
      hip_adduction: {phi_a_st: 0.14016579036021165, dphi_a_st: -0.05608663333414223, phi_roll: 0.06699487865249966, phi_yaw: -0.103621252077293, phi_add: 0.09762574253855415, dphi_roll: 0.09288574504684982, dphi_yaw: 0.07958418507430368, dphi_add: -0.07494040691236988, bias: 0.1921136841122709}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9939846841963349, inter_leg: 1.0586435314920366, stance_knee: 0.9133408294895484, swing_knee: 0.8797052948688869, stance_ankle: 1.0261718291684794, swing_ankle: 0.9868884118342092, hip_adduction: 1.0060704757694905}
    pd_gains:
      upper_body: {kp: 36.865976415988236, kd: 1.1115023708329026}
      inter_leg: {kp: 28.060249926590252, kd: 0.20937831994849093}
      stance_knee: {kp: 39.646004627631626, kd: 1.3117974396118597}
      swing_knee: {kp: 2.768117785163334, kd: 0.12318022751961763}
      stance_ankle: {kp: 34.45869463839587, kd: 0.3752719591251971}
      swing_ankle: {kp: 6.780828890087456, kd: 0.4194963807645133}
      hip_adduction: {kp: 15.522192944354103, kd: 1.0828028033384898}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05349690388044038, phi_a_st: -0.2068416424414394, dphi_b: -0.0325300311669493, dphi_k_st: 0.09152345782177904, dphi_k_sw: -0.015369932084812462, dphi_a_st: -0.012747654738262887, bias: -0.4705352483444818}
      inter_leg: {phi_t_st: -0.037826980334273806, phi_il: -0.0019286106886985876, phi_k_st: 0.055516346823814434, phi_k_sw: -0.14761757320746238, phi_a_st: 0.06751700899964684, dphi_il: -0.1729962192927092, bias: 0.5142201628747506}
      stance_knee: {phi_k_st: 0.0014763738011549273, dphi_k_st: 0.0925631422342893, bias: 0.06498834868612827}
      swing_knee: {phi_k_sw: 0.07373134312579602, dphi_k_sw: -0.04408681416279932, bias: -0.13184562311332368}
      stance_ankle: {phi_b: -0.02971944849197604, phi_k_st: 0.019544397626877996, phi_a_st: 0.022935646707977743, phi_a_sw: 0.10415876124778213, dphi_t_st: -0.05041138657905482, dphi_il: -0.027183003065233864, dphi_k_st: -0.0064843812499480544, dphi_a_st: -0.014458924759167222, dphi_a_sw: 0.0037808737210590277, bias: -0.5211642116512488}
      swing_ankle: {phi_a_sw: -0.06647384732926624, dphi_a_sw: -0.04167607194750744, bias: 0.038527741607477135}
      hip_adduction: {phi_a_st: 0.13722602375400428, dphi_a_st: -0.03084407083844734, phi_roll: 0.03886428156073349, phi_yaw: -0.11457766580035413, phi_add: 0.1121577894939533, dphi_roll: 0.12830645903361615, dphi_yaw: 0.053647814855396304, dphi_add: -0.07565722185100257, bias: 0.1745343395751738}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248325261729082, inter_leg: 1.0073441100644456, stance_knee: 0.9874272478153705, swing_knee: 0.8514455148220935, stance_ankle: 1.051392279691635, swing_ankle: 1.0139524154879698, hip_adduction: 1.0136012761923914}
    pd_gains:
      upper_body: {kp: 36.863258522967975, kd: 1.1211348440240059}
      inter_leg: {kp: 28.038456568616688, kd: 0.2193764355400413}
      stance_knee: {kp: 39.63012129087377, kd: 1.324693026376163}
      swing_knee: {kp: 2.769660688513383, kd: 0.11327386060921846}
      stance_ankle: {kp: 34.47767668264411, kd: 0.36427944488714525}
      swing_ankle: {kp: 6.775008747509093, kd: 0.4139415355712954}
      hip_adduction: {kp: 15.530218423226156, kd: 1.08014665825426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.18524603781829485, dphi_b: -0.03676542148586543, dphi_k_st: 0.07794763760060074, dphi_k_sw: -0.015280932255735695, dphi_a_st: 0.003032371981456298, bias: -0.45950313402457593}
      inter_leg: {phi_t_st: -0.02445482174983782, phi_il: -0.0029937373085040316, phi_k_st: 0.040745685184113145, phi_k_sw: -0.14815064830129163, phi_a_st: 0.06300520578689012, dphi_il: -0.14550823027846893, bias: 0.4949261647359638}
      stance_knee: {phi_k_st: 0.02229767925518895, dphi_k_st: 0.053873786838845354, bias: 0.05870687347325524}
      swing_knee: {phi_k_sw: 0.09179448900481381, dphi_k_sw: -0.02233963713113799, bias: -0.13935551562799203}
      stance_ankle: {phi_b: -0.028530202551221538, phi_k_st: 0.020967324581468147, phi_a_st: 0.03171433298819961, phi_a_sw: 0.12562993275512924, dphi_t_st: -0.05781578907345245, dphi_il: -0.03930036805966276, dphi_k_st: 0.0038494512593965045, dphi_a_st: 0.011826246190328212, dphi_a_sw: -0.002542290558996926, bias: -0.5302498514977159}
      swing_ankle: {phi_a_sw: -0.037126174357324876, dphi_a_sw: -0.04287591733047707, bias: 0.03746404757343276}
      hip_adduction: {phi_a_st: 0.1256621992041644, dphi_a_st: -0.045209473122866044, phi_roll: -0.017472421536872118, phi_yaw: -0.12594114002115997, phi_add: 0.10786970259693598, dphi_roll: 0.10603730059101259, dphi_yaw: 0.06976917118571331, dphi_add: -0.09432272649272816, bias: 0.1684774956550054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917392637184703, inter_leg: 1.0325065083157443, stance_knee: 0.9355516816624674, swing_knee: 0.8562370683669162, stance_ankle: 1.0298066152806133, swing_ankle: 0.9977353967815185, hip_adduction: 0.9861035275969027}
    pd_gains:
      upper_body: {kp: 36.85829937604162, kd: 1.110879891652229}
      inter_leg: {kp: 28.037307370056535, kd: 0.22185253523832993}
      stance_knee: {kp: 39.63488708135037, kd: 1.3187647053345295}
      swing_knee: {kp: 2.7722489514293893, kd: 0.10914583801229086}
      stance_ankle: {kp: 34.46819033432434, kd: 0.3535028683383773}
      swing_ankle: {kp: 6.774778414326518, kd: 0.4418618121252907}
      hip_adduction: {kp: 15.514037554821464, kd: 1.0797020776636854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059524675104759485, phi_a_st: -0.17902175212015992, dphi_b: -0.044076553111434, dphi_k_st: 0.08419755522783863, dphi_k_sw: -0.01985866347830473, dphi_a_st: -0.020446920075611264, bias: -0.46130084878728256}
      inter_leg: {phi_t_st: -0.036492572772906504, phi_il: -0.009072123921203601, phi_k_st: 0.05950164916339328, phi_k_sw: -0.1504686030778021, phi_a_st: 0.06545974195669002, dphi_il: -0.14624940247592647, bias: 0.4843275321394154}
      stance_knee: {phi_k_st: 0.00036455059782439974, dphi_k_st: 0.04605396557040029, bias: 0.06691637132057916}
      swing_knee: {phi_k_sw: 0.09455368214284977, dphi_k_sw: -0.030628637841551627, bias: -0.13148548336727145}
      stance_ankle: {phi_b: -0.04298091127012167, phi_k_st: 0.007190630366023423, phi_a_st: 0.03178217504320748, phi_a_sw: 0.10673526106373027, dphi_t_st: -0.057340551432518976, dphi_il: -0.04215473923547154, dphi_k_st: 0.026012363131104634, dphi_a_st: 0.013750902538235847, dphi_a_sw: 0.015532146850725686, bias: -0.5436938250282021}
      swing_ankle: {phi_a_sw: -0.039537013473612166, dphi_a_sw: -0.034781501814869706, bias: 0.07493179001506285}
      hip_adduction: {phi_a_st: 0.1534850266142985, dphi_a_st: -0.02398469462576844, phi_roll: -0.00411536495295905, phi_yaw: -0.117878123662775, phi_add: 0.09593800263901665, dphi_roll: 0.11998406666442384, dphi_yaw: 0.07556154536700498, dphi_add: -0.08320320858494656, bias: 0.2194302058160498}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230545826793655, inter_leg: 1.0350840394669925, stance_knee: 1.0021987186292034, swing_knee: 0.8540525233557049, stance_ankle: 1.0384770387325164, swing_ankle: 1.0136759497158299, hip_adduction: 1.0169082581698834}
    pd_gains:
      upper_body: {kp: 36.868060564962825, kd: 1.1199629741969657}
      inter_leg: {kp: 28.041149140235966, kd: 0.19783898963228191}
      stance_knee: {kp: 39.635087800074956, kd: 1.3104120450829968}
      swing_knee: {kp: 2.7693467408514927, kd: 0.1060587527447709}
      stance_ankle: {kp: 34.463289033026086, kd: 0.38944860813146226}
      swing_ankle: {kp: 6.787418442945767, kd: 0.4300145601824751}
      hip_adduction: {kp: 15.529806014137156, kd: 1.0346429893303708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04682142073808106, phi_a_st: -0.18702345136511517, dphi_b: -0.03656963449636105, dphi_k_st: 0.08724734668711356, dphi_k_sw: -0.013989133883874304, dphi_a_st: -0.023091780566291548, bias: -0.4559045243689172}
      inter_leg: {phi_t_st: -0.0313259567193941, phi_il: -0.01357050522995123, phi_k_st: 0.04124856897020684, phi_k_sw: -0.14442184635077251, phi_a_st: 0.0667016589445532, dphi_il: -0.16579717078741693, bias: 0.4990455584442182}
      stance_knee: {phi_k_st: 0.009504637277166775, dphi_k_st: 0.05103204012741267, bias: 0.06960889496896037}
      swing_knee: {phi_k_sw: 0.08813845563002803, dphi_k_sw: -0.02927739187630122, bias: -0.13403732279468206}
      stance_ankle: {phi_b: -0.03294040555963259, phi_k_st: 0.022077950708760622, phi_a_st: 0.024027147470005703, phi_a_sw: 0.09680436394565943, dphi_t_st: -0.059774918768786024, dphi_il: -0.03761255982815509, dphi_k_st: -0.007342167723719761, dphi_a_st: 0.010094276702389954, dphi_a_sw: 0.014937015801591406, bias: -0.5358572431205959}
      swing_ankle: {phi_a_sw: -0.04670734588985883, dphi_a_sw: -0.05428923877359932, bias: 0.05424943566230516}
      hip_adduction: {phi_a_st: 0.13127707012073622, dphi_a_st: -0.01767211626477945, phi_roll: 0.011460988077712023, phi_yaw: -0.11383247677556219, phi_add: 0.09980091271212253, dphi_roll: 0.10135695132710518, dphi_yaw: 0.07709005592940245, dphi_add: -0.09021841588599894, bias: 0.1721668608608157}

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
    learning_rates: {upper_body: 0.9920536581909284, inter_leg: 1.0858607576294383, stance_knee: 0.9825833894921382, swing_knee: 0.8592318564887881, stance_ankle: 1.0567773313291347, swing_ankle: 1.0051599334345813, hip_adduction: 1.015117454442997}
    pd_gains:
      upper_body: {kp: 36.85465677758793, kd: 1.115897600037736}
      inter_leg: {kp: 28.109911230652457, kd: 0.20728015750504367}
      stance_knee: {kp: 39.643043929343264, kd: 1.3204699724667686}
      swing_knee: {kp: 2.736309774841406, kd: 0.09900607857634594}
      stance_ankle: {kp: 34.483446093874136, kd: 0.410278144110338}
      swing_ankle: {kp: 6.809513450767207, kd: 0.4504006910851234}
      hip_adduction: {kp: 15.532252049923331, kd: 1.070484304297937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06421671304634269, phi_a_st: -0.1955854045936666, dphi_b: -0.036764810317044344, dphi_k_st: 0.0888886570882264, dphi_k_sw: -0.005961143325116184, dphi_a_st: -0.019438840908329563, bias: -0.47264510675984833}
      inter_leg: {phi_t_st: -0.029918610397665874, phi_il: -0.013273613710088703, phi_k_st: 0.055907369811654284, phi_k_sw: -0.15368951194190283, phi_a_st: 0.05906693596443722, dphi_il: -0.1264657710756638, bias: 0.4904138557259251}
      stance_knee: {phi_k_st: 0.018487141326835495, dphi_k_st: 0.061741701678865224, bias: 0.07401987636100449}
      swing_knee: {phi_k_sw: 0.08933210268925808, dphi_k_sw: -0.032244856641571513, bias: -0.1398592154325256}
      stance_ankle: {phi_b: -0.028242850740575167, phi_k_st: 0.02320011286101581, phi_a_st: 0.07190065035252964, phi_a_sw: 0.11173357783643963, dphi_t_st: -0.07235310288101485, dphi_il: -0.045117605363896716, dphi_k_st: -0.015232502097511704, dphi_a_st: 0.03845114613587798, dphi_a_sw: 0.0013419097841645743, bias: -0.5248308799528713}
      swing_ankle: {phi_a_sw: 0.0009806461519244326, dphi_a_sw: -0.07821799226966569, bias: 0.05111700024456727}
      hip_adduction: {phi_a_st: 0.11589454805517378, dphi_a_st: -0.04650598304587023, phi_roll: 0.04369771832705828, phi_yaw: -0.12070137049229553, phi_add: 0.11287992708486468, dphi_roll: 0.10776637450980656, dphi_yaw: 0.09013782099636329, dphi_add: -0.09927377860439857, bias: 0.1606871405827687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.912987870615897, inter_leg: 0.9978925033304012, stance_knee: 0.9784425514669159, swing_knee: 0.8401686761803829, stance_ankle: 1.0613500587353928, swing_ankle: 1.0033120393787993, hip_adduction: 1.0193703846937456}
    pd_gains:
      upper_body: {kp: 36.867829968229465, kd: 1.0876372765418145}
      inter_leg: {kp: 28.04897454463604, kd: 0.20310108733850088}
      stance_knee: {kp: 39.64009362072908, kd: 1.3005706002489628}
      swing_knee: {kp: 2.770901555485389, kd: 0.11263500651115149}
      stance_ankle: {kp: 34.466117829912136, kd: 0.39360255851530845}
      swing_ankle: {kp: 6.770475509929777, kd: 0.43077510825371906}
      hip_adduction: {kp: 15.545209945774108, kd: 1.0101097908315921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05557948145116417, phi_a_st: -0.18456194903444753, dphi_b: -0.032586681163421595, dphi_k_st: 0.08581357087847882, dphi_k_sw: -0.013436888842748514, dphi_a_st: -0.013401335785219577, bias: -0.4565832163058167}
      inter_leg: {phi_t_st: -0.0540496525212061, phi_il: -0.019465417984162972, phi_k_st: 0.03254859320339646, phi_k_sw: -0.15199359231492296, phi_a_st: 0.06111745923947302, dphi_il: -0.1590568029921017, bias: 0.500041331350237}
      stance_knee: {phi_k_st: 0.0067336069583498965, dphi_k_st: 0.05142686894086721, bias: 0.08017408699841795}
      swing_knee: {phi_k_sw: 0.07887218656133776, dphi_k_sw: -0.009274904680222035, bias: -0.11763028279524176}
      stance_ankle: {phi_b: -0.03522477792210216, phi_k_st: 0.003295255772716712, phi_a_st: 0.025202373949185106, phi_a_sw: 0.12984082620274395, dphi_t_st: -0.06375765893228202, dphi_il: -0.052255963666579086, dphi_k_st: -0.002910562113252616, dphi_a_st: 0.005928696361265702, dphi_a_sw: 0.006583447300100557, bias: -0.5449117584071925}
      swing_ankle: {phi_a_sw: -0.063131256593754, dphi_a_sw: -0.04093662360561064, bias: 0.07804071128425923}
      hip_adduction: {phi_a_st: 0.15000611990311552, dphi_a_st: -0.09247204587606402, phi_roll: -0.00525196599603599, phi_yaw: -0.12047368630220047, phi_add: 0.09737793544769367, dphi_roll: 0.1868865685132032, dphi_yaw: 0.07262636868407771, dphi_add: -0.097023992947311, bias: 0.19184765255565417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290051160388704, inter_leg: 1.011067031171448, stance_knee: 0.9884196934463307, swing_knee: 0.8586228699440421, stance_ankle: 1.0348225106101994, swing_ankle: 1.0057418076825932, hip_adduction: 0.9928498558262757}
    pd_gains:
      upper_body: {kp: 36.86678537810739, kd: 1.099042328112176}
      inter_leg: {kp: 28.04273881395532, kd: 0.2053308037623014}
      stance_knee: {kp: 39.634260685299346, kd: 1.314248097881135}
      swing_knee: {kp: 2.746077380835896, kd: 0.11276805344805968}
      stance_ankle: {kp: 34.45384639909088, kd: 0.36918317444637455}
      swing_ankle: {kp: 6.8001106640126405, kd: 0.439576743266983}
      hip_adduction: {kp: 15.52417599327162, kd: 1.0686878595420528}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06322659409301146, phi_a_st: -0.1722801703920836, dphi_b: -0.031092791948239912, dphi_k_st: 0.057884536227752116, dphi_k_sw: -0.009476840278008039, dphi_a_st: -0.003924377295004881, bias: -0.46427318261109063}
      inter_leg: {phi_t_st: -0.046792018312464684, phi_il: 0.013781701344473013, phi_k_st: 0.05270792738599981, phi_k_sw: -0.1403309238338535, phi_a_st: 0.03970014967368322, dphi_il: -0.1532879882960292, bias: 0.48131459117188735}
      stance_knee: {phi_k_st: 0.02697696592487314, dphi_k_st: 0.07723011123989719, bias: 0.06831099922908025}
      swing_knee: {phi_k_sw: 0.07893151291777215, dphi_k_sw: 0.007192778499527973, bias: -0.12920199794865944}
      stance_ankle: {phi_b: -0.062165030974740736, phi_k_st: -0.002665162323990185, phi_a_st: 0.022630618191230082, phi_a_sw: 0.10199067281998522, dphi_t_st: -0.022830451893543303, dphi_il: -0.033710749352493484, dphi_k_st: 0.018775450131319624, dphi_a_st: 0.0077619777010743, dphi_a_sw: 0.0067185873670591555, bias: -0.5370126067043203}
      swing_ankle: {phi_a_sw: -0.054947981335269444, dphi_a_sw: -0.040159744460824584, bias: 0.05882890267953989}
      hip_adduction: {phi_a_st: 0.14727147091925585, dphi_a_st: -0.056561064206683644, phi_roll: 0.06270664935142554, phi_yaw: -0.11654181522298702, phi_add: 0.1023730393255238, dphi_roll: 0.09827225576737442, dphi_yaw: 0.0640319919015397, dphi_add: -0.09391864779783597, bias: 0.19317506131083198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9918103368481869, inter_leg: 1.0552179719813282, stance_knee: 0.9727428336849753, swing_knee: 0.8289427499481187, stance_ankle: 1.0462036114766102, swing_ankle: 1.0320427369480059, hip_adduction: 0.9948705458326066}
    pd_gains:
      upper_body: {kp: 36.84365463367947, kd: 1.1041625788586296}
      inter_leg: {kp: 28.039265148808227, kd: 0.2052709334246449}
      stance_knee: {kp: 39.6610552339301, kd: 1.3090093913680156}
      swing_knee: {kp: 2.7733278378744575, kd: 0.11051472937002119}
      stance_ankle: {kp: 34.46108296076124, kd: 0.38682320329217446}
      swing_ankle: {kp: 6.701977384144771, kd: 0.4569076275220187}
      hip_adduction: {kp: 15.508673384805876, kd: 1.0707333021292291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04817365568496948, phi_a_st: -0.18030145658774546, dphi_b: -0.045604315377423335, dphi_k_st: 0.04229601711113219, dphi_k_sw: -0.009266636601104758, dphi_a_st: -0.008544570477415272, bias: -0.4683880300059683}
      inter_leg: {phi_t_st: -0.032127341196845405, phi_il: -0.010007634316765164, phi_k_st: 0.07340868228705894, phi_k_sw: -0.11536499513213054, phi_a_st: 0.03471577122906804, dphi_il: -0.1723593468922489, bias: 0.4878674714306076}
      stance_knee: {phi_k_st: 0.0001230282087682109, dphi_k_st: 0.08585240681482703, bias: 0.07267049139658836}
      swing_knee: {phi_k_sw: 0.07964930391735954, dphi_k_sw: -0.011926904649613896, bias: -0.14905529281765054}
      stance_ankle: {phi_b: -0.03272395172499476, phi_k_st: 0.006181854255167193, phi_a_st: 0.030168032416759208, phi_a_sw: 0.08420872639119738, dphi_t_st: -0.053009685574187705, dphi_il: -0.03515891398961225, dphi_k_st: 0.0184652469300765, dphi_a_st: 0.0032524260388571103, dphi_a_sw: -0.01070207210161625, bias: -0.5328289698153917}
      swing_ankle: {phi_a_sw: -0.054108799644869726, dphi_a_sw: -0.05950050382122808, bias: 0.04101891719629618}
      hip_adduction: {phi_a_st: 0.1384229428391933, dphi_a_st: -0.031614878087015866, phi_roll: 0.01829666143013243, phi_yaw: -0.11107408842183723, phi_add: 0.08267420751103625, dphi_roll: 0.13868638189583143, dphi_yaw: 0.0746685929063789, dphi_add: -0.10097903197901247, bias: 0.19783649866254083}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000774902752934, inter_leg: 1.0792523985581886, stance_knee: 0.9717229433671796, swing_knee: 0.856633927463874, stance_ankle: 1.0498235696641107, swing_ankle: 1.0306593655273975, hip_adduction: 1.0015738194193555}
    pd_gains:
      upper_body: {kp: 36.858741389205846, kd: 1.1139017872484231}
      inter_leg: {kp: 28.02578435910329, kd: 0.2147759556289183}
      stance_knee: {kp: 39.63402934296423, kd: 1.3236450625240697}
      swing_knee: {kp: 2.7402565764593256, kd: 0.07015478721536457}
      stance_ankle: {kp: 34.47057113311796, kd: 0.3853191803517165}
      swing_ankle: {kp: 6.700201593059591, kd: 0.45091728288385285}
      hip_adduction: {kp: 15.533470763332263, kd: 1.079780577223228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060028722314947186, phi_a_st: -0.17354854485167373, dphi_b: -0.025749323506502546, dphi_k_st: 0.04214468732160564, dphi_k_sw: -0.013008106500477516, dphi_a_st: -0.020597840634145322, bias: -0.420984929899643}
      inter_leg: {phi_t_st: -0.029289324682966186, phi_il: -0.013930696377036943, phi_k_st: 0.052882343901724645, phi_k_sw: -0.14922923905588042, phi_a_st: 0.051615362039212506, dphi_il: -0.1884146800856283, bias: 0.506346417641951}
      stance_knee: {phi_k_st: 0.006322442213061812, dphi_k_st: 0.06079803786144472, bias: 0.07527239608526676}
      swing_knee: {phi_k_sw: 0.09079385073146587, dphi_k_sw: -0.0107680313057354, bias: -0.14566861631042644}
      stance_ankle: {phi_b: -0.037358092170114085, phi_k_st: 0.012959125241695096, phi_a_st: 0.02684776705573851, phi_a_sw: 0.0727713692409099, dphi_t_st: -0.024229397734534728, dphi_il: -0.02931129119058719, dphi_k_st: -0.010560149000077075, dphi_a_st: 0.03989171992558242, dphi_a_sw: 0.006855605979160143, bias: -0.5403905938478909}
      swing_ankle: {phi_a_sw: -0.019120495754005557, dphi_a_sw: -0.00842139159773235, bias: 0.050796975007331976}
      hip_adduction: {phi_a_st: 0.11886500719611846, dphi_a_st: -0.0698810798722248, phi_roll: 0.040072369247636, phi_yaw: -0.1326442545068452, phi_add: 0.09439987386866655, dphi_roll: 0.09329538580748549, dphi_yaw: 0.06800490268749078, dphi_add: -0.09162664491212007, bias: 0.21063328998250955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219983063781366, inter_leg: 1.0111207083080673, stance_knee: 0.9900518002524674, swing_knee: 0.8484887851558846, stance_ankle: 1.0457117909418565, swing_ankle: 1.0161647263661004, hip_adduction: 1.0151796381913072}
    pd_gains:
      upper_body: {kp: 36.85934654279547, kd: 1.11835077257096}
      inter_leg: {kp: 28.04665817932267, kd: 0.21882439386858674}
      stance_knee: {kp: 39.64341838532298, kd: 1.3249606495493704}
      swing_knee: {kp: 2.764721071936983, kd: 0.11167632493761172}
      stance_ankle: {kp: 34.47837097474319, kd: 0.3731762300780885}
      swing_ankle: {kp: 6.7718908003796505, kd: 0.4325712057893463}
      hip_adduction: {kp: 15.524638472206695, kd: 1.0768330376177395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05116469240694642, phi_a_st: -0.18824443820124717, dphi_b: -0.03397312672182651, dphi_k_st: 0.08506235592650384, dphi_k_sw: -0.013097763836223823, dphi_a_st: 0.00017831038114076835, bias: -0.46262345177166725}
      inter_leg: {phi_t_st: -0.03384837843830992, phi_il: -0.006541985346075122, phi_k_st: 0.05764550301110493, phi_k_sw: -0.14464248088991447, phi_a_st: 0.06582362784547373, dphi_il: -0.13660329451820488, bias: 0.4911697843061927}
      stance_knee: {phi_k_st: 0.020584786189801186, dphi_k_st: 0.05938461025658719, bias: 0.05891662577028143}
      swing_knee: {phi_k_sw: 0.08864111609347437, dphi_k_sw: -0.028397497696018518, bias: -0.13976877271929966}
      stance_ankle: {phi_b: -0.03306004597995455, phi_k_st: 0.025020702536092794, phi_a_st: 0.03495669643728329, phi_a_sw: 0.11705754048668371, dphi_t_st: -0.05294792174952817, dphi_il: -0.039478968690390845, dphi_k_st: 0.029921945257764215, dphi_a_st: -0.0007285469073613614, dphi_a_sw: -0.004847759082501596, bias: -0.5391082583545481}
      swing_ankle: {phi_a_sw: -0.040701383416242486, dphi_a_sw: -0.04624217782139947, bias: 0.04513345350094316}
      hip_adduction: {phi_a_st: 0.11616464359165783, dphi_a_st: -0.03860800006422074, phi_roll: -0.019795465529437513, phi_yaw: -0.12989036433219114, phi_add: 0.09720628809943031, dphi_roll: 0.1025623403104026, dphi_yaw: 0.0747760970636178, dphi_add: -0.09756437698273163, bias: 0.17170535152806882}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9983366915602994, inter_leg: 1.0746946459385271, stance_knee: 0.9246620638998885, swing_knee: 0.8601540059214364, stance_ankle: 1.0420110797791462, swing_ankle: 1.0202656745372194, hip_adduction: 0.9896814190950455}
    pd_gains:
      upper_body: {kp: 36.87506342602734, kd: 1.1311961639731243}
      inter_leg: {kp: 28.04425345710169, kd: 0.21149984664850544}
      stance_knee: {kp: 39.63858002472874, kd: 1.3028178094966676}
      swing_knee: {kp: 2.775758783709428, kd: 0.11884990737597391}
      stance_ankle: {kp: 34.46118013259065, kd: 0.36038983442789263}
      swing_ankle: {kp: 6.782739058692882, kd: 0.44175364779543674}
      hip_adduction: {kp: 15.528839580982751, kd: 1.073244393735958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058106992469976575, phi_a_st: -0.18704431029021062, dphi_b: -0.05652653508546456, dphi_k_st: 0.08311180306740731, dphi_k_sw: -0.015717033915841432, dphi_a_st: -0.011834843563480102, bias: -0.4601981377142567}
      inter_leg: {phi_t_st: -0.034394773716002976, phi_il: -0.014054369002069357, phi_k_st: 0.062486592014882804, phi_k_sw: -0.15063380614826466, phi_a_st: 0.05298702097042881, dphi_il: -0.14703755635317275, bias: 0.4940979301297981}
      stance_knee: {phi_k_st: 0.006546855419812689, dphi_k_st: 0.08481472361770007, bias: 0.07840869977141361}
      swing_knee: {phi_k_sw: 0.08448946935651835, dphi_k_sw: -0.02392586962200896, bias: -0.1284751542426225}
      stance_ankle: {phi_b: -0.03587651812548681, phi_k_st: 0.0035038948650189077, phi_a_st: 0.012422919560824102, phi_a_sw: 0.10430561783000021, dphi_t_st: -0.07233542055472629, dphi_il: -0.03747008530228696, dphi_k_st: 0.02536132341544752, dphi_a_st: 0.019868700726243135, dphi_a_sw: 0.019285642174351993, bias: -0.5347248240119908}
      swing_ankle: {phi_a_sw: -0.055422003765847314, dphi_a_sw: -0.03282024664218985, bias: 0.047272637802551205}
      hip_adduction: {phi_a_st: 0.13233884701642382, dphi_a_st: -0.027690411560232442, phi_roll: 0.016842474101020015, phi_yaw: -0.1285962839924525, phi_add: 0.11401134138615494, dphi_roll: 0.12306546972313141, dphi_yaw: 0.07568658462648634, dphi_add: -0.08777530689502872, bias: 0.19340391444552624}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148172131680243, inter_leg: 1.0131175081175228, stance_knee: 1.0023814646987108, swing_knee: 0.8537356383282231, stance_ankle: 1.0134769499474858, swing_ankle: 1.0163127040331028, hip_adduction: 1.0118518734779105}
    pd_gains:
      upper_body: {kp: 36.859771218386456, kd: 1.1097904375817391}
      inter_leg: {kp: 28.044547429718165, kd: 0.20412485084571372}
      stance_knee: {kp: 39.62606971488748, kd: 1.307441197445645}
      swing_knee: {kp: 2.774933399347671, kd: 0.1110631201378581}
      stance_ankle: {kp: 34.45504593514798, kd: 0.3869779577029687}
      swing_ankle: {kp: 6.794073272309722, kd: 0.4464123169341647}
      hip_adduction: {kp: 15.523430499872994, kd: 1.0349330737646516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05830120123033425, phi_a_st: -0.17860790538913623, dphi_b: -0.04330884681862303, dphi_k_st: 0.057519015548288095, dphi_k_sw: -0.018276543145182178, dphi_a_st: -0.008599039787123758, bias: -0.4549675522163125}
      inter_leg: {phi_t_st: -0.029823680831540654, phi_il: -0.0025368133751506117, phi_k_st: 0.04635999181285773, phi_k_sw: -0.147212286737418, phi_a_st: 0.06866053355603495, dphi_il: -0.14938713500578132, bias: 0.502137049752263}
      stance_knee: {phi_k_st: 0.0061868187795838915, dphi_k_st: 0.05590907228940741, bias: 0.05671783121813316}
      swing_knee: {phi_k_sw: 0.08383558225981186, dphi_k_sw: -0.022653047344354915, bias: -0.13685157935600073}
      stance_ankle: {phi_b: -0.04394700335904107, phi_k_st: 0.029115799429586482, phi_a_st: 0.012963380697539878, phi_a_sw: 0.1069384050774053, dphi_t_st: -0.04557674617962226, dphi_il: -0.04732152798280083, dphi_k_st: -0.01533717060048268, dphi_a_st: 0.023593538488916942, dphi_a_sw: 0.016435378083780414, bias: -0.5296048134730771}
      swing_ankle: {phi_a_sw: -0.05535345555807959, dphi_a_sw: -0.05928948082840106, bias: 0.05892686714371388}
      hip_adduction: {phi_a_st: 0.16738980932727848, dphi_a_st: -0.02911086588926679, phi_roll: -0.0072538227795918, phi_yaw: -0.11887051639035519, phi_add: 0.10237809531097736, dphi_roll: 0.10672151620634214, dphi_yaw: 0.05966925525012008, dphi_add: -0.09182248479772323, bias: 0.20699664135384035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224272785145696, inter_leg: 1.0015720894108167, stance_knee: 0.9859613758585645, swing_knee: 0.8604500212202332, stance_ankle: 1.041383051895997, swing_ankle: 1.007226914926451, hip_adduction: 1.0079690216995032}
    pd_gains:
      upper_body: {kp: 36.85641070236269, kd: 1.1004474436694782}
      inter_leg: {kp: 28.04539684808828, kd: 0.19235851178059474}
      stance_knee: {kp: 39.632199239343784, kd: 1.3233182183026824}
      swing_knee: {kp: 2.7406772904532235, kd: 0.11352943628753018}
      stance_ankle: {kp: 34.46242730420089, kd: 0.3722113132203069}
      swing_ankle: {kp: 6.7849634966351005, kd: 0.44047724091189894}
      hip_adduction: {kp: 15.526270878106043, kd: 1.066398004029941}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059317869412470664, phi_a_st: -0.1878394124004503, dphi_b: -0.03457693152350862, dphi_k_st: 0.06068200080744018, dphi_k_sw: -0.012905562051469689, dphi_a_st: -0.016588280258409936, bias: -0.4632317129110229}
      inter_leg: {phi_t_st: -0.04939261660910385, phi_il: 0.00327806439436104, phi_k_st: 0.04741837628892984, phi_k_sw: -0.15742182894219928, phi_a_st: 0.06341169139707302, dphi_il: -0.15122625250380997, bias: 0.4772428700967}
      stance_knee: {phi_k_st: 0.019304454238956197, dphi_k_st: 0.08002590170529686, bias: 0.06853135338224428}
      swing_knee: {phi_k_sw: 0.08138206359914316, dphi_k_sw: 0.008444587879360272, bias: -0.13082887727088788}
      stance_ankle: {phi_b: -0.05816237724599576, phi_k_st: -0.0014469024783800373, phi_a_st: 0.02415394083895244, phi_a_sw: 0.09551005769830519, dphi_t_st: -0.06433701154491156, dphi_il: -0.029183671427828406, dphi_k_st: -0.0017855922593041531, dphi_a_st: -0.004757300284630769, dphi_a_sw: 0.008673094301182729, bias: -0.54229086167188}
      swing_ankle: {phi_a_sw: -0.042637477034014916, dphi_a_sw: -0.0350243904705417, bias: 0.07234045982746538}
      hip_adduction: {phi_a_st: 0.15311873064734263, dphi_a_st: -0.0248224212243097, phi_roll: 0.02667506868192908, phi_yaw: -0.1155237414084121, phi_add: 0.10201731981348357, dphi_roll: 0.10681438156487262, dphi_yaw: 0.08430825290779134, dphi_add: -0.0886902345917197, bias: 0.19063763627687355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9298782230945487, inter_leg: 0.9988318034510312, stance_knee: 0.9864223960812069, swing_knee: 0.84353630583279, stance_ankle: 1.0426684446846768, swing_ankle: 1.0155995334392993, hip_adduction: 1.0109697927537322}
    pd_gains:
      upper_body: {kp: 36.87024117498213, kd: 1.104697041512015}
      inter_leg: {kp: 28.029133901042293, kd: 0.19171795619325888}
      stance_knee: {kp: 39.63745664621502, kd: 1.316878648507483}
      swing_knee: {kp: 2.743828118451575, kd: 0.10928279232673845}
      stance_ankle: {kp: 34.46705286225112, kd: 0.37650309830184125}
      swing_ankle: {kp: 6.781602611276556, kd: 0.441319871529369}
      hip_adduction: {kp: 15.524245622628824, kd: 1.0579346533070264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05770296806403601, phi_a_st: -0.16217519565984145, dphi_b: -0.045795436975229156, dphi_k_st: 0.08048860698665264, dphi_k_sw: -0.026413893827286747, dphi_a_st: 0.004944000659243665, bias: -0.4669990311684986}
      inter_leg: {phi_t_st: -0.0301084103964846, phi_il: 0.01083993228974009, phi_k_st: 0.050602700465490986, phi_k_sw: -0.14300819557128108, phi_a_st: 0.07902316130294905, dphi_il: -0.14677268605278196, bias: 0.4811520724708554}
      stance_knee: {phi_k_st: 0.024606461773883388, dphi_k_st: 0.05802510371166338, bias: 0.05751588443632322}
      swing_knee: {phi_k_sw: 0.08510374949318257, dphi_k_sw: -0.02471391118774929, bias: -0.12545576309678863}
      stance_ankle: {phi_b: -0.052922647554841745, phi_k_st: 0.002943536244629191, phi_a_st: 0.02373709877253792, phi_a_sw: 0.12988253408717673, dphi_t_st: -0.053255506702415904, dphi_il: -0.049087987867483536, dphi_k_st: 0.03246228813649502, dphi_a_st: 0.009161774458946451, dphi_a_sw: -0.001491337339200821, bias: -0.5260671043033345}
      swing_ankle: {phi_a_sw: -0.04199909399005788, dphi_a_sw: -0.0381539929273868, bias: 0.05942443709476322}
      hip_adduction: {phi_a_st: 0.12312072617091598, dphi_a_st: -0.04994307437480562, phi_roll: 0.06776093901880753, phi_yaw: -0.12587272568828134, phi_add: 0.09203725875698913, dphi_roll: 0.0938814242162572, dphi_yaw: 0.07305670985780591, dphi_add: -0.08520320952210798, bias: 0.1598664058719826}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9901319036062485, inter_leg: 0.9948910328084997, stance_knee: 1.0087525397162833, swing_knee: 0.8193218901144702, stance_ankle: 1.013375949604776, swing_ankle: 1.021007930027646, hip_adduction: 1.0075442281389928}
    pd_gains:
      upper_body: {kp: 36.84907292671486, kd: 1.1078423086251592}
      inter_leg: {kp: 28.028251926956017, kd: 0.18244600201742336}
      stance_knee: {kp: 39.64887032907424, kd: 1.3343588748247983}
      swing_knee: {kp: 2.7641935874104524, kd: 0.12355509596284261}
      stance_ankle: {kp: 34.46704342662837, kd: 0.3846065652912291}
      swing_ankle: {kp: 6.69645853742311, kd: 0.47117966073937856}
      hip_adduction: {kp: 15.520956460043072, kd: 1.060006298752259}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06285271073888977, phi_a_st: -0.1860916552565852, dphi_b: -0.02542786637722168, dphi_k_st: 0.045838712389622394, dphi_k_sw: -0.007878380839062893, dphi_a_st: 0.0008413838682159885, bias: -0.44025753176902527}
      inter_leg: {phi_t_st: -0.054918279766574665, phi_il: -0.012101007897524697, phi_k_st: 0.07180280041734179, phi_k_sw: -0.14438168165272494, phi_a_st: 0.06202357715823124, dphi_il: -0.168404268729962, bias: 0.4891638633719522}
      stance_knee: {phi_k_st: -0.006308592057105481, dphi_k_st: 0.056548829240808354, bias: 0.07350028921695918}
      swing_knee: {phi_k_sw: 0.0647326064414644, dphi_k_sw: -0.017899922492146173, bias: -0.14640544215806467}
      stance_ankle: {phi_b: -0.036711846785700254, phi_k_st: 0.018327486149917072, phi_a_st: 0.02633575221548532, phi_a_sw: 0.12143872161024216, dphi_t_st: -0.023198055633284958, dphi_il: -0.029180519027707318, dphi_k_st: 0.026990503563486513, dphi_a_st: 0.01187110388545064, dphi_a_sw: -0.00165166030134752, bias: -0.5168268301484773}
      swing_ankle: {phi_a_sw: -0.055322931646473804, dphi_a_sw: -0.05715980628345991, bias: 0.03329408052812663}
      hip_adduction: {phi_a_st: 0.15195816251921102, dphi_a_st: -0.07419732223961129, phi_roll: 0.013366414869214227, phi_yaw: -0.1288817376716233, phi_add: 0.10426660216453855, dphi_roll: 0.13006564145744837, dphi_yaw: 0.07293591072480196, dphi_add: -0.10021393811355263, bias: 0.202064390337841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9921473340664633, inter_leg: 1.0774420130485798, stance_knee: 1.0038656461572824, swing_knee: 0.8585842715122074, stance_ankle: 1.0512695292587346, swing_ankle: 1.0171779841667092, hip_adduction: 1.0086167931404515}
    pd_gains:
      upper_body: {kp: 36.86395988712873, kd: 1.111544426050435}
      inter_leg: {kp: 28.102390421616274, kd: 0.21339234254157052}
      stance_knee: {kp: 39.6525341996695, kd: 1.3176494071979945}
      swing_knee: {kp: 2.7412076014332465, kd: 0.10335695737475128}
      stance_ankle: {kp: 34.490078919229006, kd: 0.40446149179295}
      swing_ankle: {kp: 6.804944749494582, kd: 0.4205118048616928}
      hip_adduction: {kp: 15.526239562025292, kd: 1.0718985458662655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06812163226016893, phi_a_st: -0.19765653144238018, dphi_b: -0.03142437711348764, dphi_k_st: 0.06951676397096612, dphi_k_sw: -0.02612298074293848, dphi_a_st: 0.004123775534693456, bias: -0.45788290372795976}
      inter_leg: {phi_t_st: -0.03594268839600257, phi_il: -0.0109070765439005, phi_k_st: 0.04993209935300552, phi_k_sw: -0.16707589127846972, phi_a_st: 0.052620294386976414, dphi_il: -0.1295130496496212, bias: 0.4950584871909725}
      stance_knee: {phi_k_st: 0.027857403319405734, dphi_k_st: 0.059259111127438195, bias: 0.06813451353017903}
      swing_knee: {phi_k_sw: 0.08861325346557579, dphi_k_sw: -0.025839609346227768, bias: -0.1399511319648354}
      stance_ankle: {phi_b: -0.02557543355380646, phi_k_st: 0.02313049495932634, phi_a_st: 0.0678055053881462, phi_a_sw: 0.10948113177835313, dphi_t_st: -0.06334797831796714, dphi_il: -0.040988510767833906, dphi_k_st: -0.005814567473069926, dphi_a_st: 0.011174853732255248, dphi_a_sw: -0.008792781719727145, bias: -0.5165122599780726}
      swing_ankle: {phi_a_sw: -0.08166957445845346, dphi_a_sw: -0.021812001314545332, bias: 0.0431634718600757}
      hip_adduction: {phi_a_st: 0.12044468259896525, dphi_a_st: -0.06954793167348275, phi_roll: -0.03279256324681801, phi_yaw: -0.12469187086506832, phi_add: 0.0640035234628339, dphi_roll: 0.1125628073741889, dphi_yaw: 0.08614930422166214, dphi_add: -0.09527116389966202, bias: 0.16662443912446487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.995492510335893, inter_leg: 1.0782945542818976, stance_knee: 1.0064510279134353, swing_knee: 0.862135299403072, stance_ankle: 1.0598343505767391, swing_ankle: 1.014728885374373, hip_adduction: 1.0010951473324456}
    pd_gains:
      upper_body: {kp: 36.871041244405454, kd: 1.1120061530720182}
      inter_leg: {kp: 28.040141918726704, kd: 0.2090081609370582}
      stance_knee: {kp: 39.637714678000705, kd: 1.310157503648544}
      swing_knee: {kp: 2.7723125363005097, kd: 0.10103928185978552}
      stance_ankle: {kp: 34.45173350793215, kd: 0.41347926036945526}
      swing_ankle: {kp: 6.81490194548248, kd: 0.4466894012063935}
      hip_adduction: {kp: 15.539727058329705, kd: 1.0682064485622562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04954272440208369, phi_a_st: -0.19548214968858912, dphi_b: -0.036219646104491736, dphi_k_st: 0.07277830313431587, dphi_k_sw: -0.015764647867739897, dphi_a_st: -0.017498941702012306, bias: -0.46475375412262976}
      inter_leg: {phi_t_st: -0.026264223140759012, phi_il: 0.0014216881143739304, phi_k_st: 0.057224448293883304, phi_k_sw: -0.15065537456858, phi_a_st: 0.058467762965073646, dphi_il: -0.12138143249228459, bias: 0.5078067461040556}
      stance_knee: {phi_k_st: 0.027410823685615773, dphi_k_st: 0.03568602495177259, bias: 0.06847081678727687}
      swing_knee: {phi_k_sw: 0.07937986538948984, dphi_k_sw: -0.031394320902959294, bias: -0.14449460004793663}
      stance_ankle: {phi_b: -0.018080536660630017, phi_k_st: 0.008148653136175367, phi_a_st: 0.02114391654138579, phi_a_sw: 0.09920933361666423, dphi_t_st: -0.0637464602341362, dphi_il: -0.02408930670464584, dphi_k_st: -0.003894116061738777, dphi_a_st: 0.042432584283316414, dphi_a_sw: 0.009934703150435794, bias: -0.5425576733926866}
      swing_ankle: {phi_a_sw: -0.07256434649065724, dphi_a_sw: -0.036160389494375375, bias: 0.03397775780547434}
      hip_adduction: {phi_a_st: 0.11511282588160182, dphi_a_st: -0.05590045099456252, phi_roll: -0.008197815384651695, phi_yaw: -0.13186382032887448, phi_add: 0.1115391189056408, dphi_roll: 0.09223269969947408, dphi_yaw: 0.08033486903130597, dphi_add: -0.08812239575325072, bias: 0.18327171003740478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9987540338910867, inter_leg: 1.078010622274095, stance_knee: 1.00422546408926, swing_knee: 0.8586006514044543, stance_ankle: 1.0412482889970447, swing_ankle: 1.0167749404337674, hip_adduction: 1.0041867144183916}
    pd_gains:
      upper_body: {kp: 36.86578567476994, kd: 1.1271558203570677}
      inter_leg: {kp: 28.107705368045856, kd: 0.21668563007426536}
      stance_knee: {kp: 39.6531075741592, kd: 1.314995811693532}
      swing_knee: {kp: 2.7336796575093225, kd: 0.10352798437470191}
      stance_ankle: {kp: 34.4524589018622, kd: 0.4106007881903116}
      swing_ankle: {kp: 6.784990348151627, kd: 0.45138846964080315}
      hip_adduction: {kp: 15.527039271738017, kd: 1.0797386521544028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06417802496369701, phi_a_st: -0.18768478890876433, dphi_b: -0.037863605445318124, dphi_k_st: 0.07417369397284736, dphi_k_sw: -0.012861662402499774, dphi_a_st: -0.00288621740952397, bias: -0.45474294833295575}
      inter_leg: {phi_t_st: -0.02547582477358358, phi_il: -0.0048267518010034005, phi_k_st: 0.0485901280930175, phi_k_sw: -0.14516998073480708, phi_a_st: 0.06929947192224235, dphi_il: -0.12412452185941629, bias: 0.48329009947316887}
      stance_knee: {phi_k_st: -0.011514660434978969, dphi_k_st: 0.06053250962855267, bias: 0.06800389569290555}
      swing_knee: {phi_k_sw: 0.07913943284511148, dphi_k_sw: -0.022114615006909314, bias: -0.13789908749290286}
      stance_ankle: {phi_b: -0.021838929433149412, phi_k_st: 0.009253762848824934, phi_a_st: 0.015769669895290803, phi_a_sw: 0.0912888284493751, dphi_t_st: -0.06453642642995516, dphi_il: -0.037427751361084456, dphi_k_st: -0.021145955080556767, dphi_a_st: 0.01365557556555082, dphi_a_sw: -0.009859026430958503, bias: -0.524173885414963}
      swing_ankle: {phi_a_sw: -0.07829330248578, dphi_a_sw: -0.02690807808646143, bias: 0.03007576245198907}
      hip_adduction: {phi_a_st: 0.1117717120465598, dphi_a_st: -0.056445506026788224, phi_roll: -0.013778765101259988, phi_yaw: -0.11968007162913422, phi_add: 0.09956720040664437, dphi_roll: 0.13760675015143872, dphi_yaw: 0.09071956590137192, dphi_add: -0.09366316258581027, bias: 0.1646050876869736}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350032372408146, inter_leg: 0.9892556161823987, stance_knee: 0.9929918537950551, swing_knee: 0.8535001873969487, stance_ankle: 1.0351652889599805, swing_ankle: 1.00818970201406, hip_adduction: 1.0080937108316288}
    pd_gains:
      upper_body: {kp: 36.86135279923086, kd: 1.1187259328268278}
      inter_leg: {kp: 28.038285469335964, kd: 0.2063535744805597}
      stance_knee: {kp: 39.63198029442772, kd: 1.310468694489839}
      swing_knee: {kp: 2.7712100406963005, kd: 0.09815269304778068}
      stance_ankle: {kp: 34.45827366062281, kd: 0.3747494533755066}
      swing_ankle: {kp: 6.805829280149269, kd: 0.43943762005741704}
      hip_adduction: {kp: 15.517569285223775, kd: 1.0573527016671562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05033328199531976, phi_a_st: -0.19043163589710654, dphi_b: -0.04588512431662643, dphi_k_st: 0.06810647333592088, dphi_k_sw: -0.00704443501771192, dphi_a_st: -0.011830645141531702, bias: -0.4754603637087885}
      inter_leg: {phi_t_st: -0.0376246488287174, phi_il: 0.0069281575870874645, phi_k_st: 0.04851544008278638, phi_k_sw: -0.15539151116606542, phi_a_st: 0.05019401566131191, dphi_il: -0.16872064973854262, bias: 0.4713697235890593}
      stance_knee: {phi_k_st: 0.02121382175534834, dphi_k_st: 0.06582716360434333, bias: 0.049763148239269014}
      swing_knee: {phi_k_sw: 0.09122871065579485, dphi_k_sw: 0.02114014767414946, bias: -0.1291833867784253}
      stance_ankle: {phi_b: -0.03743492521395829, phi_k_st: 0.014302360194338191, phi_a_st: 0.028248652287777218, phi_a_sw: 0.10013063932789866, dphi_t_st: -0.029451027853646478, dphi_il: -0.038450795666496285, dphi_k_st: -0.010413184368979414, dphi_a_st: 0.0013093507668941531, dphi_a_sw: 0.004520801748301127, bias: -0.5260465251023264}
      swing_ankle: {phi_a_sw: -0.058506169659289835, dphi_a_sw: -0.04856691065450192, bias: 0.05504926879473133}
      hip_adduction: {phi_a_st: 0.14679045634634347, dphi_a_st: -0.06520894297050642, phi_roll: -0.017798051864794842, phi_yaw: -0.12134653103029164, phi_add: 0.10061407122522258, dphi_roll: 0.09515685713717245, dphi_yaw: 0.08502448803652944, dphi_add: -0.09288831217194243, bias: 0.1998172103451278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.918419226458611, inter_leg: 1.0030590753760018, stance_knee: 0.9789837144415463, swing_knee: 0.8641106801343068, stance_ankle: 1.0359406735992016, swing_ankle: 1.0329684015418341, hip_adduction: 1.0096130092074418}
    pd_gains:
      upper_body: {kp: 36.8552604655683, kd: 1.1024319430232974}
      inter_leg: {kp: 28.03622091631693, kd: 0.16552690874749398}
      stance_knee: {kp: 39.63353995474275, kd: 1.322445037022963}
      swing_knee: {kp: 2.767772950347354, kd: 0.09627404251892209}
      stance_ankle: {kp: 34.45813700115988, kd: 0.3766995757181146}
      swing_ankle: {kp: 6.696979007579525, kd: 0.44373834911061666}
      hip_adduction: {kp: 15.527106795900048, kd: 1.0431596851511558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04437358140363625, phi_a_st: -0.18194296441433627, dphi_b: -0.026900843038865002, dphi_k_st: 0.08499838634079328, dphi_k_sw: -0.007659585453413552, dphi_a_st: -0.015770070796707534, bias: -0.4215308099189149}
      inter_leg: {phi_t_st: -0.03961887848270345, phi_il: -0.021758366724202793, phi_k_st: 0.0629033418076398, phi_k_sw: -0.1536762055162104, phi_a_st: 0.061596522164706013, dphi_il: -0.1960352002511487, bias: 0.5044128229308988}
      stance_knee: {phi_k_st: 0.010401854568706272, dphi_k_st: 0.05691449849973365, bias: 0.06588327830854797}
      swing_knee: {phi_k_sw: 0.10258965813455771, dphi_k_sw: -0.026944535902490123, bias: -0.13049093781435625}
      stance_ankle: {phi_b: -0.04001670844862388, phi_k_st: 0.01588308689823634, phi_a_st: 0.02484600677922807, phi_a_sw: 0.07854649773833176, dphi_t_st: -0.07093635206926924, dphi_il: -0.0182693343256983, dphi_k_st: -0.0039917962516338185, dphi_a_st: -0.0060348523207158136, dphi_a_sw: 0.0011972007281909284, bias: -0.539544333921435}
      swing_ankle: {phi_a_sw: -0.020917978876439574, dphi_a_sw: -0.05791633679898465, bias: 0.051841278351443434}
      hip_adduction: {phi_a_st: 0.11494891752472834, dphi_a_st: -0.02307701108302063, phi_roll: 0.01816114793639756, phi_yaw: -0.11330672443694896, phi_add: 0.09674272336183666, dphi_roll: 0.11554379534905608, dphi_yaw: 0.0683016965453771, dphi_add: -0.10208282403347145, bias: 0.21492150694154002}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9900794837454071, inter_leg: 0.9957071283615534, stance_knee: 0.9613300092742421, swing_knee: 0.8410550928353708, stance_ankle: 1.0299002162966866, swing_ankle: 1.0181179869248302, hip_adduction: 1.0213523431421951}
    pd_gains:
      upper_body: {kp: 36.854402335739174, kd: 1.1094727610378172}
      inter_leg: {kp: 28.034513303631655, kd: 0.19217937367709112}
      stance_knee: {kp: 39.64045864699583, kd: 1.3236355423512973}
      swing_knee: {kp: 2.7522243719903403, kd: 0.07475039390674686}
      stance_ankle: {kp: 34.44389951266718, kd: 0.37662159742322704}
      swing_ankle: {kp: 6.715558747095928, kd: 0.4648638885060383}
      hip_adduction: {kp: 15.527786968182067, kd: 1.059547560542931}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04184695934709779, phi_a_st: -0.17729349430665214, dphi_b: -0.0398025921153796, dphi_k_st: 0.039943292898352835, dphi_k_sw: 0.006937126463516531, dphi_a_st: -0.017245443671471492, bias: -0.43666392912877683}
      inter_leg: {phi_t_st: -0.05845490188896279, phi_il: -0.026733061723661074, phi_k_st: 0.06812230758638689, phi_k_sw: -0.13432070176873329, phi_a_st: 0.06403178487929381, dphi_il: -0.19801999306640156, bias: 0.5142035770222187}
      stance_knee: {phi_k_st: -0.004010323706917466, dphi_k_st: 0.060779668043708567, bias: 0.08230978410743543}
      swing_knee: {phi_k_sw: 0.10479653613972248, dphi_k_sw: -0.0054466501866505404, bias: -0.13285802224610826}
      stance_ankle: {phi_b: -0.046563356289077325, phi_k_st: 0.017228817711631286, phi_a_st: 0.038337499081408294, phi_a_sw: 0.0885931973293793, dphi_t_st: -0.018851822125480953, dphi_il: -0.017274984963407253, dphi_k_st: 0.03366666757086149, dphi_a_st: 0.005417132781418836, dphi_a_sw: 0.007342678402956392, bias: -0.5320728630387724}
      swing_ankle: {phi_a_sw: -0.03422021662872558, dphi_a_sw: -0.06271121131036533, bias: 0.04191883105098096}
      hip_adduction: {phi_a_st: 0.1370703318617492, dphi_a_st: -0.06900883202400632, phi_roll: 0.010552413745638967, phi_yaw: -0.12362950602784294, phi_add: 0.08855819077141178, dphi_roll: 0.13280387492156204, dphi_yaw: 0.07737896920583326, dphi_add: -0.09677610582057157, bias: 0.2064571535346706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9223160897068543, inter_leg: 0.9999524966072547, stance_knee: 0.9319597401073213, swing_knee: 0.8446457548862485, stance_ankle: 1.0389427370553446, swing_ankle: 1.0131968515855654, hip_adduction: 1.0182717457129622}
    pd_gains:
      upper_body: {kp: 36.860474720318436, kd: 1.1199317589740214}
      inter_leg: {kp: 28.045341085335384, kd: 0.2121773924476765}
      stance_knee: {kp: 39.62605537844516, kd: 1.310268003733644}
      swing_knee: {kp: 2.767350915566086, kd: 0.09967663024212553}
      stance_ankle: {kp: 34.47558469131729, kd: 0.3803725079066835}
      swing_ankle: {kp: 6.792322212177568, kd: 0.4125234041527828}
      hip_adduction: {kp: 15.541586549793326, kd: 1.0309030556786778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050470058495917444, phi_a_st: -0.17710497553541404, dphi_b: -0.03690837622630594, dphi_k_st: 0.07660518435697866, dphi_k_sw: -0.018340860565172368, dphi_a_st: -0.016805594542489144, bias: -0.4599985053415532}
      inter_leg: {phi_t_st: -0.031680465393218504, phi_il: -0.00942173899315723, phi_k_st: 0.03695356446764359, phi_k_sw: -0.14399920485649909, phi_a_st: 0.07239889147025191, dphi_il: -0.15616819701558415, bias: 0.49173153110267875}
      stance_knee: {phi_k_st: 0.00721240257690316, dphi_k_st: 0.054534778464770325, bias: 0.06610403610543754}
      swing_knee: {phi_k_sw: 0.09616997724669274, dphi_k_sw: -0.02205823862514275, bias: -0.12377051208009267}
      stance_ankle: {phi_b: -0.04853156066940525, phi_k_st: 0.008263622601294606, phi_a_st: 0.0188103066085084, phi_a_sw: 0.09679572383752538, dphi_t_st: -0.06888836454783845, dphi_il: -0.05071459840796959, dphi_k_st: 0.008927014762543001, dphi_a_st: 0.015332116017407166, dphi_a_sw: -0.013392681410268382, bias: -0.5452730258732845}
      swing_ankle: {phi_a_sw: -0.03989145749839388, dphi_a_sw: -0.06602742902870773, bias: 0.08248464615734391}
      hip_adduction: {phi_a_st: 0.15527947480671028, dphi_a_st: -0.04997474675818969, phi_roll: -0.011955283067651727, phi_yaw: -0.11777296891092752, phi_add: 0.10372233920024745, dphi_roll: 0.11604309591747264, dphi_yaw: 0.07575520503921056, dphi_add: -0.0886258515919596, bias: 0.17137711041853407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248325261729082, inter_leg: 1.0792523985581886, stance_knee: 0.9874272478153705, swing_knee: 0.858523991849348, stance_ankle: 1.0451731941025424, swing_ankle: 1.0139524154879698, hip_adduction: 1.0045098503923928}
    pd_gains:
      upper_body: {kp: 36.863258522967975, kd: 1.1196686686063795}
      inter_leg: {kp: 28.054405743825704, kd: 0.21439423721031792}
      stance_knee: {kp: 39.64299584429394, kd: 1.324693026376163}
      swing_knee: {kp: 2.769660688513383, kd: 0.10189206012331364}
      stance_ankle: {kp: 34.4519728781291, kd: 0.36427944488714525}
      swing_ankle: {kp: 6.778868172599411, kd: 0.4361764305194622}
      hip_adduction: {kp: 15.533362237409278, kd: 1.072252579622323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490803569593509, phi_a_st: -0.19176826379814121, dphi_b: -0.036140125439037316, dphi_k_st: 0.07379063925342128, dphi_k_sw: -0.01362686420306206, dphi_a_st: -0.004012469808590919, bias: -0.4532236980932689}
      inter_leg: {phi_t_st: -0.029289324682966186, phi_il: -0.005606337262052151, phi_k_st: 0.05006403050620608, phi_k_sw: -0.14812803325057602, phi_a_st: 0.05667067097555854, dphi_il: -0.12244527545100285, bias: 0.4912378550824255}
      stance_knee: {phi_k_st: -0.0035570557359251233, dphi_k_st: 0.06006230911103457, bias: 0.05981496350113818}
      swing_knee: {phi_k_sw: 0.08282220772327317, dphi_k_sw: -0.03973898200941474, bias: -0.14122767278849652}
      stance_ankle: {phi_b: -0.026526619543284502, phi_k_st: 0.009284468545689647, phi_a_st: 0.018148114912207382, phi_a_sw: 0.12027840850076778, dphi_t_st: -0.06592138060918863, dphi_il: -0.03930036805966276, dphi_k_st: 0.030061840332176612, dphi_a_st: 0.016285710872140997, dphi_a_sw: 0.013423087183017605, bias: -0.5259586244170307}
      swing_ankle: {phi_a_sw: -0.0416701274135329, dphi_a_sw: -0.04287591733047707, bias: 0.04394270174904311}
      hip_adduction: {phi_a_st: 0.1256621992041644, dphi_a_st: -0.05573445853071469, phi_roll: -0.0032799014302867377, phi_yaw: -0.11311727557257548, phi_add: 0.09468738294500226, dphi_roll: 0.10603730059101259, dphi_yaw: 0.07597933861409992, dphi_add: -0.0810242775135318, bias: 0.1684774956550054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204433089697949, inter_leg: 0.9998710478544495, stance_knee: 1.0097161424578474, swing_knee: 0.8543773808612147, stance_ankle: 1.0168270293096042, swing_ankle: 1.0363129527319237, hip_adduction: 0.9929316727473554}
    pd_gains:
      upper_body: {kp: 36.853086409331446, kd: 1.1093211782026435}
      inter_leg: {kp: 28.044430575151512, kd: 0.1835049578707729}
      stance_knee: {kp: 39.64159815109337, kd: 1.3300538087226528}
      swing_knee: {kp: 2.7672082022205013, kd: 0.1198155595355907}
      stance_ankle: {kp: 34.471437091068225, kd: 0.3857461175745928}
      swing_ankle: {kp: 6.6890818474677225, kd: 0.4280977903100328}
      hip_adduction: {kp: 15.522333775968544, kd: 1.0678709726663054}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05819540329075779, phi_a_st: -0.17741827409248928, dphi_b: -0.024212596772212828, dphi_k_st: 0.09049637101445597, dphi_k_sw: -0.015449323364529319, dphi_a_st: -0.017094151218832582, bias: -0.4706799538269993}
      inter_leg: {phi_t_st: -0.0491828695098358, phi_il: -0.005346831929927683, phi_k_st: 0.04987103019588102, phi_k_sw: -0.14795592948892677, phi_a_st: 0.07156548777585972, dphi_il: -0.14567903266777174, bias: 0.4789622205617392}
      stance_knee: {phi_k_st: -0.014871976997121672, dphi_k_st: 0.04338917459112731, bias: 0.0657929765979401}
      swing_knee: {phi_k_sw: 0.07436959903487232, dphi_k_sw: -0.02003911470236433, bias: -0.14203561428309214}
      stance_ankle: {phi_b: -0.03561927077991678, phi_k_st: 0.018400593509176846, phi_a_st: 0.02414058687784636, phi_a_sw: 0.11964994932331591, dphi_t_st: -0.055994510943069065, dphi_il: -0.027986557685842413, dphi_k_st: 0.018093374857370798, dphi_a_st: 0.011212118119447733, dphi_a_sw: -0.0025201962606781203, bias: -0.5393457123369195}
      swing_ankle: {phi_a_sw: -0.06252972997603526, dphi_a_sw: -0.05921446892958575, bias: 0.03342515556626637}
      hip_adduction: {phi_a_st: 0.15054517201825188, dphi_a_st: -0.02617555048221051, phi_roll: 0.005163087897358, phi_yaw: -0.12994114556923536, phi_add: 0.11216710588519145, dphi_roll: 0.119823556522944, dphi_yaw: 0.0641515587049948, dphi_add: -0.10897325330208482, bias: 0.21566806937163233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9836435906731303, inter_leg: 0.9907930450505794, stance_knee: 0.9755365214076277, swing_knee: 0.8332660761171214, stance_ankle: 1.0387766433632986, swing_ankle: 1.025184506819693, hip_adduction: 1.0038927289549133}
    pd_gains:
      upper_body: {kp: 36.84646510035343, kd: 1.1079846072007191}
      inter_leg: {kp: 28.031704292356412, kd: 0.1966784399126536}
      stance_knee: {kp: 39.6267136680065, kd: 1.3194838907102626}
      swing_knee: {kp: 2.7742744301989455, kd: 0.09584920036221138}
      stance_ankle: {kp: 34.46870579565203, kd: 0.3910879795655924}
      swing_ankle: {kp: 6.699710253463545, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.521909863406984, kd: 1.0593179222972136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05280959080593534, phi_a_st: -0.19027095634018695, dphi_b: -0.04070433040520383, dphi_k_st: 0.04839448914989278, dphi_k_sw: -0.01499752793740525, dphi_a_st: 0.012114420550226207, bias: -0.4468074481307881}
      inter_leg: {phi_t_st: -0.05075282445982418, phi_il: 0.008448708681487388, phi_k_st: 0.05644078787733802, phi_k_sw: -0.11862788223063178, phi_a_st: 0.05794150674382946, dphi_il: -0.1732007037101203, bias: 0.5121543024895786}
      stance_knee: {phi_k_st: 0.0028703379042383766, dphi_k_st: 0.07528150670168739, bias: 0.06526013822149467}
      swing_knee: {phi_k_sw: 0.07085138535353967, dphi_k_sw: 0.01242600964966771, bias: -0.14472448412757183}
      stance_ankle: {phi_b: -0.03465777255178746, phi_k_st: 0.009526708573030538, phi_a_st: 0.027366271535288894, phi_a_sw: 0.10358591155642434, dphi_t_st: -0.03487324299210047, dphi_il: -0.03759140763304306, dphi_k_st: 0.030140877205382076, dphi_a_st: 0.010874560545730848, dphi_a_sw: -0.0029531678880560398, bias: -0.5309327084984653}
      swing_ankle: {phi_a_sw: -0.060793393851579815, dphi_a_sw: -0.06867056163783371, bias: 0.030055011238465188}
      hip_adduction: {phi_a_st: 0.14183055590295032, dphi_a_st: -0.07231636251325392, phi_roll: 0.00999977876914372, phi_yaw: -0.1264223424092054, phi_add: 0.1022793640125489, dphi_roll: 0.09460185562012957, dphi_yaw: 0.07764392496030409, dphi_add: -0.09914236717595618, bias: 0.2053491614646387}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330636964139857, inter_leg: 1.0364076525984407, stance_knee: 0.9839898374331703, swing_knee: 0.853487819942132, stance_ankle: 1.030563631168322, swing_ankle: 1.0180874490926684, hip_adduction: 0.9946187485995238}
    pd_gains:
      upper_body: {kp: 36.850925108200414, kd: 1.101178397033623}
      inter_leg: {kp: 28.045857008488397, kd: 0.210617168466967}
      stance_knee: {kp: 39.64323034029319, kd: 1.3150528298512971}
      swing_knee: {kp: 2.74384409495612, kd: 0.11506357726761834}
      stance_ankle: {kp: 34.468513535606, kd: 0.373494997892948}
      swing_ankle: {kp: 6.77750439775994, kd: 0.4336011278739244}
      hip_adduction: {kp: 15.541318679373173, kd: 1.0504929583485891}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05809907766282953, phi_a_st: -0.1664841069066369, dphi_b: -0.0360037848973578, dphi_k_st: 0.06209503210062361, dphi_k_sw: -0.023993547504893343, dphi_a_st: 0.003464376038728083, bias: -0.4610648813462341}
      inter_leg: {phi_t_st: -0.03281778733052471, phi_il: -0.019142002247857767, phi_k_st: 0.05644078787733802, phi_k_sw: -0.1613310452939603, phi_a_st: 0.049011775722570435, dphi_il: -0.16084417319309224, bias: 0.4781884757753989}
      stance_knee: {phi_k_st: 0.021335479435815423, dphi_k_st: 0.05348429837455195, bias: 0.06526013822149467}
      swing_knee: {phi_k_sw: 0.09693401744128478, dphi_k_sw: -0.011583261071896625, bias: -0.1276585130023935}
      stance_ankle: {phi_b: -0.03598467931849782, phi_k_st: 0.015681566438975086, phi_a_st: 0.023613766161778797, phi_a_sw: 0.10358591155642434, dphi_t_st: -0.03487324299210047, dphi_il: -0.05473320087096246, dphi_k_st: 0.020267813238021667, dphi_a_st: 0.01247261434324925, dphi_a_sw: -0.004064773827472868, bias: -0.5357150420875796}
      swing_ankle: {phi_a_sw: -0.060793393851579815, dphi_a_sw: -0.031845286787072706, bias: 0.05088494265448734}
      hip_adduction: {phi_a_st: 0.14183055590295032, dphi_a_st: -0.04572355406979754, phi_roll: 0.06435399895180381, phi_yaw: -0.1264223424092054, phi_add: 0.1022793640125489, dphi_roll: 0.11169332699149187, dphi_yaw: 0.06609439323763192, dphi_add: -0.08291238815376945, bias: 0.2145084507323176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235382865397215, inter_leg: 1.08401756627006, stance_knee: 0.9325885194388916, swing_knee: 0.859936204569293, stance_ankle: 1.0486342963811384, swing_ankle: 1.0157181489816114, hip_adduction: 1.0132777339802965}
    pd_gains:
      upper_body: {kp: 36.85612464962238, kd: 1.1197475128689833}
      inter_leg: {kp: 28.10529033277101, kd: 0.18967609335115923}
      stance_knee: {kp: 39.634877676028246, kd: 1.3189702899816738}
      swing_knee: {kp: 2.7357512546798635, kd: 0.10582071725389637}
      stance_ankle: {kp: 34.501973360204346, kd: 0.38791916926457465}
      swing_ankle: {kp: 6.793130829788833, kd: 0.4150756050638993}
      hip_adduction: {kp: 15.53840360237474, kd: 1.0244202278885295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049362809931856134, phi_a_st: -0.18808387805512328, dphi_b: -0.033557156405165156, dphi_k_st: 0.07829640093856292, dphi_k_sw: -0.01822167969522698, dphi_a_st: -0.006575553673620656, bias: -0.4604842875169284}
      inter_leg: {phi_t_st: -0.04910301735777127, phi_il: -0.004838089801773206, phi_k_st: 0.05676750043151417, phi_k_sw: -0.15298503272756855, phi_a_st: 0.049704030247946965, dphi_il: -0.11306937549260039, bias: 0.5003146018738055}
      stance_knee: {phi_k_st: 0.02205009274466311, dphi_k_st: 0.050985708302513984, bias: 0.06751769584954419}
      swing_knee: {phi_k_sw: 0.09432215087673136, dphi_k_sw: -0.021632640612174122, bias: -0.12695735519951137}
      stance_ankle: {phi_b: -0.048677473005089865, phi_k_st: 0.01817468551924138, phi_a_st: 0.08241202254110197, phi_a_sw: 0.09417620863160354, dphi_t_st: -0.06799352780505952, dphi_il: -0.02813356101545835, dphi_k_st: -0.008805141766153877, dphi_a_st: 0.008902977253089542, dphi_a_sw: 0.0005895010956022632, bias: -0.5414362722731874}
      swing_ankle: {phi_a_sw: -0.07489535561611034, dphi_a_sw: -0.013165361223293065, bias: 0.07651086221569287}
      hip_adduction: {phi_a_st: 0.1487856748147685, dphi_a_st: -0.07045820987801094, phi_roll: -0.011415011543516557, phi_yaw: -0.12209483064214954, phi_add: 0.06881306276409076, dphi_roll: 0.11276367929180862, dphi_yaw: 0.08451897339780907, dphi_add: -0.09055990832607765, bias: 0.1670128691560795}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9836435906731303, inter_leg: 0.9907930450505794, stance_knee: 0.9938491047431359, swing_knee: 0.8332660761171214, stance_ankle: 1.036245123130648, swing_ankle: 1.0203559222770942, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.84646510035343, kd: 1.1206857648246025}
      inter_leg: {kp: 28.032166498385678, kd: 0.21356044039161837}
      stance_knee: {kp: 39.6560380995127, kd: 1.3194838907102626}
      swing_knee: {kp: 2.7357056250072826, kd: 0.10101670914813658}
      stance_ankle: {kp: 34.46870579565203, kd: 0.3910879795655924}
      swing_ankle: {kp: 6.699710253463545, kd: 0.419963430164533}
      hip_adduction: {kp: 15.535442542869239, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06081252985675444, phi_a_st: -0.194101813369522, dphi_b: -0.034112401175809236, dphi_k_st: 0.04839448914989278, dphi_k_sw: -0.023626147507779534, dphi_a_st: 0.0008355565983253935, bias: -0.46057767264051824}
      inter_leg: {phi_t_st: -0.05075282445982418, phi_il: -0.008409247421876577, phi_k_st: 0.054791217595660545, phi_k_sw: -0.15142499111073246, phi_a_st: 0.05794150674382946, dphi_il: -0.12266114651455486, bias: 0.5121543024895786}
      stance_knee: {phi_k_st: 0.0028703379042383766, dphi_k_st: 0.058956457292368855, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.07085138535353967, dphi_k_sw: -0.027050911614212584, bias: -0.1402388968525843}
      stance_ankle: {phi_b: -0.0251076999052821, phi_k_st: 0.01876928882838505, phi_a_st: 0.06970590673628214, phi_a_sw: 0.1166464191206328, dphi_t_st: -0.01622746838372842, dphi_il: -0.04134507301338508, dphi_k_st: 0.030140877205382076, dphi_a_st: 0.005225342003107785, dphi_a_sw: -0.011581866788661835, bias: -0.5335085085768102}
      swing_ankle: {phi_a_sw: -0.0729431638281858, dphi_a_sw: -0.013018646035010708, bias: 0.03868427504771856}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.07335602314146265, phi_roll: -0.016067945841269755, phi_yaw: -0.1341683002447272, phi_add: 0.08939941206174551, dphi_roll: 0.10708176983387246, dphi_yaw: 0.07764392496030409, dphi_add: -0.09914236717595618, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.997574343577684, inter_leg: 1.0633436426178389, stance_knee: 0.9193922541944516, swing_knee: 0.8488680097251766, stance_ankle: 1.0339157221664927, swing_ankle: 1.007974596899433, hip_adduction: 0.9970049331334531}
    pd_gains:
      upper_body: {kp: 36.86182127295058, kd: 1.107461505642896}
      inter_leg: {kp: 28.05153461623781, kd: 0.20413667915263867}
      stance_knee: {kp: 39.63669559544338, kd: 1.312020148337871}
      swing_knee: {kp: 2.7714923526679365, kd: 0.11142049131284928}
      stance_ankle: {kp: 34.45579813322319, kd: 0.37850909447071274}
      swing_ankle: {kp: 6.7720542672035915, kd: 0.4144444359686107}
      hip_adduction: {kp: 15.52983763100908, kd: 1.0468598254079784}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06765471818101589, phi_a_st: -0.18173687245880746, dphi_b: -0.043417565000770764, dphi_k_st: 0.07937126714364907, dphi_k_sw: -0.01675640998272535, dphi_a_st: -0.018635166765094163, bias: -0.46636850818960157}
      inter_leg: {phi_t_st: -0.04887515382316353, phi_il: -0.009802518172087682, phi_k_st: 0.0436321467261899, phi_k_sw: -0.16435861834477117, phi_a_st: 0.047724717758329774, dphi_il: -0.16043981848347405, bias: 0.49304883791933746}
      stance_knee: {phi_k_st: -0.004587718557002597, dphi_k_st: 0.08135998786205165, bias: 0.07396467710205978}
      swing_knee: {phi_k_sw: 0.08085318549053358, dphi_k_sw: -0.04024175744340481, bias: -0.13090795449699916}
      stance_ankle: {phi_b: -0.03376301391465657, phi_k_st: 0.012858591705119774, phi_a_st: 0.02040155472812019, phi_a_sw: 0.11010644601490721, dphi_t_st: -0.04648154197976789, dphi_il: -0.0182293560034406, dphi_k_st: 0.015389475496902652, dphi_a_st: 0.0121990376515915, dphi_a_sw: 0.005679582262965059, bias: -0.5275555199557499}
      swing_ankle: {phi_a_sw: -0.05559896423016293, dphi_a_sw: -0.035404918255225445, bias: 0.04232493536494951}
      hip_adduction: {phi_a_st: 0.12921391525987613, dphi_a_st: -0.03495130174284738, phi_roll: 0.0038763253378994718, phi_yaw: -0.10374059299465399, phi_add: 0.11812875467443441, dphi_roll: 0.12364668568114945, dphi_yaw: 0.05135491604471821, dphi_add: -0.08692253559619459, bias: 0.19133268760718491}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 44fb8c3c0e790ac7
