lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 255
generation: 255
evaluations: 38250
generation_rows: 255
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896, 64.45554545585536, 64.3648057604749, 63.30371374422939, 64.51338986752953, 63.803182832565966, 64.71568337466095, 64.48908529110517, 64.89909858318327, 64.07454145366516, 63.8938730928146, 63.195940177683596, 63.10575727218396, 63.62838482416201, 64.36060769163542, 64.70733291905566, 63.75966038579428, 65.38207601646126, 65.30852182598326, 65.03387137512254, 63.71561058688898, 64.4058822282398, 66.23948792948488]
previous_elite_fitness: []
elite_generation: [205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254]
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
    learning_rates: {upper_body: 0.9299864243899872, inter_leg: 0.9883186969402817, stance_knee: 1.0471151512978287, swing_knee: 0.8843159153614046, stance_ankle: 1.0176146365352563, swing_ankle: 0.9590435852238541, hip_adduction: 1.0035199401860708}
    pd_gains:
      upper_body: {kp: 36.87980353847579, kd: 1.104631934986987}
      inter_leg: {kp: 28.05832909292618, kd: 0.21487464148945662}
      stance_knee: {kp: 39.6504877960222, kd: 1.2777289227807849}
      swing_knee: {kp: 2.7617501296179263, kd: 0.09676253002519716}
      stance_ankle: {kp: 34.472393623279814, kd: 0.36519143317196134}
      swing_ankle: {kp: 6.77699526027568, kd: 0.4544528449505872}
      hip_adduction: {kp: 15.526852292665092, kd: 1.0546808514479196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03883837207170278, phi_a_st: -0.16487514921401192, dphi_b: -0.02323405506708825, dphi_k_st: 0.05107294711907207, dphi_k_sw: -0.021280251537089605, dphi_a_st: 0.014993374508814852, bias: -0.48966821091707874}
      inter_leg: {phi_t_st: -0.05956687768981419, phi_il: 0.014273148529224455, phi_k_st: 0.05730553880597129, phi_k_sw: -0.18547600337978537, phi_a_st: 0.080877882139988, dphi_il: -0.19680437300522735, bias: 0.5225079054251484}
      stance_knee: {phi_k_st: 0.012099098505343566, dphi_k_st: 0.08873616969297671, bias: 0.06608198633796843}
      swing_knee: {phi_k_sw: 0.08679946002630572, dphi_k_sw: 0.05095960548196064, bias: -0.12496817746484175}
      stance_ankle: {phi_b: -0.03861549808951126, phi_k_st: 0.005568068409447824, phi_a_st: 0.05981453834312003, phi_a_sw: 0.10909612604254001, dphi_t_st: -0.060125962966076585, dphi_il: -0.014513198324370516, dphi_k_st: 0.02903005963590161, dphi_a_st: -0.010949704078227599, dphi_a_sw: -0.002411555892783599, bias: -0.5680954889195439}
      swing_ankle: {phi_a_sw: 0.016151409318421066, dphi_a_sw: -0.08936932369548405, bias: 0.07302806828658946}
      hip_adduction: {phi_a_st: 0.15655131740635939, dphi_a_st: -0.01145790720852069, phi_roll: 0.014719658108351385, phi_yaw: -0.09985788517825063, phi_add: 0.08894805591024767, dphi_roll: 0.10964821070718127, dphi_yaw: 0.05375796946433492, dphi_add: -0.0634949857491914, bias: 0.2013462668329774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9229356641679778, inter_leg: 0.994847173345228, stance_knee: 1.0038570870255235, swing_knee: 0.8892235426925219, stance_ankle: 1.0221130597788741, swing_ankle: 0.9612505778854727, hip_adduction: 1.001220390179493}
    pd_gains:
      upper_body: {kp: 36.86471631477145, kd: 1.1065572970555155}
      inter_leg: {kp: 28.06560603303598, kd: 0.1998878967626151}
      stance_knee: {kp: 39.63263622186975, kd: 1.2855363061731606}
      swing_knee: {kp: 2.759314039263924, kd: 0.09471205089574496}
      stance_ankle: {kp: 34.47565777018773, kd: 0.37752374833541535}
      swing_ankle: {kp: 6.797521377414807, kd: 0.4488916140656769}
      hip_adduction: {kp: 15.53134132666489, kd: 1.050238959612769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03008084012089849, phi_a_st: -0.1704041068116004, dphi_b: -0.019758555383682486, dphi_k_st: 0.04803751350619538, dphi_k_sw: -0.04032238916903203, dphi_a_st: 0.008412739971441445, bias: -0.4705508784984414}
      inter_leg: {phi_t_st: -0.03912608929831117, phi_il: 0.04612382078852241, phi_k_st: 0.05769561824084379, phi_k_sw: -0.1965727588925438, phi_a_st: 0.06639428033301906, dphi_il: -0.198838779174002, bias: 0.543261324191204}
      stance_knee: {phi_k_st: -0.009686076315305582, dphi_k_st: 0.08826100064506158, bias: 0.0706614881373026}
      swing_knee: {phi_k_sw: 0.08861416999745053, dphi_k_sw: 0.019499276914992095, bias: -0.1321383645310482}
      stance_ankle: {phi_b: -0.041054241756011384, phi_k_st: 0.022951243086632094, phi_a_st: 0.0549995282249311, phi_a_sw: 0.10953980679430364, dphi_t_st: -0.06465786906043838, dphi_il: -0.02415062727536118, dphi_k_st: 0.032399434641037, dphi_a_st: -0.010355503123465705, dphi_a_sw: -0.007108218137023548, bias: -0.5548924840614315}
      swing_ankle: {phi_a_sw: 0.024444367305547884, dphi_a_sw: -0.09069674940387386, bias: 0.07334752237727672}
      hip_adduction: {phi_a_st: 0.15079320821071654, dphi_a_st: 0.023031972776929727, phi_roll: 0.013040215357934176, phi_yaw: -0.10020618792157766, phi_add: 0.0924231535958481, dphi_roll: 0.11236569856084412, dphi_yaw: 0.04015874121839163, dphi_add: -0.08385405401671822, bias: 0.22399867871366866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234043872641964, inter_leg: 0.9927526862778333, stance_knee: 1.0482490076451172, swing_knee: 0.8826029919550709, stance_ankle: 1.0147886362061695, swing_ankle: 1.0038604449879864, hip_adduction: 0.9788598189360853}
    pd_gains:
      upper_body: {kp: 36.86968742237517, kd: 1.0666527316970664}
      inter_leg: {kp: 28.046060574414593, kd: 0.1961570261806715}
      stance_knee: {kp: 39.64489766309228, kd: 1.2898826408199342}
      swing_knee: {kp: 2.757358849707487, kd: 0.08983314411269559}
      stance_ankle: {kp: 34.46843140929732, kd: 0.37870606058263395}
      swing_ankle: {kp: 6.797184009269437, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.036957869420706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034425607224716805, phi_a_st: -0.18488704418392826, dphi_b: -0.020775631801925216, dphi_k_st: 0.057991919218843294, dphi_k_sw: -0.03358206597202704, dphi_a_st: 0.02012851662505428, bias: -0.46417277284988034}
      inter_leg: {phi_t_st: -0.031586813872470046, phi_il: 0.04398796927471219, phi_k_st: 0.05696834090824608, phi_k_sw: -0.18988017945347196, phi_a_st: 0.06766346838148905, dphi_il: -0.19954138772231908, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -0.01358833295316498, dphi_k_st: 0.08225440331799873, bias: 0.06933983918500711}
      swing_knee: {phi_k_sw: 0.0793452858972549, dphi_k_sw: 0.01619436524525054, bias: -0.12188716574031563}
      stance_ankle: {phi_b: -0.041602564429205416, phi_k_st: 0.0007452866178529954, phi_a_st: 0.052555107412271776, phi_a_sw: 0.11501625167309046, dphi_t_st: -0.05270146844278793, dphi_il: -0.03220115948205962, dphi_k_st: 0.03933440997334749, dphi_a_st: 0.0038081493633795637, dphi_a_sw: 0.008144070126711046, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: 0.00954354879825894, dphi_a_sw: -0.11173169004472208, bias: 0.04819784240639421}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.01281299037607447, phi_roll: 0.030165139370480876, phi_yaw: -0.10533704730402466, phi_add: 0.13160561181096214, dphi_roll: 0.13768012447723016, dphi_yaw: 0.03188459777568015, dphi_add: -0.08455209886654542, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919888101856444, inter_leg: 0.9931502330001422, stance_knee: 0.9885045147757593, swing_knee: 0.8892235426925219, stance_ankle: 1.0221130597788741, swing_ankle: 1.0012653655334782, hip_adduction: 0.988464305641775}
    pd_gains:
      upper_body: {kp: 36.869074419643454, kd: 1.1424700513000081}
      inter_leg: {kp: 28.065006343243425, kd: 0.19272186066798389}
      stance_knee: {kp: 39.63263622186975, kd: 1.2802136129109936}
      swing_knee: {kp: 2.7600569448399734, kd: 0.09365206202363918}
      stance_ankle: {kp: 34.46457668330154, kd: 0.38185566900624646}
      swing_ankle: {kp: 6.787770905316244, kd: 0.4522609578481315}
      hip_adduction: {kp: 15.53280687743743, kd: 1.050238959612769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043303760876129964, phi_a_st: -0.1704041068116004, dphi_b: -0.03529558741032655, dphi_k_st: 0.0657613766705667, dphi_k_sw: -0.04032238916903203, dphi_a_st: 0.013228541469276187, bias: -0.4770912852394782}
      inter_leg: {phi_t_st: -0.03912608929831117, phi_il: 0.0572938098875539, phi_k_st: 0.04061666395967094, phi_k_sw: -0.19591502743077469, phi_a_st: 0.05353742605317787, dphi_il: -0.1908292371873114, bias: 0.5401585770151458}
      stance_knee: {phi_k_st: 0.00047078606930713116, dphi_k_st: 0.09138450221462013, bias: 0.07424745868241976}
      swing_knee: {phi_k_sw: 0.09370023048658986, dphi_k_sw: 0.05886800202540868, bias: -0.1321383645310482}
      stance_ankle: {phi_b: -0.04519434159492912, phi_k_st: 0.022951243086632094, phi_a_st: 0.05263485896701293, phi_a_sw: 0.1126530903989492, dphi_t_st: -0.06465786906043838, dphi_il: -0.015216140833964368, dphi_k_st: 0.020566111939439025, dphi_a_st: -0.004658984179374439, dphi_a_sw: 0.010466017231181804, bias: -0.5525245204874484}
      swing_ankle: {phi_a_sw: 0.01782201479357444, dphi_a_sw: -0.10015000114476706, bias: 0.05749196996196771}
      hip_adduction: {phi_a_st: 0.15069166061867184, dphi_a_st: -0.026183537966362018, phi_roll: 0.013040215357934176, phi_yaw: -0.10352194153664614, phi_add: 0.08965517116334856, dphi_roll: 0.11726223603035724, dphi_yaw: 0.04440802377911873, dphi_add: -0.08385405401671822, bias: 0.22399867871366866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9991969831049446, inter_leg: 0.990354238103572, stance_knee: 1.0452844571330253, swing_knee: 0.8352711302493121, stance_ankle: 1.0200253167674682, swing_ankle: 0.961014605540303, hip_adduction: 0.9476638659495455}
    pd_gains:
      upper_body: {kp: 36.88028884169767, kd: 1.123628231910982}
      inter_leg: {kp: 28.04006913955041, kd: 0.19828493537729674}
      stance_knee: {kp: 39.633951580533065, kd: 1.2592394561393216}
      swing_knee: {kp: 2.7601189975453186, kd: 0.09471205089574496}
      stance_ankle: {kp: 34.47565777018773, kd: 0.3702333327025777}
      swing_ankle: {kp: 6.810309776843971, kd: 0.4378542515068504}
      hip_adduction: {kp: 15.539828193659982, kd: 1.0605236983967263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03008084012089849, phi_a_st: -0.20247283415611367, dphi_b: -0.019758555383682486, dphi_k_st: 0.051922244210320045, dphi_k_sw: -0.03385423988685035, dphi_a_st: 0.008412739971441445, bias: -0.4812980853029293}
      inter_leg: {phi_t_st: -0.04545729696964158, phi_il: 0.054813754260253034, phi_k_st: 0.05769561824084379, phi_k_sw: -0.19221957785403102, phi_a_st: 0.05096858924096338, dphi_il: -0.198838779174002, bias: 0.49106696103901193}
      stance_knee: {phi_k_st: -0.009686076315305582, dphi_k_st: 0.08826100064506158, bias: 0.0706614881373026}
      swing_knee: {phi_k_sw: 0.08861416999745053, dphi_k_sw: 0.011068678133907064, bias: -0.12269624777395323}
      stance_ankle: {phi_b: -0.03896344849954511, phi_k_st: 0.0029529355973761514, phi_a_st: 0.0549995282249311, phi_a_sw: 0.12438449788417053, dphi_t_st: -0.06140534197883499, dphi_il: -0.042165472753320644, dphi_k_st: 0.006780434603494944, dphi_a_st: -0.010355503123465705, dphi_a_sw: -0.00462715006910277, bias: -0.5592910409165782}
      swing_ankle: {phi_a_sw: 0.024444367305547884, dphi_a_sw: -0.11995132385629168, bias: 0.07334752237727672}
      hip_adduction: {phi_a_st: 0.15815362971638003, dphi_a_st: -0.01290140926446822, phi_roll: 0.05106197685110026, phi_yaw: -0.09700150681363341, phi_add: 0.10315209041210982, dphi_roll: 0.13367400079941666, dphi_yaw: 0.04015874121839163, dphi_add: -0.08609487793704167, bias: 0.20008664533606157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924768633421159, inter_leg: 0.9917594507160625, stance_knee: 1.0455019686837757, swing_knee: 0.8126936057003693, stance_ankle: 1.0100843212360147, swing_ankle: 0.9491260718586471, hip_adduction: 1.0090658449036836}
    pd_gains:
      upper_body: {kp: 36.85346459973765, kd: 1.1395071682979907}
      inter_leg: {kp: 28.044675773688883, kd: 0.20129455012462355}
      stance_knee: {kp: 39.63418501829576, kd: 1.2834923244665828}
      swing_knee: {kp: 2.755395530092557, kd: 0.08272983759413638}
      stance_ankle: {kp: 34.45413517694065, kd: 0.3642722990833556}
      swing_ankle: {kp: 6.752455039175157, kd: 0.45253709407259873}
      hip_adduction: {kp: 15.54571443288401, kd: 1.0512792178012809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04073940881045629, phi_a_st: -0.20076462945876403, dphi_b: -0.026315539808080112, dphi_k_st: 0.05951597823543453, dphi_k_sw: -0.03747808241284267, dphi_a_st: 0.0024229575261944655, bias: -0.4797514820205661}
      inter_leg: {phi_t_st: -0.03260862111341097, phi_il: 0.04386286333226387, phi_k_st: 0.04361621260597586, phi_k_sw: -0.19445454838355244, phi_a_st: 0.07405081861444186, dphi_il: -0.21248048892914007, bias: 0.544422845740044}
      stance_knee: {phi_k_st: -0.022494177110743113, dphi_k_st: 0.1052586709062136, bias: 0.07757715637816848}
      swing_knee: {phi_k_sw: 0.09121748699013005, dphi_k_sw: 0.0635538836951894, bias: -0.11428264112409349}
      stance_ankle: {phi_b: -0.05627787034528435, phi_k_st: 0.010621405801661368, phi_a_st: 0.05213702863499406, phi_a_sw: 0.11264764622882965, dphi_t_st: -0.04157552513823164, dphi_il: -0.021561102896689548, dphi_k_st: 0.03264327235241764, dphi_a_st: -0.01645028065291728, dphi_a_sw: 0.018092069506764487, bias: -0.5536973459394137}
      swing_ankle: {phi_a_sw: 0.01885753086014915, dphi_a_sw: -0.1005052247415016, bias: 0.076615391463558}
      hip_adduction: {phi_a_st: 0.14166121908277932, dphi_a_st: 0.00793650641609346, phi_roll: -0.003500836127294048, phi_yaw: -0.1107229781141413, phi_add: 0.07859840017362633, dphi_roll: 0.16106493902210572, dphi_yaw: 0.06682774630499325, dphi_add: -0.1095807734228039, bias: 0.22833896155083103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184898700156722, inter_leg: 1.0008747456185645, stance_knee: 0.989465137092978, swing_knee: 0.8187190363107837, stance_ankle: 1.0210387150824995, swing_ankle: 0.9478351503253015, hip_adduction: 0.9977341767986115}
    pd_gains:
      upper_body: {kp: 36.88059918553001, kd: 1.1420514819361078}
      inter_leg: {kp: 28.05059689988194, kd: 0.1814053075713393}
      stance_knee: {kp: 39.63335527989098, kd: 1.2585734834971731}
      swing_knee: {kp: 2.7649909439089453, kd: 0.08159803915861656}
      stance_ankle: {kp: 34.47113801307211, kd: 0.3864944152021594}
      swing_ankle: {kp: 6.790920753332774, kd: 0.440844296259148}
      hip_adduction: {kp: 15.536662918375123, kd: 1.0493310874708466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043066132112183124, phi_a_st: -0.1831909228960958, dphi_b: -0.03777385392357728, dphi_k_st: 0.06421915241056582, dphi_k_sw: -0.029109781794679865, dphi_a_st: 0.00958883023484847, bias: -0.474369426752301}
      inter_leg: {phi_t_st: -0.0523664908366276, phi_il: 0.05595223390359032, phi_k_st: 0.036197141679684734, phi_k_sw: -0.19868722858230436, phi_a_st: 0.05257120672331133, dphi_il: -0.18936866426604293, bias: 0.5426436673344216}
      stance_knee: {phi_k_st: -0.01485450114701546, dphi_k_st: 0.09069002750185517, bias: 0.07363522154504178}
      swing_knee: {phi_k_sw: 0.09526812157675617, dphi_k_sw: 0.027590366164392838, bias: -0.11856667534573534}
      stance_ankle: {phi_b: -0.04382028780978282, phi_k_st: 0.001921597443100684, phi_a_st: 0.054179778648735515, phi_a_sw: 0.12124997350673412, dphi_t_st: -0.06962570201995172, dphi_il: -0.019472659366438112, dphi_k_st: 0.02291052816560476, dphi_a_st: 0.0229934763840785, dphi_a_sw: -0.0008593912555780402, bias: -0.5510654114553406}
      swing_ankle: {phi_a_sw: 0.002716277764562876, dphi_a_sw: -0.105572334409713, bias: 0.054265083095730214}
      hip_adduction: {phi_a_st: 0.15018575852487512, dphi_a_st: -0.027408034970365317, phi_roll: 0.03751677181682244, phi_yaw: -0.10261825576688438, phi_add: 0.09727870224595034, dphi_roll: 0.11422205049179167, dphi_yaw: 0.04245349048732579, dphi_add: -0.09680890476592256, bias: 0.22610023757424078}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9208314713474467, inter_leg: 0.9894761615457516, stance_knee: 1.0021692322605884, swing_knee: 0.894773293418654, stance_ankle: 1.0175754196309692, swing_ankle: 0.9571757940712469, hip_adduction: 0.9420615901740435}
    pd_gains:
      upper_body: {kp: 36.87535916913517, kd: 1.112634035585476}
      inter_leg: {kp: 28.051183268751878, kd: 0.19303521734375628}
      stance_knee: {kp: 39.62483516861204, kd: 1.2841805568893279}
      swing_knee: {kp: 2.7562410828004267, kd: 0.10084620436219506}
      stance_ankle: {kp: 34.48024539864423, kd: 0.368474937885969}
      swing_ankle: {kp: 6.806835560910204, kd: 0.43193203096793054}
      hip_adduction: {kp: 15.541180976268036, kd: 1.0471386308635637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052937914849067395, phi_a_st: -0.2032676719024202, dphi_b: -0.03667425247014354, dphi_k_st: 0.05607721587243622, dphi_k_sw: -0.012745958508333537, dphi_a_st: -0.015310788465532344, bias: -0.4815824843956791}
      inter_leg: {phi_t_st: -0.024516173126090664, phi_il: 0.022504921951382872, phi_k_st: 0.060604545066784754, phi_k_sw: -0.15447001751963046, phi_a_st: 0.059885692066949506, dphi_il: -0.1630199332090613, bias: 0.5003043632168708}
      stance_knee: {phi_k_st: -0.0058737174018394, dphi_k_st: 0.08877816090024036, bias: 0.09552170365109612}
      swing_knee: {phi_k_sw: 0.08128762328139714, dphi_k_sw: 0.010995784643914, bias: -0.11748917735908039}
      stance_ankle: {phi_b: -0.04877758895446289, phi_k_st: -0.013240175936035221, phi_a_st: 0.0488872081073583, phi_a_sw: 0.10699072924829657, dphi_t_st: -0.06885078063262372, dphi_il: -0.046738026890984864, dphi_k_st: 0.005868089366878481, dphi_a_st: -0.014756841501006807, dphi_a_sw: -0.010236567780803302, bias: -0.5277313920256339}
      swing_ankle: {phi_a_sw: -0.030968310924786017, dphi_a_sw: -0.12410517452596315, bias: 0.04688205812175339}
      hip_adduction: {phi_a_st: 0.1546929150314704, dphi_a_st: 0.031002685875642238, phi_roll: 0.059431125354031326, phi_yaw: -0.11186107414004731, phi_add: 0.0991537937040672, dphi_roll: 0.13088441803855627, dphi_yaw: 0.07597173766806026, dphi_add: -0.07975233578137071, bias: 0.20149552389245645}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246714903425687, inter_leg: 0.9779388672279679, stance_knee: 0.9864213547470767, swing_knee: 0.8436609441129513, stance_ankle: 1.0197377761479456, swing_ankle: 0.9763818417187414, hip_adduction: 0.982378490390653}
    pd_gains:
      upper_body: {kp: 36.906174822396075, kd: 1.1192408337439446}
      inter_leg: {kp: 28.058328203918954, kd: 0.19461953609848917}
      stance_knee: {kp: 39.64812112571487, kd: 1.2752869017746764}
      swing_knee: {kp: 2.7541282561086913, kd: 0.09444736336004966}
      stance_ankle: {kp: 34.458712113143946, kd: 0.39153746277155055}
      swing_ankle: {kp: 6.785741540353603, kd: 0.4420311688900138}
      hip_adduction: {kp: 15.5213605757186, kd: 1.0427008710900376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03214624835736425, phi_a_st: -0.18691250556200878, dphi_b: -0.02640713964627441, dphi_k_st: 0.05628663650551336, dphi_k_sw: -0.04927311966173467, dphi_a_st: -0.010944380263757537, bias: -0.4812852137761188}
      inter_leg: {phi_t_st: -0.047435357342405685, phi_il: -0.025421320687148065, phi_k_st: 0.05054137648854048, phi_k_sw: -0.1708921404879251, phi_a_st: 0.07289359946604673, dphi_il: -0.19920523308499935, bias: 0.5485601886790664}
      stance_knee: {phi_k_st: 0.01571340423721496, dphi_k_st: 0.09682678372071304, bias: 0.07169069136212387}
      swing_knee: {phi_k_sw: 0.06404271065873339, dphi_k_sw: 0.020647883572950283, bias: -0.13457868662933573}
      stance_ankle: {phi_b: -0.0490088779092242, phi_k_st: -0.005252693341172258, phi_a_st: 0.05676644437573893, phi_a_sw: 0.11019014738810778, dphi_t_st: -0.07012663779649286, dphi_il: -0.031132264509163305, dphi_k_st: 0.02905781049072127, dphi_a_st: 0.001791561060796299, dphi_a_sw: 0.004657234789822687, bias: -0.550972324268399}
      swing_ankle: {phi_a_sw: 0.006810429233333881, dphi_a_sw: -0.10714287383349953, bias: 0.06170475770584288}
      hip_adduction: {phi_a_st: 0.15969117834180946, dphi_a_st: -0.02314834132026223, phi_roll: 0.060076408530105124, phi_yaw: -0.11568845829443244, phi_add: 0.0903726376066332, dphi_roll: 0.14936933988392984, dphi_yaw: 0.04109897199946047, dphi_add: -0.09130083104730559, bias: 0.20462815250761032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304795271120289, inter_leg: 0.9802639389967901, stance_knee: 1.0018710151280448, swing_knee: 0.8787524470662946, stance_ankle: 0.9988033485293465, swing_ankle: 0.9672141786098608, hip_adduction: 0.9507373903940064}
    pd_gains:
      upper_body: {kp: 36.891119544697816, kd: 1.1176221290543484}
      inter_leg: {kp: 28.051907112995934, kd: 0.1966365165732252}
      stance_knee: {kp: 39.61315883589974, kd: 1.2920510675177534}
      swing_knee: {kp: 2.760380825265102, kd: 0.09025379793500689}
      stance_ankle: {kp: 34.47908932701519, kd: 0.3732923962642249}
      swing_ankle: {kp: 6.782526244734945, kd: 0.45510334579913586}
      hip_adduction: {kp: 15.527355794198849, kd: 1.0461513075889137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03830180748814039, phi_a_st: -0.20148764455247192, dphi_b: -0.032677275443693934, dphi_k_st: 0.07227764720515421, dphi_k_sw: -0.027498285151948687, dphi_a_st: -0.0066233455428987, bias: -0.4601787865204081}
      inter_leg: {phi_t_st: -0.030368614349958342, phi_il: -0.028873216789648486, phi_k_st: 0.04106844443983237, phi_k_sw: -0.20998453914025686, phi_a_st: 0.06532284273816051, dphi_il: -0.2043760693543568, bias: 0.5386875695222653}
      stance_knee: {phi_k_st: -0.0329006863389896, dphi_k_st: 0.08932793182606513, bias: 0.08570554844355946}
      swing_knee: {phi_k_sw: 0.09309647926244898, dphi_k_sw: 0.027292862894577784, bias: -0.11181596512147438}
      stance_ankle: {phi_b: -0.04702946378183304, phi_k_st: 0.002553444626951205, phi_a_st: 0.03734041041194799, phi_a_sw: 0.09842444543173903, dphi_t_st: -0.048090612879709366, dphi_il: -0.013669376253025849, dphi_k_st: 0.03956599470643278, dphi_a_st: 0.028541279828850713, dphi_a_sw: 0.002580538660645378, bias: -0.5505094753377122}
      swing_ankle: {phi_a_sw: 0.017916688787307893, dphi_a_sw: -0.10056376486474247, bias: 0.0552168087223634}
      hip_adduction: {phi_a_st: 0.167162452778864, dphi_a_st: -0.0203280519342598, phi_roll: -0.01610365361823128, phi_yaw: -0.10806784589425464, phi_add: 0.10020960498026484, dphi_roll: 0.15172695810775788, dphi_yaw: 0.04954846938141998, dphi_add: -0.06793264913492351, bias: 0.2362265443577852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199631267313433, inter_leg: 0.981613458441726, stance_knee: 0.9946842211630187, swing_knee: 0.8793524974165239, stance_ankle: 1.0415452847124038, swing_ankle: 1.0004832857728923, hip_adduction: 0.9633983473499025}
    pd_gains:
      upper_body: {kp: 36.87121214241545, kd: 1.1124572656881702}
      inter_leg: {kp: 28.02883920948476, kd: 0.1870025695659112}
      stance_knee: {kp: 39.65311172923848, kd: 1.3119615655941084}
      swing_knee: {kp: 2.7584449064145398, kd: 0.10352044959198729}
      stance_ankle: {kp: 34.50755964919119, kd: 0.37992495974455726}
      swing_ankle: {kp: 6.781412716093855, kd: 0.43090696052498295}
      hip_adduction: {kp: 15.518927002703483, kd: 1.0493309618983735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03834195609347818, phi_a_st: -0.18564644500358715, dphi_b: -0.04646766424002412, dphi_k_st: 0.05882981024459641, dphi_k_sw: -0.008139925906320598, dphi_a_st: 0.0042380578616898765, bias: -0.45252710560464826}
      inter_leg: {phi_t_st: -0.03781026449646522, phi_il: 0.04847187672567221, phi_k_st: 0.06545818400679353, phi_k_sw: -0.12805133864462354, phi_a_st: 0.07385046546972109, dphi_il: -0.2016285903955504, bias: 0.503560838617848}
      stance_knee: {phi_k_st: -0.021411848620342677, dphi_k_st: 0.07949470777550828, bias: 0.07901639534465352}
      swing_knee: {phi_k_sw: 0.09561868898074483, dphi_k_sw: 0.021904752144022953, bias: -0.12393057956664125}
      stance_ankle: {phi_b: -0.04204342565817372, phi_k_st: 0.001289389174894547, phi_a_st: 0.05366369309928931, phi_a_sw: 0.10885013923587442, dphi_t_st: -0.059347508731977104, dphi_il: -0.027267522070091484, dphi_k_st: 0.021452754730300953, dphi_a_st: 0.01816496412588622, dphi_a_sw: -0.006224401076852429, bias: -0.5376507459311962}
      swing_ankle: {phi_a_sw: 0.006235953371262449, dphi_a_sw: -0.09379164243608566, bias: 0.052787821923067774}
      hip_adduction: {phi_a_st: 0.14591003980995745, dphi_a_st: 0.03564461380998846, phi_roll: -0.012646056061364264, phi_yaw: -0.11543080034607697, phi_add: 0.09124934740042202, dphi_roll: 0.12012614073954436, dphi_yaw: 0.04030390821483031, dphi_add: -0.0968304922020096, bias: 0.2242096439292327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0078607595050482, inter_leg: 0.9944969080609315, stance_knee: 1.0547260447737432, swing_knee: 0.8308868836816882, stance_ankle: 1.0203181402233978, swing_ankle: 0.9698708046513753, hip_adduction: 1.008776030914955}
    pd_gains:
      upper_body: {kp: 36.86217907413951, kd: 1.111096754005007}
      inter_leg: {kp: 28.053807132897624, kd: 0.19350865173429357}
      stance_knee: {kp: 39.62952228268998, kd: 1.2699166578932506}
      swing_knee: {kp: 2.7605292431843993, kd: 0.08986855865755654}
      stance_ankle: {kp: 34.46581556309814, kd: 0.37897126251545166}
      swing_ankle: {kp: 6.786067079606975, kd: 0.4325391458422058}
      hip_adduction: {kp: 15.53097544086399, kd: 1.0497624849659006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0321603507655663, phi_a_st: -0.17113939222117766, dphi_b: -0.03356437093718776, dphi_k_st: 0.06262735525674634, dphi_k_sw: -0.03610726059540175, dphi_a_st: 0.005330071217055775, bias: -0.4778090744551421}
      inter_leg: {phi_t_st: -0.035044539622747777, phi_il: 0.046323738790580646, phi_k_st: 0.05638469730701406, phi_k_sw: -0.10446469462443936, phi_a_st: 0.08340476022712721, dphi_il: -0.19799268113876944, bias: 0.5563171320566912}
      stance_knee: {phi_k_st: -0.020390545382334764, dphi_k_st: 0.09479268408014958, bias: 0.07978040470148386}
      swing_knee: {phi_k_sw: 0.07932769728958007, dphi_k_sw: 0.05687447768479998, bias: -0.11661790850374743}
      stance_ankle: {phi_b: -0.037621550564881784, phi_k_st: 0.006315286175269831, phi_a_st: 0.040071847586253664, phi_a_sw: 0.10788283583262133, dphi_t_st: -0.03458857957468633, dphi_il: -0.007438281182325383, dphi_k_st: 0.0325339175230326, dphi_a_st: -0.007806331372762165, dphi_a_sw: 0.021394541930945962, bias: -0.5281971731056817}
      swing_ankle: {phi_a_sw: -0.049630747035280524, dphi_a_sw: -0.10078245933153336, bias: 0.04500985924394966}
      hip_adduction: {phi_a_st: 0.13973344481380887, dphi_a_st: 0.014415151216922089, phi_roll: 0.0290810032631482, phi_yaw: -0.11154645544328685, phi_add: 0.10415110618638274, dphi_roll: 0.10789879236961239, dphi_yaw: 0.05239283175644523, dphi_add: -0.11330222709906519, bias: 0.2291777224423555}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235072346485039, inter_leg: 0.9643543345884288, stance_knee: 0.9991866432234879, swing_knee: 0.8336665452109373, stance_ankle: 1.0147886362061695, swing_ankle: 0.9888422617907194, hip_adduction: 1.0039952834771169}
    pd_gains:
      upper_body: {kp: 36.87354095264689, kd: 1.0666527316970664}
      inter_leg: {kp: 28.046060574414593, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63465186571069, kd: 1.2973776230779461}
      swing_knee: {kp: 2.760966290296998, kd: 0.08983314411269559}
      stance_ankle: {kp: 34.469491461374105, kd: 0.44310321830171195}
      swing_ankle: {kp: 6.757286658878347, kd: 0.436679466921304}
      hip_adduction: {kp: 15.540738540248187, kd: 1.0350649317702005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040525850866960866, phi_a_st: -0.18396402626589306, dphi_b: -0.020775631801925216, dphi_k_st: 0.05921795741184304, dphi_k_sw: -0.038122991022151526, dphi_a_st: 0.0048620436859999104, bias: -0.46417277284988034}
      inter_leg: {phi_t_st: -0.031586813872470046, phi_il: -0.04321980048989043, phi_k_st: 0.06873773005515336, phi_k_sw: -0.15474987400078283, phi_a_st: 0.06766346838148905, dphi_il: -0.17490802075457337, bias: 0.49850687865564963}
      stance_knee: {phi_k_st: -0.014260086919761907, dphi_k_st: 0.07796617666270358, bias: 0.06933983918500711}
      swing_knee: {phi_k_sw: 0.0793452858972549, dphi_k_sw: 0.01619436524525054, bias: -0.12084423606436714}
      stance_ankle: {phi_b: -0.041602564429205416, phi_k_st: 0.01616061053435975, phi_a_st: 0.03142843737611568, phi_a_sw: 0.08480616962867349, dphi_t_st: -0.05873653293307983, dphi_il: -0.030628757010207196, dphi_k_st: 0.024136385247504517, dphi_a_st: 0.0038081493633795637, dphi_a_sw: -0.0040469030465749714, bias: -0.5223810602161522}
      swing_ankle: {phi_a_sw: -0.044399848312580176, dphi_a_sw: -0.09810249513468906, bias: 0.06073337383732944}
      hip_adduction: {phi_a_st: 0.16175531110889405, dphi_a_st: 0.014991187750238475, phi_roll: 0.030165139370480876, phi_yaw: -0.10334389472009128, phi_add: 0.10156614954294875, dphi_roll: 0.14557745759237045, dphi_yaw: 0.0657730747597878, dphi_add: -0.08127260270442595, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281256667188212, inter_leg: 1.0019589784984189, stance_knee: 1.0150563362160292, swing_knee: 0.8390759070305116, stance_ankle: 1.0449051281133834, swing_ankle: 0.9900201086359126, hip_adduction: 0.946973223418491}
    pd_gains:
      upper_body: {kp: 36.878516390469436, kd: 1.0793247402774169}
      inter_leg: {kp: 28.016907274903716, kd: 0.1966076947100923}
      stance_knee: {kp: 39.62422204479829, kd: 1.3073152502375882}
      swing_knee: {kp: 2.757650959319836, kd: 0.09210767385599034}
      stance_ankle: {kp: 34.50801854173067, kd: 0.3662197132100137}
      swing_ankle: {kp: 6.789736537867062, kd: 0.4491918295256683}
      hip_adduction: {kp: 15.538964713590927, kd: 1.0602977419296573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02980324889311473, phi_a_st: -0.18108630811129459, dphi_b: -0.041420470093037384, dphi_k_st: 0.05566827880874379, dphi_k_sw: -0.004665825748981986, dphi_a_st: 0.003143762113364531, bias: -0.48041247536665616}
      inter_leg: {phi_t_st: -0.03368936926322477, phi_il: 0.03314463792396605, phi_k_st: 0.042885072517143824, phi_k_sw: -0.19579084690405402, phi_a_st: 0.0736429019974245, dphi_il: -0.1992604450872364, bias: 0.5007545417055375}
      stance_knee: {phi_k_st: -0.02024299725066841, dphi_k_st: 0.10595978641682523, bias: 0.07247675563199496}
      swing_knee: {phi_k_sw: 0.10383288187328926, dphi_k_sw: 0.053577853064306305, bias: -0.12743927774337674}
      stance_ankle: {phi_b: -0.0476332250511195, phi_k_st: 0.020694360517367016, phi_a_st: 0.053097460789937864, phi_a_sw: 0.11166730311895423, dphi_t_st: -0.04234294625344103, dphi_il: -0.04253410966706302, dphi_k_st: 0.030888784427465732, dphi_a_st: -0.016707625970831006, dphi_a_sw: -0.00011320043904648096, bias: -0.587237655999886}
      swing_ankle: {phi_a_sw: -0.07083322578938187, dphi_a_sw: -0.08784248793086011, bias: 0.07782003579660508}
      hip_adduction: {phi_a_st: 0.15073377856039977, dphi_a_st: 0.012237814095862927, phi_roll: -0.0037560249605831223, phi_yaw: -0.10452340165843947, phi_add: 0.07422766232259546, dphi_roll: 0.14584897696340382, dphi_yaw: 0.05543976312681805, dphi_add: -0.059775892156179816, bias: 0.22527564377740794}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.008648781270928, inter_leg: 0.9961397751633322, stance_knee: 1.0551176555054897, swing_knee: 0.8419724859560881, stance_ankle: 1.0386360259345906, swing_ankle: 0.9953943719656914, hip_adduction: 1.020105919389497}
    pd_gains:
      upper_body: {kp: 36.88009678883215, kd: 1.1157857581610935}
      inter_leg: {kp: 28.04072114553266, kd: 0.21698162006751545}
      stance_knee: {kp: 39.637095631881564, kd: 1.2789070883962077}
      swing_knee: {kp: 2.7609192472725703, kd: 0.11975791767726515}
      stance_ankle: {kp: 34.45285865591374, kd: 0.3748539653042731}
      swing_ankle: {kp: 6.7814137551893, kd: 0.42474570667012335}
      hip_adduction: {kp: 15.538206902562042, kd: 1.046536522269711}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04138614732796267, phi_a_st: -0.17615592382281842, dphi_b: -0.04462753430104173, dphi_k_st: 0.05821142539543885, dphi_k_sw: -0.005930257949631113, dphi_a_st: -0.010419094854231812, bias: -0.48106301650062155}
      inter_leg: {phi_t_st: -0.009069766432576372, phi_il: 0.03762644101257546, phi_k_st: 0.044358568526917656, phi_k_sw: -0.10520516778725557, phi_a_st: 0.07371787729835527, dphi_il: -0.18926041041346875, bias: 0.5384817552900216}
      stance_knee: {phi_k_st: -0.02524105995334201, dphi_k_st: 0.09284842477779917, bias: 0.08662499142005141}
      swing_knee: {phi_k_sw: 0.06906811996399154, dphi_k_sw: 0.06022292135089891, bias: -0.12938184431073438}
      stance_ankle: {phi_b: -0.04758133915233262, phi_k_st: -0.008838827141440419, phi_a_st: 0.046018617113296786, phi_a_sw: 0.1234784168493675, dphi_t_st: -0.03192334593789665, dphi_il: -0.011793375339348523, dphi_k_st: 0.02814698888162214, dphi_a_st: 0.013831757400422591, dphi_a_sw: -0.014927290429615043, bias: -0.5275373322468723}
      swing_ankle: {phi_a_sw: -0.04767219585266486, dphi_a_sw: -0.11206463543988769, bias: 0.05563458904131564}
      hip_adduction: {phi_a_st: 0.14804188002688387, dphi_a_st: 0.013140914620243149, phi_roll: 0.025694835956797776, phi_yaw: -0.11213600940485849, phi_add: 0.1084073921327278, dphi_roll: 0.1046737509834262, dphi_yaw: 0.03354270111800995, dphi_add: -0.08469312950149037, bias: 0.21263795119931334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0039870736634178, inter_leg: 0.9905389844736276, stance_knee: 1.0071166197201888, swing_knee: 0.8372817281136915, stance_ankle: 1.003919414182021, swing_ankle: 0.9662467240476623, hip_adduction: 1.0298174680050178}
    pd_gains:
      upper_body: {kp: 36.863603743393995, kd: 1.1191018668558537}
      inter_leg: {kp: 28.062112276098386, kd: 0.21014272500420692}
      stance_knee: {kp: 39.63417499225257, kd: 1.2727756956284701}
      swing_knee: {kp: 2.75964706209206, kd: 0.09036772028657492}
      stance_ankle: {kp: 34.454467864171306, kd: 0.37083340615281585}
      swing_ankle: {kp: 6.78091115824974, kd: 0.44528379802811935}
      hip_adduction: {kp: 15.53318162368348, kd: 1.0524326040402985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03854106077545965, phi_a_st: -0.17851803760667587, dphi_b: -0.04097235167872704, dphi_k_st: 0.06423854267620585, dphi_k_sw: -0.03662614704856441, dphi_a_st: 0.011454066408047685, bias: -0.4783018589214177}
      inter_leg: {phi_t_st: -0.02372476239068551, phi_il: 0.03782933761048602, phi_k_st: 0.03904186477880245, phi_k_sw: -0.11391952828836223, phi_a_st: 0.07545631518812213, dphi_il: -0.20217069661621923, bias: 0.5365045920489792}
      stance_knee: {phi_k_st: -0.030866545409931043, dphi_k_st: 0.10753598118997254, bias: 0.07661938095552479}
      swing_knee: {phi_k_sw: 0.07609338794821512, dphi_k_sw: 0.0357501505022321, bias: -0.14578909287565103}
      stance_ankle: {phi_b: -0.03892582019349379, phi_k_st: -0.009244195884400857, phi_a_st: 0.07834174650822233, phi_a_sw: 0.09966193454764541, dphi_t_st: -0.06874179899770366, dphi_il: -0.03955767669766431, dphi_k_st: 0.028855861975236517, dphi_a_st: 0.017459522306281332, dphi_a_sw: 0.008250921698083623, bias: -0.536124004117866}
      swing_ankle: {phi_a_sw: 0.02771223299561655, dphi_a_sw: -0.10074457509655105, bias: 0.052579769574215035}
      hip_adduction: {phi_a_st: 0.16053341740753432, dphi_a_st: -0.0021144940405822365, phi_roll: 0.030179252084712314, phi_yaw: -0.10696883631127502, phi_add: 0.11406408478886707, dphi_roll: 0.10295073989039139, dphi_yaw: 0.029895168273678326, dphi_add: -0.0829573415469029, bias: 0.20444687490986155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9781859922220968, inter_leg: 1.0108164454345874, stance_knee: 1.045825459468581, swing_knee: 0.838518024978449, stance_ankle: 1.0181847263507153, swing_ankle: 0.9837116905482027, hip_adduction: 0.9462143228257476}
    pd_gains:
      upper_body: {kp: 36.90171367809591, kd: 1.1344894182880552}
      inter_leg: {kp: 28.026914329072742, kd: 0.18549870316752537}
      stance_knee: {kp: 39.63449664710962, kd: 1.2603969633298922}
      swing_knee: {kp: 2.768998032826712, kd: 0.08644053372679322}
      stance_ankle: {kp: 34.48549745222303, kd: 0.37351885297984044}
      swing_ankle: {kp: 6.8016375108682725, kd: 0.44845793081894203}
      hip_adduction: {kp: 15.530194462609197, kd: 1.0405025011558178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03874534219807574, phi_a_st: -0.19037537707365287, dphi_b: -0.02547331353148803, dphi_k_st: 0.06572560833714731, dphi_k_sw: -0.02662860485734832, dphi_a_st: -0.017516883314666068, bias: -0.46730708920150477}
      inter_leg: {phi_t_st: -0.027578579481736507, phi_il: -0.031700679398417225, phi_k_st: 0.059373973051842645, phi_k_sw: -0.19270420728201565, phi_a_st: 0.055355636587636946, dphi_il: -0.15378469004190096, bias: 0.5396744504965723}
      stance_knee: {phi_k_st: 0.001440366065067004, dphi_k_st: 0.08377706679921021, bias: 0.055132217595394294}
      swing_knee: {phi_k_sw: 0.07393358490933499, dphi_k_sw: -0.0029766973987275886, bias: -0.13937388581791121}
      stance_ankle: {phi_b: -0.05036331596562045, phi_k_st: 0.00962469846915058, phi_a_st: 0.03472355637958548, phi_a_sw: 0.10921573590085103, dphi_t_st: -0.05773550300124522, dphi_il: -0.04388430479997962, dphi_k_st: 0.032323164514525576, dphi_a_st: -0.00998862743174721, dphi_a_sw: 0.0074713855649123865, bias: -0.5310789221085037}
      swing_ankle: {phi_a_sw: -0.05304561570326232, dphi_a_sw: -0.09538510799435447, bias: 0.07158690798308791}
      hip_adduction: {phi_a_st: 0.15431196748086973, dphi_a_st: -0.007439050470615944, phi_roll: 0.04768672438286707, phi_yaw: -0.10140051401618025, phi_add: 0.09207877076200187, dphi_roll: 0.1538098142836341, dphi_yaw: 0.07140774454192975, dphi_add: -0.07059066468802243, bias: 0.19757737112666365}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92152217720914, inter_leg: 0.9911530332154268, stance_knee: 0.9958632192992576, swing_knee: 0.8470624843628143, stance_ankle: 1.0100963288997349, swing_ankle: 0.9861281107823513, hip_adduction: 0.9622028631385947}
    pd_gains:
      upper_body: {kp: 36.889789998243415, kd: 1.1314848869984147}
      inter_leg: {kp: 28.03098927224886, kd: 0.20017840219975933}
      stance_knee: {kp: 39.63602374429554, kd: 1.2971256756642398}
      swing_knee: {kp: 2.757301888388355, kd: 0.09320478598395598}
      stance_ankle: {kp: 34.47074247602842, kd: 0.37123854293423186}
      swing_ankle: {kp: 6.7876196318706326, kd: 0.4281035981545655}
      hip_adduction: {kp: 15.522528643014324, kd: 1.0640406919863639}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05233012287274842, phi_a_st: -0.1989163605696025, dphi_b: -0.03127635856415182, dphi_k_st: 0.053080337478325, dphi_k_sw: -0.023367913329284885, dphi_a_st: -0.008239487351859467, bias: -0.4733444260911543}
      inter_leg: {phi_t_st: -0.0365503648122797, phi_il: -0.025191842451507865, phi_k_st: 0.05228317139524797, phi_k_sw: -0.16001284527132692, phi_a_st: 0.06366481509046809, dphi_il: -0.1985275512159469, bias: 0.5549847920183917}
      stance_knee: {phi_k_st: -0.006370821290335515, dphi_k_st: 0.08534309824288155, bias: 0.08805212954699544}
      swing_knee: {phi_k_sw: 0.07063572892111043, dphi_k_sw: 0.0084861840763406, bias: -0.12547690884332083}
      stance_ankle: {phi_b: -0.03825695788525297, phi_k_st: 0.013733893641157588, phi_a_st: 0.06633024055059417, phi_a_sw: 0.12718972149967497, dphi_t_st: -0.04809583841212464, dphi_il: -0.014860504117575505, dphi_k_st: 0.03368356816897554, dphi_a_st: 0.013704699356541268, dphi_a_sw: 0.014493263409559731, bias: -0.5430947686581777}
      swing_ankle: {phi_a_sw: -0.04301805414251593, dphi_a_sw: -0.10318251314453576, bias: 0.06794467878862265}
      hip_adduction: {phi_a_st: 0.1565165509253793, dphi_a_st: 0.012753891932217598, phi_roll: -0.009571812024520095, phi_yaw: -0.11216427416330049, phi_add: 0.0991174999063541, dphi_roll: 0.1361836593711202, dphi_yaw: 0.04905627379516312, dphi_add: -0.09272415034369151, bias: 0.22510510295975303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9106289081705405, inter_leg: 0.9771298991559797, stance_knee: 0.9950998139615019, swing_knee: 0.8867582009450216, stance_ankle: 1.011627461256203, swing_ankle: 0.9657133017714917, hip_adduction: 0.9869675420849546}
    pd_gains:
      upper_body: {kp: 36.84932010562987, kd: 1.1197067538155996}
      inter_leg: {kp: 28.05826941465209, kd: 0.19847974537588625}
      stance_knee: {kp: 39.613271343896514, kd: 1.2790393079014932}
      swing_knee: {kp: 2.7564031301124454, kd: 0.08581916909939402}
      stance_ankle: {kp: 34.46671543713939, kd: 0.37311662528461564}
      swing_ankle: {kp: 6.781559683346991, kd: 0.4346321973211045}
      hip_adduction: {kp: 15.521379551560921, kd: 1.0426015302648006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03145302614211409, phi_a_st: -0.18136935386362957, dphi_b: -0.03670998982910282, dphi_k_st: 0.0655920632657259, dphi_k_sw: -0.03388630986116455, dphi_a_st: -0.014768057805688562, bias: -0.45877935437133677}
      inter_leg: {phi_t_st: -0.030227470486130736, phi_il: -0.02906037592130483, phi_k_st: 0.04620394518742935, phi_k_sw: -0.20438723915973034, phi_a_st: 0.0570884829612494, dphi_il: -0.1932751403326526, bias: 0.5343418368085416}
      stance_knee: {phi_k_st: -0.017095007887862577, dphi_k_st: 0.09183718860966238, bias: 0.07637112491652304}
      swing_knee: {phi_k_sw: 0.07681539082106877, dphi_k_sw: 0.01988583438085851, bias: -0.12478414952162137}
      stance_ankle: {phi_b: -0.05554446435100388, phi_k_st: -0.0014305707323693153, phi_a_st: 0.062407835140622335, phi_a_sw: 0.11580146308533786, dphi_t_st: -0.07366013722373908, dphi_il: -0.0286260743432155, dphi_k_st: 0.03291056271230932, dphi_a_st: 0.014133468500886004, dphi_a_sw: -0.00576336156113049, bias: -0.5482781289988682}
      swing_ankle: {phi_a_sw: 0.006374481268249152, dphi_a_sw: -0.10791839103184957, bias: 0.05252091172219912}
      hip_adduction: {phi_a_st: 0.15358446651590918, dphi_a_st: -0.033697422136207876, phi_roll: -0.0166416217625501, phi_yaw: -0.09803830498248814, phi_add: 0.06979490009766637, dphi_roll: 0.11307094722734552, dphi_yaw: 0.047226820734288626, dphi_add: -0.07265057105904019, bias: 0.22397931624111198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9195374973925514, inter_leg: 0.9913090166063572, stance_knee: 0.9825974621912361, swing_knee: 0.8215158164492689, stance_ankle: 1.0153376790708453, swing_ankle: 0.9708263469906115, hip_adduction: 1.0084915353216337}
    pd_gains:
      upper_body: {kp: 36.85829135222759, kd: 1.1165581231654846}
      inter_leg: {kp: 28.035342116357157, kd: 0.19825374612739874}
      stance_knee: {kp: 39.62333456869652, kd: 1.280864833765288}
      swing_knee: {kp: 2.7575320426164307, kd: 0.0933786389769336}
      stance_ankle: {kp: 34.45210622734624, kd: 0.3642731799641716}
      swing_ankle: {kp: 6.749959739498855, kd: 0.4454277351366818}
      hip_adduction: {kp: 15.51910137945799, kd: 1.0595887722781931}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04026799401072013, phi_a_st: -0.17846829525976884, dphi_b: -0.02088302048448, dphi_k_st: 0.07211233637478007, dphi_k_sw: -0.04754609544385116, dphi_a_st: -0.008589789963943256, bias: -0.47412357206750083}
      inter_leg: {phi_t_st: -0.035064429037216946, phi_il: -0.035778778006429944, phi_k_st: 0.06466590837641217, phi_k_sw: -0.19978364882829422, phi_a_st: 0.06725619020655212, dphi_il: -0.21078503801396445, bias: 0.5531265944272993}
      stance_knee: {phi_k_st: -0.024224244369655534, dphi_k_st: 0.09486491371766279, bias: 0.07742283056456854}
      swing_knee: {phi_k_sw: 0.0895607372781326, dphi_k_sw: 0.024118337322272757, bias: -0.11628389249638486}
      stance_ankle: {phi_b: -0.04352352933453833, phi_k_st: -0.0004814984986427994, phi_a_st: 0.05174766524669891, phi_a_sw: 0.1124738528885035, dphi_t_st: -0.031111508156841564, dphi_il: -0.020892450247031756, dphi_k_st: 0.03419291093129022, dphi_a_st: 0.015056949998252928, dphi_a_sw: -0.0016553801706199818, bias: -0.5484783566878052}
      swing_ankle: {phi_a_sw: 0.015017913132556054, dphi_a_sw: -0.10460825098553074, bias: 0.05883080971980069}
      hip_adduction: {phi_a_st: 0.14571919586831122, dphi_a_st: -0.024519106621820143, phi_roll: 0.007358508430662998, phi_yaw: -0.12121749476017173, phi_add: 0.09017119343481547, dphi_roll: 0.1461854470643282, dphi_yaw: 0.058414607222573196, dphi_add: -0.11005905888245111, bias: 0.23532862168786015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324315750200927, inter_leg: 0.9997446978049628, stance_knee: 1.0536182080918466, swing_knee: 0.825098706766158, stance_ankle: 1.0275227612932991, swing_ankle: 0.9915761504789506, hip_adduction: 1.0001231058376294}
    pd_gains:
      upper_body: {kp: 36.864838746554454, kd: 1.1623275562667295}
      inter_leg: {kp: 28.06502979997598, kd: 0.19392363927059128}
      stance_knee: {kp: 39.64057204621738, kd: 1.2841114657468355}
      swing_knee: {kp: 2.7553905184825522, kd: 0.08999380410988445}
      stance_ankle: {kp: 34.47586520144939, kd: 0.4442519178151105}
      swing_ankle: {kp: 6.795496379478962, kd: 0.44267861408119397}
      hip_adduction: {kp: 15.540724087075871, kd: 1.0534080159548742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03939660753754333, phi_a_st: -0.1796857096403652, dphi_b: -0.024423495511786623, dphi_k_st: 0.04948468464791409, dphi_k_sw: -0.016925845450778958, dphi_a_st: 0.00349295695653129, bias: -0.46432431583782907}
      inter_leg: {phi_t_st: -0.043317885021193436, phi_il: 0.05348300606199721, phi_k_st: 0.04464403041562915, phi_k_sw: -0.1903827691066292, phi_a_st: 0.08448895670165994, dphi_il: -0.13662326497541127, bias: 0.5473157275758521}
      stance_knee: {phi_k_st: -0.014547528069347587, dphi_k_st: 0.09778434690710884, bias: 0.09413416832659555}
      swing_knee: {phi_k_sw: 0.0862924742227397, dphi_k_sw: 0.006276680122176485, bias: -0.12836235165772797}
      stance_ankle: {phi_b: -0.04292919363964569, phi_k_st: -0.0026423353723560115, phi_a_st: 0.03074354044155506, phi_a_sw: 0.10769108627607081, dphi_t_st: -0.06484695753613386, dphi_il: -0.01932005353096748, dphi_k_st: 0.015148267685532173, dphi_a_st: -0.01326194795223018, dphi_a_sw: -0.002997270721631736, bias: -0.5535104755174153}
      swing_ankle: {phi_a_sw: -0.0468935318328005, dphi_a_sw: -0.10575645661355777, bias: 0.07212048313852885}
      hip_adduction: {phi_a_st: 0.146747294524269, dphi_a_st: -0.03302784832556617, phi_roll: 0.02346450472034712, phi_yaw: -0.10997899595760675, phi_add: 0.09751436969096319, dphi_roll: 0.105188789054056, dphi_yaw: 0.026158009320681228, dphi_add: -0.09568736148190168, bias: 0.24881820804484436}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9223277456048553, inter_leg: 0.9826150263116075, stance_knee: 1.0477603432588354, swing_knee: 0.8203819488245016, stance_ankle: 1.046831471913628, swing_ankle: 0.9622329561916194, hip_adduction: 1.0002154959673906}
    pd_gains:
      upper_body: {kp: 36.857962127972925, kd: 1.1594776664685333}
      inter_leg: {kp: 28.06707857163757, kd: 0.20190640743069832}
      stance_knee: {kp: 39.635149641362354, kd: 1.290068839023766}
      swing_knee: {kp: 2.755509766926142, kd: 0.09708259023814446}
      stance_ankle: {kp: 34.47973367974889, kd: 0.3817390219276515}
      swing_ankle: {kp: 6.794838792163269, kd: 0.4416903327629674}
      hip_adduction: {kp: 15.540945793404223, kd: 1.0543698091601865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.032772716498015046, phi_a_st: -0.18194118649585034, dphi_b: -0.03768892563333947, dphi_k_st: 0.043777433755125904, dphi_k_sw: -0.017734434494473005, dphi_a_st: -0.00508824123395525, bias: -0.4627561173364054}
      inter_leg: {phi_t_st: -0.0487543194628646, phi_il: 0.004436605913023931, phi_k_st: 0.05825792436440088, phi_k_sw: -0.19273665908867965, phi_a_st: 0.07777337687235947, dphi_il: -0.1718244778767153, bias: 0.5222155276625549}
      stance_knee: {phi_k_st: -0.010409419737492903, dphi_k_st: 0.08622397677474856, bias: 0.06835886095673703}
      swing_knee: {phi_k_sw: 0.0804090818260054, dphi_k_sw: 0.012741689144371977, bias: -0.13978422416336228}
      stance_ankle: {phi_b: -0.038526767843924094, phi_k_st: -0.023813400306229606, phi_a_st: 0.048865700694344434, phi_a_sw: 0.10956326637786817, dphi_t_st: -0.07942080249102387, dphi_il: -0.008557948194211778, dphi_k_st: -0.021159702725979886, dphi_a_st: 0.01702755106542425, dphi_a_sw: -0.00967559419471711, bias: -0.5586335632843953}
      swing_ankle: {phi_a_sw: 0.024429977351424544, dphi_a_sw: -0.11607771167191892, bias: 0.069930221013619}
      hip_adduction: {phi_a_st: 0.15589734095936045, dphi_a_st: 0.006208258667870678, phi_roll: 0.030710638211777816, phi_yaw: -0.11802254270454927, phi_add: 0.09930514574320798, dphi_roll: 0.10792323998362134, dphi_yaw: 0.03714577463871048, dphi_add: -0.0649190882759793, bias: 0.20545071276354437}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9124999794779866, inter_leg: 1.0030563637067131, stance_knee: 1.0505345551034893, swing_knee: 0.821692488289542, stance_ankle: 1.013038176077147, swing_ankle: 0.9737644981657333, hip_adduction: 0.9534583013304511}
    pd_gains:
      upper_body: {kp: 36.87614899101073, kd: 1.1050406076033303}
      inter_leg: {kp: 28.06542295246685, kd: 0.20151574980580753}
      stance_knee: {kp: 39.642835528499226, kd: 1.2897880120221197}
      swing_knee: {kp: 2.7597591386012885, kd: 0.08147555629379558}
      stance_ankle: {kp: 34.487149010475065, kd: 0.37835840488972045}
      swing_ankle: {kp: 6.792383902897424, kd: 0.441265543871737}
      hip_adduction: {kp: 15.531905401278623, kd: 1.0386338817957865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033515214949947046, phi_a_st: -0.1872105787344825, dphi_b: -0.02942543083563732, dphi_k_st: 0.051398142395541024, dphi_k_sw: -0.03161894493814193, dphi_a_st: -0.0010436608339991608, bias: -0.4663324949861665}
      inter_leg: {phi_t_st: -0.016075463330860365, phi_il: 0.033650818561940785, phi_k_st: 0.051613824721432916, phi_k_sw: -0.18859572639831299, phi_a_st: 0.07283513395244995, dphi_il: -0.19712607063572568, bias: 0.5367586429486586}
      stance_knee: {phi_k_st: -0.02172823631877853, dphi_k_st: 0.09595801496986173, bias: 0.07684093433345686}
      swing_knee: {phi_k_sw: 0.08652489880770134, dphi_k_sw: 0.0660872580619225, bias: -0.13945093902127914}
      stance_ankle: {phi_b: -0.03141718999082758, phi_k_st: 0.0026228378094098055, phi_a_st: 0.05797382818826041, phi_a_sw: 0.10869612146480656, dphi_t_st: -0.05348930865392428, dphi_il: -0.021282491601860798, dphi_k_st: 0.03177026381371795, dphi_a_st: -0.003952439437225649, dphi_a_sw: 0.0017145977643747484, bias: -0.5213418468401225}
      swing_ankle: {phi_a_sw: 0.013840510874905121, dphi_a_sw: -0.1159584025958058, bias: 0.05523681674888335}
      hip_adduction: {phi_a_st: 0.16284170458813554, dphi_a_st: 0.004088316614158647, phi_roll: 0.027486090464775466, phi_yaw: -0.10533001925151374, phi_add: 0.09296773403173635, dphi_roll: 0.1537199378685707, dphi_yaw: 0.035108165157447, dphi_add: -0.08003560575677757, bias: 0.2239172726846644}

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
    learning_rates: {upper_body: 0.9233155448995397, inter_leg: 0.9754734339608502, stance_knee: 0.9989190023582908, swing_knee: 0.8949803631877554, stance_ankle: 1.010889610683091, swing_ankle: 0.971541579097458, hip_adduction: 1.006476214221169}
    pd_gains:
      upper_body: {kp: 36.874224068235115, kd: 1.076228977750322}
      inter_leg: {kp: 28.065188976797018, kd: 0.20199869066060178}
      stance_knee: {kp: 39.63753603064632, kd: 1.2742713440399893}
      swing_knee: {kp: 2.75197557277555, kd: 0.08639095718785238}
      stance_ankle: {kp: 34.46300604468982, kd: 0.3776689220037416}
      swing_ankle: {kp: 6.790673189868676, kd: 0.4577850367766298}
      hip_adduction: {kp: 15.525992284003886, kd: 1.0333472026654198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040803612191302775, phi_a_st: -0.1939523877559233, dphi_b: -0.038914170366435345, dphi_k_st: 0.056847685327589485, dphi_k_sw: -0.024493457516909328, dphi_a_st: 0.0034932491710588766, bias: -0.4741823254262984}
      inter_leg: {phi_t_st: -0.04933107283413135, phi_il: -0.019740697067562242, phi_k_st: 0.056019783324080065, phi_k_sw: -0.17858883964891678, phi_a_st: 0.07344381867182244, dphi_il: -0.2048286024762329, bias: 0.5533668984074476}
      stance_knee: {phi_k_st: -0.0042688733345062815, dphi_k_st: 0.09621418494043577, bias: 0.07996237915435789}
      swing_knee: {phi_k_sw: 0.06891888606896548, dphi_k_sw: 0.028905186854370716, bias: -0.1295902496551163}
      stance_ankle: {phi_b: -0.054151721591582894, phi_k_st: 0.018921233959900557, phi_a_st: 0.0440293221842907, phi_a_sw: 0.12092976807276389, dphi_t_st: -0.07230704734001689, dphi_il: -0.020314501616000482, dphi_k_st: 0.0209507396973233, dphi_a_st: -0.008116975918052601, dphi_a_sw: -0.0032646904654187606, bias: -0.5425890961054475}
      swing_ankle: {phi_a_sw: 0.013443343626561442, dphi_a_sw: -0.10001626999319897, bias: 0.07427291149714936}
      hip_adduction: {phi_a_st: 0.16041048493417087, dphi_a_st: 0.021075218384657375, phi_roll: -0.0014202988485113553, phi_yaw: -0.11077078583553158, phi_add: 0.0797173382350467, dphi_roll: 0.11053458714857912, dphi_yaw: 0.0567803506573561, dphi_add: -0.10629398462513479, bias: 0.21844070643467242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9116780813856988, inter_leg: 0.9829146169919216, stance_knee: 1.045592773318147, swing_knee: 0.8664402993220792, stance_ankle: 1.0080809663426284, swing_ankle: 0.9819139981144849, hip_adduction: 0.9707913410075767}
    pd_gains:
      upper_body: {kp: 36.88264146216665, kd: 1.0685587920444848}
      inter_leg: {kp: 28.045780304717344, kd: 0.20258667420590268}
      stance_knee: {kp: 39.63196755086266, kd: 1.3235067446251336}
      swing_knee: {kp: 2.7591098265200458, kd: 0.11918022493545585}
      stance_ankle: {kp: 34.46759869745368, kd: 0.4409315221820206}
      swing_ankle: {kp: 6.789541636149776, kd: 0.4368784945691123}
      hip_adduction: {kp: 15.475505686672674, kd: 1.0655819490770502}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03945551019769126, phi_a_st: -0.18677150546925336, dphi_b: -0.033696545327964234, dphi_k_st: 0.06818189653481396, dphi_k_sw: -0.0007573556879003213, dphi_a_st: -0.009540492035589926, bias: -0.47098347299556237}
      inter_leg: {phi_t_st: -0.04997544287534398, phi_il: -0.04123262606344609, phi_k_st: 0.04497480378405867, phi_k_sw: -0.16053393894514928, phi_a_st: 0.0688250371883102, dphi_il: -0.13557387805760288, bias: 0.4996923548849713}
      stance_knee: {phi_k_st: -0.019252855743417275, dphi_k_st: 0.0920511653546327, bias: 0.09393598278851602}
      swing_knee: {phi_k_sw: 0.08932543391303702, dphi_k_sw: 0.0014403794487279622, bias: -0.11508271314113164}
      stance_ankle: {phi_b: -0.03482084792761179, phi_k_st: -0.012794405940981085, phi_a_st: 0.03420092077109485, phi_a_sw: 0.12290324464609849, dphi_t_st: -0.06579413258593167, dphi_il: -0.0373008114152313, dphi_k_st: 0.021556552619463445, dphi_a_st: 0.02101284631776787, dphi_a_sw: -0.00378128530269721, bias: -0.5233618490481127}
      swing_ankle: {phi_a_sw: -0.049149232154980106, dphi_a_sw: -0.11012939600646594, bias: 0.06498587085499054}
      hip_adduction: {phi_a_st: 0.16716485211447163, dphi_a_st: -0.03481514228397399, phi_roll: 0.019056454274188124, phi_yaw: -0.1062749789136921, phi_add: 0.10210836378735373, dphi_roll: 0.10119888165717568, dphi_yaw: 0.05039848521598409, dphi_add: -0.07804222395957189, bias: 0.2142072040503943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290041489010538, inter_leg: 1.004686918892608, stance_knee: 1.0550749957157421, swing_knee: 0.8835191830144543, stance_ankle: 1.0178992664712183, swing_ankle: 0.9744107530275143, hip_adduction: 0.9588057929974435}
    pd_gains:
      upper_body: {kp: 36.88548643000585, kd: 1.0716161735786691}
      inter_leg: {kp: 28.048364623343353, kd: 0.20625344955168506}
      stance_knee: {kp: 39.63924904024901, kd: 1.2996448254354196}
      swing_knee: {kp: 2.761288301697702, kd: 0.11256517843263489}
      stance_ankle: {kp: 34.484662219091284, kd: 0.37764269670065076}
      swing_ankle: {kp: 6.816562188724582, kd: 0.4325722019315346}
      hip_adduction: {kp: 15.53108539087258, kd: 1.0470257913031171}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03997891420277252, phi_a_st: -0.1741701147882324, dphi_b: -0.034433361238918055, dphi_k_st: 0.06007570083583406, dphi_k_sw: -0.02668955994010703, dphi_a_st: 0.0003504857496499287, bias: -0.4658799330306075}
      inter_leg: {phi_t_st: -0.04717873048833178, phi_il: -0.026737738505289148, phi_k_st: 0.057103556594859516, phi_k_sw: -0.08719562956291992, phi_a_st: 0.03852149597679328, dphi_il: -0.13752753642236906, bias: 0.5136997415499823}
      stance_knee: {phi_k_st: -0.028320864720765598, dphi_k_st: 0.09666098925898436, bias: 0.08568772470622382}
      swing_knee: {phi_k_sw: 0.0802858330992566, dphi_k_sw: 0.019547819271773955, bias: -0.1270044560603998}
      stance_ankle: {phi_b: -0.04020658867924634, phi_k_st: 0.0013884971896137078, phi_a_st: 0.03353692550311825, phi_a_sw: 0.1222126414051364, dphi_t_st: -0.06172029745404394, dphi_il: -0.036678175280468614, dphi_k_st: 0.01979297100402491, dphi_a_st: 0.016460063800160827, dphi_a_sw: -0.01189467503658498, bias: -0.5260393574452741}
      swing_ankle: {phi_a_sw: 0.014528775169635128, dphi_a_sw: -0.10796222222466935, bias: 0.06879815028945649}
      hip_adduction: {phi_a_st: 0.14439117965929785, dphi_a_st: 0.024589582933889503, phi_roll: 0.026985583447903846, phi_yaw: -0.1243329533561297, phi_add: 0.11153225634567211, dphi_roll: 0.10344090251626226, dphi_yaw: 0.061699252152400144, dphi_add: -0.0690106794154938, bias: 0.22723817208720126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0267911383550408, inter_leg: 0.987441846401287, stance_knee: 1.053496520574628, swing_knee: 0.8439321340691673, stance_ankle: 1.00956000375551, swing_ankle: 0.9714043608646196, hip_adduction: 1.003935148782423}
    pd_gains:
      upper_body: {kp: 36.86875843910699, kd: 1.1265822490852269}
      inter_leg: {kp: 28.06233710502103, kd: 0.20462276347644884}
      stance_knee: {kp: 39.64281260686667, kd: 1.283538915327617}
      swing_knee: {kp: 2.760348154705369, kd: 0.06834502518515485}
      stance_ankle: {kp: 34.48455717326816, kd: 0.37631716464751336}
      swing_ankle: {kp: 6.803935043350936, kd: 0.43639247658092484}
      hip_adduction: {kp: 15.52795745268844, kd: 1.0512892236398208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04639290808587451, phi_a_st: -0.1682256542594133, dphi_b: -0.020644025591181347, dphi_k_st: 0.045877204567175485, dphi_k_sw: -0.028755350207143197, dphi_a_st: -0.007437842427773389, bias: -0.47347021561732106}
      inter_leg: {phi_t_st: -0.040293936866950444, phi_il: -0.028146080337475003, phi_k_st: 0.05403915178003774, phi_k_sw: -0.18902396028071022, phi_a_st: 0.040733328085536896, dphi_il: -0.2025750284080764, bias: 0.5372265354041414}
      stance_knee: {phi_k_st: 0.011960812935577204, dphi_k_st: 0.07132679435631266, bias: 0.0612899996744302}
      swing_knee: {phi_k_sw: 0.0672532602616873, dphi_k_sw: 0.006828721835350502, bias: -0.13998780803440147}
      stance_ankle: {phi_b: -0.046124879513109944, phi_k_st: 2.1795241366860327e-06, phi_a_st: 0.048423823891234244, phi_a_sw: 0.10300212579549049, dphi_t_st: -0.05202146679555571, dphi_il: -0.02786916769364592, dphi_k_st: 0.002367944186602892, dphi_a_st: -0.0039364771079886, dphi_a_sw: 0.0024218606485516755, bias: -0.5490017303314976}
      swing_ankle: {phi_a_sw: 0.01588343853691233, dphi_a_sw: -0.1013869472272485, bias: 0.08565517580607725}
      hip_adduction: {phi_a_st: 0.16096311836919772, dphi_a_st: -0.006684015746986974, phi_roll: 0.05949369776959232, phi_yaw: -0.12336051349592009, phi_add: 0.1007525988202847, dphi_roll: 0.14191156323118204, dphi_yaw: 0.041779516796882306, dphi_add: -0.0648252416549626, bias: 0.2050729786680537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234043872641964, inter_leg: 0.993426828082308, stance_knee: 0.9943961540771736, swing_knee: 0.818449644354096, stance_ankle: 1.0164030200472662, swing_ankle: 0.9659041526265921, hip_adduction: 0.9526912613961094}
    pd_gains:
      upper_body: {kp: 36.876914384551256, kd: 1.106943378924249}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.64489766309228, kd: 1.2898826408199342}
      swing_knee: {kp: 2.7606686322628824, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.45931449551654, kd: 0.3737650951827418}
      swing_ankle: {kp: 6.797184009269437, kd: 0.45490658983670523}
      hip_adduction: {kp: 15.533224014050036, kd: 1.036957869420706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03889771362713229, phi_a_st: -0.19694429529911725, dphi_b: -0.030904312866360535, dphi_k_st: 0.05626190417253121, dphi_k_sw: -0.02256033281521276, dphi_a_st: -0.005326660689289447, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.009767702966020739, phi_il: -0.03143716205667649, phi_k_st: 0.0545213759257744, phi_k_sw: -0.17577243943863302, phi_a_st: 0.06766346838148905, dphi_il: -0.19954138772231908, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -0.01358833295316498, dphi_k_st: 0.09236489655786238, bias: 0.07325409662226445}
      swing_knee: {phi_k_sw: 0.07081991791697023, dphi_k_sw: 0.06389168718418364, bias: -0.13903134134666764}
      stance_ankle: {phi_b: -0.04250626418312442, phi_k_st: 0.0007452866178529954, phi_a_st: 0.05257437206334107, phi_a_sw: 0.11501625167309046, dphi_t_st: -0.05270146844278793, dphi_il: -0.02010349848469629, dphi_k_st: 0.03933440997334749, dphi_a_st: 0.016257541174243044, dphi_a_sw: 0.008144070126711046, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.1044486281807961, bias: 0.06390757800539018}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.01281299037607447, phi_roll: -0.007386823357484893, phi_yaw: -0.11127386389207689, phi_add: 0.08738534219976812, dphi_roll: 0.14033159215344404, dphi_yaw: 0.03188459777568015, dphi_add: -0.11058059036326932, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9314272104854286, inter_leg: 0.9744250972211543, stance_knee: 1.002327652862717, swing_knee: 0.8870138272658828, stance_ankle: 1.0100100876957325, swing_ankle: 0.9758175960882147, hip_adduction: 1.0109855569968935}
    pd_gains:
      upper_body: {kp: 36.890437574951136, kd: 1.0723591420368488}
      inter_leg: {kp: 28.06270265123758, kd: 0.1953518718829052}
      stance_knee: {kp: 39.63470470570252, kd: 1.2762304254871804}
      swing_knee: {kp: 2.75808791023324, kd: 0.09603328277805258}
      stance_ankle: {kp: 34.458648586295205, kd: 0.3753996037937227}
      swing_ankle: {kp: 6.750977864389204, kd: 0.4438879370095175}
      hip_adduction: {kp: 15.540443460544957, kd: 1.0435311168628034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04709764316545633, phi_a_st: -0.17255381426669186, dphi_b: -0.02407652082734676, dphi_k_st: 0.043245959545786, dphi_k_sw: -0.037514594142039365, dphi_a_st: 0.002333789991865076, bias: -0.46368180331076947}
      inter_leg: {phi_t_st: -0.052355055179370245, phi_il: 0.006298322167580683, phi_k_st: 0.05983365604879106, phi_k_sw: -0.16235856157784195, phi_a_st: 0.06848848077870452, dphi_il: -0.1806140530642078, bias: 0.5344843586610724}
      stance_knee: {phi_k_st: 0.015185000567334827, dphi_k_st: 0.09141011051646104, bias: 0.06103889363621965}
      swing_knee: {phi_k_sw: 0.082204044892087, dphi_k_sw: 0.026350133577615436, bias: -0.14619934343101834}
      stance_ankle: {phi_b: -0.039377952972385194, phi_k_st: 0.01042610224905137, phi_a_st: 0.032112557785765244, phi_a_sw: 0.11195017775870499, dphi_t_st: -0.06426723604287018, dphi_il: -0.010414336927840356, dphi_k_st: 0.026035242305704705, dphi_a_st: 0.005575673336947756, dphi_a_sw: -0.0009077813968590672, bias: -0.5203648615314147}
      swing_ankle: {phi_a_sw: -0.012201777030523664, dphi_a_sw: -0.12619596495358668, bias: 0.07316709940522474}
      hip_adduction: {phi_a_st: 0.1448909683570641, dphi_a_st: 0.012442794073010726, phi_roll: 0.029159721707844408, phi_yaw: -0.09591332747551118, phi_add: 0.14026605537099252, dphi_roll: 0.150475559504154, dphi_yaw: 0.06112651770305336, dphi_add: -0.06377048461892092, bias: 0.2097407756819207}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9016186904430095, inter_leg: 1.0064967657377535, stance_knee: 1.0480291623229394, swing_knee: 0.8722025033991646, stance_ankle: 1.0412168811230857, swing_ankle: 1.0036050571571489, hip_adduction: 0.9571970508433865}
    pd_gains:
      upper_body: {kp: 36.86474327237966, kd: 1.111508433546806}
      inter_leg: {kp: 28.043759736323377, kd: 0.19541297288940207}
      stance_knee: {kp: 39.64264336064473, kd: 1.301128669981403}
      swing_knee: {kp: 2.7539638944074447, kd: 0.0958816691499624}
      stance_ankle: {kp: 34.496512237300315, kd: 0.3986628853639941}
      swing_ankle: {kp: 6.787145255720054, kd: 0.43136773206226925}
      hip_adduction: {kp: 15.519234021102541, kd: 1.034145432719974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045082418575215256, phi_a_st: -0.18328196532605093, dphi_b: -0.04492546882805124, dphi_k_st: 0.05022000565976173, dphi_k_sw: -0.006640188281380278, dphi_a_st: 0.0053537191727793315, bias: -0.46831704763756166}
      inter_leg: {phi_t_st: -0.033719854392380254, phi_il: 0.04447044959548803, phi_k_st: 0.06327667243490849, phi_k_sw: -0.13198993579990595, phi_a_st: 0.07285994339825078, dphi_il: -0.19622593664920449, bias: 0.49297761560410636}
      stance_knee: {phi_k_st: -0.013171474913561198, dphi_k_st: 0.08511531736923886, bias: 0.08098070706312328}
      swing_knee: {phi_k_sw: 0.09359672857710848, dphi_k_sw: 0.050609271803551105, bias: -0.1274989019984863}
      stance_ankle: {phi_b: -0.03278656244041664, phi_k_st: 0.010794163220015121, phi_a_st: 0.04271905313330574, phi_a_sw: 0.09426331319915009, dphi_t_st: -0.05499297605042393, dphi_il: -0.0291346093550929, dphi_k_st: -0.00663418266168924, dphi_a_st: 0.0169461218997217, dphi_a_sw: -0.008172562212939495, bias: -0.5410141273154968}
      swing_ankle: {phi_a_sw: -0.03830206812250541, dphi_a_sw: -0.09726095843939492, bias: 0.06875436745492418}
      hip_adduction: {phi_a_st: 0.13644488951249098, dphi_a_st: 0.03353993474687182, phi_roll: 0.003681901382141837, phi_yaw: -0.10773722259812277, phi_add: 0.08523794771082478, dphi_roll: 0.14851114557818043, dphi_yaw: 0.04394881396782518, dphi_add: -0.0718191403868095, bias: 0.2248283423520546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.000084970849411, inter_leg: 0.9832051292147206, stance_knee: 1.0049235635880256, swing_knee: 0.8125896509803835, stance_ankle: 1.014861386514963, swing_ankle: 0.981660537478756, hip_adduction: 0.936797630491517}
    pd_gains:
      upper_body: {kp: 36.88029956213309, kd: 1.1325755746117976}
      inter_leg: {kp: 28.052665371052775, kd: 0.20711550689862476}
      stance_knee: {kp: 39.63595784387175, kd: 1.2763455165368887}
      swing_knee: {kp: 2.762404963932364, kd: 0.0883997312186035}
      stance_ankle: {kp: 34.46340348276918, kd: 0.39054328830312923}
      swing_ankle: {kp: 6.795696349884872, kd: 0.44553836251832546}
      hip_adduction: {kp: 15.523066933873633, kd: 1.0295685690758725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04252971039822917, phi_a_st: -0.18888946786905483, dphi_b: -0.041971497646424924, dphi_k_st: 0.05247858903691334, dphi_k_sw: -0.030952839419576092, dphi_a_st: -0.002950796774692409, bias: -0.46224097868247294}
      inter_leg: {phi_t_st: -0.03272415159927585, phi_il: -0.024591433053290243, phi_k_st: 0.06558175969945255, phi_k_sw: -0.20112164481902167, phi_a_st: 0.0715942628533484, dphi_il: -0.1607295056580264, bias: 0.534299272348882}
      stance_knee: {phi_k_st: -0.010797843775223762, dphi_k_st: 0.09213864177786478, bias: 0.06127410392316837}
      swing_knee: {phi_k_sw: 0.06833333349876634, dphi_k_sw: 0.004204705260470928, bias: -0.13502719084063364}
      stance_ankle: {phi_b: -0.0493782316010826, phi_k_st: 0.014791898731317893, phi_a_st: 0.04302994962353761, phi_a_sw: 0.11986415124883948, dphi_t_st: -0.053217605382790176, dphi_il: -0.04658004498902171, dphi_k_st: 0.030355959452017724, dphi_a_st: 3.3189587135195806e-05, dphi_a_sw: -0.005326133790972621, bias: -0.533282072199455}
      swing_ankle: {phi_a_sw: 0.023756393999297645, dphi_a_sw: -0.0961630880591911, bias: 0.06865683473464829}
      hip_adduction: {phi_a_st: 0.14065164576780187, dphi_a_st: 0.019312777297045943, phi_roll: 0.032957365597808944, phi_yaw: -0.10348740297815297, phi_add: 0.08280206062757192, dphi_roll: 0.1345562316162125, dphi_yaw: 0.07176070809485562, dphi_add: -0.06603856917878019, bias: 0.2011444863873144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336063557266147, inter_leg: 0.9936047496237728, stance_knee: 1.0474639890162443, swing_knee: 0.8444403267346696, stance_ankle: 1.0045785706428352, swing_ankle: 0.9729971966474147, hip_adduction: 1.0031895180026775}
    pd_gains:
      upper_body: {kp: 36.88990588369284, kd: 1.1186702467581602}
      inter_leg: {kp: 28.06431260892981, kd: 0.21771597283051822}
      stance_knee: {kp: 39.6557178358221, kd: 1.2776110042157294}
      swing_knee: {kp: 2.7523232775519793, kd: 0.11338115515158333}
      stance_ankle: {kp: 34.4554278651581, kd: 0.36813142123024756}
      swing_ankle: {kp: 6.805792529168749, kd: 0.42669173397405863}
      hip_adduction: {kp: 15.533010606358939, kd: 1.0466402423424417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05580377141471841, phi_a_st: -0.1645718407806094, dphi_b: -0.028318790499012484, dphi_k_st: 0.040239427634815084, dphi_k_sw: -0.03323911635035213, dphi_a_st: -0.0033826013500490794, bias: -0.4646785495113878}
      inter_leg: {phi_t_st: -0.046031224224162184, phi_il: 0.006895868041110073, phi_k_st: 0.05596208787916289, phi_k_sw: -0.15624903220359826, phi_a_st: 0.06997720769781711, dphi_il: -0.170966509119878, bias: 0.5209222368584956}
      stance_knee: {phi_k_st: 0.008497172492405052, dphi_k_st: 0.07585873477925778, bias: 0.06632709502201924}
      swing_knee: {phi_k_sw: 0.07230119011916121, dphi_k_sw: 0.021554137270687643, bias: -0.14252977950979412}
      stance_ankle: {phi_b: -0.026428023619106355, phi_k_st: 0.01709362142669362, phi_a_st: 0.039087354908710945, phi_a_sw: 0.11001937196723523, dphi_t_st: -0.06603754035689535, dphi_il: -0.010517170783578653, dphi_k_st: 0.009558037069269613, dphi_a_st: 0.009182047069412808, dphi_a_sw: -0.008688892389371983, bias: -0.5755144444250869}
      swing_ankle: {phi_a_sw: -0.012054883335152788, dphi_a_sw: -0.0910441643877622, bias: 0.05713085063738112}
      hip_adduction: {phi_a_st: 0.1554623763939689, dphi_a_st: 0.000614142344293662, phi_roll: 0.02957771388484047, phi_yaw: -0.11986493133562189, phi_add: 0.0719098460359202, dphi_roll: 0.1583866871998029, dphi_yaw: 0.04739898824982995, dphi_add: -0.07110088236274822, bias: 0.21330927571083683}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253677480883605, inter_leg: 1.0036850177363867, stance_knee: 0.9924823645159692, swing_knee: 0.8793886452766956, stance_ankle: 1.0141319533311406, swing_ankle: 0.9633892677117755, hip_adduction: 1.002812463477792}
    pd_gains:
      upper_body: {kp: 36.870132287616, kd: 1.1226642067340578}
      inter_leg: {kp: 28.046830549835963, kd: 0.19786841115366532}
      stance_knee: {kp: 39.62811838126733, kd: 1.2944980192734643}
      swing_knee: {kp: 2.759253446817075, kd: 0.08952922779864705}
      stance_ankle: {kp: 34.47943463208446, kd: 0.35924077839411567}
      swing_ankle: {kp: 6.746708352490297, kd: 0.4484203993216631}
      hip_adduction: {kp: 15.531934765512565, kd: 1.0493811114158902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04302849407100329, phi_a_st: -0.21212457698236148, dphi_b: -0.02119075438884974, dphi_k_st: 0.0742010905083158, dphi_k_sw: -0.023191121615375662, dphi_a_st: 0.01672630154997829, bias: -0.4716987059365643}
      inter_leg: {phi_t_st: -0.0362599611990249, phi_il: 0.05673267085336509, phi_k_st: 0.059557899738685256, phi_k_sw: -0.18368919340445336, phi_a_st: 0.07547040474727508, dphi_il: -0.20275464593089546, bias: 0.5364718829952918}
      stance_knee: {phi_k_st: -0.015005492276473796, dphi_k_st: 0.09057344580465647, bias: 0.0672200861771005}
      swing_knee: {phi_k_sw: 0.09159237000967026, dphi_k_sw: 0.017351934010347587, bias: -0.10909543990387519}
      stance_ankle: {phi_b: -0.032670775595517565, phi_k_st: -0.003953691792264852, phi_a_st: 0.05627835863239016, phi_a_sw: 0.10774764023331794, dphi_t_st: -0.06469527698355573, dphi_il: -0.031468863497895544, dphi_k_st: 0.0009294709887585693, dphi_a_st: -0.012590338092244044, dphi_a_sw: 0.007632711232803434, bias: -0.5522705578685101}
      swing_ankle: {phi_a_sw: 0.022937083708661894, dphi_a_sw: -0.09911093791908228, bias: 0.06989488344726795}
      hip_adduction: {phi_a_st: 0.1554356201499415, dphi_a_st: 0.004232305568397937, phi_roll: 0.012668957940260657, phi_yaw: -0.11361520223511536, phi_add: 0.08460242122796117, dphi_roll: 0.09949344503942881, dphi_yaw: 0.03793157957354156, dphi_add: -0.10132732550531437, bias: 0.2444585740189449}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157031038699825, inter_leg: 0.9766746932506787, stance_knee: 0.9898194070181552, swing_knee: 0.8467258404514829, stance_ankle: 1.0153599036795877, swing_ankle: 0.9913240336590451, hip_adduction: 0.960849013436605}
    pd_gains:
      upper_body: {kp: 36.877688876065335, kd: 1.0767433010357013}
      inter_leg: {kp: 28.051665327883, kd: 0.19689317017965732}
      stance_knee: {kp: 39.631294969972004, kd: 1.2932683563199006}
      swing_knee: {kp: 2.763248520598932, kd: 0.08492802484135717}
      stance_ankle: {kp: 34.469804156475334, kd: 0.3821949116060311}
      swing_ankle: {kp: 6.796470466490512, kd: 0.4240741380393545}
      hip_adduction: {kp: 15.523981472035551, kd: 1.0533294273651852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05278889883544174, phi_a_st: -0.17489956831134823, dphi_b: -0.0300319316247189, dphi_k_st: 0.06417774178452955, dphi_k_sw: -0.03284591865284299, dphi_a_st: -0.004633600551864572, bias: -0.4671240899154712}
      inter_leg: {phi_t_st: -0.04110935802199641, phi_il: -0.026064258669389773, phi_k_st: 0.05368181943643988, phi_k_sw: -0.1082546940921091, phi_a_st: 0.07267588806006733, dphi_il: -0.19207029866934044, bias: 0.5092745776646096}
      stance_knee: {phi_k_st: -0.031919161180427195, dphi_k_st: 0.09546828939731786, bias: 0.10558018007860108}
      swing_knee: {phi_k_sw: 0.0875008344770799, dphi_k_sw: 0.01768979949818638, bias: -0.12223896756243849}
      stance_ankle: {phi_b: -0.03922912196651126, phi_k_st: -0.006699118898369474, phi_a_st: 0.06919423965176573, phi_a_sw: 0.13097109470589027, dphi_t_st: -0.041747367514349744, dphi_il: -0.03267619529502277, dphi_k_st: 0.021707834074362366, dphi_a_st: 0.017937596235345046, dphi_a_sw: -0.010162365251893244, bias: -0.5172665163391288}
      swing_ankle: {phi_a_sw: -0.04437748641189989, dphi_a_sw: -0.10567364105242087, bias: 0.07561997755644279}
      hip_adduction: {phi_a_st: 0.1654467333411149, dphi_a_st: -0.03257853267450117, phi_roll: -0.010741707087546418, phi_yaw: -0.1099572699006308, phi_add: 0.07059218282850722, dphi_roll: 0.14718241746599664, dphi_yaw: 0.0291981269334653, dphi_add: -0.08185833971771489, bias: 0.2282535328033901}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338489688676699, inter_leg: 0.9977225734827204, stance_knee: 1.0487000384166447, swing_knee: 0.8921627059192427, stance_ankle: 1.0229784969473796, swing_ankle: 1.0038533418558337, hip_adduction: 0.9991819775228629}
    pd_gains:
      upper_body: {kp: 36.87437232507717, kd: 1.113979167781324}
      inter_leg: {kp: 28.050788359865358, kd: 0.2109828029395893}
      stance_knee: {kp: 39.64369898509467, kd: 1.2808731025224018}
      swing_knee: {kp: 2.7608929123320705, kd: 0.09943778465488484}
      stance_ankle: {kp: 34.498034013823485, kd: 0.38157141401631317}
      swing_ankle: {kp: 6.791639197761424, kd: 0.43371735516143817}
      hip_adduction: {kp: 15.520907176676452, kd: 1.0605354374086045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06083502633267221, phi_a_st: -0.2008722777492525, dphi_b: -0.05179204356517418, dphi_k_st: 0.05765881754178774, dphi_k_sw: 0.002033684499581104, dphi_a_st: -0.012197052808404395, bias: -0.4675169318580138}
      inter_leg: {phi_t_st: -0.041156013719438236, phi_il: 0.022027857707905454, phi_k_st: 0.05776197994187147, phi_k_sw: -0.13461023408759293, phi_a_st: 0.05548990795929621, dphi_il: -0.20123351780713122, bias: 0.496591495403316}
      stance_knee: {phi_k_st: -0.0032815584112878575, dphi_k_st: 0.08580291731750479, bias: 0.0791270942969774}
      swing_knee: {phi_k_sw: 0.06953411319908845, dphi_k_sw: -0.011708611060311094, bias: -0.12447079622482234}
      stance_ankle: {phi_b: -0.032491855885394216, phi_k_st: -0.008677211704049765, phi_a_st: 0.03680447373541326, phi_a_sw: 0.10915940474697194, dphi_t_st: -0.07072940188785665, dphi_il: -0.02169145676925387, dphi_k_st: 0.03817977519610863, dphi_a_st: -0.010129285024765755, dphi_a_sw: -0.006269098259927282, bias: -0.5497880254124883}
      swing_ankle: {phi_a_sw: -0.04426410356595016, dphi_a_sw: -0.09111422380621537, bias: 0.04694767454999892}
      hip_adduction: {phi_a_st: 0.1311761283411826, dphi_a_st: 0.017550245626871123, phi_roll: 0.01752844307406308, phi_yaw: -0.1166221303231982, phi_add: 0.09259421534743485, dphi_roll: 0.10278220096114939, dphi_yaw: 0.06585416477014933, dphi_add: -0.07391955972674248, bias: 0.22036111523359042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9133276881837913, inter_leg: 0.9858526222733492, stance_knee: 0.989963221484193, swing_knee: 0.8186666849699202, stance_ankle: 1.010954289207309, swing_ankle: 0.9792500205411623, hip_adduction: 0.9665110386897602}
    pd_gains:
      upper_body: {kp: 36.880810072860896, kd: 1.148799619184493}
      inter_leg: {kp: 28.043547090941228, kd: 0.20772294424954338}
      stance_knee: {kp: 39.62680935250951, kd: 1.296266353529782}
      swing_knee: {kp: 2.7720433268116755, kd: 0.093500559967351}
      stance_ankle: {kp: 34.46511582134717, kd: 0.38056490748020055}
      swing_ankle: {kp: 6.780464146011019, kd: 0.4524941436274881}
      hip_adduction: {kp: 15.51943367685022, kd: 1.0510100703697758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04054919239384983, phi_a_st: -0.2022239597445727, dphi_b: -0.03235885325232847, dphi_k_st: 0.06730022102669393, dphi_k_sw: -0.028479204291970657, dphi_a_st: -0.00072932472019241, bias: -0.4824544749597683}
      inter_leg: {phi_t_st: -0.021626113349445194, phi_il: -0.025884038278461762, phi_k_st: 0.035235223169846196, phi_k_sw: -0.1904383193497329, phi_a_st: 0.04987145495429632, dphi_il: -0.19583731262062076, bias: 0.5369871566339014}
      stance_knee: {phi_k_st: -0.011670487462499369, dphi_k_st: 0.08128320228586922, bias: 0.0767799313176758}
      swing_knee: {phi_k_sw: 0.08211413835394783, dphi_k_sw: 0.02319105228237079, bias: -0.12344684859166888}
      stance_ankle: {phi_b: -0.04381002526111619, phi_k_st: 0.0062679538492626755, phi_a_st: 0.0430044861861403, phi_a_sw: 0.11274667641685078, dphi_t_st: -0.046363942209438805, dphi_il: -0.023845034220431736, dphi_k_st: 0.026395189531895593, dphi_a_st: 0.0146883232606085, dphi_a_sw: -0.007530218103516233, bias: -0.5327541684981406}
      swing_ankle: {phi_a_sw: 0.010595433890811556, dphi_a_sw: -0.10667329344436874, bias: 0.05833870755610395}
      hip_adduction: {phi_a_st: 0.14558862718053775, dphi_a_st: 0.018981757437940724, phi_roll: -0.007453757919149462, phi_yaw: -0.09740941762996409, phi_add: 0.09411725870008845, dphi_roll: 0.13724246591409014, dphi_yaw: 0.05296542239263795, dphi_add: -0.07197145936064174, bias: 0.23069262922919095}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277531995997154, inter_leg: 0.9631203264472589, stance_knee: 0.9983961760153676, swing_knee: 0.881765792751043, stance_ankle: 1.0120381611813065, swing_ankle: 0.9950513811236813, hip_adduction: 0.9765947221550735}
    pd_gains:
      upper_body: {kp: 36.88751560379551, kd: 1.0650203180297613}
      inter_leg: {kp: 28.0406369546625, kd: 0.19535880081085974}
      stance_knee: {kp: 39.6394695676739, kd: 1.3069700323532636}
      swing_knee: {kp: 2.7595312442104367, kd: 0.09518335179170714}
      stance_ankle: {kp: 34.46704833626521, kd: 0.36957936655246326}
      swing_ankle: {kp: 6.751987206729473, kd: 0.43589995359802663}
      hip_adduction: {kp: 15.538194268320158, kd: 1.0402632897749167}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0473040574740955, phi_a_st: -0.19415205828252083, dphi_b: -0.0180786954683948, dphi_k_st: 0.05829097706349218, dphi_k_sw: -0.03796745759007578, dphi_a_st: 0.01599669050549419, bias: -0.4547932826071829}
      inter_leg: {phi_t_st: -0.03477962317937144, phi_il: -0.044135405887734416, phi_k_st: 0.08345904213284393, phi_k_sw: -0.19124259183195283, phi_a_st: 0.08117312213584343, dphi_il: -0.17388687763335214, bias: 0.5354538579835669}
      stance_knee: {phi_k_st: -0.027234761886187182, dphi_k_st: 0.08424122029447624, bias: 0.06865299143470717}
      swing_knee: {phi_k_sw: 0.07537920508883716, dphi_k_sw: 0.01200491095400637, bias: -0.1255846007794844}
      stance_ankle: {phi_b: -0.03514642938730106, phi_k_st: 0.013431193358420287, phi_a_st: 0.022144953525227128, phi_a_sw: 0.0843792620974481, dphi_t_st: -0.06266285295291983, dphi_il: -0.03124256210017022, dphi_k_st: 0.028425950373533727, dphi_a_st: -0.0016194124917949648, dphi_a_sw: 0.0004144266067725123, bias: -0.5194441239489924}
      swing_ankle: {phi_a_sw: 0.013282210271132527, dphi_a_sw: -0.11092326050367109, bias: 0.06199842254942017}
      hip_adduction: {phi_a_st: 0.1348845501327122, dphi_a_st: 0.006072499360527657, phi_roll: 0.03235769716844596, phi_yaw: -0.12141772115947161, phi_add: 0.13003381544133125, dphi_roll: 0.13115620262538366, dphi_yaw: 0.06439067606067356, dphi_add: -0.07811998072398174, bias: 0.2469323733368435}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313876402911545, inter_leg: 0.9947970188225057, stance_knee: 1.0019338245034362, swing_knee: 0.8190482420337333, stance_ankle: 1.0162210201968724, swing_ankle: 0.9711261695160744, hip_adduction: 0.9602802713915891}
    pd_gains:
      upper_body: {kp: 36.881507501507464, kd: 1.1206330463026464}
      inter_leg: {kp: 28.063945750998776, kd: 0.20683985111583592}
      stance_knee: {kp: 39.6361513636754, kd: 1.2780911115474847}
      swing_knee: {kp: 2.7633170404776566, kd: 0.0964011852517855}
      stance_ankle: {kp: 34.483648628487444, kd: 0.37560674674051414}
      swing_ankle: {kp: 6.79517431216951, kd: 0.4487107747421334}
      hip_adduction: {kp: 15.532140978323087, kd: 1.0436450230598904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04228417680555007, phi_a_st: -0.17401394533136852, dphi_b: -0.027679753979383992, dphi_k_st: 0.052731340799838704, dphi_k_sw: -0.029465371741287546, dphi_a_st: 0.014207903905039341, bias: -0.4674190136763842}
      inter_leg: {phi_t_st: -0.03777726483473548, phi_il: -0.020517183316699248, phi_k_st: 0.06918631986202929, phi_k_sw: -0.1700943841893082, phi_a_st: 0.0360514049035981, dphi_il: -0.18042911416023716, bias: 0.5311107703529713}
      stance_knee: {phi_k_st: -0.017972474577386117, dphi_k_st: 0.10290079212783844, bias: 0.0588885940517997}
      swing_knee: {phi_k_sw: 0.0923833419747854, dphi_k_sw: 0.015599140792158033, bias: -0.13768881841961433}
      stance_ankle: {phi_b: -0.047011403182367816, phi_k_st: 0.025096694301165817, phi_a_st: 0.02470556737413141, phi_a_sw: 0.1110097705807687, dphi_t_st: -0.05527257584811073, dphi_il: -0.02559343484375179, dphi_k_st: 0.005792235205058181, dphi_a_st: -0.014227340621016507, dphi_a_sw: -0.001488762761449845, bias: -0.5404616383428478}
      swing_ankle: {phi_a_sw: 0.015875762041326347, dphi_a_sw: -0.10053962797398545, bias: 0.0723086719033783}
      hip_adduction: {phi_a_st: 0.15448633008837398, dphi_a_st: 0.029812922906882606, phi_roll: 0.034054201669567165, phi_yaw: -0.10901206896401064, phi_add: 0.09625063230090881, dphi_roll: 0.1476389660695643, dphi_yaw: 0.06200188378759692, dphi_add: -0.07187023965556329, bias: 0.20989608967976325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267839906321458, inter_leg: 1.001329101282026, stance_knee: 1.0571677172932614, swing_knee: 0.8674693992647421, stance_ankle: 1.0182281981003014, swing_ankle: 0.9877877319388237, hip_adduction: 0.9696646987213496}
    pd_gains:
      upper_body: {kp: 36.87373327261199, kd: 1.07651691734323}
      inter_leg: {kp: 28.041607391310052, kd: 0.21494102013840133}
      stance_knee: {kp: 39.63454222376694, kd: 1.3178602886400996}
      swing_knee: {kp: 2.75858112678329, kd: 0.1152211794617506}
      stance_ankle: {kp: 34.47092030290397, kd: 0.44162588957242865}
      swing_ankle: {kp: 6.7995447670065525, kd: 0.4302779354208736}
      hip_adduction: {kp: 15.475847830797296, kd: 1.0523112020676482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.037183533803479295, phi_a_st: -0.17428204943128212, dphi_b: -0.038531086926109376, dphi_k_st: 0.06491145128416227, dphi_k_sw: -0.011720299207795703, dphi_a_st: 0.007984335937275197, bias: -0.47862577019800717}
      inter_leg: {phi_t_st: -0.051569313141376666, phi_il: -0.02566474469638539, phi_k_st: 0.04512525310297109, phi_k_sw: -0.11055605862515061, phi_a_st: 0.07151080234642006, dphi_il: -0.13464287322527865, bias: 0.5184766087166361}
      stance_knee: {phi_k_st: -0.02659173707789941, dphi_k_st: 0.09292744153527192, bias: 0.0974757129401992}
      swing_knee: {phi_k_sw: 0.08367900092072719, dphi_k_sw: 0.019222858534167796, bias: -0.11530081593627667}
      stance_ankle: {phi_b: -0.037730317751765614, phi_k_st: -0.008553298079155955, phi_a_st: 0.037764423475410244, phi_a_sw: 0.12964672016433387, dphi_t_st: -0.06867812682644736, dphi_il: -0.030269784424722612, dphi_k_st: 0.01274822461996526, dphi_a_st: 0.02323440028059935, dphi_a_sw: -0.011469089069135607, bias: -0.5253696925819007}
      swing_ankle: {phi_a_sw: -0.04351529606369414, dphi_a_sw: -0.10255687883217933, bias: 0.07959643827723416}
      hip_adduction: {phi_a_st: 0.16238897118465428, dphi_a_st: -0.03930415033875226, phi_roll: 0.022349139458884403, phi_yaw: -0.10921817028566079, phi_add: 0.10168780068759037, dphi_roll: 0.102746642389196, dphi_yaw: 0.023798506607736962, dphi_add: -0.0731482349810144, bias: 0.21390227545419538}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302389935538347, inter_leg: 0.9809304245437288, stance_knee: 1.0040331519980634, swing_knee: 0.901238004183378, stance_ankle: 1.0108254161792867, swing_ankle: 0.9748837343012272, hip_adduction: 0.9608935776153268}
    pd_gains:
      upper_body: {kp: 36.890244147550135, kd: 1.078422307939452}
      inter_leg: {kp: 28.03157466503707, kd: 0.21086117593411066}
      stance_knee: {kp: 39.64566977463329, kd: 1.2951819747296605}
      swing_knee: {kp: 2.767602838034646, kd: 0.08631243136600136}
      stance_ankle: {kp: 34.48481693581972, kd: 0.3732751598314199}
      swing_ankle: {kp: 6.783560218756737, kd: 0.4542068511856859}
      hip_adduction: {kp: 15.531894278273441, kd: 1.0399836005427503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04472821820484449, phi_a_st: -0.20716955238559523, dphi_b: -0.0238793351205186, dphi_k_st: 0.07046168686073813, dphi_k_sw: -0.031071752292366535, dphi_a_st: -0.0033149929441023164, bias: -0.47425119969184076}
      inter_leg: {phi_t_st: -0.03890478475687984, phi_il: -0.02674947195746105, phi_k_st: 0.059688152398684254, phi_k_sw: -0.20445565799243878, phi_a_st: 0.034885944931466996, dphi_il: -0.19320695167079033, bias: 0.5434151693743593}
      stance_knee: {phi_k_st: -0.008256401804522922, dphi_k_st: 0.10470268023893994, bias: 0.056436335165066895}
      swing_knee: {phi_k_sw: 0.08623726375276536, dphi_k_sw: 0.01254317181219755, bias: -0.12437342497428118}
      stance_ankle: {phi_b: -0.03570484873131802, phi_k_st: 0.00715417358328028, phi_a_st: 0.0402591366708095, phi_a_sw: 0.10409861243929583, dphi_t_st: -0.0467074978329173, dphi_il: -0.039518778602785416, dphi_k_st: 0.02086195054704502, dphi_a_st: -0.009964541083718553, dphi_a_sw: -0.0018826811847080728, bias: -0.5359555543491711}
      swing_ankle: {phi_a_sw: 0.027024499663277052, dphi_a_sw: -0.10974131930016816, bias: 0.06365719472097807}
      hip_adduction: {phi_a_st: 0.14782289379763022, dphi_a_st: 0.024942340168698354, phi_roll: -0.015766996047427193, phi_yaw: -0.12575100053843527, phi_add: 0.08658268562748768, dphi_roll: 0.14390755368034108, dphi_yaw: 0.055934552646421554, dphi_add: -0.07230992977422895, bias: 0.23614852321613133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270551062838516, inter_leg: 0.9741805818734178, stance_knee: 1.0074208587973654, swing_knee: 0.8243294936934195, stance_ankle: 1.027487682542458, swing_ankle: 0.9822815798495323, hip_adduction: 0.9563428544785438}
    pd_gains:
      upper_body: {kp: 36.87973814345265, kd: 1.0760148993180683}
      inter_leg: {kp: 28.049703821935722, kd: 0.21170798839981436}
      stance_knee: {kp: 39.64020666253655, kd: 1.275333527870946}
      swing_knee: {kp: 2.763224861961633, kd: 0.08104537075239837}
      stance_ankle: {kp: 34.46143187509428, kd: 0.3802345033242588}
      swing_ankle: {kp: 6.793254639074379, kd: 0.45544133831997574}
      hip_adduction: {kp: 15.526858039095341, kd: 1.0431386696429554}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03896429830886628, phi_a_st: -0.20448858771050538, dphi_b: -0.04163941739267432, dphi_k_st: 0.05591811921837428, dphi_k_sw: -0.024937772717237645, dphi_a_st: 0.012159889061986595, bias: -0.46540436605847324}
      inter_leg: {phi_t_st: -0.031641106457152735, phi_il: -0.029265885150669933, phi_k_st: 0.06878419386139106, phi_k_sw: -0.19149931949453128, phi_a_st: 0.06880204021719812, dphi_il: -0.210088390207622, bias: 0.5389316696711226}
      stance_knee: {phi_k_st: -0.005017912659003287, dphi_k_st: 0.10269490134068222, bias: 0.08530159156538511}
      swing_knee: {phi_k_sw: 0.08944672365241944, dphi_k_sw: 0.024481094947105576, bias: -0.1311538725806155}
      stance_ankle: {phi_b: -0.050053993397258606, phi_k_st: 0.01156421780128239, phi_a_st: 0.031070380140497768, phi_a_sw: 0.12166233550144206, dphi_t_st: -0.047961262890884176, dphi_il: -0.019430096617439628, dphi_k_st: 0.0413290622148453, dphi_a_st: -0.010314363146209269, dphi_a_sw: -0.006342342602757572, bias: -0.5373804906883496}
      swing_ankle: {phi_a_sw: 0.008125070914401386, dphi_a_sw: -0.09066777870709444, bias: 0.07365063325908638}
      hip_adduction: {phi_a_st: 0.14868918730061198, dphi_a_st: 0.03079147980718665, phi_roll: 0.0324281837646772, phi_yaw: -0.10884214261892072, phi_add: 0.09199045146974202, dphi_roll: 0.1354896284429225, dphi_yaw: 0.05253619704516206, dphi_add: -0.07261121057922053, bias: 0.21223548240957701}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253912148978364, inter_leg: 0.993426828082308, stance_knee: 0.9943961540771736, swing_knee: 0.8826029919550709, stance_ankle: 1.0164030200472662, swing_ankle: 1.0038604449879864, hip_adduction: 1.0035716010966287}
    pd_gains:
      upper_body: {kp: 36.88121254673059, kd: 1.0666527316970664}
      inter_leg: {kp: 28.058574841193142, kd: 0.19467893225414185}
      stance_knee: {kp: 39.64186886773411, kd: 1.2951609843505938}
      swing_knee: {kp: 2.76109798554113, kd: 0.08983314411269559}
      stance_ankle: {kp: 34.45931449551654, kd: 0.36272953117644857}
      swing_ankle: {kp: 6.757286658878347, kd: 0.43301398789612733}
      hip_adduction: {kp: 15.540738540248187, kd: 1.0596935900063933}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040525850866960866, phi_a_st: -0.19287718784325494, dphi_b: -0.020775631801925216, dphi_k_st: 0.05626190417253121, dphi_k_sw: -0.03987018059425923, dphi_a_st: 0.02012851662505428, bias: -0.4700481096803972}
      inter_leg: {phi_t_st: -0.04815857788307579, phi_il: -0.03143716205667649, phi_k_st: 0.08039361980625317, phi_k_sw: -0.18988017945347196, phi_a_st: 0.07389730411938134, dphi_il: -0.20200768017069104, bias: 0.5386351471740108}
      stance_knee: {phi_k_st: -0.010452882323321203, dphi_k_st: 0.08225440331799873, bias: 0.07708389014851127}
      swing_knee: {phi_k_sw: 0.07081991791697023, dphi_k_sw: 0.01619436524525054, bias: -0.12812541231494654}
      stance_ankle: {phi_b: -0.04250626418312442, phi_k_st: 0.01616061053435975, phi_a_st: 0.05257437206334107, phi_a_sw: 0.11982207596407224, dphi_t_st: -0.05873653293307983, dphi_il: -0.03220115948205962, dphi_k_st: 0.024136385247504517, dphi_a_st: 0.0038081493633795637, dphi_a_sw: -0.0041836209712840244, bias: -0.5487761694782632}
      swing_ankle: {phi_a_sw: 0.00954354879825894, dphi_a_sw: -0.11173169004472208, bias: 0.06881853616074085}
      hip_adduction: {phi_a_st: 0.16006831234334057, dphi_a_st: 0.016537220644450994, phi_roll: 0.030165139370480876, phi_yaw: -0.11127386389207689, phi_add: 0.13160561181096214, dphi_roll: 0.11451087727251934, dphi_yaw: 0.05930181699919782, dphi_add: -0.11058059036326932, bias: 0.2303161764524614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9254872953141107, inter_leg: 0.9913088398166778, stance_knee: 1.009359812167562, swing_knee: 0.81800089249235, stance_ankle: 1.0285938103454773, swing_ankle: 0.9801301023585453, hip_adduction: 0.9641204846382214}
    pd_gains:
      upper_body: {kp: 36.86772543972039, kd: 1.0699277902208415}
      inter_leg: {kp: 28.054364043707338, kd: 0.19723131543790492}
      stance_knee: {kp: 39.64184227847839, kd: 1.297095748912392}
      swing_knee: {kp: 2.7737141761289954, kd: 0.09214682621378796}
      stance_ankle: {kp: 34.47611554264109, kd: 0.3799779504719165}
      swing_ankle: {kp: 6.784355867059871, kd: 0.45185291655750626}
      hip_adduction: {kp: 15.533461101860997, kd: 1.034489049318835}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03746177594523255, phi_a_st: -0.20993574574239657, dphi_b: -0.031283767282896904, dphi_k_st: 0.06028584048948753, dphi_k_sw: -0.036422527016121066, dphi_a_st: -0.00444908991248738, bias: -0.46797021858480964}
      inter_leg: {phi_t_st: -0.0027779095873022384, phi_il: 0.04490210037505686, phi_k_st: 0.050213483480120884, phi_k_sw: -0.18791327260046567, phi_a_st: 0.06018323920449791, dphi_il: -0.19949307537764446, bias: 0.5438231377772982}
      stance_knee: {phi_k_st: 0.0009213732705140049, dphi_k_st: 0.10724892071828082, bias: 0.0714489899099835}
      swing_knee: {phi_k_sw: 0.08594902487296709, dphi_k_sw: 0.009817530421246872, bias: -0.12906681974842463}
      stance_ankle: {phi_b: -0.031136953257932625, phi_k_st: 0.0023943455782491248, phi_a_st: 0.03759866839752677, phi_a_sw: 0.10310650700351227, dphi_t_st: -0.05647684074954391, dphi_il: -0.029465198943997385, dphi_k_st: 0.021246156691005137, dphi_a_st: -0.0014169215915319205, dphi_a_sw: 0.008562966306542196, bias: -0.5316607159392379}
      swing_ankle: {phi_a_sw: 0.014402238450774079, dphi_a_sw: -0.10471000863561325, bias: 0.06329728997159335}
      hip_adduction: {phi_a_st: 0.13549420034698298, dphi_a_st: 0.012365018944858999, phi_roll: -0.01984586225797999, phi_yaw: -0.12162163352443484, phi_add: 0.08636358462016867, dphi_roll: 0.13676631804436845, dphi_yaw: 0.029678420592491116, dphi_add: -0.06355553826382378, bias: 0.22817025828664697}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9264304269798795, inter_leg: 1.0006001903808188, stance_knee: 1.014039425934622, swing_knee: 0.8937879142212746, stance_ankle: 1.0506740672234949, swing_ankle: 0.9561374482512583, hip_adduction: 1.0034731278137512}
    pd_gains:
      upper_body: {kp: 36.868834497576636, kd: 1.1180303270358665}
      inter_leg: {kp: 28.05147461819873, kd: 0.20669953473365238}
      stance_knee: {kp: 39.650508784191864, kd: 1.2726713230412414}
      swing_knee: {kp: 2.7532123084898736, kd: 0.10705427857472821}
      stance_ankle: {kp: 34.46156091981491, kd: 0.3881846174448533}
      swing_ankle: {kp: 6.7759226936830075, kd: 0.42477883882056644}
      hip_adduction: {kp: 15.529142064949879, kd: 1.0540180958801462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04807283324331975, phi_a_st: -0.2016954781316794, dphi_b: -0.020278281363361017, dphi_k_st: 0.03727525939312949, dphi_k_sw: -0.022499198896114004, dphi_a_st: -0.009902858296075859, bias: -0.48685514822485426}
      inter_leg: {phi_t_st: -0.044007693745976864, phi_il: 0.018486663633044485, phi_k_st: 0.06188140723702037, phi_k_sw: -0.1518106333093871, phi_a_st: 0.055481013933618886, dphi_il: -0.19205857878270127, bias: 0.5015066862795879}
      stance_knee: {phi_k_st: 0.0007155719483961753, dphi_k_st: 0.06976697815032551, bias: 0.08083185786456787}
      swing_knee: {phi_k_sw: 0.08643234821948902, dphi_k_sw: 0.01828537566557736, bias: -0.12636628327530441}
      stance_ankle: {phi_b: -0.04212147039056957, phi_k_st: 0.002832994749367139, phi_a_st: 0.04701422424843695, phi_a_sw: 0.1386548510453086, dphi_t_st: -0.06992042018157384, dphi_il: -0.026380872839551654, dphi_k_st: -0.009797077869206828, dphi_a_st: -0.01286842823086233, dphi_a_sw: 0.0013438770976640863, bias: -0.5441165387323551}
      swing_ankle: {phi_a_sw: -0.026328338845919664, dphi_a_sw: -0.11258198003629397, bias: 0.06815703601349729}
      hip_adduction: {phi_a_st: 0.1669029727032504, dphi_a_st: -0.014180764561348803, phi_roll: 0.03796341590981671, phi_yaw: -0.10223909045293668, phi_add: 0.09656683602486288, dphi_roll: 0.11833614683090521, dphi_yaw: 0.04562623195898405, dphi_add: -0.08439072524968849, bias: 0.19975139722501134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225670594068069, inter_leg: 1.0030858924842319, stance_knee: 0.9939831243316134, swing_knee: 0.8399080908316803, stance_ankle: 1.0451716318547641, swing_ankle: 0.964713426536931, hip_adduction: 1.0089579292557196}
    pd_gains:
      upper_body: {kp: 36.84951436980903, kd: 1.122214735659728}
      inter_leg: {kp: 28.059689614948457, kd: 0.1949062560135279}
      stance_knee: {kp: 39.64319223232552, kd: 1.2916865728735774}
      swing_knee: {kp: 2.7575879278426845, kd: 0.09722827159507959}
      stance_ankle: {kp: 34.45265885177092, kd: 0.3683029110821294}
      swing_ankle: {kp: 6.781484111180325, kd: 0.4283632047775338}
      hip_adduction: {kp: 15.519504208937786, kd: 1.057350241627078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034537456089392314, phi_a_st: -0.18664029310313524, dphi_b: -0.04216974770150108, dphi_k_st: 0.05563959704443108, dphi_k_sw: -0.024468797476901807, dphi_a_st: 0.001349277205749109, bias: -0.47264933941200776}
      inter_leg: {phi_t_st: -0.03837480221613295, phi_il: 0.038808911513674264, phi_k_st: 0.03700467682128669, phi_k_sw: -0.17192752625315802, phi_a_st: 0.06341864571520044, dphi_il: -0.19948995150102541, bias: 0.5133396854557666}
      stance_knee: {phi_k_st: -0.03580570157911162, dphi_k_st: 0.09257241388231756, bias: 0.062206439288499484}
      swing_knee: {phi_k_sw: 0.0742924301055315, dphi_k_sw: 0.053719443848059684, bias: -0.12846311125851478}
      stance_ankle: {phi_b: -0.030197900709000556, phi_k_st: 0.00348464393131003, phi_a_st: 0.04330294327954437, phi_a_sw: 0.12261791145718529, dphi_t_st: -0.0653905413963308, dphi_il: 0.0005664900353082869, dphi_k_st: 0.013670792162688742, dphi_a_st: 0.016834350985437008, dphi_a_sw: -0.002368615088681069, bias: -0.5375673586682498}
      swing_ankle: {phi_a_sw: -0.048920843407928294, dphi_a_sw: -0.10024758432172091, bias: 0.06757752879142177}
      hip_adduction: {phi_a_st: 0.16900192863987948, dphi_a_st: 0.0034113218715375324, phi_roll: -0.009594572469336635, phi_yaw: -0.10874381393914655, phi_add: 0.07393615215486526, dphi_roll: 0.11899126456782418, dphi_yaw: 0.047286830855593646, dphi_add: -0.10801106530844623, bias: 0.2399710941845193}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.918217166309124, inter_leg: 1.0163964701946235, stance_knee: 1.0444975481937702, swing_knee: 0.8167639507635158, stance_ankle: 1.0132097634056723, swing_ankle: 0.9635330613562696, hip_adduction: 0.9446868074017032}
    pd_gains:
      upper_body: {kp: 36.9092542781017, kd: 1.14378388355939}
      inter_leg: {kp: 28.03193336100078, kd: 0.19030296315929524}
      stance_knee: {kp: 39.63124158037009, kd: 1.2643931478034929}
      swing_knee: {kp: 2.7604800286508038, kd: 0.08094425997703816}
      stance_ankle: {kp: 34.47782476086228, kd: 0.37658679657315547}
      swing_ankle: {kp: 6.783541891129337, kd: 0.4531627834316723}
      hip_adduction: {kp: 15.533001581629211, kd: 1.0581421724930633}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030050149095034454, phi_a_st: -0.17268902338923653, dphi_b: -0.02102037680829687, dphi_k_st: 0.06331825481435263, dphi_k_sw: -0.02794259146129064, dphi_a_st: 0.012615594750880933, bias: -0.46784947500939666}
      inter_leg: {phi_t_st: -0.04262772684678909, phi_il: 0.06647860975271735, phi_k_st: 0.0637049578336872, phi_k_sw: -0.19255110408027185, phi_a_st: 0.04244914627603075, dphi_il: -0.16825609475110542, bias: 0.5359967011793122}
      stance_knee: {phi_k_st: -0.017213010734306304, dphi_k_st: 0.08807579077931954, bias: 0.06668557948319868}
      swing_knee: {phi_k_sw: 0.0911848631483725, dphi_k_sw: 0.0025936110083855904, bias: -0.14047672998290292}
      stance_ankle: {phi_b: -0.04000670145507482, phi_k_st: 0.008663541145502445, phi_a_st: 0.03714101690063761, phi_a_sw: 0.11301692300701444, dphi_t_st: -0.059347780176746495, dphi_il: -0.04353352856452273, dphi_k_st: 0.016255780336981718, dphi_a_st: 0.012831926710711677, dphi_a_sw: 0.0033852490193323876, bias: -0.5522806357717338}
      swing_ankle: {phi_a_sw: -0.04048593855463953, dphi_a_sw: -0.10207068227441289, bias: 0.06843811820288909}
      hip_adduction: {phi_a_st: 0.1471832530640073, dphi_a_st: -0.0012772210112127758, phi_roll: 0.025324920418348534, phi_yaw: -0.09450571049564897, phi_add: 0.09549721873733844, dphi_roll: 0.11875903077692022, dphi_yaw: 0.04420463485452307, dphi_add: -0.10290418638268209, bias: 0.20678413375141913}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9991220410484685, inter_leg: 0.9892776468028686, stance_knee: 1.0496987730051688, swing_knee: 0.880455648269811, stance_ankle: 1.024675574558199, swing_ankle: 0.9752752421115816, hip_adduction: 0.9499593894753268}
    pd_gains:
      upper_body: {kp: 36.90997730376735, kd: 1.1354690834689734}
      inter_leg: {kp: 28.027984508116194, kd: 0.20682933394347436}
      stance_knee: {kp: 39.62832597955898, kd: 1.2531191262660633}
      swing_knee: {kp: 2.7606156526245846, kd: 0.09302785008345645}
      stance_ankle: {kp: 34.492106786483426, kd: 0.3695173118904812}
      swing_ankle: {kp: 6.7769194323403825, kd: 0.46398913893558424}
      hip_adduction: {kp: 15.522877364159172, kd: 1.0551529104563744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05174257907549101, phi_a_st: -0.17660541683199707, dphi_b: -0.032095366192432015, dphi_k_st: 0.05824672053689871, dphi_k_sw: -0.026604784892516244, dphi_a_st: 8.709355967110624e-05, bias: -0.4815492487617546}
      inter_leg: {phi_t_st: -0.041907525973086716, phi_il: -0.028171136847705995, phi_k_st: 0.0479500346245316, phi_k_sw: -0.14648809456091946, phi_a_st: 0.04947899997824184, dphi_il: -0.2000609518190001, bias: 0.5519827712615737}
      stance_knee: {phi_k_st: -0.0024609444682133193, dphi_k_st: 0.09023103455052192, bias: 0.0932340365520273}
      swing_knee: {phi_k_sw: 0.08320857411178664, dphi_k_sw: 0.007690561708364412, bias: -0.13884294316562287}
      stance_ankle: {phi_b: -0.04817740712619205, phi_k_st: 0.0196835035466588, phi_a_st: 0.04862804182601786, phi_a_sw: 0.1189042709436537, dphi_t_st: -0.055887739682740266, dphi_il: -0.03914688722061753, dphi_k_st: 0.030093256540611187, dphi_a_st: -0.0023631950151551447, dphi_a_sw: 0.01114216751154316, bias: -0.53258189411955}
      swing_ankle: {phi_a_sw: -0.06172530536007537, dphi_a_sw: -0.10253097490076388, bias: 0.06882228747413824}
      hip_adduction: {phi_a_st: 0.1461111385275032, dphi_a_st: -0.009185426312147691, phi_roll: 0.052759583493170975, phi_yaw: -0.10142454887122805, phi_add: 0.11403671659433065, dphi_roll: 0.13327677686233494, dphi_yaw: 0.07586796299630638, dphi_add: -0.08288543282603715, bias: 0.19735651973034124}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9062147978755427, inter_leg: 1.0065414826346628, stance_knee: 1.0451732488977354, swing_knee: 0.8757606086897972, stance_ankle: 1.046068432117642, swing_ankle: 0.9995931309305843, hip_adduction: 0.9473755500314696}
    pd_gains:
      upper_body: {kp: 36.86781977829993, kd: 1.1183753065467728}
      inter_leg: {kp: 28.042764100865668, kd: 0.19447922777042165}
      stance_knee: {kp: 39.65083555964721, kd: 1.3116911615912439}
      swing_knee: {kp: 2.7558923521090777, kd: 0.10775104960288925}
      stance_ankle: {kp: 34.498265582176415, kd: 0.39291085607782034}
      swing_ankle: {kp: 6.78721096575688, kd: 0.4291956351180636}
      hip_adduction: {kp: 15.522422624416144, kd: 1.0358548112331583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051346953859792, phi_a_st: -0.18028566849284833, dphi_b: -0.046235744737753486, dphi_k_st: 0.05093561595268403, dphi_k_sw: 0.004204930839360293, dphi_a_st: 0.003200931553101645, bias: -0.4596696516003417}
      inter_leg: {phi_t_st: -0.03916999890901165, phi_il: 0.055127390971575825, phi_k_st: 0.05753411535678084, phi_k_sw: -0.13946202695881654, phi_a_st: 0.05960950609398487, dphi_il: -0.19915931320549562, bias: 0.49729254812150603}
      stance_knee: {phi_k_st: -0.024274373002018085, dphi_k_st: 0.08141377791002208, bias: 0.0790822855921973}
      swing_knee: {phi_k_sw: 0.08952442890356624, dphi_k_sw: 0.05592327895431748, bias: -0.12364133054827538}
      stance_ankle: {phi_b: -0.033683011703191754, phi_k_st: 0.016865863407211253, phi_a_st: 0.06402717137864514, phi_a_sw: 0.09050982875687064, dphi_t_st: -0.05844184840081446, dphi_il: -0.028580679038759743, dphi_k_st: -0.007567620498407235, dphi_a_st: 0.016837019404398388, dphi_a_sw: -0.009075350766199034, bias: -0.5468912055497047}
      swing_ankle: {phi_a_sw: -0.04560987950405794, dphi_a_sw: -0.10364528037970787, bias: 0.06623170831977268}
      hip_adduction: {phi_a_st: 0.14523036870788944, dphi_a_st: 0.036518040318260885, phi_roll: -0.0011190886711354596, phi_yaw: -0.1100813410774401, phi_add: 0.08786293091930593, dphi_roll: 0.15427178630798985, dphi_yaw: 0.046701183204458895, dphi_add: -0.07830022106281545, bias: 0.2197838827115439}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9180025885783938, inter_leg: 0.9852171566724808, stance_knee: 1.03981926875913, swing_knee: 0.8897096590133964, stance_ankle: 1.0092815291992572, swing_ankle: 0.9968950399339982, hip_adduction: 0.9863165541666832}
    pd_gains:
      upper_body: {kp: 36.86882325722612, kd: 1.1042019737925373}
      inter_leg: {kp: 28.048231081113965, kd: 0.19746829267381735}
      stance_knee: {kp: 39.63479978842968, kd: 1.2954565322223073}
      swing_knee: {kp: 2.7693281890968864, kd: 0.08960285166474381}
      stance_ankle: {kp: 34.468495844700605, kd: 0.36319001917495586}
      swing_ankle: {kp: 6.784994424600949, kd: 0.45319848593350665}
      hip_adduction: {kp: 15.543662456583718, kd: 1.0289947130175627}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048910174695102296, phi_a_st: -0.2122031423336152, dphi_b: -0.016268626697810425, dphi_k_st: 0.053184488282907165, dphi_k_sw: -0.039848976312575564, dphi_a_st: -0.005009615290927975, bias: -0.4696723300803709}
      inter_leg: {phi_t_st: -0.02921170595104978, phi_il: 0.043512077372144985, phi_k_st: 0.042823372460114424, phi_k_sw: -0.195431027394463, phi_a_st: 0.06977041636442102, dphi_il: -0.18502069819435848, bias: 0.5314238858972752}
      stance_knee: {phi_k_st: -0.012283068175056512, dphi_k_st: 0.09958210074178828, bias: 0.0644140942083136}
      swing_knee: {phi_k_sw: 0.07833592783403816, dphi_k_sw: 0.013286624572312344, bias: -0.1148766447350025}
      stance_ankle: {phi_b: -0.05061298976076817, phi_k_st: 0.013101987156097214, phi_a_st: 0.06060057383355685, phi_a_sw: 0.1195070990742111, dphi_t_st: -0.05392387735403366, dphi_il: -0.035787574007379384, dphi_k_st: 0.03531737875730055, dphi_a_st: 0.0308237264679496, dphi_a_sw: 0.0069591436842907205, bias: -0.5473516481029355}
      swing_ankle: {phi_a_sw: 0.017608611387076305, dphi_a_sw: -0.09784051130086095, bias: 0.0775711511701534}
      hip_adduction: {phi_a_st: 0.16694720195599355, dphi_a_st: 0.016289465059969144, phi_roll: -0.0038238313720924573, phi_yaw: -0.10660819166730187, phi_add: 0.06660545193455514, dphi_roll: 0.1175457751429597, dphi_yaw: 0.06790535099465377, dphi_add: -0.10260361521830597, bias: 0.22505902152773433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9278789571184599, inter_leg: 0.9810108975495226, stance_knee: 1.0410439605800417, swing_knee: 0.8958200275773075, stance_ankle: 1.0194695164801522, swing_ankle: 0.9996228674899985, hip_adduction: 0.9958245920651007}
    pd_gains:
      upper_body: {kp: 36.868120215267496, kd: 1.1073593558558135}
      inter_leg: {kp: 28.059404715345455, kd: 0.2008565140511671}
      stance_knee: {kp: 39.65166002803493, kd: 1.284617080211546}
      swing_knee: {kp: 2.768128916752691, kd: 0.08014592323335609}
      stance_ankle: {kp: 34.472479049874494, kd: 0.3778494835290905}
      swing_ankle: {kp: 6.78937263684777, kd: 0.4283845472846869}
      hip_adduction: {kp: 15.521619891547811, kd: 1.0537935326999892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04346746904910011, phi_a_st: -0.16172435183756034, dphi_b: -0.03211363745936525, dphi_k_st: 0.05717495628388797, dphi_k_sw: -0.008530055130419436, dphi_a_st: 0.00955568587261842, bias: -0.47588341224444}
      inter_leg: {phi_t_st: -0.05344791215719325, phi_il: 0.03686572221190927, phi_k_st: 0.06357726039859776, phi_k_sw: -0.18085925213270992, phi_a_st: 0.05902842853001805, dphi_il: -0.18807805592224655, bias: 0.5170687991725484}
      stance_knee: {phi_k_st: 0.0020625759061086903, dphi_k_st: 0.06597817405930383, bias: 0.07730076732024957}
      swing_knee: {phi_k_sw: 0.08523561973851386, dphi_k_sw: 0.05748693335439818, bias: -0.13061028031045172}
      stance_ankle: {phi_b: -0.042765884547512296, phi_k_st: 0.017797912093544685, phi_a_st: 0.05227542343452915, phi_a_sw: 0.13821784484451663, dphi_t_st: -0.06138299372081029, dphi_il: -0.019788231628708304, dphi_k_st: 0.03537717898601048, dphi_a_st: 0.015541561010163959, dphi_a_sw: -0.004465179385202132, bias: -0.5586476684465383}
      swing_ankle: {phi_a_sw: 0.01634343043638496, dphi_a_sw: -0.09039313071376728, bias: 0.07290109173013208}
      hip_adduction: {phi_a_st: 0.14970599600483028, dphi_a_st: -0.008307460929037606, phi_roll: 0.007162754075165633, phi_yaw: -0.11335832301012935, phi_add: 0.07969872998808375, dphi_roll: 0.10989579215225112, dphi_yaw: 0.05137379163913429, dphi_add: -0.05854690580792524, bias: 0.23075958540753766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9991969831049446, inter_leg: 1.0214298458147568, stance_knee: 1.046387776737239, swing_knee: 0.8352711302493121, stance_ankle: 1.0413182635998677, swing_ankle: 1.0005864790900163, hip_adduction: 0.9476638659495455}
    pd_gains:
      upper_body: {kp: 36.866480153703385, kd: 1.123628231910982}
      inter_leg: {kp: 28.04006913955041, kd: 0.1985255930648487}
      stance_knee: {kp: 39.64655384998699, kd: 1.2592394561393216}
      swing_knee: {kp: 2.7601189975453186, kd: 0.0895850029581777}
      stance_ankle: {kp: 34.500153700748214, kd: 0.3702333327025777}
      swing_ankle: {kp: 6.810309776843971, kd: 0.4378542515068504}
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
      upper_body: {phi_b: 0.04818911733872114, phi_a_st: -0.1928805072396268, dphi_b: -0.047944104305952515, dphi_k_st: 0.05388045787597183, dphi_k_sw: -0.03385423988685035, dphi_a_st: -0.01473953656788617, bias: -0.4812980853029293}
      inter_leg: {phi_t_st: -0.03521422995894462, phi_il: 0.04990828259276369, phi_k_st: 0.05974562812769479, phi_k_sw: -0.15537619246222217, phi_a_st: 0.06874176028221374, dphi_il: -0.1979304059883059, bias: 0.4965997889055624}
      stance_knee: {phi_k_st: -0.02037397104017549, dphi_k_st: 0.08760668969049334, bias: 0.07841876144842727}
      swing_knee: {phi_k_sw: 0.09512381189364504, dphi_k_sw: 0.011068678133907064, bias: -0.1399248369878431}
      stance_ankle: {phi_b: -0.027755000622011243, phi_k_st: 0.0029529355973761514, phi_a_st: 0.0449245307174253, phi_a_sw: 0.09701991088968899, dphi_t_st: -0.05607280486169679, dphi_il: -0.022611416830766222, dphi_k_st: -0.009568332766742994, dphi_a_st: 0.017974070925928096, dphi_a_sw: -0.0040469030465749714, bias: -0.5262792992272268}
      swing_ankle: {phi_a_sw: -0.05701921870935155, dphi_a_sw: -0.11995132385629168, bias: 0.05132056857225127}
      hip_adduction: {phi_a_st: 0.15815362971638003, dphi_a_st: 0.0393472142303761, phi_roll: 0.05106197685110026, phi_yaw: -0.10910973635231082, phi_add: 0.10315209041210982, dphi_roll: 0.15667090861308594, dphi_yaw: 0.07248656923731062, dphi_add: -0.0778772028929514, bias: 0.221470571115926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9902218012365508, inter_leg: 1.0149743305882282, stance_knee: 1.0412054787122225, swing_knee: 0.8316630609344545, stance_ankle: 1.014243974173257, swing_ankle: 0.9974491866023693, hip_adduction: 0.9487861064477248}
    pd_gains:
      upper_body: {kp: 36.87156482697403, kd: 1.0753463281989974}
      inter_leg: {kp: 28.03551351452397, kd: 0.1834947213780449}
      stance_knee: {kp: 39.64893928688964, kd: 1.2678264814105475}
      swing_knee: {kp: 2.760329131056771, kd: 0.08650129436805823}
      stance_ankle: {kp: 34.478981844826116, kd: 0.37494328641066005}
      swing_ankle: {kp: 6.7936318346277735, kd: 0.4467335377560801}
      hip_adduction: {kp: 15.506193037460212, kd: 1.06067525774648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036735022205176014, phi_a_st: -0.19219151650284375, dphi_b: -0.04422185120703352, dphi_k_st: 0.06754191533490103, dphi_k_sw: -0.004648597517884658, dphi_a_st: -7.083605902641875e-06, bias: -0.4687176500160815}
      inter_leg: {phi_t_st: -0.036175657629216575, phi_il: 0.05136079412511809, phi_k_st: 0.05747803407793898, phi_k_sw: -0.129561142193384, phi_a_st: 0.07053273918163123, dphi_il: -0.16844919553165189, bias: 0.5378696008964087}
      stance_knee: {phi_k_st: -0.002771382705953618, dphi_k_st: 0.09231465240056566, bias: 0.07461237221665447}
      swing_knee: {phi_k_sw: 0.10371929060687916, dphi_k_sw: 0.05973536314868924, bias: -0.14159210226378804}
      stance_ankle: {phi_b: -0.050173893656801825, phi_k_st: 0.010554391373376937, phi_a_st: 0.05479369798435085, phi_a_sw: 0.11539999408901273, dphi_t_st: -0.08889267535077229, dphi_il: -0.03825969779062169, dphi_k_st: -0.003529206984245117, dphi_a_st: 0.014176469333166773, dphi_a_sw: 0.0038336789595673952, bias: -0.5322878269866099}
      swing_ankle: {phi_a_sw: -0.06886040751401945, dphi_a_sw: -0.08662508996385956, bias: 0.0680392729941356}
      hip_adduction: {phi_a_st: 0.14788797640249807, dphi_a_st: 0.020120260392301848, phi_roll: 0.0012667839653717383, phi_yaw: -0.10334803178660325, phi_add: 0.09348815177826393, dphi_roll: 0.15246933995351944, dphi_yaw: 0.055459137771161564, dphi_add: -0.058295769059231006, bias: 0.22449085230655008}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92183712472369, inter_leg: 0.9845247639256093, stance_knee: 1.0412054787122225, swing_knee: 0.8470624843628143, stance_ankle: 1.0164222175587054, swing_ankle: 0.9795514619955226, hip_adduction: 0.9622028631385947}
    pd_gains:
      upper_body: {kp: 36.90413750978633, kd: 1.0623786001974467}
      inter_leg: {kp: 28.047831016060016, kd: 0.20017840219975933}
      stance_knee: {kp: 39.62936999791141, kd: 1.2678264814105475}
      swing_knee: {kp: 2.7638241519220252, kd: 0.09424411705928082}
      stance_ankle: {kp: 34.478981844826116, kd: 0.3828778391099254}
      swing_ankle: {kp: 6.7936318346277735, kd: 0.4281035981545655}
      hip_adduction: {kp: 15.533364046334102, kd: 1.0640406919863639}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05233012287274842, phi_a_st: -0.19219151650284375, dphi_b: -0.02504197389705225, dphi_k_st: 0.053080337478325, dphi_k_sw: -0.028890818317159353, dphi_a_st: -0.008239487351859467, bias: -0.4707544555149385}
      inter_leg: {phi_t_st: -0.029507919443486956, phi_il: -0.033671526695679715, phi_k_st: 0.06756451025094992, phi_k_sw: -0.16001284527132692, phi_a_st: 0.04990788233457231, dphi_il: -0.1985275512159469, bias: 0.4959422431935905}
      stance_knee: {phi_k_st: -0.0019031642502468204, dphi_k_st: 0.09231465240056566, bias: 0.08805212954699544}
      swing_knee: {phi_k_sw: 0.07554073463408739, dphi_k_sw: 0.00503040057237988, bias: -0.14159210226378804}
      stance_ankle: {phi_b: -0.04776563530060834, phi_k_st: 0.010554391373376937, phi_a_st: 0.040252326658692855, phi_a_sw: 0.1236522373013363, dphi_t_st: -0.04550068035332383, dphi_il: -0.014860504117575505, dphi_k_st: 0.040641968561864444, dphi_a_st: 0.013704699356541268, dphi_a_sw: 0.0038336789595673952, bias: -0.5322878269866099}
      swing_ankle: {phi_a_sw: -0.04558542265782711, dphi_a_sw: -0.10318251314453576, bias: 0.07111659555545137}
      hip_adduction: {phi_a_st: 0.14788797640249807, dphi_a_st: -0.008502120158528501, phi_roll: -0.009571812024520095, phi_yaw: -0.11216427416330049, phi_add: 0.09348815177826393, dphi_roll: 0.15246933995351944, dphi_yaw: 0.07213685155813193, dphi_add: -0.07091916306894885, bias: 0.20409151417789742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9193865666937925, inter_leg: 0.9759694369607061, stance_knee: 1.0545583778287544, swing_knee: 0.8779202389960372, stance_ankle: 1.0195690092112686, swing_ankle: 0.9750691388072539, hip_adduction: 0.9710104032756481}
    pd_gains:
      upper_body: {kp: 36.914280134458146, kd: 1.0737898593464004}
      inter_leg: {kp: 28.03767419133885, kd: 0.20865363691516345}
      stance_knee: {kp: 39.6316198182052, kd: 1.2922418176711241}
      swing_knee: {kp: 2.760475259046268, kd: 0.09125059196907823}
      stance_ankle: {kp: 34.485480993143746, kd: 0.3744620873204467}
      swing_ankle: {kp: 6.785367871702032, kd: 0.4489951704555302}
      hip_adduction: {kp: 15.522396386216608, kd: 1.0567858125796443}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03521664710989399, phi_a_st: -0.21269924708575758, dphi_b: -0.01797424463296215, dphi_k_st: 0.061383311237382374, dphi_k_sw: -0.035497527146941786, dphi_a_st: 0.0016363587957907587, bias: -0.46998662170517913}
      inter_leg: {phi_t_st: -0.037084820424002046, phi_il: -0.026756885072372175, phi_k_st: 0.06344801905065525, phi_k_sw: -0.20531133546470326, phi_a_st: 0.03822324108762721, dphi_il: -0.20796326902751416, bias: 0.55448233797034}
      stance_knee: {phi_k_st: -0.012288036717122678, dphi_k_st: 0.1059172000382293, bias: 0.07915606378770022}
      swing_knee: {phi_k_sw: 0.07916740766440519, dphi_k_sw: 0.011616859378691693, bias: -0.14410045445245545}
      stance_ankle: {phi_b: -0.03724491219047045, phi_k_st: 0.011214043044436472, phi_a_st: 0.0450628110731648, phi_a_sw: 0.12492657597495944, dphi_t_st: -0.04543782662101095, dphi_il: -0.02114124575031699, dphi_k_st: 0.016427071679180942, dphi_a_st: -0.008943832874080408, dphi_a_sw: 0.01372886455333204, bias: -0.5354573201416387}
      swing_ankle: {phi_a_sw: 0.012894087846399317, dphi_a_sw: -0.09809545017722589, bias: 0.07932731957277703}
      hip_adduction: {phi_a_st: 0.1487924139616208, dphi_a_st: 0.01540555002029542, phi_roll: -0.012360922722465124, phi_yaw: -0.11726482895659596, phi_add: 0.09851397424371561, dphi_roll: 0.14259734531124477, dphi_yaw: 0.05693164208658149, dphi_add: -0.07513807965760677, bias: 0.22792471415237434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9301384647182473, inter_leg: 0.9956812241224601, stance_knee: 1.0394690581660786, swing_knee: 0.8887434531477197, stance_ankle: 1.0107127741538338, swing_ankle: 0.9876688047839907, hip_adduction: 0.9839694870181727}
    pd_gains:
      upper_body: {kp: 36.87259482902514, kd: 1.1115841884082012}
      inter_leg: {kp: 28.054116508214097, kd: 0.18839753247204125}
      stance_knee: {kp: 39.61822245796432, kd: 1.2920925770027034}
      swing_knee: {kp: 2.7663681651324157, kd: 0.09734997452975629}
      stance_ankle: {kp: 34.453501088575464, kd: 0.3828010596180804}
      swing_ankle: {kp: 6.797257169881306, kd: 0.4589554954085625}
      hip_adduction: {kp: 15.503853505269907, kd: 1.0296702397813668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04633356046851776, phi_a_st: -0.19161072829290543, dphi_b: -0.025384438232219083, dphi_k_st: 0.060095551401270944, dphi_k_sw: -0.028575373620091216, dphi_a_st: 0.010809521894430598, bias: -0.4615329353813249}
      inter_leg: {phi_t_st: -0.03908699944371361, phi_il: 0.05229793128529922, phi_k_st: 0.06086867489344616, phi_k_sw: -0.19453726709475594, phi_a_st: 0.061943895101866445, dphi_il: -0.18440886162927533, bias: 0.5332821458883644}
      stance_knee: {phi_k_st: -0.01829220759011852, dphi_k_st: 0.08588762835947535, bias: 0.08161389893791848}
      swing_knee: {phi_k_sw: 0.08154042257825196, dphi_k_sw: 0.015428976905015922, bias: -0.1104755883804754}
      stance_ankle: {phi_b: -0.029452879250179434, phi_k_st: 0.0026294660279740116, phi_a_st: 0.054772094052253466, phi_a_sw: 0.11454095138597299, dphi_t_st: -0.0582035219860326, dphi_il: -0.012215855576705063, dphi_k_st: 0.0437095321281935, dphi_a_st: 0.03058747378237541, dphi_a_sw: 0.0036726778465093874, bias: -0.5440693013651384}
      swing_ankle: {phi_a_sw: -0.05202454366731975, dphi_a_sw: -0.09785339544240769, bias: 0.06523397838190914}
      hip_adduction: {phi_a_st: 0.1628079392041025, dphi_a_st: 0.01824573454741626, phi_roll: -0.0016381481830757142, phi_yaw: -0.1036943873979003, phi_add: 0.06784025123041566, dphi_roll: 0.1155188058426904, dphi_yaw: 0.04718498751740836, dphi_add: -0.08095935726534954, bias: 0.23240641083647426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189938906486149, inter_leg: 0.9969434311077183, stance_knee: 1.006665522029222, swing_knee: 0.854879968557436, stance_ankle: 1.0249582012556167, swing_ankle: 0.997387470815465, hip_adduction: 0.9679312364224264}
    pd_gains:
      upper_body: {kp: 36.863576846874984, kd: 1.0761715671338021}
      inter_leg: {kp: 28.031089402622325, kd: 0.2201773997991642}
      stance_knee: {kp: 39.65130851353707, kd: 1.3281339285194222}
      swing_knee: {kp: 2.7573841414427767, kd: 0.11118024538164473}
      stance_ankle: {kp: 34.47217024856161, kd: 0.44329027983587893}
      swing_ankle: {kp: 6.780742177437088, kd: 0.4446308433586637}
      hip_adduction: {kp: 15.481127630300957, kd: 1.0616331620813986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04009220398583509, phi_a_st: -0.17902881066134452, dphi_b: -0.04728719902866201, dphi_k_st: 0.06219772800975771, dphi_k_sw: -0.0178457566298774, dphi_a_st: -0.003143825175209729, bias: -0.47814024907451164}
      inter_leg: {phi_t_st: -0.05059918506649992, phi_il: -0.03208352108918923, phi_k_st: 0.049706076540042374, phi_k_sw: -0.1374570379999281, phi_a_st: 0.07682368272231586, dphi_il: -0.19979560515391587, bias: 0.5081385912333458}
      stance_knee: {phi_k_st: -0.011173767791240527, dphi_k_st: 0.08034599661325582, bias: 0.07083694041441281}
      swing_knee: {phi_k_sw: 0.0800480383135827, dphi_k_sw: 0.05728717415887595, bias: -0.13116638125185995}
      stance_ankle: {phi_b: -0.03581130836383026, phi_k_st: 0.00560510784820979, phi_a_st: 0.04853158897077771, phi_a_sw: 0.12013265538971239, dphi_t_st: -0.0903744266298622, dphi_il: -0.025721013602274058, dphi_k_st: 0.01415951149856853, dphi_a_st: 0.011584769234065432, dphi_a_sw: -0.008533542210642092, bias: -0.5319337623723741}
      swing_ankle: {phi_a_sw: -0.04634215903230953, dphi_a_sw: -0.09347483651533996, bias: 0.0851763584798681}
      hip_adduction: {phi_a_st: 0.16438802678387973, dphi_a_st: -0.040076941471456295, phi_roll: 0.005557486722101308, phi_yaw: -0.10203424716808773, phi_add: 0.0756147340726622, dphi_roll: 0.08210936879754743, dphi_yaw: 0.023798295208453113, dphi_add: -0.08294426290014947, bias: 0.21698739849168788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200262783522053, inter_leg: 0.991595887608193, stance_knee: 1.0495910468466985, swing_knee: 0.8487792745027112, stance_ankle: 1.0216536320412561, swing_ankle: 0.9785607275129725, hip_adduction: 0.9627015578491067}
    pd_gains:
      upper_body: {kp: 36.86636373929707, kd: 1.1114263195512317}
      inter_leg: {kp: 28.05866208008893, kd: 0.1968234905934075}
      stance_knee: {kp: 39.64399175808953, kd: 1.2807335919313525}
      swing_knee: {kp: 2.7597867284917585, kd: 0.08813683887236883}
      stance_ankle: {kp: 34.476167194819624, kd: 0.3843050534470785}
      swing_ankle: {kp: 6.791957522959832, kd: 0.44719317129416997}
      hip_adduction: {kp: 15.53680839075616, kd: 1.0364717851506453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04850572010588425, phi_a_st: -0.1927143941950358, dphi_b: -0.03315638686047364, dphi_k_st: 0.05723909332982107, dphi_k_sw: -0.037753135625494524, dphi_a_st: 0.010762903186546527, bias: -0.47467962390921203}
      inter_leg: {phi_t_st: -0.03749609434286851, phi_il: 0.04164019051996859, phi_k_st: 0.0631089967122217, phi_k_sw: -0.17860872699849636, phi_a_st: 0.0613588026463799, dphi_il: -0.19564072627207013, bias: 0.5403965863514714}
      stance_knee: {phi_k_st: -0.015391420510522457, dphi_k_st: 0.07868644465067684, bias: 0.09160681634959386}
      swing_knee: {phi_k_sw: 0.07772063520012307, dphi_k_sw: -0.0007893714834107824, bias: -0.14405921704351476}
      stance_ankle: {phi_b: -0.04221763567005151, phi_k_st: -0.0013495151684929253, phi_a_st: 0.05915542288196613, phi_a_sw: 0.13554579301394953, dphi_t_st: -0.031996341140493094, dphi_il: -0.028727329951854636, dphi_k_st: 0.04233517819066052, dphi_a_st: -0.006650038466195652, dphi_a_sw: 0.01822379808735041, bias: -0.539491551568422}
      swing_ankle: {phi_a_sw: -0.04530999451411439, dphi_a_sw: -0.09556916440853643, bias: 0.05927926397397174}
      hip_adduction: {phi_a_st: 0.16123269057381565, dphi_a_st: 0.026104518375856905, phi_roll: -0.011804293477411886, phi_yaw: -0.10013166832587712, phi_add: 0.0866503359816336, dphi_roll: 0.1333740650304163, dphi_yaw: 0.04889008604944687, dphi_add: -0.0850179609115372, bias: 0.2218570640395575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357815194041154, inter_leg: 0.9880937967579835, stance_knee: 0.996444753806058, swing_knee: 0.8741185662629045, stance_ankle: 1.0239072876610953, swing_ankle: 0.9630658295019426, hip_adduction: 0.9864600307297343}
    pd_gains:
      upper_body: {kp: 36.88221010319955, kd: 1.1173596973608748}
      inter_leg: {kp: 28.04011697565072, kd: 0.19184888251387167}
      stance_knee: {kp: 39.63100939373354, kd: 1.2850962603262757}
      swing_knee: {kp: 2.7663116594304684, kd: 0.09171240512840771}
      stance_ankle: {kp: 34.47735506198194, kd: 0.3655234113926816}
      swing_ankle: {kp: 6.754244275066864, kd: 0.4461190393299788}
      hip_adduction: {kp: 15.535694493867735, kd: 1.0432669666110865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044168265160025824, phi_a_st: -0.20680488870758462, dphi_b: -0.025000505149527282, dphi_k_st: 0.07279068438156484, dphi_k_sw: -0.03277344003103219, dphi_a_st: 0.013253393599048483, bias: -0.4797683109186413}
      inter_leg: {phi_t_st: -0.05754148572178817, phi_il: 0.0635983993151616, phi_k_st: 0.05458050419744553, phi_k_sw: -0.19384078241489935, phi_a_st: 0.07161502297996399, dphi_il: -0.19714243599086023, bias: 0.5359246732809416}
      stance_knee: {phi_k_st: -0.0176510635845968, dphi_k_st: 0.09823598197515128, bias: 0.06234135849053368}
      swing_knee: {phi_k_sw: 0.09172872780421447, dphi_k_sw: 0.015071167606095458, bias: -0.11959290264764261}
      stance_ankle: {phi_b: -0.04698601299490423, phi_k_st: -0.00834028695560211, phi_a_st: 0.0469076432000364, phi_a_sw: 0.09094797567930706, dphi_t_st: -0.05972570968012145, dphi_il: -0.04015837266187674, dphi_k_st: 0.023753739504855133, dphi_a_st: -0.008043572135626217, dphi_a_sw: 0.004291626961411823, bias: -0.5335538476853737}
      swing_ankle: {phi_a_sw: 0.011414631925384972, dphi_a_sw: -0.09976538612623922, bias: 0.0657022963474142}
      hip_adduction: {phi_a_st: 0.15790758304702784, dphi_a_st: 0.014079692145341797, phi_roll: 0.005954121161082635, phi_yaw: -0.11638568024260856, phi_add: 0.08588929702381827, dphi_roll: 0.1539342715420608, dphi_yaw: 0.02896734651357967, dphi_add: -0.11287482053089835, bias: 0.22686834756453397}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154429321631661, inter_leg: 0.9909035516590696, stance_knee: 0.9793264946936725, swing_knee: 0.8248260340409224, stance_ankle: 1.0204808553893479, swing_ankle: 0.9980343965661765, hip_adduction: 1.0053988037472532}
    pd_gains:
      upper_body: {kp: 36.86184970268623, kd: 1.1170324954065474}
      inter_leg: {kp: 28.0445748460671, kd: 0.19797378097289658}
      stance_knee: {kp: 39.63600971003691, kd: 1.310882567065012}
      swing_knee: {kp: 2.7579715724516487, kd: 0.09929963958795754}
      stance_ankle: {kp: 34.500168504609455, kd: 0.37102902518449615}
      swing_ankle: {kp: 6.799420803131609, kd: 0.43514912531253974}
      hip_adduction: {kp: 15.52602125006417, kd: 1.0615376111517487}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04429133418448434, phi_a_st: -0.20064600386394335, dphi_b: -0.015083165640594282, dphi_k_st: 0.053332583663259256, dphi_k_sw: -0.0032184659218028938, dphi_a_st: 0.0012163468927880263, bias: -0.46187424260317905}
      inter_leg: {phi_t_st: -0.03210892373258196, phi_il: 0.04974307866866799, phi_k_st: 0.057197916945585785, phi_k_sw: -0.1357102733160417, phi_a_st: 0.0637224255357658, dphi_il: -0.19501803488356317, bias: 0.5024895864975858}
      stance_knee: {phi_k_st: -0.016462433031864288, dphi_k_st: 0.08863398983381468, bias: 0.08339157089839928}
      swing_knee: {phi_k_sw: 0.10602754249253071, dphi_k_sw: 0.04698019392867616, bias: -0.12243440077016553}
      stance_ankle: {phi_b: -0.028247570632953477, phi_k_st: -0.01884084643667857, phi_a_st: 0.04855135036452977, phi_a_sw: 0.11013244909420421, dphi_t_st: -0.07558233063213854, dphi_il: -0.016411208931920253, dphi_k_st: 0.010222064692348178, dphi_a_st: -0.012687816372822623, dphi_a_sw: -0.01715902497216429, bias: -0.5553721174903483}
      swing_ankle: {phi_a_sw: -0.034477973697202735, dphi_a_sw: -0.08937042234320007, bias: 0.07189444839312494}
      hip_adduction: {phi_a_st: 0.15758919789811554, dphi_a_st: 0.03628719136581702, phi_roll: -0.009171170568166203, phi_yaw: -0.1185831617836, phi_add: 0.0892503065917273, dphi_roll: 0.14973538815858523, dphi_yaw: 0.050975376281950716, dphi_add: -0.09294852835066773, bias: 0.24142237400437674}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211638145694563, inter_leg: 1.0004200461003, stance_knee: 0.995229983915031, swing_knee: 0.8685926204758491, stance_ankle: 1.0105638138617639, swing_ankle: 0.9762047732535225, hip_adduction: 0.9892242711924343}
    pd_gains:
      upper_body: {kp: 36.90999835234849, kd: 1.124699298034857}
      inter_leg: {kp: 28.023207700342162, kd: 0.20453440642962653}
      stance_knee: {kp: 39.62439063178007, kd: 1.30364513632035}
      swing_knee: {kp: 2.7557409041520464, kd: 0.09623313992172494}
      stance_ankle: {kp: 34.47056681363267, kd: 0.374612832303952}
      swing_ankle: {kp: 6.7720361224739785, kd: 0.4394311987643156}
      hip_adduction: {kp: 15.521353725586115, kd: 1.0407251871991698}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04047820070958873, phi_a_st: -0.1881926214835266, dphi_b: -0.030417117694674076, dphi_k_st: 0.06414839366252162, dphi_k_sw: -0.018047377340229275, dphi_a_st: -0.010201058919108469, bias: -0.4734885016676724}
      inter_leg: {phi_t_st: -0.03116609768857189, phi_il: 0.03614845326378775, phi_k_st: 0.03922451075735373, phi_k_sw: -0.20077714477564046, phi_a_st: 0.06473493694406425, dphi_il: -0.20644478093365745, bias: 0.5558680617718665}
      stance_knee: {phi_k_st: -0.01602208401630663, dphi_k_st: 0.10179927025063508, bias: 0.07238348548268704}
      swing_knee: {phi_k_sw: 0.08423529459177956, dphi_k_sw: 0.05356581186426663, bias: -0.14342525401681464}
      stance_ankle: {phi_b: -0.05077157285522354, phi_k_st: 0.012939879207595564, phi_a_st: 0.055685964574187785, phi_a_sw: 0.1181498560372131, dphi_t_st: -0.06916724058183199, dphi_il: -0.03306410181777817, dphi_k_st: 0.029700264313473942, dphi_a_st: 0.02425943617722335, dphi_a_sw: -0.006436191549513779, bias: -0.5394115220389791}
      swing_ankle: {phi_a_sw: -0.04544570246428729, dphi_a_sw: -0.1105237501203741, bias: 0.08173356583405868}
      hip_adduction: {phi_a_st: 0.14895450151675516, dphi_a_st: -0.027220581112670224, phi_roll: -0.012638754400559518, phi_yaw: -0.09197312173200138, phi_add: 0.10741506085882663, dphi_roll: 0.1333525856677984, dphi_yaw: 0.03963104850876495, dphi_add: -0.07072339502742232, bias: 0.2257342293846718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388051140562239, inter_leg: 0.9845719682504953, stance_knee: 1.0391082956402746, swing_knee: 0.8364158161614709, stance_ankle: 1.013452887097175, swing_ankle: 0.9758541882186833, hip_adduction: 0.9499134780636228}
    pd_gains:
      upper_body: {kp: 36.8918665026109, kd: 1.133892788453377}
      inter_leg: {kp: 28.03011122024122, kd: 0.21061166093761238}
      stance_knee: {kp: 39.65805137210516, kd: 1.2829836158459875}
      swing_knee: {kp: 2.7577604316113318, kd: 0.08240493957078493}
      stance_ankle: {kp: 34.47582948440017, kd: 0.36773295705179193}
      swing_ankle: {kp: 6.79402371196319, kd: 0.4322853121307333}
      hip_adduction: {kp: 15.52529680680484, kd: 1.041565716172913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03915801713894952, phi_a_st: -0.18406414524885517, dphi_b: -0.029451098598458677, dphi_k_st: 0.06656645397934782, dphi_k_sw: -0.030512487011844072, dphi_a_st: -0.002460978036045559, bias: -0.4586012189475401}
      inter_leg: {phi_t_st: -0.03756152420500464, phi_il: -0.02814863970545444, phi_k_st: 0.06777861791546518, phi_k_sw: -0.17461294864537327, phi_a_st: 0.048597060113243065, dphi_il: -0.1708286807935988, bias: 0.548419444855916}
      stance_knee: {phi_k_st: 0.013890230771147568, dphi_k_st: 0.0844455141727189, bias: 0.06465727990729281}
      swing_knee: {phi_k_sw: 0.07775798169829737, dphi_k_sw: 0.0032451959318961694, bias: -0.1315748437703248}
      stance_ankle: {phi_b: -0.03793854019917192, phi_k_st: 0.005196634461408622, phi_a_st: 0.03701700486647759, phi_a_sw: 0.11766193857214957, dphi_t_st: -0.06506290546670312, dphi_il: -0.014855064082376166, dphi_k_st: 0.006462702164921339, dphi_a_st: -0.003990735133428522, dphi_a_sw: 0.0008946747564395636, bias: -0.5331788059443469}
      swing_ankle: {phi_a_sw: -0.017597104642454658, dphi_a_sw: -0.09181866630010782, bias: 0.07002693233306052}
      hip_adduction: {phi_a_st: 0.1460677639894288, dphi_a_st: -0.005512135293436138, phi_roll: 0.03102295107969113, phi_yaw: -0.11953794533095244, phi_add: 0.08913986426581234, dphi_roll: 0.16360606723889892, dphi_yaw: 0.0732520230122979, dphi_add: -0.06956762611898756, bias: 0.20292207672950988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354578083662453, inter_leg: 0.9916673296530774, stance_knee: 1.0447857290038784, swing_knee: 0.8333199457409766, stance_ankle: 1.0050926864334715, swing_ankle: 0.9688007613693004, hip_adduction: 0.9756105198136577}
    pd_gains:
      upper_body: {kp: 36.86514870310908, kd: 1.082657682899624}
      inter_leg: {kp: 28.04332350112323, kd: 0.18493449155007755}
      stance_knee: {kp: 39.6286511949294, kd: 1.2928089348047929}
      swing_knee: {kp: 2.7658011413585166, kd: 0.0791592303706625}
      stance_ankle: {kp: 34.48780181296599, kd: 0.37785523388421033}
      swing_ankle: {kp: 6.801742002683056, kd: 0.45099891982164125}
      hip_adduction: {kp: 15.52323991799704, kd: 1.0433620461899644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03461099493092714, phi_a_st: -0.20564335071253853, dphi_b: -0.022145589792748683, dphi_k_st: 0.05299750994138874, dphi_k_sw: -0.031945701562560214, dphi_a_st: -0.008246920005271507, bias: -0.46813950778672214}
      inter_leg: {phi_t_st: -0.034904143949174536, phi_il: 0.05697235070514936, phi_k_st: 0.06726130104240753, phi_k_sw: -0.18945629987665213, phi_a_st: 0.06991581351034777, dphi_il: -0.19266766219432346, bias: 0.5278861444676565}
      stance_knee: {phi_k_st: 0.004397544784460794, dphi_k_st: 0.0868969831216836, bias: 0.055907170495022245}
      swing_knee: {phi_k_sw: 0.07776166278751456, dphi_k_sw: 0.015911587232511643, bias: -0.12887686034261092}
      stance_ankle: {phi_b: -0.047082104809459756, phi_k_st: 0.0052450311518564986, phi_a_st: 0.03588034629104045, phi_a_sw: 0.11559783467752432, dphi_t_st: -0.05685625741304945, dphi_il: -0.016099840516264577, dphi_k_st: 0.005428707512891255, dphi_a_st: 0.027772962203849165, dphi_a_sw: 0.005351355219728479, bias: -0.5345394577381052}
      swing_ankle: {phi_a_sw: 0.01490073107483468, dphi_a_sw: -0.10816398371105715, bias: 0.06861878741270205}
      hip_adduction: {phi_a_st: 0.15818978967581143, dphi_a_st: 0.01655010369519445, phi_roll: -0.0014093374393878335, phi_yaw: -0.10593522557017565, phi_add: 0.06202544983568907, dphi_roll: 0.11654556795860509, dphi_yaw: 0.03889982461901255, dphi_add: -0.07592115530636884, bias: 0.2251770285086641}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9265721954745161, inter_leg: 0.9927922758673402, stance_knee: 0.9947454094161846, swing_knee: 0.8784655222850488, stance_ankle: 0.9969666357534891, swing_ankle: 0.9897634076238924, hip_adduction: 0.9940403491404445}
    pd_gains:
      upper_body: {kp: 36.880553430963396, kd: 1.1201448822635909}
      inter_leg: {kp: 28.057577480017482, kd: 0.21341291343541227}
      stance_knee: {kp: 39.6403216806634, kd: 1.324873755304285}
      swing_knee: {kp: 2.764768290920189, kd: 0.12285103862363637}
      stance_ankle: {kp: 34.4679322817018, kd: 0.4377727114346734}
      swing_ankle: {kp: 6.798607658609326, kd: 0.44323019546910536}
      hip_adduction: {kp: 15.478695996561303, kd: 1.038291110451265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03971510798685532, phi_a_st: -0.18364087969881498, dphi_b: -0.032343392116123144, dphi_k_st: 0.058488277703810244, dphi_k_sw: -0.013467138040581441, dphi_a_st: 0.0025150221862547356, bias: -0.47077531747934087}
      inter_leg: {phi_t_st: -0.05239180436853982, phi_il: -0.021061061213843428, phi_k_st: 0.049104553273376345, phi_k_sw: -0.20569427730066456, phi_a_st: 0.06831824927607534, dphi_il: -0.20756589601405512, bias: 0.5418870076999189}
      stance_knee: {phi_k_st: -0.020561706385376053, dphi_k_st: 0.09366791528204087, bias: 0.09543982326326324}
      swing_knee: {phi_k_sw: 0.09408151875352215, dphi_k_sw: 0.052564714674020796, bias: -0.11281961128767959}
      stance_ankle: {phi_b: -0.037734735134888814, phi_k_st: 0.014192106263676065, phi_a_st: 0.056463306827059, phi_a_sw: 0.1024372866511186, dphi_t_st: -0.06243584027410206, dphi_il: -0.023171536562312574, dphi_k_st: 0.01447101622921444, dphi_a_st: 0.009591313906574082, dphi_a_sw: -0.004959741752228233, bias: -0.5429692645143395}
      swing_ankle: {phi_a_sw: -0.04579559361180526, dphi_a_sw: -0.10546047049235778, bias: 0.08022780827816393}
      hip_adduction: {phi_a_st: 0.16088593111134522, dphi_a_st: -0.029237047743387437, phi_roll: 0.023771627256247575, phi_yaw: -0.10246737506824279, phi_add: 0.10158678309164094, dphi_roll: 0.16257047233428573, dphi_yaw: 0.026349947304187424, dphi_add: -0.07606488814761421, bias: 0.21430434470595727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224982860139638, inter_leg: 0.9922781771874262, stance_knee: 1.0068689168112044, swing_knee: 0.9050502819832171, stance_ankle: 1.0136154834848332, swing_ankle: 0.9923369119510005, hip_adduction: 1.0038250790164471}
    pd_gains:
      upper_body: {kp: 36.87199598994799, kd: 1.0800055160593378}
      inter_leg: {kp: 28.051588333190683, kd: 0.20840960779107232}
      stance_knee: {kp: 39.63468488745669, kd: 1.2963478069622874}
      swing_knee: {kp: 2.7601272807094284, kd: 0.09217198834680126}
      stance_ankle: {kp: 34.46704936134405, kd: 0.441636779685541}
      swing_ankle: {kp: 6.797242302235033, kd: 0.424693803657035}
      hip_adduction: {kp: 15.50934758732255, kd: 1.0571523369894251}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051827982466280904, phi_a_st: -0.19978219831320923, dphi_b: -0.02555355914234641, dphi_k_st: 0.06662255433259476, dphi_k_sw: -0.03260321195083183, dphi_a_st: 0.01120317743376649, bias: -0.47376621670296376}
      inter_leg: {phi_t_st: -0.04584194522440708, phi_il: 0.002775804561086873, phi_k_st: 0.06644823887012835, phi_k_sw: -0.15616162141021286, phi_a_st: 0.06448210369869892, dphi_il: -0.2062323139379577, bias: 0.5029023237480628}
      stance_knee: {phi_k_st: -0.009668345706250298, dphi_k_st: 0.10625914669484975, bias: 0.08598782194787387}
      swing_knee: {phi_k_sw: 0.08545629097971176, dphi_k_sw: 0.03170977416303986, bias: -0.14020546395646968}
      stance_ankle: {phi_b: -0.03631361776884625, phi_k_st: -0.006271236293646523, phi_a_st: 0.027242881529438524, phi_a_sw: 0.10660549351636914, dphi_t_st: -0.05400311357181928, dphi_il: -0.03531118552091431, dphi_k_st: -0.01285897744315308, dphi_a_st: -0.015839662647310453, dphi_a_sw: 0.015081245357987931, bias: -0.5309318650176399}
      swing_ankle: {phi_a_sw: -0.042563822642916326, dphi_a_sw: -0.0964640578844617, bias: 0.06258002894034577}
      hip_adduction: {phi_a_st: 0.1360216191993776, dphi_a_st: 0.019949125324495245, phi_roll: 0.03335153034422916, phi_yaw: -0.11042860826955077, phi_add: 0.1043540592409575, dphi_roll: 0.11398893784379731, dphi_yaw: 0.024721833081860742, dphi_add: -0.09522762488876901, bias: 0.22122843542578288}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172045792457599, inter_leg: 0.9585484102546153, stance_knee: 0.9926456699332783, swing_knee: 0.8831943535799, stance_ankle: 1.0223912924926957, swing_ankle: 0.9806318011634767, hip_adduction: 0.9826778480816959}
    pd_gains:
      upper_body: {kp: 36.87804572054834, kd: 1.0667378000958794}
      inter_leg: {kp: 28.035505473378173, kd: 0.19434291670348625}
      stance_knee: {kp: 39.637028199745046, kd: 1.292151227017353}
      swing_knee: {kp: 2.7582394653995492, kd: 0.08519400525395966}
      stance_ankle: {kp: 34.470564389930104, kd: 0.3702459910193553}
      swing_ankle: {kp: 6.783388582167367, kd: 0.4309719941738364}
      hip_adduction: {kp: 15.52929814557427, kd: 1.0339243855712663}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042169261332736054, phi_a_st: -0.18871691259050608, dphi_b: -0.025934434274739862, dphi_k_st: 0.07038748975600674, dphi_k_sw: -0.045807683931502634, dphi_a_st: 0.020325673455913313, bias: -0.46561296544683817}
      inter_leg: {phi_t_st: -0.04000294489735356, phi_il: -0.04550534861990127, phi_k_st: 0.08594146288789825, phi_k_sw: -0.19364909286611684, phi_a_st: 0.08072865260427833, dphi_il: -0.19567095712930982, bias: 0.5555408186705729}
      stance_knee: {phi_k_st: -0.03082036168841794, dphi_k_st: 0.08123667643347993, bias: 0.07327949917920032}
      swing_knee: {phi_k_sw: 0.06957729961502496, dphi_k_sw: 0.026211537019983598, bias: -0.12445953234037972}
      stance_ankle: {phi_b: -0.04809969914878634, phi_k_st: 0.0010010711618004876, phi_a_st: 0.0329260842226926, phi_a_sw: 0.08122716226278773, dphi_t_st: -0.0776888546127338, dphi_il: -0.023296615722823655, dphi_k_st: 0.020521943875603302, dphi_a_st: 0.010231676951774593, dphi_a_sw: -0.006482430309432232, bias: -0.5513332350117596}
      swing_ankle: {phi_a_sw: 0.020300427812403994, dphi_a_sw: -0.11111220211135828, bias: 0.07320120026196192}
      hip_adduction: {phi_a_st: 0.16345163871484358, dphi_a_st: -0.01810138393420933, phi_roll: -0.0011733957419350297, phi_yaw: -0.11364883283594071, phi_add: 0.13911847589667442, dphi_roll: 0.12053157664655416, dphi_yaw: 0.06382599891686754, dphi_add: -0.09979086942260242, bias: 0.23963663089959134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.910496838653115, inter_leg: 0.9873826999494503, stance_knee: 1.0177975028263013, swing_knee: 0.9014174578118214, stance_ankle: 1.0141444805372495, swing_ankle: 1.0062598018281108, hip_adduction: 0.9847537856671004}
    pd_gains:
      upper_body: {kp: 36.86783512716906, kd: 1.111868353763531}
      inter_leg: {kp: 28.069700312245388, kd: 0.20240364458459503}
      stance_knee: {kp: 39.63164001782242, kd: 1.274395385029481}
      swing_knee: {kp: 2.762563758058848, kd: 0.09050110795116681}
      stance_ankle: {kp: 34.46554811162806, kd: 0.4472854141856857}
      swing_ankle: {kp: 6.7855246637225095, kd: 0.46294474883489767}
      hip_adduction: {kp: 15.50834159199543, kd: 1.039953146039769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04085401707604704, phi_a_st: -0.17227316007314736, dphi_b: -0.02056292019738182, dphi_k_st: 0.06816139800111869, dphi_k_sw: -0.040655257075660554, dphi_a_st: 0.010739738417512468, bias: -0.46704385089486894}
      inter_leg: {phi_t_st: -0.03215204695875019, phi_il: 0.042854397143983196, phi_k_st: 0.06962698261668858, phi_k_sw: -0.1865240191058533, phi_a_st: 0.06359151780653141, dphi_il: -0.19225119491051693, bias: 0.5448386991825261}
      stance_knee: {phi_k_st: -0.0010990370136860017, dphi_k_st: 0.08698133258888363, bias: 0.07098861975117071}
      swing_knee: {phi_k_sw: 0.08325628145838554, dphi_k_sw: 0.05279955876912538, bias: -0.1352132598330395}
      stance_ankle: {phi_b: -0.04538242116367283, phi_k_st: 0.0282417414568788, phi_a_st: 0.0555605082127519, phi_a_sw: 0.09631704337934441, dphi_t_st: -0.06679070796075481, dphi_il: -0.022784755905170675, dphi_k_st: 0.033091857619678075, dphi_a_st: 0.011955338150480752, dphi_a_sw: 0.018073263553808262, bias: -0.5320971324179266}
      swing_ankle: {phi_a_sw: 0.018418857430683826, dphi_a_sw: -0.0860108895089034, bias: 0.0794302084519385}
      hip_adduction: {phi_a_st: 0.14409142854863563, dphi_a_st: 0.025255021657540226, phi_roll: 0.028686944184291293, phi_yaw: -0.1067737350427971, phi_add: 0.08989599624901787, dphi_roll: 0.12413306008520643, dphi_yaw: 0.05368408045940472, dphi_add: -0.0864843017788208, bias: 0.21554996997028167}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9987256467591346, inter_leg: 1.018585693909148, stance_knee: 1.0435460775485572, swing_knee: 0.8526254286478004, stance_ankle: 1.0131953678776313, swing_ankle: 0.9726271663723206, hip_adduction: 0.9502638158565221}
    pd_gains:
      upper_body: {kp: 36.90534857297869, kd: 1.1437395259702297}
      inter_leg: {kp: 28.035773371462373, kd: 0.1858946747925637}
      stance_knee: {kp: 39.62716497483322, kd: 1.2563950158932466}
      swing_knee: {kp: 2.7693218115632137, kd: 0.08044353849272357}
      stance_ankle: {kp: 34.485807483530266, kd: 0.3720795061376873}
      swing_ankle: {kp: 6.799414306544191, kd: 0.4680726982739079}
      hip_adduction: {kp: 15.538115679850542, kd: 1.0402551213127877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03275045188608048, phi_a_st: -0.19658958936383428, dphi_b: -0.03629549249921011, dphi_k_st: 0.0636382493657942, dphi_k_sw: -0.026579531604818483, dphi_a_st: -0.0026560955856648042, bias: -0.4684457520919916}
      inter_leg: {phi_t_st: -0.03134984569806564, phi_il: -0.022477136031426558, phi_k_st: 0.06892090971182843, phi_k_sw: -0.19635535084204486, phi_a_st: 0.0511429485533943, dphi_il: -0.17004171170348387, bias: 0.5297638610046943}
      stance_knee: {phi_k_st: 0.0019116155170271348, dphi_k_st: 0.08307888983000006, bias: 0.053641379013983706}
      swing_knee: {phi_k_sw: 0.06704679414615529, dphi_k_sw: 0.0068239813455594385, bias: -0.14114342001837712}
      stance_ankle: {phi_b: -0.047361211662625524, phi_k_st: 0.019163555190105794, phi_a_st: 0.04448620876924766, phi_a_sw: 0.11241621119160812, dphi_t_st: -0.06789895740550929, dphi_il: -0.04428249888868636, dphi_k_st: 0.03315682424141828, dphi_a_st: -0.0002503474931797797, dphi_a_sw: 0.004385395883988012, bias: -0.5284116633177418}
      swing_ankle: {phi_a_sw: -0.053706064926901845, dphi_a_sw: -0.09567708352587165, bias: 0.07287116500083801}
      hip_adduction: {phi_a_st: 0.14773059674658215, dphi_a_st: -0.01368660188205588, phi_roll: 0.04474790927760237, phi_yaw: -0.09585316434438196, phi_add: 0.0841040374742002, dphi_roll: 0.1469770591050337, dphi_yaw: 0.06764388898879206, dphi_add: -0.06445042998868449, bias: 0.20186454393980083}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9265872715433123, inter_leg: 0.9934965893559007, stance_knee: 0.9943586332113599, swing_knee: 0.8727946378978427, stance_ankle: 1.012143322647105, swing_ankle: 0.9650888885741328, hip_adduction: 0.9852169809343877}
    pd_gains:
      upper_body: {kp: 36.87939345767232, kd: 1.1197276564387224}
      inter_leg: {kp: 28.04351711736021, kd: 0.18537984692094006}
      stance_knee: {kp: 39.637753212742766, kd: 1.3020944186137795}
      swing_knee: {kp: 2.76400665500511, kd: 0.08355822285368207}
      stance_ankle: {kp: 34.46802135277827, kd: 0.3694492588023697}
      swing_ankle: {kp: 6.75016025337805, kd: 0.4511720787022576}
      hip_adduction: {kp: 15.534657460667505, kd: 1.0482005723762482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.037931475304812876, phi_a_st: -0.19917800504201835, dphi_b: -0.019414484349101035, dphi_k_st: 0.058984157680557335, dphi_k_sw: -0.029736051456192694, dphi_a_st: 0.009722270512080572, bias: -0.47159724136765435}
      inter_leg: {phi_t_st: -0.043521305189005814, phi_il: 0.06458781384532647, phi_k_st: 0.05335996197595088, phi_k_sw: -0.19911270134308517, phi_a_st: 0.07042537420472036, dphi_il: -0.19938168631191416, bias: 0.5519589868961089}
      stance_knee: {phi_k_st: -0.010923164796550436, dphi_k_st: 0.08778675331421153, bias: 0.07662266727599162}
      swing_knee: {phi_k_sw: 0.08135734285797784, dphi_k_sw: 0.02876257908798638, bias: -0.11699351704036325}
      stance_ankle: {phi_b: -0.0358766937768948, phi_k_st: 0.02216796057841993, phi_a_st: 0.06080085984778481, phi_a_sw: 0.09773509429758241, dphi_t_st: -0.06229888952609895, dphi_il: -0.027074659411625377, dphi_k_st: 0.020889076115674057, dphi_a_st: -0.008287522284569398, dphi_a_sw: -0.0027271967089615733, bias: -0.5550215174509453}
      swing_ankle: {phi_a_sw: 0.010404330453752456, dphi_a_sw: -0.09245815732980646, bias: 0.06839956755604186}
      hip_adduction: {phi_a_st: 0.1560907588103483, dphi_a_st: 0.007782373524136204, phi_roll: -0.008635393231684597, phi_yaw: -0.10913677645299877, phi_add: 0.07364294095122176, dphi_roll: 0.1518976640428388, dphi_yaw: 0.04190492616582395, dphi_add: -0.10880571268756266, bias: 0.23100268973804108}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224751935826943, inter_leg: 1.015597823579265, stance_knee: 1.041916329419196, swing_knee: 0.8393263181981734, stance_ankle: 1.012170126341825, swing_ankle: 0.9629931894229738, hip_adduction: 0.9929649330359499}
    pd_gains:
      upper_body: {kp: 36.85756965053917, kd: 1.1394759081494785}
      inter_leg: {kp: 28.040294426658868, kd: 0.1953645023834562}
      stance_knee: {kp: 39.61968512372802, kd: 1.2549173132042102}
      swing_knee: {kp: 2.755271605426798, kd: 0.08004529216371425}
      stance_ankle: {kp: 34.47047433365225, kd: 0.37856142999409687}
      swing_ankle: {kp: 6.794489715746727, kd: 0.4244196246785505}
      hip_adduction: {kp: 15.54171441731127, kd: 1.0384942725961617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042062339423491774, phi_a_st: -0.1819683707407896, dphi_b: -0.022685127792000992, dphi_k_st: 0.06535353409879777, dphi_k_sw: -0.045213882420613756, dphi_a_st: -0.0061330308363537955, bias: -0.46073422587111107}
      inter_leg: {phi_t_st: -0.02616741947562264, phi_il: -0.030557353418429006, phi_k_st: 0.06709601388053166, phi_k_sw: -0.20523703087533132, phi_a_st: 0.04669199889833767, dphi_il: -0.17935838288322303, bias: 0.5560249046180599}
      stance_knee: {phi_k_st: -0.0058632228527021775, dphi_k_st: 0.09293667641947363, bias: 0.05967592257361157}
      swing_knee: {phi_k_sw: 0.07285573284194222, dphi_k_sw: 0.032586309187017395, bias: -0.1409850841706849}
      stance_ankle: {phi_b: -0.04396953548546508, phi_k_st: 0.0024727731799809864, phi_a_st: 0.050015332582182104, phi_a_sw: 0.11049601501911949, dphi_t_st: -0.06709943617179953, dphi_il: -0.02082984306603764, dphi_k_st: 0.023835273617850906, dphi_a_st: -0.008110137752858765, dphi_a_sw: 0.012284444513362837, bias: -0.5484426427778749}
      swing_ankle: {phi_a_sw: -0.06584879846809101, dphi_a_sw: -0.10661797945774094, bias: 0.07143455503795133}
      hip_adduction: {phi_a_st: 0.16913033006127332, dphi_a_st: -0.02495040628755039, phi_roll: 0.000707103448906312, phi_yaw: -0.0957384805483836, phi_add: 0.0965665932520051, dphi_roll: 0.15246244059223138, dphi_yaw: 0.02826437469709422, dphi_add: -0.0765496584205881, bias: 0.23141580914514487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299915363738271, inter_leg: 0.9846723926967421, stance_knee: 1.0502516657319882, swing_knee: 0.8416206984619081, stance_ankle: 1.0142966375016793, swing_ankle: 0.977121506543691, hip_adduction: 1.0029427802078081}
    pd_gains:
      upper_body: {kp: 36.90824383185749, kd: 1.1197969483913381}
      inter_leg: {kp: 28.054518871645417, kd: 0.20989054542806637}
      stance_knee: {kp: 39.64714057658257, kd: 1.278567717092976}
      swing_knee: {kp: 2.753309796629038, kd: 0.08935833196506372}
      stance_ankle: {kp: 34.49561248104934, kd: 0.38071015764902333}
      swing_ankle: {kp: 6.796140450042451, kd: 0.4370854818018728}
      hip_adduction: {kp: 15.526929683877317, kd: 1.0428645168770425}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041660433675467644, phi_a_st: -0.1718109448786118, dphi_b: -0.03025580876267839, dphi_k_st: 0.04887791163868223, dphi_k_sw: -0.032433981892944344, dphi_a_st: 0.013334328160651186, bias: -0.48103727030877586}
      inter_leg: {phi_t_st: -0.04494914974237432, phi_il: -0.02605117718668067, phi_k_st: 0.06004234889879739, phi_k_sw: -0.17463497267133468, phi_a_st: 0.034274313892779656, dphi_il: -0.17411449247927316, bias: 0.529757363822377}
      stance_knee: {phi_k_st: 0.0019935087433965663, dphi_k_st: 0.09236172467316792, bias: 0.06082226827177625}
      swing_knee: {phi_k_sw: 0.07833619838574875, dphi_k_sw: 0.006793963467034624, bias: -0.14186701363801593}
      stance_ankle: {phi_b: -0.04203150942707071, phi_k_st: 0.005292788035854529, phi_a_st: 0.04487824161931087, phi_a_sw: 0.11489754849930796, dphi_t_st: -0.06889871865625602, dphi_il: -0.02758495029312587, dphi_k_st: -0.005541570374191141, dphi_a_st: 0.006944304744909176, dphi_a_sw: -0.00835254580925135, bias: -0.5341831102450293}
      swing_ankle: {phi_a_sw: -0.021590505928848022, dphi_a_sw: -0.11118436663759915, bias: 0.08175773680833269}
      hip_adduction: {phi_a_st: 0.15675923510440384, dphi_a_st: -0.020533284367708116, phi_roll: 0.05827717881280423, phi_yaw: -0.11116873323286666, phi_add: 0.10141388187340697, dphi_roll: 0.1393033653946768, dphi_yaw: 0.04554015253441681, dphi_add: -0.06006889812051563, bias: 0.21357937700676036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9236652020699088, inter_leg: 0.9844941640135286, stance_knee: 1.0459921698603405, swing_knee: 0.8912961839884731, stance_ankle: 1.0203590889003196, swing_ankle: 0.9721301382472141, hip_adduction: 0.9510597765847064}
    pd_gains:
      upper_body: {kp: 36.91353687235808, kd: 1.1069644996349268}
      inter_leg: {kp: 28.057022664723274, kd: 0.19041821903850295}
      stance_knee: {kp: 39.6347290670911, kd: 1.3037406230541928}
      swing_knee: {kp: 2.756334339537769, kd: 0.09614200413442285}
      stance_ankle: {kp: 34.49064956231537, kd: 0.37050791480025164}
      swing_ankle: {kp: 6.783821097970574, kd: 0.45199665710608605}
      hip_adduction: {kp: 15.52237300991598, kd: 1.049899991251235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042332398410655475, phi_a_st: -0.1923668699458859, dphi_b: -0.031210095691923644, dphi_k_st: 0.052240667647648564, dphi_k_sw: -0.02090325048880644, dphi_a_st: -0.001730127823006008, bias: -0.4810252940004486}
      inter_leg: {phi_t_st: -0.03350898973605878, phi_il: -0.025657474530068173, phi_k_st: 0.04961755884979081, phi_k_sw: -0.18452148279332617, phi_a_st: 0.06474742472589921, dphi_il: -0.2076025508992493, bias: 0.551474370790477}
      stance_knee: {phi_k_st: -0.0005726071379307841, dphi_k_st: 0.09688572230303016, bias: 0.07236425248855262}
      swing_knee: {phi_k_sw: 0.0715426906795473, dphi_k_sw: 0.014538585702645528, bias: -0.13143427889831794}
      stance_ankle: {phi_b: -0.04824412732325564, phi_k_st: 0.016761532187237256, phi_a_st: 0.045058258756475456, phi_a_sw: 0.12693622585891803, dphi_t_st: -0.06144715261858374, dphi_il: -0.013316338240282846, dphi_k_st: 0.034815826225824784, dphi_a_st: 0.023772692323279197, dphi_a_sw: -0.012951473608324915, bias: -0.5420870999047954}
      swing_ankle: {phi_a_sw: 0.00863640229927883, dphi_a_sw: -0.11272817160785073, bias: 0.07467187697212606}
      hip_adduction: {phi_a_st: 0.1571720940356441, dphi_a_st: 0.021261381073378202, phi_roll: -0.005443741001985453, phi_yaw: -0.11279875057789723, phi_add: 0.07593270332261333, dphi_roll: 0.12325785685331524, dphi_yaw: 0.03395785504964941, dphi_add: -0.11009153911337202, bias: 0.22861695695329096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355769885425661, inter_leg: 0.9666203984435681, stance_knee: 1.0391518504118789, swing_knee: 0.8861872119963254, stance_ankle: 1.042645568692631, swing_ankle: 1.0014433934012985, hip_adduction: 1.0294043556700485}
    pd_gains:
      upper_body: {kp: 36.885055145001836, kd: 1.0605637054848227}
      inter_leg: {kp: 28.044276104332805, kd: 0.1966974256762374}
      stance_knee: {kp: 39.652780651095135, kd: 1.2550258363879014}
      swing_knee: {kp: 2.7621387524532435, kd: 0.09270145736157052}
      stance_ankle: {kp: 34.470733189539715, kd: 0.3612794152561743}
      swing_ankle: {kp: 6.760038412713345, kd: 0.4399427278948693}
      hip_adduction: {kp: 15.539791462597405, kd: 1.0309505244343553}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04012572117397661, phi_a_st: -0.1795299661877584, dphi_b: -0.04773207726836679, dphi_k_st: 0.05868746371166782, dphi_k_sw: 0.00017922655908941864, dphi_a_st: 0.018492630659388994, bias: -0.46758347426736013}
      inter_leg: {phi_t_st: -0.03678242458410778, phi_il: -0.04895005683453659, phi_k_st: 0.07407377394932986, phi_k_sw: -0.18830935843048968, phi_a_st: 0.07451094125363614, dphi_il: -0.17952134582816526, bias: 0.5128117210633119}
      stance_knee: {phi_k_st: -0.023515716505561304, dphi_k_st: 0.08155091318313398, bias: 0.0803726629605461}
      swing_knee: {phi_k_sw: 0.099057504974937, dphi_k_sw: 0.053801776297242206, bias: -0.12231223282219639}
      stance_ankle: {phi_b: -0.03221267697621115, phi_k_st: -0.006116499179266013, phi_a_st: 0.027711989450871638, phi_a_sw: 0.0901054387613462, dphi_t_st: -0.05844756365886901, dphi_il: 9.184780536646963e-05, dphi_k_st: 0.03827137686723913, dphi_a_st: 0.019929700064421886, dphi_a_sw: -0.00017872557736476908, bias: -0.5151415813918031}
      swing_ankle: {phi_a_sw: 0.013281327121811274, dphi_a_sw: -0.10925807915659312, bias: 0.07058459303481729}
      hip_adduction: {phi_a_st: 0.1429125473603813, dphi_a_st: 0.015165189995681743, phi_roll: 0.023549058467062466, phi_yaw: -0.10798095159555561, phi_add: 0.13551256717451796, dphi_roll: 0.14534940784441164, dphi_yaw: 0.0591948668856862, dphi_add: -0.07448220896178391, bias: 0.23011244833882194}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221624052943657, inter_leg: 0.9869871605552593, stance_knee: 1.0274484740113123, swing_knee: 0.8849059312589769, stance_ankle: 1.0131729127100373, swing_ankle: 0.9901362195017797, hip_adduction: 0.9824694207109912}
    pd_gains:
      upper_body: {kp: 36.87119368625512, kd: 1.1051772886968723}
      inter_leg: {kp: 28.04656219273074, kd: 0.1880689054318178}
      stance_knee: {kp: 39.62425257623651, kd: 1.3025715096344486}
      swing_knee: {kp: 2.7556325371110364, kd: 0.09113567360214356}
      stance_ankle: {kp: 34.44678167333732, kd: 0.37928902059923253}
      swing_ankle: {kp: 6.795957022681249, kd: 0.4545311708860101}
      hip_adduction: {kp: 15.512127636786657, kd: 1.0364924700007943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04641876019629849, phi_a_st: -0.2025316469142095, dphi_b: -0.00988627883525588, dphi_k_st: 0.07064567651414097, dphi_k_sw: -0.023291774700273035, dphi_a_st: 0.012978759224923506, bias: -0.4596304095834939}
      inter_leg: {phi_t_st: -0.043812222902447656, phi_il: 0.06542457341529867, phi_k_st: 0.0689415255428295, phi_k_sw: -0.1927556485443882, phi_a_st: 0.07118094935805051, dphi_il: -0.18415545604324657, bias: 0.5368836383362109}
      stance_knee: {phi_k_st: -0.021813879957766492, dphi_k_st: 0.08309623315484818, bias: 0.08437245201011237}
      swing_knee: {phi_k_sw: 0.07432664961650873, dphi_k_sw: 0.01002496665166995, bias: -0.1034696513783625}
      stance_ankle: {phi_b: -0.03494865996754612, phi_k_st: 0.008088796193180304, phi_a_st: 0.05499363631609424, phi_a_sw: 0.11461718954728477, dphi_t_st: -0.051479400483154206, dphi_il: -0.021239848980150754, dphi_k_st: 0.03843806167465622, dphi_a_st: 0.027363389937181928, dphi_a_sw: -0.0005390824961115674, bias: -0.5400092224778736}
      swing_ankle: {phi_a_sw: -0.0450741333266892, dphi_a_sw: -0.10457161735537489, bias: 0.06617526132439693}
      hip_adduction: {phi_a_st: 0.16539054154410582, dphi_a_st: 0.022936707207460025, phi_roll: -0.0010478607227867552, phi_yaw: -0.10113216430232493, phi_add: 0.07367986659115197, dphi_roll: 0.11713374957499839, dphi_yaw: 0.043810759273381995, dphi_add: -0.07892498042554542, bias: 0.23240071909111665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.013892667102183, inter_leg: 1.0135967205664185, stance_knee: 1.0430764973370923, swing_knee: 0.8400072715618397, stance_ankle: 1.0130835200503803, swing_ankle: 0.986502168520111, hip_adduction: 0.9808597893132985}
    pd_gains:
      upper_body: {kp: 36.864993687560194, kd: 1.1382994418069246}
      inter_leg: {kp: 28.057845200982356, kd: 0.1837070383716801}
      stance_knee: {kp: 39.63496077015759, kd: 1.286364691042795}
      swing_knee: {kp: 2.759325316776092, kd: 0.0914140049760166}
      stance_ankle: {kp: 34.462868508635225, kd: 0.37424869704282204}
      swing_ankle: {kp: 6.799854643450412, kd: 0.4496628111061078}
      hip_adduction: {kp: 15.52472801309891, kd: 1.0357987064578773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034262688529679224, phi_a_st: -0.18346553380253056, dphi_b: -0.016944451862239314, dphi_k_st: 0.05519065614122933, dphi_k_sw: -0.03102037190209275, dphi_a_st: -0.011490183617173263, bias: -0.4681072018313057}
      inter_leg: {phi_t_st: -0.02784767727100315, phi_il: -0.026995380951621704, phi_k_st: 0.0650436438098197, phi_k_sw: -0.19330432190163244, phi_a_st: 0.025094232642226974, dphi_il: -0.19087500860983328, bias: 0.5410527965110985}
      stance_knee: {phi_k_st: 0.0006822667769766115, dphi_k_st: 0.09223992934671182, bias: 0.0666394000765083}
      swing_knee: {phi_k_sw: 0.07302621510400736, dphi_k_sw: 0.002604463480404124, bias: -0.14457159807714448}
      stance_ankle: {phi_b: -0.05164895155322594, phi_k_st: 0.015312299156326401, phi_a_st: 0.04037129478706291, phi_a_sw: 0.13980978877515574, dphi_t_st: -0.061336643412364035, dphi_il: -0.03968611865609798, dphi_k_st: 0.04629149365861598, dphi_a_st: -0.011113743101650957, dphi_a_sw: -0.0014238483319599581, bias: -0.5303232956120424}
      swing_ankle: {phi_a_sw: 0.013013304500284803, dphi_a_sw: -0.10098248511733418, bias: 0.06152092852628176}
      hip_adduction: {phi_a_st: 0.15280971534382673, dphi_a_st: -0.003211524364764266, phi_roll: -0.001296962393624465, phi_yaw: -0.11912478422647238, phi_add: 0.058616797624063334, dphi_roll: 0.1357052226180841, dphi_yaw: 0.07184454765016246, dphi_add: -0.06482414281721628, bias: 0.2015488165508542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234611440105434, inter_leg: 0.9772035892936061, stance_knee: 1.0609769802808515, swing_knee: 0.8455765810293803, stance_ankle: 1.0177030560513793, swing_ankle: 0.9635882904264107, hip_adduction: 0.9603923228831555}
    pd_gains:
      upper_body: {kp: 36.888223671332675, kd: 1.065979328250087}
      inter_leg: {kp: 28.0589562026414, kd: 0.1995258664828948}
      stance_knee: {kp: 39.64234577219088, kd: 1.2990330373218617}
      swing_knee: {kp: 2.767534345130517, kd: 0.09452668922602968}
      stance_ankle: {kp: 34.48087472383862, kd: 0.38517231226359455}
      swing_ankle: {kp: 6.8081655668500325, kd: 0.4296713601459503}
      hip_adduction: {kp: 15.523785339340774, kd: 1.0612805736474726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04799608488154609, phi_a_st: -0.19007032745210822, dphi_b: -0.03259674709718927, dphi_k_st: 0.04726862797750787, dphi_k_sw: -0.014176537776673472, dphi_a_st: -0.01437664615301586, bias: -0.4757812695030632}
      inter_leg: {phi_t_st: -0.04599314628945895, phi_il: 0.006341098735499784, phi_k_st: 0.06215007495480299, phi_k_sw: -0.19274009981535598, phi_a_st: 0.06907517520322126, dphi_il: -0.19778378698308832, bias: 0.49207748216768116}
      stance_knee: {phi_k_st: 0.002716886893470788, dphi_k_st: 0.0864307414491637, bias: 0.09282442369785812}
      swing_knee: {phi_k_sw: 0.09304173129810905, dphi_k_sw: 0.0054251906260757345, bias: -0.12421316405588968}
      stance_ankle: {phi_b: -0.035685556677639896, phi_k_st: 0.010152782590994131, phi_a_st: 0.049188058043287367, phi_a_sw: 0.14175975901350965, dphi_t_st: -0.03588061696674926, dphi_il: -0.00852412908282086, dphi_k_st: -0.007114050448596809, dphi_a_st: 0.01823899893272608, dphi_a_sw: -0.011335495677066914, bias: -0.5244164187100959}
      swing_ankle: {phi_a_sw: -0.040988253759935825, dphi_a_sw: -0.10647866408131312, bias: 0.06667220756895013}
      hip_adduction: {phi_a_st: 0.1679386336673086, dphi_a_st: -0.0009643310432373648, phi_roll: -0.01733671275946901, phi_yaw: -0.1168159385243532, phi_add: 0.07430122588190508, dphi_roll: 0.1446979223502893, dphi_yaw: 0.043126324250488304, dphi_add: -0.08673166452265876, bias: 0.2388639086653959}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9210400090838586, inter_leg: 0.9890515737709927, stance_knee: 0.9880475841637208, swing_knee: 0.8189641391296518, stance_ankle: 1.0201270562759637, swing_ankle: 0.9629839594839542, hip_adduction: 0.986146363585034}
    pd_gains:
      upper_body: {kp: 36.87816102638046, kd: 1.1401103675274151}
      inter_leg: {kp: 28.049291452798, kd: 0.1896710106032392}
      stance_knee: {kp: 39.62607160602879, kd: 1.2655196229716825}
      swing_knee: {kp: 2.757180949265465, kd: 0.08117028404647257}
      stance_ankle: {kp: 34.46404751399955, kd: 0.38217076327285704}
      swing_ankle: {kp: 6.786555864774753, kd: 0.42584997465306423}
      hip_adduction: {kp: 15.53884364022844, kd: 1.0661406114704248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047326266269062806, phi_a_st: -0.17512808371431096, dphi_b: -0.03849433849062602, dphi_k_st: 0.0705737996749666, dphi_k_sw: -0.017651301652000375, dphi_a_st: 0.015281448845359534, bias: -0.47915094582929274}
      inter_leg: {phi_t_st: -0.041615360635301656, phi_il: 0.060781366943638775, phi_k_st: 0.03453400387904959, phi_k_sw: -0.1992158681361237, phi_a_st: 0.05972160492614626, dphi_il: -0.1956631954518622, bias: 0.5355038841191324}
      stance_knee: {phi_k_st: -0.019173143520299602, dphi_k_st: 0.08281472273598425, bias: 0.06670864544917315}
      swing_knee: {phi_k_sw: 0.09217944710717291, dphi_k_sw: 0.016684334795649063, bias: -0.12595467421624607}
      stance_ankle: {phi_b: -0.04321800607435717, phi_k_st: -0.001076375659191036, phi_a_st: 0.04824716491608472, phi_a_sw: 0.11246761648828461, dphi_t_st: -0.06728960708845527, dphi_il: -0.008960382591603297, dphi_k_st: 0.013449853772451765, dphi_a_st: 0.025843247739573152, dphi_a_sw: -0.006059291039089847, bias: -0.5517859386929395}
      swing_ankle: {phi_a_sw: 0.01683686589233587, dphi_a_sw: -0.09370339439601544, bias: 0.06464333152330845}
      hip_adduction: {phi_a_st: 0.14808792985276537, dphi_a_st: -0.026726729672227473, phi_roll: 0.021782591943256248, phi_yaw: -0.10606493952387104, phi_add: 0.09264906479648956, dphi_roll: 0.11307440471820457, dphi_yaw: 0.041055646159460564, dphi_add: -0.10557050944047296, bias: 0.22126361304425066}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9220018570369787, inter_leg: 0.995796483730621, stance_knee: 1.0019148736934347, swing_knee: 0.8927566827162392, stance_ankle: 1.013779245483417, swing_ankle: 1.0084821029118731, hip_adduction: 1.003085693240997}
    pd_gains:
      upper_body: {kp: 36.87417191747131, kd: 1.1166848785215655}
      inter_leg: {kp: 28.057351505945984, kd: 0.21280006723840225}
      stance_knee: {kp: 39.634046425925376, kd: 1.281366782544507}
      swing_knee: {kp: 2.768286556619648, kd: 0.09682649318040493}
      stance_ankle: {kp: 34.45163472614182, kd: 0.3837273163457862}
      swing_ankle: {kp: 6.7757490386980646, kd: 0.42630615488408885}
      hip_adduction: {kp: 15.53030104118056, kd: 1.0589864845154182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050767056202222466, phi_a_st: -0.18030619043473353, dphi_b: -0.03325866234496994, dphi_k_st: 0.0640923681809259, dphi_k_sw: -0.001856625298722566, dphi_a_st: -0.0027064577325953063, bias: -0.485334503246134}
      inter_leg: {phi_t_st: -0.01843171750810413, phi_il: 0.03861600702077417, phi_k_st: 0.06707293963543352, phi_k_sw: -0.10394679362575238, phi_a_st: 0.055994285118923834, dphi_il: -0.19469215731486744, bias: 0.5067510032503526}
      stance_knee: {phi_k_st: -0.027351940376369302, dphi_k_st: 0.08529912053058092, bias: 0.08396161511002996}
      swing_knee: {phi_k_sw: 0.07963371810789777, dphi_k_sw: 0.0033527559013170937, bias: -0.11974723403145508}
      stance_ankle: {phi_b: -0.048849896011977346, phi_k_st: -0.0058232938591414665, phi_a_st: 0.046038364704063604, phi_a_sw: 0.13050894456075499, dphi_t_st: -0.06713229315261145, dphi_il: -0.015430267048499018, dphi_k_st: 0.026139113477369812, dphi_a_st: 0.018788179667583838, dphi_a_sw: -0.011502281890047004, bias: -0.5522121782202668}
      swing_ankle: {phi_a_sw: -0.04237145303823719, dphi_a_sw: -0.10385595719881988, bias: 0.0482688739705328}
      hip_adduction: {phi_a_st: 0.16466982691950693, dphi_a_st: 0.01993116564245877, phi_roll: 0.021967089807609128, phi_yaw: -0.11090573531946075, phi_add: 0.10604805581507563, dphi_roll: 0.1061308230009667, dphi_yaw: 0.05440283490193255, dphi_add: -0.08452801002447097, bias: 0.2118195497028942}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286585923805035, inter_leg: 0.9926528159811837, stance_knee: 1.0627036879146357, swing_knee: 0.8468352135375425, stance_ankle: 1.0166642887886024, swing_ankle: 0.9992961548669906, hip_adduction: 0.9688175298602265}
    pd_gains:
      upper_body: {kp: 36.8748308118888, kd: 1.0625796549015252}
      inter_leg: {kp: 28.05431283921722, kd: 0.19872177582199627}
      stance_knee: {kp: 39.641119898334395, kd: 1.3303029979979313}
      swing_knee: {kp: 2.7556453583662863, kd: 0.1172156477231226}
      stance_ankle: {kp: 34.462793693192374, kd: 0.43552639127520676}
      swing_ankle: {kp: 6.801553541908887, kd: 0.4280438701805307}
      hip_adduction: {kp: 15.525961564759577, kd: 1.053671208590556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03210105986697106, phi_a_st: -0.18379931660709414, dphi_b: -0.04346844965696365, dphi_k_st: 0.04277605568409317, dphi_k_sw: -0.007812879884962778, dphi_a_st: -0.010304480797256104, bias: -0.4729207693043378}
      inter_leg: {phi_t_st: -0.055167812648827405, phi_il: -0.020085925991317817, phi_k_st: 0.05668658076186287, phi_k_sw: -0.18599824121082598, phi_a_st: 0.08090481197884784, dphi_il: -0.1766108572163917, bias: 0.5067057011655065}
      stance_knee: {phi_k_st: -0.024862010478501412, dphi_k_st: 0.0899395199299499, bias: 0.07490744273611848}
      swing_knee: {phi_k_sw: 0.08730423393163796, dphi_k_sw: 0.022905582267215095, bias: -0.12410537871701732}
      stance_ankle: {phi_b: -0.03971423704126476, phi_k_st: 0.009322189603033913, phi_a_st: 0.05120746700587722, phi_a_sw: 0.13884887537193186, dphi_t_st: -0.07065420773226756, dphi_il: -0.02614709826346678, dphi_k_st: -0.011175506853170744, dphi_a_st: 0.008212804419022071, dphi_a_sw: -0.00799248859470298, bias: -0.5350412034791914}
      swing_ankle: {phi_a_sw: -0.048155383480569774, dphi_a_sw: -0.1153658617298174, bias: 0.0840910711656094}
      hip_adduction: {phi_a_st: 0.1556455307115255, dphi_a_st: -0.03178712586134237, phi_roll: 0.020996193749223204, phi_yaw: -0.11518165398755985, phi_add: 0.06665506025586343, dphi_roll: 0.11092794993797521, dphi_yaw: 0.05117975975226743, dphi_add: -0.06594606642472292, bias: 0.2146488815118254}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240051615325815, inter_leg: 0.994847173345228, stance_knee: 1.0038570870255235, swing_knee: 0.8892235426925219, stance_ankle: 1.0221130597788741, swing_ankle: 0.961014605540303, hip_adduction: 0.9476638659495455}
    pd_gains:
      upper_body: {kp: 36.88028884169767, kd: 1.123628231910982}
      inter_leg: {kp: 28.04006913955041, kd: 0.1998878967626151}
      stance_knee: {kp: 39.62101307929904, kd: 1.2802136129109936}
      swing_knee: {kp: 2.7600569448399734, kd: 0.09365206202363918}
      stance_ankle: {kp: 34.47438466887196, kd: 0.37752374833541535}
      swing_ankle: {kp: 6.787770905316244, kd: 0.4378542515068504}
      hip_adduction: {kp: 15.53399614548358, kd: 1.050238959612769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047413550491830006, phi_a_st: -0.1928805072396268, dphi_b: -0.033195074363662265, dphi_k_st: 0.04803751350619538, dphi_k_sw: -0.04032238916903203, dphi_a_st: 0.013228541469276187, bias: -0.47800391078629056}
      inter_leg: {phi_t_st: -0.03912608929831117, phi_il: -0.03288714970491736, phi_k_st: 0.05780123395547364, phi_k_sw: -0.1965727588925438, phi_a_st: 0.06639428033301906, dphi_il: -0.16537450718057342, bias: 0.49106696103901193}
      stance_knee: {phi_k_st: 0.00470681002353122, dphi_k_st: 0.08470415485426808, bias: 0.09495260381488244}
      swing_knee: {phi_k_sw: 0.08620983463159608, dphi_k_sw: 0.05886800202540868, bias: -0.1321383645310482}
      stance_ankle: {phi_b: -0.041054241756011384, phi_k_st: 0.0029529355973761514, phi_a_st: 0.05263485896701293, phi_a_sw: 0.12438449788417053, dphi_t_st: -0.06465786906043838, dphi_il: -0.02415062727536118, dphi_k_st: 0.006780434603494944, dphi_a_st: -0.004658984179374439, dphi_a_sw: 0.010466017231181804, bias: -0.5262792992272268}
      swing_ankle: {phi_a_sw: 0.01782201479357444, dphi_a_sw: -0.11995132385629168, bias: 0.05132056857225127}
      hip_adduction: {phi_a_st: 0.15815362971638003, dphi_a_st: 0.023031972776929727, phi_roll: 0.013040215357934176, phi_yaw: -0.10020618792157766, phi_add: 0.08919233297958956, dphi_roll: 0.13367400079941666, dphi_yaw: 0.055314328505951846, dphi_add: -0.08609487793704167, bias: 0.22399867871366866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9186237067590496, inter_leg: 0.9892596331061593, stance_knee: 1.0506021496876108, swing_knee: 0.8392058261600313, stance_ankle: 1.0100138908115572, swing_ankle: 0.9692253179022917, hip_adduction: 1.0193068425776948}
    pd_gains:
      upper_body: {kp: 36.8455396407932, kd: 1.0818968932593027}
      inter_leg: {kp: 28.05414390052258, kd: 0.20433910776776476}
      stance_knee: {kp: 39.6493406717679, kd: 1.256837880054158}
      swing_knee: {kp: 2.7602901853174178, kd: 0.12096283626274051}
      stance_ankle: {kp: 34.46812849087545, kd: 0.36602151212864326}
      swing_ankle: {kp: 6.79025388588649, kd: 0.437386874437313}
      hip_adduction: {kp: 15.517733898010128, kd: 1.0441757194376238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038314509268214995, phi_a_st: -0.1755197135663984, dphi_b: -0.039607386390731456, dphi_k_st: 0.055450779427896876, dphi_k_sw: 0.002913608441482131, dphi_a_st: -0.006425037305531806, bias: -0.4704522039860326}
      inter_leg: {phi_t_st: -0.03626542793031602, phi_il: 0.039776383649732475, phi_k_st: 0.055736968558636954, phi_k_sw: -0.1897421635221206, phi_a_st: 0.02135871574299275, dphi_il: -0.19960483236392396, bias: 0.5154070678776037}
      stance_knee: {phi_k_st: 0.003997682247501109, dphi_k_st: 0.08667731237243963, bias: 0.06722524044184867}
      swing_knee: {phi_k_sw: 0.07266166151555005, dphi_k_sw: 0.00987464497147924, bias: -0.13527160274678549}
      stance_ankle: {phi_b: -0.04480534832395526, phi_k_st: 0.005521540623191491, phi_a_st: 0.029296443566955824, phi_a_sw: 0.11618835965331034, dphi_t_st: -0.06537307280469849, dphi_il: 0.004246296728265169, dphi_k_st: 0.0024189173575525306, dphi_a_st: -0.005512218581199359, dphi_a_sw: -0.0014975740016897282, bias: -0.5358372629816687}
      swing_ankle: {phi_a_sw: 0.01462932021362796, dphi_a_sw: -0.11459730238066801, bias: 0.0653777478936725}
      hip_adduction: {phi_a_st: 0.16855371275374462, dphi_a_st: -0.0010359281334040302, phi_roll: -0.009478234389653083, phi_yaw: -0.11522237672771067, phi_add: 0.08106165174598817, dphi_roll: 0.12210243955991588, dphi_yaw: 0.07285737675496069, dphi_add: -0.07591206152054245, bias: 0.2324779366191233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240051615325815, inter_leg: 0.9850803458423131, stance_knee: 1.0486009237897351, swing_knee: 0.8427962837918412, stance_ankle: 1.0221130597788741, swing_ankle: 0.9807602117963505, hip_adduction: 1.0071617110543791}
    pd_gains:
      upper_body: {kp: 36.891495945513164, kd: 1.1065572970555155}
      inter_leg: {kp: 28.065006343243425, kd: 0.1998878967626151}
      stance_knee: {kp: 39.63263622186975, kd: 1.2823358412053023}
      swing_knee: {kp: 2.752589861957645, kd: 0.09365206202363918}
      stance_ankle: {kp: 34.45873221777243, kd: 0.37670222284071025}
      swing_ankle: {kp: 6.803394002450955, kd: 0.4522609578481315}
      hip_adduction: {kp: 15.530056540788435, kd: 1.0402632534496046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047413550491830006, phi_a_st: -0.1704041068116004, dphi_b: -0.03209582652080312, dphi_k_st: 0.04803751350619538, dphi_k_sw: -0.04032238916903203, dphi_a_st: -0.0014432738230389843, bias: -0.46239091692138623}
      inter_leg: {phi_t_st: -0.04605116479215846, phi_il: 0.009468234291167787, phi_k_st: 0.05780123395547364, phi_k_sw: -0.1965727588925438, phi_a_st: 0.06639428033301906, dphi_il: -0.18896475562577456, bias: 0.5342053300773558}
      stance_knee: {phi_k_st: 0.00047078606930713116, dphi_k_st: 0.08483926635707564, bias: 0.0755863164459958}
      swing_knee: {phi_k_sw: 0.06997860869729432, dphi_k_sw: 0.024454428057071067, bias: -0.14413352847636013}
      stance_ankle: {phi_b: -0.041054241756011384, phi_k_st: 0.020717487431555083, phi_a_st: 0.05263485896701293, phi_a_sw: 0.10451548738127747, dphi_t_st: -0.06465786906043838, dphi_il: -0.02415062727536118, dphi_k_st: 0.00822161757143405, dphi_a_st: -0.004658984179374439, dphi_a_sw: -0.008181495148440503, bias: -0.5548924840614315}
      swing_ankle: {phi_a_sw: -0.010717013468393767, dphi_a_sw: -0.09653196615813682, bias: 0.061355162794434266}
      hip_adduction: {phi_a_st: 0.14820179724441393, dphi_a_st: 0.023031972776929727, phi_roll: 0.013040215357934176, phi_yaw: -0.10020618792157766, phi_add: 0.08919233297958956, dphi_roll: 0.1110326463903064, dphi_yaw: 0.055314328505951846, dphi_add: -0.08385405401671822, bias: 0.22399867871366866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268899749538977, inter_leg: 0.9903760163239368, stance_knee: 0.9890147981213098, swing_knee: 0.8224705484938959, stance_ankle: 1.033413702168838, swing_ankle: 0.9506158408848461, hip_adduction: 1.0034292844498576}
    pd_gains:
      upper_body: {kp: 36.86048519363145, kd: 1.1545059960563024}
      inter_leg: {kp: 28.070719133460187, kd: 0.20284703071783503}
      stance_knee: {kp: 39.631148742632945, kd: 1.2863601710879693}
      swing_knee: {kp: 2.7602306677867805, kd: 0.09683311886628336}
      stance_ankle: {kp: 34.47234009189922, kd: 0.3800339393512332}
      swing_ankle: {kp: 6.793351332298328, kd: 0.4472569617637455}
      hip_adduction: {kp: 15.540804340281213, kd: 1.0477099603788003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033005614868069987, phi_a_st: -0.2053661601662205, dphi_b: -0.023078783244029757, dphi_k_st: 0.05032741032089035, dphi_k_sw: -0.01211153566821253, dphi_a_st: 0.016973218795781835, bias: -0.468616486368144}
      inter_leg: {phi_t_st: -0.052094715627438684, phi_il: 0.048671076695582516, phi_k_st: 0.053582622711603495, phi_k_sw: -0.1947594968321089, phi_a_st: 0.08082622573604849, dphi_il: -0.19297138097680613, bias: 0.5453703556728839}
      stance_knee: {phi_k_st: -0.009045373239943146, dphi_k_st: 0.08867046806025031, bias: 0.07173801800418872}
      swing_knee: {phi_k_sw: 0.08372437659324017, dphi_k_sw: 0.019505525604223275, bias: -0.11799511319431724}
      stance_ankle: {phi_b: -0.047745350852643156, phi_k_st: -0.009571250706436885, phi_a_st: 0.05690979140057874, phi_a_sw: 0.09894729355850869, dphi_t_st: -0.073937302829277, dphi_il: -0.027952247143034726, dphi_k_st: 0.00342953131966227, dphi_a_st: -0.01525603016839919, dphi_a_sw: -0.014357728083460562, bias: -0.5593436492499083}
      swing_ankle: {phi_a_sw: 0.028849462482241142, dphi_a_sw: -0.1021257027164424, bias: 0.07343020127475505}
      hip_adduction: {phi_a_st: 0.15818519733918848, dphi_a_st: 0.02302953051302416, phi_roll: 0.025386664148609232, phi_yaw: -0.11121388131367696, phi_add: 0.09093734888376208, dphi_roll: 0.11638178666402008, dphi_yaw: 0.03708774782286147, dphi_add: -0.09294125043053804, bias: 0.236347414898516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9278512716204317, inter_leg: 0.9842851112373319, stance_knee: 1.0451796994692124, swing_knee: 0.8234738142104306, stance_ankle: 1.0160671482142654, swing_ankle: 0.959820264167617, hip_adduction: 0.9518985913601371}
    pd_gains:
      upper_body: {kp: 36.87296123688559, kd: 1.1097087392708482}
      inter_leg: {kp: 28.066454006746866, kd: 0.19034554861114028}
      stance_knee: {kp: 39.63864733276164, kd: 1.2902068273787597}
      swing_knee: {kp: 2.7561653242232524, kd: 0.07967945526732172}
      stance_ankle: {kp: 34.48083765257776, kd: 0.37791599745052856}
      swing_ankle: {kp: 6.8032511986274455, kd: 0.44806278855250886}
      hip_adduction: {kp: 15.538083913787531, kd: 1.0327339152845165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036832323532895804, phi_a_st: -0.18653987996214794, dphi_b: -0.03228339220199566, dphi_k_st: 0.05240887475383742, dphi_k_sw: -0.02958641569737253, dphi_a_st: 0.0005813269590075085, bias: -0.4655454570994039}
      inter_leg: {phi_t_st: -0.01582995055186425, phi_il: 0.043859042037838955, phi_k_st: 0.055385934619208425, phi_k_sw: -0.19019654234778022, phi_a_st: 0.07320788049120446, dphi_il: -0.19945821850371157, bias: 0.5349375538950144}
      stance_knee: {phi_k_st: -0.014062733764850536, dphi_k_st: 0.09334530607541681, bias: 0.06632876442026332}
      swing_knee: {phi_k_sw: 0.08147683759774546, dphi_k_sw: 0.06268030776649228, bias: -0.13424618073022607}
      stance_ankle: {phi_b: -0.038349809783214915, phi_k_st: 0.001620393150661801, phi_a_st: 0.058525870134914684, phi_a_sw: 0.12235156328334741, dphi_t_st: -0.04827783817563885, dphi_il: -0.014008520915477211, dphi_k_st: 0.0375265171678339, dphi_a_st: -0.011829202671570409, dphi_a_sw: 0.01941360130470016, bias: -0.5239304297934593}
      swing_ankle: {phi_a_sw: 0.015637857132010265, dphi_a_sw: -0.10972335607785264, bias: 0.050346527576248974}
      hip_adduction: {phi_a_st: 0.16821913098343255, dphi_a_st: 0.0182913115702553, phi_roll: 0.027628931191444953, phi_yaw: -0.10595756398934136, phi_add: 0.08515350362895625, dphi_roll: 0.14292252139734596, dphi_yaw: 0.03364132026123653, dphi_add: -0.09059994399904671, bias: 0.22740857693945407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253912148978364, inter_leg: 1.0214298458147568, stance_knee: 0.9943961540771736, swing_knee: 0.8352711302493121, stance_ankle: 1.0200253167674682, swing_ankle: 0.9641889744572676, hip_adduction: 0.9476638659495455}
    pd_gains:
      upper_body: {kp: 36.876914384551256, kd: 1.106943378924249}
      inter_leg: {kp: 28.04006913955041, kd: 0.19467893225414185}
      stance_knee: {kp: 39.62101307929904, kd: 1.2592394561393216}
      swing_knee: {kp: 2.7601189975453186, kd: 0.09717690984499339}
      stance_ankle: {kp: 34.47874382919443, kd: 0.3737650951827418}
      swing_ankle: {kp: 6.783374152629493, kd: 0.45490658983670523}
      hip_adduction: {kp: 15.53399614548358, kd: 1.0467888585423026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03889771362713229, phi_a_st: -0.1928805072396268, dphi_b: -0.033195074363662265, dphi_k_st: 0.05626190417253121, dphi_k_sw: -0.02256033281521276, dphi_a_st: -0.01473953656788617, bias: -0.4812980853029293}
      inter_leg: {phi_t_st: -0.04815857788307579, phi_il: -0.03143716205667649, phi_k_st: 0.05974562812769479, phi_k_sw: -0.15537619246222217, phi_a_st: 0.05096858924096338, dphi_il: -0.16537450718057342, bias: 0.49106696103901193}
      stance_knee: {phi_k_st: 0.00470681002353122, dphi_k_st: 0.09263931276543073, bias: 0.09495260381488244}
      swing_knee: {phi_k_sw: 0.07081991791697023, dphi_k_sw: 0.011068678133907064, bias: -0.12812541231494654}
      stance_ankle: {phi_b: -0.04250626418312442, phi_k_st: 0.0029529355973761514, phi_a_st: 0.05257437206334107, phi_a_sw: 0.12438449788417053, dphi_t_st: -0.06655414417563679, dphi_il: -0.022158370799016898, dphi_k_st: 0.006780434603494944, dphi_a_st: 0.016257541174243044, dphi_a_sw: -0.00462715006910277, bias: -0.5487761694782632}
      swing_ankle: {phi_a_sw: -0.05701921870935155, dphi_a_sw: -0.1044486281807961, bias: 0.05132056857225127}
      hip_adduction: {phi_a_st: 0.16006831234334057, dphi_a_st: 0.016537220644450994, phi_roll: -0.007386823357484893, phi_yaw: -0.09700150681363341, phi_add: 0.07813982794475943, dphi_roll: 0.11451087727251934, dphi_yaw: 0.07248656923731062, dphi_add: -0.11058059036326932, bias: 0.20008664533606157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341041874613861, inter_leg: 1.0163113342025079, stance_knee: 1.0473520074721523, swing_knee: 0.8425690939707098, stance_ankle: 1.0244740789774933, swing_ankle: 0.975650775473201, hip_adduction: 0.9461576513668809}
    pd_gains:
      upper_body: {kp: 36.881748704553395, kd: 1.1315245791767647}
      inter_leg: {kp: 28.035540077315954, kd: 0.21582846332886257}
      stance_knee: {kp: 39.61998505281853, kd: 1.2545726521432743}
      swing_knee: {kp: 2.754363143048479, kd: 0.10578527395131816}
      stance_ankle: {kp: 34.477062972773766, kd: 0.3686095234351722}
      swing_ankle: {kp: 6.812436616821503, kd: 0.4399241943064772}
      hip_adduction: {kp: 15.524848850179051, kd: 1.0344365074189696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05581227728326632, phi_a_st: -0.16887297905973722, dphi_b: -0.03035875846397269, dphi_k_st: 0.0487483301771555, dphi_k_sw: -0.035492912448418776, dphi_a_st: -0.0035701269873033344, bias: -0.4904600155639037}
      inter_leg: {phi_t_st: -0.031625675018502344, phi_il: 0.004115124414707119, phi_k_st: 0.05909115745767902, phi_k_sw: -0.15448167537498983, phi_a_st: 0.0443281856534144, dphi_il: -0.1607510336015832, bias: 0.523187914011064}
      stance_knee: {phi_k_st: -0.00019020638234118134, dphi_k_st: 0.08841274282666672, bias: 0.10139731312751563}
      swing_knee: {phi_k_sw: 0.06996650939318645, dphi_k_sw: 0.028557586472283247, bias: -0.1412201176291263}
      stance_ankle: {phi_b: -0.025532531872193776, phi_k_st: 0.01567473546121491, phi_a_st: 0.041859599841618064, phi_a_sw: 0.10323607207571245, dphi_t_st: -0.06589701843462872, dphi_il: -0.009768643134888394, dphi_k_st: 0.010148460289560369, dphi_a_st: 0.007407841658188087, dphi_a_sw: -0.000974261517772398, bias: -0.5689907808854057}
      swing_ankle: {phi_a_sw: -0.057128029010211905, dphi_a_sw: -0.09953596758906685, bias: 0.055781650119424646}
      hip_adduction: {phi_a_st: 0.15231159998831797, dphi_a_st: -0.014861326276104092, phi_roll: 0.0360145846605918, phi_yaw: -0.1165588729094586, phi_add: 0.10131089408543803, dphi_roll: 0.16900812066936213, dphi_yaw: 0.05102258221323461, dphi_add: -0.08393984100465961, bias: 0.19552087500703877}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263299863995806, inter_leg: 0.9942020217027148, stance_knee: 1.0090332029690707, swing_knee: 0.8924055618141921, stance_ankle: 1.0245602442558344, swing_ankle: 0.9709515932568821, hip_adduction: 1.001824834740814}
    pd_gains:
      upper_body: {kp: 36.863728299718005, kd: 1.1180558709106483}
      inter_leg: {kp: 28.037795983743212, kd: 0.2127255077830964}
      stance_knee: {kp: 39.62464200729397, kd: 1.278189228825895}
      swing_knee: {kp: 2.755753588430533, kd: 0.08608339054605636}
      stance_ankle: {kp: 34.46130181886064, kd: 0.3678058752545412}
      swing_ankle: {kp: 6.763197039492244, kd: 0.4314177956085445}
      hip_adduction: {kp: 15.535028506428013, kd: 1.044487745846698}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038182393411648474, phi_a_st: -0.19180857612893457, dphi_b: -0.02403603134556698, dphi_k_st: 0.06090129453474162, dphi_k_sw: -0.03501736967380964, dphi_a_st: -0.008947629959583432, bias: -0.45363519720725926}
      inter_leg: {phi_t_st: -0.026358749390500022, phi_il: -0.023321681601746837, phi_k_st: 0.0701276259245797, phi_k_sw: -0.20102365480707976, phi_a_st: 0.08585470175285498, dphi_il: -0.18189089148186716, bias: 0.5336676290919606}
      stance_knee: {phi_k_st: -0.006484539007594642, dphi_k_st: 0.08715008967203096, bias: 0.06699158476519547}
      swing_knee: {phi_k_sw: 0.07085886988722087, dphi_k_sw: 0.014774674416916012, bias: -0.1255734896055467}
      stance_ankle: {phi_b: -0.04675157719859449, phi_k_st: -0.01088971465935388, phi_a_st: 0.03340430041436227, phi_a_sw: 0.10439334820824225, dphi_t_st: -0.061110999408215835, dphi_il: -0.03331686368076259, dphi_k_st: 0.026941562538107294, dphi_a_st: 0.010612433190123215, dphi_a_sw: -0.017212240270659655, bias: -0.5578869630888598}
      swing_ankle: {phi_a_sw: -0.04021048850387551, dphi_a_sw: -0.113908202038646, bias: 0.05841684103243381}
      hip_adduction: {phi_a_st: 0.15499521373841638, dphi_a_st: 0.02370264482844538, phi_roll: 0.016135964495800847, phi_yaw: -0.09497966461518176, phi_add: 0.14171616646996316, dphi_roll: 0.14975654013298048, dphi_yaw: 0.06430833623962066, dphi_add: -0.0683021463122956, bias: 0.2369480220916706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9097080809696506, inter_leg: 1.0088561302012988, stance_knee: 0.9954007725182823, swing_knee: 0.8847714745750006, stance_ankle: 1.0249301164728712, swing_ankle: 1.0010800300028493, hip_adduction: 0.9559011163175649}
    pd_gains:
      upper_body: {kp: 36.86954627840394, kd: 1.1115466538810845}
      inter_leg: {kp: 28.038872582892594, kd: 0.20055440783857406}
      stance_knee: {kp: 39.643298960131446, kd: 1.267360052359658}
      swing_knee: {kp: 2.755446029279003, kd: 0.10101585613684512}
      stance_ankle: {kp: 34.45748561797379, kd: 0.39451324243409136}
      swing_ankle: {kp: 6.783851740274707, kd: 0.4260486391788104}
      hip_adduction: {kp: 15.512767574651889, kd: 1.0600881771256436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03853455888186237, phi_a_st: -0.17609832024751643, dphi_b: -0.049244705384425165, dphi_k_st: 0.05569614071934165, dphi_k_sw: -0.006119922805045666, dphi_a_st: -0.007243410957586037, bias: -0.4539369145345016}
      inter_leg: {phi_t_st: -0.040465913607012655, phi_il: 0.020750535004903252, phi_k_st: 0.05979077763416427, phi_k_sw: -0.1365933136864947, phi_a_st: 0.05799633601107318, dphi_il: -0.20065594302480072, bias: 0.489445655883414}
      stance_knee: {phi_k_st: -0.012193313521154672, dphi_k_st: 0.0924707343581784, bias: 0.0800408705459865}
      swing_knee: {phi_k_sw: 0.07810467569883407, dphi_k_sw: -0.0017522326917344035, bias: -0.12451402598468886}
      stance_ankle: {phi_b: -0.03377950198925304, phi_k_st: -0.014987355896340418, phi_a_st: 0.05290119840628257, phi_a_sw: 0.10670018707926886, dphi_t_st: -0.058679730894367926, dphi_il: -0.029358417227855187, dphi_k_st: 0.022890238895153802, dphi_a_st: -0.022366890019795124, dphi_a_sw: -0.020080314086753488, bias: -0.5581474162539101}
      swing_ankle: {phi_a_sw: -0.04105249621821648, dphi_a_sw: -0.11240070018194251, bias: 0.04966396458253936}
      hip_adduction: {phi_a_st: 0.14199673882346756, dphi_a_st: 0.03977109362303599, phi_roll: 0.006767956615604037, phi_yaw: -0.1027535758179439, phi_add: 0.09034079246173238, dphi_roll: 0.10992049914907749, dphi_yaw: 0.060020694519123376, dphi_add: -0.07110205240551126, bias: 0.21550711020058133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9991969831049446, inter_leg: 1.0214298458147568, stance_knee: 1.0016016149447342, swing_knee: 0.8352711302493121, stance_ankle: 1.0200253167674682, swing_ankle: 0.961014605540303, hip_adduction: 0.9476638659495455}
    pd_gains:
      upper_body: {kp: 36.889184821757496, kd: 1.0753744624003532}
      inter_leg: {kp: 28.053372169012654, kd: 0.19346764354104287}
      stance_knee: {kp: 39.62101307929904, kd: 1.2592394561393216}
      swing_knee: {kp: 2.759654962454455, kd: 0.09616595404514658}
      stance_ankle: {kp: 34.47874382919443, kd: 0.3702333327025777}
      swing_ankle: {kp: 6.810309776843971, kd: 0.44686838165276044}
      hip_adduction: {kp: 15.533640646259755, kd: 1.035640446887609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044591839534260914, phi_a_st: -0.19913822487318172, dphi_b: -0.023484326638123113, dphi_k_st: 0.06411057849811636, dphi_k_sw: -0.03385423988685035, dphi_a_st: -0.01473953656788617, bias: -0.46786801832023467}
      inter_leg: {phi_t_st: -0.022449995565752254, phi_il: -0.027306004746800224, phi_k_st: 0.0717554735691529, phi_k_sw: -0.19579070575227403, phi_a_st: 0.07518043051362404, dphi_il: -0.16537450718057342, bias: 0.5337172439417929}
      stance_knee: {phi_k_st: 0.00470681002353122, dphi_k_st: 0.08470415485426808, bias: 0.09495260381488244}
      swing_knee: {phi_k_sw: 0.08291762597442986, dphi_k_sw: 0.018066224456107505, bias: -0.1399248369878431}
      stance_ankle: {phi_b: -0.04589065401796099, phi_k_st: 0.0029529355973761514, phi_a_st: 0.0449245307174253, phi_a_sw: 0.12438449788417053, dphi_t_st: -0.06140534197883499, dphi_il: -0.042165472753320644, dphi_k_st: 0.02859198819651621, dphi_a_st: 0.00886769898881418, dphi_a_sw: -0.009067185784684335, bias: -0.5201479208621558}
      swing_ankle: {phi_a_sw: 0.011098247723059042, dphi_a_sw: -0.11995132385629168, bias: 0.05132056857225127}
      hip_adduction: {phi_a_st: 0.15815362971638003, dphi_a_st: -0.01290140926446822, phi_roll: 0.05106197685110026, phi_yaw: -0.09700150681363341, phi_add: 0.13875002589596844, dphi_roll: 0.15175280525460516, dphi_yaw: 0.07248656923731062, dphi_add: -0.06510812557817744, bias: 0.20008664533606157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.923245412678578, inter_leg: 1.0265858761932973, stance_knee: 0.983246632637603, swing_knee: 0.8464858853981446, stance_ankle: 1.0178870285754547, swing_ankle: 0.9584196862932173, hip_adduction: 0.9553971158916663}
    pd_gains:
      upper_body: {kp: 36.89003162481219, kd: 1.0618517637274283}
      inter_leg: {kp: 28.046860218078436, kd: 0.17953294895852745}
      stance_knee: {kp: 39.6233272246317, kd: 1.2560436846886254}
      swing_knee: {kp: 2.758630407392144, kd: 0.09767612664071906}
      stance_ankle: {kp: 34.475154370287925, kd: 0.3780218163507513}
      swing_ankle: {kp: 6.791294476751373, kd: 0.449055806381931}
      hip_adduction: {kp: 15.532490356181412, kd: 1.0623340270225174}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05286468056659047, phi_a_st: -0.1943195064958177, dphi_b: -0.039352753909687996, dphi_k_st: 0.05239631919021306, dphi_k_sw: -0.033692137788597296, dphi_a_st: -0.017692029198492963, bias: -0.481168938184681}
      inter_leg: {phi_t_st: -0.04166331243361319, phi_il: -0.031195735349653368, phi_k_st: 0.05284461955986162, phi_k_sw: -0.16932724295077414, phi_a_st: 0.05812084128401194, dphi_il: -0.17492212967619067, bias: 0.4820654991883958}
      stance_knee: {phi_k_st: -0.003810016868165467, dphi_k_st: 0.08695877929032625, bias: 0.09261475993855652}
      swing_knee: {phi_k_sw: 0.07039866614955026, dphi_k_sw: 0.009407361079373882, bias: -0.13852627909030563}
      stance_ankle: {phi_b: -0.04225688575475471, phi_k_st: 0.011096822881442684, phi_a_st: 0.055844395947053274, phi_a_sw: 0.12785923330762852, dphi_t_st: -0.06061045685813063, dphi_il: -0.03477524752427889, dphi_k_st: 0.006318601460898683, dphi_a_st: -0.01466597509719981, dphi_a_sw: -0.007722809562191258, bias: -0.5191765509201074}
      swing_ankle: {phi_a_sw: -0.04493288202427359, dphi_a_sw: -0.10485390867370534, bias: 0.07141619216927116}
      hip_adduction: {phi_a_st: 0.16305221409393048, dphi_a_st: 0.004904327616780545, phi_roll: -0.01037281439193374, phi_yaw: -0.09909028132927934, phi_add: 0.09716219017666153, dphi_roll: 0.14668535074593783, dphi_yaw: 0.04124822382997769, dphi_add: -0.08953255928354384, bias: 0.2217832597134876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0104300093537677, inter_leg: 1.0002306226719866, stance_knee: 1.0497108434941538, swing_knee: 0.8440583690152775, stance_ankle: 1.0493393225963157, swing_ankle: 1.005589747725396, hip_adduction: 1.0281357898465524}
    pd_gains:
      upper_body: {kp: 36.869418224079176, kd: 1.1069170230145051}
      inter_leg: {kp: 28.055638435931026, kd: 0.21578291406474628}
      stance_knee: {kp: 39.63158740793564, kd: 1.2828467007727444}
      swing_knee: {kp: 2.7615900772173205, kd: 0.11199514111004447}
      stance_ankle: {kp: 34.45692189282474, kd: 0.3768830058370677}
      swing_ankle: {kp: 6.788834539618879, kd: 0.4417015488078079}
      hip_adduction: {kp: 15.537749882225935, kd: 1.0574691193593198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03869492082067038, phi_a_st: -0.18389128612411873, dphi_b: -0.04314262190617149, dphi_k_st: 0.06384475818895456, dphi_k_sw: -0.009828345563056451, dphi_a_st: -0.015405475131706613, bias: -0.4728502353912486}
      inter_leg: {phi_t_st: -0.02640521308363597, phi_il: 0.038039226818976576, phi_k_st: 0.04375441101093827, phi_k_sw: -0.10188993264018952, phi_a_st: 0.06719598716257459, dphi_il: -0.18828787999395183, bias: 0.5290824464574791}
      stance_knee: {phi_k_st: -0.03362175904261603, dphi_k_st: 0.0899583851164294, bias: 0.09226731995458412}
      swing_knee: {phi_k_sw: 0.08197133702098086, dphi_k_sw: 0.05486876419829734, bias: -0.11991044781134565}
      stance_ankle: {phi_b: -0.04215086560566015, phi_k_st: -0.006547704895623035, phi_a_st: 0.0461258435728501, phi_a_sw: 0.11671882592086737, dphi_t_st: -0.0408181201056622, dphi_il: -0.00836889037938005, dphi_k_st: 0.03433988888472626, dphi_a_st: 0.016786027685710483, dphi_a_sw: -0.013433171639889706, bias: -0.5343643467901121}
      swing_ankle: {phi_a_sw: -0.04958469734655364, dphi_a_sw: -0.11246988752910828, bias: 0.049488957039592434}
      hip_adduction: {phi_a_st: 0.1562205465631709, dphi_a_st: -0.0065425916799824145, phi_roll: 0.011739429540773663, phi_yaw: -0.1102971300760504, phi_add: 0.10270304398230794, dphi_roll: 0.0999081646093641, dphi_yaw: 0.022358093336702287, dphi_add: -0.0835322146958155, bias: 0.21921497940612628}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0040715170425631, inter_leg: 1.0182568697492447, stance_knee: 1.0471317544531646, swing_knee: 0.8364896596051393, stance_ankle: 1.0523598505231944, swing_ankle: 1.0053051907886104, hip_adduction: 0.9523921280243576}
    pd_gains:
      upper_body: {kp: 36.87546571483384, kd: 1.1125785563859845}
      inter_leg: {kp: 28.028949893737334, kd: 0.2146796526110944}
      stance_knee: {kp: 39.630653604022356, kd: 1.2705872431872347}
      swing_knee: {kp: 2.761517900686539, kd: 0.08487184460049402}
      stance_ankle: {kp: 34.47412237184362, kd: 0.371474668948578}
      swing_ankle: {kp: 6.78615863173548, kd: 0.44088910399959996}
      hip_adduction: {kp: 15.541132382211563, kd: 1.0451360105921395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036228305978030576, phi_a_st: -0.17695567039165777, dphi_b: -0.03573722360043291, dphi_k_st: 0.0482928019546348, dphi_k_sw: -0.032658756991859196, dphi_a_st: -0.016031809884815305, bias: -0.4941011037438521}
      inter_leg: {phi_t_st: -0.013019327821040831, phi_il: 0.04618582471522206, phi_k_st: 0.05308475444679619, phi_k_sw: -0.15822979528453365, phi_a_st: 0.07023531922171643, dphi_il: -0.19344365279803852, bias: 0.5373654083291425}
      stance_knee: {phi_k_st: 0.004260253231060621, dphi_k_st: 0.08122172735242536, bias: 0.07500174500617239}
      swing_knee: {phi_k_sw: 0.07261942921499641, dphi_k_sw: 0.014790103219471346, bias: -0.12342955495681247}
      stance_ankle: {phi_b: -0.026301401860254113, phi_k_st: 0.002911792967719641, phi_a_st: 0.048796080802787335, phi_a_sw: 0.1296018691639621, dphi_t_st: -0.06128148927874289, dphi_il: -0.04685612240208397, dphi_k_st: -0.0009744738747734325, dphi_a_st: -0.01295146310011297, dphi_a_sw: -0.0038945390359803912, bias: -0.5311290203702398}
      swing_ankle: {phi_a_sw: -0.05118262208476183, dphi_a_sw: -0.11637381563143676, bias: 0.05235013353843468}
      hip_adduction: {phi_a_st: 0.16081150514229461, dphi_a_st: 0.008610624198437533, phi_roll: 0.028442050587590327, phi_yaw: -0.10069363541705109, phi_add: 0.10561946675159267, dphi_roll: 0.10482380177037295, dphi_yaw: 0.02973965646023759, dphi_add: -0.0908795511278372, bias: 0.197419542216554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294062281467274, inter_leg: 1.0268291996387175, stance_knee: 1.0537242590843419, swing_knee: 0.8455440989844836, stance_ankle: 1.0176816705078013, swing_ankle: 0.9637562933130788, hip_adduction: 1.0100959712799842}
    pd_gains:
      upper_body: {kp: 36.87600363735037, kd: 1.1359541396579491}
      inter_leg: {kp: 28.04461688393252, kd: 0.20533479851482112}
      stance_knee: {kp: 39.64552686053486, kd: 1.2621342786629595}
      swing_knee: {kp: 2.764505172058325, kd: 0.08721760488164758}
      stance_ankle: {kp: 34.48203358046986, kd: 0.37517894566903376}
      swing_ankle: {kp: 6.8081052020320625, kd: 0.43106033602699806}
      hip_adduction: {kp: 15.53022833115386, kd: 1.057887897400316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03467064800321556, phi_a_st: -0.1898559480632324, dphi_b: -0.028525418152686534, dphi_k_st: 0.038941883170709506, dphi_k_sw: -0.020335650217647556, dphi_a_st: -0.018615906673369344, bias: -0.4823194458765431}
      inter_leg: {phi_t_st: -0.04951479841602789, phi_il: 0.01469369900379338, phi_k_st: 0.05935899316110878, phi_k_sw: -0.18673136689988692, phi_a_st: 0.04887778029687315, dphi_il: -0.1667112025525756, bias: 0.4933974566721301}
      stance_knee: {phi_k_st: 0.009467849012867999, dphi_k_st: 0.08233898296352157, bias: 0.07334222434299707}
      swing_knee: {phi_k_sw: 0.08872245963358169, dphi_k_sw: 0.005064292333264139, bias: -0.13368761330125312}
      stance_ankle: {phi_b: -0.03295508049594721, phi_k_st: -0.005088500090425892, phi_a_st: 0.049152676358576064, phi_a_sw: 0.1359802679637919, dphi_t_st: -0.06206604173366789, dphi_il: -0.013114517495727656, dphi_k_st: -0.0003857585550738228, dphi_a_st: 0.018843041629394264, dphi_a_sw: -0.0005073761520479822, bias: -0.5222229918963726}
      swing_ankle: {phi_a_sw: -0.05636779763790726, dphi_a_sw: -0.11491269385410317, bias: 0.060582747729126266}
      hip_adduction: {phi_a_st: 0.16539174539039045, dphi_a_st: -0.014723667033765033, phi_roll: 0.02384143622448874, phi_yaw: -0.12219597878335084, phi_add: 0.10073753291203479, dphi_roll: 0.14016484067550963, dphi_yaw: 0.07248531195731318, dphi_add: -0.08834116814417338, bias: 0.2021824772458045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9318538864400956, inter_leg: 0.9876538227926015, stance_knee: 1.0396873193342762, swing_knee: 0.8840376950766822, stance_ankle: 1.012375950694442, swing_ankle: 0.9645803022750098, hip_adduction: 0.9889020584767804}
    pd_gains:
      upper_body: {kp: 36.907103554505454, kd: 1.1310695432689626}
      inter_leg: {kp: 28.041038417754145, kd: 0.18869498827047898}
      stance_knee: {kp: 39.627365208042185, kd: 1.2696672438477599}
      swing_knee: {kp: 2.7540222633219096, kd: 0.0908803846029082}
      stance_ankle: {kp: 34.47968311730271, kd: 0.37169733935042915}
      swing_ankle: {kp: 6.7613190735652084, kd: 0.45650967375469426}
      hip_adduction: {kp: 15.534386965310404, kd: 1.047362892158259}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04565936182488936, phi_a_st: -0.19186555794858892, dphi_b: -0.031066248053158087, dphi_k_st: 0.06907325498910065, dphi_k_sw: -0.029216968277311083, dphi_a_st: -0.012002468113752085, bias: -0.47685545966538695}
      inter_leg: {phi_t_st: -0.04594472650917503, phi_il: -0.026318031773143846, phi_k_st: 0.0610035551064485, phi_k_sw: -0.18048038432929978, phi_a_st: 0.04360465957164318, dphi_il: -0.19290007681418486, bias: 0.5470094177314685}
      stance_knee: {phi_k_st: 0.0034126683102183525, dphi_k_st: 0.09869389680405194, bias: 0.05474062858946874}
      swing_knee: {phi_k_sw: 0.07775473413745558, dphi_k_sw: 0.00540695964645267, bias: -0.11971309715782702}
      stance_ankle: {phi_b: -0.05268504389475743, phi_k_st: -0.0025059436722763987, phi_a_st: 0.05014437399484203, phi_a_sw: 0.12080031375490884, dphi_t_st: -0.07322049412360002, dphi_il: -0.03896647665978747, dphi_k_st: 0.0497640736990476, dphi_a_st: -0.007808857375871463, dphi_a_sw: -0.003117904802244053, bias: -0.5436982284627053}
      swing_ankle: {phi_a_sw: -0.04993666440491277, dphi_a_sw: -0.09987718495185431, bias: 0.06562612871371978}
      hip_adduction: {phi_a_st: 0.16079374191920487, dphi_a_st: 0.015187182396260955, phi_roll: 0.0475744266605891, phi_yaw: -0.0960502502879034, phi_add: 0.09355922155764347, dphi_roll: 0.149901975001083, dphi_yaw: 0.027811708840106412, dphi_add: -0.075523563206581, bias: 0.19634388798781774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919888101856444, inter_leg: 0.9897147532114713, stance_knee: 1.012470625508872, swing_knee: 0.8186648850497605, stance_ankle: 1.008687378093373, swing_ankle: 0.965341460657949, hip_adduction: 0.9829467748915258}
    pd_gains:
      upper_body: {kp: 36.879140334531634, kd: 1.110890226714734}
      inter_leg: {kp: 28.053980649682924, kd: 0.19272186066798389}
      stance_knee: {kp: 39.63602928710507, kd: 1.29839761136108}
      swing_knee: {kp: 2.7591990934305435, kd: 0.08191039853105103}
      stance_ankle: {kp: 34.46457668330154, kd: 0.38185566900624646}
      swing_ankle: {kp: 6.78718146695645, kd: 0.4509152006735094}
      hip_adduction: {kp: 15.53280687743743, kd: 1.0612807713650978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041443279326382976, phi_a_st: -0.2013666008815593, dphi_b: -0.03529558741032655, dphi_k_st: 0.0657613766705667, dphi_k_sw: -0.04040990399209227, dphi_a_st: 0.006269002119536168, bias: -0.48041678208466343}
      inter_leg: {phi_t_st: -0.044746712955169285, phi_il: 0.005450156619265105, phi_k_st: 0.04061666395967094, phi_k_sw: -0.18651255783431953, phi_a_st: 0.05353742605317787, dphi_il: -0.1908292371873114, bias: 0.5401585770151458}
      stance_knee: {phi_k_st: -0.018316588567171558, dphi_k_st: 0.09938309686203793, bias: 0.07284329652410053}
      swing_knee: {phi_k_sw: 0.08131531205493031, dphi_k_sw: 0.03004092311374423, bias: -0.12357583862492019}
      stance_ankle: {phi_b: -0.04519434159492912, phi_k_st: -0.0016756454527458282, phi_a_st: 0.06940105962671748, phi_a_sw: 0.1126530903989492, dphi_t_st: -0.07155184894193627, dphi_il: -0.015216140833964368, dphi_k_st: 0.020566111939439025, dphi_a_st: 0.018805709267906055, dphi_a_sw: -0.001082986813353977, bias: -0.5312900076071096}
      swing_ankle: {phi_a_sw: 0.02815237158235502, dphi_a_sw: -0.10015000114476706, bias: 0.06328840665551093}
      hip_adduction: {phi_a_st: 0.15069166061867184, dphi_a_st: 0.012750740632010427, phi_roll: 0.029156637516558448, phi_yaw: -0.09998705231066282, phi_add: 0.10648297275298817, dphi_roll: 0.11726223603035724, dphi_yaw: 0.032325246266551366, dphi_add: -0.09447514096577198, bias: 0.2208036798484539}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0088237282138666, inter_leg: 0.9908986719691263, stance_knee: 1.0496259166089654, swing_knee: 0.8814998843572404, stance_ankle: 1.0098551921979173, swing_ankle: 0.9943837425291798, hip_adduction: 0.9406210451902085}
    pd_gains:
      upper_body: {kp: 36.908304040832604, kd: 1.1292766977635869}
      inter_leg: {kp: 28.051019643630674, kd: 0.1933351689778404}
      stance_knee: {kp: 39.63041152696376, kd: 1.2783396790182104}
      swing_knee: {kp: 2.7622111059505934, kd: 0.11155684974758576}
      stance_ankle: {kp: 34.45248430416844, kd: 0.3654978929475518}
      swing_ankle: {kp: 6.785338066030072, kd: 0.4569273867824872}
      hip_adduction: {kp: 15.517441434122285, kd: 1.0508638816032374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046463726890100615, phi_a_st: -0.1768789225849341, dphi_b: -0.01901817012338309, dphi_k_st: 0.06361253041077569, dphi_k_sw: -0.027484798002108034, dphi_a_st: -0.009284668030055562, bias: -0.4649080529550855}
      inter_leg: {phi_t_st: -0.040993351504163104, phi_il: -0.03614575341429393, phi_k_st: 0.047669730422926215, phi_k_sw: -0.19238232573386943, phi_a_st: 0.06644291901591068, dphi_il: -0.18727391794671377, bias: 0.5333437175201782}
      stance_knee: {phi_k_st: -0.022723253951106682, dphi_k_st: 0.09944223554212143, bias: 0.06917087704448668}
      swing_knee: {phi_k_sw: 0.08408226621578933, dphi_k_sw: 0.058276567981173547, bias: -0.1410177902252861}
      stance_ankle: {phi_b: -0.037250019534587064, phi_k_st: 0.013747565103091452, phi_a_st: 0.0462377494020536, phi_a_sw: 0.12656785305686655, dphi_t_st: -0.051684869742654384, dphi_il: -0.022439077599169605, dphi_k_st: 0.03428963483399717, dphi_a_st: 0.018719604435791962, dphi_a_sw: -0.009862617065314744, bias: -0.5259779575553296}
      swing_ankle: {phi_a_sw: -0.05197706650067529, dphi_a_sw: -0.11636042540176775, bias: 0.04873424193783617}
      hip_adduction: {phi_a_st: 0.15924740803011897, dphi_a_st: 0.03341917982102086, phi_roll: -0.006999317973888333, phi_yaw: -0.11434451375978448, phi_add: 0.102502855008886, dphi_roll: 0.10250728147968634, dphi_yaw: 0.04393640671415457, dphi_add: -0.07931786199312016, bias: 0.2166640370067231}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9159047609677312, inter_leg: 1.001325708215406, stance_knee: 0.9917770298722383, swing_knee: 0.8456677264257152, stance_ankle: 1.0150357076465357, swing_ankle: 0.9588547382926561, hip_adduction: 0.9936159007711441}
    pd_gains:
      upper_body: {kp: 36.908646384542834, kd: 1.1163100288734162}
      inter_leg: {kp: 28.06190657892978, kd: 0.20962042996452981}
      stance_knee: {kp: 39.64469675249162, kd: 1.2802600458728126}
      swing_knee: {kp: 2.7559635349398874, kd: 0.09365778230327534}
      stance_ankle: {kp: 34.46224363470341, kd: 0.3792506036512494}
      swing_ankle: {kp: 6.795263256488585, kd: 0.4427293446119552}
      hip_adduction: {kp: 15.5364348292821, kd: 1.061782886690158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04561150158092223, phi_a_st: -0.18674416759417659, dphi_b: -0.027416007004167495, dphi_k_st: 0.05330804130659065, dphi_k_sw: -0.028492269367134188, dphi_a_st: 0.0034140002939575123, bias: -0.4679287339914692}
      inter_leg: {phi_t_st: -0.04703206378754239, phi_il: 0.05640962678037111, phi_k_st: 0.06393870166291862, phi_k_sw: -0.19155844791316418, phi_a_st: 0.03505618799484517, dphi_il: -0.1796652831178079, bias: 0.5457924450825541}
      stance_knee: {phi_k_st: 0.0030629608187925294, dphi_k_st: 0.10856272036551692, bias: 0.06855195627309088}
      swing_knee: {phi_k_sw: 0.09578516171562775, dphi_k_sw: 0.010983228597526474, bias: -0.11948277242102946}
      stance_ankle: {phi_b: -0.044063089980103116, phi_k_st: -0.004813914770557707, phi_a_st: 0.04612167804135549, phi_a_sw: 0.11235386967299925, dphi_t_st: -0.0691765476290675, dphi_il: -0.018686114522740452, dphi_k_st: -0.0008888144956720298, dphi_a_st: 0.014555515623748894, dphi_a_sw: -0.00097775651371296, bias: -0.5591774658610643}
      swing_ankle: {phi_a_sw: 0.020074609592665212, dphi_a_sw: -0.09449248260252385, bias: 0.04775453950734494}
      hip_adduction: {phi_a_st: 0.15490791722851238, dphi_a_st: -0.017788945136993566, phi_roll: 0.02270882943964159, phi_yaw: -0.10924288569741089, phi_add: 0.11004877802704251, dphi_roll: 0.1170252807033803, dphi_yaw: 0.042837989695439685, dphi_add: -0.05652339561356617, bias: 0.21086458097487784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.996055617598516, inter_leg: 1.0249063856433465, stance_knee: 1.048878852547688, swing_knee: 0.8399019677747408, stance_ankle: 1.0045597861254303, swing_ankle: 0.9755050535751569, hip_adduction: 0.944829008726494}
    pd_gains:
      upper_body: {kp: 36.88116721516108, kd: 1.1158741484767678}
      inter_leg: {kp: 28.044825113345286, kd: 0.18653664289874516}
      stance_knee: {kp: 39.6483308090517, kd: 1.285390167518389}
      swing_knee: {kp: 2.7573755676200276, kd: 0.08857434884819562}
      stance_ankle: {kp: 34.48498198962179, kd: 0.38997718472595105}
      swing_ankle: {kp: 6.81576860164778, kd: 0.44066813596098103}
      hip_adduction: {kp: 15.521984196335397, kd: 1.0502061947337555}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05288997474931462, phi_a_st: -0.17182944698876693, dphi_b: -0.03638531851072972, dphi_k_st: 0.05403903065458936, dphi_k_sw: -0.031658892241414556, dphi_a_st: -0.020171181542452496, bias: -0.47971611225143407}
      inter_leg: {phi_t_st: -0.046972748538931935, phi_il: -0.023996384500445264, phi_k_st: 0.07341414958242211, phi_k_sw: -0.1763477721882191, phi_a_st: 0.03487129792110566, dphi_il: -0.17243262990329458, bias: 0.4836349013802862}
      stance_knee: {phi_k_st: 0.008337665485237938, dphi_k_st: 0.09419170308076025, bias: 0.06909377056371697}
      swing_knee: {phi_k_sw: 0.07358356333066834, dphi_k_sw: 0.00501263188362225, bias: -0.1410568060838274}
      stance_ankle: {phi_b: -0.04856809028166055, phi_k_st: 0.011011693183113253, phi_a_st: 0.05193221055501427, phi_a_sw: 0.10463488206517049, dphi_t_st: -0.05121356231950349, dphi_il: -0.02895125664341431, dphi_k_st: 0.006114169086415206, dphi_a_st: 0.007014189203211295, dphi_a_sw: -0.0015825544120947146, bias: -0.5319411806784957}
      swing_ankle: {phi_a_sw: -0.05464488859706897, dphi_a_sw: -0.12140950097217305, bias: 0.05302082040667364}
      hip_adduction: {phi_a_st: 0.1526269917969696, dphi_a_st: -0.03168458526565799, phi_roll: 0.06208680973045829, phi_yaw: -0.09854884893486193, phi_add: 0.09506595148402189, dphi_roll: 0.14250479700911914, dphi_yaw: 0.057048006092407434, dphi_add: -0.08833038830812248, bias: 0.2135453512715114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194675763034681, inter_leg: 0.995002502723149, stance_knee: 0.9986945668043079, swing_knee: 0.8964424206547326, stance_ankle: 1.0091709077943745, swing_ankle: 0.9697781201258651, hip_adduction: 0.9532061445460165}
    pd_gains:
      upper_body: {kp: 36.903760578840036, kd: 1.0692658832609963}
      inter_leg: {kp: 28.01840193535765, kd: 0.2164263547721924}
      stance_knee: {kp: 39.62211802112962, kd: 1.296479843721143}
      swing_knee: {kp: 2.7526662653404395, kd: 0.09492275462822923}
      stance_ankle: {kp: 34.48978074761079, kd: 0.3824308003184801}
      swing_ankle: {kp: 6.785790073189578, kd: 0.45403804708516343}
      hip_adduction: {kp: 15.52230747781251, kd: 1.0551815810906886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041875590952027406, phi_a_st: -0.17924794723903234, dphi_b: -0.029724943904656298, dphi_k_st: 0.06559457155215481, dphi_k_sw: -0.035459424050420525, dphi_a_st: -0.009977413442415935, bias: -0.4668341365622541}
      inter_leg: {phi_t_st: -0.025800062204702736, phi_il: -0.02438882177676171, phi_k_st: 0.05926322026740161, phi_k_sw: -0.19311523767767888, phi_a_st: 0.061074636537707554, dphi_il: -0.19614001672926937, bias: 0.5314683120284073}
      stance_knee: {phi_k_st: -0.0067616123664778335, dphi_k_st: 0.09474749979434544, bias: 0.06831538364897312}
      swing_knee: {phi_k_sw: 0.07656282228372009, dphi_k_sw: 0.01425133696074221, bias: -0.12725380263495353}
      stance_ankle: {phi_b: -0.036429216532092204, phi_k_st: -0.0058738886635756925, phi_a_st: 0.05546642401485046, phi_a_sw: 0.10563790584290117, dphi_t_st: -0.04909599626621769, dphi_il: -0.018670107502864953, dphi_k_st: 0.04396468001484161, dphi_a_st: 0.02573718243797658, dphi_a_sw: -0.0020245097856378905, bias: -0.550465738083519}
      swing_ankle: {phi_a_sw: 0.019359461142150182, dphi_a_sw: -0.10832236242201619, bias: 0.07860901868680538}
      hip_adduction: {phi_a_st: 0.15783342133280234, dphi_a_st: 0.02364558886200846, phi_roll: 0.0005456535482959435, phi_yaw: -0.10328663557137407, phi_add: 0.0755684029165665, dphi_roll: 0.13895065006381385, dphi_yaw: 0.032875251582421515, dphi_add: -0.07580452198654608, bias: 0.23623175610616856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247655055773288, inter_leg: 0.9887259894298162, stance_knee: 0.9979667875805833, swing_knee: 0.8375754157701112, stance_ankle: 1.0138446673518056, swing_ankle: 0.9870998732275565, hip_adduction: 1.007054194759743}
    pd_gains:
      upper_body: {kp: 36.89211809943422, kd: 1.071163153454549}
      inter_leg: {kp: 28.052355171615893, kd: 0.1945686838613794}
      stance_knee: {kp: 39.63835943614045, kd: 1.2791135786573735}
      swing_knee: {kp: 2.7629430546382396, kd: 0.08790264127567501}
      stance_ankle: {kp: 34.47933865388931, kd: 0.45272988304646755}
      swing_ankle: {kp: 6.784810801582331, kd: 0.43179375901909334}
      hip_adduction: {kp: 15.533333351617685, kd: 1.061839953942231}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048487593686805414, phi_a_st: -0.19626922214357934, dphi_b: -0.03558278579871664, dphi_k_st: 0.04735690339784371, dphi_k_sw: -0.03573916212740742, dphi_a_st: 0.00582638188463, bias: -0.47884625938634445}
      inter_leg: {phi_t_st: -0.039998161547122595, phi_il: -0.027131031539614662, phi_k_st: 0.07226418619207535, phi_k_sw: -0.15579325587205783, phi_a_st: 0.06752555212768029, dphi_il: -0.20158476936973352, bias: 0.49506430373063454}
      stance_knee: {phi_k_st: -0.004523891552047809, dphi_k_st: 0.09796057494145333, bias: 0.09168923330909252}
      swing_knee: {phi_k_sw: 0.07793851665877614, dphi_k_sw: 0.003109765205702153, bias: -0.12200446838231314}
      stance_ankle: {phi_b: -0.041248285998651914, phi_k_st: -0.011676500495790696, phi_a_st: 0.02344580781125457, phi_a_sw: 0.12451146563005426, dphi_t_st: -0.0499734841863702, dphi_il: -0.018675557070562822, dphi_k_st: 0.024425086455469466, dphi_a_st: 0.00918523890979616, dphi_a_sw: -0.010153208831022558, bias: -0.5276428643160803}
      swing_ankle: {phi_a_sw: -0.04040548041664925, dphi_a_sw: -0.0977629841811801, bias: 0.0581723318212594}
      hip_adduction: {phi_a_st: 0.16830965406222012, dphi_a_st: 0.007757326761262983, phi_roll: 0.023331332635940404, phi_yaw: -0.0974828760038009, phi_add: 0.07236687786970479, dphi_roll: 0.15300645512637248, dphi_yaw: 0.06565385184332498, dphi_add: -0.08277077381042754, bias: 0.2255900329296331}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9190145272281373, inter_leg: 0.9738736594694022, stance_knee: 1.0028611288385672, swing_knee: 0.8466112596501897, stance_ankle: 1.0461140220426974, swing_ankle: 0.9914166504979873, hip_adduction: 1.0281297438568378}
    pd_gains:
      upper_body: {kp: 36.875157237447006, kd: 1.1220003931827303}
      inter_leg: {kp: 28.057012240747106, kd: 0.19437735642107007}
      stance_knee: {kp: 39.62169225521052, kd: 1.2834645711685995}
      swing_knee: {kp: 2.7617187748109293, kd: 0.11365604719598967}
      stance_ankle: {kp: 34.459307722211314, kd: 0.36986670767797963}
      swing_ankle: {kp: 6.7885884941487395, kd: 0.4194207664157487}
      hip_adduction: {kp: 15.537043971635928, kd: 1.0386516224451727}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03280495811445541, phi_a_st: -0.17639693144926974, dphi_b: -0.03972604794919501, dphi_k_st: 0.06760897024059324, dphi_k_sw: -0.036077117239937936, dphi_a_st: 0.030255168478773464, bias: -0.4706222845147598}
      inter_leg: {phi_t_st: -0.019883878683410034, phi_il: -0.024549424460813672, phi_k_st: 0.07880349089277348, phi_k_sw: -0.10285354295465562, phi_a_st: 0.08006454071571158, dphi_il: -0.17470681988367368, bias: 0.5371517759363015}
      stance_knee: {phi_k_st: -0.01663507976048258, dphi_k_st: 0.08394443371716209, bias: 0.05862800797655762}
      swing_knee: {phi_k_sw: 0.08062727141404726, dphi_k_sw: 0.014180854276101773, bias: -0.11582271011014258}
      stance_ankle: {phi_b: -0.04175055380885174, phi_k_st: 0.011582294453778463, phi_a_st: 0.047515759530459424, phi_a_sw: 0.11625267232496937, dphi_t_st: -0.04256002817124156, dphi_il: -0.02942624570943744, dphi_k_st: 0.02162082654752717, dphi_a_st: 0.017197208363888227, dphi_a_sw: -0.020652329231299064, bias: -0.5130518984435194}
      swing_ankle: {phi_a_sw: -0.05361863592967845, dphi_a_sw: -0.11486700417687727, bias: 0.07902027327743416}
      hip_adduction: {phi_a_st: 0.1572631885069585, dphi_a_st: 0.007949950630095712, phi_roll: 0.024316349785675803, phi_yaw: -0.10556448570551338, phi_add: 0.1380868322985949, dphi_roll: 0.1573840249834163, dphi_yaw: 0.06442595933491414, dphi_add: -0.06741168238764135, bias: 0.23109908381955788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312512653234142, inter_leg: 0.9838478396013106, stance_knee: 0.9922991757099179, swing_knee: 0.8865764322585592, stance_ankle: 1.0221369262847402, swing_ankle: 0.9554111930461806, hip_adduction: 0.9982438393267716}
    pd_gains:
      upper_body: {kp: 36.870684289706226, kd: 1.1550494214446416}
      inter_leg: {kp: 28.065436359930015, kd: 0.19603330471027886}
      stance_knee: {kp: 39.639361555130044, kd: 1.2844985616972437}
      swing_knee: {kp: 2.763894324873523, kd: 0.09738314474724667}
      stance_ankle: {kp: 34.47401357064855, kd: 0.37357926172079653}
      swing_ankle: {kp: 6.801246154049054, kd: 0.44756896329411167}
      hip_adduction: {kp: 15.532838502125403, kd: 1.0474630933930191}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05895555104842565, phi_a_st: -0.20565642434454126, dphi_b: -0.020153742006252178, dphi_k_st: 0.0645721161003358, dphi_k_sw: -0.010063256109217461, dphi_a_st: -0.010936832286715121, bias: -0.473644117285816}
      inter_leg: {phi_t_st: -0.029583023671790637, phi_il: 0.0536992401214771, phi_k_st: 0.059297945107221195, phi_k_sw: -0.18810902695286832, phi_a_st: 0.06043071214885714, dphi_il: -0.20829729126154226, bias: 0.5023721349631706}
      stance_knee: {phi_k_st: -0.015724346268340274, dphi_k_st: 0.0890873951813388, bias: 0.08151914970020688}
      swing_knee: {phi_k_sw: 0.08863113634718484, dphi_k_sw: -0.0014266950363581235, bias: -0.12281330085097965}
      stance_ankle: {phi_b: -0.03680382694101793, phi_k_st: -0.0070756181332311974, phi_a_st: 0.045370153138249075, phi_a_sw: 0.11362601672981718, dphi_t_st: -0.05930665482116323, dphi_il: -0.01188199967859313, dphi_k_st: 0.034541008931529185, dphi_a_st: -0.00913251543696518, dphi_a_sw: -0.015712015405939264, bias: -0.5480170596233406}
      swing_ankle: {phi_a_sw: 0.018993142757234117, dphi_a_sw: -0.11713563539096229, bias: 0.07711471468714134}
      hip_adduction: {phi_a_st: 0.16880682794296478, dphi_a_st: 0.018901661135347136, phi_roll: 0.026369447628015907, phi_yaw: -0.10404447580247025, phi_add: 0.10359959135648046, dphi_roll: 0.10994349155182026, dphi_yaw: 0.05426023587115989, dphi_add: -0.09803275963896402, bias: 0.24020252372537454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130492116313625, inter_leg: 0.9918286028443805, stance_knee: 1.0501809954285195, swing_knee: 0.8699869644100363, stance_ankle: 1.0095172878580634, swing_ankle: 0.9623071132045762, hip_adduction: 0.956525785031815}
    pd_gains:
      upper_body: {kp: 36.86193146273621, kd: 1.1135960942470067}
      inter_leg: {kp: 28.04138393627485, kd: 0.2086882046224419}
      stance_knee: {kp: 39.64061487754234, kd: 1.2927969939062252}
      swing_knee: {kp: 2.7490655416765724, kd: 0.10171165868027844}
      stance_ankle: {kp: 34.453926363174965, kd: 0.4398042375989059}
      swing_ankle: {kp: 6.785182057730074, kd: 0.4527443936014213}
      hip_adduction: {kp: 15.528796980030952, kd: 1.037092718545868}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03518773733713459, phi_a_st: -0.17662951957529155, dphi_b: -0.027594522522568506, dphi_k_st: 0.05979323997832023, dphi_k_sw: 0.001538651182680633, dphi_a_st: 0.012990591643513969, bias: -0.47765605317516324}
      inter_leg: {phi_t_st: -0.029229836078024846, phi_il: 0.004318103557207482, phi_k_st: 0.06205324072234841, phi_k_sw: -0.1809234430111997, phi_a_st: 0.07153601076532108, dphi_il: -0.1955244474006354, bias: 0.5422467359173426}
      stance_knee: {phi_k_st: -0.012141469726455346, dphi_k_st: 0.09240586429391352, bias: 0.07279020084621306}
      swing_knee: {phi_k_sw: 0.07758769340110537, dphi_k_sw: 0.054841417643505454, bias: -0.1257724449502938}
      stance_ankle: {phi_b: -0.03919269096226004, phi_k_st: -0.022324138642778744, phi_a_st: 0.05374441186349591, phi_a_sw: 0.10110198704128386, dphi_t_st: -0.07308374686791765, dphi_il: -0.033505663865743364, dphi_k_st: -0.005849499180048916, dphi_a_st: 0.021663626493476296, dphi_a_sw: 1.1998360929819929e-05, bias: -0.5388299530630266}
      swing_ankle: {phi_a_sw: -0.04301778618914547, dphi_a_sw: -0.08130569066802114, bias: 0.06524433394062625}
      hip_adduction: {phi_a_st: 0.12640325524800752, dphi_a_st: 0.041184372089866236, phi_roll: 0.025253728499258887, phi_yaw: -0.10762193181937996, phi_add: 0.09352863951989454, dphi_roll: 0.11907355040338187, dphi_yaw: 0.047060209566473346, dphi_add: -0.09560014631481084, bias: 0.2164995708811623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926434582024056, inter_leg: 0.9880824782921186, stance_knee: 0.9990097587096829, swing_knee: 0.8826827567620632, stance_ankle: 1.0215147699084548, swing_ankle: 0.9873645261909901, hip_adduction: 0.9815582112392754}
    pd_gains:
      upper_body: {kp: 36.88573353023539, kd: 1.0766120091960538}
      inter_leg: {kp: 28.070438160790676, kd: 0.19998980152893436}
      stance_knee: {kp: 39.626464336206595, kd: 1.2808621839065004}
      swing_knee: {kp: 2.760642502179628, kd: 0.0979886432789893}
      stance_ankle: {kp: 34.47568311292213, kd: 0.370130555032537}
      swing_ankle: {kp: 6.760127691824313, kd: 0.4508010007725635}
      hip_adduction: {kp: 15.526414612448198, kd: 1.0548869788198039}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054761693134726945, phi_a_st: -0.1713367500521081, dphi_b: -0.025744910688080123, dphi_k_st: 0.06124334900266421, dphi_k_sw: -0.04090040944414456, dphi_a_st: 0.011227583988624569, bias: -0.4735346686785593}
      inter_leg: {phi_t_st: -0.03971591474254372, phi_il: 0.0543056261364297, phi_k_st: 0.06949341816161332, phi_k_sw: -0.19993369770106803, phi_a_st: 0.07199908559188048, dphi_il: -0.1883613664635715, bias: 0.5395623051162386}
      stance_knee: {phi_k_st: 0.0072980955526699325, dphi_k_st: 0.09166884822185095, bias: 0.0648852482040213}
      swing_knee: {phi_k_sw: 0.08398284303142832, dphi_k_sw: 0.0202869843957643, bias: -0.13913037122961067}
      stance_ankle: {phi_b: -0.04878577085468013, phi_k_st: 0.031741341244189834, phi_a_st: 0.06336162523944076, phi_a_sw: 0.10927652198286057, dphi_t_st: -0.0645390853975552, dphi_il: -0.040298957435264605, dphi_k_st: 0.028535918602823042, dphi_a_st: -0.001817509843496535, dphi_a_sw: 0.012313166206661137, bias: -0.5510980009761393}
      swing_ankle: {phi_a_sw: 0.011310072435516098, dphi_a_sw: -0.09124823073053126, bias: 0.061200016738971096}
      hip_adduction: {phi_a_st: 0.14983894885179305, dphi_a_st: 0.02554905986540277, phi_roll: 0.014048662734349827, phi_yaw: -0.10434651948499289, phi_add: 0.1378200824266461, dphi_roll: 0.11196441799160742, dphi_yaw: 0.05559628741302384, dphi_add: -0.06567817676220884, bias: 0.23860039649390175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9068063734797037, inter_leg: 0.9696552849714741, stance_knee: 0.9945162588060854, swing_knee: 0.8770587307657631, stance_ankle: 0.9984021862322903, swing_ankle: 0.9982607182378056, hip_adduction: 0.987648278360858}
    pd_gains:
      upper_body: {kp: 36.84614893052122, kd: 1.1064390138587699}
      inter_leg: {kp: 28.057596204151643, kd: 0.18954964105796823}
      stance_knee: {kp: 39.61912857841421, kd: 1.2829961967180368}
      swing_knee: {kp: 2.75201139579378, kd: 0.0893150758244352}
      stance_ankle: {kp: 34.461411141246074, kd: 0.37475424636411564}
      swing_ankle: {kp: 6.787973801211688, kd: 0.4461185742794309}
      hip_adduction: {kp: 15.53606520724166, kd: 1.0403186149549444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04046253041816469, phi_a_st: -0.20390075510025077, dphi_b: -0.025337546529272753, dphi_k_st: 0.057870299963604974, dphi_k_sw: -0.03537847117390594, dphi_a_st: 0.03377467149448225, bias: -0.46753141568710516}
      inter_leg: {phi_t_st: -0.0286555491258155, phi_il: -0.02708939812232849, phi_k_st: 0.0669844618449634, phi_k_sw: -0.1929094645280891, phi_a_st: 0.06660818960886512, dphi_il: -0.2064676176232978, bias: 0.5294874073996959}
      stance_knee: {phi_k_st: -0.013349498658406015, dphi_k_st: 0.08365640290342381, bias: 0.06194683243290414}
      swing_knee: {phi_k_sw: 0.08130717401592052, dphi_k_sw: 0.06029266870036584, bias: -0.1270561296453385}
      stance_ankle: {phi_b: -0.04932986274555002, phi_k_st: 0.005451358693692168, phi_a_st: 0.033720738205568444, phi_a_sw: 0.11430445013698637, dphi_t_st: -0.07792107962876223, dphi_il: -0.019845270066310063, dphi_k_st: 0.03732924304652076, dphi_a_st: 0.006002414364385603, dphi_a_sw: -0.004482242493508998, bias: -0.5162042138079656}
      swing_ankle: {phi_a_sw: -0.04381278481618284, dphi_a_sw: -0.10788752270742122, bias: 0.06903941789169143}
      hip_adduction: {phi_a_st: 0.15968938376449102, dphi_a_st: -0.03156018752952226, phi_roll: -0.0056011672697384215, phi_yaw: -0.09691573324778854, phi_add: 0.104244336657647, dphi_roll: 0.15042811809636011, dphi_yaw: 0.05768856642920781, dphi_add: -0.06910702991007993, bias: 0.24099408061623814}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235072346485039, inter_leg: 1.0064557752842633, stance_knee: 1.0482490076451172, swing_knee: 0.8336665452109373, stance_ankle: 1.0105532389481953, swing_ankle: 0.9888422617907194, hip_adduction: 0.9526912613961094}
    pd_gains:
      upper_body: {kp: 36.86968742237517, kd: 1.109877016467055}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.64489766309228, kd: 1.2898826408199342}
      swing_knee: {kp: 2.760966290296998, kd: 0.09192714287812884}
      stance_ankle: {kp: 34.48322658872257, kd: 0.44310321830171195}
      swing_ankle: {kp: 6.800786330231704, kd: 0.436679466921304}
      hip_adduction: {kp: 15.528122564935735, kd: 1.0609449273891114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034425607224716805, phi_a_st: -0.18488704418392826, dphi_b: -0.03237766405367959, dphi_k_st: 0.05480710975528669, dphi_k_sw: -0.038122991022151526, dphi_a_st: 0.001827172873299477, bias: -0.4785890787059391}
      inter_leg: {phi_t_st: -0.04363690782657265, phi_il: 0.04398796927471219, phi_k_st: 0.05696834090824608, phi_k_sw: -0.18442684395295336, phi_a_st: 0.06766346838148905, dphi_il: -0.1979304059883059, bias: 0.49850687865564963}
      stance_knee: {phi_k_st: -0.014260086919761907, dphi_k_st: 0.09236489655786238, bias: 0.07325409662226445}
      swing_knee: {phi_k_sw: 0.08687593556440795, dphi_k_sw: 0.0008249401284132606, bias: -0.13903134134666764}
      stance_ankle: {phi_b: -0.039892534194586785, phi_k_st: 0.0007452866178529954, phi_a_st: 0.052555107412271776, phi_a_sw: 0.1259912042999413, dphi_t_st: -0.05612131586379698, dphi_il: -0.02010349848469629, dphi_k_st: 0.03933440997334749, dphi_a_st: -0.005689085097863415, dphi_a_sw: -0.0040469030465749714, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: -0.044399848312580176, dphi_a_sw: -0.10977437065320012, bias: 0.04819784240639421}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.019080328378668517, phi_roll: 0.023582762289850595, phi_yaw: -0.10533704730402466, phi_add: 0.08738534219976812, dphi_roll: 0.14033159215344404, dphi_yaw: 0.0657730747597878, dphi_add: -0.08127260270442595, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388249985924149, inter_leg: 0.9943216260449712, stance_knee: 1.0309625749194637, swing_knee: 0.815430549985058, stance_ankle: 1.010755149987395, swing_ankle: 0.9621310078766265, hip_adduction: 0.9961359266570521}
    pd_gains:
      upper_body: {kp: 36.8713897316053, kd: 1.1477973915810686}
      inter_leg: {kp: 28.040548312797025, kd: 0.21417135678610752}
      stance_knee: {kp: 39.61440520334728, kd: 1.2799385659708873}
      swing_knee: {kp: 2.757954955994996, kd: 0.09735575515210272}
      stance_ankle: {kp: 34.461182265728446, kd: 0.39596541684302755}
      swing_ankle: {kp: 6.796501812753282, kd: 0.46187457802909676}
      hip_adduction: {kp: 15.532267074922453, kd: 1.0539405973267404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04933904452533045, phi_a_st: -0.21940409305835343, dphi_b: -0.029012040048597167, dphi_k_st: 0.062206078248329515, dphi_k_sw: -0.024151278123199373, dphi_a_st: -0.002490476086569196, bias: -0.4774244226437445}
      inter_leg: {phi_t_st: -0.03875960820085431, phi_il: 0.030815294559222176, phi_k_st: 0.07063176381118093, phi_k_sw: -0.2052189874359829, phi_a_st: 0.058137916310466047, dphi_il: -0.21387454988390375, bias: 0.5478084463734054}
      stance_knee: {phi_k_st: -0.02284049513834798, dphi_k_st: 0.0962284558190211, bias: 0.0646081912374431}
      swing_knee: {phi_k_sw: 0.09281915252539463, dphi_k_sw: 0.055255046946377895, bias: -0.11946077257876288}
      stance_ankle: {phi_b: -0.03470578767697301, phi_k_st: -0.007920450847147448, phi_a_st: 0.04448195680153862, phi_a_sw: 0.11462620395047508, dphi_t_st: -0.0569833511836305, dphi_il: -0.027443695882719856, dphi_k_st: 0.02962974630406944, dphi_a_st: -0.006542706800365474, dphi_a_sw: -0.013988666300080856, bias: -0.5478438042380435}
      swing_ankle: {phi_a_sw: -0.044006292009648416, dphi_a_sw: -0.11240232687516653, bias: 0.039618882501570474}
      hip_adduction: {phi_a_st: 0.14863923938492163, dphi_a_st: 0.02182854689074435, phi_roll: 0.02910871275729431, phi_yaw: -0.10753864017268563, phi_add: 0.07981429866725614, dphi_roll: 0.11452008084724005, dphi_yaw: 0.053320521934940024, dphi_add: -0.10752444602208842, bias: 0.24160561505845402}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234043872641964, inter_leg: 0.9892596331061593, stance_knee: 1.0482490076451172, swing_knee: 0.8392058261600313, stance_ankle: 1.0158709348490447, swing_ankle: 0.9659041526265921, hip_adduction: 0.9526912613961094}
    pd_gains:
      upper_body: {kp: 36.86968742237517, kd: 1.109877016467055}
      inter_leg: {kp: 28.05799757239138, kd: 0.20433910776776476}
      stance_knee: {kp: 39.6493406717679, kd: 1.2898826408199342}
      swing_knee: {kp: 2.757358849707487, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.48322658872257, kd: 0.37870606058263395}
      swing_ankle: {kp: 6.79025388588649, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.044729056303854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034425607224716805, phi_a_st: -0.18056456047050645, dphi_b: -0.039607386390731456, dphi_k_st: 0.059290329851655575, dphi_k_sw: 0.002913608441482131, dphi_a_st: 0.001827172873299477, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.03626542793031602, phi_il: 0.039776383649732475, phi_k_st: 0.05696834090824608, phi_k_sw: -0.18442684395295336, phi_a_st: 0.06766346838148905, dphi_il: -0.1829176940112727, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -0.029347758321795283, dphi_k_st: 0.08667731237243963, bias: 0.07325409662226445}
      swing_knee: {phi_k_sw: 0.0976120657455016, dphi_k_sw: 0.06389168718418364, bias: -0.09118850657689836}
      stance_ankle: {phi_b: -0.03659514349417327, phi_k_st: 0.0007452866178529954, phi_a_st: 0.052555107412271776, phi_a_sw: 0.11618835965331034, dphi_t_st: -0.06537307280469849, dphi_il: -0.02010349848469629, dphi_k_st: -0.005178290137631946, dphi_a_st: 0.012485932789704767, dphi_a_sw: 0.008144070126711046, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.11459730238066801, bias: 0.04819784240639421}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: -0.0010359281334040302, phi_roll: -0.012395334410510286, phi_yaw: -0.11988557862289531, phi_add: 0.08738534219976812, dphi_roll: 0.14033159215344404, dphi_yaw: 0.03188459777568015, dphi_add: -0.08455209886654542, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0072731844165381, inter_leg: 0.9965994575445645, stance_knee: 1.0485408290503593, swing_knee: 0.8379271443180702, stance_ankle: 1.0389285710396325, swing_ankle: 0.9943019781255579, hip_adduction: 1.0289677126209}
    pd_gains:
      upper_body: {kp: 36.87195442361522, kd: 1.114557214776487}
      inter_leg: {kp: 28.05959970243524, kd: 0.20752197637629163}
      stance_knee: {kp: 39.63524776982938, kd: 1.266329389345031}
      swing_knee: {kp: 2.7649236231373964, kd: 0.11085579382121857}
      stance_ankle: {kp: 34.46116157012747, kd: 0.3770699400380417}
      swing_ankle: {kp: 6.7728188053750005, kd: 0.43421031402347987}
      hip_adduction: {kp: 15.531830221801393, kd: 1.0518869243496918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0359757076679335, phi_a_st: -0.17354034032450166, dphi_b: -0.04270934349596993, dphi_k_st: 0.06505235748076475, dphi_k_sw: -0.00015516396179353787, dphi_a_st: -0.010960117469194237, bias: -0.48265321500478603}
      inter_leg: {phi_t_st: -0.02483911282470572, phi_il: 0.0450015463218764, phi_k_st: 0.04581584543663959, phi_k_sw: -0.10331900223662058, phi_a_st: 0.08147734185289929, dphi_il: -0.19085298975346882, bias: 0.5313176943586747}
      stance_knee: {phi_k_st: -0.015923386078938024, dphi_k_st: 0.09724779457924547, bias: 0.08632131212287329}
      swing_knee: {phi_k_sw: 0.08063290290924674, dphi_k_sw: 0.057937290974004775, bias: -0.11784277839067644}
      stance_ankle: {phi_b: -0.05445667858423085, phi_k_st: -0.006411983270017404, phi_a_st: 0.047936842134104214, phi_a_sw: 0.11299134917009566, dphi_t_st: -0.03915761668422262, dphi_il: -0.011575144267982665, dphi_k_st: 0.02615712862411491, dphi_a_st: 0.025052832900869605, dphi_a_sw: -0.014273358200300845, bias: -0.5357698966861844}
      swing_ankle: {phi_a_sw: -0.05702325213044235, dphi_a_sw: -0.11120483227175401, bias: 0.04524821454348056}
      hip_adduction: {phi_a_st: 0.15641246479865112, dphi_a_st: 0.0009133472336152432, phi_roll: 0.022513235307367204, phi_yaw: -0.10873352225546755, phi_add: 0.10239805693179602, dphi_roll: 0.11249941411808731, dphi_yaw: 0.029970458080327896, dphi_add: -0.07188152127997978, bias: 0.20424613889868978}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9862440958425528, inter_leg: 0.9840962989778328, stance_knee: 1.0395999635116961, swing_knee: 0.8425297451143922, stance_ankle: 1.0115702445917434, swing_ankle: 0.9807999085498657, hip_adduction: 0.9497964089601688}
    pd_gains:
      upper_body: {kp: 36.84992935394208, kd: 1.1354993162745246}
      inter_leg: {kp: 28.054386224895325, kd: 0.2051924010498397}
      stance_knee: {kp: 39.63664719155154, kd: 1.275111453405223}
      swing_knee: {kp: 2.7524412157807614, kd: 0.09126399058654606}
      stance_ankle: {kp: 34.470155986433824, kd: 0.3678774418393875}
      swing_ankle: {kp: 6.79047032811475, kd: 0.4255206498497903}
      hip_adduction: {kp: 15.52256295849812, kd: 1.044137027093116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04466029131127745, phi_a_st: -0.18582912539684188, dphi_b: -0.039827980421094325, dphi_k_st: 0.06281430889255511, dphi_k_sw: -0.0042754367051533945, dphi_a_st: -0.01812755985460912, bias: -0.4729670332377473}
      inter_leg: {phi_t_st: -0.02351668724938348, phi_il: 0.04360098997594684, phi_k_st: 0.03851758779292089, phi_k_sw: -0.09369839450642442, phi_a_st: 0.0485337346232853, dphi_il: -0.17934347365320008, bias: 0.5119737781771128}
      stance_knee: {phi_k_st: -0.024446130957624983, dphi_k_st: 0.09640918691752233, bias: 0.05630004500615404}
      swing_knee: {phi_k_sw: 0.07692988478936516, dphi_k_sw: 0.0019558811519434357, bias: -0.08655864128945776}
      stance_ankle: {phi_b: -0.03331961560228008, phi_k_st: -0.009076603050934197, phi_a_st: 0.042003501757910774, phi_a_sw: 0.11190303153579288, dphi_t_st: -0.0646050770088075, dphi_il: -0.04374254263059348, dphi_k_st: 0.043959643504541325, dphi_a_st: 0.0031491343256629424, dphi_a_sw: 0.0020351556428317113, bias: -0.5403476279605267}
      swing_ankle: {phi_a_sw: -0.044258594818019345, dphi_a_sw: -0.11126469054062318, bias: 0.06735724256745604}
      hip_adduction: {phi_a_st: 0.14316819752678736, dphi_a_st: -0.005043922636872544, phi_roll: -0.00478552469155466, phi_yaw: -0.09628049716280199, phi_add: 0.09369259568226224, dphi_roll: 0.15449161521763552, dphi_yaw: 0.0710701644000499, dphi_add: -0.08113131745843584, bias: 0.2271662520505161}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234043872641964, inter_leg: 0.9927526862778333, stance_knee: 1.0482490076451172, swing_knee: 0.818449644354096, stance_ankle: 1.007090039585534, swing_ankle: 0.9807602117963505, hip_adduction: 1.0071617110543791}
    pd_gains:
      upper_body: {kp: 36.86968742237517, kd: 1.109877016467055}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.64489766309228, kd: 1.2823358412053023}
      swing_knee: {kp: 2.752589861957645, kd: 0.10817846707681597}
      stance_ankle: {kp: 34.48322658872257, kd: 0.37670222284071025}
      swing_ankle: {kp: 6.797184009269437, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.036957869420706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04832448804294712, phi_a_st: -0.18488704418392826, dphi_b: -0.030904312866360535, dphi_k_st: 0.05480710975528669, dphi_k_sw: -0.03358206597202704, dphi_a_st: -0.0014432738230389843, bias: -0.46239091692138623}
      inter_leg: {phi_t_st: -0.009767702966020739, phi_il: 0.009468234291167787, phi_k_st: 0.05946122862172187, phi_k_sw: -0.1661591229473901, phi_a_st: 0.06766346838148905, dphi_il: -0.19954138772231908, bias: 0.5287298426785921}
      stance_knee: {phi_k_st: -0.01358833295316498, dphi_k_st: 0.08483926635707564, bias: 0.06661375309227009}
      swing_knee: {phi_k_sw: 0.06997860869729432, dphi_k_sw: 0.06389168718418364, bias: -0.13903134134666764}
      stance_ankle: {phi_b: -0.029896521300945004, phi_k_st: 0.020717487431555083, phi_a_st: 0.041527700278119396, phi_a_sw: 0.10451548738127747, dphi_t_st: -0.05270146844278793, dphi_il: -0.01514588599549258, dphi_k_st: 0.00822161757143405, dphi_a_st: -0.005689085097863415, dphi_a_sw: -0.008181495148440503, bias: -0.5732548554639568}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.10977437065320012, bias: 0.061355162794434266}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: -0.006095310076882742, phi_roll: 0.029403430578672278, phi_yaw: -0.10533704730402466, phi_add: 0.07054538736384258, dphi_roll: 0.16584461312845056, dphi_yaw: 0.04989724227821265, dphi_add: -0.07270140947567706, bias: 0.21636630990296968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261836434627809, inter_leg: 1.001700127873087, stance_knee: 0.9880678375494054, swing_knee: 0.887250033764186, stance_ankle: 1.0174224217421328, swing_ankle: 0.9672069382703944, hip_adduction: 1.0050283644356661}
    pd_gains:
      upper_body: {kp: 36.881740282245495, kd: 1.1041735571170408}
      inter_leg: {kp: 28.06131090799441, kd: 0.1992460126888798}
      stance_knee: {kp: 39.6312983359959, kd: 1.298073179602868}
      swing_knee: {kp: 2.762039505438674, kd: 0.09755072526656207}
      stance_ankle: {kp: 34.45559949582463, kd: 0.3732151587927847}
      swing_ankle: {kp: 6.784640703376685, kd: 0.45514783978964696}
      hip_adduction: {kp: 15.523225365008326, kd: 1.056472808876023}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04949496375796849, phi_a_st: -0.19939954767303741, dphi_b: -0.03312938997418574, dphi_k_st: 0.050023549414428194, dphi_k_sw: -0.02757151436824459, dphi_a_st: -0.009825489144095092, bias: -0.47084781490565325}
      inter_leg: {phi_t_st: -0.04991751615389966, phi_il: -0.030324152739909255, phi_k_st: 0.05971121006532422, phi_k_sw: -0.18197835004017718, phi_a_st: 0.07058141352254384, dphi_il: -0.19665508264122752, bias: 0.5610079276261145}
      stance_knee: {phi_k_st: -0.012767208199624711, dphi_k_st: 0.09410268846478126, bias: 0.07436747953581133}
      swing_knee: {phi_k_sw: 0.07092141507662371, dphi_k_sw: 0.026500464748494806, bias: -0.1244281112687147}
      stance_ankle: {phi_b: -0.03190377104112978, phi_k_st: 0.013246621859605932, phi_a_st: 0.05555856954563556, phi_a_sw: 0.12054894053511625, dphi_t_st: -0.06446742191223324, dphi_il: -0.029087154900078023, dphi_k_st: 0.01186327179215417, dphi_a_st: 0.01592811121295119, dphi_a_sw: -0.005371095354552423, bias: -0.5536645857972697}
      swing_ankle: {phi_a_sw: 0.003924299230286421, dphi_a_sw: -0.10216532632483251, bias: 0.06540674684095514}
      hip_adduction: {phi_a_st: 0.1611912539226224, dphi_a_st: 0.013973763078968268, phi_roll: -0.007850101287625113, phi_yaw: -0.10855865891714586, phi_add: 0.0832506623735345, dphi_roll: 0.10679013591005991, dphi_yaw: 0.03382267583734405, dphi_add: -0.10780148797786164, bias: 0.23055209787645647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9053250288512747, inter_leg: 1.012832103983442, stance_knee: 1.0512153543385605, swing_knee: 0.8161147132207496, stance_ankle: 1.0225946851390975, swing_ankle: 0.9781963362306495, hip_adduction: 0.9607919596095169}
    pd_gains:
      upper_body: {kp: 36.87585640050851, kd: 1.1104038434404706}
      inter_leg: {kp: 28.042683248966622, kd: 0.209360328949123}
      stance_knee: {kp: 39.64578275397209, kd: 1.26992197018383}
      swing_knee: {kp: 2.7499093417436904, kd: 0.09018336779547072}
      stance_ankle: {kp: 34.46767525834551, kd: 0.40015585622732}
      swing_ankle: {kp: 6.795241919466535, kd: 0.4586167990956516}
      hip_adduction: {kp: 15.524663762581536, kd: 1.0296099381133816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038311801273386584, phi_a_st: -0.1957448154765623, dphi_b: -0.04193923997853066, dphi_k_st: 0.05813038583732925, dphi_k_sw: 0.0008225565594196767, dphi_a_st: 0.0063345781584975185, bias: -0.4624967880295413}
      inter_leg: {phi_t_st: -0.03652595055938462, phi_il: 0.05243589893494146, phi_k_st: 0.04899745387375494, phi_k_sw: -0.12442426614833733, phi_a_st: 0.06702771883779904, dphi_il: -0.19708126288813632, bias: 0.4980079728923325}
      stance_knee: {phi_k_st: -0.020941752119251953, dphi_k_st: 0.09582870259169074, bias: 0.08405742114638477}
      swing_knee: {phi_k_sw: 0.09407749909372551, dphi_k_sw: 0.04636738458657888, bias: -0.1246019347989486}
      stance_ankle: {phi_b: -0.05324466047223257, phi_k_st: 0.012865599133157256, phi_a_st: 0.04564787951356975, phi_a_sw: 0.11327779482762003, dphi_t_st: -0.05664582938608065, dphi_il: -0.03646640364843722, dphi_k_st: 0.024896342763352654, dphi_a_st: 0.015967743570912303, dphi_a_sw: -0.010062966808351535, bias: -0.5392009166245783}
      swing_ankle: {phi_a_sw: 0.013155441058080787, dphi_a_sw: -0.09483805602902981, bias: 0.06005158245778146}
      hip_adduction: {phi_a_st: 0.14655002769515993, dphi_a_st: 0.03919511531860414, phi_roll: 0.03263851959080211, phi_yaw: -0.11353723834491106, phi_add: 0.09492307556115408, dphi_roll: 0.15620096409910167, dphi_yaw: 0.05048295830575897, dphi_add: -0.07606514005607555, bias: 0.21876767426728866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9825662958649962, inter_leg: 0.9887649260314343, stance_knee: 0.9926388558775106, swing_knee: 0.814002953162797, stance_ankle: 1.0099956309709794, swing_ankle: 0.9516405014296839, hip_adduction: 0.9863234716616772}
    pd_gains:
      upper_body: {kp: 36.90805033710692, kd: 1.1307842126900538}
      inter_leg: {kp: 28.04111252975368, kd: 0.19576794090779231}
      stance_knee: {kp: 39.62595059359522, kd: 1.261302216985679}
      swing_knee: {kp: 2.768392253696914, kd: 0.08595984151827582}
      stance_ankle: {kp: 34.46977114506575, kd: 0.38113147114324764}
      swing_ankle: {kp: 6.793381064629033, kd: 0.4352657291253882}
      hip_adduction: {kp: 15.53177835295098, kd: 1.0445554656368499}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04134921698609362, phi_a_st: -0.18664835872434507, dphi_b: -0.0341764061070066, dphi_k_st: 0.07013762757735423, dphi_k_sw: -0.02633378960036399, dphi_a_st: 0.00593020167490305, bias: -0.4674712251099984}
      inter_leg: {phi_t_st: -0.04262589877330072, phi_il: -0.02551019686904763, phi_k_st: 0.06393399151957921, phi_k_sw: -0.19917799158653846, phi_a_st: 0.046596381497999086, dphi_il: -0.18877717003064753, bias: 0.5465184048645699}
      stance_knee: {phi_k_st: -0.02005302500655552, dphi_k_st: 0.08353342984421318, bias: 0.06510636461048004}
      swing_knee: {phi_k_sw: 0.09285171587625357, dphi_k_sw: 0.02688651489778599, bias: -0.11782278719113663}
      stance_ankle: {phi_b: -0.03916921472138013, phi_k_st: -0.0010574923773305274, phi_a_st: 0.04628451072607377, phi_a_sw: 0.11551361397226544, dphi_t_st: -0.07207649465138462, dphi_il: -0.04405718870528101, dphi_k_st: 0.040368637991126576, dphi_a_st: -0.0006201919016236273, dphi_a_sw: -0.006228164874838788, bias: -0.5325083026849212}
      swing_ankle: {phi_a_sw: 0.011259645686521652, dphi_a_sw: -0.11214814844978124, bias: 0.07866498866780679}
      hip_adduction: {phi_a_st: 0.13553054793751002, dphi_a_st: -0.029033773295880375, phi_roll: 0.03542702169095403, phi_yaw: -0.09559774323155835, phi_add: 0.095437634634913, dphi_roll: 0.15237095208728532, dphi_yaw: 0.064996621247103, dphi_add: -0.10404025658588457, bias: 0.22231534874057562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9245046082913418, inter_leg: 0.9923340168199635, stance_knee: 0.9812623370450287, swing_knee: 0.8267251625893717, stance_ankle: 1.0214595841580423, swing_ankle: 0.9506347789667882, hip_adduction: 0.9752265138828403}
    pd_gains:
      upper_body: {kp: 36.8727539062969, kd: 1.1108429330046083}
      inter_leg: {kp: 28.05194241188866, kd: 0.19064306007689089}
      stance_knee: {kp: 39.64127838448775, kd: 1.2898711912688527}
      swing_knee: {kp: 2.7643298399849323, kd: 0.09564051290273366}
      stance_ankle: {kp: 34.479421827391114, kd: 0.3769245017434175}
      swing_ankle: {kp: 6.805729650135617, kd: 0.45317340357058}
      hip_adduction: {kp: 15.514902275629007, kd: 1.0580677199668862}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03178657567429289, phi_a_st: -0.19106530290756532, dphi_b: -0.016792676830895085, dphi_k_st: 0.0515406454682992, dphi_k_sw: -0.019375547751747307, dphi_a_st: 0.018420493178808256, bias: -0.4702918692509987}
      inter_leg: {phi_t_st: -0.04913845668748504, phi_il: 0.052011919225003075, phi_k_st: 0.06511881575207391, phi_k_sw: -0.18804101812286222, phi_a_st: 0.0659263174014485, dphi_il: -0.17546035215142336, bias: 0.538991051712425}
      stance_knee: {phi_k_st: -0.00438670636145007, dphi_k_st: 0.09192662389310553, bias: 0.0747985321885622}
      swing_knee: {phi_k_sw: 0.09241654344392038, dphi_k_sw: 0.022921526402624334, bias: -0.11497489142578467}
      stance_ankle: {phi_b: -0.022217048249271048, phi_k_st: -0.010829831203301107, phi_a_st: 0.05327362171904954, phi_a_sw: 0.1139681584196548, dphi_t_st: -0.07399267807380917, dphi_il: -0.010990838905596621, dphi_k_st: 0.032292204549673124, dphi_a_st: -0.009603089497521589, dphi_a_sw: -0.004972208531792103, bias: -0.5617071344347235}
      swing_ankle: {phi_a_sw: 0.02285420418100842, dphi_a_sw: -0.105105595029464, bias: 0.08446829944724557}
      hip_adduction: {phi_a_st: 0.15368596645657698, dphi_a_st: 0.012600931027854385, phi_roll: 0.020649744715597867, phi_yaw: -0.10866554640123309, phi_add: 0.09923741367335627, dphi_roll: 0.11758849634879844, dphi_yaw: 0.0486070349009682, dphi_add: -0.10194543595658674, bias: 0.2317056158971479}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130793396607665, inter_leg: 1.0121252264347231, stance_knee: 1.0484421828803454, swing_knee: 0.8785403128586825, stance_ankle: 1.0396940966539774, swing_ankle: 1.00645752000981, hip_adduction: 0.9530247137041616}
    pd_gains:
      upper_body: {kp: 36.87336138732516, kd: 1.1127743712797953}
      inter_leg: {kp: 28.04165090939525, kd: 0.2025925604872648}
      stance_knee: {kp: 39.64545262660642, kd: 1.2973959580212358}
      swing_knee: {kp: 2.7629028676092435, kd: 0.09714655800041426}
      stance_ankle: {kp: 34.50550911092611, kd: 0.3979781383345463}
      swing_ankle: {kp: 6.792904520806743, kd: 0.43663456914506865}
      hip_adduction: {kp: 15.519898907496252, kd: 1.0245360095936755}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04255869344162518, phi_a_st: -0.1818620714193397, dphi_b: -0.043652650295381304, dphi_k_st: 0.057736938840142256, dphi_k_sw: 0.003063651646005831, dphi_a_st: 0.005556874610031224, bias: -0.4585679341563837}
      inter_leg: {phi_t_st: -0.033472484711580014, phi_il: 0.05008609610209218, phi_k_st: 0.0579518235194859, phi_k_sw: -0.1312567965851903, phi_a_st: 0.07041409175373123, dphi_il: -0.20408598779517123, bias: 0.48967137565661495}
      stance_knee: {phi_k_st: -0.023179163367626668, dphi_k_st: 0.0862731150529838, bias: 0.07071711075303128}
      swing_knee: {phi_k_sw: 0.09791053344728243, dphi_k_sw: 0.05107591548340591, bias: -0.13553456005114545}
      stance_ankle: {phi_b: -0.038156524653217366, phi_k_st: 0.008100193743629918, phi_a_st: 0.0546580224371148, phi_a_sw: 0.09745983474376377, dphi_t_st: -0.055453811397960684, dphi_il: -0.026095978447116953, dphi_k_st: -0.004293399151894198, dphi_a_st: 0.02146416813428803, dphi_a_sw: -0.0033742626140768764, bias: -0.5338691574060401}
      swing_ankle: {phi_a_sw: -0.03965444509692638, dphi_a_sw: -0.09738907717683123, bias: 0.06482460052104384}
      hip_adduction: {phi_a_st: 0.1427030902457788, dphi_a_st: 0.03790186327409487, phi_roll: 0.0009244108294264993, phi_yaw: -0.11181567102315633, phi_add: 0.08276066958255646, dphi_roll: 0.15357386181602667, dphi_yaw: 0.04794367251181385, dphi_add: -0.07912395578861954, bias: 0.23145448232063218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931062902363811, inter_leg: 0.9901724364730643, stance_knee: 1.0065698402838932, swing_knee: 0.8842182664996802, stance_ankle: 1.0294228566579682, swing_ankle: 0.9738171834152951, hip_adduction: 0.9939760798726439}
    pd_gains:
      upper_body: {kp: 36.86838984705781, kd: 1.1142439197850855}
      inter_leg: {kp: 28.043393369262358, kd: 0.2103656788954928}
      stance_knee: {kp: 39.63550557188134, kd: 1.278023586486031}
      swing_knee: {kp: 2.7596559648364645, kd: 0.09604010062252756}
      stance_ankle: {kp: 34.45134219880479, kd: 0.3948922562454342}
      swing_ankle: {kp: 6.779429479698751, kd: 0.43297097888522634}
      hip_adduction: {kp: 15.537803260599409, kd: 1.0620172483519073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05725730616849004, phi_a_st: -0.2026427028301763, dphi_b: -0.02352864337062197, dphi_k_st: 0.06532617431062432, dphi_k_sw: -0.01987545636757257, dphi_a_st: -0.004846094670622534, bias: -0.47795357961880375}
      inter_leg: {phi_t_st: -0.024629511877246324, phi_il: 0.02301772708841534, phi_k_st: 0.06082217110007277, phi_k_sw: -0.15301892950106097, phi_a_st: 0.06569252853573415, dphi_il: -0.20024818158151042, bias: 0.5040993926191788}
      stance_knee: {phi_k_st: 0.006546812558108476, dphi_k_st: 0.08930075020212627, bias: 0.08222111302432863}
      swing_knee: {phi_k_sw: 0.0789204240167951, dphi_k_sw: -0.0028973644144768855, bias: -0.12766828927821924}
      stance_ankle: {phi_b: -0.04645854653080189, phi_k_st: -0.010959524213761567, phi_a_st: 0.048969648402240364, phi_a_sw: 0.11068723712230137, dphi_t_st: -0.06758040335212416, dphi_il: -0.022207586487423027, dphi_k_st: 0.031158855079060944, dphi_a_st: -0.02004640886727606, dphi_a_sw: -0.013057673463249141, bias: -0.540640024019531}
      swing_ankle: {phi_a_sw: -0.04411296076232991, dphi_a_sw: -0.12405573709700309, bias: 0.04988701843527151}
      hip_adduction: {phi_a_st: 0.16965673713813098, dphi_a_st: 0.024221230658664022, phi_roll: 0.030235670049407457, phi_yaw: -0.12053861703342532, phi_add: 0.0955581966794812, dphi_roll: 0.11904856902946215, dphi_yaw: 0.06076449986799724, dphi_add: -0.08155714022216871, bias: 0.23542997977040211}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9045953780151086, inter_leg: 0.9976224025794703, stance_knee: 0.9797815578860282, swing_knee: 0.8798486681964867, stance_ankle: 1.009179190316479, swing_ankle: 0.9667280024994651, hip_adduction: 0.9939334269536562}
    pd_gains:
      upper_body: {kp: 36.84238064475008, kd: 1.1215856237189163}
      inter_leg: {kp: 28.050371604604333, kd: 0.19469420043957766}
      stance_knee: {kp: 39.618242760417814, kd: 1.2755799954071432}
      swing_knee: {kp: 2.7583232724091467, kd: 0.08945789633116656}
      stance_ankle: {kp: 34.46586856985147, kd: 0.37959718721138436}
      swing_ankle: {kp: 6.799253718899278, kd: 0.4381897363254144}
      hip_adduction: {kp: 15.530111807946826, kd: 1.0334767783260224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.027696479243147054, phi_a_st: -0.1715127552179894, dphi_b: -0.029488415846833826, dphi_k_st: 0.06893121064335753, dphi_k_sw: -0.022116261653681663, dphi_a_st: -0.007512639961136341, bias: -0.46287294160125314}
      inter_leg: {phi_t_st: -0.031976191114438404, phi_il: 0.048542103147413945, phi_k_st: 0.05302361219550575, phi_k_sw: -0.19330558329115594, phi_a_st: 0.06754953996454371, dphi_il: -0.20906788661048498, bias: 0.5426526297476686}
      stance_knee: {phi_k_st: -0.016264723334461852, dphi_k_st: 0.08349750550206911, bias: 0.09547407717149631}
      swing_knee: {phi_k_sw: 0.08386312739005247, dphi_k_sw: 0.05269457050875688, bias: -0.10896541066980522}
      stance_ankle: {phi_b: -0.059421631298935795, phi_k_st: 0.0050566726869858344, phi_a_st: 0.05343267443557733, phi_a_sw: 0.09172213311155536, dphi_t_st: -0.07345479636301094, dphi_il: -0.023099334614348557, dphi_k_st: 0.02772473614608902, dphi_a_st: 0.021722130802997536, dphi_a_sw: -0.004788608911247544, bias: -0.5397932647578786}
      swing_ankle: {phi_a_sw: -0.04893472384816023, dphi_a_sw: -0.09897671420416568, bias: 0.054483013067514637}
      hip_adduction: {phi_a_st: 0.16926499843849113, dphi_a_st: -0.024679404440003605, phi_roll: 0.006273524610255798, phi_yaw: -0.09720347863127472, phi_add: 0.09765624333544921, dphi_roll: 0.15548205521780686, dphi_yaw: 0.02735176291691488, dphi_add: -0.07337788926946108, bias: 0.2089600134111972}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9079572267608691, inter_leg: 0.9891700189810101, stance_knee: 1.008472760021505, swing_knee: 0.9071797031269606, stance_ankle: 1.0044716192841456, swing_ankle: 0.9593683359810865, hip_adduction: 0.9819033450843424}
    pd_gains:
      upper_body: {kp: 36.87246687785681, kd: 1.106393953323356}
      inter_leg: {kp: 28.064241978748033, kd: 0.20987470227339483}
      stance_knee: {kp: 39.64091057459262, kd: 1.2965064424992927}
      swing_knee: {kp: 2.754128676762491, kd: 0.09232467550472162}
      stance_ankle: {kp: 34.461022744869894, kd: 0.4468548894157338}
      swing_ankle: {kp: 6.794274906844219, kd: 0.4624419561550934}
      hip_adduction: {kp: 15.512625851719868, kd: 1.0648771942550759}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045324392016980075, phi_a_st: -0.20691783508129175, dphi_b: -0.030719264958811002, dphi_k_st: 0.05979087812721508, dphi_k_sw: -0.03799546963042983, dphi_a_st: 0.01627666837511217, bias: -0.4734115878756622}
      inter_leg: {phi_t_st: -0.03829641459254089, phi_il: 0.009658091573143828, phi_k_st: 0.06038911853102219, phi_k_sw: -0.18182015000790586, phi_a_st: 0.07667226024054934, dphi_il: -0.20126340052586825, bias: 0.5470570417723836}
      stance_knee: {phi_k_st: -0.006762141407490244, dphi_k_st: 0.10684919803386222, bias: 0.07900960952419091}
      swing_knee: {phi_k_sw: 0.08684604126820593, dphi_k_sw: 0.024309151256720115, bias: -0.1441239654248917}
      stance_ankle: {phi_b: -0.04701120727114732, phi_k_st: -0.00525637293253578, phi_a_st: 0.06921090421636181, phi_a_sw: 0.10174794386045737, dphi_t_st: -0.06031150987938178, dphi_il: -0.029701531827724358, dphi_k_st: -0.010830661130141665, dphi_a_st: 0.011606414247378002, dphi_a_sw: 0.006438492286949336, bias: -0.5267399930785389}
      swing_ankle: {phi_a_sw: 0.028189519584308705, dphi_a_sw: -0.09418843444408086, bias: 0.06831052961577538}
      hip_adduction: {phi_a_st: 0.1322550786035879, dphi_a_st: 0.008062450875904717, phi_roll: 0.02537278156369151, phi_yaw: -0.09229644173442182, phi_add: 0.09997959825593139, dphi_roll: 0.11804763150475779, dphi_yaw: 0.027271385717320455, dphi_add: -0.09611744044513565, bias: 0.22555274323306307}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9258133399023001, inter_leg: 0.9932512338237212, stance_knee: 1.0566982078522797, swing_knee: 0.8784429426148377, stance_ankle: 1.0109959863456695, swing_ankle: 0.9813824923160548, hip_adduction: 0.9501730905134791}
    pd_gains:
      upper_body: {kp: 36.91014029865492, kd: 1.1327641541152969}
      inter_leg: {kp: 28.03029087509926, kd: 0.20460226247889332}
      stance_knee: {kp: 39.618226552622524, kd: 1.2892524637012142}
      swing_knee: {kp: 2.759470481637482, kd: 0.09635818728259465}
      stance_ankle: {kp: 34.48297926958651, kd: 0.37092376956949613}
      swing_ankle: {kp: 6.775971382047973, kd: 0.455741704977314}
      hip_adduction: {kp: 15.521476201593423, kd: 1.0415137045274272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030252370924687404, phi_a_st: -0.17521970581879437, dphi_b: -0.016819386758927028, dphi_k_st: 0.060435567991095035, dphi_k_sw: -0.026845592412377616, dphi_a_st: 0.004057138204542509, bias: -0.4679123840928569}
      inter_leg: {phi_t_st: -0.040948468859484236, phi_il: -0.032072806132721524, phi_k_st: 0.0450350785037122, phi_k_sw: -0.19459911748438585, phi_a_st: 0.07160077364623096, dphi_il: -0.20793488095811763, bias: 0.552419376004076}
      stance_knee: {phi_k_st: -0.009230034270344838, dphi_k_st: 0.1005651764589465, bias: 0.06272545499342005}
      swing_knee: {phi_k_sw: 0.07428377654490076, dphi_k_sw: 0.00756542708259353, bias: -0.14081135555764535}
      stance_ankle: {phi_b: -0.04398571706750554, phi_k_st: 0.005353388637734614, phi_a_st: 0.04023811782746364, phi_a_sw: 0.12177865512205002, dphi_t_st: -0.048036270243367415, dphi_il: -0.020849475766583237, dphi_k_st: 0.04573897500967992, dphi_a_st: 0.025490616912574558, dphi_a_sw: 0.00559352697484217, bias: -0.5445643089355998}
      swing_ankle: {phi_a_sw: -0.04163467015612393, dphi_a_sw: -0.10354227140544074, bias: 0.07627612057789092}
      hip_adduction: {phi_a_st: 0.15850906327298664, dphi_a_st: 0.03357489397603344, phi_roll: 0.00031006118532957583, phi_yaw: -0.10288583783103525, phi_add: 0.09364319273418885, dphi_roll: 0.13357450054225692, dphi_yaw: 0.04098054822528497, dphi_add: -0.06341971863281393, bias: 0.2228289312679796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206191482311148, inter_leg: 0.9936528543911703, stance_knee: 1.0007554670900694, swing_knee: 0.8895502528281669, stance_ankle: 1.029256002305978, swing_ankle: 0.9793526561445667, hip_adduction: 0.9899135641521868}
    pd_gains:
      upper_body: {kp: 36.867886499694706, kd: 1.0765337880492407}
      inter_leg: {kp: 28.052004504081584, kd: 0.2083525715859215}
      stance_knee: {kp: 39.6382097909396, kd: 1.27462856058568}
      swing_knee: {kp: 2.7569255191975657, kd: 0.09667034839113404}
      stance_ankle: {kp: 34.45978432259123, kd: 0.3876797952012621}
      swing_ankle: {kp: 6.780259766438337, kd: 0.45068079229662833}
      hip_adduction: {kp: 15.539146792001214, kd: 1.0630798160791073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054125021279845247, phi_a_st: -0.1821110213485746, dphi_b: -0.02674315913237455, dphi_k_st: 0.06263192229768602, dphi_k_sw: -0.01225128909934186, dphi_a_st: -0.00047715346500241344, bias: -0.47299638770683433}
      inter_leg: {phi_t_st: -0.037140316604875406, phi_il: -0.022304597849439296, phi_k_st: 0.06839890105358137, phi_k_sw: -0.15167558715660362, phi_a_st: 0.05696836516483433, dphi_il: -0.19526353056391185, bias: 0.4966999815808137}
      stance_knee: {phi_k_st: -0.01913455718031192, dphi_k_st: 0.07821031902820211, bias: 0.08078225240253217}
      swing_knee: {phi_k_sw: 0.071309520524875, dphi_k_sw: -0.012267926189782983, bias: -0.1208680946763827}
      stance_ankle: {phi_b: -0.04873733330126718, phi_k_st: -0.00444559154910771, phi_a_st: 0.03387574246048735, phi_a_sw: 0.12783717236713463, dphi_t_st: -0.05483090568958856, dphi_il: -0.034894516887943774, dphi_k_st: 0.03136837755049396, dphi_a_st: -0.01221795300804524, dphi_a_sw: -0.024123306648195827, bias: -0.5372604117837779}
      swing_ankle: {phi_a_sw: -0.03498532188203588, dphi_a_sw: -0.09470955077622618, bias: 0.046989801284025134}
      hip_adduction: {phi_a_st: 0.16832984862946002, dphi_a_st: 0.01629520850185033, phi_roll: 0.028541520554673978, phi_yaw: -0.09801510128574122, phi_add: 0.09398809018529317, dphi_roll: 0.11965362890029844, dphi_yaw: 0.05497115351501168, dphi_add: -0.0720634909852071, bias: 0.2334888870067902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9037112835937721, inter_leg: 1.0034702047732764, stance_knee: 1.0503818827585056, swing_knee: 0.8757926798529931, stance_ankle: 1.0396968338210064, swing_ankle: 1.0026890359420517, hip_adduction: 0.9556237333196451}
    pd_gains:
      upper_body: {kp: 36.86585475980136, kd: 1.1180251136316812}
      inter_leg: {kp: 28.042870710666673, kd: 0.19504634565815346}
      stance_knee: {kp: 39.649564747028826, kd: 1.2959402859355822}
      swing_knee: {kp: 2.753733814996049, kd: 0.10684831347703051}
      stance_ankle: {kp: 34.4970346874698, kd: 0.39590261765034285}
      swing_ankle: {kp: 6.791318286108456, kd: 0.4497838948259745}
      hip_adduction: {kp: 15.524304943055503, kd: 1.033614879386404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040205527456693806, phi_a_st: -0.17936906245676962, dphi_b: -0.04620293153001154, dphi_k_st: 0.05238213963241291, dphi_k_sw: -0.0035695600978447174, dphi_a_st: 0.005979979265315977, bias: -0.4599721143842467}
      inter_leg: {phi_t_st: -0.024019814704267006, phi_il: 0.05393845821566395, phi_k_st: 0.0613709658164219, phi_k_sw: -0.13287883945114676, phi_a_st: 0.0659163411549577, dphi_il: -0.21207151880604505, bias: 0.49765899412099784}
      stance_knee: {phi_k_st: -0.02809051320292972, dphi_k_st: 0.07902508496933702, bias: 0.07699543118833202}
      swing_knee: {phi_k_sw: 0.10141449638407272, dphi_k_sw: 0.04794422604868053, bias: -0.13093004030285976}
      stance_ankle: {phi_b: -0.03618918175367154, phi_k_st: 0.008772171436811872, phi_a_st: 0.048993315407599394, phi_a_sw: 0.08546780722918507, dphi_t_st: -0.05761329122676329, dphi_il: -0.023321049865087012, dphi_k_st: -0.009269807104280197, dphi_a_st: 0.022160483829933346, dphi_a_sw: -0.008162752431291359, bias: -0.5440625220929052}
      swing_ankle: {phi_a_sw: -0.04401846208080688, dphi_a_sw: -0.10247878224022658, bias: 0.0540552235372073}
      hip_adduction: {phi_a_st: 0.13639278976023964, dphi_a_st: 0.04577175345134912, phi_roll: 0.0024103684521009196, phi_yaw: -0.10629533464518272, phi_add: 0.0827642387667349, dphi_roll: 0.14947542284561346, dphi_yaw: 0.042678422005771134, dphi_add: -0.0806754127443485, bias: 0.2186026834975709}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243647728203416, inter_leg: 0.9886442440284758, stance_knee: 0.9951132249527833, swing_knee: 0.8722599721280766, stance_ankle: 1.0202986559429525, swing_ankle: 0.9563985617649339, hip_adduction: 0.9751787883839727}
    pd_gains:
      upper_body: {kp: 36.88394988438027, kd: 1.0803007973405514}
      inter_leg: {kp: 28.04982240950023, kd: 0.21569913063555254}
      stance_knee: {kp: 39.629730693205616, kd: 1.3225952349694508}
      swing_knee: {kp: 2.757198215563328, kd: 0.08762154427742201}
      stance_ankle: {kp: 34.46063885636501, kd: 0.4393921221596398}
      swing_ankle: {kp: 6.749736444094751, kd: 0.4502753739697985}
      hip_adduction: {kp: 15.48460459371835, kd: 1.0504262947450325}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04260895257386976, phi_a_st: -0.2023208251814745, dphi_b: -0.027095263792822077, dphi_k_st: 0.06721400147605425, dphi_k_sw: -0.03514696530751748, dphi_a_st: 8.115411640793532e-05, bias: -0.46670443802326583}
      inter_leg: {phi_t_st: -0.052004320140414666, phi_il: -0.030961503880906988, phi_k_st: 0.04728989536353825, phi_k_sw: -0.1898153748606452, phi_a_st: 0.07460651109095079, dphi_il: -0.14043093192843067, bias: 0.5079359791386567}
      stance_knee: {phi_k_st: -0.026230538645936184, dphi_k_st: 0.08318008729266212, bias: 0.0919907578135574}
      swing_knee: {phi_k_sw: 0.08086996812356138, dphi_k_sw: 0.012724602055589463, bias: -0.12792700795317913}
      stance_ankle: {phi_b: -0.041074407335838586, phi_k_st: -0.011085736067395161, phi_a_st: 0.04032376383483648, phi_a_sw: 0.09472892490783989, dphi_t_st: -0.06670588675275115, dphi_il: -0.03490394916183951, dphi_k_st: 0.01151413363631788, dphi_a_st: -0.014489908250967184, dphi_a_sw: -0.01242779545333541, bias: -0.5401138415717204}
      swing_ankle: {phi_a_sw: 0.005715054225045946, dphi_a_sw: -0.09393932517704426, bias: 0.06626787904328044}
      hip_adduction: {phi_a_st: 0.15487953900710857, dphi_a_st: -0.03592363096700208, phi_roll: -0.0004684188639900045, phi_yaw: -0.11018757919283516, phi_add: 0.10076830388202787, dphi_roll: 0.11191393908009849, dphi_yaw: 0.034802630190246, dphi_add: -0.10542221529199655, bias: 0.22440574413130174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308335113003021, inter_leg: 0.9643543345884288, stance_knee: 1.0482490076451172, swing_knee: 0.818449644354096, stance_ankle: 1.0147886362061695, swing_ankle: 1.0038604449879864, hip_adduction: 0.9526912613961094}
    pd_gains:
      upper_body: {kp: 36.88121254673059, kd: 1.109877016467055}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.64489766309228, kd: 1.2898826408199342}
      swing_knee: {kp: 2.76109798554113, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.48322658872257, kd: 0.36272953117644857}
      swing_ankle: {kp: 6.757286658878347, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.0350649317702005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034425607224716805, phi_a_st: -0.18488704418392826, dphi_b: -0.020775631801925216, dphi_k_st: 0.05480710975528669, dphi_k_sw: -0.03358206597202704, dphi_a_st: 0.02012851662505428, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.031586813872470046, phi_il: 0.04398796927471219, phi_k_st: 0.05696834090824608, phi_k_sw: -0.18988017945347196, phi_a_st: 0.06766346838148905, dphi_il: -0.17490802075457337, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -0.029218055737508415, dphi_k_st: 0.08225440331799873, bias: 0.06933983918500711}
      swing_knee: {phi_k_sw: 0.0793452858972549, dphi_k_sw: 0.06389168718418364, bias: -0.13903134134666764}
      stance_ankle: {phi_b: -0.03659514349417327, phi_k_st: 0.0007452866178529954, phi_a_st: 0.052555107412271776, phi_a_sw: 0.11501625167309046, dphi_t_st: -0.05270146844278793, dphi_il: -0.03220115948205962, dphi_k_st: 0.024136385247504517, dphi_a_st: 0.0038081493633795637, dphi_a_sw: 0.008144070126711046, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: 0.00954354879825894, dphi_a_sw: -0.11173169004472208, bias: 0.04819784240639421}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.01281299037607447, phi_roll: 0.023582762289850595, phi_yaw: -0.10533704730402466, phi_add: 0.08738534219976812, dphi_roll: 0.13768012447723016, dphi_yaw: 0.05930181699919782, dphi_add: -0.08455209886654542, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238269027978766, inter_leg: 0.990354238103572, stance_knee: 0.985773811483152, swing_knee: 0.8891115540004076, stance_ankle: 1.0156654104336538, swing_ankle: 0.995888565592622, hip_adduction: 1.001220390179493}
    pd_gains:
      upper_body: {kp: 36.86471631477145, kd: 1.1582964917135639}
      inter_leg: {kp: 28.047193165358813, kd: 0.19828493537729674}
      stance_knee: {kp: 39.633951580533065, kd: 1.2932470083627885}
      swing_knee: {kp: 2.764201719498004, kd: 0.09529062179950595}
      stance_ankle: {kp: 34.45096075035512, kd: 0.3779648203370148}
      swing_ankle: {kp: 6.791699438167954, kd: 0.4527879983407358}
      hip_adduction: {kp: 15.518330210624644, kd: 1.0605236983967263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03008084012089849, phi_a_st: -0.20099718639758793, dphi_b: -0.019758555383682486, dphi_k_st: 0.051922244210320045, dphi_k_sw: -0.01593084697974926, dphi_a_st: 0.008412739971441445, bias: -0.46278071010148775}
      inter_leg: {phi_t_st: -0.037575180483099525, phi_il: 0.058509985603607144, phi_k_st: 0.05769561824084379, phi_k_sw: -0.19220835987134355, phi_a_st: 0.06754149954306618, dphi_il: -0.1850287956487696, bias: 0.543261324191204}
      stance_knee: {phi_k_st: -0.009686076315305582, dphi_k_st: 0.08826100064506158, bias: 0.07860228037555256}
      swing_knee: {phi_k_sw: 0.07369958088778188, dphi_k_sw: 0.019499276914992095, bias: -0.11124371184474263}
      stance_ankle: {phi_b: -0.02832593030347039, phi_k_st: -0.013991511953299363, phi_a_st: 0.05621050546159149, phi_a_sw: 0.12180861287608352, dphi_t_st: -0.049108995028585026, dphi_il: -0.01890131426235944, dphi_k_st: 0.04086736573793076, dphi_a_st: -0.010355503123465705, dphi_a_sw: 0.0033915335909834553, bias: -0.5459712221519618}
      swing_ankle: {phi_a_sw: 0.024444367305547884, dphi_a_sw: -0.10451266686961042, bias: 0.07334752237727672}
      hip_adduction: {phi_a_st: 0.15079320821071654, dphi_a_st: 0.019703811262505103, phi_roll: 0.004531671611252685, phi_yaw: -0.10115751684701926, phi_add: 0.0924231535958481, dphi_roll: 0.11236569856084412, dphi_yaw: 0.04330608514395261, dphi_add: -0.09752437787787151, bias: 0.23976483329371126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.012058681555743, inter_leg: 0.9884331300182371, stance_knee: 0.9773865052791673, swing_knee: 0.8213976056359646, stance_ankle: 1.0189339540384403, swing_ankle: 0.960533342499542, hip_adduction: 1.0002027069562447}
    pd_gains:
      upper_body: {kp: 36.86180885740175, kd: 1.1538201066995146}
      inter_leg: {kp: 28.052235735833026, kd: 0.21246011710119853}
      stance_knee: {kp: 39.63408916200011, kd: 1.2752395506508034}
      swing_knee: {kp: 2.7634860383463264, kd: 0.0954080474783208}
      stance_ankle: {kp: 34.46515832279058, kd: 0.37521585768766536}
      swing_ankle: {kp: 6.798157431723169, kd: 0.45247529839366457}
      hip_adduction: {kp: 15.532486598200226, kd: 1.0586723302223795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034873811914804306, phi_a_st: -0.2000893354686054, dphi_b: -0.04101475967742457, dphi_k_st: 0.06086233549648985, dphi_k_sw: -0.0025018022525442494, dphi_a_st: 0.0029792356839950587, bias: -0.4706415300900715}
      inter_leg: {phi_t_st: -0.0232361653649528, phi_il: 0.0348265071996354, phi_k_st: 0.04501948388562338, phi_k_sw: -0.10422269512121088, phi_a_st: 0.08149773541253323, dphi_il: -0.20388201438674752, bias: 0.5513400675283896}
      stance_knee: {phi_k_st: -0.010737224332417082, dphi_k_st: 0.08597418254631899, bias: 0.07323023989739157}
      swing_knee: {phi_k_sw: 0.09112555170306748, dphi_k_sw: 0.059464110562367486, bias: -0.12231386363252972}
      stance_ankle: {phi_b: -0.0411369216701577, phi_k_st: -0.012007462149527012, phi_a_st: 0.05340892276267262, phi_a_sw: 0.11615908440949659, dphi_t_st: -0.03893588962209676, dphi_il: -0.018939250177871743, dphi_k_st: 0.02957759902714511, dphi_a_st: -0.008158579668570112, dphi_a_sw: -6.338002835905385e-05, bias: -0.5305499990457675}
      swing_ankle: {phi_a_sw: -0.03898766859932375, dphi_a_sw: -0.11341465292390711, bias: 0.05936842201197754}
      hip_adduction: {phi_a_st: 0.16837348387856843, dphi_a_st: 0.004882920295610489, phi_roll: 0.02002373919927981, phi_yaw: -0.10350567792676146, phi_add: 0.10768932142565045, dphi_roll: 0.1112459360549207, dphi_yaw: 0.04318182874229108, dphi_add: -0.0898522547173833, bias: 0.22455064101369326}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9339400733435933, inter_leg: 0.9744484902128558, stance_knee: 1.0479662033098334, swing_knee: 0.8410005713026115, stance_ankle: 1.0097494826918365, swing_ankle: 0.986627611223146, hip_adduction: 1.0107365233685657}
    pd_gains:
      upper_body: {kp: 36.89396072489101, kd: 1.1240123353468603}
      inter_leg: {kp: 28.052703366215663, kd: 0.2122512512216683}
      stance_knee: {kp: 39.65316385422594, kd: 1.276001088764337}
      swing_knee: {kp: 2.7562899311498166, kd: 0.1145928382242842}
      stance_ankle: {kp: 34.462215612649814, kd: 0.3785571745144347}
      swing_ankle: {kp: 6.80875362453411, kd: 0.4354701827310195}
      hip_adduction: {kp: 15.526475012702944, kd: 1.0331580221729812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05160727097833733, phi_a_st: -0.17310962312854167, dphi_b: -0.025103161382118547, dphi_k_st: 0.049432518168957516, dphi_k_sw: -0.030322039235576838, dphi_a_st: 0.0060781527427723895, bias: -0.46307344965359243}
      inter_leg: {phi_t_st: -0.03800827827681821, phi_il: 0.0029267680708261806, phi_k_st: 0.062461186038110746, phi_k_sw: -0.167033628787254, phi_a_st: 0.07000817369084406, dphi_il: -0.16523791731424292, bias: 0.5301347259636565}
      stance_knee: {phi_k_st: 0.008240033446151325, dphi_k_st: 0.08482237130460848, bias: 0.06759635240211868}
      swing_knee: {phi_k_sw: 0.07231945183491029, dphi_k_sw: 0.026608881510962246, bias: -0.1434297930507029}
      stance_ankle: {phi_b: -0.029403529628471307, phi_k_st: 0.01466374540279567, phi_a_st: 0.040835041976274605, phi_a_sw: 0.11550976095900067, dphi_t_st: -0.06580502721121305, dphi_il: -0.011061998216408034, dphi_k_st: 0.013104366673308977, dphi_a_st: 0.006427369792383137, dphi_a_sw: -0.01712647616789042, bias: -0.5601967391652782}
      swing_ankle: {phi_a_sw: -0.004585426041664512, dphi_a_sw: -0.10659403991043305, bias: 0.05727866358215442}
      hip_adduction: {phi_a_st: 0.1545853663274341, dphi_a_st: -0.009149066081262487, phi_roll: 0.035260816166491814, phi_yaw: -0.12095597791166439, phi_add: 0.07110050059400523, dphi_roll: 0.16940211455417944, dphi_yaw: 0.058651641720671, dphi_add: -0.07193576537337418, bias: 0.21663569349437473}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253164434793448, inter_leg: 0.9873163222168879, stance_knee: 1.0597892736342973, swing_knee: 0.8381416369529638, stance_ankle: 1.0151742490007494, swing_ankle: 0.9805660373253154, hip_adduction: 0.9989375321425104}
    pd_gains:
      upper_body: {kp: 36.88191235524995, kd: 1.0695084988752388}
      inter_leg: {kp: 28.05814549227008, kd: 0.19115822631774654}
      stance_knee: {kp: 39.646261418500586, kd: 1.2747322049690755}
      swing_knee: {kp: 2.757138319673956, kd: 0.10147879858655955}
      stance_ankle: {kp: 34.474435256604174, kd: 0.4294646531894085}
      swing_ankle: {kp: 6.7981247450535855, kd: 0.4479246046209623}
      hip_adduction: {kp: 15.523322644338808, kd: 1.0572443785406431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.027532392217300507, phi_a_st: -0.18297434089852038, dphi_b: -0.039600382211014196, dphi_k_st: 0.03494154368890882, dphi_k_sw: -0.035930446742097694, dphi_a_st: 0.011878872836537855, bias: -0.4704280662679749}
      inter_leg: {phi_t_st: -0.048587842682588575, phi_il: 0.016051396807018434, phi_k_st: 0.0592709317101661, phi_k_sw: -0.18425860321265877, phi_a_st: 0.06429531028916245, dphi_il: -0.1799335804295083, bias: 0.49912482326531477}
      stance_knee: {phi_k_st: -0.0012021608806897588, dphi_k_st: 0.06098794608282824, bias: 0.0650120127127643}
      swing_knee: {phi_k_sw: 0.07409678306508102, dphi_k_sw: -0.0028026682962268494, bias: -0.124989364884179}
      stance_ankle: {phi_b: -0.041935868476519436, phi_k_st: -0.008201131055336972, phi_a_st: 0.04950000685968715, phi_a_sw: 0.12228602305153632, dphi_t_st: -0.05855481321849468, dphi_il: -0.03196792856456903, dphi_k_st: 0.012366617027327451, dphi_a_st: -0.02132785939726685, dphi_a_sw: -0.0025613646047621787, bias: -0.5382264230327397}
      swing_ankle: {phi_a_sw: -0.047999198974100744, dphi_a_sw: -0.10307542159044987, bias: 0.06819999298837295}
      hip_adduction: {phi_a_st: 0.16292194590624257, dphi_a_st: 0.02708374050404315, phi_roll: 0.03194429370363715, phi_yaw: -0.12576927479915673, phi_add: 0.10164924386059236, dphi_roll: 0.1086003216077205, dphi_yaw: 0.050932379013368584, dphi_add: -0.08174066087646162, bias: 0.20184690579249176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234043872641964, inter_leg: 0.990354238103572, stance_knee: 0.985773811483152, swing_knee: 0.8213328803166429, stance_ankle: 1.0221842161467987, swing_ankle: 0.9612505778854727, hip_adduction: 1.001220390179493}
    pd_gains:
      upper_body: {kp: 36.86471631477145, kd: 1.109877016467055}
      inter_leg: {kp: 28.05799757239138, kd: 0.19828493537729674}
      stance_knee: {kp: 39.64489766309228, kd: 1.2855363061731606}
      swing_knee: {kp: 2.757358849707487, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.47565777018773, kd: 0.37870606058263395}
      swing_ankle: {kp: 6.797184009269437, kd: 0.4488916140656769}
      hip_adduction: {kp: 15.533224014050036, kd: 1.0605236983967263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03008084012089849, phi_a_st: -0.20247283415611367, dphi_b: -0.019758555383682486, dphi_k_st: 0.051922244210320045, dphi_k_sw: -0.01593084697974926, dphi_a_st: 0.008412739971441445, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.009767702966020739, phi_il: 0.04398796927471219, phi_k_st: 0.05696834090824608, phi_k_sw: -0.18442684395295336, phi_a_st: 0.06766346838148905, dphi_il: -0.198838779174002, bias: 0.543261324191204}
      stance_knee: {phi_k_st: -0.01358833295316498, dphi_k_st: 0.08826100064506158, bias: 0.0706614881373026}
      swing_knee: {phi_k_sw: 0.08687593556440795, dphi_k_sw: 0.06389168718418364, bias: -0.12269624777395323}
      stance_ankle: {phi_b: -0.03659514349417327, phi_k_st: -0.013991511953299363, phi_a_st: 0.052555107412271776, phi_a_sw: 0.10953980679430364, dphi_t_st: -0.05270146844278793, dphi_il: -0.01890131426235944, dphi_k_st: 0.002106354229391433, dphi_a_st: -0.005689085097863415, dphi_a_sw: 0.008144070126711046, bias: -0.5298139249037368}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.10977437065320012, bias: 0.07334752237727672}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.01281299037607447, phi_roll: 0.023582762289850595, phi_yaw: -0.11181956282159031, phi_add: 0.0924231535958481, dphi_roll: 0.11236569856084412, dphi_yaw: 0.04015874121839163, dphi_add: -0.08455209886654542, bias: 0.23976483329371126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9383031285045345, inter_leg: 0.9789882378195736, stance_knee: 1.050302399896577, swing_knee: 0.8460288006277702, stance_ankle: 1.0009763598574943, swing_ankle: 0.9654325647645506, hip_adduction: 0.982803110780717}
    pd_gains:
      upper_body: {kp: 36.911307602607366, kd: 1.109538953659092}
      inter_leg: {kp: 28.057028829658066, kd: 0.20948395106155077}
      stance_knee: {kp: 39.650613229451295, kd: 1.2883742880919171}
      swing_knee: {kp: 2.7561322270645485, kd: 0.08900746137075509}
      stance_ankle: {kp: 34.47216271632052, kd: 0.38181444601441406}
      swing_ankle: {kp: 6.79893591198153, kd: 0.43683609220258146}
      hip_adduction: {kp: 15.524084150598359, kd: 1.043936284307364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03604848407046271, phi_a_st: -0.17933784243557452, dphi_b: -0.03740302103825059, dphi_k_st: 0.0440571428592413, dphi_k_sw: -0.02898063727309546, dphi_a_st: 0.00307417181295835, bias: -0.47607554638395094}
      inter_leg: {phi_t_st: -0.04355004731092153, phi_il: -0.025532326186011072, phi_k_st: 0.05799539831888751, phi_k_sw: -0.166549712163777, phi_a_st: 0.07479913865211049, dphi_il: -0.20430943187759248, bias: 0.526568577095582}
      stance_knee: {phi_k_st: -0.015637857545339758, dphi_k_st: 0.10467303547080359, bias: 0.08690761417939558}
      swing_knee: {phi_k_sw: 0.07027277886411834, dphi_k_sw: 0.014786195939765287, bias: -0.11442558657609293}
      stance_ankle: {phi_b: -0.05154217618962497, phi_k_st: 0.004164473747908252, phi_a_st: 0.054449242457885176, phi_a_sw: 0.10713866446157415, dphi_t_st: -0.07594996751503238, dphi_il: -0.023199117311109907, dphi_k_st: 0.009925620610568975, dphi_a_st: 0.01481457018325117, dphi_a_sw: -0.003369027178841769, bias: -0.5335316297800599}
      swing_ankle: {phi_a_sw: -0.015362975471062593, dphi_a_sw: -0.10467763406900858, bias: 0.05271874554622296}
      hip_adduction: {phi_a_st: 0.1601332864115053, dphi_a_st: -0.025554388952520983, phi_roll: 0.05461192987144198, phi_yaw: -0.11550817013290167, phi_add: 0.09586023853818035, dphi_roll: 0.15129924104906428, dphi_yaw: 0.044850576091196574, dphi_add: -0.06608371108966378, bias: 0.21088319245479212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199654919574353, inter_leg: 0.9829229546356186, stance_knee: 1.046035441544503, swing_knee: 0.8762993424524792, stance_ankle: 1.0136440947220076, swing_ankle: 0.9736248972600599, hip_adduction: 0.9606897773779234}
    pd_gains:
      upper_body: {kp: 36.89139762360654, kd: 1.059284218608273}
      inter_leg: {kp: 28.029398400999785, kd: 0.18986269046859103}
      stance_knee: {kp: 39.62438991817243, kd: 1.2941822979779647}
      swing_knee: {kp: 2.7493971854563326, kd: 0.10363397604487402}
      stance_ankle: {kp: 34.4683855171062, kd: 0.37868666669371753}
      swing_ankle: {kp: 6.7802766523047895, kd: 0.4499594563717921}
      hip_adduction: {kp: 15.53108823908663, kd: 1.0613493410111858}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02786095392608715, phi_a_st: -0.19745673913236897, dphi_b: -0.02110119036258273, dphi_k_st: 0.06004690515660858, dphi_k_sw: -0.03352458977136872, dphi_a_st: -0.00048161240699690576, bias: -0.4777079898228454}
      inter_leg: {phi_t_st: -0.03650617018887674, phi_il: -0.03424778725960629, phi_k_st: 0.07321153687738922, phi_k_sw: -0.18506032474464917, phi_a_st: 0.06912504409605531, dphi_il: -0.19858467474413066, bias: 0.500941881462968}
      stance_knee: {phi_k_st: -0.01067376642872727, dphi_k_st: 0.08628524910769193, bias: 0.07841818818245715}
      swing_knee: {phi_k_sw: 0.07172149881070489, dphi_k_sw: 0.008786092290334432, bias: -0.13419459484217403}
      stance_ankle: {phi_b: -0.045923504576980384, phi_k_st: 0.015897294697535053, phi_a_st: 0.06302871163653005, phi_a_sw: 0.11918142447355501, dphi_t_st: -0.048836575098176765, dphi_il: -0.03296337685116763, dphi_k_st: 0.022969569073848953, dphi_a_st: 0.021789145119465357, dphi_a_sw: -0.00941724941043515, bias: -0.5139225864359953}
      swing_ankle: {phi_a_sw: -0.046990989434202955, dphi_a_sw: -0.10523194679892674, bias: 0.06110478663290908}
      hip_adduction: {phi_a_st: 0.1541027063694272, dphi_a_st: 0.03310521536694542, phi_roll: -0.010592761777411912, phi_yaw: -0.11637759630290327, phi_add: 0.07403646600737682, dphi_roll: 0.148228124276432, dphi_yaw: 0.039063009804633314, dphi_add: -0.07240588671905313, bias: 0.22258372709896274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9349216518046913, inter_leg: 0.9850803458423131, stance_knee: 1.0486009237897351, swing_knee: 0.8427962837918412, stance_ankle: 1.007090039585534, swing_ankle: 0.9749193696160087, hip_adduction: 1.0071617110543791}
    pd_gains:
      upper_body: {kp: 36.891495945513164, kd: 1.1212881174302678}
      inter_leg: {kp: 28.03098927224886, kd: 0.19846187767913026}
      stance_knee: {kp: 39.62283438252476, kd: 1.2971256756642398}
      swing_knee: {kp: 2.757301888388355, kd: 0.10817846707681597}
      stance_ankle: {kp: 34.45873221777243, kd: 0.37670222284071025}
      swing_ankle: {kp: 6.803394002450955, kd: 0.457472924761569}
      hip_adduction: {kp: 15.522528643014324, kd: 1.0402632534496046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033434771989424523, phi_a_st: -0.1862766904006117, dphi_b: -0.03209582652080312, dphi_k_st: 0.059933960094047264, dphi_k_sw: -0.03056090744387097, dphi_a_st: 0.00016527031312847684, bias: -0.4733444260911543}
      inter_leg: {phi_t_st: -0.04605116479215846, phi_il: -0.025191842451507865, phi_k_st: 0.05946122862172187, phi_k_sw: -0.1661591229473901, phi_a_st: 0.0705101871345438, dphi_il: -0.20200768017069104, bias: 0.5287298426785921}
      stance_knee: {phi_k_st: 0.011584087686800042, dphi_k_st: 0.08483926635707564, bias: 0.06661375309227009}
      swing_knee: {phi_k_sw: 0.06997860869729432, dphi_k_sw: 0.0084861840763406, bias: -0.14092124999294783}
      stance_ankle: {phi_b: -0.029896521300945004, phi_k_st: 0.013135388058316993, phi_a_st: 0.041527700278119396, phi_a_sw: 0.12718972149967497, dphi_t_st: -0.04809583841212464, dphi_il: -0.01514588599549258, dphi_k_st: 0.00822161757143405, dphi_a_st: 0.017974070925928096, dphi_a_sw: 0.014493263409559731, bias: -0.5430947686581777}
      swing_ankle: {phi_a_sw: -0.04301805414251593, dphi_a_sw: -0.09653196615813682, bias: 0.061355162794434266}
      hip_adduction: {phi_a_st: 0.14820179724441393, dphi_a_st: -0.006095310076882742, phi_roll: -0.005382751589852108, phi_yaw: -0.11650815538171246, phi_add: 0.0991174999063541, dphi_roll: 0.1361836593711202, dphi_yaw: 0.04989724227821265, dphi_add: -0.07270140947567706, bias: 0.22705305502065956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329539611862631, inter_leg: 0.9815190157887081, stance_knee: 1.044117118877134, swing_knee: 0.842483825033881, stance_ankle: 1.0086392666317554, swing_ankle: 0.9852058378933448, hip_adduction: 1.0045829843980807}
    pd_gains:
      upper_body: {kp: 36.88783511701199, kd: 1.1209032557576972}
      inter_leg: {kp: 28.059738252478, kd: 0.20778328643630667}
      stance_knee: {kp: 39.655064482601794, kd: 1.2885027333366237}
      swing_knee: {kp: 2.7570567292994976, kd: 0.10587454619989377}
      stance_ankle: {kp: 34.4510606524981, kd: 0.3832390808111484}
      swing_ankle: {kp: 6.800791754549183, kd: 0.4284050999292746}
      hip_adduction: {kp: 15.524669488412473, kd: 1.0472356401885674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03773368556743197, phi_a_st: -0.16994431268142884, dphi_b: -0.0440464501070591, dphi_k_st: 0.045592353108655045, dphi_k_sw: -0.028375603653496617, dphi_a_st: -0.009814617097307814, bias: -0.45596233195411656}
      inter_leg: {phi_t_st: -0.05252948455386154, phi_il: 0.01169585907629771, phi_k_st: 0.060758205484025614, phi_k_sw: -0.1720718985573751, phi_a_st: 0.07616785961030056, dphi_il: -0.16793313278329633, bias: 0.5184786973721934}
      stance_knee: {phi_k_st: 0.013389828365162839, dphi_k_st: 0.07915318133566299, bias: 0.06632592771304807}
      swing_knee: {phi_k_sw: 0.0706715001826574, dphi_k_sw: 0.027394255956404292, bias: -0.14668768405133253}
      stance_ankle: {phi_b: -0.025535609792418416, phi_k_st: 0.021105888105168287, phi_a_st: 0.040236080405176546, phi_a_sw: 0.10698592266996408, dphi_t_st: -0.06901738194161568, dphi_il: -0.013007631080639338, dphi_k_st: 0.005685159263539573, dphi_a_st: 0.005077392203677856, dphi_a_sw: -0.00896808417766535, bias: -0.5749576422882973}
      swing_ankle: {phi_a_sw: -0.010521318237673978, dphi_a_sw: -0.09778188414712227, bias: 0.057667495014679555}
      hip_adduction: {phi_a_st: 0.14780764920804257, dphi_a_st: -0.006369856778289262, phi_roll: 0.029589777962342193, phi_yaw: -0.12015415048385808, phi_add: 0.0668461898948129, dphi_roll: 0.16720544091049006, dphi_yaw: 0.05729266105299712, dphi_add: -0.06525790978764998, bias: 0.21274978434221267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9848466760539633, inter_leg: 0.9931069183290079, stance_knee: 1.0513292186111336, swing_knee: 0.8369165856268652, stance_ankle: 1.0105094137479889, swing_ankle: 0.9723036870997119, hip_adduction: 1.0118730161058682}
    pd_gains:
      upper_body: {kp: 36.90341141738048, kd: 1.1385879398220817}
      inter_leg: {kp: 28.064047267979863, kd: 0.21268865292745515}
      stance_knee: {kp: 39.631887803539456, kd: 1.2695762273143507}
      swing_knee: {kp: 2.7548319959739147, kd: 0.08898111749977647}
      stance_ankle: {kp: 34.49166012362845, kd: 0.3813967005048339}
      swing_ankle: {kp: 6.801607629649388, kd: 0.4438733503504495}
      hip_adduction: {kp: 15.524445776862361, kd: 1.0414269311948519}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04176143269943547, phi_a_st: -0.16771279018738056, dphi_b: -0.030756549857379023, dphi_k_st: 0.0695027342927882, dphi_k_sw: -0.02498480579834635, dphi_a_st: -0.003073994603162898, bias: -0.47670698684964724}
      inter_leg: {phi_t_st: -0.02520615784198269, phi_il: -0.019984578834372855, phi_k_st: 0.05951055396788278, phi_k_sw: -0.17579634792105003, phi_a_st: 0.04413427837952561, dphi_il: -0.18071934447931168, bias: 0.5369165781387613}
      stance_knee: {phi_k_st: 0.0028123544134381626, dphi_k_st: 0.08957802450713541, bias: 0.06621657138385187}
      swing_knee: {phi_k_sw: 0.07187138218694243, dphi_k_sw: 0.0037759866264657363, bias: -0.13766459365602163}
      stance_ankle: {phi_b: -0.04098008297517132, phi_k_st: 0.0052734241050762486, phi_a_st: 0.03552752412576542, phi_a_sw: 0.09793760944422363, dphi_t_st: -0.08280079864169829, dphi_il: -0.03873037653569739, dphi_k_st: 0.00029348204850092557, dphi_a_st: 0.016642469490409303, dphi_a_sw: 0.0024154419855503253, bias: -0.532096383163347}
      swing_ankle: {phi_a_sw: -0.01047924998532185, dphi_a_sw: -0.0947062586617258, bias: 0.0748459537732674}
      hip_adduction: {phi_a_st: 0.15065625906419328, dphi_a_st: -0.0056778815660399745, phi_roll: 0.04587339808335033, phi_yaw: -0.10914682429074297, phi_add: 0.09658257702202942, dphi_roll: 0.15032468281806086, dphi_yaw: 0.06662132614907187, dphi_add: -0.06377309697032751, bias: 0.2080514765218164}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9258884303886168, inter_leg: 0.9911530332154268, stance_knee: 1.0496771718022284, swing_knee: 0.8784346165043764, stance_ankle: 1.0101442358217771, swing_ankle: 0.9749193696160087, hip_adduction: 0.9489364244868118}
    pd_gains:
      upper_body: {kp: 36.889184821757496, kd: 1.0753744624003532}
      inter_leg: {kp: 28.03098927224886, kd: 0.19346764354104287}
      stance_knee: {kp: 39.628448448257664, kd: 1.2845120515045136}
      swing_knee: {kp: 2.759654962454455, kd: 0.09320478598395598}
      stance_ankle: {kp: 34.460775551988675, kd: 0.3708490540933201}
      swing_ankle: {kp: 6.756060877384359, kd: 0.457472924761569}
      hip_adduction: {kp: 15.533640646259755, kd: 1.054169982896825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044591839534260914, phi_a_st: -0.19913822487318172, dphi_b: -0.023484326638123113, dphi_k_st: 0.059933960094047264, dphi_k_sw: -0.03787963481869332, dphi_a_st: 0.02634187290306558, bias: -0.46786801832023467}
      inter_leg: {phi_t_st: -0.0365503648122797, phi_il: -0.027306004746800224, phi_k_st: 0.05228317139524797, phi_k_sw: -0.19579070575227403, phi_a_st: 0.07518043051362404, dphi_il: -0.1780199355934302, bias: 0.5549847920183917}
      stance_knee: {phi_k_st: -0.006370821290335515, dphi_k_st: 0.08127735295560454, bias: 0.07084241658210365}
      swing_knee: {phi_k_sw: 0.07586168146463654, dphi_k_sw: 0.0084861840763406, bias: -0.12611184622226937}
      stance_ankle: {phi_b: -0.046182064770271154, phi_k_st: 0.018338879634616556, phi_a_st: 0.05087939464358944, phi_a_sw: 0.12718972149967497, dphi_t_st: -0.04809583841212464, dphi_il: -0.022158370799016898, dphi_k_st: 0.02859198819651621, dphi_a_st: 0.017974070925928096, dphi_a_sw: -0.009067185784684335, bias: -0.5201479208621558}
      swing_ankle: {phi_a_sw: -0.04301805414251593, dphi_a_sw: -0.11489702786785597, bias: 0.06758952769779578}
      hip_adduction: {phi_a_st: 0.1565165509253793, dphi_a_st: 0.032914350406223876, phi_roll: 0.022943815279458827, phi_yaw: -0.10255315984012216, phi_add: 0.0991174999063541, dphi_roll: 0.1361836593711202, dphi_yaw: 0.06503095095569983, dphi_add: -0.06510812557817744, bias: 0.23551942656477348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308335113003021, inter_leg: 0.9927526862778333, stance_knee: 1.0482490076451172, swing_knee: 0.8826029919550709, stance_ankle: 1.0147886362061695, swing_ankle: 1.0038604449879864, hip_adduction: 0.9788598189360853}
    pd_gains:
      upper_body: {kp: 36.88121254673059, kd: 1.0666527316970664}
      inter_leg: {kp: 28.05799757239138, kd: 0.1961570261806715}
      stance_knee: {kp: 39.64186886773411, kd: 1.2973776230779461}
      swing_knee: {kp: 2.757358849707487, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.46843140929732, kd: 0.37870606058263395}
      swing_ankle: {kp: 6.797184009269437, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.540738540248187, kd: 1.0350649317702005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040525850866960866, phi_a_st: -0.18488704418392826, dphi_b: -0.020775631801925216, dphi_k_st: 0.057991919218843294, dphi_k_sw: -0.03987018059425923, dphi_a_st: 0.02012851662505428, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.009767702966020739, phi_il: 0.04398796927471219, phi_k_st: 0.08039361980625317, phi_k_sw: -0.18988017945347196, phi_a_st: 0.07389730411938134, dphi_il: -0.17490802075457337, bias: 0.5386351471740108}
      stance_knee: {phi_k_st: -0.01358833295316498, dphi_k_st: 0.09236489655786238, bias: 0.06933983918500711}
      swing_knee: {phi_k_sw: 0.08687593556440795, dphi_k_sw: 0.06389168718418364, bias: -0.12188716574031563}
      stance_ankle: {phi_b: -0.041602564429205416, phi_k_st: 0.01616061053435975, phi_a_st: 0.03104666859973759, phi_a_sw: 0.08480616962867349, dphi_t_st: -0.05873653293307983, dphi_il: -0.02010349848469629, dphi_k_st: 0.03933440997334749, dphi_a_st: 0.0038081493633795637, dphi_a_sw: -0.0041836209712840244, bias: -0.5223810602161522}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.11173169004472208, bias: 0.04819784240639421}
      hip_adduction: {phi_a_st: 0.17010142417590812, dphi_a_st: 0.01281299037607447, phi_roll: 0.023582762289850595, phi_yaw: -0.10531724746848511, phi_add: 0.08738534219976812, dphi_roll: 0.14033159215344404, dphi_yaw: 0.05930181699919782, dphi_add: -0.0771953907514715, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246091403968157, inter_leg: 0.9890881388921896, stance_knee: 1.0464792606671398, swing_knee: 0.8829477155509041, stance_ankle: 1.0246586989982134, swing_ankle: 0.9799108969886767, hip_adduction: 0.9768339902172012}
    pd_gains:
      upper_body: {kp: 36.89449022689885, kd: 1.1271657830153285}
      inter_leg: {kp: 28.048663275861948, kd: 0.21133251561154998}
      stance_knee: {kp: 39.65162068059794, kd: 1.273911523611784}
      swing_knee: {kp: 2.7651983804638984, kd: 0.11134607306290173}
      stance_ankle: {kp: 34.44558058992056, kd: 0.369614833867916}
      swing_ankle: {kp: 6.812436038257762, kd: 0.45113956329088106}
      hip_adduction: {kp: 15.519646793364988, kd: 1.0406071477283483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04495232150213945, phi_a_st: -0.20289477648065207, dphi_b: -0.03479439811822832, dphi_k_st: 0.05178851347548484, dphi_k_sw: -0.0318756990320984, dphi_a_st: -0.0007430723921891808, bias: -0.4538852796522375}
      inter_leg: {phi_t_st: -0.04082170261597562, phi_il: 0.055534733817432715, phi_k_st: 0.06510994296389429, phi_k_sw: -0.17372595009514216, phi_a_st: 0.07375781179221673, dphi_il: -0.16353975998113407, bias: 0.5213676282087489}
      stance_knee: {phi_k_st: 0.005241032030264452, dphi_k_st: 0.08750145782460783, bias: 0.07520527991033106}
      swing_knee: {phi_k_sw: 0.07636835340366854, dphi_k_sw: 0.006377126149865617, bias: -0.14455390271150026}
      stance_ankle: {phi_b: -0.028292836463031663, phi_k_st: 0.013439159074978816, phi_a_st: 0.05351401179352734, phi_a_sw: 0.12384793811628325, dphi_t_st: -0.05363677316156579, dphi_il: -0.0238498400454569, dphi_k_st: 0.03258980996769907, dphi_a_st: 0.02188733313577513, dphi_a_sw: -0.004509806230426173, bias: -0.5465018676706198}
      swing_ankle: {phi_a_sw: -0.009133564769845403, dphi_a_sw: -0.09217882292482679, bias: 0.06465854775841455}
      hip_adduction: {phi_a_st: 0.14926598748337697, dphi_a_st: 0.02399600347830027, phi_roll: 0.030716473964940153, phi_yaw: -0.09894220922020208, phi_add: 0.07045791637431546, dphi_roll: 0.11465974064434173, dphi_yaw: 0.04828510136251767, dphi_add: -0.07781127384832065, bias: 0.22162930785507226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.929604963457324, inter_leg: 0.9801104027455416, stance_knee: 0.985773811483152, swing_knee: 0.8213328803166429, stance_ankle: 1.0221842161467987, swing_ankle: 0.9612505778854727, hip_adduction: 0.9615893794503988}
    pd_gains:
      upper_body: {kp: 36.881687472478006, kd: 1.074623316452837}
      inter_leg: {kp: 28.06560603303598, kd: 0.2047157152366753}
      stance_knee: {kp: 39.633951580533065, kd: 1.2855363061731606}
      swing_knee: {kp: 2.759314039263924, kd: 0.09471205089574496}
      stance_ankle: {kp: 34.46184904727072, kd: 0.38755990803194046}
      swing_ankle: {kp: 6.79034393925316, kd: 0.4488916140656769}
      hip_adduction: {kp: 15.539828193659982, kd: 1.0605236983967263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03008084012089849, phi_a_st: -0.20247283415611367, dphi_b: -0.019758555383682486, dphi_k_st: 0.05757471931369234, dphi_k_sw: -0.02231346877302972, dphi_a_st: 0.010022050009048964, bias: -0.4705508784984414}
      inter_leg: {phi_t_st: -0.03563708080007349, phi_il: -0.021487251135702375, phi_k_st: 0.05769561824084379, phi_k_sw: -0.19221957785403102, phi_a_st: 0.08085662926654434, dphi_il: -0.2018838983931781, bias: 0.5357053305369506}
      stance_knee: {phi_k_st: -0.013010704125427925, dphi_k_st: 0.10437031599914393, bias: 0.08237554747714151}
      swing_knee: {phi_k_sw: 0.08930650984530626, dphi_k_sw: 0.019499276914992095, bias: -0.12269624777395323}
      stance_ankle: {phi_b: -0.03896344849954511, phi_k_st: 0.013175632403837532, phi_a_st: 0.0549995282249311, phi_a_sw: 0.11337500304066213, dphi_t_st: -0.05309980284629213, dphi_il: -0.029815824412693547, dphi_k_st: 0.002106354229391433, dphi_a_st: -0.010355503123465705, dphi_a_sw: -0.007108218137023548, bias: -0.5370873138192447}
      swing_ankle: {phi_a_sw: 0.013517113031493083, dphi_a_sw: -0.10190866904963602, bias: 0.07334752237727672}
      hip_adduction: {phi_a_st: 0.15053365976970148, dphi_a_st: 0.015859690675783335, phi_roll: 0.019488248757774752, phi_yaw: -0.11181956282159031, phi_add: 0.08890152927399925, dphi_roll: 0.11236569856084412, dphi_yaw: 0.04015874121839163, dphi_add: -0.09752437787787151, bias: 0.23976483329371126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9173976311596159, inter_leg: 0.9867343751597445, stance_knee: 1.0515489629592656, swing_knee: 0.8342925556664972, stance_ankle: 1.0466185081362167, swing_ankle: 0.9746912998029476, hip_adduction: 0.9476633956827633}
    pd_gains:
      upper_body: {kp: 36.91229355155884, kd: 1.1296596883028427}
      inter_leg: {kp: 28.02254503416173, kd: 0.1950582241189157}
      stance_knee: {kp: 39.64863759813184, kd: 1.2465204050744436}
      swing_knee: {kp: 2.7594063997724776, kd: 0.09420600784818993}
      stance_ankle: {kp: 34.485449571116355, kd: 0.3702305513975431}
      swing_ankle: {kp: 6.775882128871082, kd: 0.42952619502767825}
      hip_adduction: {kp: 15.523195829194915, kd: 1.0474602392073873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03237484503311474, phi_a_st: -0.17693055582641087, dphi_b: -0.022501510462991398, dphi_k_st: 0.06632376797233608, dphi_k_sw: -0.026131406964723106, dphi_a_st: -0.016784683829645142, bias: -0.47361706398376413}
      inter_leg: {phi_t_st: -0.035774955408140074, phi_il: -0.03450410114182561, phi_k_st: 0.032967054712032894, phi_k_sw: -0.09156541620186323, phi_a_st: 0.08608635727011998, dphi_il: -0.1810255190562817, bias: 0.5615730511380274}
      stance_knee: {phi_k_st: -0.03472804786832539, dphi_k_st: 0.0999329489732463, bias: 0.07482228813452879}
      swing_knee: {phi_k_sw: 0.09676841903224527, dphi_k_sw: 0.00828725508700906, bias: -0.14092376149055422}
      stance_ankle: {phi_b: -0.03418126663397866, phi_k_st: -0.008237619117391836, phi_a_st: 0.04978832466450816, phi_a_sw: 0.12051835829820177, dphi_t_st: -0.0495322906422367, dphi_il: -0.015248100225063007, dphi_k_st: -0.0060966627772326715, dphi_a_st: 0.012554543142878379, dphi_a_sw: 0.01814528528094535, bias: -0.542994148648144}
      swing_ankle: {phi_a_sw: -0.04330298625066406, dphi_a_sw: -0.11145996460690949, bias: 0.07124981958579707}
      hip_adduction: {phi_a_st: 0.15586009670664663, dphi_a_st: 0.00028089277709115925, phi_roll: -0.015198047311734597, phi_yaw: -0.11804370011119361, phi_add: 0.08376893948319945, dphi_roll: 0.11730171598214559, dphi_yaw: 0.036950145379373335, dphi_add: -0.07449470246515799, bias: 0.22583552726137565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205302649754911, inter_leg: 0.9906783647942576, stance_knee: 1.0436306165893778, swing_knee: 0.8791046824283466, stance_ankle: 1.01625340581298, swing_ankle: 0.9524103487754756, hip_adduction: 1.0075354939293062}
    pd_gains:
      upper_body: {kp: 36.870736265097825, kd: 1.1117666338318657}
      inter_leg: {kp: 28.04306433577739, kd: 0.17917757663175038}
      stance_knee: {kp: 39.651861051013356, kd: 1.2950765888655504}
      swing_knee: {kp: 2.7677377451894043, kd: 0.09343194742477393}
      stance_ankle: {kp: 34.47151295356083, kd: 0.3851095965933586}
      swing_ankle: {kp: 6.790717888920375, kd: 0.461033781076845}
      hip_adduction: {kp: 15.519004708506875, kd: 1.0516162900476154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0321339127569631, phi_a_st: -0.17952954935035434, dphi_b: -0.03384972698797529, dphi_k_st: 0.07060441078100992, dphi_k_sw: -0.01924502066782569, dphi_a_st: 0.0121234495016855, bias: -0.4651658240575903}
      inter_leg: {phi_t_st: -0.05254558957302519, phi_il: 0.015701709723606717, phi_k_st: 0.06002644824088717, phi_k_sw: -0.1778146786017102, phi_a_st: 0.06818052016717506, dphi_il: -0.1815967014712001, bias: 0.5242240833434415}
      stance_knee: {phi_k_st: 0.004970112314704354, dphi_k_st: 0.08706047058500961, bias: 0.05324521093719494}
      swing_knee: {phi_k_sw: 0.07393155335667245, dphi_k_sw: 0.022537102679580905, bias: -0.12738677670094342}
      stance_ankle: {phi_b: -0.02423346198727662, phi_k_st: 0.0013978522299711942, phi_a_st: 0.0553514938037397, phi_a_sw: 0.14649100241063728, dphi_t_st: -0.0526397515073789, dphi_il: -0.018453443883997122, dphi_k_st: 0.040982143592592966, dphi_a_st: 0.02235987992474518, dphi_a_sw: -0.0065133942551113076, bias: -0.5571725187892391}
      swing_ankle: {phi_a_sw: -0.04494786752472793, dphi_a_sw: -0.1203400096538455, bias: 0.07186267800473416}
      hip_adduction: {phi_a_st: 0.157170420069697, dphi_a_st: 0.011692947697145174, phi_roll: 0.002022695569322359, phi_yaw: -0.11974689987252958, phi_add: 0.07249108812341097, dphi_roll: 0.11700087007744225, dphi_yaw: 0.04519114796218146, dphi_add: -0.08424980467590827, bias: 0.204857692656247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9175863719851556, inter_leg: 0.9960069684738151, stance_knee: 1.0092450946517388, swing_knee: 0.8908788558752458, stance_ankle: 1.0040333782716067, swing_ankle: 0.966715527134261, hip_adduction: 0.9722663936278269}
    pd_gains:
      upper_body: {kp: 36.89202932936881, kd: 1.1136586850883343}
      inter_leg: {kp: 28.05159006188077, kd: 0.2089619226443676}
      stance_knee: {kp: 39.64533651175683, kd: 1.301705263541232}
      swing_knee: {kp: 2.7521103272929954, kd: 0.09450956945285975}
      stance_ankle: {kp: 34.4606185283421, kd: 0.44838458751140015}
      swing_ankle: {kp: 6.789246581608813, kd: 0.4498236563200794}
      hip_adduction: {kp: 15.509594088604215, kd: 1.0558595100777226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038562714577191404, phi_a_st: -0.20257048078302176, dphi_b: -0.024829809323688976, dphi_k_st: 0.05647166175852569, dphi_k_sw: -0.029733717152813952, dphi_a_st: 0.01000296093924153, bias: -0.49042771069519114}
      inter_leg: {phi_t_st: -0.03840171517541469, phi_il: 0.009432737548752023, phi_k_st: 0.060604523263629445, phi_k_sw: -0.19197998946505704, phi_a_st: 0.07666850885587473, dphi_il: -0.20643290124467084, bias: 0.5523427288088063}
      stance_knee: {phi_k_st: -0.01010707195805203, dphi_k_st: 0.09894075192513853, bias: 0.07858646409694697}
      swing_knee: {phi_k_sw: 0.08264801289697798, dphi_k_sw: 0.02296928723580332, bias: -0.14779653089562328}
      stance_ankle: {phi_b: -0.0395410851768099, phi_k_st: -0.004890035082435395, phi_a_st: 0.06289873974363558, phi_a_sw: 0.10069029442693837, dphi_t_st: -0.06270492055689511, dphi_il: -0.03899797301665552, dphi_k_st: -0.0008322129287166424, dphi_a_st: 0.010057794930256228, dphi_a_sw: 0.008281877433455518, bias: -0.5329504425083276}
      swing_ankle: {phi_a_sw: 0.0284128328325452, dphi_a_sw: -0.08755418054621056, bias: 0.07160548440330533}
      hip_adduction: {phi_a_st: 0.13601560033464374, dphi_a_st: 0.016641730045047536, phi_roll: 0.03166483209248173, phi_yaw: -0.09131002345424119, phi_add: 0.10131191331902478, dphi_roll: 0.11969063605797205, dphi_yaw: 0.032492037222823796, dphi_add: -0.09577989756540542, bias: 0.21283784396198582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328007665283068, inter_leg: 0.9879682017726024, stance_knee: 1.0129791432181359, swing_knee: 0.8977682999127993, stance_ankle: 1.0235744110456384, swing_ankle: 0.975183535448274, hip_adduction: 0.9932784562649289}
    pd_gains:
      upper_body: {kp: 36.869740880375836, kd: 1.117066949615787}
      inter_leg: {kp: 28.044224838991454, kd: 0.20319119641548467}
      stance_knee: {kp: 39.63262539740887, kd: 1.2788798827246333}
      swing_knee: {kp: 2.761008410471267, kd: 0.08673995884480015}
      stance_ankle: {kp: 34.46144075396939, kd: 0.37474329236621695}
      swing_ankle: {kp: 6.791587831770716, kd: 0.4258173010941437}
      hip_adduction: {kp: 15.54402267423935, kd: 1.0530377859220132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05202937157691757, phi_a_st: -0.20148126257751098, dphi_b: -0.02679346621870778, dphi_k_st: 0.07764210352307194, dphi_k_sw: -0.013888089648710543, dphi_a_st: 0.00018041180704473584, bias: -0.4757819360233073}
      inter_leg: {phi_t_st: -0.03977205251801813, phi_il: 0.02529402935117305, phi_k_st: 0.06523333575907958, phi_k_sw: -0.15300585519838397, phi_a_st: 0.05646283435898141, dphi_il: -0.2021184366266362, bias: 0.4939998744733044}
      stance_knee: {phi_k_st: -0.005975016247840986, dphi_k_st: 0.08795701100654453, bias: 0.07582851326286016}
      swing_knee: {phi_k_sw: 0.08167881373241526, dphi_k_sw: -0.010488148460819677, bias: -0.12232602148710413}
      stance_ankle: {phi_b: -0.050053086243851554, phi_k_st: -0.014387439148909538, phi_a_st: 0.05153834457412869, phi_a_sw: 0.1025251659947238, dphi_t_st: -0.06322007402333908, dphi_il: -0.023510142326008364, dphi_k_st: 0.027829883586223413, dphi_a_st: -0.013976886705609273, dphi_a_sw: -0.015550927599411714, bias: -0.5542007842172285}
      swing_ankle: {phi_a_sw: -0.04031798449422233, dphi_a_sw: -0.12245793223504424, bias: 0.04376577091900233}
      hip_adduction: {phi_a_st: 0.16406842570931274, dphi_a_st: 0.01765506187567057, phi_roll: 0.030524481184557705, phi_yaw: -0.11371205416747271, phi_add: 0.10119270032785507, dphi_roll: 0.10980111977353406, dphi_yaw: 0.06013751510999793, dphi_add: -0.08440784983766828, bias: 0.23627015325184186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188771852322494, inter_leg: 0.9903207055861162, stance_knee: 1.0567679516545339, swing_knee: 0.8157364720518784, stance_ankle: 1.004667405401697, swing_ankle: 0.9495566608642463, hip_adduction: 0.9508357880075726}
    pd_gains:
      upper_body: {kp: 36.90255468304814, kd: 1.126130737929239}
      inter_leg: {kp: 28.03546868419156, kd: 0.2032315453320961}
      stance_knee: {kp: 39.62834940849597, kd: 1.3061137843251334}
      swing_knee: {kp: 2.7598312255442834, kd: 0.08655548694292736}
      stance_ankle: {kp: 34.494228914752554, kd: 0.37035759509174687}
      swing_ankle: {kp: 6.78730694810339, kd: 0.45970181498920737}
      hip_adduction: {kp: 15.538555724636915, kd: 1.0579961922615608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036746717139341155, phi_a_st: -0.17958651002083115, dphi_b: -0.026577502738287205, dphi_k_st: 0.0631576724294694, dphi_k_sw: -0.019512975796949467, dphi_a_st: 0.009119186085856469, bias: -0.46796365645119803}
      inter_leg: {phi_t_st: -0.05057252737116401, phi_il: 0.05998351235624828, phi_k_st: 0.0455582390520705, phi_k_sw: -0.18460600645718495, phi_a_st: 0.05603388951006652, dphi_il: -0.20591652578309355, bias: 0.5566014110932747}
      stance_knee: {phi_k_st: -0.009360963419333113, dphi_k_st: 0.09391139471679855, bias: 0.07149233886228613}
      swing_knee: {phi_k_sw: 0.09406958775231951, dphi_k_sw: 0.03201158763689233, bias: -0.124986582149965}
      stance_ankle: {phi_b: -0.04377735294661643, phi_k_st: 0.008205107441010146, phi_a_st: 0.05531273404295598, phi_a_sw: 0.13004612887118555, dphi_t_st: -0.07196280725985495, dphi_il: -0.018014171410869258, dphi_k_st: 0.015525388054333338, dphi_a_st: 0.025385748355473664, dphi_a_sw: 0.008523788366933242, bias: -0.5446443602934222}
      swing_ankle: {phi_a_sw: -0.040210260020356714, dphi_a_sw: -0.09937827067654026, bias: 0.05449171864218073}
      hip_adduction: {phi_a_st: 0.14876515454748732, dphi_a_st: 0.03146929491283425, phi_roll: -0.006503825718029252, phi_yaw: -0.09928553065703397, phi_add: 0.08565879626347783, dphi_roll: 0.11635781252427928, dphi_yaw: 0.04022123202670571, dphi_add: -0.06846621965115277, bias: 0.22197182344457378}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0106438524964962, inter_leg: 0.9868770645481999, stance_knee: 1.0035019479631397, swing_knee: 0.8378619319832223, stance_ankle: 1.0429405681440809, swing_ankle: 0.9734404511504954, hip_adduction: 1.0260191416729805}
    pd_gains:
      upper_body: {kp: 36.889080943332274, kd: 1.0700636988299028}
      inter_leg: {kp: 28.052467660111326, kd: 0.2106318118278258}
      stance_knee: {kp: 39.63996928764797, kd: 1.2954940030485345}
      swing_knee: {kp: 2.766506403243685, kd: 0.11434488592469286}
      stance_ankle: {kp: 34.4793229140882, kd: 0.37427095955397194}
      swing_ankle: {kp: 6.787778763951224, kd: 0.4274864522703731}
      hip_adduction: {kp: 15.525791964551866, kd: 1.048912445315478}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03763116039940616, phi_a_st: -0.20601623713883213, dphi_b: -0.031652597954727205, dphi_k_st: 0.06191968798095257, dphi_k_sw: -0.03376057744339646, dphi_a_st: -0.010562765364899772, bias: -0.46467260475254313}
      inter_leg: {phi_t_st: -0.021717866979086835, phi_il: 0.04052945942236627, phi_k_st: 0.047116666464993344, phi_k_sw: -0.10369810541847269, phi_a_st: 0.03219323962049074, dphi_il: -0.19532137343020914, bias: 0.5349544425528857}
      stance_knee: {phi_k_st: -0.023570060145971385, dphi_k_st: 0.09371568784274273, bias: 0.05856878404724351}
      swing_knee: {phi_k_sw: 0.08735289992025888, dphi_k_sw: 0.012119840890048597, bias: -0.12381252600135433}
      stance_ankle: {phi_b: -0.03903576059890973, phi_k_st: -0.0006438808857679775, phi_a_st: 0.04789976518535751, phi_a_sw: 0.11915332008163734, dphi_t_st: -0.054147142696108895, dphi_il: -0.009518806701057377, dphi_k_st: 0.02013733978250354, dphi_a_st: -0.015946616524802334, dphi_a_sw: -0.000577926660093102, bias: -0.533879450648897}
      swing_ankle: {phi_a_sw: 0.015006905862915464, dphi_a_sw: -0.10520454386656744, bias: 0.052678739046751494}
      hip_adduction: {phi_a_st: 0.14579840239651148, dphi_a_st: 0.017628630095011342, phi_roll: 0.021972954612754607, phi_yaw: -0.12348555469233567, phi_add: 0.1038302955347615, dphi_roll: 0.14504054378074271, dphi_yaw: 0.05520499807117931, dphi_add: -0.0832347015994357, bias: 0.21608895482124693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919343236919766, inter_leg: 0.9919955971456794, stance_knee: 1.046705457248442, swing_knee: 0.8544372490558703, stance_ankle: 1.041846533828326, swing_ankle: 0.9723530202118019, hip_adduction: 1.021815599078078}
    pd_gains:
      upper_body: {kp: 36.85213824139947, kd: 1.1277003268480903}
      inter_leg: {kp: 28.062916576313075, kd: 0.20260322486371055}
      stance_knee: {kp: 39.653883855073666, kd: 1.25100310120658}
      swing_knee: {kp: 2.7571000689867917, kd: 0.12657983594611633}
      stance_ankle: {kp: 34.48619747055305, kd: 0.36433438191090667}
      swing_ankle: {kp: 6.79386109446992, kd: 0.44017178530138906}
      hip_adduction: {kp: 15.522933108841078, kd: 1.047408203639668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04350771230803552, phi_a_st: -0.17807370712042947, dphi_b: -0.045705244940430954, dphi_k_st: 0.06370246693618603, dphi_k_sw: 4.166057350233829e-06, dphi_a_st: -0.022712448688666606, bias: -0.46413552924716767}
      inter_leg: {phi_t_st: -0.04138021070851114, phi_il: 0.033454036779518255, phi_k_st: 0.04549215394916019, phi_k_sw: -0.090033166402892, phi_a_st: 0.0708855133299103, dphi_il: -0.1836426164564193, bias: 0.5184606763324514}
      stance_knee: {phi_k_st: -0.02424990934785887, dphi_k_st: 0.08408530655890134, bias: 0.06376949685149474}
      swing_knee: {phi_k_sw: 0.10082118447908515, dphi_k_sw: 0.056661537960260584, bias: -0.09518352974018403}
      stance_ankle: {phi_b: -0.033687930841816593, phi_k_st: -0.011410991186380087, phi_a_st: 0.0452146881385658, phi_a_sw: 0.11861805942032588, dphi_t_st: -0.06415694606680349, dphi_il: 0.011124807936658272, dphi_k_st: -0.0011529358458010359, dphi_a_st: 0.01217364489502847, dphi_a_sw: 0.006147484732461513, bias: -0.540097541740366}
      swing_ankle: {phi_a_sw: -0.0460837094954986, dphi_a_sw: -0.11236686778743639, bias: 0.07225022127221796}
      hip_adduction: {phi_a_st: 0.16929016532520078, dphi_a_st: 0.00034171806006878173, phi_roll: -0.010951757991164032, phi_yaw: -0.1249014515379621, phi_add: 0.0847822333808529, dphi_roll: 0.11656629391961879, dphi_yaw: 0.05084404005790444, dphi_add: -0.08439099791785117, bias: 0.23848603526294537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270271586842789, inter_leg: 0.9712337364290958, stance_knee: 0.9930205764102066, swing_knee: 0.8880837131780787, stance_ankle: 1.0104877762841797, swing_ankle: 0.9735887893883707, hip_adduction: 0.954179025780899}
    pd_gains:
      upper_body: {kp: 36.85167205824777, kd: 1.1147044293862618}
      inter_leg: {kp: 28.03361415312287, kd: 0.19149682836273976}
      stance_knee: {kp: 39.63777958512236, kd: 1.2888172719263802}
      swing_knee: {kp: 2.75862610745107, kd: 0.09204695518668982}
      stance_ankle: {kp: 34.4712249176741, kd: 0.3625157964201546}
      swing_ankle: {kp: 6.806618447641638, kd: 0.42300744377974403}
      hip_adduction: {kp: 15.517578897431132, kd: 1.045154451512235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03481931909484812, phi_a_st: -0.1871539828814132, dphi_b: -0.030215963367678816, dphi_k_st: 0.06711773412795786, dphi_k_sw: -0.03786087471805529, dphi_a_st: -0.005908011003545631, bias: -0.46761212952069464}
      inter_leg: {phi_t_st: -0.041658369157669135, phi_il: -0.025282792041275585, phi_k_st: 0.05481925008656703, phi_k_sw: -0.20343249001778058, phi_a_st: 0.06621314532329914, dphi_il: -0.204956808637098, bias: 0.5614057514929562}
      stance_knee: {phi_k_st: -0.013394120168618502, dphi_k_st: 0.0884054772857827, bias: 0.087454555397502}
      swing_knee: {phi_k_sw: 0.08989904399468054, dphi_k_sw: 0.032392179245311875, bias: -0.12914617246197735}
      stance_ankle: {phi_b: -0.05185355083771267, phi_k_st: 0.0026356707587248673, phi_a_st: 0.040744256360952705, phi_a_sw: 0.11843022715775553, dphi_t_st: -0.06940450338015484, dphi_il: -0.018778008180899815, dphi_k_st: 0.019692912319614578, dphi_a_st: 0.016448427058056745, dphi_a_sw: 0.002289727366170689, bias: -0.5488694738361009}
      swing_ankle: {phi_a_sw: 0.010696668824569955, dphi_a_sw: -0.10685258950130566, bias: 0.051713381506030144}
      hip_adduction: {phi_a_st: 0.1722035866443461, dphi_a_st: -0.02270041097937008, phi_roll: 0.025915052870762848, phi_yaw: -0.11111833923105269, phi_add: 0.07873842188585227, dphi_roll: 0.12271858253811, dphi_yaw: 0.021251755520943945, dphi_add: -0.08216030793369053, bias: 0.22317882948924128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.007203207248536, inter_leg: 0.9958646810691665, stance_knee: 1.0061430901317476, swing_knee: 0.8895586296308543, stance_ankle: 1.0035523905530992, swing_ankle: 0.9664796201945366, hip_adduction: 0.9685175782764229}
    pd_gains:
      upper_body: {kp: 36.886472576890604, kd: 1.071315494927757}
      inter_leg: {kp: 28.037548624460968, kd: 0.20795053226018745}
      stance_knee: {kp: 39.63730567509967, kd: 1.272485182480134}
      swing_knee: {kp: 2.7748526739901536, kd: 0.11046708253411651}
      stance_ankle: {kp: 34.45526433778438, kd: 0.3763931542435874}
      swing_ankle: {kp: 6.785403050177274, kd: 0.4508538699720933}
      hip_adduction: {kp: 15.523591474560773, kd: 1.045726954430505}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030837994495668635, phi_a_st: -0.1717996903409065, dphi_b: -0.028078590531052446, dphi_k_st: 0.06600726426433448, dphi_k_sw: -0.04364378536860988, dphi_a_st: 0.0023854489788920365, bias: -0.46878525587767306}
      inter_leg: {phi_t_st: -0.02152500384533154, phi_il: 0.03806207657773271, phi_k_st: 0.057041882885167365, phi_k_sw: -0.1964048878980373, phi_a_st: 0.027705069762255986, dphi_il: -0.19832397112995917, bias: 0.5389234951078188}
      stance_knee: {phi_k_st: -0.00702118109221439, dphi_k_st: 0.10299528041597367, bias: 0.07898788193787754}
      swing_knee: {phi_k_sw: 0.09030707742526942, dphi_k_sw: 0.059738611995801896, bias: -0.12195779729378359}
      stance_ankle: {phi_b: -0.038974846478440656, phi_k_st: -0.01057372644404634, phi_a_st: 0.03982556513300579, phi_a_sw: 0.0955560319022086, dphi_t_st: -0.0439812462702273, dphi_il: -0.02833353877299583, dphi_k_st: 0.02052713473176557, dphi_a_st: -0.018628740902952835, dphi_a_sw: 0.0026614679299360486, bias: -0.5289797042078068}
      swing_ankle: {phi_a_sw: 0.008655796956143161, dphi_a_sw: -0.09881538382473289, bias: 0.06317004012186096}
      hip_adduction: {phi_a_st: 0.16593341006495876, dphi_a_st: 0.00023790358979001807, phi_roll: 0.01895054038806187, phi_yaw: -0.12066155839154578, phi_add: 0.10190822398821948, dphi_roll: 0.144176354609659, dphi_yaw: 0.06854777040603237, dphi_add: -0.07620938671297055, bias: 0.22392042190307399}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0110982693299746, inter_leg: 0.9875748173688059, stance_knee: 0.9955915614687841, swing_knee: 0.894265785180054, stance_ankle: 1.002684659456279, swing_ankle: 0.967275624051686, hip_adduction: 0.9978398474696878}
    pd_gains:
      upper_body: {kp: 36.875915097850246, kd: 1.0839898888325192}
      inter_leg: {kp: 28.059570622767644, kd: 0.2021054817484091}
      stance_knee: {kp: 39.63983344887212, kd: 1.281661754247859}
      swing_knee: {kp: 2.75609511589531, kd: 0.0938323793079072}
      stance_ankle: {kp: 34.47897043744419, kd: 0.38464582540924397}
      swing_ankle: {kp: 6.780968519274657, kd: 0.43433711923671964}
      hip_adduction: {kp: 15.52472539365138, kd: 1.0651595765818376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03224432397318369, phi_a_st: -0.2068124106252774, dphi_b: -0.03972621702901173, dphi_k_st: 0.04452613598735974, dphi_k_sw: -0.01755986822165412, dphi_a_st: -0.007855165329881538, bias: -0.47547169248810905}
      inter_leg: {phi_t_st: -0.03835414785167923, phi_il: 0.021419885854598662, phi_k_st: 0.06968352122403636, phi_k_sw: -0.1939899032262266, phi_a_st: 0.05498162191111574, dphi_il: -0.19479316969795765, bias: 0.4997156603784408}
      stance_knee: {phi_k_st: 0.0013602782098261971, dphi_k_st: 0.07162358054129003, bias: 0.06350233147050516}
      swing_knee: {phi_k_sw: 0.07724132295709997, dphi_k_sw: 0.010846134500310444, bias: -0.1346541124627461}
      stance_ankle: {phi_b: -0.048230218926605166, phi_k_st: 0.0092999165946278, phi_a_st: 0.0446421297186858, phi_a_sw: 0.1302510503682868, dphi_t_st: -0.050176893130812465, dphi_il: -0.0353787604857133, dphi_k_st: 0.026653620599348834, dphi_a_st: -0.013806730689323938, dphi_a_sw: -0.011136867303515638, bias: -0.5355273028764492}
      swing_ankle: {phi_a_sw: -0.04659101777817458, dphi_a_sw: -0.12366878724566112, bias: 0.04633990510431164}
      hip_adduction: {phi_a_st: 0.1661112492956676, dphi_a_st: 0.01854930071131155, phi_roll: -0.0081139254700039, phi_yaw: -0.11269592734066519, phi_add: 0.0675668336374027, dphi_roll: 0.14274185206229079, dphi_yaw: 0.06790936697725614, dphi_add: -0.06808063645890405, bias: 0.23762427006021808}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9179394452507076, inter_leg: 0.9957568498130319, stance_knee: 1.0529675467546458, swing_knee: 0.8808116571053275, stance_ankle: 1.0255549152464145, swing_ankle: 0.9807089621877964, hip_adduction: 0.9418729921679089}
    pd_gains:
      upper_body: {kp: 36.91763614030066, kd: 1.1250128755715403}
      inter_leg: {kp: 28.03460857169186, kd: 0.2000548695055989}
      stance_knee: {kp: 39.6217331503812, kd: 1.2941949197062308}
      swing_knee: {kp: 2.760488880726133, kd: 0.08838331326572055}
      stance_ankle: {kp: 34.48680983371785, kd: 0.373989514172453}
      swing_ankle: {kp: 6.7834257808790435, kd: 0.4630133694941599}
      hip_adduction: {kp: 15.529928752141748, kd: 1.0538438537214465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030358671962382868, phi_a_st: -0.1875001561586402, dphi_b: -0.012850897458704057, dphi_k_st: 0.059848427821472344, dphi_k_sw: -0.030878120008497285, dphi_a_st: 0.0013220712407421152, bias: -0.4733018696582434}
      inter_leg: {phi_t_st: -0.039336343244571886, phi_il: -0.03369074454006074, phi_k_st: 0.051388536595880364, phi_k_sw: -0.1998618876789609, phi_a_st: 0.06702311935863285, dphi_il: -0.2029505362878022, bias: 0.5567989850878607}
      stance_knee: {phi_k_st: -0.006585979778642471, dphi_k_st: 0.0922966468852064, bias: 0.06793626182996404}
      swing_knee: {phi_k_sw: 0.07571078379346388, dphi_k_sw: 0.004397568261261783, bias: -0.14613664220307437}
      stance_ankle: {phi_b: -0.04303338348899672, phi_k_st: 0.015506363598636951, phi_a_st: 0.045011177512775793, phi_a_sw: 0.12419751323740856, dphi_t_st: -0.04592982385604228, dphi_il: -0.019066446620098314, dphi_k_st: 0.04073548978391426, dphi_a_st: 0.015130094467862364, dphi_a_sw: 0.017145153555959445, bias: -0.5465316632515731}
      swing_ankle: {phi_a_sw: -0.04039679433016247, dphi_a_sw: -0.09553387340050619, bias: 0.06686042264813213}
      hip_adduction: {phi_a_st: 0.15265408474180892, dphi_a_st: 0.03116368200112437, phi_roll: -0.007135743155473728, phi_yaw: -0.09611236592692407, phi_add: 0.09799994925322485, dphi_roll: 0.14543823002908998, dphi_yaw: 0.03595201575653001, dphi_add: -0.06464542158166715, bias: 0.22798162569471786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276783549821357, inter_leg: 0.9879747013098228, stance_knee: 1.0412480833022524, swing_knee: 0.834875824194452, stance_ankle: 1.0482108018410408, swing_ankle: 0.9748117730243244, hip_adduction: 1.0159087557438757}
    pd_gains:
      upper_body: {kp: 36.84759710640068, kd: 1.1247194534941563}
      inter_leg: {kp: 28.04862046316281, kd: 0.2068988884676888}
      stance_knee: {kp: 39.649041091309506, kd: 1.2580949750321362}
      swing_knee: {kp: 2.767577224878472, kd: 0.1274119183366605}
      stance_ankle: {kp: 34.47372609605439, kd: 0.36500832231965086}
      swing_ankle: {kp: 6.793723700049266, kd: 0.43345519846307884}
      hip_adduction: {kp: 15.512394742511265, kd: 1.0458187600255586}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044432506603494466, phi_a_st: -0.1803763790938611, dphi_b: -0.04491652685933832, dphi_k_st: 0.06593386969634082, dphi_k_sw: 0.004845656689257289, dphi_a_st: -0.016216557150252393, bias: -0.4614391401792479}
      inter_leg: {phi_t_st: -0.040732908128685935, phi_il: 0.045917867553229796, phi_k_st: 0.03286238779815889, phi_k_sw: -0.09514530539175019, phi_a_st: 0.08057885708443516, dphi_il: -0.1766215888896329, bias: 0.5148697535754194}
      stance_knee: {phi_k_st: -0.031052079918798096, dphi_k_st: 0.08696676826914719, bias: 0.07215108400366257}
      swing_knee: {phi_k_sw: 0.09583615505104069, dphi_k_sw: 0.05028592839183622, bias: -0.09305015670020582}
      stance_ankle: {phi_b: -0.026357719764407712, phi_k_st: -0.011000979187091336, phi_a_st: 0.05228453056121919, phi_a_sw: 0.10957226396028422, dphi_t_st: -0.0583858119819417, dphi_il: 0.011856075210948499, dphi_k_st: -0.004379574360454052, dphi_a_st: 0.024519112361436664, dphi_a_sw: -0.006120303600057902, bias: -0.5336047366166677}
      swing_ankle: {phi_a_sw: -0.05236962708812331, dphi_a_sw: -0.11192841697190495, bias: 0.06742391100167304}
      hip_adduction: {phi_a_st: 0.1681236403988804, dphi_a_st: 0.004930334896104146, phi_roll: -0.010550536560914973, phi_yaw: -0.11707064557016429, phi_add: 0.08221304265447019, dphi_roll: 0.12408034726198923, dphi_yaw: 0.0530758051326048, dphi_add: -0.08109964407980724, bias: 0.23698870723834503}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 1a80ea2b5d7184ea
