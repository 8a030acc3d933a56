# tournament candidates: the best of each of the stage's last generations
- generation: 1250
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7828402562380334, inter_leg: 0.9565956261640489, stance_knee: 1.109527203741138, swing_knee: 1.0304979876097602, stance_ankle: 1.0243762034483348, swing_ankle: 1.0332561658894235, hip_adduction: 1.040678145925527}
    pd_gains:
      upper_body: {kp: 37.05108708697436, kd: 1.1943089841457424}
      inter_leg: {kp: 28.15189942302526, kd: 0.27077181486465735}
      stance_knee: {kp: 39.66576773420747, kd: 1.2110460879988014}
      swing_knee: {kp: 2.9783057857223953, kd: 0.15922781572436}
      stance_ankle: {kp: 34.467469872884855, kd: 0.4734362188704715}
      swing_ankle: {kp: 7.043487215261164, kd: 0.25289465458337934}
      hip_adduction: {kp: 15.378281976767424, kd: 1.0534448643331769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1762330761437854, phi_a_st: -0.42650214197840847, dphi_b: -0.017868291282567762, dphi_k_st: 0.20221306331802139, dphi_k_sw: 0.02943790069069518, dphi_a_st: 0.09224741311758601, bias: -0.3659805549962129}
      inter_leg: {phi_t_st: 0.04385286756795627, phi_il: 0.15768056661795926, phi_k_st: 0.01211090756791928, phi_k_sw: 0.016927081043929603, phi_a_st: 0.24591363614190428, dphi_il: -0.4244068164011211, bias: 0.5022272451943915}
      stance_knee: {phi_k_st: -0.10209016888034304, dphi_k_st: 0.1877121354048042, bias: 0.09414679328209212}
      swing_knee: {phi_k_sw: 0.14826961899366325, dphi_k_sw: 0.010203223729285239, bias: -0.280419926054601}
      stance_ankle: {phi_b: -0.14369737785520081, phi_k_st: -0.07778490184951678, phi_a_st: 0.04837949201706706, phi_a_sw: 0.06287452642579888, dphi_t_st: 0.21641110015705156, dphi_il: -0.16116221529212352, dphi_k_st: -0.13896969757716218, dphi_a_st: -0.07728334940552527, dphi_a_sw: 0.04475401553372439, bias: -0.5420909069242358}
      swing_ankle: {phi_a_sw: -0.10057535761246639, dphi_a_sw: -0.029942518285748607, bias: 0.05994539911373341}
      hip_adduction: {phi_a_st: 0.22125568619201938, dphi_a_st: -0.17549765350884758, phi_roll: 0.16571986514803771, phi_yaw: -0.05167749463979859, phi_add: 0.3017315604256781, dphi_roll: 0.2313301966619233, dphi_yaw: 0.0796675321638173, dphi_add: 0.08593450331658509, bias: 0.1490330118094836}

- generation: 1251
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7388428529692984, inter_leg: 0.9377023822656188, stance_knee: 1.1072513611207988, swing_knee: 0.981772287549739, stance_ankle: 1.1172483763461118, swing_ankle: 1.0153324951594096, hip_adduction: 1.041756741352145}
    pd_gains:
      upper_body: {kp: 37.069844361712555, kd: 1.2186985347472463}
      inter_leg: {kp: 28.165282121638597, kd: 0.2941154851096336}
      stance_knee: {kp: 39.66980490626161, kd: 1.2371337956101784}
      swing_knee: {kp: 2.92120966979648, kd: 0.12710976405488916}
      stance_ankle: {kp: 34.51468567296892, kd: 0.45052079565107084}
      swing_ankle: {kp: 7.03603350342732, kd: 0.2757197447892611}
      hip_adduction: {kp: 15.394978618126501, kd: 1.0740794673433032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16281840152044708, phi_a_st: -0.47245068567473847, dphi_b: -0.03260379454783646, dphi_k_st: 0.2216841179022371, dphi_k_sw: -0.06558412496250574, dphi_a_st: 0.10720387939122171, bias: -0.39919211675767835}
      inter_leg: {phi_t_st: 0.04492737514852078, phi_il: 0.14731025625731609, phi_k_st: 0.04102863650021191, phi_k_sw: 0.010456905212638286, phi_a_st: 0.2533622206060515, dphi_il: -0.40533263113552387, bias: 0.48281732650848885}
      stance_knee: {phi_k_st: -0.08474122016747562, dphi_k_st: 0.19577803873303368, bias: 0.015427108555251447}
      swing_knee: {phi_k_sw: 0.14329394777844343, dphi_k_sw: 0.03429471892134617, bias: -0.3150325876390185}
      stance_ankle: {phi_b: -0.14040511451985202, phi_k_st: -0.05085052533752457, phi_a_st: 0.041990362339635504, phi_a_sw: 0.06758204345558028, dphi_t_st: 0.2638407435484183, dphi_il: -0.15112380274389645, dphi_k_st: -0.1906938250564563, dphi_a_st: -0.0772075611579155, dphi_a_sw: 0.05716249453488564, bias: -0.5456471843574665}
      swing_ankle: {phi_a_sw: -0.09024221285759942, dphi_a_sw: -0.014353434092380784, bias: 0.0496345755834631}
      hip_adduction: {phi_a_st: 0.23531639951531555, dphi_a_st: -0.16086203989091874, phi_roll: 0.16979351137271265, phi_yaw: -0.033820037759219365, phi_add: 0.30217085446593106, dphi_roll: 0.21839095593736974, dphi_yaw: 0.05074460009976039, dphi_add: 0.09478325552934176, bias: 0.1867722386465366}

- generation: 1252
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7851278996763879, inter_leg: 0.9434704479021299, stance_knee: 1.0364727484109673, swing_knee: 0.9820921688447615, stance_ankle: 1.1481375606295285, swing_ankle: 1.0420509093379742, hip_adduction: 1.0312034601982174}
    pd_gains:
      upper_body: {kp: 37.056432004709045, kd: 1.219808640375917}
      inter_leg: {kp: 28.16722450695529, kd: 0.28304210023799975}
      stance_knee: {kp: 39.678533660821536, kd: 1.212893381330007}
      swing_knee: {kp: 2.9113323621712817, kd: 0.13397197653173434}
      stance_ankle: {kp: 34.51335611281708, kd: 0.4785234475216761}
      swing_ankle: {kp: 7.053372326086945, kd: 0.2631363145299688}
      hip_adduction: {kp: 15.36876510649125, kd: 1.0589937611807005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1723741684900904, phi_a_st: -0.4345298318170252, dphi_b: -0.04106179559895985, dphi_k_st: 0.2133557939724538, dphi_k_sw: 0.018453070167948386, dphi_a_st: 0.11531120126712739, bias: -0.3914813921422193}
      inter_leg: {phi_t_st: 0.0431701556345247, phi_il: 0.14966558046966277, phi_k_st: 0.03937352272161879, phi_k_sw: 0.00382065431118309, phi_a_st: 0.25034883456112444, dphi_il: -0.4185092683742994, bias: 0.4879560437075232}
      stance_knee: {phi_k_st: -0.08920236407891641, dphi_k_st: 0.1901405408306363, bias: 0.1083578966620816}
      swing_knee: {phi_k_sw: 0.18996206033846105, dphi_k_sw: -0.005253370506534874, bias: -0.3063195266634499}
      stance_ankle: {phi_b: -0.1634711429065147, phi_k_st: -0.08217463640184776, phi_a_st: 0.028445061771480824, phi_a_sw: 0.07965309303457817, dphi_t_st: 0.20278861182832514, dphi_il: -0.1487075537547034, dphi_k_st: -0.16254559506132438, dphi_a_st: 0.02269616804993134, dphi_a_sw: 0.020726292670626402, bias: -0.5432085187923148}
      swing_ankle: {phi_a_sw: -0.08073073004789179, dphi_a_sw: -0.004426223136338458, bias: 0.054503370856371525}
      hip_adduction: {phi_a_st: 0.22289215805829435, dphi_a_st: -0.13440320291705546, phi_roll: 0.16185913621380577, phi_yaw: -0.055919188164261974, phi_add: 0.278868784274767, dphi_roll: 0.21585045708546421, dphi_yaw: 0.07131700881194217, dphi_add: 0.11026797540696631, bias: 0.18315995025227233}

- generation: 1253
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7935142956680992, inter_leg: 0.9894435547106191, stance_knee: 1.1085243154028546, swing_knee: 0.9800610742942829, stance_ankle: 1.1123097274200708, swing_ankle: 1.041671408221137, hip_adduction: 1.0292675923983576}
    pd_gains:
      upper_body: {kp: 37.06246738439389, kd: 1.2287498795384677}
      inter_leg: {kp: 28.068518682917926, kd: 0.2866012740673527}
      stance_knee: {kp: 39.65584602207541, kd: 1.1914761180495839}
      swing_knee: {kp: 2.911550049217984, kd: 0.12709104755635267}
      stance_ankle: {kp: 34.52161992028726, kd: 0.4360713026573219}
      swing_ankle: {kp: 7.041724816162278, kd: 0.2717078787090718}
      hip_adduction: {kp: 15.373089157446616, kd: 1.0459316127670364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17748903786627385, phi_a_st: -0.47284484685864697, dphi_b: -0.0340121993895376, dphi_k_st: 0.2113685405520734, dphi_k_sw: 0.032462571374595, dphi_a_st: 0.09649223987592863, bias: -0.38842470673672774}
      inter_leg: {phi_t_st: 0.057454459817526886, phi_il: 0.15936952919645192, phi_k_st: 0.016826291052087314, phi_k_sw: 0.028721007597131518, phi_a_st: 0.24750318344258826, dphi_il: -0.45010433688317114, bias: 0.5039756262599935}
      stance_knee: {phi_k_st: -0.07200831554751852, dphi_k_st: 0.17871237834410852, bias: 0.07378238947487398}
      swing_knee: {phi_k_sw: 0.16670773568173192, dphi_k_sw: 0.019338469469361075, bias: -0.3052517326106676}
      stance_ankle: {phi_b: -0.16490640926418, phi_k_st: -0.0762317565206283, phi_a_st: 0.0735134108722155, phi_a_sw: 0.037876906766882795, dphi_t_st: 0.21294953783654158, dphi_il: -0.14648164156685625, dphi_k_st: -0.16134771848286844, dphi_a_st: -0.09607706724154809, dphi_a_sw: 0.016682244420548765, bias: -0.5440129260881555}
      swing_ankle: {phi_a_sw: -0.07969890891023164, dphi_a_sw: -0.021002052115943862, bias: -0.005794369861990845}
      hip_adduction: {phi_a_st: 0.23410531320893604, dphi_a_st: -0.11479060271936185, phi_roll: 0.1466259329974438, phi_yaw: -0.04252490088135066, phi_add: 0.27554275710216797, dphi_roll: 0.2368540303581479, dphi_yaw: 0.07035281241488718, dphi_add: 0.09084410013563837, bias: 0.1686682752212361}

- generation: 1254
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7919265102541162, inter_leg: 0.9386801064116409, stance_knee: 1.1056924438238114, swing_knee: 1.0459012972866153, stance_ankle: 1.1229471372005784, swing_ankle: 1.0321689770637958, hip_adduction: 1.049879935329752}
    pd_gains:
      upper_body: {kp: 37.06113902248818, kd: 1.2060086564778714}
      inter_leg: {kp: 28.166167698676535, kd: 0.2689842085197334}
      stance_knee: {kp: 39.65878308071316, kd: 1.2017979695353564}
      swing_knee: {kp: 2.937389927246443, kd: 0.12768893800371559}
      stance_ankle: {kp: 34.4854914600278, kd: 0.4547033969676355}
      swing_ankle: {kp: 7.043726256173838, kd: 0.2623248657993024}
      hip_adduction: {kp: 15.368960894855647, kd: 1.0628627371065489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.2121318037907556, phi_a_st: -0.48162074983488595, dphi_b: -0.02708088097650737, dphi_k_st: 0.20510507659499433, dphi_k_sw: 0.030240349584608472, dphi_a_st: 0.14123075873841479, bias: -0.35589003482893894}
      inter_leg: {phi_t_st: 0.055489720001691445, phi_il: 0.2082869786828788, phi_k_st: 0.04723366447836881, phi_k_sw: 0.002280257041731938, phi_a_st: 0.25300471912746575, dphi_il: -0.45832102753672127, bias: 0.4986612574524108}
      stance_knee: {phi_k_st: -0.1538974759582913, dphi_k_st: 0.18841453517521903, bias: 0.079144968412378}
      swing_knee: {phi_k_sw: 0.1655428852738391, dphi_k_sw: 0.015543206727746887, bias: -0.31088088496395705}
      stance_ankle: {phi_b: -0.1497599295448672, phi_k_st: -0.05413978177463867, phi_a_st: 0.039822959596665534, phi_a_sw: 0.06194499815109849, dphi_t_st: 0.22685572939846974, dphi_il: -0.15248884313464925, dphi_k_st: -0.14174732052286898, dphi_a_st: -0.08408239535066786, dphi_a_sw: 0.033964622112268486, bias: -0.5696946695305531}
      swing_ankle: {phi_a_sw: -0.11264587735380104, dphi_a_sw: 0.0017674642474774897, bias: 0.04211106777530452}
      hip_adduction: {phi_a_st: 0.22039679217386393, dphi_a_st: -0.183774619649184, phi_roll: 0.17800239946588242, phi_yaw: -0.04002173038750622, phi_add: 0.2907388742939603, dphi_roll: 0.1822030954044618, dphi_yaw: 0.07527375045699737, dphi_add: 0.1143632192149775, bias: 0.18614032623886373}

- generation: 1255
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8004134785112499, inter_leg: 0.9329877996366261, stance_knee: 1.1032412991187763, swing_knee: 1.046237218035276, stance_ankle: 1.0806284193484454, swing_ankle: 0.9979321234806275, hip_adduction: 1.0369157626858863}
    pd_gains:
      upper_body: {kp: 37.01706669842186, kd: 1.212493751463807}
      inter_leg: {kp: 28.158186867715504, kd: 0.27083635469780604}
      stance_knee: {kp: 39.66648320955914, kd: 1.197172444382226}
      swing_knee: {kp: 2.9222028560956463, kd: 0.13486430461178922}
      stance_ankle: {kp: 34.445588648281756, kd: 0.4640484658112157}
      swing_ankle: {kp: 7.033222816046884, kd: 0.26840200497383787}
      hip_adduction: {kp: 15.385641837258484, kd: 1.0502266365575545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.21506796211929646, phi_a_st: -0.4797068476790851, dphi_b: -0.03186401353063047, dphi_k_st: 0.20399635044413744, dphi_k_sw: 0.01671964291938145, dphi_a_st: 0.09852559327153318, bias: -0.3714753784568023}
      inter_leg: {phi_t_st: 0.05573607992686995, phi_il: 0.16517395490535025, phi_k_st: 0.03737338119474767, phi_k_sw: -0.0033164127409144625, phi_a_st: 0.22041159409133085, dphi_il: -0.4578506838533122, bias: 0.5171737518716552}
      stance_knee: {phi_k_st: -0.0860606289763643, dphi_k_st: 0.18426116661436714, bias: 0.08056778466730677}
      swing_knee: {phi_k_sw: 0.14225707482982805, dphi_k_sw: 0.0020813816079439055, bias: -0.30439972387489594}
      stance_ankle: {phi_b: -0.15686276752041123, phi_k_st: -0.048672116196236834, phi_a_st: 0.04822583756620079, phi_a_sw: 0.07906211733540701, dphi_t_st: 0.2001000821876334, dphi_il: -0.12943303190912747, dphi_k_st: -0.14500605792060525, dphi_a_st: 0.021494329664132235, dphi_a_sw: 0.021985077187495053, bias: -0.5618981158315272}
      swing_ankle: {phi_a_sw: -0.1117767213972136, dphi_a_sw: -0.00952680849272499, bias: 0.0456497011789835}
      hip_adduction: {phi_a_st: 0.16362697113928448, dphi_a_st: -0.14509146417776686, phi_roll: 0.1795711838251307, phi_yaw: -0.043060024151908335, phi_add: 0.2825723845286241, dphi_roll: 0.25065595566581506, dphi_yaw: 0.08797254963431962, dphi_add: 0.12552430757491734, bias: 0.19297361746312958}

- generation: 1256
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7983346553759929, inter_leg: 0.9310169337859497, stance_knee: 1.0962037719333773, swing_knee: 0.9833829531540463, stance_ankle: 1.094152869493744, swing_ankle: 1.0350587374682423, hip_adduction: 1.0286863503019499}
    pd_gains:
      upper_body: {kp: 37.05462064005591, kd: 1.2223189093111317}
      inter_leg: {kp: 28.070124031285207, kd: 0.2729868750803566}
      stance_knee: {kp: 39.66549339648928, kd: 1.2698432513142648}
      swing_knee: {kp: 2.9208198898731363, kd: 0.12020237358047195}
      stance_ankle: {kp: 34.48541398290935, kd: 0.4450529451172133}
      swing_ankle: {kp: 7.067127187601209, kd: 0.25193655008875826}
      hip_adduction: {kp: 15.402774830374279, kd: 1.0566577628802147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20930519290864028, phi_a_st: -0.4630252661271583, dphi_b: -0.04298219014046241, dphi_k_st: 0.23599979171873967, dphi_k_sw: 0.019902040992402087, dphi_a_st: 0.12665258967469548, bias: -0.3611880389517234}
      inter_leg: {phi_t_st: 0.04809657270499239, phi_il: 0.16626177014796573, phi_k_st: 0.0354642786746035, phi_k_sw: 0.03435486820696193, phi_a_st: 0.24661311136432115, dphi_il: -0.4255504581967987, bias: 0.48967687938792015}
      stance_knee: {phi_k_st: -0.08173131954173826, dphi_k_st: 0.16794090013450913, bias: 0.08781943114366864}
      swing_knee: {phi_k_sw: 0.1668831593183673, dphi_k_sw: 0.07567050158296074, bias: -0.24718141711248515}
      stance_ankle: {phi_b: -0.1373166905244304, phi_k_st: -0.0671356453077669, phi_a_st: 0.035969352406206745, phi_a_sw: 0.0972911861640318, dphi_t_st: 0.21217231361176186, dphi_il: -0.1442562968531606, dphi_k_st: -0.1855544469028674, dphi_a_st: -0.09890026857506817, dphi_a_sw: 0.037313377155847975, bias: -0.531236517596833}
      swing_ankle: {phi_a_sw: -0.07977596849237376, dphi_a_sw: 0.00768816955785615, bias: 0.058230874015309575}
      hip_adduction: {phi_a_st: 0.2131082179551777, dphi_a_st: -0.10979399035361764, phi_roll: 0.16367665057552325, phi_yaw: -0.06028903018842451, phi_add: 0.2838799266351641, dphi_roll: 0.20363346529016416, dphi_yaw: 0.08774682447670719, dphi_add: 0.12543783323928234, bias: 0.12412929686677479}

- generation: 1257
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7778218671473216, inter_leg: 0.9355248208387521, stance_knee: 1.0108173874942301, swing_knee: 0.981676082579888, stance_ankle: 1.1196893043882385, swing_ankle: 0.9960598117083254, hip_adduction: 1.0499548890799413}
    pd_gains:
      upper_body: {kp: 37.061722974820725, kd: 1.2140533758927645}
      inter_leg: {kp: 28.159266800462177, kd: 0.2854723071509667}
      stance_knee: {kp: 39.67666202127528, kd: 1.2307290853659445}
      swing_knee: {kp: 2.9737487025182996, kd: 0.1062613221343997}
      stance_ankle: {kp: 34.54590361927918, kd: 0.4524499628675919}
      swing_ankle: {kp: 7.032666147100478, kd: 0.24493702038185564}
      hip_adduction: {kp: 15.406526373420753, kd: 1.0507624351560207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1727796649201277, phi_a_st: -0.45688724905108136, dphi_b: -0.027340105663484136, dphi_k_st: 0.22414060112846546, dphi_k_sw: 0.02358002967933366, dphi_a_st: 0.1405990752281422, bias: -0.34273798285076956}
      inter_leg: {phi_t_st: 0.05739677090091341, phi_il: 0.13590967934376222, phi_k_st: 0.029676353881179285, phi_k_sw: -0.0033021230172882677, phi_a_st: 0.24702757456632435, dphi_il: -0.4323726646698124, bias: 0.4947670910572575}
      stance_knee: {phi_k_st: -0.0775965036673985, dphi_k_st: 0.20211996483876815, bias: 0.07145367922381583}
      swing_knee: {phi_k_sw: 0.13125712553868266, dphi_k_sw: -0.003351497769806303, bias: -0.3141249402747754}
      stance_ankle: {phi_b: -0.1484329348596495, phi_k_st: -0.05419176150899783, phi_a_st: 0.07499260922886129, phi_a_sw: 0.05094489590688818, dphi_t_st: 0.226528086591669, dphi_il: -0.14779174156758923, dphi_k_st: -0.1646640303500924, dphi_a_st: 0.027135290526506067, dphi_a_sw: 0.03858249938011734, bias: -0.5416289085851596}
      swing_ankle: {phi_a_sw: -0.1212303555805409, dphi_a_sw: -0.02484141727097305, bias: 0.0479283030513784}
      hip_adduction: {phi_a_st: 0.22525983843523334, dphi_a_st: -0.12118251404195207, phi_roll: 0.14326258683297657, phi_yaw: -0.02556189006334747, phi_add: 0.28760440118782726, dphi_roll: 0.1991231588045275, dphi_yaw: 0.08359037296864388, dphi_add: 0.11556043199451528, bias: 0.19208695263797979}

- generation: 1258
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7802342295715118, inter_leg: 0.9909820928776626, stance_knee: 1.103235995097771, swing_knee: 1.0352515337365014, stance_ankle: 1.085312264176355, swing_ankle: 1.0307163065466978, hip_adduction: 1.0493953576003772}
    pd_gains:
      upper_body: {kp: 37.064521111402485, kd: 1.217242644941955}
      inter_leg: {kp: 28.069271272135406, kd: 0.2773294762150697}
      stance_knee: {kp: 39.67776968020045, kd: 1.2282332442175148}
      swing_knee: {kp: 2.9759506127654354, kd: 0.12066755651842763}
      stance_ankle: {kp: 34.530930055897, kd: 0.47523424837436423}
      swing_ankle: {kp: 7.074635087063666, kd: 0.2627567823490405}
      hip_adduction: {kp: 15.380990023849813, kd: 1.0712646009680689}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1967158352948805, phi_a_st: -0.454688613722806, dphi_b: -0.0073450285429233365, dphi_k_st: 0.20623627999699717, dphi_k_sw: 0.018246205730414702, dphi_a_st: 0.14226202802789797, bias: -0.4024150464587186}
      inter_leg: {phi_t_st: 0.050738847134582626, phi_il: 0.14586257987283882, phi_k_st: 0.04788344944514611, phi_k_sw: -0.0035970598348889333, phi_a_st: 0.22491758028179293, dphi_il: -0.42223194460516356, bias: 0.488539680679872}
      stance_knee: {phi_k_st: -0.08576818358629527, dphi_k_st: 0.1921543894488548, bias: 0.06989027844040108}
      swing_knee: {phi_k_sw: 0.14815645328667645, dphi_k_sw: 0.01684998237035208, bias: -0.3085949936415771}
      stance_ankle: {phi_b: -0.13413070648600386, phi_k_st: -0.06448066287364848, phi_a_st: 0.03446870866081243, phi_a_sw: 0.0720070424199308, dphi_t_st: 0.25933661629692123, dphi_il: -0.12719640426413562, dphi_k_st: -0.17352089392352343, dphi_a_st: 0.01686441834415953, dphi_a_sw: 0.036771733790567813, bias: -0.5527235981598991}
      swing_ankle: {phi_a_sw: -0.1085573245775624, dphi_a_sw: 0.0006600288951463511, bias: 0.0693572023774445}
      hip_adduction: {phi_a_st: 0.23182846744582702, dphi_a_st: -0.1267677834058589, phi_roll: 0.15254564395795076, phi_yaw: -0.0489299161015051, phi_add: 0.2823086959468836, dphi_roll: 0.19121245829211894, dphi_yaw: 0.08474823639387817, dphi_add: 0.12550723556863988, bias: 0.1945739258272886}

- generation: 1259
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.80014345619989, inter_leg: 0.947893476903465, stance_knee: 1.058604881959329, swing_knee: 1.0342113514354314, stance_ankle: 1.1213480636102335, swing_ankle: 1.0296298161480073, hip_adduction: 1.0203688603182204}
    pd_gains:
      upper_body: {kp: 37.060488721926426, kd: 1.208589008990888}
      inter_leg: {kp: 28.15361900307795, kd: 0.2982079869439863}
      stance_knee: {kp: 39.659639677452745, kd: 1.229092554765447}
      swing_knee: {kp: 2.9208049512001786, kd: 0.1203762283566083}
      stance_ankle: {kp: 34.530297149534974, kd: 0.47310798462954934}
      swing_ankle: {kp: 7.053861941180192, kd: 0.269989140019477}
      hip_adduction: {kp: 15.387495785587364, kd: 1.0644680811909522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.21936876310510803, phi_a_st: -0.46871309027800023, dphi_b: -0.015055296865658492, dphi_k_st: 0.20820017448783756, dphi_k_sw: 0.029136266122282026, dphi_a_st: 0.12054042050529201, bias: -0.34691548512167725}
      inter_leg: {phi_t_st: 0.04700768520320626, phi_il: 0.1706155577405624, phi_k_st: 0.021796793384606584, phi_k_sw: 0.022424546179736667, phi_a_st: 0.2437196097893391, dphi_il: -0.4148089116477212, bias: 0.49362301588335145}
      stance_knee: {phi_k_st: -0.07698457854966433, dphi_k_st: 0.1780982053027797, bias: 0.07452048413463196}
      swing_knee: {phi_k_sw: 0.18361520341105997, dphi_k_sw: 0.0037754091828671923, bias: -0.3078955569624701}
      stance_ankle: {phi_b: -0.1488786368491963, phi_k_st: -0.04608539024249545, phi_a_st: 0.033314306590492136, phi_a_sw: 0.08294543899510572, dphi_t_st: 0.2604930025245889, dphi_il: -0.1499971035652821, dphi_k_st: -0.14003278729583685, dphi_a_st: -0.0742176446778091, dphi_a_sw: 0.034679251047410285, bias: -0.554876135675488}
      swing_ankle: {phi_a_sw: -0.08815429836763204, dphi_a_sw: 0.016172946455609162, bias: 0.04544908643821263}
      hip_adduction: {phi_a_st: 0.15216470450474465, dphi_a_st: -0.12793328233258297, phi_roll: 0.18498977257236118, phi_yaw: -0.04641782265984524, phi_add: 0.2905598965968428, dphi_roll: 0.24723428032058253, dphi_yaw: 0.07225772397092223, dphi_add: 0.09413280138208692, bias: 0.11972540686169117}

- generation: 1260
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7823726425646459, inter_leg: 0.9463356749812019, stance_knee: 1.1236509123782297, swing_knee: 1.0330391045050746, stance_ankle: 1.1258218804478703, swing_ankle: 1.001051194112923, hip_adduction: 1.0028732928058974}
    pd_gains:
      upper_body: {kp: 37.04357645693119, kd: 1.2237824674446771}
      inter_leg: {kp: 28.07594376112861, kd: 0.2922607562925714}
      stance_knee: {kp: 39.669656412713856, kd: 1.2052513725478278}
      swing_knee: {kp: 2.934870012873634, kd: 0.1581968738185112}
      stance_ankle: {kp: 34.479829883635844, kd: 0.4292332752127456}
      swing_ankle: {kp: 7.029255446119602, kd: 0.24266888161857678}
      hip_adduction: {kp: 15.421563246499819, kd: 1.0607075665829235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20038997592197785, phi_a_st: -0.4869487800328507, dphi_b: -0.03326674056445739, dphi_k_st: 0.2110375507554443, dphi_k_sw: 0.03809061278350402, dphi_a_st: 0.11639504318427941, bias: -0.352602123635144}
      inter_leg: {phi_t_st: 0.09025601107646691, phi_il: 0.160207273144281, phi_k_st: 0.017272988306516766, phi_k_sw: 0.005914292336873407, phi_a_st: 0.2315661306412885, dphi_il: -0.45570578623039915, bias: 0.49399322271715657}
      stance_knee: {phi_k_st: -0.06784632688079853, dphi_k_st: 0.17865484606637058, bias: 0.07255314245199586}
      swing_knee: {phi_k_sw: 0.15097304784763926, dphi_k_sw: 0.004131973436374302, bias: -0.2859412949341828}
      stance_ankle: {phi_b: -0.1341941647524123, phi_k_st: -0.060550247415689665, phi_a_st: 0.044785893980826184, phi_a_sw: 0.10236257128915117, dphi_t_st: 0.24170416229130046, dphi_il: -0.1139482847805926, dphi_k_st: -0.17300395984505193, dphi_a_st: 0.035688693841242666, dphi_a_sw: 0.02395398862019106, bias: -0.5270548923285211}
      swing_ankle: {phi_a_sw: -0.10559598859620305, dphi_a_sw: 0.0031636806248341296, bias: 0.06829216932144935}
      hip_adduction: {phi_a_st: 0.134320491735064, dphi_a_st: -0.12500075648972164, phi_roll: 0.21077330109758763, phi_yaw: -0.05102231125023699, phi_add: 0.2948903763572993, dphi_roll: 0.21795647516608527, dphi_yaw: 0.07542162626215729, dphi_add: 0.1409288483948437, bias: 0.18973849779600072}

- generation: 1261
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7793556372226838, inter_leg: 0.9406406985025956, stance_knee: 1.1224526662402776, swing_knee: 1.035858650252931, stance_ankle: 1.1239051382602978, swing_ankle: 1.0157768120434894, hip_adduction: 1.0120848063593086}
    pd_gains:
      upper_body: {kp: 37.052824391688596, kd: 1.2425275986970283}
      inter_leg: {kp: 28.082059137201792, kd: 0.2888441363988952}
      stance_knee: {kp: 39.6718836449736, kd: 1.2452051338206078}
      swing_knee: {kp: 2.9388712474580916, kd: 0.16779350654841346}
      stance_ankle: {kp: 34.481448120265924, kd: 0.4348293491273816}
      swing_ankle: {kp: 7.029736551508209, kd: 0.26033114360244936}
      hip_adduction: {kp: 15.415567911359833, kd: 1.0626832194284754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18963625864890057, phi_a_st: -0.4892732882599982, dphi_b: -0.014758202343881529, dphi_k_st: 0.21460106079931923, dphi_k_sw: 0.03773248395236884, dphi_a_st: 0.11788679739829203, bias: -0.3519527668204417}
      inter_leg: {phi_t_st: 0.09114985051425639, phi_il: 0.1593962995914645, phi_k_st: 0.026092869214250785, phi_k_sw: 0.004550712090201119, phi_a_st: 0.22102583392324276, dphi_il: -0.4580198666957604, bias: 0.4951231165400365}
      stance_knee: {phi_k_st: -0.11004070033138115, dphi_k_st: 0.17084511338823863, bias: 0.08571302498032413}
      swing_knee: {phi_k_sw: 0.17979158533116732, dphi_k_sw: 0.011458908162171095, bias: -0.3103752376580842}
      stance_ankle: {phi_b: -0.14502423553685373, phi_k_st: -0.0701550417829985, phi_a_st: 0.04503052372461104, phi_a_sw: 0.07841431476310383, dphi_t_st: 0.23539971389576866, dphi_il: -0.1394292361784403, dphi_k_st: -0.17103320023349172, dphi_a_st: -0.08141653975827441, dphi_a_sw: 0.025237196675752194, bias: -0.5237412895000917}
      swing_ankle: {phi_a_sw: -0.10225543596795769, dphi_a_sw: 0.0010073273179166406, bias: 0.07151510073504097}
      hip_adduction: {phi_a_st: 0.13669957523242593, dphi_a_st: -0.10212330313766858, phi_roll: 0.2154472153393601, phi_yaw: -0.04419019583722811, phi_add: 0.2962885121072102, dphi_roll: 0.222843457207077, dphi_yaw: 0.07667358181973644, dphi_add: 0.11886525486666223, bias: 0.10693051542522626}

- generation: 1262
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7671362575630051, inter_leg: 0.9291115205927675, stance_knee: 1.0613652621048189, swing_knee: 1.0377616402640988, stance_ankle: 1.0415217569052326, swing_ankle: 1.0375518903947618, hip_adduction: 1.0417219845217742}
    pd_gains:
      upper_body: {kp: 37.04920068360914, kd: 1.227303023135219}
      inter_leg: {kp: 28.15601560966172, kd: 0.2810659279159652}
      stance_knee: {kp: 39.65340080951238, kd: 1.1765967408649816}
      swing_knee: {kp: 2.9291572877270045, kd: 0.12550275185109697}
      stance_ankle: {kp: 34.487355684938365, kd: 0.4741656777241576}
      swing_ankle: {kp: 7.05042269535161, kd: 0.24489667697261427}
      hip_adduction: {kp: 15.42314007427757, kd: 1.0667491365737105}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18012896636060804, phi_a_st: -0.4631876041897885, dphi_b: -0.025484164803243566, dphi_k_st: 0.21359009947237878, dphi_k_sw: 0.02223702217112607, dphi_a_st: 0.13659935543333443, bias: -0.3660731975274899}
      inter_leg: {phi_t_st: 0.04573046288685129, phi_il: 0.15665157775210642, phi_k_st: 0.011856713802183297, phi_k_sw: 0.012349831172283738, phi_a_st: 0.20574389529721812, dphi_il: -0.43643526227714236, bias: 0.4822542850357429}
      stance_knee: {phi_k_st: -0.08696655353227535, dphi_k_st: 0.17324172714249747, bias: 0.06896014249104579}
      swing_knee: {phi_k_sw: 0.1664655215927979, dphi_k_sw: 0.06830968794045406, bias: -0.2503766605106775}
      stance_ankle: {phi_b: -0.1761277373876377, phi_k_st: -0.07707937510390987, phi_a_st: 0.04868416273280308, phi_a_sw: 0.06594195583611592, dphi_t_st: 0.26019430868102206, dphi_il: -0.12897845314468084, dphi_k_st: -0.15361125017447777, dphi_a_st: -0.09856576230117355, dphi_a_sw: 0.036665656496330794, bias: -0.5674182446973914}
      swing_ankle: {phi_a_sw: -0.09368594883462278, dphi_a_sw: 0.012891047393021276, bias: 0.0642846552528794}
      hip_adduction: {phi_a_st: 0.22365885808751715, dphi_a_st: -0.1504413402938723, phi_roll: 0.19372845145307563, phi_yaw: -0.03895993939549037, phi_add: 0.3045155237134963, dphi_roll: 0.19739114625238185, dphi_yaw: 0.12398716937874986, dphi_add: 0.08468720275310633, bias: 0.11428123540713829}

- generation: 1263
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.799763527293679, inter_leg: 0.9938297460629334, stance_knee: 1.0961618902443708, swing_knee: 1.0276939857928622, stance_ankle: 1.1134161603743564, swing_ankle: 1.035344837156254, hip_adduction: 1.041165887209057}
    pd_gains:
      upper_body: {kp: 37.05304633844846, kd: 1.223961189233593}
      inter_leg: {kp: 28.151967423684376, kd: 0.27020012551037376}
      stance_knee: {kp: 39.65167504365771, kd: 1.2420585776980644}
      swing_knee: {kp: 2.899979651088932, kd: 0.10542787960085502}
      stance_ankle: {kp: 34.473928969820726, kd: 0.4420424199944767}
      swing_ankle: {kp: 7.024469727203135, kd: 0.2588243638432347}
      hip_adduction: {kp: 15.42707044085262, kd: 1.0601289373687384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20063199304555973, phi_a_st: -0.48786382215242374, dphi_b: -0.013644101993225093, dphi_k_st: 0.22299769737542222, dphi_k_sw: 0.029285787031500584, dphi_a_st: 0.14113549778253445, bias: -0.35878007626808117}
      inter_leg: {phi_t_st: 0.034449742555834655, phi_il: 0.14691718269973056, phi_k_st: 0.032289903659826105, phi_k_sw: -0.0019958400374236467, phi_a_st: 0.23448740112694033, dphi_il: -0.4175222454916155, bias: 0.48534235675647874}
      stance_knee: {phi_k_st: -0.10388607115207771, dphi_k_st: 0.20653082589575528, bias: 0.08287956503891517}
      swing_knee: {phi_k_sw: 0.16568995377886808, dphi_k_sw: 0.023374179358842687, bias: -0.3086235177789798}
      stance_ankle: {phi_b: -0.12369078663669003, phi_k_st: -0.04162257303670918, phi_a_st: 0.0003129750648521194, phi_a_sw: 0.09055407973812202, dphi_t_st: 0.27696314200988115, dphi_il: -0.11858173740936587, dphi_k_st: -0.2063133687334519, dphi_a_st: -0.06277742008013182, dphi_a_sw: 0.052420050687237985, bias: -0.5296093471478877}
      swing_ankle: {phi_a_sw: -0.0784213532764217, dphi_a_sw: -0.009555039780908896, bias: 0.0540138981657898}
      hip_adduction: {phi_a_st: 0.14852446455222618, dphi_a_st: -0.0979404043268981, phi_roll: 0.1774078373725931, phi_yaw: -0.06720586239810529, phi_add: 0.2714540526160061, dphi_roll: 0.1896057597641926, dphi_yaw: 0.07510869961348327, dphi_add: 0.1276164144308474, bias: 0.17881361916240687}

- generation: 1264
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7745730077233927, inter_leg: 0.9567441529629376, stance_knee: 1.0901171940841203, swing_knee: 1.0345734024394277, stance_ankle: 1.122044200227674, swing_ankle: 1.0311617325435234, hip_adduction: 1.0577238593084501}
    pd_gains:
      upper_body: {kp: 37.04680506902238, kd: 1.2389878917131998}
      inter_leg: {kp: 28.07816534399931, kd: 0.2754015312423871}
      stance_knee: {kp: 39.682226040370395, kd: 1.274376895211417}
      swing_knee: {kp: 2.9162222701196185, kd: 0.15049813586904257}
      stance_ankle: {kp: 34.54214457533234, kd: 0.4308044596348728}
      swing_ankle: {kp: 7.0332259206491266, kd: 0.2690910017174797}
      hip_adduction: {kp: 15.413592850811243, kd: 1.0778699294587872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.21118570024385586, phi_a_st: -0.45220316636538854, dphi_b: -0.028062958748682348, dphi_k_st: 0.21674010270948102, dphi_k_sw: 0.025266508822994773, dphi_a_st: 0.12859407577027346, bias: -0.3516499320394254}
      inter_leg: {phi_t_st: 0.04773309790060115, phi_il: 0.16851410770606332, phi_k_st: 0.020426643389855132, phi_k_sw: -0.00554268516695259, phi_a_st: 0.2190716053976052, dphi_il: -0.4571414500678374, bias: 0.4990105182624028}
      stance_knee: {phi_k_st: -0.0708033748366483, dphi_k_st: 0.18944964137080272, bias: 0.0994629822343771}
      swing_knee: {phi_k_sw: 0.166198398187992, dphi_k_sw: 0.0708297114957936, bias: -0.31691673074888604}
      stance_ankle: {phi_b: -0.1437756374231601, phi_k_st: -0.09505793634050871, phi_a_st: 0.004779752200219885, phi_a_sw: 0.11649076192724694, dphi_t_st: 0.24163517147608235, dphi_il: -0.1431595650370408, dphi_k_st: -0.18329919340204023, dphi_a_st: -0.09042313674550727, dphi_a_sw: 0.043929667456189855, bias: -0.5405557489850923}
      swing_ankle: {phi_a_sw: -0.07938822099207749, dphi_a_sw: 0.02005175807573243, bias: 0.06181305660139028}
      hip_adduction: {phi_a_st: 0.14272696934098525, dphi_a_st: -0.11532653031442985, phi_roll: 0.17653486012892625, phi_yaw: -0.044502926900022576, phi_add: 0.2753216384520867, dphi_roll: 0.21384592529573995, dphi_yaw: 0.08794128585965022, dphi_add: 0.15818621674923705, bias: 0.1104648951371413}

- generation: 1265
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7548635940049881, inter_leg: 0.9190063405908752, stance_knee: 1.1024884925174758, swing_knee: 1.0412845216049464, stance_ankle: 1.0864043190916723, swing_ankle: 1.03682767423913, hip_adduction: 1.0528244787060075}
    pd_gains:
      upper_body: {kp: 37.06202761119295, kd: 1.204929204966199}
      inter_leg: {kp: 28.14898436258141, kd: 0.27133631684138504}
      stance_knee: {kp: 39.67746610313844, kd: 1.2713163166052113}
      swing_knee: {kp: 2.921064051652228, kd: 0.12328003775476186}
      stance_ankle: {kp: 34.482070846379294, kd: 0.47744091421567586}
      swing_ankle: {kp: 7.038137200966973, kd: 0.2760566094763731}
      hip_adduction: {kp: 15.369863346444191, kd: 1.0855354369149064}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18170974881679697, phi_a_st: -0.4751006027115437, dphi_b: -0.009398551413958648, dphi_k_st: 0.2402897714411686, dphi_k_sw: 0.01591332349496167, dphi_a_st: 0.1278193632105761, bias: -0.3683679868675394}
      inter_leg: {phi_t_st: 0.08265654401459646, phi_il: 0.13840769372616413, phi_k_st: 0.02669557139450043, phi_k_sw: 0.007949044647072715, phi_a_st: 0.24794988136146753, dphi_il: -0.4148967228839235, bias: 0.4899903109095038}
      stance_knee: {phi_k_st: -0.09993380875190687, dphi_k_st: 0.1825412990202569, bias: 0.07298123437006117}
      swing_knee: {phi_k_sw: 0.14280347543055666, dphi_k_sw: 0.021617774026202227, bias: -0.30367278415189386}
      stance_ankle: {phi_b: -0.17112088721880725, phi_k_st: -0.06587353352896881, phi_a_st: 0.049579378174397344, phi_a_sw: 0.10486023094245854, dphi_t_st: 0.22449446465279285, dphi_il: -0.14419073028593518, dphi_k_st: -0.18278032069073227, dphi_a_st: -0.07289794753890116, dphi_a_sw: 0.05144482147168466, bias: -0.5647166626634499}
      swing_ankle: {phi_a_sw: -0.11582001146221024, dphi_a_sw: -0.010698808464205149, bias: 0.051112771190232824}
      hip_adduction: {phi_a_st: 0.1567904431534575, dphi_a_st: -0.11307338348467989, phi_roll: 0.18533404235334713, phi_yaw: -0.05369946128425938, phi_add: 0.2676675957911481, dphi_roll: 0.1975322274491234, dphi_yaw: 0.13360781994055276, dphi_add: 0.10992137391757803, bias: 0.11214572174239967}

- generation: 1266
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7958399028337688, inter_leg: 0.9985040580679223, stance_knee: 1.0909869182895686, swing_knee: 1.050555648686204, stance_ankle: 1.1079194341351895, swing_ankle: 1.0147098860140658, hip_adduction: 1.0357371456230657}
    pd_gains:
      upper_body: {kp: 37.0640943743734, kd: 1.1885276067661277}
      inter_leg: {kp: 28.09398332647257, kd: 0.27887806290572753}
      stance_knee: {kp: 39.68577436117821, kd: 1.2482792312654134}
      swing_knee: {kp: 2.9485786283940354, kd: 0.1744304793666701}
      stance_ankle: {kp: 34.46227241745015, kd: 0.4234637459243285}
      swing_ankle: {kp: 7.03941882745687, kd: 0.2630065379298048}
      hip_adduction: {kp: 15.400070073006646, kd: 1.0470997970595297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1937296497443285, phi_a_st: -0.49491072532975805, dphi_b: -0.030830668759403393, dphi_k_st: 0.2092720133001325, dphi_k_sw: 0.03157049091907581, dphi_a_st: 0.1359183564848184, bias: -0.34626476045335547}
      inter_leg: {phi_t_st: 0.10814496690258658, phi_il: 0.16294269772398326, phi_k_st: 0.014259680930762242, phi_k_sw: 0.016083355902609738, phi_a_st: 0.23284221428691426, dphi_il: -0.47771985146166396, bias: 0.49834293141132885}
      stance_knee: {phi_k_st: -0.09875907289731758, dphi_k_st: 0.16602560134012953, bias: 0.0783605996060553}
      swing_knee: {phi_k_sw: 0.11016387017245075, dphi_k_sw: -0.008362969930185617, bias: -0.30635826062923116}
      stance_ankle: {phi_b: -0.13849492950645373, phi_k_st: -0.07180866579465428, phi_a_st: 0.01150052580708122, phi_a_sw: 0.056492729590030905, dphi_t_st: 0.2354710903379383, dphi_il: -0.1362244217828899, dphi_k_st: -0.17934129424337927, dphi_a_st: -0.08152836705784307, dphi_a_sw: 0.010280452134535361, bias: -0.5319201532581367}
      swing_ankle: {phi_a_sw: -0.08420545585254655, dphi_a_sw: -0.0193884240787925, bias: 0.09544325186503472}
      hip_adduction: {phi_a_st: 0.1685677045798276, dphi_a_st: -0.10587723147717099, phi_roll: 0.1582650828994506, phi_yaw: -0.0203420373206987, phi_add: 0.27636140597607545, dphi_roll: 0.193568672483131, dphi_yaw: 0.05423812392882345, dphi_add: 0.11557354928159905, bias: 0.1402694689063748}

- generation: 1267
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7992594500469192, inter_leg: 1.0064708127834976, stance_knee: 1.0549408406469736, swing_knee: 1.027426019880347, stance_ankle: 1.0833049559687289, swing_ankle: 1.018162843135108, hip_adduction: 0.9988307180193541}
    pd_gains:
      upper_body: {kp: 37.058277407284805, kd: 1.1922447558598326}
      inter_leg: {kp: 28.14882825915307, kd: 0.29436000540026863}
      stance_knee: {kp: 39.65179190108998, kd: 1.205189069343763}
      swing_knee: {kp: 2.9313101123868903, kd: 0.17416511845622387}
      stance_ankle: {kp: 34.47570128838311, kd: 0.47505279381516424}
      swing_ankle: {kp: 7.03677237643075, kd: 0.26453887903421414}
      hip_adduction: {kp: 15.384259816737588, kd: 1.0829785821618103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17427957012899314, phi_a_st: -0.49517469240606665, dphi_b: -0.01329170828606204, dphi_k_st: 0.20635923119931376, dphi_k_sw: 0.022238062338732975, dphi_a_st: 0.08367756856423858, bias: -0.35566751269277824}
      inter_leg: {phi_t_st: 0.059146691869255155, phi_il: 0.17375975587163178, phi_k_st: 0.03437047467769266, phi_k_sw: 0.015385047409909237, phi_a_st: 0.24881335540122987, dphi_il: -0.43366177879118056, bias: 0.48411243202057275}
      stance_knee: {phi_k_st: -0.10201805444952877, dphi_k_st: 0.19131709421462584, bias: 0.09809758696941316}
      swing_knee: {phi_k_sw: 0.15352481419539418, dphi_k_sw: -0.011373331769214966, bias: -0.3031358174155475}
      stance_ankle: {phi_b: -0.1614379444773953, phi_k_st: -0.051036969273222405, phi_a_st: 0.050927396616626895, phi_a_sw: 0.119308957034378, dphi_t_st: 0.15888393280578367, dphi_il: -0.13326822249562856, dphi_k_st: -0.21489141203602163, dphi_a_st: -0.06891596588727607, dphi_a_sw: 0.04744650151617281, bias: -0.5992884627925059}
      swing_ankle: {phi_a_sw: -0.09978543937153665, dphi_a_sw: -0.009427549462501008, bias: 0.08393701089387534}
      hip_adduction: {phi_a_st: 0.23065326754918236, dphi_a_st: -0.10854781475623519, phi_roll: 0.1581463041989011, phi_yaw: -0.05082390035777203, phi_add: 0.27588907628109943, dphi_roll: 0.180315222340747, dphi_yaw: 0.07022461511789992, dphi_add: 0.1053969531499785, bias: 0.1810241118332727}

- generation: 1268
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8013614332829849, inter_leg: 0.9198792921960472, stance_knee: 1.0450499819003383, swing_knee: 1.0540517774231477, stance_ankle: 1.136272218869696, swing_ankle: 1.0557035599412463, hip_adduction: 1.0672797012495863}
    pd_gains:
      upper_body: {kp: 37.07548437117972, kd: 1.1947735859801034}
      inter_leg: {kp: 28.154032268341712, kd: 0.3155683939707653}
      stance_knee: {kp: 39.650905503423246, kd: 1.2296165419418437}
      swing_knee: {kp: 2.992001425405486, kd: 0.14904535829880275}
      stance_ankle: {kp: 34.4901148350605, kd: 0.44744005869798725}
      swing_ankle: {kp: 7.0330068165319855, kd: 0.2788073232116587}
      hip_adduction: {kp: 15.377988363844338, kd: 1.0627039298110266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.19091377569144433, phi_a_st: -0.4846901426891711, dphi_b: -0.02071334976018882, dphi_k_st: 0.22016572307186294, dphi_k_sw: 0.05012483228774041, dphi_a_st: 0.13363382688711822, bias: -0.3687743815287942}
      inter_leg: {phi_t_st: 0.11549149624664941, phi_il: 0.13860754877004464, phi_k_st: 0.0480646333318574, phi_k_sw: 0.022263528139211092, phi_a_st: 0.2365065901361292, dphi_il: -0.44460938391637433, bias: 0.49413260729812214}
      stance_knee: {phi_k_st: -0.084788224209607, dphi_k_st: 0.14666420574357275, bias: 0.09147148504705631}
      swing_knee: {phi_k_sw: 0.1753562275450609, dphi_k_sw: 0.010552639844758138, bias: -0.24117639844718053}
      stance_ankle: {phi_b: -0.14419313357391927, phi_k_st: -0.07075753656683552, phi_a_st: 0.008470218145554907, phi_a_sw: 0.0824951387110214, dphi_t_st: 0.2508431709490968, dphi_il: -0.1705337926064786, dphi_k_st: -0.20910595860660736, dphi_a_st: -0.08254402193037341, dphi_a_sw: 0.05202081627855662, bias: -0.5416094819080292}
      swing_ankle: {phi_a_sw: -0.08743190267290184, dphi_a_sw: 0.006048442310475569, bias: 0.08607746898028458}
      hip_adduction: {phi_a_st: 0.22101066706051734, dphi_a_st: -0.1133862361091145, phi_roll: 0.19517866578995785, phi_yaw: -0.04099767516582243, phi_add: 0.3042422426468203, dphi_roll: 0.21992374937924125, dphi_yaw: 0.0931738419470806, dphi_add: 0.10604568751817155, bias: 0.1896427204292208}

- generation: 1269
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7988990100197234, inter_leg: 0.9242726019996633, stance_knee: 1.0617866874621187, swing_knee: 1.051786360337715, stance_ankle: 1.1468213366614226, swing_ankle: 1.0576038182806053, hip_adduction: 1.0639097999222764}
    pd_gains:
      upper_body: {kp: 37.08054929697843, kd: 1.2017152246913587}
      inter_leg: {kp: 28.152266982697338, kd: 0.3186580535823578}
      stance_knee: {kp: 39.64376230794663, kd: 1.2209472888347308}
      swing_knee: {kp: 2.9945359369340974, kd: 0.14959890858325342}
      stance_ankle: {kp: 34.48455612638262, kd: 0.4379814739578528}
      swing_ankle: {kp: 7.031429838765436, kd: 0.27422355580753255}
      hip_adduction: {kp: 15.370226317721073, kd: 1.0681522474555898}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1962526934773418, phi_a_st: -0.4902291947971726, dphi_b: -0.011105555684058584, dphi_k_st: 0.20709086464980192, dphi_k_sw: 0.0525425875327016, dphi_a_st: 0.14069735384612184, bias: -0.37926452886200807}
      inter_leg: {phi_t_st: 0.11079113569671734, phi_il: 0.14118796863321492, phi_k_st: 0.040962888125480004, phi_k_sw: 0.015925979314359805, phi_a_st: 0.2386807781931877, dphi_il: -0.4581355866715344, bias: 0.4991670422877432}
      stance_knee: {phi_k_st: -0.08386280088243497, dphi_k_st: 0.14499690274275762, bias: 0.08812924359436852}
      swing_knee: {phi_k_sw: 0.16544044549095677, dphi_k_sw: 0.0010782967307125216, bias: -0.25064363453108957}
      stance_ankle: {phi_b: -0.13784723680754224, phi_k_st: -0.06940453827854323, phi_a_st: 0.014335475559647527, phi_a_sw: 0.07196323733589545, dphi_t_st: 0.25633123948711783, dphi_il: -0.1746114106399743, dphi_k_st: -0.2108608246833398, dphi_a_st: -0.08246389509537082, dphi_a_sw: 0.046969267757574554, bias: -0.5274115612988175}
      swing_ankle: {phi_a_sw: -0.07743914459408702, dphi_a_sw: 0.018664512511251695, bias: 0.09943619880553381}
      hip_adduction: {phi_a_st: 0.21944243953552062, dphi_a_st: -0.1228182230711965, phi_roll: 0.1848808935754944, phi_yaw: -0.043176514024418855, phi_add: 0.29259538013919856, dphi_roll: 0.21739040131638915, dphi_yaw: 0.08850718851100453, dphi_add: 0.11328130274038206, bias: 0.19382988414274646}

- generation: 1270
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8131828748838998, inter_leg: 0.9193595492232391, stance_knee: 1.081105214470064, swing_knee: 1.030709544158845, stance_ankle: 1.0858668269541358, swing_ankle: 1.0368212097473453, hip_adduction: 1.0274354371417573}
    pd_gains:
      upper_body: {kp: 37.02703983135407, kd: 1.2235500952211962}
      inter_leg: {kp: 28.073468133412778, kd: 0.295039644832633}
      stance_knee: {kp: 39.62808519106943, kd: 1.1912520255966215}
      swing_knee: {kp: 2.944955601212616, kd: 0.12706285806931217}
      stance_ankle: {kp: 34.536691684276924, kd: 0.48858160801624967}
      swing_ankle: {kp: 7.02242135223853, kd: 0.27717787340959843}
      hip_adduction: {kp: 15.358602032863836, kd: 1.0772777607011277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20143266930003206, phi_a_st: -0.4857712689243992, dphi_b: -0.0043733294909829145, dphi_k_st: 0.21615994485433257, dphi_k_sw: 0.011495763224909677, dphi_a_st: 0.14779136910442453, bias: -0.3644054259691476}
      inter_leg: {phi_t_st: 0.02717346406341084, phi_il: 0.1545685365558101, phi_k_st: 0.0264549727464273, phi_k_sw: 0.03337426148436906, phi_a_st: 0.25259169225013295, dphi_il: -0.4157260476969699, bias: 0.484654857978244}
      stance_knee: {phi_k_st: -0.0294799062233639, dphi_k_st: 0.19202356462152398, bias: 0.08045018410865241}
      swing_knee: {phi_k_sw: 0.11620042512834487, dphi_k_sw: 0.03297489387570871, bias: -0.32139584518439607}
      stance_ankle: {phi_b: -0.17762077782039962, phi_k_st: -0.051555903764027716, phi_a_st: 0.05810341343406225, phi_a_sw: 0.1073633621986214, dphi_t_st: 0.26867427715857656, dphi_il: -0.17285791429588074, dphi_k_st: -0.21691729186890743, dphi_a_st: -0.11548308082730155, dphi_a_sw: 0.053789303255402474, bias: -0.5715153838670408}
      swing_ankle: {phi_a_sw: -0.12386221702410963, dphi_a_sw: -0.00777085901380549, bias: 0.075023291729862}
      hip_adduction: {phi_a_st: 0.15812667742771475, dphi_a_st: -0.14488847123778306, phi_roll: 0.1908375684819068, phi_yaw: -0.04017684609791122, phi_add: 0.27258338196463394, dphi_roll: 0.19951161915752527, dphi_yaw: 0.05586849563536171, dphi_add: 0.14317299852370582, bias: 0.18986295776945114}

- generation: 1271
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8001488940769459, inter_leg: 0.9118213239488989, stance_knee: 1.0594983521835875, swing_knee: 0.9826711660512147, stance_ankle: 1.0969789145645397, swing_ankle: 0.9873058793827493, hip_adduction: 1.0196904925508474}
    pd_gains:
      upper_body: {kp: 37.05692515285451, kd: 1.2045402629529895}
      inter_leg: {kp: 28.177183641323087, kd: 0.304738796988433}
      stance_knee: {kp: 39.67741692566785, kd: 1.1925565380123722}
      swing_knee: {kp: 2.928257652367954, kd: 0.18281201514899426}
      stance_ankle: {kp: 34.52450366806929, kd: 0.44191489105866266}
      swing_ankle: {kp: 7.042934619477172, kd: 0.27713278445108297}
      hip_adduction: {kp: 15.364971157673205, kd: 1.059072234382787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.190418451824226, phi_a_st: -0.4865631646417119, dphi_b: -0.008079080472614297, dphi_k_st: 0.22567077890581907, dphi_k_sw: 0.031245790964048472, dphi_a_st: 0.12701735389549812, bias: -0.3755640323427499}
      inter_leg: {phi_t_st: 0.04262949282400909, phi_il: 0.15220487752095282, phi_k_st: 0.018398442275503288, phi_k_sw: 0.010931345129500235, phi_a_st: 0.2710718456518085, dphi_il: -0.40973112009900114, bias: 0.48618275348484996}
      stance_knee: {phi_k_st: -0.09455032035271695, dphi_k_st: 0.1818355409424208, bias: 0.08055996390955132}
      swing_knee: {phi_k_sw: 0.18995216903661297, dphi_k_sw: 0.028210129106029908, bias: -0.27202694684264317}
      stance_ankle: {phi_b: -0.1814519052168973, phi_k_st: -0.07988059800686546, phi_a_st: 0.03190818295802083, phi_a_sw: 0.09124081307614179, dphi_t_st: 0.23282547062533668, dphi_il: -0.12134552509689307, dphi_k_st: -0.20214438639534438, dphi_a_st: -0.0865755240343409, dphi_a_sw: 0.04303112087394453, bias: -0.5955394797014988}
      swing_ankle: {phi_a_sw: -0.11680525932084064, dphi_a_sw: -0.00979458500257115, bias: 0.08423623360624725}
      hip_adduction: {phi_a_st: 0.16311023397774288, dphi_a_st: -0.14043298754980948, phi_roll: 0.18241598013981836, phi_yaw: -0.05131850750955293, phi_add: 0.29622192685092813, dphi_roll: 0.21168022701642397, dphi_yaw: 0.10314128168392872, dphi_add: 0.08775187764749526, bias: 0.0964817796496138}

- generation: 1272
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8129416991586248, inter_leg: 0.9933149200267775, stance_knee: 1.0946216378890596, swing_knee: 1.0452448384100832, stance_ankle: 1.0873575774356843, swing_ankle: 1.029057929436031, hip_adduction: 1.0680325543387896}
    pd_gains:
      upper_body: {kp: 37.04155610222623, kd: 1.2105863162613146}
      inter_leg: {kp: 28.065711905371852, kd: 0.2640023210749831}
      stance_knee: {kp: 39.65851403736699, kd: 1.2090929440896572}
      swing_knee: {kp: 2.9537349812433202, kd: 0.12985895166725464}
      stance_ankle: {kp: 34.532940102083344, kd: 0.46492802643948056}
      swing_ankle: {kp: 7.0138897874635155, kd: 0.2908702857494814}
      hip_adduction: {kp: 15.373689098410953, kd: 1.08343001655906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17938340736150038, phi_a_st: -0.4874466226629638, dphi_b: 0.0006885880499796987, dphi_k_st: 0.2206930657861389, dphi_k_sw: 0.0290626552921702, dphi_a_st: 0.10083926404433256, bias: -0.3677578160495643}
      inter_leg: {phi_t_st: 0.09751258639818199, phi_il: 0.16131799856488202, phi_k_st: 0.017435247446917473, phi_k_sw: 0.008127588569817613, phi_a_st: 0.20531709103006965, dphi_il: -0.4263163275958898, bias: 0.5027455310330186}
      stance_knee: {phi_k_st: -0.10257529590532412, dphi_k_st: 0.190116440299613, bias: 0.08982163985354755}
      swing_knee: {phi_k_sw: 0.13738128391829585, dphi_k_sw: 0.012470952877240636, bias: -0.3220171770996384}
      stance_ankle: {phi_b: -0.1389816995997766, phi_k_st: -0.04518214671261376, phi_a_st: 0.017892496328765148, phi_a_sw: 0.11676902786477471, dphi_t_st: 0.25557450300165035, dphi_il: -0.1197282738812729, dphi_k_st: -0.20302340500289986, dphi_a_st: -0.08253715746500057, dphi_a_sw: 0.05533941185532535, bias: -0.546470366552847}
      swing_ankle: {phi_a_sw: -0.07745300205219287, dphi_a_sw: -0.002981651232134175, bias: 0.060561317968910684}
      hip_adduction: {phi_a_st: 0.15707224539554906, dphi_a_st: -0.15963789259341568, phi_roll: 0.18050488037555962, phi_yaw: -0.034504126187362844, phi_add: 0.30187499583418886, dphi_roll: 0.23102240137567562, dphi_yaw: 0.0631696418296599, dphi_add: 0.0941149572665667, bias: 0.1257006820483594}

- generation: 1273
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7423001404553289, inter_leg: 0.9162925618688476, stance_knee: 1.0663986183222398, swing_knee: 1.0548727592350946, stance_ankle: 1.1294172802147269, swing_ankle: 1.0273084551616467, hip_adduction: 1.0087448474382394}
    pd_gains:
      upper_body: {kp: 37.0428565905105, kd: 1.2279139913672692}
      inter_leg: {kp: 28.150929768654503, kd: 0.30581703701201224}
      stance_knee: {kp: 39.65569486580514, kd: 1.2204314305513895}
      swing_knee: {kp: 2.9871162940430285, kd: 0.12706285806931217}
      stance_ankle: {kp: 34.49652982078722, kd: 0.45660976207597825}
      swing_ankle: {kp: 7.081174404542175, kd: 0.2843897900901032}
      hip_adduction: {kp: 15.364325456667196, kd: 1.0749390150172276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.19411213253908513, phi_a_st: -0.481118820019319, dphi_b: -0.005166697988511336, dphi_k_st: 0.2179792677350315, dphi_k_sw: 0.062308568197390904, dphi_a_st: 0.10339881488658252, bias: -0.37182100674395896}
      inter_leg: {phi_t_st: 0.06739700661608265, phi_il: 0.1545685365558101, phi_k_st: 0.026241267659026648, phi_k_sw: 0.019940336818464494, phi_a_st: 0.2502173002208336, dphi_il: -0.39610195046329844, bias: 0.4975339579446906}
      stance_knee: {phi_k_st: -0.09549713329575021, dphi_k_st: 0.18829872550145527, bias: 0.08536003778811906}
      swing_knee: {phi_k_sw: 0.17244766530075836, dphi_k_sw: 0.03297489387570871, bias: -0.2613116461554806}
      stance_ankle: {phi_b: -0.14509069655453732, phi_k_st: -0.06038700979111206, phi_a_st: 0.05810341343406225, phi_a_sw: 0.1073633621986214, dphi_t_st: 0.17033488338707115, dphi_il: -0.16002175252013243, dphi_k_st: -0.20722380202616364, dphi_a_st: -0.0978654469710941, dphi_a_sw: 0.042537379191769246, bias: -0.5715153838670408}
      swing_ankle: {phi_a_sw: -0.08109002633383966, dphi_a_sw: -0.003427772988219378, bias: 0.06297909916987524}
      hip_adduction: {phi_a_st: 0.15247712850266418, dphi_a_st: -0.15711913237283712, phi_roll: 0.18866861630809448, phi_yaw: -0.0347335775172247, phi_add: 0.27258338196463394, dphi_roll: 0.22116204991715258, dphi_yaw: 0.06502632830630421, dphi_add: 0.0890007778038903, bias: 0.18523921737897076}

- generation: 1274
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8109359533863776, inter_leg: 0.9069248322904385, stance_knee: 1.0676542992835012, swing_knee: 1.0380911675407238, stance_ankle: 1.0964002289870152, swing_ankle: 1.0155313133075008, hip_adduction: 1.0336318142779743}
    pd_gains:
      upper_body: {kp: 37.06346003023243, kd: 1.2289253365222443}
      inter_leg: {kp: 28.1834686013902, kd: 0.2870007207021801}
      stance_knee: {kp: 39.69736896192803, kd: 1.2485405058057601}
      swing_knee: {kp: 2.9187912284456208, kd: 0.12470686205929644}
      stance_ankle: {kp: 34.434329274636376, kd: 0.4489254512234658}
      swing_ankle: {kp: 7.029192516324352, kd: 0.28702220959320723}
      hip_adduction: {kp: 15.420663278788481, kd: 1.0711073435680503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1870255004353765, phi_a_st: -0.44555307584041515, dphi_b: -0.0012871788160725038, dphi_k_st: 0.24406764645482193, dphi_k_sw: 0.05053937948904525, dphi_a_st: 0.16644191962065058, bias: -0.3905011569575083}
      inter_leg: {phi_t_st: 0.026757616142995638, phi_il: 0.1394954838443157, phi_k_st: 0.04988292066242576, phi_k_sw: 0.00781586200058361, phi_a_st: 0.20220582882452323, dphi_il: -0.4199229014496612, bias: 0.49449200182963315}
      stance_knee: {phi_k_st: -0.03511342795949717, dphi_k_st: 0.21604133950655163, bias: 0.06317506863107415}
      swing_knee: {phi_k_sw: 0.11221434893684182, dphi_k_sw: 0.020227562748790204, bias: -0.31591427741546046}
      stance_ankle: {phi_b: -0.1165223658551486, phi_k_st: -0.05075996909224798, phi_a_st: 0.004902993357950662, phi_a_sw: 0.0762427294343567, dphi_t_st: 0.28301308710553585, dphi_il: -0.15356227492133426, dphi_k_st: -0.22836121592988787, dphi_a_st: -0.07209434066840688, dphi_a_sw: 0.012695591248794082, bias: -0.5362802166872849}
      swing_ankle: {phi_a_sw: -0.12412750601629045, dphi_a_sw: -0.012886786892988906, bias: 0.09605799702178039}
      hip_adduction: {phi_a_st: 0.16120504758548507, dphi_a_st: -0.1275985681724299, phi_roll: 0.1518364450536391, phi_yaw: -0.03668432372377379, phi_add: 0.27612842563368456, dphi_roll: 0.2014700422491503, dphi_yaw: 0.08818357431286744, dphi_add: 0.15364211004280584, bias: 0.1855380200038478}

- generation: 1275
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7438883752510511, inter_leg: 0.9033263779808421, stance_knee: 1.0241252141277277, swing_knee: 0.9798265500175578, stance_ankle: 1.1460451512329852, swing_ankle: 1.0360829190868601, hip_adduction: 1.0000873285367886}
    pd_gains:
      upper_body: {kp: 37.065748235615025, kd: 1.2361179615890125}
      inter_leg: {kp: 28.058082487363848, kd: 0.3206456773020021}
      stance_knee: {kp: 39.67622542276501, kd: 1.275545607403537}
      swing_knee: {kp: 2.9233472405889245, kd: 0.14692714266908607}
      stance_ankle: {kp: 34.48459097668622, kd: 0.464387150479755}
      swing_ankle: {kp: 7.016203181262457, kd: 0.2810207509280873}
      hip_adduction: {kp: 15.38048469611792, kd: 1.0689146961007683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1892287084371413, phi_a_st: -0.4883355123376685, dphi_b: -0.03188182215395012, dphi_k_st: 0.2227035529449934, dphi_k_sw: 0.02475296674565967, dphi_a_st: 0.13726738690685097, bias: -0.38137127453402714}
      inter_leg: {phi_t_st: 0.05037536176710096, phi_il: 0.16203664481627, phi_k_st: 0.03714307690535415, phi_k_sw: 0.02022257269053105, phi_a_st: 0.25621730489569483, dphi_il: -0.4276583920862018, bias: 0.48721315328735726}
      stance_knee: {phi_k_st: -0.08132491646342892, dphi_k_st: 0.175008181033879, bias: 0.0875085823023841}
      swing_knee: {phi_k_sw: 0.18113155473396061, dphi_k_sw: -0.01823029018913297, bias: -0.2984254316363351}
      stance_ankle: {phi_b: -0.14877018440843381, phi_k_st: -0.055845875731316975, phi_a_st: 0.03968602389117436, phi_a_sw: 0.06905492325346797, dphi_t_st: 0.16922041904132168, dphi_il: -0.13858043182245086, dphi_k_st: -0.1842006985862354, dphi_a_st: -0.0796959815722919, dphi_a_sw: 0.023458948673829926, bias: -0.5826978809428494}
      swing_ankle: {phi_a_sw: -0.08505413428811762, dphi_a_sw: 0.0009494739742666408, bias: 0.07520574912879836}
      hip_adduction: {phi_a_st: 0.15603466461099452, dphi_a_st: -0.17138676548281942, phi_roll: 0.19399646901105286, phi_yaw: -0.04283839136147599, phi_add: 0.29355241485324984, dphi_roll: 0.2450645256309306, dphi_yaw: 0.07010317664101848, dphi_add: 0.1382518988584456, bias: 0.12079513994120517}

- generation: 1276
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7579245150442321, inter_leg: 1.0074347353753368, stance_knee: 1.039393104610701, swing_knee: 0.9607023859204578, stance_ankle: 1.0970282683030688, swing_ankle: 1.0472237376939546, hip_adduction: 1.016745188736369}
    pd_gains:
      upper_body: {kp: 37.09565857469835, kd: 1.1936074001643713}
      inter_leg: {kp: 28.14147407156244, kd: 0.3001151508240417}
      stance_knee: {kp: 39.70419030395749, kd: 1.2070872309702987}
      swing_knee: {kp: 2.9499655700528846, kd: 0.17614542431830135}
      stance_ankle: {kp: 34.480998037406884, kd: 0.4723124532062716}
      swing_ankle: {kp: 7.038163895440591, kd: 0.26031940104824114}
      hip_adduction: {kp: 15.387939023573143, kd: 1.0918686427656827}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.191482623329073, phi_a_st: -0.48018997707106004, dphi_b: -0.027961386624295387, dphi_k_st: 0.20000903694066496, dphi_k_sw: 0.07559218006356729, dphi_a_st: 0.10929783724972024, bias: -0.3665883293540524}
      inter_leg: {phi_t_st: 0.0747333422298828, phi_il: 0.16329056321528257, phi_k_st: 0.03326683067135698, phi_k_sw: 0.025168275292574784, phi_a_st: 0.2364119127692835, dphi_il: -0.4244210580121209, bias: 0.4896220050604395}
      stance_knee: {phi_k_st: -0.08639557139522411, dphi_k_st: 0.1790838774706202, bias: 0.08264061944592735}
      swing_knee: {phi_k_sw: 0.14836763771195607, dphi_k_sw: -0.005886033433452867, bias: -0.33881742544265636}
      stance_ankle: {phi_b: -0.13716112753327478, phi_k_st: -0.05911182645929134, phi_a_st: -0.0026796665828457706, phi_a_sw: 0.06897335581702398, dphi_t_st: 0.2712368355811668, dphi_il: -0.15303802705047806, dphi_k_st: -0.2345787089782845, dphi_a_st: -0.10203724546878438, dphi_a_sw: 0.06495727195843057, bias: -0.5507674661179354}
      swing_ankle: {phi_a_sw: -0.063128697338783, dphi_a_sw: -0.0003626015106851137, bias: 0.05260810703853292}
      hip_adduction: {phi_a_st: 0.16801247601875136, dphi_a_st: -0.1210200373402172, phi_roll: 0.185644739800669, phi_yaw: -0.04874166553337145, phi_add: 0.28105383250411425, dphi_roll: 0.2257924191219912, dphi_yaw: 0.07513470442312194, dphi_add: 0.1079421450314583, bias: 0.20292694538851674}

- generation: 1277
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7439923914362494, inter_leg: 0.9043796779718706, stance_knee: 1.0246902874331858, swing_knee: 1.0402046560704656, stance_ankle: 1.1008030543167096, swing_ankle: 1.0504947243550085, hip_adduction: 1.0049731947265308}
    pd_gains:
      upper_body: {kp: 37.055551090911585, kd: 1.2184082067766986}
      inter_leg: {kp: 28.08462290458188, kd: 0.28942271980405393}
      stance_knee: {kp: 39.68597889288214, kd: 1.1921605688980286}
      swing_knee: {kp: 2.923631246765208, kd: 0.1444541876744245}
      stance_ankle: {kp: 34.490194183190226, kd: 0.45825750215327304}
      swing_ankle: {kp: 7.013338966920239, kd: 0.25786976225127206}
      hip_adduction: {kp: 15.37956229361694, kd: 1.0718322479239841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18744989819116772, phi_a_st: -0.48438238488128793, dphi_b: -0.015619791605626638, dphi_k_st: 0.20889156682601454, dphi_k_sw: 0.009967252469170058, dphi_a_st: 0.13412627470117455, bias: -0.3742161036207908}
      inter_leg: {phi_t_st: 0.05484953864296218, phi_il: 0.16572908041431486, phi_k_st: 0.025131247922383804, phi_k_sw: 0.019546707174296244, phi_a_st: 0.23972239558712222, dphi_il: -0.41788312738428685, bias: 0.4841225869064592}
      stance_knee: {phi_k_st: -0.08444249587827726, dphi_k_st: 0.208709613450457, bias: 0.07571977470592364}
      swing_knee: {phi_k_sw: 0.1532363623184405, dphi_k_sw: 0.03590595994319078, bias: -0.3082190232101932}
      stance_ankle: {phi_b: -0.16797139302743125, phi_k_st: -0.06814000337279634, phi_a_st: -0.011181756433769398, phi_a_sw: 0.06360513743792301, dphi_t_st: 0.2894327511230201, dphi_il: -0.15175981781608677, dphi_k_st: -0.2035286114667329, dphi_a_st: -0.0748203464190782, dphi_a_sw: 0.0642903736913396, bias: -0.56808510904876}
      swing_ankle: {phi_a_sw: -0.1000371797579049, dphi_a_sw: -0.006933605822747898, bias: 0.05501905745733705}
      hip_adduction: {phi_a_st: 0.15000074547647863, dphi_a_st: -0.14147331573474084, phi_roll: 0.15519020863657154, phi_yaw: -0.04332801628059111, phi_add: 0.29060759237224165, dphi_roll: 0.24526922782738192, dphi_yaw: 0.06954915077538447, dphi_add: 0.10879442366279081, bias: 0.11203490616945565}

- generation: 1278
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8002818136265153, inter_leg: 0.9100839766116715, stance_knee: 1.0227459115143354, swing_knee: 1.0453488907275796, stance_ankle: 1.0755231638639635, swing_ankle: 1.0837982988525146, hip_adduction: 1.0328947440522307}
    pd_gains:
      upper_body: {kp: 37.05817358366105, kd: 1.252399323354986}
      inter_leg: {kp: 28.130828396264747, kd: 0.26335201761053856}
      stance_knee: {kp: 39.64852684310382, kd: 1.2172335833736492}
      swing_knee: {kp: 2.9402499756251497, kd: 0.10636318947770092}
      stance_ankle: {kp: 34.47318431067327, kd: 0.44713327276547}
      swing_ankle: {kp: 7.053838803438508, kd: 0.285778884403801}
      hip_adduction: {kp: 15.36030313786654, kd: 1.040773844839207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18191431930718935, phi_a_st: -0.5013474885883652, dphi_b: -0.032441338837701596, dphi_k_st: 0.225998912536255, dphi_k_sw: 0.07435463255463914, dphi_a_st: 0.11822652259182694, bias: -0.3738203015086408}
      inter_leg: {phi_t_st: 0.11781917706262954, phi_il: 0.17883661268674425, phi_k_st: 0.019965936497856027, phi_k_sw: 0.028263517249497664, phi_a_st: 0.24650480739336186, dphi_il: -0.43192405852251703, bias: 0.5133437454997856}
      stance_knee: {phi_k_st: -0.09317585910339225, dphi_k_st: 0.18508586644974453, bias: 0.08961164950358369}
      swing_knee: {phi_k_sw: 0.14993473330156937, dphi_k_sw: 0.023208452983694138, bias: -0.34142867611114913}
      stance_ankle: {phi_b: -0.17928918045223674, phi_k_st: -0.06763458108728056, phi_a_st: 0.016938504783057973, phi_a_sw: 0.08042617238794991, dphi_t_st: 0.2675800531026551, dphi_il: -0.17187246249309418, dphi_k_st: -0.21345906254648514, dphi_a_st: -0.09325897416297974, dphi_a_sw: 0.05924817660678036, bias: -0.5567569795283942}
      swing_ankle: {phi_a_sw: -0.1331829163893573, dphi_a_sw: -0.013337633786339053, bias: 0.05273876114503829}
      hip_adduction: {phi_a_st: 0.16204968949009105, dphi_a_st: -0.15318499658646284, phi_roll: 0.1607895130650487, phi_yaw: -0.025350604650745727, phi_add: 0.2950598909175922, dphi_roll: 0.20720505287233554, dphi_yaw: 0.06273899667677396, dphi_add: 0.1206987567946916, bias: 0.128791023498982}

- generation: 1279
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8100552393616507, inter_leg: 0.9104570957964585, stance_knee: 1.0209850354789496, swing_knee: 0.9808422472837641, stance_ankle: 1.1027935401546964, swing_ankle: 1.0536708960913321, hip_adduction: 1.00502335407228}
    pd_gains:
      upper_body: {kp: 37.06314300090826, kd: 1.211986894623665}
      inter_leg: {kp: 28.224283703489103, kd: 0.31254108383931806}
      stance_knee: {kp: 39.681033173349945, kd: 1.2166847700942962}
      swing_knee: {kp: 2.9571176829520542, kd: 0.11672302133128164}
      stance_ankle: {kp: 34.44837760040197, kd: 0.43461493671250623}
      swing_ankle: {kp: 7.055580920830751, kd: 0.2934762874100105}
      hip_adduction: {kp: 15.353797728140263, kd: 1.0710936195874516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17311921689078774, phi_a_st: -0.4894075934829536, dphi_b: -0.014609506422374572, dphi_k_st: 0.23440146615712915, dphi_k_sw: 0.00833803454800059, dphi_a_st: 0.13132091968296908, bias: -0.36275701728401405}
      inter_leg: {phi_t_st: 0.04221479620407814, phi_il: 0.16534833176717728, phi_k_st: 0.036524981643803696, phi_k_sw: 0.019542357227976665, phi_a_st: 0.2515022848991242, dphi_il: -0.42399200148627014, bias: 0.4773131358252587}
      stance_knee: {phi_k_st: -0.10729160270911295, dphi_k_st: 0.1732441224158051, bias: 0.08854442514680093}
      swing_knee: {phi_k_sw: 0.1860580025949891, dphi_k_sw: -0.016350131968672865, bias: -0.32186508755698323}
      stance_ankle: {phi_b: -0.1514057137988276, phi_k_st: -0.06283957810658998, phi_a_st: 0.031027557639598247, phi_a_sw: 0.07441383617886994, dphi_t_st: 0.2803630072930889, dphi_il: -0.14100539037663382, dphi_k_st: -0.18697462311166405, dphi_a_st: -0.09802429299825205, dphi_a_sw: 0.04864459132452782, bias: -0.5471325443322012}
      swing_ankle: {phi_a_sw: -0.09324840616117419, dphi_a_sw: 0.015652343487248074, bias: 0.0755931152858633}
      hip_adduction: {phi_a_st: 0.21494758938281816, dphi_a_st: -0.17840295211318954, phi_roll: 0.17664620893560637, phi_yaw: -0.0283873694355525, phi_add: 0.2946517116379612, dphi_roll: 0.20903229012200605, dphi_yaw: 0.06008735451370644, dphi_add: 0.14830994306272463, bias: 0.14475344648741556}

- generation: 1280
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7697552183744646, inter_leg: 1.0155978163761987, stance_knee: 1.035840448757015, swing_knee: 0.9693898472883288, stance_ankle: 1.0689685653685093, swing_ankle: 1.043908119858928, hip_adduction: 1.0413608972152868}
    pd_gains:
      upper_body: {kp: 37.070758390521924, kd: 1.2127870861305061}
      inter_leg: {kp: 28.08577335597759, kd: 0.29636253298732423}
      stance_knee: {kp: 39.68665797953016, kd: 1.1787176924002503}
      swing_knee: {kp: 2.9524990595664025, kd: 0.15017597466813576}
      stance_ankle: {kp: 34.49553742030401, kd: 0.4881942594621233}
      swing_ankle: {kp: 7.038301901621987, kd: 0.28599201211630637}
      hip_adduction: {kp: 15.405908946318705, kd: 1.093034144995092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20037089123691834, phi_a_st: -0.5058767241785321, dphi_b: -0.0164215630318496, dphi_k_st: 0.22376847378857487, dphi_k_sw: 0.018850288739355812, dphi_a_st: 0.1463416891535441, bias: -0.378993943177319}
      inter_leg: {phi_t_st: 0.04995803485871337, phi_il: 0.16769286200317798, phi_k_st: 0.02748890124779058, phi_k_sw: 0.0024046743308969326, phi_a_st: 0.24434345263501459, dphi_il: -0.4130298775165427, bias: 0.4842898938958428}
      stance_knee: {phi_k_st: -0.1098964731677065, dphi_k_st: 0.1810833945245044, bias: 0.08724779668504287}
      swing_knee: {phi_k_sw: 0.1809607412575338, dphi_k_sw: 0.03574626978821445, bias: -0.3285117056732884}
      stance_ankle: {phi_b: -0.16703971810049414, phi_k_st: -0.10246960404453365, phi_a_st: 0.034225180948418005, phi_a_sw: 0.08797084695559021, dphi_t_st: 0.2752851258368544, dphi_il: -0.12510653626734425, dphi_k_st: -0.22810527642830272, dphi_a_st: -0.10002299325837526, dphi_a_sw: 0.03741586975740882, bias: -0.5521960414616639}
      swing_ankle: {phi_a_sw: -0.13174719775231628, dphi_a_sw: -0.002944199724633876, bias: 0.09360345233123168}
      hip_adduction: {phi_a_st: 0.22806368368139285, dphi_a_st: -0.13850444489299282, phi_roll: 0.19277375415084008, phi_yaw: -0.05025784539317222, phi_add: 0.2840696127426984, dphi_roll: 0.2242666976767366, dphi_yaw: 0.06080543433896994, dphi_add: 0.13049303608429474, bias: 0.2014388698786058}

- generation: 1281
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8100150941210551, inter_leg: 0.9230346859020027, stance_knee: 1.0151173474088304, swing_knee: 0.941717748007283, stance_ankle: 1.0611275337384862, swing_ankle: 1.0513168220152025, hip_adduction: 1.0512681258476926}
    pd_gains:
      upper_body: {kp: 37.05934307084159, kd: 1.2115964694429395}
      inter_leg: {kp: 28.22304410590108, kd: 0.3048588629007973}
      stance_knee: {kp: 39.68582875670729, kd: 1.2081082221815904}
      swing_knee: {kp: 2.951245805068892, kd: 0.19205732737815198}
      stance_ankle: {kp: 34.46227954305219, kd: 0.4287240634323286}
      swing_ankle: {kp: 7.060788283488268, kd: 0.26062050176325746}
      hip_adduction: {kp: 15.409884860608543, kd: 1.0979986121129117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18073871600541505, phi_a_st: -0.4752484762755827, dphi_b: -0.02050183422966221, dphi_k_st: 0.24260984032875837, dphi_k_sw: 0.0017594805603503543, dphi_a_st: 0.14110740059071372, bias: -0.3794599527297108}
      inter_leg: {phi_t_st: 0.04042627384642432, phi_il: 0.16302809526345408, phi_k_st: 0.03637448900283072, phi_k_sw: 0.03035556794426754, phi_a_st: 0.24356455788768486, dphi_il: -0.41288712129808164, bias: 0.47546942751517274}
      stance_knee: {phi_k_st: -0.09360494946512743, dphi_k_st: 0.17176810022938077, bias: 0.09128159804614631}
      swing_knee: {phi_k_sw: 0.1392914617718203, dphi_k_sw: 0.02301568296289136, bias: -0.2738452236269634}
      stance_ankle: {phi_b: -0.14765046105458743, phi_k_st: -0.058826946171575245, phi_a_st: 0.0311344798623672, phi_a_sw: 0.08288025039778352, dphi_t_st: 0.29708640895676774, dphi_il: -0.1469379013949596, dphi_k_st: -0.18309628076746554, dphi_a_st: -0.10199834001832742, dphi_a_sw: 0.045526715036154644, bias: -0.538733578838518}
      swing_ankle: {phi_a_sw: -0.08592462370115861, dphi_a_sw: 0.014994776528378375, bias: 0.06854973546508301}
      hip_adduction: {phi_a_st: 0.15854305217921674, dphi_a_st: -0.10059950822116023, phi_roll: 0.17291027317589103, phi_yaw: -0.04614232428095453, phi_add: 0.2814057366521332, dphi_roll: 0.21449138538713983, dphi_yaw: 0.05350944406544947, dphi_add: 0.11961752370065698, bias: 0.2023886824836502}

- generation: 1282
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8155386386260158, inter_leg: 0.8966331041378551, stance_knee: 1.0104533804004883, swing_knee: 0.9801694743448531, stance_ankle: 1.1513608577673036, swing_ankle: 1.0588749390786778, hip_adduction: 0.9940114781435763}
    pd_gains:
      upper_body: {kp: 37.06174523845587, kd: 1.208410191828107}
      inter_leg: {kp: 28.20810078208669, kd: 0.3231928436062601}
      stance_knee: {kp: 39.671213881892896, kd: 1.2671406933024956}
      swing_knee: {kp: 2.9337271393045468, kd: 0.172146713496407}
      stance_ankle: {kp: 34.49902854544898, kd: 0.4692506595680295}
      swing_ankle: {kp: 7.019968536078407, kd: 0.2810160548654268}
      hip_adduction: {kp: 15.403033949762433, kd: 1.079181859754043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17311908238546944, phi_a_st: -0.49159710180739524, dphi_b: -0.016580359338464634, dphi_k_st: 0.19746878935360387, dphi_k_sw: 0.0624402720502948, dphi_a_st: 0.10751529575963406, bias: -0.3704080061272749}
      inter_leg: {phi_t_st: 0.07074103021042316, phi_il: 0.15865317905463958, phi_k_st: 0.04414922770329573, phi_k_sw: 0.016483391001919447, phi_a_st: 0.23314817252146672, dphi_il: -0.4123411831192215, bias: 0.4815389587604873}
      stance_knee: {phi_k_st: -0.10572147387002293, dphi_k_st: 0.16858576121097152, bias: 0.09117808783674419}
      swing_knee: {phi_k_sw: 0.19201196919209604, dphi_k_sw: -0.03218189146418769, bias: -0.3073533408689756}
      stance_ankle: {phi_b: -0.17942955642976502, phi_k_st: -0.06961977499239941, phi_a_st: 0.014642528251296676, phi_a_sw: 0.04878174870466917, dphi_t_st: 0.28194961981487643, dphi_il: -0.1528349867055524, dphi_k_st: -0.21463364201056162, dphi_a_st: -0.09223630258715164, dphi_a_sw: 0.06384999313417698, bias: -0.5556417211477276}
      swing_ankle: {phi_a_sw: -0.06597930680611809, dphi_a_sw: 0.009347050958481786, bias: 0.05795948255553124}
      hip_adduction: {phi_a_st: 0.15907651835454908, dphi_a_st: -0.09389685493961421, phi_roll: 0.15660579433222663, phi_yaw: -0.0432620729879413, phi_add: 0.2956246693995308, dphi_roll: 0.21118613929238178, dphi_yaw: 0.06584111846315308, dphi_add: 0.1536782745788773, bias: 0.20638593332875246}

- generation: 1283
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8087118612491201, inter_leg: 0.8925937953947285, stance_knee: 1.0312555081987334, swing_knee: 0.9611701731957414, stance_ankle: 1.1254237105624953, swing_ankle: 1.050135857746322, hip_adduction: 1.0282247571775247}
    pd_gains:
      upper_body: {kp: 37.01273949763708, kd: 1.2385898177571635}
      inter_leg: {kp: 28.213360069794216, kd: 0.3088220515760667}
      stance_knee: {kp: 39.68862098446187, kd: 1.210595870640447}
      swing_knee: {kp: 2.95988553937424, kd: 0.15795671594488717}
      stance_ankle: {kp: 34.48749129129486, kd: 0.4758265673354978}
      swing_ankle: {kp: 7.035982971964722, kd: 0.268924842102643}
      hip_adduction: {kp: 15.391630593301006, kd: 1.072580485256008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.19241981069713363, phi_a_st: -0.4689673923205441, dphi_b: -0.0032594307480247066, dphi_k_st: 0.22731601367695164, dphi_k_sw: 0.013083078319160028, dphi_a_st: 0.15118570768750086, bias: -0.38691808952118906}
      inter_leg: {phi_t_st: 0.0422777891712156, phi_il: 0.15707870682190794, phi_k_st: 0.04194008799254957, phi_k_sw: 0.0010133969861980188, phi_a_st: 0.2398406033250808, dphi_il: -0.40301750569472605, bias: 0.49564879271573786}
      stance_knee: {phi_k_st: -0.1211987810656151, dphi_k_st: 0.17910127644912202, bias: 0.0704786204743196}
      swing_knee: {phi_k_sw: 0.15473226162383402, dphi_k_sw: -0.02980214097591378, bias: -0.32245181753831226}
      stance_ankle: {phi_b: -0.17288962389803741, phi_k_st: -0.10446835113787734, phi_a_st: 0.054342035307442846, phi_a_sw: 0.05375871676090542, dphi_t_st: 0.2733497957668825, dphi_il: -0.13918340872920268, dphi_k_st: -0.21101384597920747, dphi_a_st: -0.08733199920053011, dphi_a_sw: 0.052138218767376704, bias: -0.5425381631246506}
      swing_ankle: {phi_a_sw: -0.08607343159711241, dphi_a_sw: -0.0017669860408781107, bias: 0.08115560459125734}
      hip_adduction: {phi_a_st: 0.17435125780384692, dphi_a_st: -0.12950810488374617, phi_roll: 0.1465841045589658, phi_yaw: -0.05196815671895844, phi_add: 0.28696624742740195, dphi_roll: 0.2209288475291373, dphi_yaw: 0.06422872191891157, dphi_add: 0.15196035971481503, bias: 0.21677099412880382}

- generation: 1284
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7709547151916689, inter_leg: 1.0170505313871245, stance_knee: 1.0152858792942876, swing_knee: 1.057604606332226, stance_ankle: 1.0787991005605477, swing_ankle: 1.041359105292114, hip_adduction: 1.0329750824992463}
    pd_gains:
      upper_body: {kp: 37.08187141924481, kd: 1.255724450221701}
      inter_leg: {kp: 28.0982406303663, kd: 0.2744698423956124}
      stance_knee: {kp: 39.682000669505236, kd: 1.1842848069210516}
      swing_knee: {kp: 2.9589264402710453, kd: 0.1456906791665123}
      stance_ankle: {kp: 34.43937545477804, kd: 0.4818863248745832}
      swing_ankle: {kp: 7.0609831254067545, kd: 0.2728823685427735}
      hip_adduction: {kp: 15.390166692605892, kd: 1.0933275205785848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.2098059620234891, phi_a_st: -0.5145804011917783, dphi_b: -0.03506464489843224, dphi_k_st: 0.23688939277429913, dphi_k_sw: 0.027558158343362504, dphi_a_st: 0.14953004290047825, bias: -0.36669692823502287}
      inter_leg: {phi_t_st: 0.04801428565770996, phi_il: 0.16678116388328032, phi_k_st: 0.018626412639224335, phi_k_sw: 0.019939315567736884, phi_a_st: 0.2515522555550444, dphi_il: -0.42294791438169266, bias: 0.5156815195535527}
      stance_knee: {phi_k_st: -0.110787132412762, dphi_k_st: 0.15558215015610932, bias: 0.12134592512710894}
      swing_knee: {phi_k_sw: 0.1900439127907791, dphi_k_sw: 0.015728720564184468, bias: -0.3322066157738528}
      stance_ankle: {phi_b: -0.16389853875887297, phi_k_st: -0.07427920573929235, phi_a_st: 0.024758313956036983, phi_a_sw: 0.05131487320750634, dphi_t_st: 0.26260883606574914, dphi_il: -0.11818000037180991, dphi_k_st: -0.24128274246029952, dphi_a_st: -0.10698208595437911, dphi_a_sw: 0.04180613598590168, bias: -0.5689698343524171}
      swing_ankle: {phi_a_sw: -0.11515817576697766, dphi_a_sw: -0.009797995757845176, bias: 0.09342943090534088}
      hip_adduction: {phi_a_st: 0.23082997279321002, dphi_a_st: -0.15370474666676695, phi_roll: 0.15987142064701515, phi_yaw: -0.04188810146607254, phi_add: 0.30199944482752167, dphi_roll: 0.22853415574080665, dphi_yaw: 0.06952574732310646, dphi_add: 0.09103060028028792, bias: 0.1243605531225474}

- generation: 1285
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7486545090982228, inter_leg: 0.9239543822655696, stance_knee: 1.0045125004100965, swing_knee: 1.0611079368468013, stance_ankle: 1.0739483938899952, swing_ankle: 1.027552501222881, hip_adduction: 1.0112083042859181}
    pd_gains:
      upper_body: {kp: 37.017905880574006, kd: 1.2662417669419388}
      inter_leg: {kp: 28.12199053568114, kd: 0.29813525583710004}
      stance_knee: {kp: 39.671542560404376, kd: 1.2125395883099797}
      swing_knee: {kp: 2.9645143047335476, kd: 0.1035282444832148}
      stance_ankle: {kp: 34.48286926687044, kd: 0.47396345521256966}
      swing_ankle: {kp: 7.025824757336077, kd: 0.23062915024190814}
      hip_adduction: {kp: 15.411439796729521, kd: 1.0305036648404877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17448074226365326, phi_a_st: -0.47058528467777627, dphi_b: -0.03601743866226813, dphi_k_st: 0.20375452438630529, dphi_k_sw: 0.017312678028560895, dphi_a_st: 0.14856877473184532, bias: -0.37863418367776275}
      inter_leg: {phi_t_st: 0.05447994065052003, phi_il: 0.14700232875027763, phi_k_st: 0.018807017597979914, phi_k_sw: 0.03574726882577434, phi_a_st: 0.23218495479185675, dphi_il: -0.42412476418821715, bias: 0.4866258079567231}
      stance_knee: {phi_k_st: -0.12474255641240543, dphi_k_st: 0.1774397794961091, bias: 0.06772919201879848}
      swing_knee: {phi_k_sw: 0.188969456292282, dphi_k_sw: 0.03344726076489672, bias: -0.33119927560570706}
      stance_ankle: {phi_b: -0.15969323670678787, phi_k_st: -0.07209119708775873, phi_a_st: 0.049066962395802896, phi_a_sw: 0.07640574738031017, dphi_t_st: 0.2752301896429584, dphi_il: -0.12825935397191504, dphi_k_st: -0.21981792464575095, dphi_a_st: -0.07581922341573859, dphi_a_sw: 0.027038284881298714, bias: -0.5522383132778376}
      swing_ankle: {phi_a_sw: -0.08668936628687351, dphi_a_sw: -0.017590552190104015, bias: 0.08560874483383998}
      hip_adduction: {phi_a_st: 0.17018486729041038, dphi_a_st: -0.11787321402940755, phi_roll: 0.19663463796304803, phi_yaw: -0.05422788587568251, phi_add: 0.2962792811364113, dphi_roll: 0.21434787533037916, dphi_yaw: 0.0633593879759324, dphi_add: 0.10681937815214156, bias: 0.1678278107274041}

- generation: 1286
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.746297695013774, inter_leg: 0.9506630590715393, stance_knee: 1.0138388688397704, swing_knee: 1.058632516327943, stance_ankle: 1.0728683849106486, swing_ankle: 1.038803763291607, hip_adduction: 1.0292694432454133}
    pd_gains:
      upper_body: {kp: 37.01808727387937, kd: 1.258344342830587}
      inter_leg: {kp: 28.139163812065583, kd: 0.2575711243328874}
      stance_knee: {kp: 39.680283703606975, kd: 1.2094273164056255}
      swing_knee: {kp: 2.9114017071759255, kd: 0.17896897524037159}
      stance_ankle: {kp: 34.48072740999629, kd: 0.44504830838134224}
      swing_ankle: {kp: 7.038190390253201, kd: 0.27796261789537136}
      hip_adduction: {kp: 15.373011341067135, kd: 1.0233961032365448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18196453246639224, phi_a_st: -0.4702895998629613, dphi_b: -0.017552136965158963, dphi_k_st: 0.2196656599283336, dphi_k_sw: 0.00026504525744181634, dphi_a_st: 0.1547282360397862, bias: -0.3771110379339913}
      inter_leg: {phi_t_st: 0.01836039305502772, phi_il: 0.17206582927266767, phi_k_st: 0.023989253044024904, phi_k_sw: 0.033783152206891036, phi_a_st: 0.271344509284922, dphi_il: -0.4368624676179339, bias: 0.4655431696321872}
      stance_knee: {phi_k_st: -0.11825005067403987, dphi_k_st: 0.18146058216245003, bias: 0.07745054357575232}
      swing_knee: {phi_k_sw: 0.18883099951576443, dphi_k_sw: 0.01667004424589833, bias: -0.3446758389455505}
      stance_ankle: {phi_b: -0.176151349470897, phi_k_st: -0.08385261138545931, phi_a_st: 0.024937709511254437, phi_a_sw: 0.05954823673108392, dphi_t_st: 0.2757651146821736, dphi_il: -0.1535441352053736, dphi_k_st: -0.18657701831577922, dphi_a_st: -0.09102339666049977, dphi_a_sw: 0.0346874907326294, bias: -0.5726010413994186}
      swing_ankle: {phi_a_sw: -0.1327212810896482, dphi_a_sw: -0.01622806601027794, bias: 0.08646997528498371}
      hip_adduction: {phi_a_st: 0.15143810849685035, dphi_a_st: -0.15882106143110578, phi_roll: 0.16045104465115356, phi_yaw: -0.04695351256885576, phi_add: 0.26874947933978627, dphi_roll: 0.2041894576952271, dphi_yaw: 0.06878057894254629, dphi_add: 0.09699517043904228, bias: 0.10932454697078299}

- generation: 1287
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8128940979769019, inter_leg: 0.9341714090153733, stance_knee: 0.994147508232545, swing_knee: 0.9415024938371295, stance_ankle: 1.0714705282854167, swing_ankle: 1.0559360961605782, hip_adduction: 1.0410495838254463}
    pd_gains:
      upper_body: {kp: 36.999812445807365, kd: 1.2114662374790715}
      inter_leg: {kp: 28.1331139017752, kd: 0.2540067635186597}
      stance_knee: {kp: 39.6936262999548, kd: 1.2144949624313441}
      swing_knee: {kp: 2.966079384673834, kd: 0.17527280574449097}
      stance_ankle: {kp: 34.45024484952729, kd: 0.45697006040251265}
      swing_ankle: {kp: 7.045971361560716, kd: 0.28349169195094476}
      hip_adduction: {kp: 15.413042757589125, kd: 1.0404714864789042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15288946251427207, phi_a_st: -0.48412507484023964, dphi_b: -0.0042314713696377, dphi_k_st: 0.2172666297038903, dphi_k_sw: -0.0017123382173563275, dphi_a_st: 0.13904403390680178, bias: -0.3700035857397446}
      inter_leg: {phi_t_st: 0.09834790003998042, phi_il: 0.1637563832516463, phi_k_st: 0.004959795164958137, phi_k_sw: 0.024832559359055043, phi_a_st: 0.25086144248422715, dphi_il: -0.42686246658530236, bias: 0.5039285370352002}
      stance_knee: {phi_k_st: -0.10270174493829712, dphi_k_st: 0.15302265986012192, bias: 0.08526984600982826}
      swing_knee: {phi_k_sw: 0.1618005180850839, dphi_k_sw: -0.034174315241948944, bias: -0.32342788532718325}
      stance_ankle: {phi_b: -0.16851791796877863, phi_k_st: -0.07875938274568409, phi_a_st: 0.017472111536951374, phi_a_sw: 0.08761207269174748, dphi_t_st: 0.28086020605428097, dphi_il: -0.1348663923572548, dphi_k_st: -0.21102758005472658, dphi_a_st: -0.0893518420837829, dphi_a_sw: 0.03919541597371866, bias: -0.5658076718122281}
      swing_ankle: {phi_a_sw: -0.14244761524097077, dphi_a_sw: -0.008337934145076824, bias: 0.07306075396952498}
      hip_adduction: {phi_a_st: 0.14877824381731136, dphi_a_st: -0.1471995645889616, phi_roll: 0.21091173945725503, phi_yaw: -0.05402677775856026, phi_add: 0.30728056331013415, dphi_roll: 0.19133014554800742, dphi_yaw: 0.07700837606088541, dphi_add: 0.12025693821887398, bias: 0.12281534946336069}

- generation: 1288
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7673885217960792, inter_leg: 1.019251202163929, stance_knee: 0.9969169987933336, swing_knee: 1.0419073510855845, stance_ankle: 1.0728729752221555, swing_ankle: 1.046954658663237, hip_adduction: 1.0187874175604836}
    pd_gains:
      upper_body: {kp: 37.0471395290954, kd: 1.2614174171312775}
      inter_leg: {kp: 28.093292556740565, kd: 0.27319841998985506}
      stance_knee: {kp: 39.68320195819393, kd: 1.1874793609902567}
      swing_knee: {kp: 2.9403613843547527, kd: 0.14496332780994048}
      stance_ankle: {kp: 34.46769176205921, kd: 0.49514701441228876}
      swing_ankle: {kp: 7.0454346165390005, kd: 0.25283325958440384}
      hip_adduction: {kp: 15.389157744689262, kd: 1.0987069756740646}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20197501734412385, phi_a_st: -0.5149736174036404, dphi_b: -0.009872273041681978, dphi_k_st: 0.18681265723903517, dphi_k_sw: 0.0016540940442072594, dphi_a_st: 0.15122204433487482, bias: -0.36300967354588254}
      inter_leg: {phi_t_st: 0.01941212207435358, phi_il: 0.1567428674826126, phi_k_st: 0.017365630254139276, phi_k_sw: 0.01762243616158125, phi_a_st: 0.244027112760729, dphi_il: -0.41795721255793444, bias: 0.5010447553369657}
      stance_knee: {phi_k_st: -0.11587082474927705, dphi_k_st: 0.16286506938536874, bias: 0.08930670645887924}
      swing_knee: {phi_k_sw: 0.17088642428064202, dphi_k_sw: 0.026360865757415225, bias: -0.3227350648522973}
      stance_ankle: {phi_b: -0.155198795403866, phi_k_st: -0.07156866679074675, phi_a_st: 0.011863349088892756, phi_a_sw: 0.04699837635404872, dphi_t_st: 0.280517344106195, dphi_il: -0.1548694223089849, dphi_k_st: -0.23438962076914194, dphi_a_st: -0.09599205079888687, dphi_a_sw: 0.07344412483800425, bias: -0.5729159775725108}
      swing_ankle: {phi_a_sw: -0.12028445326038281, dphi_a_sw: -0.002008879333605735, bias: 0.07640199832314717}
      hip_adduction: {phi_a_st: 0.2317515058398186, dphi_a_st: -0.17083935010317194, phi_roll: 0.1820324979845529, phi_yaw: -0.04180100640286177, phi_add: 0.26833524071581905, dphi_roll: 0.2324915770441486, dphi_yaw: 0.06298541543114798, dphi_add: 0.12018359505446913, bias: 0.10636216733784055}

- generation: 1289
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.765398441369367, inter_leg: 0.902796765506053, stance_knee: 1.0445778052788481, swing_knee: 1.0715868173045322, stance_ankle: 1.0760499040546825, swing_ankle: 1.0602010541358473, hip_adduction: 1.0173427445097656}
    pd_gains:
      upper_body: {kp: 37.08099165204509, kd: 1.25699349970445}
      inter_leg: {kp: 28.150819989222754, kd: 0.2727468267246267}
      stance_knee: {kp: 39.693089915431855, kd: 1.2042404557511648}
      swing_knee: {kp: 2.988349238189549, kd: 0.184537374097677}
      stance_ankle: {kp: 34.489580627556336, kd: 0.4776453719439417}
      swing_ankle: {kp: 7.035575602209077, kd: 0.2859515289105327}
      hip_adduction: {kp: 15.355831206774857, kd: 1.017529803518051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.2041825444053577, phi_a_st: -0.46314938613585827, dphi_b: -0.04050210780445149, dphi_k_st: 0.24463358909733238, dphi_k_sw: -0.004522676481768534, dphi_a_st: 0.15847117742351655, bias: -0.3555196808282058}
      inter_leg: {phi_t_st: 0.03738849578888213, phi_il: 0.17391768004199842, phi_k_st: 0.02561112883393724, phi_k_sw: 0.033581366177101016, phi_a_st: 0.2653031551616464, dphi_il: -0.430768593918491, bias: 0.46587021008737384}
      stance_knee: {phi_k_st: -0.11958890588444651, dphi_k_st: 0.16330684722423264, bias: 0.06345638796813005}
      swing_knee: {phi_k_sw: 0.19960296366295696, dphi_k_sw: 0.027158301726736868, bias: -0.3325662452215695}
      stance_ankle: {phi_b: -0.1722075045083892, phi_k_st: -0.0628489043635309, phi_a_st: 0.016661982138479574, phi_a_sw: 0.05573107207007494, dphi_t_st: 0.2982691634560042, dphi_il: -0.14759369283671964, dphi_k_st: -0.18511794550590893, dphi_a_st: -0.08920144548301617, dphi_a_sw: 0.049944156666426896, bias: -0.5536307909412487}
      swing_ankle: {phi_a_sw: -0.13206760398312364, dphi_a_sw: -0.012113031417498796, bias: 0.0898593048241408}
      hip_adduction: {phi_a_st: 0.14076848477795986, dphi_a_st: -0.15741312659852838, phi_roll: 0.18301945839597505, phi_yaw: -0.048068098268928106, phi_add: 0.26309061000409834, dphi_roll: 0.21665238951342203, dphi_yaw: 0.06190539394208482, dphi_add: 0.08602848207740378, bias: 0.12351239796271711}

- generation: 1290
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7588631001315349, inter_leg: 0.9548677680152967, stance_knee: 1.0445778052788481, swing_knee: 0.9665756267179083, stance_ankle: 1.1096292159705543, swing_ankle: 1.0602010541358473, hip_adduction: 1.0173427445097656}
    pd_gains:
      upper_body: {kp: 37.08099165204509, kd: 1.2646316180825234}
      inter_leg: {kp: 28.150819989222754, kd: 0.2727468267246267}
      stance_knee: {kp: 39.693089915431855, kd: 1.2319003931815027}
      swing_knee: {kp: 2.9885503222723115, kd: 0.184537374097677}
      stance_ankle: {kp: 34.482751984564565, kd: 0.45304082923289435}
      swing_ankle: {kp: 7.024673119294106, kd: 0.2859515289105327}
      hip_adduction: {kp: 15.372945766143316, kd: 1.017529803518051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18172908920458086, phi_a_st: -0.47010753533416677, dphi_b: -0.010341854848917836, dphi_k_st: 0.24463358909733238, dphi_k_sw: -0.004522676481768534, dphi_a_st: 0.1561511363825174, bias: -0.3604998305459182}
      inter_leg: {phi_t_st: 0.015983261847155136, phi_il: 0.18528067651500568, phi_k_st: 0.02561112883393724, phi_k_sw: 0.033581366177101016, phi_a_st: 0.262001221257704, dphi_il: -0.4394726021141223, bias: 0.4612926976598443}
      stance_knee: {phi_k_st: -0.11958890588444651, dphi_k_st: 0.16330684722423264, bias: 0.06345638796813005}
      swing_knee: {phi_k_sw: 0.19960296366295696, dphi_k_sw: 0.027158301726736868, bias: -0.3325662452215695}
      stance_ankle: {phi_b: -0.1722075045083892, phi_k_st: -0.0628489043635309, phi_a_st: 0.036202768932465865, phi_a_sw: 0.07369528416556491, dphi_t_st: 0.2631905181868629, dphi_il: -0.1359720034158701, dphi_k_st: -0.18511794550590893, dphi_a_st: -0.10190105674790373, dphi_a_sw: 0.0507485469330473, bias: -0.5602661202733883}
      swing_ankle: {phi_a_sw: -0.13206760398312364, dphi_a_sw: -0.012113031417498796, bias: 0.0898593048241408}
      hip_adduction: {phi_a_st: 0.15815621513839748, dphi_a_st: -0.18749478031381442, phi_roll: 0.18301945839597505, phi_yaw: -0.048068098268928106, phi_add: 0.26309061000409834, dphi_roll: 0.20454572431496443, dphi_yaw: 0.06190539394208482, dphi_add: 0.08602848207740378, bias: 0.1437023814413667}

- generation: 1291
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7625069089896885, inter_leg: 0.9199629854147724, stance_knee: 0.9938821800035493, swing_knee: 1.0586760318752324, stance_ankle: 1.1376445392069034, swing_ankle: 1.0425795143917518, hip_adduction: 1.0236018992583684}
    pd_gains:
      upper_body: {kp: 37.0157861821408, kd: 1.2710222217151068}
      inter_leg: {kp: 28.208161917660217, kd: 0.2915858198429917}
      stance_knee: {kp: 39.71201696262685, kd: 1.2289017385165983}
      swing_knee: {kp: 2.9926560480111912, kd: 0.09212460410258262}
      stance_ankle: {kp: 34.46680582748564, kd: 0.4452836635762653}
      swing_ankle: {kp: 7.0514337260617825, kd: 0.26636933499279947}
      hip_adduction: {kp: 15.360089017128132, kd: 1.0801972483216513}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1901067966969806, phi_a_st: -0.45514647178343054, dphi_b: 0.0017673742768312228, dphi_k_st: 0.22413136876676962, dphi_k_sw: -0.005080519023020422, dphi_a_st: 0.15902354747199784, bias: -0.37222073408621564}
      inter_leg: {phi_t_st: 0.036916048476304884, phi_il: 0.16816962620402284, phi_k_st: 0.04646832001111681, phi_k_sw: 0.023472614077264815, phi_a_st: 0.24548705807084784, dphi_il: -0.4230560686340497, bias: 0.4838609859463444}
      stance_knee: {phi_k_st: -0.1337742575110717, dphi_k_st: 0.19282838307135583, bias: 0.06536099036599778}
      swing_knee: {phi_k_sw: 0.1956565051090158, dphi_k_sw: 0.018085217248289546, bias: -0.32514365699855374}
      stance_ankle: {phi_b: -0.1616634295830262, phi_k_st: -0.06861661888145212, phi_a_st: 0.05998965880185547, phi_a_sw: 0.05706606265968838, dphi_t_st: 0.24945003095529683, dphi_il: -0.1497453003127699, dphi_k_st: -0.19492532465322496, dphi_a_st: -0.09632704833067154, dphi_a_sw: 0.06997884857181418, bias: -0.5588974980804297}
      swing_ankle: {phi_a_sw: -0.135642169811181, dphi_a_sw: -0.013009045485225634, bias: 0.06640162507350364}
      hip_adduction: {phi_a_st: 0.1411147335246648, dphi_a_st: -0.13892148759036302, phi_roll: 0.1701661610355111, phi_yaw: -0.06216966381476399, phi_add: 0.2798094471734929, dphi_roll: 0.19341275320949172, dphi_yaw: 0.08856875492731574, dphi_add: 0.11407351132389151, bias: 0.11990038267165486}

- generation: 1292
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7532794397418177, inter_leg: 0.932310566490828, stance_knee: 1.009317339805942, swing_knee: 1.0788014311078624, stance_ankle: 1.0743785702197814, swing_ankle: 1.0531360222020723, hip_adduction: 1.0609726066093585}
    pd_gains:
      upper_body: {kp: 37.05069418698116, kd: 1.2139199916369188}
      inter_leg: {kp: 28.23564014692432, kd: 0.3192811750722432}
      stance_knee: {kp: 39.69809289321672, kd: 1.203523223740149}
      swing_knee: {kp: 2.9826334268359274, kd: 0.17786183302606048}
      stance_ankle: {kp: 34.49535336184639, kd: 0.5015457351856127}
      swing_ankle: {kp: 7.021212190904015, kd: 0.23175748856532108}
      hip_adduction: {kp: 15.394595023686026, kd: 1.0501961619555078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.169268660423913, phi_a_st: -0.49515894512366676, dphi_b: 0.005681003480268112, dphi_k_st: 0.18640957064672156, dphi_k_sw: -0.0028532768936276667, dphi_a_st: 0.12007733002450083, bias: -0.37366212277821065}
      inter_leg: {phi_t_st: 0.03628196231143427, phi_il: 0.16466434080178788, phi_k_st: 0.02976153212359391, phi_k_sw: 0.04076627109340777, phi_a_st: 0.24272978999186787, dphi_il: -0.4198579985531913, bias: 0.4727871514687136}
      stance_knee: {phi_k_st: -0.1062308172937903, dphi_k_st: 0.12260450544191312, bias: 0.0685952928416286}
      swing_knee: {phi_k_sw: 0.18790643783179609, dphi_k_sw: -0.03460045766164712, bias: -0.3362588672939185}
      stance_ankle: {phi_b: -0.14490193523073486, phi_k_st: -0.06837038782676837, phi_a_st: 0.037047206999048544, phi_a_sw: 0.05151857879647896, dphi_t_st: 0.27325609563202985, dphi_il: -0.12974647611672677, dphi_k_st: -0.20702880266099513, dphi_a_st: -0.08360525801758091, dphi_a_sw: 0.07092998748792564, bias: -0.5493199826082237}
      swing_ankle: {phi_a_sw: -0.09441533433577982, dphi_a_sw: -0.0127449275504007, bias: 0.07297423573070418}
      hip_adduction: {phi_a_st: 0.13829388913770474, dphi_a_st: -0.1411261040580953, phi_roll: 0.15898456929973132, phi_yaw: -0.0566399967055369, phi_add: 0.2755170183019549, dphi_roll: 0.2138365984709939, dphi_yaw: 0.057819851153710564, dphi_add: 0.16123327174432825, bias: 0.20425963090359087}

- generation: 1293
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7614481034315838, inter_leg: 1.0191496467900252, stance_knee: 0.9738093891127048, swing_knee: 0.9409567595339395, stance_ankle: 1.0767319602577534, swing_ankle: 1.0474662014819833, hip_adduction: 1.0222500927093143}
    pd_gains:
      upper_body: {kp: 37.03429254338362, kd: 1.2540242701778423}
      inter_leg: {kp: 28.102824248375594, kd: 0.2817579783309582}
      stance_knee: {kp: 39.70732041978524, kd: 1.1895531214823931}
      swing_knee: {kp: 2.9810088488602076, kd: 0.16754272015275018}
      stance_ankle: {kp: 34.451758161110064, kd: 0.48625019633617217}
      swing_ankle: {kp: 7.028496229154375, kd: 0.2665813368122402}
      hip_adduction: {kp: 15.322077004979382, kd: 1.1140092448563204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20268955208052183, phi_a_st: -0.45389818855481906, dphi_b: -0.022924485898290825, dphi_k_st: 0.19188299606159342, dphi_k_sw: 0.025296811223746874, dphi_a_st: 0.1404434914194781, bias: -0.3643620526773775}
      inter_leg: {phi_t_st: 0.031057878181385657, phi_il: 0.1648022708456568, phi_k_st: 0.013587737845194677, phi_k_sw: 0.037515665795951086, phi_a_st: 0.261646425333536, dphi_il: -0.39654156313645766, bias: 0.48572975553946157}
      stance_knee: {phi_k_st: -0.10837681246321415, dphi_k_st: 0.13253209501067312, bias: 0.06846928033962825}
      swing_knee: {phi_k_sw: 0.20156017920381378, dphi_k_sw: -0.02532127504553415, bias: -0.344145001129803}
      stance_ankle: {phi_b: -0.12879514979811857, phi_k_st: -0.06908360865313512, phi_a_st: 0.02366331263543937, phi_a_sw: 0.05321470779148191, dphi_t_st: 0.27011084256606543, dphi_il: -0.14354640633112573, dphi_k_st: -0.251522945715061, dphi_a_st: -0.07742080464092914, dphi_a_sw: 0.052408211138750944, bias: -0.576423101350496}
      swing_ankle: {phi_a_sw: -0.10168963932882091, dphi_a_sw: -0.012634484515956567, bias: 0.07361340775138624}
      hip_adduction: {phi_a_st: 0.1537368275477555, dphi_a_st: -0.1393957874347505, phi_roll: 0.16220237214775862, phi_yaw: -0.04801194208027357, phi_add: 0.27010506320824273, dphi_roll: 0.18317968468464763, dphi_yaw: 0.06217218149476924, dphi_add: 0.16423767335634842, bias: 0.08699246338102336}

- generation: 1294
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7753145003348489, inter_leg: 0.9261911664330502, stance_knee: 1.0669983725724916, swing_knee: 1.0713462648553254, stance_ankle: 1.0703475134325862, swing_ankle: 1.047606261779356, hip_adduction: 0.9935972934283955}
    pd_gains:
      upper_body: {kp: 36.999160233901826, kd: 1.2063346364745837}
      inter_leg: {kp: 28.15131936185491, kd: 0.27357115765998596}
      stance_knee: {kp: 39.602955504720285, kd: 1.2277823507661534}
      swing_knee: {kp: 2.991030766070476, kd: 0.14376077221468586}
      stance_ankle: {kp: 34.500935285541594, kd: 0.5008467795250363}
      swing_ankle: {kp: 7.028106347545015, kd: 0.24815304169562838}
      hip_adduction: {kp: 15.355462375839124, kd: 1.0217462777555844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1788745271965531, phi_a_st: -0.47189247672020646, dphi_b: -0.04017915457815448, dphi_k_st: 0.25265551049726254, dphi_k_sw: 0.0005390979047981441, dphi_a_st: 0.14327297770686293, bias: -0.36578223701460605}
      inter_leg: {phi_t_st: 0.0457212209569859, phi_il: 0.1631623399683982, phi_k_st: 0.0331974511260555, phi_k_sw: 0.008319679498556793, phi_a_st: 0.25695660948777455, dphi_il: -0.4506091493338836, bias: 0.4764324039129414}
      stance_knee: {phi_k_st: -0.09648449397583791, dphi_k_st: 0.15480783158105715, bias: 0.05995454245018331}
      swing_knee: {phi_k_sw: 0.16888330748835376, dphi_k_sw: 0.02988770147763578, bias: -0.3424448595294118}
      stance_ankle: {phi_b: -0.16215293681525705, phi_k_st: -0.065515492006679, phi_a_st: 0.03352915147394429, phi_a_sw: 0.060107065645240945, dphi_t_st: 0.2786038344023567, dphi_il: -0.15496418133307505, dphi_k_st: -0.21291683756640548, dphi_a_st: -0.09448118633871513, dphi_a_sw: 0.06556639265520929, bias: -0.5674847898543748}
      swing_ankle: {phi_a_sw: -0.11801476090353467, dphi_a_sw: -0.01968792745052799, bias: 0.08548259480019642}
      hip_adduction: {phi_a_st: 0.16248978278484727, dphi_a_st: -0.20268913100356725, phi_roll: 0.16560629244837669, phi_yaw: -0.03819552726221845, phi_add: 0.24484737655885128, dphi_roll: 0.21354649764665606, dphi_yaw: 0.06258693932529398, dphi_add: 0.12312424868732035, bias: 0.13071629481055963}

- generation: 1295
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7712095677173979, inter_leg: 0.9390854908293887, stance_knee: 1.069085696874928, swing_knee: 1.0886551368137851, stance_ankle: 1.0595265998495418, swing_ankle: 1.0388592284343066, hip_adduction: 0.9929006574314694}
    pd_gains:
      upper_body: {kp: 37.046890822905226, kd: 1.1983239656214835}
      inter_leg: {kp: 28.204136037826256, kd: 0.27615623600778905}
      stance_knee: {kp: 39.60470114951012, kd: 1.203164699153179}
      swing_knee: {kp: 2.986557997899923, kd: 0.13376994115141833}
      stance_ankle: {kp: 34.48374546263606, kd: 0.4738436540775058}
      swing_ankle: {kp: 7.018190889704851, kd: 0.2509733051303999}
      hip_adduction: {kp: 15.366057624186068, kd: 1.022100795544492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18032072385419742, phi_a_st: -0.47449789392880565, dphi_b: -0.030853854493951196, dphi_k_st: 0.2636479093889309, dphi_k_sw: 0.011713415422155728, dphi_a_st: 0.11040082550139008, bias: -0.38795019842240414}
      inter_leg: {phi_t_st: 0.036518348527304394, phi_il: 0.15379427509376387, phi_k_st: 0.035942507928462895, phi_k_sw: 0.013672892986438371, phi_a_st: 0.2446312260290214, dphi_il: -0.41965510839545284, bias: 0.4764984728347312}
      stance_knee: {phi_k_st: -0.11224267964030714, dphi_k_st: 0.1545353768984974, bias: 0.05657867875644157}
      swing_knee: {phi_k_sw: 0.1787936140869496, dphi_k_sw: 0.03172514742838236, bias: -0.33578673429805544}
      stance_ankle: {phi_b: -0.16577751912417832, phi_k_st: -0.0668567483930297, phi_a_st: -0.0007801037664908628, phi_a_sw: 0.06929937066563052, dphi_t_st: 0.26661828583906205, dphi_il: -0.16739496840277923, dphi_k_st: -0.203612736126497, dphi_a_st: -0.10083884169503154, dphi_a_sw: 0.049507211671272824, bias: -0.5697904909476653}
      swing_ankle: {phi_a_sw: -0.14247711779741104, dphi_a_sw: -0.026825213005802876, bias: 0.06231377410638922}
      hip_adduction: {phi_a_st: 0.16309082890095303, dphi_a_st: -0.20788321437239388, phi_roll: 0.16355809759254455, phi_yaw: -0.05675514821476155, phi_add: 0.2324702590175092, dphi_roll: 0.21589817107115122, dphi_yaw: 0.0691128502363168, dphi_add: 0.0981848245468699, bias: 0.15742794972087265}

- generation: 1296
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.751632167107827, inter_leg: 0.9468334165099306, stance_knee: 1.0250683773784344, swing_knee: 0.9742592870687579, stance_ankle: 1.0687301646275704, swing_ankle: 1.0596275107744917, hip_adduction: 1.01256722776598}
    pd_gains:
      upper_body: {kp: 37.01885464201263, kd: 1.2028106117258424}
      inter_leg: {kp: 28.199341642876174, kd: 0.2678115430700357}
      stance_knee: {kp: 39.61091715251977, kd: 1.2425161176057344}
      swing_knee: {kp: 2.9907935863469177, kd: 0.1316867745030228}
      stance_ankle: {kp: 34.47806371611981, kd: 0.4915820623015987}
      swing_ankle: {kp: 7.031093290400085, kd: 0.269633437238586}
      hip_adduction: {kp: 15.38817558770564, kd: 1.0824793277181441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1753224340551207, phi_a_st: -0.4894966695779448, dphi_b: -0.01750013727418216, dphi_k_st: 0.19746629580381164, dphi_k_sw: 0.019103639608861155, dphi_a_st: 0.10567706142655607, bias: -0.36687664984842966}
      inter_leg: {phi_t_st: 0.03923588729222989, phi_il: 0.17602066815731784, phi_k_st: -0.0025354565832883605, phi_k_sw: 0.05767090644142146, phi_a_st: 0.2625476344522475, dphi_il: -0.4221382235542377, bias: 0.4861501646934149}
      stance_knee: {phi_k_st: -0.09904444398447845, dphi_k_st: 0.15195135008611182, bias: 0.0576931711650513}
      swing_knee: {phi_k_sw: 0.16858389645470842, dphi_k_sw: 0.02571030798952576, bias: -0.34054208594639845}
      stance_ankle: {phi_b: -0.1633436958278844, phi_k_st: -0.07646014974158535, phi_a_st: 0.024116121875420837, phi_a_sw: 0.042616326204417826, dphi_t_st: 0.27139659541780914, dphi_il: -0.1730293158289132, dphi_k_st: -0.1970866486484558, dphi_a_st: -0.08793911795978734, dphi_a_sw: 0.06624866452405974, bias: -0.5501599725935002}
      swing_ankle: {phi_a_sw: -0.12114289978696798, dphi_a_sw: 0.037598827925127296, bias: 0.09032890697597579}
      hip_adduction: {phi_a_st: 0.1663200211949511, dphi_a_st: -0.18832595894723125, phi_roll: 0.1544659407126366, phi_yaw: -0.043199832509014005, phi_add: 0.24806097920206205, dphi_roll: 0.22524054650962, dphi_yaw: 0.0633696440673496, dphi_add: 0.15558504865199987, bias: 0.1420064479168454}

- generation: 1297
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.763809388014389, inter_leg: 0.9356647909104906, stance_knee: 1.0197951137732717, swing_knee: 1.087209578020506, stance_ankle: 1.0644150746315757, swing_ankle: 1.086175924817022, hip_adduction: 0.9930289300358645}
    pd_gains:
      upper_body: {kp: 37.010534795413626, kd: 1.210627333522268}
      inter_leg: {kp: 28.205235102166167, kd: 0.2699374770006008}
      stance_knee: {kp: 39.71688391532238, kd: 1.2359105316946362}
      swing_knee: {kp: 2.963036870136731, kd: 0.12678352092747186}
      stance_ankle: {kp: 34.4849439969314, kd: 0.49305058386380035}
      swing_ankle: {kp: 7.020984567080087, kd: 0.2641688029308215}
      hip_adduction: {kp: 15.380425171567303, kd: 1.032695693271647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.20567076205895674, phi_a_st: -0.4700548390032691, dphi_b: -0.03810726349258745, dphi_k_st: 0.17363400527956938, dphi_k_sw: 0.0024997090593327324, dphi_a_st: 0.12031943304338963, bias: -0.366773068983079}
      inter_leg: {phi_t_st: 0.03660282973332652, phi_il: 0.1755985716733018, phi_k_st: -0.0031391330144606485, phi_k_sw: 0.04344784729216407, phi_a_st: 0.2541939329578219, dphi_il: -0.43491367371226125, bias: 0.5041491502989361}
      stance_knee: {phi_k_st: -0.11757317277504752, dphi_k_st: 0.18279938648224514, bias: 0.06446341488834163}
      swing_knee: {phi_k_sw: 0.19036181881031408, dphi_k_sw: 0.027949393172257836, bias: -0.3471648068496283}
      stance_ankle: {phi_b: -0.15766872083454256, phi_k_st: -0.0716267757751142, phi_a_st: 0.0229959711818018, phi_a_sw: 0.06211300172358126, dphi_t_st: 0.27619946527675654, dphi_il: -0.12869328391611537, dphi_k_st: -0.19086106687103999, dphi_a_st: -0.09126043800638034, dphi_a_sw: 0.06162209127569513, bias: -0.5419014748692115}
      swing_ankle: {phi_a_sw: -0.11652517311229617, dphi_a_sw: -0.02286846293318602, bias: 0.07702673784536541}
      hip_adduction: {phi_a_st: 0.1663760880698593, dphi_a_st: -0.1550217197781259, phi_roll: 0.1716503556854621, phi_yaw: -0.04608012945063123, phi_add: 0.27381317587422516, dphi_roll: 0.21680292333079162, dphi_yaw: 0.04439973026422805, dphi_add: 0.10995956198359036, bias: 0.16510608096276386}

- generation: 1298
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7503127070618151, inter_leg: 0.9232062720004736, stance_knee: 1.0639393189564819, swing_knee: 0.9707668155894368, stance_ankle: 1.0716088245716715, swing_ankle: 1.0455919074099944, hip_adduction: 1.0260980387728917}
    pd_gains:
      upper_body: {kp: 37.0167590656723, kd: 1.2437624832905676}
      inter_leg: {kp: 28.192330095546968, kd: 0.2680713514277345}
      stance_knee: {kp: 39.64446197778883, kd: 1.176138619976233}
      swing_knee: {kp: 3.0050210939229123, kd: 0.17555478467829305}
      stance_ankle: {kp: 34.486143848269506, kd: 0.5054526648925637}
      swing_ankle: {kp: 7.025407254186152, kd: 0.287578224418095}
      hip_adduction: {kp: 15.38389211320074, kd: 1.0197740573020448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.18822514185575367, phi_a_st: -0.520140750307373, dphi_b: -0.01313122232894252, dphi_k_st: 0.24280662639764275, dphi_k_sw: 0.03142868403800474, dphi_a_st: 0.13848788995050826, bias: -0.36821241990647113}
      inter_leg: {phi_t_st: 0.05325769053827976, phi_il: 0.1707824338826671, phi_k_st: 0.009928322623362282, phi_k_sw: 0.039310293323737644, phi_a_st: 0.2499662290259377, dphi_il: -0.4568601905352508, bias: 0.47489261238646546}
      stance_knee: {phi_k_st: -0.09586906553550051, dphi_k_st: 0.1553866311423243, bias: 0.06022989770859042}
      swing_knee: {phi_k_sw: 0.19993248068164046, dphi_k_sw: 0.01938484861080955, bias: -0.3483284040458396}
      stance_ankle: {phi_b: -0.13725282583379775, phi_k_st: -0.08820722930250192, phi_a_st: 0.026421702713590192, phi_a_sw: 0.0485648056959121, dphi_t_st: 0.2808527751048031, dphi_il: -0.12603527482495008, dphi_k_st: -0.19964601511263383, dphi_a_st: -0.09706518304390933, dphi_a_sw: 0.07040825456914386, bias: -0.5495438752083711}
      swing_ankle: {phi_a_sw: -0.08270394918433462, dphi_a_sw: -0.032065603092202466, bias: 0.07657250646331867}
      hip_adduction: {phi_a_st: 0.15896384163857794, dphi_a_st: -0.19676175768254284, phi_roll: 0.17565499114793587, phi_yaw: -0.02476165420129212, phi_add: 0.28576957682797816, dphi_roll: 0.21970783617313988, dphi_yaw: 0.06347132079808314, dphi_add: 0.09721286747682836, bias: 0.16249907979300854}

- generation: 1299
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.7594338002342009, inter_leg: 0.9308838516129182, stance_knee: 1.0566336113770443, swing_knee: 0.9580763100830381, stance_ankle: 1.059239761660925, swing_ankle: 1.0458378928680494, hip_adduction: 1.0125444206024465}
    pd_gains:
      upper_body: {kp: 37.03295810241582, kd: 1.250270789238029}
      inter_leg: {kp: 28.06999970556485, kd: 0.28229433898563955}
      stance_knee: {kp: 39.66664152776003, kd: 1.2351300041796327}
      swing_knee: {kp: 2.978701377707981, kd: 0.15952074403897917}
      stance_ankle: {kp: 34.45200779858399, kd: 0.5127973890901328}
      swing_ankle: {kp: 7.017925066313707, kd: 0.2838575233154861}
      hip_adduction: {kp: 15.381726500180084, kd: 1.0382717686882936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.17406560229898715, phi_a_st: -0.5264078549021619, dphi_b: -0.009364102066019075, dphi_k_st: 0.18929938150017284, dphi_k_sw: -2.5884139265284958e-05, dphi_a_st: 0.15396723655341804, bias: -0.38620730932197966}
      inter_leg: {phi_t_st: 0.04284099999557468, phi_il: 0.1724218636593334, phi_k_st: -0.0036069602787782333, phi_k_sw: 0.049674372280361506, phi_a_st: 0.2687246859742677, dphi_il: -0.41643092342643534, bias: 0.4958453317012613}
      stance_knee: {phi_k_st: -0.11880728195514026, dphi_k_st: 0.18511453699545255, bias: 0.0615699896176959}
      swing_knee: {phi_k_sw: 0.18211779368470307, dphi_k_sw: 0.027882844476418624, bias: -0.3301976230968259}
      stance_ankle: {phi_b: -0.14551741601170176, phi_k_st: -0.08671817216563618, phi_a_st: 0.02107318202598823, phi_a_sw: 0.05741194230666319, dphi_t_st: 0.25169144661485804, dphi_il: -0.14844068278078282, dphi_k_st: -0.20153185520828015, dphi_a_st: -0.07697933088226909, dphi_a_sw: 0.06616301154496362, bias: -0.5362194168408266}
      swing_ankle: {phi_a_sw: -0.11947182227119611, dphi_a_sw: -0.008138213179757563, bias: 0.07360417842814002}
      hip_adduction: {phi_a_st: 0.1758126068326374, dphi_a_st: -0.160328030323244, phi_roll: 0.1790800707487942, phi_yaw: -0.03843951753221971, phi_add: 0.29717479412427505, dphi_roll: 0.19512165442707716, dphi_yaw: 0.06702350336372863, dphi_add: 0.11010140323920026, bias: 0.11797026630598056}

