lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 33
generation: 533
evaluations: 79950
generation_rows: 533
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594, 76.79395797708295, 76.71227497617825, 76.26248111503318, 75.75043936435485, 78.46803459865669, 77.16826373249474, 76.41850993832864, 76.46986026294327, 76.40251596138414, 76.8743561573685, 76.87924711672665, 76.48039568467246, 76.44869238664826, 75.9219228344134, 77.61032351598719, 77.07616797324978, 76.52889789479354, 77.403443166427, 75.95328022848585, 76.01979220222985, 77.1685915517181, 75.60592998335811, 76.72727849888054, 76.73475247748897]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528, 529, 530, 531, 532]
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
    learning_rates: {upper_body: 0.9590401533676014, inter_leg: 1.0479697368338332, stance_knee: 1.0471355268140778, swing_knee: 1.0950075000553168, stance_ankle: 0.9892414850565282, swing_ankle: 0.9265355989476435, hip_adduction: 1.03006057733819}
    pd_gains:
      upper_body: {kp: 36.773586651249225, kd: 1.111420836124417}
      inter_leg: {kp: 28.156372310341553, kd: 0.30169379559645393}
      stance_knee: {kp: 39.65648774608582, kd: 1.0981695426150173}
      swing_knee: {kp: 2.547171933839983, kd: 0.048846731153015785}
      stance_ankle: {kp: 34.3449855236599, kd: 0.4405938411152143}
      swing_ankle: {kp: 6.656879557539397, kd: 0.3455983432600605}
      hip_adduction: {kp: 15.622203684777581, kd: 1.1304501483778326}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1356818576896295, phi_a_st: 0.07034902829171245, dphi_b: -0.17134673610045056, dphi_k_st: 0.1571436485519484, dphi_k_sw: 0.08296378354907559, dphi_a_st: 0.018931339428312866, bias: -0.2677405125651596}
      inter_leg: {phi_t_st: 0.21438590676150696, phi_il: -0.07864333903135619, phi_k_st: 0.06960051281728821, phi_k_sw: -0.10150301095047252, phi_a_st: 0.13636438242767104, dphi_il: -0.4054162869517455, bias: 0.8029861760066275}
      stance_knee: {phi_k_st: -0.016026929977430555, dphi_k_st: -0.03315497038025212, bias: 0.02440427689077132}
      swing_knee: {phi_k_sw: 0.1323352930124309, dphi_k_sw: 0.01452447095722351, bias: -0.19336247129419862}
      stance_ankle: {phi_b: 0.0935942966399386, phi_k_st: -0.0021149710953437643, phi_a_st: 0.16964781742210158, phi_a_sw: 0.14587581098532057, dphi_t_st: 0.046968197299415315, dphi_il: 0.09989841085753458, dphi_k_st: -0.10536352401064428, dphi_a_st: 0.024240783632070797, dphi_a_sw: 0.017665281538620452, bias: -0.40958539507772734}
      swing_ankle: {phi_a_sw: 0.02525736709488082, dphi_a_sw: 0.19203662621028536, bias: 0.026080276274795013}
      hip_adduction: {phi_a_st: 0.0602245954803207, dphi_a_st: 0.056540769446738325, phi_roll: 0.0647938615797168, phi_yaw: -0.06901313025441796, phi_add: 0.17298378605880382, dphi_roll: 0.39708038730976203, dphi_yaw: 0.07216513461923357, dphi_add: -0.013823837130767392, bias: 0.15164575158358687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9680826621129939, inter_leg: 1.050123921324476, stance_knee: 1.064724814539224, swing_knee: 1.054310535967942, stance_ankle: 0.950085743375897, swing_ankle: 0.8663111733629336, hip_adduction: 1.0253330351100955}
    pd_gains:
      upper_body: {kp: 36.76203061794754, kd: 1.0869518013257908}
      inter_leg: {kp: 28.092135364590497, kd: 0.3235781420831661}
      stance_knee: {kp: 39.59916265651815, kd: 1.0699428802926059}
      swing_knee: {kp: 2.5564757759179626, kd: 0.06235449883102109}
      stance_ankle: {kp: 34.330863520316136, kd: 0.45433927094662524}
      swing_ankle: {kp: 6.655052846605233, kd: 0.36132236274881274}
      hip_adduction: {kp: 15.632530605756939, kd: 1.1405078047569654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14465903623940254, phi_a_st: 0.061991287993992186, dphi_b: -0.19405920317019068, dphi_k_st: 0.12846915143817217, dphi_k_sw: 0.11141171072469086, dphi_a_st: 0.05678917886225025, bias: -0.2644967674948}
      inter_leg: {phi_t_st: 0.22178057982504448, phi_il: -0.07131592388464875, phi_k_st: 0.045683573808602135, phi_k_sw: -0.10713504557225038, phi_a_st: 0.11966589300296533, dphi_il: -0.41538678618320735, bias: 0.790289120585065}
      stance_knee: {phi_k_st: -0.034300774996231034, dphi_k_st: -0.04082962416965609, bias: 0.029211143788771297}
      swing_knee: {phi_k_sw: 0.12416067554245562, dphi_k_sw: 0.005243949764188486, bias: -0.17699102812804476}
      stance_ankle: {phi_b: 0.10509833767581517, phi_k_st: 0.005451203484304267, phi_a_st: 0.15628447461323697, phi_a_sw: 0.1419014317887226, dphi_t_st: 0.05871976725982469, dphi_il: 0.11080813250937939, dphi_k_st: -0.10175691306990932, dphi_a_st: 0.03616154542305698, dphi_a_sw: 0.03097538623189674, bias: -0.4132861289273353}
      swing_ankle: {phi_a_sw: 0.08081305153768886, dphi_a_sw: 0.15238898707677398, bias: 0.04976387279235704}
      hip_adduction: {phi_a_st: 0.06024432144631281, dphi_a_st: 0.0383598220321713, phi_roll: 0.02522362141057954, phi_yaw: -0.0926238980775724, phi_add: 0.1237897264872177, dphi_roll: 0.39305588105111455, dphi_yaw: 0.1136149639439412, dphi_add: 0.006250876818605417, bias: 0.1676032662443802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174032574210838, inter_leg: 1.0529066872550719, stance_knee: 1.0211592019781972, swing_knee: 1.0854156496675997, stance_ankle: 0.9730781082618257, swing_ankle: 0.8874131905280087, hip_adduction: 1.0338992860042657}
    pd_gains:
      upper_body: {kp: 36.74562011021135, kd: 1.0834345992832641}
      inter_leg: {kp: 28.146052588254257, kd: 0.30509543816049717}
      stance_knee: {kp: 39.650474676733126, kd: 1.0926588696389907}
      swing_knee: {kp: 2.533868846705877, kd: 0.0561165642820276}
      stance_ankle: {kp: 34.34219667232199, kd: 0.44852927676235715}
      swing_ankle: {kp: 6.65355506410034, kd: 0.3547489419276768}
      hip_adduction: {kp: 15.620658241689096, kd: 1.1265102513523533}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13083306740095, phi_a_st: 0.06556715474563676, dphi_b: -0.1695583635100911, dphi_k_st: 0.16855769159407918, dphi_k_sw: 0.08772294918487879, dphi_a_st: 0.030926285010386384, bias: -0.2608250307023351}
      inter_leg: {phi_t_st: 0.21717220471997875, phi_il: -0.07975910699203884, phi_k_st: 0.08104830908738601, phi_k_sw: -0.10440694008881726, phi_a_st: 0.15103379133286135, dphi_il: -0.4080124736322341, bias: 0.7795265649583264}
      stance_knee: {phi_k_st: -0.02618944978708189, dphi_k_st: -0.0294243027868117, bias: 0.02893410755378279}
      swing_knee: {phi_k_sw: 0.15527748238108458, dphi_k_sw: 0.008994232977534615, bias: -0.22238854792725954}
      stance_ankle: {phi_b: 0.10119062253231235, phi_k_st: 0.005200223166308067, phi_a_st: 0.18218530952155257, phi_a_sw: 0.13159877995476593, dphi_t_st: 0.039727561486150156, dphi_il: 0.10168929622936129, dphi_k_st: -0.10250040131115107, dphi_a_st: 0.024361684379887817, dphi_a_sw: 0.018746640920196546, bias: -0.4118876987835709}
      swing_ankle: {phi_a_sw: 0.017342347854074982, dphi_a_sw: 0.19506790818266395, bias: 0.04256219320973962}
      hip_adduction: {phi_a_st: 0.04736389692156104, dphi_a_st: 0.03765092695513337, phi_roll: 0.05754221024984404, phi_yaw: -0.06646263217451547, phi_add: 0.17797616787437376, dphi_roll: 0.37177893873973755, dphi_yaw: 0.08283942539040341, dphi_add: -0.007948125789481954, bias: 0.15226110622944627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9228468090882038, inter_leg: 1.0396048945647092, stance_knee: 1.0134190592997951, swing_knee: 1.0751356065463114, stance_ankle: 0.9871686549780171, swing_ankle: 0.9117040342797691, hip_adduction: 1.046856856234253}
    pd_gains:
      upper_body: {kp: 36.75888978255614, kd: 1.0892185815492208}
      inter_leg: {kp: 28.141605707648, kd: 0.33151731679965313}
      stance_knee: {kp: 39.62485042455474, kd: 1.099638826679397}
      swing_knee: {kp: 2.522331903201805, kd: 0.04622983485554551}
      stance_ankle: {kp: 34.322258777886404, kd: 0.41938715895832934}
      swing_ankle: {kp: 6.664568225481693, kd: 0.4186079868761986}
      hip_adduction: {kp: 15.63541321368941, kd: 1.1375863187154105}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13688520727715814, phi_a_st: 0.0742066301231781, dphi_b: -0.17573484700315006, dphi_k_st: 0.16492128760289937, dphi_k_sw: 0.0658309170433175, dphi_a_st: 0.019872250661533402, bias: -0.26799891761616806}
      inter_leg: {phi_t_st: 0.20367221522301918, phi_il: -0.0749001394936745, phi_k_st: 0.046950767258903424, phi_k_sw: -0.11484422438409089, phi_a_st: 0.11459564422387304, dphi_il: -0.4124215869064853, bias: 0.8160780680654983}
      stance_knee: {phi_k_st: -0.041551705479211144, dphi_k_st: 0.01127004689513409, bias: 0.058644935423010455}
      swing_knee: {phi_k_sw: 0.12677101835613233, dphi_k_sw: -0.0015175116703826392, bias: -0.2209604350236717}
      stance_ankle: {phi_b: 0.10746659016539446, phi_k_st: -0.0010496134409375263, phi_a_st: 0.17364339917740737, phi_a_sw: 0.13725492790535715, dphi_t_st: 0.04054833464946864, dphi_il: 0.09500906226689121, dphi_k_st: -0.09163570031481627, dphi_a_st: 0.03973229246023092, dphi_a_sw: 0.024194363208169298, bias: -0.3893298233924338}
      swing_ankle: {phi_a_sw: 0.02420110239117154, dphi_a_sw: 0.1880552112537406, bias: 0.025817080425301134}
      hip_adduction: {phi_a_st: 0.055344859805469854, dphi_a_st: 0.04617974935479165, phi_roll: 0.04850257419143637, phi_yaw: -0.08856230720246942, phi_add: 0.1742009057745027, dphi_roll: 0.3435214360998867, dphi_yaw: 0.06778740593695173, dphi_add: -0.022229489773167813, bias: 0.1701239106325559}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9504374328519093, inter_leg: 1.0292071509037084, stance_knee: 1.0448840299534496, swing_knee: 1.0501418671004616, stance_ankle: 0.9989517429471759, swing_ankle: 0.8900406271549627, hip_adduction: 1.0352837478435843}
    pd_gains:
      upper_body: {kp: 36.7374824968892, kd: 1.0892718179493517}
      inter_leg: {kp: 28.142416722383587, kd: 0.3047221169772873}
      stance_knee: {kp: 39.60752061151693, kd: 1.0919758455419613}
      swing_knee: {kp: 2.577957692491503, kd: 0.06522579667221992}
      stance_ankle: {kp: 34.32417038726782, kd: 0.4337952973162144}
      swing_ankle: {kp: 6.652315582584126, kd: 0.40459483161777443}
      hip_adduction: {kp: 15.6314085739638, kd: 1.1211857282258286}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1303500185307598, phi_a_st: 0.07041002185281621, dphi_b: -0.15346836619959492, dphi_k_st: 0.1530065882574192, dphi_k_sw: 0.06753955145385314, dphi_a_st: 0.013978347074366584, bias: -0.2622691177351756}
      inter_leg: {phi_t_st: 0.2159923660246666, phi_il: -0.08488136818252319, phi_k_st: 0.07257940890228387, phi_k_sw: -0.11078086844707477, phi_a_st: 0.14812705842263507, dphi_il: -0.4132710319347879, bias: 0.7890711921486407}
      stance_knee: {phi_k_st: -0.018678217023241933, dphi_k_st: -0.02694669629595888, bias: 0.03825221601062823}
      swing_knee: {phi_k_sw: 0.14581996098536726, dphi_k_sw: -0.0018304484206027594, bias: -0.22483906790275077}
      stance_ankle: {phi_b: 0.10012929478610903, phi_k_st: -0.0012118061518531713, phi_a_st: 0.18635985394170465, phi_a_sw: 0.13594616436841567, dphi_t_st: 0.06611755908240453, dphi_il: 0.09234801915367834, dphi_k_st: -0.09248617411660963, dphi_a_st: 0.03922860756557153, dphi_a_sw: 0.03916467360422003, bias: -0.38254546403136575}
      swing_ankle: {phi_a_sw: 0.0749116454853467, dphi_a_sw: 0.19356870366481285, bias: 0.04431180239229314}
      hip_adduction: {phi_a_st: 0.051198807097115856, dphi_a_st: 0.04697089119570539, phi_roll: 0.05567164199381353, phi_yaw: -0.061382737247781725, phi_add: 0.1692145839173283, dphi_roll: 0.3996027880175611, dphi_yaw: 0.06451923656776204, dphi_add: -0.015236081229699203, bias: 0.17847095023725223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9647328618784757, inter_leg: 1.0638608119182402, stance_knee: 1.0169241118964534, swing_knee: 1.0478899877429844, stance_ankle: 0.9833029591586581, swing_ankle: 0.8905132771248445, hip_adduction: 1.029589402048988}
    pd_gains:
      upper_body: {kp: 36.76775182874052, kd: 1.0857471475305012}
      inter_leg: {kp: 28.144841548577617, kd: 0.24930615644648413}
      stance_knee: {kp: 39.64713688938894, kd: 1.1029634304491722}
      swing_knee: {kp: 2.5850522762239523, kd: 0.04612299938963431}
      stance_ankle: {kp: 34.33434073311041, kd: 0.4418905995569797}
      swing_ankle: {kp: 6.660835791094131, kd: 0.34721202802433854}
      hip_adduction: {kp: 15.614179360206569, kd: 1.1304962989980967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14295764654680965, phi_a_st: 0.06478055322371655, dphi_b: -0.16326603842323362, dphi_k_st: 0.16884645202269843, dphi_k_sw: 0.08456770915626521, dphi_a_st: 0.027955458305681895, bias: -0.25627238469586483}
      inter_leg: {phi_t_st: 0.20813215422519582, phi_il: -0.08561590414307527, phi_k_st: 0.08125158723824835, phi_k_sw: -0.10674918787810021, phi_a_st: 0.15791998769630122, dphi_il: -0.4003365478197142, bias: 0.8084291254235979}
      stance_knee: {phi_k_st: -0.01680974309341495, dphi_k_st: -0.012499236457568483, bias: 0.02529924883126194}
      swing_knee: {phi_k_sw: 0.12942421170894414, dphi_k_sw: -0.005260689912269188, bias: -0.22646352964540684}
      stance_ankle: {phi_b: 0.09901583598040954, phi_k_st: -0.011645549887877938, phi_a_st: 0.18928109212218305, phi_a_sw: 0.13616208460511045, dphi_t_st: 0.04527271468767645, dphi_il: 0.10032927058565141, dphi_k_st: -0.09924413962627816, dphi_a_st: 0.029514571888869603, dphi_a_sw: 0.022393902618216797, bias: -0.39875173912987316}
      swing_ankle: {phi_a_sw: 0.01535256577296029, dphi_a_sw: 0.17197980619788925, bias: 0.03217586705513045}
      hip_adduction: {phi_a_st: 0.060602534835545924, dphi_a_st: 0.03773905860518319, phi_roll: 0.07354717607739324, phi_yaw: -0.06972523285588582, phi_add: 0.15845079149737407, dphi_roll: 0.3776897082829558, dphi_yaw: 0.13383482915516823, dphi_add: 0.001872060620532267, bias: 0.16397426663462936}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9291604959293404, inter_leg: 1.0395147244865945, stance_knee: 1.019408758834274, swing_knee: 1.0992670475629185, stance_ankle: 0.9928303792642906, swing_ankle: 0.9161630895431633, hip_adduction: 1.0279801058814693}
    pd_gains:
      upper_body: {kp: 36.75465464555382, kd: 1.0696807221479452}
      inter_leg: {kp: 28.16843282583073, kd: 0.2642825049136129}
      stance_knee: {kp: 39.651361593776265, kd: 1.0927735133606482}
      swing_knee: {kp: 2.5292147007815884, kd: 0.05252529132587482}
      stance_ankle: {kp: 34.34527186009431, kd: 0.4251375606839657}
      swing_ankle: {kp: 6.672258468942037, kd: 0.3505293198309405}
      hip_adduction: {kp: 15.618705581286976, kd: 1.1197329641996685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1415286814051715, phi_a_st: 0.04806811304900775, dphi_b: -0.1665857980177108, dphi_k_st: 0.15766903084906134, dphi_k_sw: 0.0857718735610047, dphi_a_st: 0.031608399537792486, bias: -0.25276389334921645}
      inter_leg: {phi_t_st: 0.1979410648564875, phi_il: -0.0665319220774849, phi_k_st: 0.079311856179358, phi_k_sw: -0.127135376111789, phi_a_st: 0.15876916988906875, dphi_il: -0.4195122752651292, bias: 0.7878338947541396}
      stance_knee: {phi_k_st: -0.03957446307838932, dphi_k_st: -0.04171419174293214, bias: 0.042261583160453774}
      swing_knee: {phi_k_sw: 0.1509993155221495, dphi_k_sw: 0.02050519789327128, bias: -0.22449083789807273}
      stance_ankle: {phi_b: 0.09042066735388402, phi_k_st: 0.011285671294709606, phi_a_st: 0.1727773502679344, phi_a_sw: 0.11103849035945405, dphi_t_st: 0.06418139410154805, dphi_il: 0.09523930972843533, dphi_k_st: -0.12020930270227496, dphi_a_st: 0.03569701720660336, dphi_a_sw: 0.015494315846233087, bias: -0.41358800273002844}
      swing_ankle: {phi_a_sw: 0.04060115951089458, dphi_a_sw: 0.16900204186518789, bias: 0.03354350635433651}
      hip_adduction: {phi_a_st: 0.06614667136997193, dphi_a_st: 0.03772194230184165, phi_roll: 0.03705156974690379, phi_yaw: -0.054932379739104024, phi_add: 0.16082792058098588, dphi_roll: 0.35068117250936853, dphi_yaw: 0.08095776454450562, dphi_add: -0.011323307521524106, bias: 0.15320167404876556}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9556057779323994, inter_leg: 1.0503105342338088, stance_knee: 1.0396834935200177, swing_knee: 1.0619820472244388, stance_ankle: 0.9792621652829245, swing_ankle: 0.930314458089663, hip_adduction: 1.0444225772127798}
    pd_gains:
      upper_body: {kp: 36.75045666064559, kd: 1.0949006828752867}
      inter_leg: {kp: 28.169123411700358, kd: 0.3117356650600685}
      stance_knee: {kp: 39.655119264548105, kd: 1.1111528881080568}
      swing_knee: {kp: 2.51951740865143, kd: 0.049900514015538806}
      stance_ankle: {kp: 34.3188212963932, kd: 0.43978054657704096}
      swing_ankle: {kp: 6.655108186757076, kd: 0.4270079395308686}
      hip_adduction: {kp: 15.611992468311971, kd: 1.1392389372348732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1053435775427573, phi_a_st: 0.06860182417835871, dphi_b: -0.16514938208905075, dphi_k_st: 0.1401045187528052, dphi_k_sw: 0.08014925616955838, dphi_a_st: 0.029270391895900198, bias: -0.28252671923336353}
      inter_leg: {phi_t_st: 0.21565076492555504, phi_il: -0.07879429129351215, phi_k_st: 0.06252306983106189, phi_k_sw: -0.08855947295034362, phi_a_st: 0.14405097877104694, dphi_il: -0.4027542167633769, bias: 0.804049641402625}
      stance_knee: {phi_k_st: -0.0543643827262946, dphi_k_st: -0.01780788472779582, bias: 0.06251767317092533}
      swing_knee: {phi_k_sw: 0.1701290570565558, dphi_k_sw: 0.016392987102501845, bias: -0.20534659951764528}
      stance_ankle: {phi_b: 0.10517327014214932, phi_k_st: 0.002512221745367669, phi_a_st: 0.1717746577040095, phi_a_sw: 0.13997599296827265, dphi_t_st: 0.051134891936042946, dphi_il: 0.104324799170956, dphi_k_st: -0.13041413546639916, dphi_a_st: 0.04725198591701044, dphi_a_sw: 0.027196612080101636, bias: -0.39096075633501465}
      swing_ankle: {phi_a_sw: 0.03056022513984134, dphi_a_sw: 0.1989543270405853, bias: 0.039598516367581195}
      hip_adduction: {phi_a_st: 0.03924246343595401, dphi_a_st: 0.03931556105197539, phi_roll: 0.059643623915425076, phi_yaw: -0.10105505759813622, phi_add: 0.16724803895414017, dphi_roll: 0.39587283800837725, dphi_yaw: 0.06275282077300676, dphi_add: -0.012736427716563605, bias: 0.16127706749548984}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509624257968088, inter_leg: 1.0271308673963653, stance_knee: 1.0472933179142505, swing_knee: 1.058665968419962, stance_ankle: 0.9785578322319485, swing_ankle: 0.8762394567180037, hip_adduction: 1.024309860136007}
    pd_gains:
      upper_body: {kp: 36.79196753610762, kd: 1.1142894548408542}
      inter_leg: {kp: 28.13976504774173, kd: 0.2492559662001949}
      stance_knee: {kp: 39.63721622252529, kd: 1.0600953344229105}
      swing_knee: {kp: 2.597147643093666, kd: 0.04547905912969991}
      stance_ankle: {kp: 34.367546928442096, kd: 0.4284945530889508}
      swing_ankle: {kp: 6.679036693228558, kd: 0.3414479432973493}
      hip_adduction: {kp: 15.614880783607497, kd: 1.1407541859229213}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12538595083317322, phi_a_st: 0.08963360339539286, dphi_b: -0.17352023792717564, dphi_k_st: 0.14924449522737154, dphi_k_sw: 0.12440565014821289, dphi_a_st: 0.030389583288577878, bias: -0.2648635739856641}
      inter_leg: {phi_t_st: 0.21716790818111467, phi_il: -0.09100912361666327, phi_k_st: 0.06491909900672962, phi_k_sw: -0.11186857938656292, phi_a_st: 0.13585566157778486, dphi_il: -0.43287342103559645, bias: 0.7986943840510236}
      stance_knee: {phi_k_st: -0.011869207136491, dphi_k_st: -0.042668339714682965, bias: 0.010510879043424858}
      swing_knee: {phi_k_sw: 0.11938370147526767, dphi_k_sw: -0.008237505405597034, bias: -0.17709478472773313}
      stance_ankle: {phi_b: 0.12024629420515964, phi_k_st: 0.002566579844109687, phi_a_st: 0.16302613472713545, phi_a_sw: 0.11991021230330712, dphi_t_st: 0.050673226362927815, dphi_il: 0.09319311384125117, dphi_k_st: -0.1053278000325996, dphi_a_st: 0.03181112572047144, dphi_a_sw: 0.027908146410667915, bias: -0.4044128841074749}
      swing_ankle: {phi_a_sw: 0.055835568738943187, dphi_a_sw: 0.16557882287291692, bias: 0.04409864601716159}
      hip_adduction: {phi_a_st: 0.06853568272118048, dphi_a_st: 0.02758707738334058, phi_roll: 0.035892786354718854, phi_yaw: -0.09641138119483775, phi_add: 0.15849937642840084, dphi_roll: 0.35313030088641556, dphi_yaw: 0.12832891088538825, dphi_add: -0.014401983803638042, bias: 0.1470431177336786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467562855396799, inter_leg: 1.0133802296469832, stance_knee: 1.0155058504981018, swing_knee: 1.0595507657978684, stance_ankle: 0.9947229158393089, swing_ankle: 0.8916387558980464, hip_adduction: 1.0333188730946603}
    pd_gains:
      upper_body: {kp: 36.73965638111414, kd: 1.0978420602663528}
      inter_leg: {kp: 28.159754172666233, kd: 0.3267977814377724}
      stance_knee: {kp: 39.66597592087013, kd: 1.1112664337244047}
      swing_knee: {kp: 2.5879548268025174, kd: 0.052983328371807185}
      stance_ankle: {kp: 34.32994705287476, kd: 0.4461353085647924}
      swing_ankle: {kp: 6.669387839036724, kd: 0.42452594190102383}
      hip_adduction: {kp: 15.619708397207873, kd: 1.1646940290601318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11611966155747001, phi_a_st: 0.07568395909901478, dphi_b: -0.15639721627379682, dphi_k_st: 0.14119881741928414, dphi_k_sw: 0.10057552168451343, dphi_a_st: 0.007313255562495336, bias: -0.27606729328899515}
      inter_leg: {phi_t_st: 0.22145834897922587, phi_il: -0.07968189955699953, phi_k_st: 0.08473818208997343, phi_k_sw: -0.11815820788094088, phi_a_st: 0.14836087548651997, dphi_il: -0.4007171467955072, bias: 0.7804262112297045}
      stance_knee: {phi_k_st: -0.04431641288516904, dphi_k_st: -0.01917873932532595, bias: 0.05031599494222144}
      swing_knee: {phi_k_sw: 0.17433166049674828, dphi_k_sw: 0.024050504612428112, bias: -0.20980404181397797}
      stance_ankle: {phi_b: 0.09631854340463762, phi_k_st: -0.00800909764871617, phi_a_st: 0.1684592452087703, phi_a_sw: 0.13238220849166588, dphi_t_st: 0.04261611901592639, dphi_il: 0.11283354807341607, dphi_k_st: -0.13143302069734852, dphi_a_st: 0.01948665629047141, dphi_a_sw: 0.026548678394774507, bias: -0.42337444695477744}
      swing_ankle: {phi_a_sw: 0.01148840452617804, dphi_a_sw: 0.1862127695555127, bias: 0.010623320607912724}
      hip_adduction: {phi_a_st: 0.034232742345450186, dphi_a_st: 0.03655352311665653, phi_roll: 0.05962146744103064, phi_yaw: -0.09777303606242536, phi_add: 0.16060900221685515, dphi_roll: 0.3917820274297735, dphi_yaw: 0.07163827876087961, dphi_add: -0.00010878127921316611, bias: 0.1688333836580246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9517433883402105, inter_leg: 1.0229646645371353, stance_knee: 1.050358686945531, swing_knee: 1.0385375102425394, stance_ankle: 0.9675425044222199, swing_ankle: 0.8732690157662, hip_adduction: 1.0357412110697821}
    pd_gains:
      upper_body: {kp: 36.796416116702964, kd: 1.0960895551151182}
      inter_leg: {kp: 28.14330780175643, kd: 0.3009871948568179}
      stance_knee: {kp: 39.6056758348693, kd: 1.101821191122884}
      swing_knee: {kp: 2.604288517254509, kd: 0.04800370950854054}
      stance_ankle: {kp: 34.32543745619228, kd: 0.43200946669201434}
      swing_ankle: {kp: 6.626612574780074, kd: 0.34836030958886754}
      hip_adduction: {kp: 15.636771404689384, kd: 1.1312533993257774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12650686715986462, phi_a_st: 0.08721603221423918, dphi_b: -0.1656093036253336, dphi_k_st: 0.17983955813481284, dphi_k_sw: 0.08894433531805165, dphi_a_st: 0.03053497577426319, bias: -0.25885601136852815}
      inter_leg: {phi_t_st: 0.22091156835681594, phi_il: -0.0931347299285727, phi_k_st: 0.06448800792311186, phi_k_sw: -0.1108104687160731, phi_a_st: 0.12513573176565984, dphi_il: -0.4101230399058583, bias: 0.8153470612766152}
      stance_knee: {phi_k_st: -0.008689948361560455, dphi_k_st: -0.05270204370236149, bias: 0.01213150782819428}
      swing_knee: {phi_k_sw: 0.1201546829627662, dphi_k_sw: -0.010885535843460319, bias: -0.18152206049981548}
      stance_ankle: {phi_b: 0.11058823355542644, phi_k_st: 0.001109628986241086, phi_a_st: 0.16108948050969651, phi_a_sw: 0.11927260040116579, dphi_t_st: 0.04147185222987304, dphi_il: 0.09151436522330327, dphi_k_st: -0.08274555136903995, dphi_a_st: 0.03712469331557541, dphi_a_sw: 0.04513869616213352, bias: -0.40848123405580145}
      swing_ankle: {phi_a_sw: 0.05509657663300467, dphi_a_sw: 0.16782008193160086, bias: 0.03977623853036284}
      hip_adduction: {phi_a_st: 0.07180856867942512, dphi_a_st: 0.03927944193253606, phi_roll: 0.06330616190218263, phi_yaw: -0.09029180722184893, phi_add: 0.16042454844574786, dphi_roll: 0.4013669966584726, dphi_yaw: 0.12414956829615457, dphi_add: -0.026951280406962583, bias: 0.14727276191946612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950588784524179, inter_leg: 1.0571255788701015, stance_knee: 1.0588587009326413, swing_knee: 1.0674228324853312, stance_ankle: 0.9632908516151488, swing_ankle: 0.8683063381871402, hip_adduction: 1.026844650779797}
    pd_gains:
      upper_body: {kp: 36.75094379242533, kd: 1.11829407884365}
      inter_leg: {kp: 28.147043917045306, kd: 0.2761567682866154}
      stance_knee: {kp: 39.64236711186639, kd: 1.1133002912788916}
      swing_knee: {kp: 2.5681992882517477, kd: 0.048262066076519526}
      stance_ankle: {kp: 34.34971081745444, kd: 0.4383385318623007}
      swing_ankle: {kp: 6.640524463709508, kd: 0.344167849127368}
      hip_adduction: {kp: 15.605509338573848, kd: 1.1344940285359195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13035183802475991, phi_a_st: 0.0715669787828776, dphi_b: -0.18200114554675276, dphi_k_st: 0.14675973975135195, dphi_k_sw: 0.06668309505005122, dphi_a_st: 0.03721831052822146, bias: -0.2657746969639081}
      inter_leg: {phi_t_st: 0.1974430935986075, phi_il: -0.08222282647481706, phi_k_st: 0.06595173539855985, phi_k_sw: -0.11470105705481509, phi_a_st: 0.1532985386102022, dphi_il: -0.4069331577616926, bias: 0.8023084246278817}
      stance_knee: {phi_k_st: -0.017395034019702594, dphi_k_st: -0.04781507788933182, bias: 0.00295116484709923}
      swing_knee: {phi_k_sw: 0.08799661027540877, dphi_k_sw: 0.016556913681302136, bias: -0.18321723786307}
      stance_ankle: {phi_b: 0.10317996925694164, phi_k_st: 0.007800397983106395, phi_a_st: 0.1712858315430072, phi_a_sw: 0.14419153297709192, dphi_t_st: 0.04880039124989483, dphi_il: 0.08558508008596201, dphi_k_st: -0.08895361972010009, dphi_a_st: 0.05169058512889708, dphi_a_sw: 0.027039438746256292, bias: -0.38925941788931545}
      swing_ankle: {phi_a_sw: 0.06965977049453596, dphi_a_sw: 0.19043966852096925, bias: 0.02487318420343413}
      hip_adduction: {phi_a_st: 0.04057344433930843, dphi_a_st: 0.039833393572744916, phi_roll: 0.05587354421575051, phi_yaw: -0.08583082134073966, phi_add: 0.14689093103019582, dphi_roll: 0.3938250573544296, dphi_yaw: 0.1315503188007643, dphi_add: -0.028225490114660023, bias: 0.17072927347899997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570592271649812, inter_leg: 1.059860053292183, stance_knee: 1.061878890926894, swing_knee: 1.074496552057404, stance_ankle: 0.9733067702522884, swing_ankle: 0.8700599251231145, hip_adduction: 1.0469615870924753}
    pd_gains:
      upper_body: {kp: 36.74985830630408, kd: 1.1080267614163948}
      inter_leg: {kp: 28.150945816626233, kd: 0.2780941802649268}
      stance_knee: {kp: 39.652877210746496, kd: 1.112464753605365}
      swing_knee: {kp: 2.582260660897439, kd: 0.0489962163562968}
      stance_ankle: {kp: 34.337245223801396, kd: 0.4510237399142855}
      swing_ankle: {kp: 6.653852472043405, kd: 0.35576242802470315}
      hip_adduction: {kp: 15.613665929753452, kd: 1.1459994727926544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10565465655339372, phi_a_st: 0.049099395419267444, dphi_b: -0.18928983074970618, dphi_k_st: 0.14794456734243847, dphi_k_sw: 0.0654987866323789, dphi_a_st: 0.042283583560846, bias: -0.26937021575694914}
      inter_leg: {phi_t_st: 0.1971246272262286, phi_il: -0.08639329119175572, phi_k_st: 0.07095422358413034, phi_k_sw: -0.11153970848245089, phi_a_st: 0.14842009357605318, dphi_il: -0.40819527022854846, bias: 0.8075023682492357}
      stance_knee: {phi_k_st: -0.03320103503857668, dphi_k_st: -0.043918818047144814, bias: 0.060374077178976734}
      swing_knee: {phi_k_sw: 0.08829443989761442, dphi_k_sw: 0.014598467647401301, bias: -0.25906727332609786}
      stance_ankle: {phi_b: 0.11620293881877784, phi_k_st: -0.000490249124206245, phi_a_st: 0.18299048259651723, phi_a_sw: 0.13798517684751688, dphi_t_st: 0.05115936068327444, dphi_il: 0.09941596794724297, dphi_k_st: -0.13715299926203586, dphi_a_st: 0.050779372820404116, dphi_a_sw: 0.02273682728656769, bias: -0.39394889923295956}
      swing_ankle: {phi_a_sw: 0.06720533845809737, dphi_a_sw: 0.18626575170404372, bias: 0.02391952039482495}
      hip_adduction: {phi_a_st: 0.04329051944062181, dphi_a_st: 0.035115190951582956, phi_roll: 0.049265522669804426, phi_yaw: -0.04716390449295001, phi_add: 0.17418886091957467, dphi_roll: 0.3947856419709678, dphi_yaw: 0.12476698868431915, dphi_add: -0.017038331458147062, bias: 0.16794311693600988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9658672315602791, inter_leg: 1.0095854824986341, stance_knee: 1.0165481833657475, swing_knee: 1.0584933653915385, stance_ankle: 0.9662679826188657, swing_ankle: 0.9015389251021462, hip_adduction: 1.033157474828408}
    pd_gains:
      upper_body: {kp: 36.749174853968874, kd: 1.101364968767905}
      inter_leg: {kp: 28.158677594260993, kd: 0.26861593607625645}
      stance_knee: {kp: 39.601247423184184, kd: 1.096430453603563}
      swing_knee: {kp: 2.5407840116164553, kd: 0.04165742035566465}
      stance_ankle: {kp: 34.32427285543401, kd: 0.4464439897967701}
      swing_ankle: {kp: 6.618331973497035, kd: 0.38332293125039973}
      hip_adduction: {kp: 15.59765959681165, kd: 1.1150815072414875}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.128988945495212, phi_a_st: 0.0766993665924527, dphi_b: -0.18112110154053268, dphi_k_st: 0.14481740017624478, dphi_k_sw: 0.0975715976952039, dphi_a_st: 0.03345041078607166, bias: -0.2714065061750817}
      inter_leg: {phi_t_st: 0.19654368266769723, phi_il: -0.05491900801488189, phi_k_st: 0.07338097526678189, phi_k_sw: -0.11726358242280148, phi_a_st: 0.15032593293441507, dphi_il: -0.4301733185167375, bias: 0.7807988397479777}
      stance_knee: {phi_k_st: -0.061394603267437245, dphi_k_st: -0.02562542058807643, bias: 0.05687451911238209}
      swing_knee: {phi_k_sw: 0.15672708286627376, dphi_k_sw: 0.023823515998665223, bias: -0.18195912004763115}
      stance_ankle: {phi_b: 0.09212340334232573, phi_k_st: -0.012549904005579855, phi_a_st: 0.18796251997252958, phi_a_sw: 0.1498215340825015, dphi_t_st: 0.04371881917423244, dphi_il: 0.10229292268851384, dphi_k_st: -0.09386062216125748, dphi_a_st: 0.04592394436079094, dphi_a_sw: 0.007763830263888086, bias: -0.4094599751476788}
      swing_ankle: {phi_a_sw: 0.06364227967983685, dphi_a_sw: 0.18738614011853488, bias: 0.030624769792529826}
      hip_adduction: {phi_a_st: 0.07591406461749599, dphi_a_st: 0.05591004386621626, phi_roll: 0.06309558175775835, phi_yaw: -0.04439181305088335, phi_add: 0.16471934387598378, dphi_roll: 0.3689014435144215, dphi_yaw: 0.08134718013185172, dphi_add: -0.036432578412012064, bias: 0.15154166428924323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568870285432706, inter_leg: 1.0553824952952742, stance_knee: 1.0282198372036726, swing_knee: 1.0472653827599725, stance_ankle: 0.9625309960928291, swing_ankle: 0.9138269344140812, hip_adduction: 1.036207652809266}
    pd_gains:
      upper_body: {kp: 36.75843970260859, kd: 1.1018735826740502}
      inter_leg: {kp: 28.15816906907966, kd: 0.2683952247757523}
      stance_knee: {kp: 39.627659179599995, kd: 1.0990730462220235}
      swing_knee: {kp: 2.597093105236922, kd: 0.03743766417225605}
      stance_ankle: {kp: 34.35535185784453, kd: 0.4319493794457241}
      swing_ankle: {kp: 6.629837782406444, kd: 0.3509147217944451}
      hip_adduction: {kp: 15.623351660563857, kd: 1.120691935018629}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12884751699543046, phi_a_st: 0.07335504671700122, dphi_b: -0.16539811029989435, dphi_k_st: 0.15359098296643134, dphi_k_sw: 0.07911197454128284, dphi_a_st: 0.035405122015788965, bias: -0.2660038584492283}
      inter_leg: {phi_t_st: 0.20830101953556385, phi_il: -0.07834390142620759, phi_k_st: 0.07169223366123487, phi_k_sw: -0.10038047680180368, phi_a_st: 0.14043671657725096, dphi_il: -0.4289586646757568, bias: 0.7806074247867614}
      stance_knee: {phi_k_st: -0.038561881583526345, dphi_k_st: -0.012692630679447911, bias: 0.033179553439965766}
      swing_knee: {phi_k_sw: 0.10409367310025312, dphi_k_sw: -0.014392165280333862, bias: -0.2044516395605972}
      stance_ankle: {phi_b: 0.08475523208871413, phi_k_st: 0.0048578012930133065, phi_a_st: 0.15626904740093484, phi_a_sw: 0.1354124977738395, dphi_t_st: 0.08011785201514375, dphi_il: 0.10614163025024752, dphi_k_st: -0.06627753647252713, dphi_a_st: 0.026403706057751872, dphi_a_sw: 0.03098034628656588, bias: -0.3979310433409432}
      swing_ankle: {phi_a_sw: 0.06271088039404109, dphi_a_sw: 0.17946550135095635, bias: 0.02253683141151276}
      hip_adduction: {phi_a_st: 0.031899986803448986, dphi_a_st: 0.03855055603155606, phi_roll: 0.054945097544483075, phi_yaw: -0.068056530616001, phi_add: 0.1558158160731692, dphi_roll: 0.37302883629699507, dphi_yaw: 0.09570222146337118, dphi_add: 0.00011382603671987305, bias: 0.15653376758073542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561672387879754, inter_leg: 1.0273990263590738, stance_knee: 1.0139011458434848, swing_knee: 1.04936874778437, stance_ankle: 0.9556975071778357, swing_ankle: 0.9305816211569711, hip_adduction: 1.030030567379789}
    pd_gains:
      upper_body: {kp: 36.75361830723935, kd: 1.0914466331182557}
      inter_leg: {kp: 28.15631533629218, kd: 0.2961480066944528}
      stance_knee: {kp: 39.62314877944652, kd: 1.1006454572302877}
      swing_knee: {kp: 2.610579061977504, kd: 0.058686984937337074}
      stance_ankle: {kp: 34.35173850737358, kd: 0.4268170191934695}
      swing_ankle: {kp: 6.6276393903223685, kd: 0.3909607628520918}
      hip_adduction: {kp: 15.649710567094608, kd: 1.117374684998963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12425248794831234, phi_a_st: 0.07654546145646207, dphi_b: -0.1771122331642631, dphi_k_st: 0.17522984556362703, dphi_k_sw: 0.08576008620299994, dphi_a_st: 0.032494810973830106, bias: -0.2672013637736368}
      inter_leg: {phi_t_st: 0.24577991961274537, phi_il: -0.06481108908135247, phi_k_st: 0.06379178571200195, phi_k_sw: -0.10635948095180979, phi_a_st: 0.13050449595531513, dphi_il: -0.3865380829927597, bias: 0.7952448821955519}
      stance_knee: {phi_k_st: -0.028513780460800518, dphi_k_st: -0.014111614026789317, bias: 0.03705336005140593}
      swing_knee: {phi_k_sw: 0.11732179888543073, dphi_k_sw: 0.017656423911184622, bias: -0.19966317338556452}
      stance_ankle: {phi_b: 0.09897462869810547, phi_k_st: 0.0016312874701505972, phi_a_st: 0.1624172574537139, phi_a_sw: 0.14580462736351796, dphi_t_st: 0.03765436399210159, dphi_il: 0.08890121111063953, dphi_k_st: -0.1098324092018654, dphi_a_st: 0.038684294721325424, dphi_a_sw: 0.042096650295673256, bias: -0.4040605539646233}
      swing_ankle: {phi_a_sw: 0.06278751569635274, dphi_a_sw: 0.18708743011202722, bias: 0.027404160635280707}
      hip_adduction: {phi_a_st: 0.03201014756801701, dphi_a_st: 0.03061012314623824, phi_roll: 0.04621274954974056, phi_yaw: -0.08729310674894968, phi_add: 0.1503761615409224, dphi_roll: 0.34718087043220475, dphi_yaw: 0.10505499394949849, dphi_add: -0.040854850334751884, bias: 0.1750651638083774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280362976231089, inter_leg: 1.0682026520357761, stance_knee: 1.054781457780313, swing_knee: 1.0932316949963534, stance_ankle: 0.9685315619602755, swing_ankle: 0.9011240791533315, hip_adduction: 1.0377668041648926}
    pd_gains:
      upper_body: {kp: 36.7570045435142, kd: 1.1047492076321086}
      inter_leg: {kp: 28.142609245261422, kd: 0.24924328566525383}
      stance_knee: {kp: 39.62056744677507, kd: 1.0904492253771492}
      swing_knee: {kp: 2.5746131672493604, kd: 0.05261741189855107}
      stance_ankle: {kp: 34.30613574775363, kd: 0.43918923142255417}
      swing_ankle: {kp: 6.674513528573071, kd: 0.41135956201814666}
      hip_adduction: {kp: 15.624893224703612, kd: 1.1160426199711497}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12435243590106007, phi_a_st: 0.09812048696217052, dphi_b: -0.16552008570405263, dphi_k_st: 0.17472754711263197, dphi_k_sw: 0.07031681301236112, dphi_a_st: 0.01955140540442271, bias: -0.27092643299757935}
      inter_leg: {phi_t_st: 0.19251012651524596, phi_il: -0.05634369608377916, phi_k_st: 0.04956150885127091, phi_k_sw: -0.12053701162095498, phi_a_st: 0.15904350557141228, dphi_il: -0.42845679477688237, bias: 0.800889196708331}
      stance_knee: {phi_k_st: -0.03597016174811485, dphi_k_st: -0.030465558330748384, bias: 0.04092614011626253}
      swing_knee: {phi_k_sw: 0.1423565255454119, dphi_k_sw: 0.046247398680419535, bias: -0.19117499168590515}
      stance_ankle: {phi_b: 0.10442272539557036, phi_k_st: 0.016517804711252505, phi_a_st: 0.16691335703030233, phi_a_sw: 0.12355182032467056, dphi_t_st: 0.04038058819881934, dphi_il: 0.09540174762641879, dphi_k_st: -0.10156760234570934, dphi_a_st: 0.029924883088003205, dphi_a_sw: 0.02783663334030268, bias: -0.4095609011318835}
      swing_ankle: {phi_a_sw: 0.08166306251873671, dphi_a_sw: 0.15298197637305144, bias: 0.022854774274902387}
      hip_adduction: {phi_a_st: 0.06602235814843478, dphi_a_st: 0.04945506456789471, phi_roll: 0.047793410525370554, phi_yaw: -0.08546796836550413, phi_add: 0.16133505003532975, dphi_roll: 0.3416475255182751, dphi_yaw: 0.0720218733053318, dphi_add: -0.029874855816333104, bias: 0.17099724150768417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412939317413974, inter_leg: 1.0562928946098193, stance_knee: 1.0520906878586804, swing_knee: 1.0420890338413633, stance_ankle: 0.98813302442426, swing_ankle: 0.9336674178432521, hip_adduction: 1.0306692188421664}
    pd_gains:
      upper_body: {kp: 36.74876844495907, kd: 1.0824853219631463}
      inter_leg: {kp: 28.142520523689246, kd: 0.2828792327509869}
      stance_knee: {kp: 39.62465072735022, kd: 1.0862256451553072}
      swing_knee: {kp: 2.574755838069452, kd: 0.04541517836872184}
      stance_ankle: {kp: 34.32315398987987, kd: 0.4363113487577616}
      swing_ankle: {kp: 6.664460626782343, kd: 0.36296081652743795}
      hip_adduction: {kp: 15.648842753357334, kd: 1.1080819150256813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13274547472462375, phi_a_st: 0.03962503268418653, dphi_b: -0.15779633289476802, dphi_k_st: 0.15508137525250146, dphi_k_sw: 0.08320517056821024, dphi_a_st: 0.019578741551906045, bias: -0.2697345868140669}
      inter_leg: {phi_t_st: 0.19010453080409592, phi_il: -0.08216510761568666, phi_k_st: 0.061196674010559275, phi_k_sw: -0.12470568731744246, phi_a_st: 0.11562195134088507, dphi_il: -0.4217198471601719, bias: 0.7902857610210561}
      stance_knee: {phi_k_st: -0.04849025494752977, dphi_k_st: -0.017507741405957476, bias: 0.049646909129766166}
      swing_knee: {phi_k_sw: 0.09156306048542837, dphi_k_sw: 0.0067479807853998465, bias: -0.18469627314305462}
      stance_ankle: {phi_b: 0.08835509648358532, phi_k_st: 0.0191166868977339, phi_a_st: 0.15111936606476753, phi_a_sw: 0.12715517445988425, dphi_t_st: 0.0741151043360835, dphi_il: 0.10282552771993138, dphi_k_st: -0.06118099047960282, dphi_a_st: 0.023951435239701706, dphi_a_sw: 0.037911683710064925, bias: -0.4295950725077839}
      swing_ankle: {phi_a_sw: 0.03120247497631503, dphi_a_sw: 0.18663642964210908, bias: 0.022030971290865564}
      hip_adduction: {phi_a_st: 0.03984806122059653, dphi_a_st: 0.03239129820642374, phi_roll: 0.05373763487985563, phi_yaw: -0.05853978369995945, phi_add: 0.1416144356951237, dphi_roll: 0.39164836691977106, dphi_yaw: 0.07884557291383423, dphi_add: -0.053039104407390375, bias: 0.15833184392218144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400690649239271, inter_leg: 1.0578980660226895, stance_knee: 1.0055899694263002, swing_knee: 1.0742335582691085, stance_ankle: 0.959835763662962, swing_ankle: 0.9385403520543769, hip_adduction: 1.0322858615799528}
    pd_gains:
      upper_body: {kp: 36.74160080581095, kd: 1.0774084058662017}
      inter_leg: {kp: 28.14216946503224, kd: 0.2483943820224275}
      stance_knee: {kp: 39.61487250467309, kd: 1.07029574939787}
      swing_knee: {kp: 2.6182466262344395, kd: 0.0449402477703924}
      stance_ankle: {kp: 34.32736788900828, kd: 0.422061630683235}
      swing_ankle: {kp: 6.689736695000744, kd: 0.4045557338140681}
      hip_adduction: {kp: 15.643043285395825, kd: 1.104114228667619}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10886118310434645, phi_a_st: 0.05080108364061447, dphi_b: -0.1703753030392358, dphi_k_st: 0.16772377531596583, dphi_k_sw: 0.08281384157755485, dphi_a_st: 0.028922769163627602, bias: -0.2616657163123904}
      inter_leg: {phi_t_st: 0.20512002251175837, phi_il: -0.0813468084073707, phi_k_st: 0.049739943717814275, phi_k_sw: -0.11947661905094882, phi_a_st: 0.1505609243119795, dphi_il: -0.40685201900658713, bias: 0.8129155931466707}
      stance_knee: {phi_k_st: -0.04424659831564674, dphi_k_st: -0.006092812610567568, bias: 0.061330752842275085}
      swing_knee: {phi_k_sw: 0.1645096542853309, dphi_k_sw: 0.0334694757173694, bias: -0.21262634791083643}
      stance_ankle: {phi_b: 0.11218503461890755, phi_k_st: 0.00969757865089214, phi_a_st: 0.17427819385866453, phi_a_sw: 0.14268341948944047, dphi_t_st: 0.03688265711270643, dphi_il: 0.08122004153693306, dphi_k_st: -0.10310753166433397, dphi_a_st: 0.05746964715309391, dphi_a_sw: 0.03620317598434421, bias: -0.4074798527913269}
      swing_ankle: {phi_a_sw: 0.024134402252728702, dphi_a_sw: 0.16747476481938955, bias: 0.011788832235903548}
      hip_adduction: {phi_a_st: 0.0643328217773932, dphi_a_st: 0.033734407094230014, phi_roll: 0.057422650675040536, phi_yaw: -0.08430474157999752, phi_add: 0.16198231584848294, dphi_roll: 0.3763454283851646, dphi_yaw: 0.08432670341098147, dphi_add: -0.0438387450610631, bias: 0.16693359973143673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.959394512664705, inter_leg: 1.0601126045516271, stance_knee: 1.0351591545512626, swing_knee: 1.0596798396917186, stance_ankle: 0.9967443723917664, swing_ankle: 0.9419333247300392, hip_adduction: 1.0432969661067468}
    pd_gains:
      upper_body: {kp: 36.749888311455855, kd: 1.0709146132458676}
      inter_leg: {kp: 28.13980217586756, kd: 0.34212472577726116}
      stance_knee: {kp: 39.62995515937006, kd: 1.083702870449932}
      swing_knee: {kp: 2.586437411931963, kd: 0.045850397242283236}
      stance_ankle: {kp: 34.371032059442925, kd: 0.4467804350489584}
      swing_ankle: {kp: 6.625758582266427, kd: 0.3947597982818142}
      hip_adduction: {kp: 15.618688896721736, kd: 1.1176374779309}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11853710835265896, phi_a_st: 0.05525038815967436, dphi_b: -0.16570093508705164, dphi_k_st: 0.15994262417243915, dphi_k_sw: 0.08393485227975972, dphi_a_st: 0.05220679565971734, bias: -0.2737745724332425}
      inter_leg: {phi_t_st: 0.20519590657532782, phi_il: -0.07038717495216967, phi_k_st: 0.05071236276852322, phi_k_sw: -0.11075250210524029, phi_a_st: 0.12581164579827628, dphi_il: -0.3894482385214374, bias: 0.7935099724701921}
      stance_knee: {phi_k_st: -0.04668546802211222, dphi_k_st: -0.01908616873506459, bias: 0.020826157636897366}
      swing_knee: {phi_k_sw: 0.1274992276923969, dphi_k_sw: 0.03629108049980005, bias: -0.18511799246118013}
      stance_ankle: {phi_b: 0.10033043388306179, phi_k_st: 0.001275039092275376, phi_a_st: 0.16593964998030325, phi_a_sw: 0.15791550800791027, dphi_t_st: 0.03357148609394659, dphi_il: 0.09649132581145553, dphi_k_st: -0.1086541599278699, dphi_a_st: 0.06060338641589838, dphi_a_sw: 0.032562949237042275, bias: -0.40848325595162893}
      swing_ankle: {phi_a_sw: 0.06893806744502509, dphi_a_sw: 0.18917509004102506, bias: 0.04236120601740484}
      hip_adduction: {phi_a_st: 0.06264662346330896, dphi_a_st: 0.05354928539006452, phi_roll: 0.053654980264275336, phi_yaw: -0.06981102965176479, phi_add: 0.15680491565155927, dphi_roll: 0.33879382272426617, dphi_yaw: 0.08394351095063685, dphi_add: 0.0022841388751720783, bias: 0.17084311767619945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456189192906612, inter_leg: 1.0304184149540028, stance_knee: 1.0287049156703019, swing_knee: 1.0520538200906213, stance_ankle: 0.9644160088072348, swing_ankle: 0.9000222146465835, hip_adduction: 1.0425616827417556}
    pd_gains:
      upper_body: {kp: 36.75225788495088, kd: 1.1008215708347966}
      inter_leg: {kp: 28.14685103407869, kd: 0.3143967567307296}
      stance_knee: {kp: 39.62166226209069, kd: 1.0855572354614802}
      swing_knee: {kp: 2.5841891561004666, kd: 0.0381338342383923}
      stance_ankle: {kp: 34.29919948427833, kd: 0.4383787465816686}
      swing_ankle: {kp: 6.620159859845936, kd: 0.3991450340950362}
      hip_adduction: {kp: 15.597990743472147, kd: 1.1251978812792187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12777083220275856, phi_a_st: 0.058111748258418194, dphi_b: -0.1475511275390758, dphi_k_st: 0.1623453977596656, dphi_k_sw: 0.08772973525097331, dphi_a_st: 0.0318086872131805, bias: -0.2854100667071001}
      inter_leg: {phi_t_st: 0.20896634634024672, phi_il: -0.07739187811504934, phi_k_st: 0.06515781714696298, phi_k_sw: -0.1423926674909204, phi_a_st: 0.14285225426479425, dphi_il: -0.42105404026921145, bias: 0.7942227217614944}
      stance_knee: {phi_k_st: -0.025762213072272402, dphi_k_st: -0.01795792393123426, bias: 0.03207119343871232}
      swing_knee: {phi_k_sw: 0.15303663267736684, dphi_k_sw: -0.04159551540537241, bias: -0.1896404134562333}
      stance_ankle: {phi_b: 0.09651912695688787, phi_k_st: 0.02684715339268653, phi_a_st: 0.18684220931725262, phi_a_sw: 0.1537591117233664, dphi_t_st: 0.05588077748608792, dphi_il: 0.08853911460841711, dphi_k_st: -0.13386781351672042, dphi_a_st: 0.026323011427589492, dphi_a_sw: 0.01677722613025725, bias: -0.41707146091681413}
      swing_ankle: {phi_a_sw: 0.07840735488183623, dphi_a_sw: 0.14995118085327988, bias: 0.03618329500163549}
      hip_adduction: {phi_a_st: 0.0729264699675068, dphi_a_st: 0.05541194578866514, phi_roll: 0.051874634651761696, phi_yaw: -0.08768658394865259, phi_add: 0.16341965221132781, dphi_roll: 0.3615744656741864, dphi_yaw: 0.09160937908309533, dphi_add: -0.010846288941160038, bias: 0.1794261546379196}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9768992294620945, inter_leg: 1.0706691800463066, stance_knee: 1.0101530007562547, swing_knee: 1.0925616914349514, stance_ankle: 0.985512312854858, swing_ankle: 0.9376291257976349, hip_adduction: 1.0449996093213219}
    pd_gains:
      upper_body: {kp: 36.759019526605044, kd: 1.1123249008449176}
      inter_leg: {kp: 28.153237075819675, kd: 0.253936503320418}
      stance_knee: {kp: 39.60921228469529, kd: 1.1028353162801376}
      swing_knee: {kp: 2.5630144355022746, kd: 0.04518307611615336}
      stance_ankle: {kp: 34.324991733771355, kd: 0.43878947152053005}
      swing_ankle: {kp: 6.658484856938082, kd: 0.4097792720829885}
      hip_adduction: {kp: 15.651046895949795, kd: 1.1021635169751394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11336203848117672, phi_a_st: 0.053639430732337526, dphi_b: -0.20125992853404576, dphi_k_st: 0.17179957540121124, dphi_k_sw: 0.08940882681379733, dphi_a_st: 0.027023228377622, bias: -0.2565397053364247}
      inter_leg: {phi_t_st: 0.20688647715236758, phi_il: -0.08937878413724024, phi_k_st: 0.057552670903573876, phi_k_sw: -0.12604899762422714, phi_a_st: 0.12152210725587312, dphi_il: -0.3848168209313869, bias: 0.8077195826921316}
      stance_knee: {phi_k_st: -0.05480617304405681, dphi_k_st: -0.013609672758487967, bias: 0.05767007116240765}
      swing_knee: {phi_k_sw: 0.13210544815061437, dphi_k_sw: 0.01426829966682888, bias: -0.21152831054979956}
      stance_ankle: {phi_b: 0.08724647971262145, phi_k_st: 0.00019756748704503543, phi_a_st: 0.14197915051247165, phi_a_sw: 0.11675096310005206, dphi_t_st: 0.0678307477469351, dphi_il: 0.12039465738224366, dphi_k_st: -0.11771837644295241, dphi_a_st: 0.02449884537640211, dphi_a_sw: 0.0370988477373271, bias: -0.41132796209118605}
      swing_ankle: {phi_a_sw: 0.06637591112167956, dphi_a_sw: 0.16056999898078397, bias: 0.012196896083943382}
      hip_adduction: {phi_a_st: 0.07352951360548055, dphi_a_st: 0.01582827396848904, phi_roll: 0.07663898587491215, phi_yaw: -0.08215087405066172, phi_add: 0.15666182739053383, dphi_roll: 0.3457847126510161, dphi_yaw: 0.09541131842068387, dphi_add: -0.01434336720129214, bias: 0.186852366712508}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235984842119567, inter_leg: 1.0594999134208487, stance_knee: 1.0041473264420757, swing_knee: 1.05419784876894, stance_ankle: 0.98664049182487, swing_ankle: 0.9277148014495112, hip_adduction: 1.0568303722727808}
    pd_gains:
      upper_body: {kp: 36.74823482343331, kd: 1.1035077595458518}
      inter_leg: {kp: 28.156207562764862, kd: 0.2555925655435468}
      stance_knee: {kp: 39.60551789598318, kd: 1.086548511263667}
      swing_knee: {kp: 2.6200712727780298, kd: 0.03852905944253479}
      stance_ankle: {kp: 34.32386887163888, kd: 0.4424613175234736}
      swing_ankle: {kp: 6.624865063421227, kd: 0.3966876735806541}
      hip_adduction: {kp: 15.600092527492757, kd: 1.1376301993302442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11456756397830505, phi_a_st: 0.0610157289551728, dphi_b: -0.1589171714314292, dphi_k_st: 0.16272501391320726, dphi_k_sw: 0.0881445610526442, dphi_a_st: 0.023767900236728375, bias: -0.28974983633656154}
      inter_leg: {phi_t_st: 0.18638864102094052, phi_il: -0.0857581196853539, phi_k_st: 0.04998178608936913, phi_k_sw: -0.1406552514935313, phi_a_st: 0.1128145774607332, dphi_il: -0.4019550321552795, bias: 0.8100957517999909}
      stance_knee: {phi_k_st: -0.04856332196953645, dphi_k_st: -0.00931238247599817, bias: 0.04361119147198933}
      swing_knee: {phi_k_sw: 0.07212207974829103, dphi_k_sw: -0.0202522430592368, bias: -0.21974488445532472}
      stance_ankle: {phi_b: 0.09478061605881852, phi_k_st: 0.0069346680560968595, phi_a_st: 0.1380216658420449, phi_a_sw: 0.16316837251111777, dphi_t_st: 0.053396327492296454, dphi_il: 0.09675291493066432, dphi_k_st: -0.11572382289479084, dphi_a_st: 0.03878733665906974, dphi_a_sw: 0.03553682265687602, bias: -0.4098900001346236}
      swing_ankle: {phi_a_sw: 0.040990966899168216, dphi_a_sw: 0.1894327518884336, bias: 0.024944403656140465}
      hip_adduction: {phi_a_st: 0.08122909669043558, dphi_a_st: 0.01693388856131617, phi_roll: 0.05612232929049091, phi_yaw: -0.08197542543004668, phi_add: 0.15207111827409175, dphi_roll: 0.343156214698161, dphi_yaw: 0.08918662192073568, dphi_add: -0.01006894837038981, bias: 0.1914040379013399}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9326935725364759, inter_leg: 1.0594504374943914, stance_knee: 1.0328438711550392, swing_knee: 1.0407117997648663, stance_ankle: 0.9835241283444395, swing_ankle: 0.9263919689960725, hip_adduction: 1.042113310288438}
    pd_gains:
      upper_body: {kp: 36.758765302600374, kd: 1.080156615155591}
      inter_leg: {kp: 28.13754514863516, kd: 0.23309774192300586}
      stance_knee: {kp: 39.641827096130946, kd: 1.1052275003286784}
      swing_knee: {kp: 2.6208742362526474, kd: 0.06001367999914099}
      stance_ankle: {kp: 34.299224964699924, kd: 0.4149764764784471}
      swing_ankle: {kp: 6.619941348675903, kd: 0.33771080559984334}
      hip_adduction: {kp: 15.663324965211883, kd: 1.108653213597248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11760985467837602, phi_a_st: 0.0635275991161933, dphi_b: -0.15271130803212196, dphi_k_st: 0.17778189875324266, dphi_k_sw: 0.07942261815173816, dphi_a_st: 0.003027488883993621, bias: -0.28368748766805874}
      inter_leg: {phi_t_st: 0.21812181146297718, phi_il: -0.08304554674761447, phi_k_st: 0.0571003878578835, phi_k_sw: -0.136300893540385, phi_a_st: 0.09748665170403832, dphi_il: -0.4252063170744771, bias: 0.8064997143681951}
      stance_knee: {phi_k_st: -0.04619889507243379, dphi_k_st: 0.003451004240610604, bias: 0.05037631993415242}
      swing_knee: {phi_k_sw: 0.09567506737864746, dphi_k_sw: 0.040260549782260735, bias: -0.22156518041727397}
      stance_ankle: {phi_b: 0.09445445106725919, phi_k_st: -0.007621688195006979, phi_a_st: 0.1396546108014011, phi_a_sw: 0.11846642280062429, dphi_t_st: 0.06438944721380527, dphi_il: 0.09749360322667042, dphi_k_st: -0.08894634710024119, dphi_a_st: 0.022989229572531664, dphi_a_sw: 0.04308652728008132, bias: -0.39359277420393607}
      swing_ankle: {phi_a_sw: 0.06396646237866922, dphi_a_sw: 0.1735406742146674, bias: 0.010163776409457887}
      hip_adduction: {phi_a_st: 0.04322165353951685, dphi_a_st: 0.024158421542587134, phi_roll: 0.056744838403464254, phi_yaw: -0.09196859747403587, phi_add: 0.16360976139556518, dphi_roll: 0.33271372240629876, dphi_yaw: 0.129036341759239, dphi_add: -0.03397468671256223, bias: 0.15246012027039987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9475440378081934, inter_leg: 1.0738100861825117, stance_knee: 1.0112225385980005, swing_knee: 1.083438931370028, stance_ankle: 0.9883357847434245, swing_ankle: 0.9330427008637038, hip_adduction: 1.0395409177932504}
    pd_gains:
      upper_body: {kp: 36.722670861393404, kd: 1.0875490984583849}
      inter_leg: {kp: 28.152282621200253, kd: 0.2495965961436278}
      stance_knee: {kp: 39.62109561143491, kd: 1.1049558091017613}
      swing_knee: {kp: 2.6092281731989946, kd: 0.049564892242485566}
      stance_ankle: {kp: 34.33047210094171, kd: 0.4388553885366387}
      swing_ankle: {kp: 6.665270350723845, kd: 0.39939499347525}
      hip_adduction: {kp: 15.607282605063432, kd: 1.1054935131465051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12320093816978377, phi_a_st: 0.0618366310069731, dphi_b: -0.15977906885283064, dphi_k_st: 0.17395307886649813, dphi_k_sw: 0.0879162936602174, dphi_a_st: 0.03052271226602895, bias: -0.2738473314929816}
      inter_leg: {phi_t_st: 0.1859673650039704, phi_il: -0.07487100046567058, phi_k_st: 0.04952202471168461, phi_k_sw: -0.1273265960426845, phi_a_st: 0.15841988987388425, dphi_il: -0.44359654768188045, bias: 0.8021348842198689}
      stance_knee: {phi_k_st: -0.04955811572249559, dphi_k_st: -0.016372253070732302, bias: 0.049490331879763906}
      swing_knee: {phi_k_sw: 0.1655313413101671, dphi_k_sw: 0.003289538878430637, bias: -0.2204462569201358}
      stance_ankle: {phi_b: 0.08804501342079808, phi_k_st: -0.002612376525044196, phi_a_st: 0.16329219422496288, phi_a_sw: 0.15265111401852322, dphi_t_st: 0.06169458735427207, dphi_il: 0.10061375295487181, dphi_k_st: -0.0935325924827335, dphi_a_st: 0.03767407741931936, dphi_a_sw: 0.02883688167017956, bias: -0.4061078229922479}
      swing_ankle: {phi_a_sw: 0.02038781060306491, dphi_a_sw: 0.1712016984501598, bias: 0.02000800044291409}
      hip_adduction: {phi_a_st: 0.026302340757787642, dphi_a_st: 0.027630206235891026, phi_roll: 0.03467466284929371, phi_yaw: -0.08816281657207885, phi_add: 0.1504371315284588, dphi_roll: 0.3510968553736714, dphi_yaw: 0.08454873664137756, dphi_add: -0.03514186805593576, bias: 0.17652765991062727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374236770529545, inter_leg: 1.0498335864957526, stance_knee: 1.0378071068712318, swing_knee: 1.0369133975400127, stance_ankle: 0.9844658779485534, swing_ankle: 0.9349896065990285, hip_adduction: 1.037862349029414}
    pd_gains:
      upper_body: {kp: 36.73592748675203, kd: 1.0843926355498827}
      inter_leg: {kp: 28.14225126507466, kd: 0.23319053272466816}
      stance_knee: {kp: 39.64300281553343, kd: 1.1054299971852286}
      swing_knee: {kp: 2.624689565937676, kd: 0.05234423353446507}
      stance_ankle: {kp: 34.33760185534794, kd: 0.41505470264190175}
      swing_ankle: {kp: 6.62465732398464, kd: 0.3981284518070799}
      hip_adduction: {kp: 15.662239259143899, kd: 1.099843718771378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11368807616991417, phi_a_st: 0.06034893151323758, dphi_b: -0.15161246688544974, dphi_k_st: 0.17322992302208506, dphi_k_sw: 0.08674099556171636, dphi_a_st: -0.004494746668225585, bias: -0.2870152194850425}
      inter_leg: {phi_t_st: 0.2108920491500916, phi_il: -0.0802753842099314, phi_k_st: 0.05156569163803999, phi_k_sw: -0.1287860023789146, phi_a_st: 0.1163899401879492, dphi_il: -0.427729462560432, bias: 0.804845405807091}
      stance_knee: {phi_k_st: -0.04560371293091624, dphi_k_st: -0.01654241522323402, bias: 0.04870524342953159}
      swing_knee: {phi_k_sw: 0.13120469440849097, dphi_k_sw: 0.05009692595470746, bias: -0.2344298596722856}
      stance_ankle: {phi_b: 0.08473825798696424, phi_k_st: 0.003803118176277979, phi_a_st: 0.13641501449305943, phi_a_sw: 0.12108717719539827, dphi_t_st: 0.04955765078938511, dphi_il: 0.08904493960770603, dphi_k_st: -0.08330689090009391, dphi_a_st: 0.02418001869505001, dphi_a_sw: 0.034299519267512284, bias: -0.4229340412062432}
      swing_ankle: {phi_a_sw: 0.052176260512013684, dphi_a_sw: 0.1591400655339268, bias: 0.02207350858862361}
      hip_adduction: {phi_a_st: 0.04259303613766321, dphi_a_st: 0.020510613068010875, phi_roll: 0.04791268574711326, phi_yaw: -0.09577765659757609, phi_add: 0.1759791040440155, dphi_roll: 0.35891807364517353, dphi_yaw: 0.1214073904297375, dphi_add: -0.025148099825552894, bias: 0.1632302216334096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340277583227423, inter_leg: 1.0541989913377727, stance_knee: 1.0419041492488381, swing_knee: 1.0402611895140483, stance_ankle: 0.9901641587431151, swing_ankle: 0.9364129480224913, hip_adduction: 1.0398850133901067}
    pd_gains:
      upper_body: {kp: 36.73813267368097, kd: 1.0861924048808138}
      inter_leg: {kp: 28.143229767150597, kd: 0.23740080888159146}
      stance_knee: {kp: 39.629549408858175, kd: 1.1017156191116042}
      swing_knee: {kp: 2.623085164586342, kd: 0.05727376231213398}
      stance_ankle: {kp: 34.33411042731099, kd: 0.4142747720980309}
      swing_ankle: {kp: 6.6215126120946435, kd: 0.3941252689234015}
      hip_adduction: {kp: 15.664477636640207, kd: 1.1042014243681508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11276061397798033, phi_a_st: 0.06409390879446392, dphi_b: -0.1473361012932534, dphi_k_st: 0.16889542730184826, dphi_k_sw: 0.08545533288435492, dphi_a_st: -0.005108836806211031, bias: -0.2813560395072328}
      inter_leg: {phi_t_st: 0.21002411502939766, phi_il: -0.07950030126666177, phi_k_st: 0.056449877010008365, phi_k_sw: -0.1203468569470034, phi_a_st: 0.12067769211490914, dphi_il: -0.4250391001259598, bias: 0.7995060986688906}
      stance_knee: {phi_k_st: -0.04776294366213088, dphi_k_st: -0.011378638991089422, bias: 0.052608268219501854}
      swing_knee: {phi_k_sw: 0.13340310736050492, dphi_k_sw: 0.05535673585605345, bias: -0.24508120050142979}
      stance_ankle: {phi_b: 0.07908183356408258, phi_k_st: 0.004394511420524195, phi_a_st: 0.13457484392471017, phi_a_sw: 0.12890812441390506, dphi_t_st: 0.06011630066430051, dphi_il: 0.09890772242405056, dphi_k_st: -0.08114812166474533, dphi_a_st: 0.02543712961398885, dphi_a_sw: 0.036666154563504444, bias: -0.4333389824776095}
      swing_ankle: {phi_a_sw: 0.04971013045790259, dphi_a_sw: 0.16023727543889774, bias: 0.018849986865151047}
      hip_adduction: {phi_a_st: 0.0415777616682012, dphi_a_st: 0.016084779230938633, phi_roll: 0.04807040077797911, phi_yaw: -0.08602385387678343, phi_add: 0.17975199689858826, dphi_roll: 0.35582603015202047, dphi_yaw: 0.12148998518002732, dphi_add: -0.030688188987961544, bias: 0.16314160498015692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.949345142661844, inter_leg: 1.0591222321459406, stance_knee: 1.0403941491303206, swing_knee: 1.0357386125591963, stance_ankle: 0.9899307849832559, swing_ankle: 0.9354405342761934, hip_adduction: 1.025762121611113}
    pd_gains:
      upper_body: {kp: 36.75882313642532, kd: 1.0800519485310192}
      inter_leg: {kp: 28.155806137803964, kd: 0.24660070633128728}
      stance_knee: {kp: 39.63573180298709, kd: 1.0692718423541678}
      swing_knee: {kp: 2.61931225827791, kd: 0.038945986645253734}
      stance_ankle: {kp: 34.32525808396105, kd: 0.43849830522322364}
      swing_ankle: {kp: 6.623982873665969, kd: 0.36915630679375594}
      hip_adduction: {kp: 15.664389813095424, kd: 1.1096387155834848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12004057587416124, phi_a_st: 0.04256005657986914, dphi_b: -0.15352663863934463, dphi_k_st: 0.1801976761010074, dphi_k_sw: 0.06718783691522369, dphi_a_st: 0.03559686463392054, bias: -0.2785769785228759}
      inter_leg: {phi_t_st: 0.18763470014829994, phi_il: -0.08209779850250981, phi_k_st: 0.04921155207041993, phi_k_sw: -0.12194478060870526, phi_a_st: 0.11805250621966118, dphi_il: -0.4113925640030179, bias: 0.7828894547112903}
      stance_knee: {phi_k_st: -0.05567185373782397, dphi_k_st: -0.0014814566227894727, bias: 0.055475557790313934}
      swing_knee: {phi_k_sw: 0.12696920762037836, dphi_k_sw: 0.024805571539663052, bias: -0.2286000389548823}
      stance_ankle: {phi_b: 0.08545454059242895, phi_k_st: 0.009707150815310029, phi_a_st: 0.14751725677074887, phi_a_sw: 0.14838305856251077, dphi_t_st: 0.06699498125725012, dphi_il: 0.08613441153561721, dphi_k_st: -0.09092496158252664, dphi_a_st: 0.01927956088427218, dphi_a_sw: 0.0339389798887842, bias: -0.40703941900729956}
      swing_ankle: {phi_a_sw: 0.01867075595284661, dphi_a_sw: 0.19385576923632855, bias: 0.004858264803125878}
      hip_adduction: {phi_a_st: 0.07260020177385262, dphi_a_st: 0.022046728414426228, phi_roll: 0.0746315374952005, phi_yaw: -0.09112873712766134, phi_add: 0.17429733434133876, dphi_roll: 0.3406710744070406, dphi_yaw: 0.12534339967930533, dphi_add: -0.0011077287438225406, bias: 0.16147900711056068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9960436625439599, swing_ankle: 0.9205749419213589, hip_adduction: 1.0699744606343913}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.11706839645009}
      inter_leg: {kp: 28.154607905790428, kd: 0.2480420885524635}
      stance_knee: {kp: 39.65552383284644, kd: 1.082466896629111}
      swing_knee: {kp: 2.5779927888333956, kd: 0.03977320683116496}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40886239015915204}
      hip_adduction: {kp: 15.641405888020477, kd: 1.1143309652638373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.06796993629198111, dphi_b: -0.20899712359902584, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.06517945171713792, dphi_a_st: 0.035118099417521524, bias: -0.2535892026806845}
      inter_leg: {phi_t_st: 0.21563124908947362, phi_il: -0.1005507282205769, phi_k_st: 0.04990736286678376, phi_k_sw: -0.10372645635219137, phi_a_st: 0.13924486228323835, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.053605546936187, dphi_k_st: -0.026635833737893314, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.17640546437120133}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: -0.012453073415813441, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.1104626099570593, dphi_a_st: 0.03801054761174987, dphi_a_sw: 0.03152799791762168, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.19975879238854272, bias: 0.023811287830318495}
      hip_adduction: {phi_a_st: 0.06953376962175316, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.07335606588856947, phi_add: 0.1542523676925194, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07461255670908032, dphi_add: -0.01909724760817662, bias: 0.1703014974758182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9960436625439599, swing_ankle: 0.9237973634174711, hip_adduction: 1.0543152434298013}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.11706839645009}
      inter_leg: {kp: 28.154607905790428, kd: 0.2480420885524635}
      stance_knee: {kp: 39.65552383284644, kd: 1.082466896629111}
      swing_knee: {kp: 2.5779927888333956, kd: 0.04185215614911102}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40886239015915204}
      hip_adduction: {kp: 15.641405888020477, kd: 1.1143309652638373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.06796993629198111, dphi_b: -0.18236864145008652, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.06517945171713792, dphi_a_st: 0.035118099417521524, bias: -0.2761446500630519}
      inter_leg: {phi_t_st: 0.20031331178968886, phi_il: -0.09413661071282027, phi_k_st: 0.04990736286678376, phi_k_sw: -0.09677674105956133, phi_a_st: 0.13924486228323835, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.053605546936187, dphi_k_st: -0.026635833737893314, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.17440419513023062}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: -0.00514600860780528, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.1104626099570593, dphi_a_st: 0.03801054761174987, dphi_a_sw: 0.03152799791762168, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.1986598339361735, bias: 0.023811287830318495}
      hip_adduction: {phi_a_st: 0.06953376962175316, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.07335606588856947, phi_add: 0.1542523676925194, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07461255670908032, dphi_add: -0.032567104931105706, bias: 0.1703014974758182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405692697579892, inter_leg: 1.0769721641403305, stance_knee: 1.0142403437338983, swing_knee: 1.057648953241928, stance_ankle: 0.9848809364659767, swing_ankle: 0.8740224863385315, hip_adduction: 1.039367415309928}
    pd_gains:
      upper_body: {kp: 36.78406096093138, kd: 1.0777386217646303}
      inter_leg: {kp: 28.13736283956751, kd: 0.24693253480231692}
      stance_knee: {kp: 39.61979970141658, kd: 1.099072744266394}
      swing_knee: {kp: 2.5773112274037495, kd: 0.05503289249283668}
      stance_ankle: {kp: 34.340849160493065, kd: 0.41859247065172256}
      swing_ankle: {kp: 6.628852822811627, kd: 0.40013579234072894}
      hip_adduction: {kp: 15.603816775450987, kd: 1.15834664492988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11456140750890301, phi_a_st: 0.06191998940871571, dphi_b: -0.15267899451898795, dphi_k_st: 0.16850479756416542, dphi_k_sw: 0.08504396649444497, dphi_a_st: 0.0300471903007835, bias: -0.28236296594669463}
      inter_leg: {phi_t_st: 0.19102444044361003, phi_il: -0.09080804169186478, phi_k_st: 0.05774776459595786, phi_k_sw: -0.11418939521925746, phi_a_st: 0.1249398740585713, dphi_il: -0.42955179302346846, bias: 0.807296130194787}
      stance_knee: {phi_k_st: -0.05170789402147266, dphi_k_st: -0.0019139231546656467, bias: 0.05215741850710865}
      swing_knee: {phi_k_sw: 0.14036697843341525, dphi_k_sw: 0.004749470791496291, bias: -0.24570893531321947}
      stance_ankle: {phi_b: 0.09311759991935169, phi_k_st: 0.008592805449419448, phi_a_st: 0.1617602318213693, phi_a_sw: 0.14769239162979617, dphi_t_st: 0.05303525611095133, dphi_il: 0.09890434848580204, dphi_k_st: -0.1070737122616684, dphi_a_st: 0.02587297935609527, dphi_a_sw: 0.03590035954586597, bias: -0.40295271896929624}
      swing_ankle: {phi_a_sw: 0.05307082533190149, dphi_a_sw: 0.15985079725563958, bias: 0.03207604459721661}
      hip_adduction: {phi_a_st: 0.04483158642634666, dphi_a_st: 0.052281374855381035, phi_roll: 0.054432601165502206, phi_yaw: -0.06624072618087143, phi_add: 0.1523819923908452, dphi_roll: 0.36170622321882084, dphi_yaw: 0.11630816640342173, dphi_add: -0.013232906331817056, bias: 0.15044369190320894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950660071664378, inter_leg: 1.0230101079756326, stance_knee: 1.0259248326914374, swing_knee: 1.049402991946164, stance_ankle: 0.9568758354893196, swing_ankle: 0.9361178221534372, hip_adduction: 1.0534999671579903}
    pd_gains:
      upper_body: {kp: 36.73928483741495, kd: 1.1155333441798603}
      inter_leg: {kp: 28.15732343181106, kd: 0.23919023141691753}
      stance_knee: {kp: 39.5798754181169, kd: 1.112500915549475}
      swing_knee: {kp: 2.63100601154862, kd: 0.04684406640900573}
      stance_ankle: {kp: 34.31080325592351, kd: 0.4440997403385169}
      swing_ankle: {kp: 6.683504338389986, kd: 0.4132873078078985}
      hip_adduction: {kp: 15.570739356123728, kd: 1.1683705065840018}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10161527071337827, phi_a_st: 0.06875639454787254, dphi_b: -0.16036041223715533, dphi_k_st: 0.17628206772625335, dphi_k_sw: 0.06403903478187893, dphi_a_st: 0.025068821712752733, bias: -0.30025606904236113}
      inter_leg: {phi_t_st: 0.19581769255116638, phi_il: -0.06816796431243644, phi_k_st: 0.025747784380576167, phi_k_sw: -0.12300203686572397, phi_a_st: 0.1416682693685251, dphi_il: -0.38827514702640153, bias: 0.8146190900145028}
      stance_knee: {phi_k_st: -0.04746905620644246, dphi_k_st: -0.023644208752833493, bias: 0.046273136741385806}
      swing_knee: {phi_k_sw: 0.15029551706755412, dphi_k_sw: 0.015285283375995964, bias: -0.17777164534155504}
      stance_ankle: {phi_b: 0.08519369064671681, phi_k_st: 0.00874179348942691, phi_a_st: 0.16819153515190993, phi_a_sw: 0.1431077091295939, dphi_t_st: 0.07219681283107825, dphi_il: 0.10004758804811265, dphi_k_st: -0.08979319243019046, dphi_a_st: 0.030135533342818984, dphi_a_sw: 0.023425988933473297, bias: -0.40837382149281115}
      swing_ankle: {phi_a_sw: 0.03151548728783949, dphi_a_sw: 0.16995983958012575, bias: 0.03882414470430155}
      hip_adduction: {phi_a_st: 0.0744642195798927, dphi_a_st: 0.05378671989696876, phi_roll: 0.06430719951978058, phi_yaw: -0.07654036375582154, phi_add: 0.16451661566147036, dphi_roll: 0.39842438700089844, dphi_yaw: 0.06598513313485264, dphi_add: -0.0035293189304647834, bias: 0.18350610786602214}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491322320444634, inter_leg: 1.0812889010424414, stance_knee: 1.0241052006449718, swing_knee: 1.0722507255196636, stance_ankle: 0.9952191873304217, swing_ankle: 0.9131645662453551, hip_adduction: 1.017909294141017}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.119960444767858}
      inter_leg: {kp: 28.11390785662952, kd: 0.2553885516899976}
      stance_knee: {kp: 39.64364734708619, kd: 1.0845520583567432}
      swing_knee: {kp: 2.62883036099115, kd: 0.047739218933924736}
      stance_ankle: {kp: 34.33500811272861, kd: 0.43013749583367905}
      swing_ankle: {kp: 6.6042230406369296, kd: 0.38458800112220104}
      hip_adduction: {kp: 15.626575610638056, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11312480476360857, phi_a_st: 0.06588991954695834, dphi_b: -0.16950470944616694, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.06911246539036216, dphi_a_st: -0.00245775402462578, bias: -0.29324809232652577}
      inter_leg: {phi_t_st: 0.18767489181019734, phi_il: -0.07956154272486578, phi_k_st: 0.033828101150765025, phi_k_sw: -0.12254472175037806, phi_a_st: 0.10283922734629543, dphi_il: -0.43764870322878485, bias: 0.8015500638286621}
      stance_knee: {phi_k_st: -0.05357910824698698, dphi_k_st: 0.04022786945445772, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.03218951981584586, bias: -0.2300895911853586}
      stance_ankle: {phi_b: 0.09032846637315876, phi_k_st: 0.0029108284416107695, phi_a_st: 0.167365701784566, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.06444948092768496, dphi_il: 0.1046847670552394, dphi_k_st: -0.08897692803702109, dphi_a_st: 0.030016260444371532, dphi_a_sw: 0.04254211423593491, bias: -0.419968891836778}
      swing_ankle: {phi_a_sw: 0.028340592235868767, dphi_a_sw: 0.15151507140545373, bias: 0.04144271208772811}
      hip_adduction: {phi_a_st: 0.03949401717016422, dphi_a_st: 0.011890258570995954, phi_roll: 0.08479380652371085, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.32888668719002184, dphi_yaw: 0.07099963201677147, dphi_add: -0.007583211360306299, bias: 0.17111359073815482}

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
    learning_rates: {upper_body: 0.942607916029354, inter_leg: 1.048175484443412, stance_knee: 1.0358705353830648, swing_knee: 1.0862582894639188, stance_ankle: 0.9806549022939234, swing_ankle: 0.9008469501585636, hip_adduction: 1.0343186047771662}
    pd_gains:
      upper_body: {kp: 36.785312118166715, kd: 1.1177728354655072}
      inter_leg: {kp: 28.120728360748743, kd: 0.25338666655963915}
      stance_knee: {kp: 39.626758446859796, kd: 1.100200359655451}
      swing_knee: {kp: 2.6138886547878584, kd: 0.06278966455823574}
      stance_ankle: {kp: 34.325691923241585, kd: 0.40778512883175055}
      swing_ankle: {kp: 6.605904468545732, kd: 0.39660719543491146}
      hip_adduction: {kp: 15.615286910600053, kd: 1.1613655621250378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09292848987334316, phi_a_st: 0.06796570851229551, dphi_b: -0.14343515972474558, dphi_k_st: 0.15687554379359933, dphi_k_sw: 0.07244253910468941, dphi_a_st: 0.032954535528270094, bias: -0.30137030849742175}
      inter_leg: {phi_t_st: 0.18683651694108463, phi_il: -0.07966897469931894, phi_k_st: 0.06869520479989105, phi_k_sw: -0.13603056865393007, phi_a_st: 0.154786587030541, dphi_il: -0.4223324761083827, bias: 0.7956631375845705}
      stance_knee: {phi_k_st: -0.05259269456571104, dphi_k_st: 0.025632551399527456, bias: 0.045291708955158654}
      swing_knee: {phi_k_sw: 0.12099067901079943, dphi_k_sw: 0.05092023622250949, bias: -0.1925005957399351}
      stance_ankle: {phi_b: 0.09917436632232896, phi_k_st: -0.025482126063720648, phi_a_st: 0.14088619840241226, phi_a_sw: 0.15922649901592675, dphi_t_st: 0.046234459148435776, dphi_il: 0.11256297920857021, dphi_k_st: -0.10408671087231058, dphi_a_st: 0.009739521184608402, dphi_a_sw: 0.020692326480960862, bias: -0.3990030674343926}
      swing_ankle: {phi_a_sw: 0.04769138599115146, dphi_a_sw: 0.14890694086590525, bias: 0.04389019753442899}
      hip_adduction: {phi_a_st: 0.033527408140488206, dphi_a_st: 0.00956500000830241, phi_roll: 0.03807206760787738, phi_yaw: -0.0682387079661696, phi_add: 0.1789194627239303, dphi_roll: 0.40853678997683185, dphi_yaw: 0.07177288339113774, dphi_add: -0.008249986851750216, bias: 0.16186375530877797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9730609458609313, inter_leg: 1.0412553755160674, stance_knee: 1.041205808643198, swing_knee: 1.0775777763321799, stance_ankle: 0.9829338451611594, swing_ankle: 0.9140662487268834, hip_adduction: 1.038422248330417}
    pd_gains:
      upper_body: {kp: 36.71767254063177, kd: 1.1164021069197176}
      inter_leg: {kp: 28.15101375013709, kd: 0.24996564571211613}
      stance_knee: {kp: 39.600376529748864, kd: 1.1271776381084346}
      swing_knee: {kp: 2.627276238991255, kd: 0.0680229479220742}
      stance_ankle: {kp: 34.318815841545316, kd: 0.41015074310664235}
      swing_ankle: {kp: 6.705023736483328, kd: 0.3934947865247867}
      hip_adduction: {kp: 15.643639353912397, kd: 1.112876824048727}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10514989084520354, phi_a_st: 0.05114718436969724, dphi_b: -0.14414844705866983, dphi_k_st: 0.14065055353735897, dphi_k_sw: 0.05257289823345152, dphi_a_st: -0.01585835333231998, bias: -0.3020641803516684}
      inter_leg: {phi_t_st: 0.18024508275971685, phi_il: -0.08358233077314231, phi_k_st: 0.052470093844058874, phi_k_sw: -0.10096689245590071, phi_a_st: 0.15210301540484333, dphi_il: -0.4171843575495292, bias: 0.8008983477626952}
      stance_knee: {phi_k_st: -0.023535642717686704, dphi_k_st: -0.025763642709904947, bias: 0.06378417231237163}
      swing_knee: {phi_k_sw: 0.13326122097362436, dphi_k_sw: 0.011683223086208384, bias: -0.23257052864449052}
      stance_ankle: {phi_b: 0.09317057572090663, phi_k_st: -0.01713456423463833, phi_a_st: 0.14680081545723178, phi_a_sw: 0.16541743160217975, dphi_t_st: 0.0594674171187104, dphi_il: 0.1078822501034964, dphi_k_st: -0.0722520509259968, dphi_a_st: 0.02587009176804204, dphi_a_sw: 0.027665227951708258, bias: -0.3953480188471941}
      swing_ankle: {phi_a_sw: 0.03376089042976528, dphi_a_sw: 0.18910961634236914, bias: 0.01771741350669163}
      hip_adduction: {phi_a_st: 0.05293541779758516, dphi_a_st: 0.07686102766365145, phi_roll: 0.06479307550157287, phi_yaw: -0.05986915862222464, phi_add: 0.14672415228772848, dphi_roll: 0.3988096760807193, dphi_yaw: 0.07944563496601907, dphi_add: -0.022362173435031253, bias: 0.1679931815536471}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473532199892825, inter_leg: 1.0417063979942933, stance_knee: 0.9776659854782528, swing_knee: 1.0591194774073829, stance_ankle: 0.9825540564965153, swing_ankle: 0.9431543503839416, hip_adduction: 1.0193326883607343}
    pd_gains:
      upper_body: {kp: 36.76550834908115, kd: 1.1145214008882929}
      inter_leg: {kp: 28.157807058055205, kd: 0.25495101456443847}
      stance_knee: {kp: 39.66239192675236, kd: 1.0608557529624907}
      swing_knee: {kp: 2.5769796395852045, kd: 0.045124939764891334}
      stance_ankle: {kp: 34.330618020055844, kd: 0.42929416377975116}
      swing_ankle: {kp: 6.652368502366482, kd: 0.40890028511667725}
      hip_adduction: {kp: 15.657845925532724, kd: 1.1214497859491397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11649112610502162, phi_a_st: 0.06152274529706466, dphi_b: -0.1904028671800686, dphi_k_st: 0.1672049297763672, dphi_k_sw: 0.08746516106451203, dphi_a_st: 0.041381371741328575, bias: -0.2828336667475867}
      inter_leg: {phi_t_st: 0.2061892307840651, phi_il: -0.08468649390555744, phi_k_st: 0.03668151916695833, phi_k_sw: -0.09316340548768438, phi_a_st: 0.16543623326564313, dphi_il: -0.4305596431025663, bias: 0.8011358255075439}
      stance_knee: {phi_k_st: -0.034479676395389486, dphi_k_st: -0.03005127778216891, bias: 0.04310625634661011}
      swing_knee: {phi_k_sw: 0.13390198051345775, dphi_k_sw: 0.028342371765285278, bias: -0.16317834811123}
      stance_ankle: {phi_b: 0.08566446001292752, phi_k_st: -0.021548982899909627, phi_a_st: 0.14361949403343383, phi_a_sw: 0.1558737773054524, dphi_t_st: 0.0600488835137658, dphi_il: 0.08666988409585398, dphi_k_st: -0.10901142664135993, dphi_a_st: 0.03144441947584409, dphi_a_sw: 0.028017588979044116, bias: -0.4077591332095659}
      swing_ankle: {phi_a_sw: 0.024608764043974076, dphi_a_sw: 0.18992964091552947, bias: 0.027881582232214697}
      hip_adduction: {phi_a_st: 0.07307663775707035, dphi_a_st: 0.04012201677681677, phi_roll: 0.08143733439588853, phi_yaw: -0.07659345324701879, phi_add: 0.16782642202167988, dphi_roll: 0.3557145268193822, dphi_yaw: 0.07241956300241491, dphi_add: -0.02766766268151828, bias: 0.17669849479879343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9750023815436892, inter_leg: 1.0831338343244479, stance_knee: 1.0184773589850367, swing_knee: 1.0774747513025702, stance_ankle: 0.9539605762334064, swing_ankle: 0.9170188795549318, hip_adduction: 1.0410100697970537}
    pd_gains:
      upper_body: {kp: 36.77280429410365, kd: 1.11743588236535}
      inter_leg: {kp: 28.174779055909188, kd: 0.2550833702474098}
      stance_knee: {kp: 39.61301021958649, kd: 1.0850066987661806}
      swing_knee: {kp: 2.57422846954382, kd: 0.044175932662835114}
      stance_ankle: {kp: 34.32344852629254, kd: 0.4160010542420093}
      swing_ankle: {kp: 6.689198387249383, kd: 0.38490170475394875}
      hip_adduction: {kp: 15.645644922478892, kd: 1.1102193725041942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1033170235604966, phi_a_st: 0.06883096295961953, dphi_b: -0.1670921136223906, dphi_k_st: 0.1419384950126822, dphi_k_sw: 0.07365991826763674, dphi_a_st: 0.03151040494543921, bias: -0.27462964388915473}
      inter_leg: {phi_t_st: 0.19918950061737292, phi_il: -0.09604719494626958, phi_k_st: 0.039618804065325836, phi_k_sw: -0.08737230156072107, phi_a_st: 0.12941546976968318, dphi_il: -0.43282818396269185, bias: 0.7973380251423718}
      stance_knee: {phi_k_st: -0.06351933249042371, dphi_k_st: -0.029479996882478186, bias: 0.05700735238065914}
      swing_knee: {phi_k_sw: 0.12293937877894866, dphi_k_sw: -0.005672391751012057, bias: -0.24834198643028885}
      stance_ankle: {phi_b: 0.08266418623128298, phi_k_st: -0.0010958316015409154, phi_a_st: 0.153282997346497, phi_a_sw: 0.16992127151748665, dphi_t_st: 0.04907701271854838, dphi_il: 0.10173842313420511, dphi_k_st: -0.1077064832421648, dphi_a_st: 0.02233604904409095, dphi_a_sw: 0.029142851153675833, bias: -0.41121026465256627}
      swing_ankle: {phi_a_sw: 0.04458567672120986, dphi_a_sw: 0.19690150222323444, bias: 0.020598589742529518}
      hip_adduction: {phi_a_st: 0.0647137188500592, dphi_a_st: 0.0760506222452, phi_roll: 0.053772394873918945, phi_yaw: -0.06713228607679268, phi_add: 0.15437931302281474, dphi_roll: 0.3654752737488371, dphi_yaw: 0.08887843815924208, dphi_add: -0.047971493234879224, bias: 0.16800649343258206}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9481266000356492, inter_leg: 1.0641554051173567, stance_knee: 0.9905301335375407, swing_knee: 1.0805317330848356, stance_ankle: 0.9697386197307687, swing_ankle: 0.940408329247532, hip_adduction: 1.0456873750258688}
    pd_gains:
      upper_body: {kp: 36.75769997711696, kd: 1.1160124726482885}
      inter_leg: {kp: 28.1836681880721, kd: 0.25550323572733136}
      stance_knee: {kp: 39.62485404793632, kd: 1.1051047379196395}
      swing_knee: {kp: 2.5681824124743384, kd: 0.047191206392500296}
      stance_ankle: {kp: 34.33175094238963, kd: 0.41050069785803894}
      swing_ankle: {kp: 6.605931239141459, kd: 0.38775332434003645}
      hip_adduction: {kp: 15.56789719878026, kd: 1.1587808432841182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1317737503542923, phi_a_st: 0.0326426779377883, dphi_b: -0.18906571014919993, dphi_k_st: 0.17322457795845822, dphi_k_sw: 0.06573729699936597, dphi_a_st: -0.014089731615766477, bias: -0.25255243581700293}
      inter_leg: {phi_t_st: 0.18897305012800455, phi_il: -0.08281156381307828, phi_k_st: 0.0627537236328855, phi_k_sw: -0.1206589424910781, phi_a_st: 0.14463152879775604, dphi_il: -0.4334576566364802, bias: 0.7982437037980585}
      stance_knee: {phi_k_st: -0.04380956907601871, dphi_k_st: -0.03934255397094604, bias: 0.03928892528520958}
      swing_knee: {phi_k_sw: 0.1756709493632489, dphi_k_sw: 0.03843640362783322, bias: -0.1857123884821168}
      stance_ankle: {phi_b: 0.10970613885583712, phi_k_st: -0.001213241093168244, phi_a_st: 0.1745289608075769, phi_a_sw: 0.14971614053687965, dphi_t_st: 0.056912465331829094, dphi_il: 0.10425076948575741, dphi_k_st: -0.07910543976153346, dphi_a_st: 0.031788622774761716, dphi_a_sw: 0.0389027897283536, bias: -0.4051249819350809}
      swing_ankle: {phi_a_sw: 0.0958048254018805, dphi_a_sw: 0.17385120012333882, bias: 0.015484318088180954}
      hip_adduction: {phi_a_st: 0.06176745591189131, dphi_a_st: 0.005553402803147459, phi_roll: 0.0548610078105473, phi_yaw: -0.07715940551493214, phi_add: 0.17415121478762016, dphi_roll: 0.4116253562755163, dphi_yaw: 0.08080375982855942, dphi_add: -0.03805104281225429, bias: 0.16253731128876328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9498573104873348, inter_leg: 1.0678966672991603, stance_knee: 1.052079112362059, swing_knee: 1.0949286914081442, stance_ankle: 0.9769969740095525, swing_ankle: 0.8876692751574263, hip_adduction: 1.047436763047685}
    pd_gains:
      upper_body: {kp: 36.73711858172266, kd: 1.1187245081848065}
      inter_leg: {kp: 28.134573657574204, kd: 0.24477224289618543}
      stance_knee: {kp: 39.60175837529711, kd: 1.0958703327589463}
      swing_knee: {kp: 2.5963431214040154, kd: 0.04256436437486497}
      stance_ankle: {kp: 34.30990040901152, kd: 0.41601200452918496}
      swing_ankle: {kp: 6.604663975441487, kd: 0.4148103792677773}
      hip_adduction: {kp: 15.609314752737266, kd: 1.1588740553483086}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09571400239159199, phi_a_st: 0.06718879066019665, dphi_b: -0.18330092883652213, dphi_k_st: 0.14262732543606096, dphi_k_sw: 0.05478007053775182, dphi_a_st: 0.03019467356990167, bias: -0.28774814295080725}
      inter_leg: {phi_t_st: 0.18436548963030167, phi_il: -0.0760143210070942, phi_k_st: 0.0716304986275105, phi_k_sw: -0.12819756290397552, phi_a_st: 0.14923957045789427, dphi_il: -0.41654917481118725, bias: 0.8149702765126469}
      stance_knee: {phi_k_st: -0.041541400507754886, dphi_k_st: -0.004003760609700287, bias: 0.03345077525446527}
      swing_knee: {phi_k_sw: 0.11089169138918378, dphi_k_sw: 0.0122694737244429, bias: -0.22834657028410338}
      stance_ankle: {phi_b: 0.1072349037092613, phi_k_st: 0.006153679459214028, phi_a_st: 0.14079413151932024, phi_a_sw: 0.14119940031340666, dphi_t_st: 0.04371416387251694, dphi_il: 0.1198064210459661, dphi_k_st: -0.07527296285200764, dphi_a_st: 0.025360726888151445, dphi_a_sw: 0.014750062847872, bias: -0.3949511508716961}
      swing_ankle: {phi_a_sw: 0.10123524647467885, dphi_a_sw: 0.15808043015202178, bias: 0.03296464222073248}
      hip_adduction: {phi_a_st: 0.06924864189974561, dphi_a_st: 0.004094016467078178, phi_roll: 0.06524430465136662, phi_yaw: -0.07960918400740488, phi_add: 0.1670876347611298, dphi_roll: 0.40584866475501613, dphi_yaw: 0.06483166311293914, dphi_add: -0.0160583159738684, bias: 0.1471839421986399}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462822272807907, inter_leg: 1.0434707143372903, stance_knee: 0.9760876475507123, swing_knee: 1.0707176696083862, stance_ankle: 0.9892819336672942, swing_ankle: 0.9335140389447774, hip_adduction: 1.0354102793111617}
    pd_gains:
      upper_body: {kp: 36.75567073793219, kd: 1.114223650050237}
      inter_leg: {kp: 28.15083887946023, kd: 0.25631464956671957}
      stance_knee: {kp: 39.61411800924288, kd: 1.0566298897176767}
      swing_knee: {kp: 2.5914537123467207, kd: 0.04742374398490651}
      stance_ankle: {kp: 34.33523089591159, kd: 0.4224318087350331}
      swing_ankle: {kp: 6.6215156246290245, kd: 0.401639924990863}
      hip_adduction: {kp: 15.578257781858925, kd: 1.1189580880456917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883752209945946, phi_a_st: 0.03890896283137742, dphi_b: -0.1758245946990943, dphi_k_st: 0.17313944589222116, dphi_k_sw: 0.07694414417131734, dphi_a_st: -0.01666798997834843, bias: -0.28468766696230635}
      inter_leg: {phi_t_st: 0.20344661679109102, phi_il: -0.08469564368766636, phi_k_st: 0.04200234219930508, phi_k_sw: -0.10456294731135768, phi_a_st: 0.15365787766128186, dphi_il: -0.4356255549173517, bias: 0.820180336004034}
      stance_knee: {phi_k_st: -0.05407204744975711, dphi_k_st: -0.01013156525558145, bias: 0.06423688585896226}
      swing_knee: {phi_k_sw: 0.15865038111153426, dphi_k_sw: 0.02140464212180939, bias: -0.16556474902847376}
      stance_ankle: {phi_b: 0.1048692013831498, phi_k_st: -0.012495036852962247, phi_a_st: 0.15433336628361424, phi_a_sw: 0.16928963879051587, dphi_t_st: 0.05495063751004487, dphi_il: 0.10242911555279952, dphi_k_st: -0.08092900690220924, dphi_a_st: 0.026130058658977034, dphi_a_sw: 0.037950646540010784, bias: -0.4114504002145285}
      swing_ankle: {phi_a_sw: 0.07869769012050237, dphi_a_sw: 0.19494240249134917, bias: 0.01866291291351523}
      hip_adduction: {phi_a_st: 0.05276896724886841, dphi_a_st: 0.01187848306360354, phi_roll: 0.08657430245433229, phi_yaw: -0.09017463694661437, phi_add: 0.1802299510738136, dphi_roll: 0.4089909750845039, dphi_yaw: 0.058378770868593055, dphi_add: -0.03948797447463874, bias: 0.17401620237734436}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9495576596228945, inter_leg: 1.0644288641371045, stance_knee: 0.9946443389095291, swing_knee: 1.0757519952961865, stance_ankle: 0.983117534038986, swing_ankle: 0.9385646697166172, hip_adduction: 1.0333155262212077}
    pd_gains:
      upper_body: {kp: 36.77043084742613, kd: 1.072101741029158}
      inter_leg: {kp: 28.167168887350726, kd: 0.24753628353187787}
      stance_knee: {kp: 39.632833610230875, kd: 1.1099980583005622}
      swing_knee: {kp: 2.5638063691269024, kd: 0.04422246740628012}
      stance_ankle: {kp: 34.327830575805805, kd: 0.4202276999438629}
      swing_ankle: {kp: 6.6288854824935495, kd: 0.34700716241889673}
      hip_adduction: {kp: 15.602256978720742, kd: 1.1759277868361162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12128752136565644, phi_a_st: 0.05713219028444786, dphi_b: -0.18219292486941974, dphi_k_st: 0.16863417644969433, dphi_k_sw: 0.08908835085295928, dphi_a_st: -0.015070909678671831, bias: -0.25849303352730424}
      inter_leg: {phi_t_st: 0.21186783141821586, phi_il: -0.08694201483920144, phi_k_st: 0.04844786582693116, phi_k_sw: -0.1187733856122005, phi_a_st: 0.15070450306002622, dphi_il: -0.43079057074503185, bias: 0.7983463199570726}
      stance_knee: {phi_k_st: -0.04787262925672284, dphi_k_st: -0.03770894121591996, bias: 0.06106864743230861}
      swing_knee: {phi_k_sw: 0.1745160958214275, dphi_k_sw: 0.02662844837453167, bias: -0.23788667734389865}
      stance_ankle: {phi_b: 0.11189427472374153, phi_k_st: 0.00043270002125098367, phi_a_st: 0.15782247220858392, phi_a_sw: 0.15180352461252014, dphi_t_st: 0.04985411246210554, dphi_il: 0.11544514180213535, dphi_k_st: -0.07845361295145488, dphi_a_st: 0.031136361766858158, dphi_a_sw: 0.028593103808803644, bias: -0.40564939304733916}
      swing_ankle: {phi_a_sw: 0.016462476565519798, dphi_a_sw: 0.15233941127912096, bias: 0.04063215640760928}
      hip_adduction: {phi_a_st: 0.056175966260386546, dphi_a_st: 0.012333135481184983, phi_roll: 0.04626673338645454, phi_yaw: -0.05604972767821417, phi_add: 0.18153573346023646, dphi_roll: 0.4138370553575252, dphi_yaw: 0.06766499402108843, dphi_add: -0.03581490849813096, bias: 0.14308983202315964}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546836495911224, inter_leg: 1.0822868439506519, stance_knee: 1.0209415674506557, swing_knee: 1.0793951762413927, stance_ankle: 1.0011563982745146, swing_ankle: 0.937770051915513, hip_adduction: 1.039876833786049}
    pd_gains:
      upper_body: {kp: 36.73432023233884, kd: 1.1147466436138802}
      inter_leg: {kp: 28.145993036417124, kd: 0.25270861442722975}
      stance_knee: {kp: 39.63726593797472, kd: 1.0950263848590274}
      swing_knee: {kp: 2.632228534633537, kd: 0.04778339794343926}
      stance_ankle: {kp: 34.33443462630018, kd: 0.4180274607576259}
      swing_ankle: {kp: 6.6103704717290865, kd: 0.39035786664307304}
      hip_adduction: {kp: 15.637626373640627, kd: 1.10480340487746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09870215314199964, phi_a_st: 0.06471949831439941, dphi_b: -0.16672863588653106, dphi_k_st: 0.14749178467685622, dphi_k_sw: 0.06889206361811412, dphi_a_st: 0.011422784044953756, bias: -0.26416472410788583}
      inter_leg: {phi_t_st: 0.19157238673304222, phi_il: -0.07268698169851318, phi_k_st: 0.05575726887566531, phi_k_sw: -0.13574604089590647, phi_a_st: 0.14123361461392547, dphi_il: -0.44066811243018883, bias: 0.8086259157150757}
      stance_knee: {phi_k_st: -0.044360088882749386, dphi_k_st: 0.0456265895076898, bias: 0.051573517150473855}
      swing_knee: {phi_k_sw: 0.1184149756915041, dphi_k_sw: 0.034244723777432144, bias: -0.18018908471084952}
      stance_ankle: {phi_b: 0.08715101918902594, phi_k_st: 0.0037862593415661245, phi_a_st: 0.16639904119888937, phi_a_sw: 0.14845786020383198, dphi_t_st: 0.06138362548734541, dphi_il: 0.09653486135384715, dphi_k_st: -0.10859896617285582, dphi_a_st: 0.03451101299492486, dphi_a_sw: 0.02970384386009195, bias: -0.42228779138852524}
      swing_ankle: {phi_a_sw: 0.0550267864191928, dphi_a_sw: 0.155716797337606, bias: 0.022525895451806957}
      hip_adduction: {phi_a_st: 0.027971245003406524, dphi_a_st: 0.060385662033746124, phi_roll: 0.08494963208357255, phi_yaw: -0.08256673015422081, phi_add: 0.16349486757911055, dphi_roll: 0.33035739616240134, dphi_yaw: 0.07885889336624557, dphi_add: -0.007049856828250288, bias: 0.17323019277118185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432864717270452, inter_leg: 1.0522764114962422, stance_knee: 1.0452993860679283, swing_knee: 1.0898939029506527, stance_ankle: 0.980527252849261, swing_ankle: 0.886243104316884, hip_adduction: 1.0475519202031036}
    pd_gains:
      upper_body: {kp: 36.784308967634544, kd: 1.1205406706735335}
      inter_leg: {kp: 28.151459434695127, kd: 0.262833152898233}
      stance_knee: {kp: 39.60813142080313, kd: 1.1185935793001112}
      swing_knee: {kp: 2.6263998673460613, kd: 0.06580936394483633}
      stance_ankle: {kp: 34.31595911501922, kd: 0.4076072507985785}
      swing_ankle: {kp: 6.611922207885491, kd: 0.3991255384652532}
      hip_adduction: {kp: 15.60749745130544, kd: 1.0787008112629195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10102880801096395, phi_a_st: 0.07056293751934962, dphi_b: -0.14506182393236478, dphi_k_st: 0.14310663738725307, dphi_k_sw: 0.06088480456046556, dphi_a_st: -0.01508239961564003, bias: -0.29482828110159215}
      inter_leg: {phi_t_st: 0.20655229762875824, phi_il: -0.07187860925643451, phi_k_st: 0.06600722865321702, phi_k_sw: -0.12379226185175798, phi_a_st: 0.14943080162201905, dphi_il: -0.4289952346200021, bias: 0.8003338678675724}
      stance_knee: {phi_k_st: -0.033222759280166936, dphi_k_st: -0.024977749652102407, bias: 0.05403855289818553}
      swing_knee: {phi_k_sw: 0.125734862271174, dphi_k_sw: 0.05681832902170885, bias: -0.2364296888703606}
      stance_ankle: {phi_b: 0.09987589373757033, phi_k_st: 0.008063373679778666, phi_a_st: 0.1452113968049274, phi_a_sw: 0.16561893574482303, dphi_t_st: 0.04633703378746045, dphi_il: 0.11247119992977044, dphi_k_st: -0.07896163289569279, dphi_a_st: 0.029358864607966845, dphi_a_sw: 0.015662922632396818, bias: -0.3976593012844199}
      swing_ankle: {phi_a_sw: 0.09018523244235453, dphi_a_sw: 0.18843538763228337, bias: 0.016283557955919792}
      hip_adduction: {phi_a_st: 0.042494380500172485, dphi_a_st: 0.01108513517398606, phi_roll: 0.05237739260356462, phi_yaw: -0.06745390806333026, phi_add: 0.17814370948800606, dphi_roll: 0.392326793065249, dphi_yaw: 0.07211721545680354, dphi_add: -0.02616216694101344, bias: 0.1591670250225518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9762395050138316, inter_leg: 1.0830142890344816, stance_knee: 0.9883257139880047, swing_knee: 1.0737245648392904, stance_ankle: 0.9806625843533221, swing_ankle: 0.912892062649487, hip_adduction: 1.0070637947751968}
    pd_gains:
      upper_body: {kp: 36.71229598972302, kd: 1.1273346039524024}
      inter_leg: {kp: 28.167617742570364, kd: 0.26134577556483507}
      stance_knee: {kp: 39.64264398566819, kd: 1.082241691631936}
      swing_knee: {kp: 2.6335381462902188, kd: 0.052794596110616446}
      stance_ankle: {kp: 34.33399341064157, kd: 0.425509897569693}
      swing_ankle: {kp: 6.687159405322537, kd: 0.4171101212844279}
      hip_adduction: {kp: 15.616812043265956, kd: 1.1043629854544266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11049271453472134, phi_a_st: 0.08236692361920314, dphi_b: -0.16235250873284013, dphi_k_st: 0.13369794716777503, dphi_k_sw: 0.0685566948182329, dphi_a_st: -0.002854126190932883, bias: -0.29420079555891687}
      inter_leg: {phi_t_st: 0.20408169558026676, phi_il: -0.09221737447328399, phi_k_st: 0.04047488165755361, phi_k_sw: -0.12462691983626854, phi_a_st: 0.16491882338937502, dphi_il: -0.4380953306075134, bias: 0.7994602512085937}
      stance_knee: {phi_k_st: -0.03428986550038204, dphi_k_st: 0.02915435665788866, bias: 0.06238566429011713}
      swing_knee: {phi_k_sw: 0.17285860017136817, dphi_k_sw: 0.03460952546119308, bias: -0.22062983384396673}
      stance_ankle: {phi_b: 0.09834091073165876, phi_k_st: 0.004114065309771921, phi_a_st: 0.1481222529965207, phi_a_sw: 0.15490138597797876, dphi_t_st: 0.05923793528322521, dphi_il: 0.09984218289343245, dphi_k_st: -0.08994542750772046, dphi_a_st: 0.028411655485073795, dphi_a_sw: 0.04226035228020499, bias: -0.4160764360737192}
      swing_ankle: {phi_a_sw: 0.024030890432806366, dphi_a_sw: 0.16015307096628262, bias: 0.04131783892070141}
      hip_adduction: {phi_a_st: 0.05511790413547607, dphi_a_st: 0.05854412557683776, phi_roll: 0.07991370990508473, phi_yaw: -0.08677397490384126, phi_add: 0.16228349091979974, dphi_roll: 0.3272566330663492, dphi_yaw: 0.06495986378636248, dphi_add: 0.019751940004180363, bias: 0.16882455929327964}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93839124582709, inter_leg: 1.08150771634518, stance_knee: 1.0294020030012945, swing_knee: 1.0584271020862717, stance_ankle: 0.9727874925159264, swing_ankle: 0.9335282715293162, hip_adduction: 1.0176827963859323}
    pd_gains:
      upper_body: {kp: 36.73312257785039, kd: 1.109154485959816}
      inter_leg: {kp: 28.151848611291094, kd: 0.254906724522312}
      stance_knee: {kp: 39.59982390383313, kd: 1.0862507505934673}
      swing_knee: {kp: 2.631018987023166, kd: 0.04692217932564215}
      stance_ankle: {kp: 34.335113511830336, kd: 0.4279942614007957}
      swing_ankle: {kp: 6.602285418163739, kd: 0.39517570067819463}
      hip_adduction: {kp: 15.56049512290897, kd: 1.1667144496177042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11149409140103825, phi_a_st: 0.05628871029281339, dphi_b: -0.18885518813775573, dphi_k_st: 0.16288217322206067, dphi_k_sw: 0.06759593288929532, dphi_a_st: 0.04144000911837983, bias: -0.2857486238896019}
      inter_leg: {phi_t_st: 0.19493961999481, phi_il: -0.07623875894944754, phi_k_st: 0.0285443925885192, phi_k_sw: -0.09145393584531426, phi_a_st: 0.11005991136699456, dphi_il: -0.4369194379210123, bias: 0.8051740776261855}
      stance_knee: {phi_k_st: -0.0559316649957754, dphi_k_st: -0.025549961765317777, bias: 0.05716058618413544}
      swing_knee: {phi_k_sw: 0.1781421080749104, dphi_k_sw: -0.00811211181071269, bias: -0.17142672930673683}
      stance_ankle: {phi_b: 0.08818022823704363, phi_k_st: -0.024270953603124534, phi_a_st: 0.15712642201939508, phi_a_sw: 0.1599857371910459, dphi_t_st: 0.07053082497633553, dphi_il: 0.10067884592761271, dphi_k_st: -0.07747855214863592, dphi_a_st: 0.027089635047849683, dphi_a_sw: 0.026048659000431164, bias: -0.4194654673912637}
      swing_ankle: {phi_a_sw: 0.03193748808772244, dphi_a_sw: 0.1395904409848196, bias: 0.04181880417534169}
      hip_adduction: {phi_a_st: 0.05937132180404725, dphi_a_st: 0.05293057320565168, phi_roll: 0.06958703742295866, phi_yaw: -0.06801512154216605, phi_add: 0.1640435383304384, dphi_roll: 0.3662314357608529, dphi_yaw: 0.0900260190405944, dphi_add: -0.002463655709134864, bias: 0.17863903050093516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728427792525403, inter_leg: 1.0802596589062008, stance_knee: 0.9770949689427093, swing_knee: 1.0465027807099996, stance_ankle: 0.969962562781729, swing_ankle: 0.9382964693048181, hip_adduction: 1.0557728238707866}
    pd_gains:
      upper_body: {kp: 36.740202914916324, kd: 1.128752039241175}
      inter_leg: {kp: 28.13230154678512, kd: 0.2486976184262309}
      stance_knee: {kp: 39.63351522732461, kd: 1.084018865183334}
      swing_knee: {kp: 2.5815884516228476, kd: 0.04599622091372312}
      stance_ankle: {kp: 34.30813064554611, kd: 0.42028605271549135}
      swing_ankle: {kp: 6.681864087393836, kd: 0.42009930928447115}
      hip_adduction: {kp: 15.573409625908663, kd: 1.1016682360067207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09981355015141627, phi_a_st: 0.05984550668169326, dphi_b: -0.19021902401584184, dphi_k_st: 0.15576047379639205, dphi_k_sw: 0.07905779163107864, dphi_a_st: 0.010193291527042372, bias: -0.26302410277851274}
      inter_leg: {phi_t_st: 0.20553752647768048, phi_il: -0.06883901645905047, phi_k_st: 0.05598275379470829, phi_k_sw: -0.13117222254016742, phi_a_st: 0.13840356233298332, dphi_il: -0.4296441499521724, bias: 0.8107167426599395}
      stance_knee: {phi_k_st: -0.037247514875802114, dphi_k_st: -0.04609792900559106, bias: 0.03399128255928964}
      swing_knee: {phi_k_sw: 0.1329461136338237, dphi_k_sw: 0.03772217327833079, bias: -0.17678971597425938}
      stance_ankle: {phi_b: 0.09691957264115408, phi_k_st: 0.004634555502114507, phi_a_st: 0.17186771188861097, phi_a_sw: 0.13546698296766913, dphi_t_st: 0.06851764786556662, dphi_il: 0.1002010331237251, dphi_k_st: -0.07761384508150233, dphi_a_st: 0.03519855698401268, dphi_a_sw: 0.029363882575298293, bias: -0.404540305884683}
      swing_ankle: {phi_a_sw: 0.0538593559798691, dphi_a_sw: 0.18557005252324615, bias: 0.03635722418346672}
      hip_adduction: {phi_a_st: 0.07283848843861546, dphi_a_st: 0.05608032432712387, phi_roll: 0.05952854415037476, phi_yaw: -0.07488924980395952, phi_add: 0.15865302867156575, dphi_roll: 0.3835917719643847, dphi_yaw: 0.11558587426206735, dphi_add: -0.014096490295109934, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9543561744208161, inter_leg: 1.0218876001474035, stance_knee: 1.0247203463135683, swing_knee: 1.0620012730571873, stance_ankle: 0.9809648026605682, swing_ankle: 0.9352465424207697, hip_adduction: 1.0428998818364041}
    pd_gains:
      upper_body: {kp: 36.736678393699954, kd: 1.075210644222388}
      inter_leg: {kp: 28.179402911460745, kd: 0.23748828711690345}
      stance_knee: {kp: 39.62509323850001, kd: 1.0895587469926833}
      swing_knee: {kp: 2.641836116260862, kd: 0.05118266916570819}
      stance_ankle: {kp: 34.34461089912994, kd: 0.4503223128168664}
      swing_ankle: {kp: 6.631849546378003, kd: 0.3541891651363932}
      hip_adduction: {kp: 15.60498272144952, kd: 1.1736649734141678}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09843645989655889, phi_a_st: 0.05909182729716335, dphi_b: -0.16325356546490608, dphi_k_st: 0.17192564515860792, dphi_k_sw: 0.09216183638503245, dphi_a_st: 0.0372762573449249, bias: -0.3065197809903382}
      inter_leg: {phi_t_st: 0.20080770709985613, phi_il: -0.06528174894200728, phi_k_st: 0.05954091930206701, phi_k_sw: -0.10816040775732061, phi_a_st: 0.14364564393134838, dphi_il: -0.39407560859574353, bias: 0.8184104578358193}
      stance_knee: {phi_k_st: -0.0349299727396795, dphi_k_st: -0.029802667860215182, bias: 0.05361268705222296}
      swing_knee: {phi_k_sw: 0.17766113512704845, dphi_k_sw: 0.012264001193502896, bias: -0.24383625878705967}
      stance_ankle: {phi_b: 0.11275495819251961, phi_k_st: 0.010155943937135464, phi_a_st: 0.15919707390486174, phi_a_sw: 0.1502598804495013, dphi_t_st: 0.06251090275559289, dphi_il: 0.09740877855263057, dphi_k_st: -0.08529113039114322, dphi_a_st: 0.036246109710356536, dphi_a_sw: 0.02949262271525143, bias: -0.41788399095282286}
      swing_ankle: {phi_a_sw: 0.026396809536546474, dphi_a_sw: 0.15663140703313472, bias: 0.034752969315539464}
      hip_adduction: {phi_a_st: 0.11053286151095897, dphi_a_st: 0.04894610075094637, phi_roll: 0.056679106245317634, phi_yaw: -0.06251087795583117, phi_add: 0.15151467690908996, dphi_roll: 0.3631925319207711, dphi_yaw: 0.05599539838830751, dphi_add: -0.024268032641342932, bias: 0.15120130712531238}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9558835279553662, inter_leg: 1.0464985919044445, stance_knee: 1.0407586216702056, swing_knee: 1.0551946557376006, stance_ankle: 0.9841613553275287, swing_ankle: 0.902056922193204, hip_adduction: 1.0475410816405417}
    pd_gains:
      upper_body: {kp: 36.778558838074574, kd: 1.117621816531825}
      inter_leg: {kp: 28.171516064577848, kd: 0.24651144732265637}
      stance_knee: {kp: 39.592602103202275, kd: 1.06157892146535}
      swing_knee: {kp: 2.5699954600255084, kd: 0.05530899357075865}
      stance_ankle: {kp: 34.33688203109953, kd: 0.40153249801336705}
      swing_ankle: {kp: 6.628532596351409, kd: 0.3956652854604791}
      hip_adduction: {kp: 15.60662500528031, kd: 1.1131932696329647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10663030459664918, phi_a_st: 0.0619139104251243, dphi_b: -0.20406998026457498, dphi_k_st: 0.171977040059433, dphi_k_sw: 0.0860612303659201, dphi_a_st: 0.04772280000714446, bias: -0.2490773946900723}
      inter_leg: {phi_t_st: 0.20157325260181136, phi_il: -0.0976645810385248, phi_k_st: 0.06542994149972847, phi_k_sw: -0.11387147212375748, phi_a_st: 0.15530898584036665, dphi_il: -0.4160136884743853, bias: 0.803904938156975}
      stance_knee: {phi_k_st: -0.02697766077966029, dphi_k_st: -0.025557509691877953, bias: 0.060044145193775}
      swing_knee: {phi_k_sw: 0.15522864995255323, dphi_k_sw: 0.021829592923468324, bias: -0.2541441949240949}
      stance_ankle: {phi_b: 0.11403170914675849, phi_k_st: 0.005119143401070886, phi_a_st: 0.1536534987327465, phi_a_sw: 0.1637086926485874, dphi_t_st: 0.06364006820318974, dphi_il: 0.08127665094515844, dphi_k_st: -0.08446386361442883, dphi_a_st: 0.02037177226620754, dphi_a_sw: 0.0284321472914713, bias: -0.38987116878532924}
      swing_ankle: {phi_a_sw: 0.01692856972274412, dphi_a_sw: 0.18693148432013715, bias: 0.037766904201631625}
      hip_adduction: {phi_a_st: 0.10661638582404685, dphi_a_st: 0.06364864872371001, phi_roll: 0.06757126042896891, phi_yaw: -0.058584389580731415, phi_add: 0.132650408065631, dphi_roll: 0.37645873710915684, dphi_yaw: 0.07567928513212958, dphi_add: 0.0245887688799637, bias: 0.17004503753074032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94696817140361, inter_leg: 1.0307520274414461, stance_knee: 0.9785913401792683, swing_knee: 1.084687689423853, stance_ankle: 1.0096260959835837, swing_ankle: 0.9338637072677216, hip_adduction: 1.0310880410968932}
    pd_gains:
      upper_body: {kp: 36.74664344999815, kd: 1.0823938201605716}
      inter_leg: {kp: 28.17043004554224, kd: 0.24670235121162043}
      stance_knee: {kp: 39.64219401583208, kd: 1.077967148598977}
      swing_knee: {kp: 2.625690363456422, kd: 0.04174778086362308}
      stance_ankle: {kp: 34.34139073066298, kd: 0.423884853335628}
      swing_ankle: {kp: 6.622805135968525, kd: 0.4204005512206837}
      hip_adduction: {kp: 15.57954794857527, kd: 1.0986440602492495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1327562566328495, phi_a_st: 0.023585146305827174, dphi_b: -0.19289133940654357, dphi_k_st: 0.15199521122299084, dphi_k_sw: 0.0626724333098826, dphi_a_st: 0.03923156310371894, bias: -0.25621245159014255}
      inter_leg: {phi_t_st: 0.23104536405610604, phi_il: -0.08315616845139119, phi_k_st: 0.058869836492827364, phi_k_sw: -0.11735662578041382, phi_a_st: 0.1403553684524915, dphi_il: -0.42335141880958377, bias: 0.8039372477099936}
      stance_knee: {phi_k_st: -0.039956459788695754, dphi_k_st: -0.03617465020418948, bias: 0.04617648430859441}
      swing_knee: {phi_k_sw: 0.16073934984558869, dphi_k_sw: 0.03290454935193074, bias: -0.19355620406324853}
      stance_ankle: {phi_b: 0.1127120602457818, phi_k_st: -0.022387790400600002, phi_a_st: 0.162607606621142, phi_a_sw: 0.1445248920824314, dphi_t_st: 0.05785204180509877, dphi_il: 0.09368760421439279, dphi_k_st: -0.13725398162244465, dphi_a_st: 0.019612844885821254, dphi_a_sw: 0.017974834682451625, bias: -0.39382813325132615}
      swing_ankle: {phi_a_sw: 0.07379897618785122, dphi_a_sw: 0.17395723891312315, bias: 0.029140589452297257}
      hip_adduction: {phi_a_st: 0.002809845601568943, dphi_a_st: 0.000629038820457754, phi_roll: 0.05495684336342968, phi_yaw: -0.0743830911037816, phi_add: 0.17821278148813405, dphi_roll: 0.3804853281155333, dphi_yaw: 0.058754056600109426, dphi_add: -0.019120190979492843, bias: 0.16291278182370508}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.042318947746807, stance_knee: 1.0124233996289722, swing_knee: 1.0668238506896328, stance_ankle: 0.9825204245717731, swing_ankle: 0.9343904532084018, hip_adduction: 1.0191173590517002}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.1250543344905324}
      inter_leg: {kp: 28.163288131104917, kd: 0.2486488989997324}
      stance_knee: {kp: 39.65760820646469, kd: 1.0964472960499172}
      swing_knee: {kp: 2.5833221205011925, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40803865535678274}
      hip_adduction: {kp: 15.656924673261003, kd: 1.1141634340795963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.06110786016781441, dphi_b: -0.1913500494194611, dphi_k_st: 0.14067094813117412, dphi_k_sw: 0.06493461572062367, dphi_a_st: 0.03485933487262693, bias: -0.2790327129440877}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.0949939237863279, phi_k_st: 0.06679289828096151, phi_k_sw: -0.11403825748883518, phi_a_st: 0.15189530787140879, dphi_il: -0.4238750379465819, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.0315366695619897, dphi_k_st: -0.025521678472967952, bias: 0.043097989097168485}
      swing_knee: {phi_k_sw: 0.12170649815880778, dphi_k_sw: 0.06106500847282936, bias: -0.23629338247435058}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: -0.003932692786729191, phi_a_st: 0.14413706528544934, phi_a_sw: 0.1575889139288711, dphi_t_st: 0.054847153890369364, dphi_il: 0.10598361568723885, dphi_k_st: -0.083181812325432, dphi_a_st: 0.0269904401177279, dphi_a_sw: 0.03179127440845263, bias: -0.40974762863943803}
      swing_ankle: {phi_a_sw: 0.05236750669419599, dphi_a_sw: 0.1512169156651026, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.06960411694137786, dphi_a_st: 0.042018637486021304, phi_roll: 0.08691917041622377, phi_yaw: -0.06220335854408131, phi_add: 0.16044414923157585, dphi_roll: 0.35526960644047445, dphi_yaw: 0.07772783640601975, dphi_add: -0.02833833470548947, bias: 0.18051386860098337}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9768918886875188, inter_leg: 1.037810765394991, stance_knee: 1.0174398914429017, swing_knee: 1.0741673810462211, stance_ankle: 0.9979832704523743, swing_ankle: 0.9077503772770396, hip_adduction: 1.0618106159048997}
    pd_gains:
      upper_body: {kp: 36.72062970756416, kd: 1.1207456180276645}
      inter_leg: {kp: 28.12756195738686, kd: 0.26761019472847786}
      stance_knee: {kp: 39.59348599248166, kd: 1.0754820752437102}
      swing_knee: {kp: 2.575101928244352, kd: 0.05958255912857304}
      stance_ankle: {kp: 34.320547252309126, kd: 0.40465554844827695}
      swing_ankle: {kp: 6.709878421496985, kd: 0.38735691641277953}
      hip_adduction: {kp: 15.646216469632256, kd: 1.121439177296981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11678652255036859, phi_a_st: 0.05038721539090868, dphi_b: -0.20012414349508134, dphi_k_st: 0.14814198075377868, dphi_k_sw: 0.0893069165736961, dphi_a_st: 0.04306918299854032, bias: -0.3130774015402213}
      inter_leg: {phi_t_st: 0.17537994434140047, phi_il: -0.0923979324096775, phi_k_st: 0.059287344438031346, phi_k_sw: -0.10028264838111173, phi_a_st: 0.15935864325193969, dphi_il: -0.4215327454657291, bias: 0.8089068310005182}
      stance_knee: {phi_k_st: -0.032882357011910876, dphi_k_st: -0.03747161881354358, bias: 0.06592618984420921}
      swing_knee: {phi_k_sw: 0.12025350430871717, dphi_k_sw: 0.014646955430821361, bias: -0.23042728935084295}
      stance_ankle: {phi_b: 0.06971551222034827, phi_k_st: -0.013352481007609421, phi_a_st: 0.1468419243593195, phi_a_sw: 0.1617132138318847, dphi_t_st: 0.05977613703327805, dphi_il: 0.08846015606894886, dphi_k_st: -0.11405798812493989, dphi_a_st: 0.016613398428711828, dphi_a_sw: 0.03448408438229099, bias: -0.3999030878533462}
      swing_ankle: {phi_a_sw: 0.03838050113606384, dphi_a_sw: 0.19552456985786854, bias: 0.02725979848189777}
      hip_adduction: {phi_a_st: 0.03155051520324495, dphi_a_st: 0.07581777405203936, phi_roll: 0.058839106184665375, phi_yaw: -0.06614120651160837, phi_add: 0.15921132400374205, dphi_roll: 0.40835181445808333, dphi_yaw: 0.07944626271781725, dphi_add: 0.025085696827096656, bias: 0.17252442291920633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9757765355294865, inter_leg: 1.0844388188758847, stance_knee: 1.0192069280047655, swing_knee: 1.0541655829568977, stance_ankle: 1.0177099622456278, swing_ankle: 0.9433248115692671, hip_adduction: 1.021364022772567}
    pd_gains:
      upper_body: {kp: 36.7447761318941, kd: 1.0800545991712893}
      inter_leg: {kp: 28.16727241880665, kd: 0.250551729235744}
      stance_knee: {kp: 39.624648769999474, kd: 1.0915611546247888}
      swing_knee: {kp: 2.6181626500537916, kd: 0.03519630609197793}
      stance_ankle: {kp: 34.33977191732494, kd: 0.41428961546876986}
      swing_ankle: {kp: 6.614876035137454, kd: 0.39668595900704445}
      hip_adduction: {kp: 15.572627839472787, kd: 1.136344462868059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13367676260009345, phi_a_st: 0.06510027264024566, dphi_b: -0.15615008686040835, dphi_k_st: 0.14271671471672437, dphi_k_sw: 0.0925640211309651, dphi_a_st: 0.029583990693265783, bias: -0.2652121333478258}
      inter_leg: {phi_t_st: 0.2135071047262925, phi_il: -0.07592678782873803, phi_k_st: 0.032313030373334196, phi_k_sw: -0.11418231216401888, phi_a_st: 0.1477652457577931, dphi_il: -0.382922605772065, bias: 0.8105813167432725}
      stance_knee: {phi_k_st: -0.05681582371048264, dphi_k_st: -0.03247015641528996, bias: 0.03484749607819926}
      swing_knee: {phi_k_sw: 0.138244666555452, dphi_k_sw: 0.0031733752126081325, bias: -0.18637162226822823}
      stance_ankle: {phi_b: 0.09709676304551804, phi_k_st: -0.02531565484797011, phi_a_st: 0.16609755778576685, phi_a_sw: 0.15644060396111173, dphi_t_st: 0.03745143201790208, dphi_il: 0.09321432201806575, dphi_k_st: -0.09969256851200252, dphi_a_st: 0.030957894316465992, dphi_a_sw: 0.019692268476832975, bias: -0.41088297479564867}
      swing_ankle: {phi_a_sw: 0.01802084090021506, dphi_a_sw: 0.15843447059701446, bias: 0.009867575358372635}
      hip_adduction: {phi_a_st: 0.03911730285109062, dphi_a_st: 0.0334282319156996, phi_roll: 0.04445392037620536, phi_yaw: -0.06682725272840197, phi_add: 0.14941442095865606, dphi_roll: 0.3624125586068122, dphi_yaw: 0.08751328361022104, dphi_add: -0.008595213361326362, bias: 0.17250327864937776}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9750673533461759, inter_leg: 1.078983581843284, stance_knee: 1.020865443057185, swing_knee: 1.0514722185041936, stance_ankle: 0.9783764510946286, swing_ankle: 0.9151949602434926, hip_adduction: 1.0231253627150447}
    pd_gains:
      upper_body: {kp: 36.718193431226304, kd: 1.1122175814704147}
      inter_leg: {kp: 28.110781891715632, kd: 0.24267506763074653}
      stance_knee: {kp: 39.627509706095395, kd: 1.1046176808119987}
      swing_knee: {kp: 2.586633843558605, kd: 0.05628297230563804}
      stance_ankle: {kp: 34.33670916251329, kd: 0.4122936898098557}
      swing_ankle: {kp: 6.687184349538863, kd: 0.41007481752766595}
      hip_adduction: {kp: 15.568676479039114, kd: 1.1521926828192146}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.06576858792621337, dphi_b: -0.14396833259078362, dphi_k_st: 0.1490473622449089, dphi_k_sw: 0.08251461407287548, dphi_a_st: 0.011431720625513602, bias: -0.2869700135025878}
      inter_leg: {phi_t_st: 0.20894430732952196, phi_il: -0.07379946685497218, phi_k_st: 0.06114010802757035, phi_k_sw: -0.12443248716495409, phi_a_st: 0.1477467257806574, dphi_il: -0.39572571817768826, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.050299384793538834, dphi_k_st: 0.03658832343845793, bias: 0.035922499535100925}
      swing_knee: {phi_k_sw: 0.12304995600803514, dphi_k_sw: -0.006006305493071697, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: -0.016536148440381496, phi_a_st: 0.1391849329052621, phi_a_sw: 0.12187540382168667, dphi_t_st: 0.06667560639615788, dphi_il: 0.0965677552908548, dphi_k_st: -0.11228019072688226, dphi_a_st: 0.022399523852433583, dphi_a_sw: 0.019598765744977348, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.020184992226561338, dphi_a_sw: 0.15788103597005326, bias: 0.007046637295666134}
      hip_adduction: {phi_a_st: 0.027400194269423698, dphi_a_st: 0.045985575627674795, phi_roll: 0.05097670278315069, phi_yaw: -0.08819030881035336, phi_add: 0.15663796782270983, dphi_roll: 0.3645459900469623, dphi_yaw: 0.08998928184994391, dphi_add: -0.00932456088082113, bias: 0.16053804413606135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428720016920741, inter_leg: 1.0490176763884826, stance_knee: 0.9829290606322576, swing_knee: 1.069186229148161, stance_ankle: 0.9571297144655937, swing_ankle: 0.917395250178988, hip_adduction: 1.0299172991605023}
    pd_gains:
      upper_body: {kp: 36.75909171719627, kd: 1.1113143476085319}
      inter_leg: {kp: 28.170720272423726, kd: 0.25669464128215835}
      stance_knee: {kp: 39.607905477942126, kd: 1.090557504497869}
      swing_knee: {kp: 2.5764876924209035, kd: 0.04606403232714342}
      stance_ankle: {kp: 34.327068061858384, kd: 0.42275205652298964}
      swing_ankle: {kp: 6.614199077173194, kd: 0.39888995845459685}
      hip_adduction: {kp: 15.653993725391022, kd: 1.1536846694809855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10440042753038697, phi_a_st: 0.0577859200939409, dphi_b: -0.16172678169560528, dphi_k_st: 0.16654227626100507, dphi_k_sw: 0.07445385508980551, dphi_a_st: 0.026549253585853742, bias: -0.28058789761503217}
      inter_leg: {phi_t_st: 0.17992973783539057, phi_il: -0.08778145930124422, phi_k_st: 0.03830146048479421, phi_k_sw: -0.08672595377487283, phi_a_st: 0.15941666967454166, dphi_il: -0.4370932401936474, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.054066746236769804, dphi_k_st: -0.0181230565532298, bias: 0.054733844934644664}
      swing_knee: {phi_k_sw: 0.16086686319408036, dphi_k_sw: -0.0006187654004505111, bias: -0.17624574852466166}
      stance_ankle: {phi_b: 0.07085200308380289, phi_k_st: -0.023446000143984097, phi_a_st: 0.15739705345727598, phi_a_sw: 0.1651654074418997, dphi_t_st: 0.04893341161502077, dphi_il: 0.09274730668497154, dphi_k_st: -0.11792503313973317, dphi_a_st: 0.02432627191244039, dphi_a_sw: 0.031670946068189036, bias: -0.41100280593354177}
      swing_ankle: {phi_a_sw: 0.027374981573090575, dphi_a_sw: 0.1954986920368457, bias: 0.01660395951596829}
      hip_adduction: {phi_a_st: 0.04621140877459772, dphi_a_st: 0.010246996002149004, phi_roll: 0.0467750082789158, phi_yaw: -0.07022095988459964, phi_add: 0.15445147581397692, dphi_roll: 0.36077623087863187, dphi_yaw: 0.07063778602011726, dphi_add: -0.043531115458900524, bias: 0.16941534961403312}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935527489484464, inter_leg: 1.0268843007814132, stance_knee: 0.9829290606322576, swing_knee: 1.069186229148161, stance_ankle: 0.9803949690319126, swing_ankle: 0.9350426296151073, hip_adduction: 1.0191737574083795}
    pd_gains:
      upper_body: {kp: 36.72313058900163, kd: 1.1101295054543907}
      inter_leg: {kp: 28.151185941654383, kd: 0.25669464128215835}
      stance_knee: {kp: 39.62459332611596, kd: 1.0580629392336267}
      swing_knee: {kp: 2.6284354084872916, kd: 0.03867694631983317}
      stance_ankle: {kp: 34.31436967705174, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.656974905594003, kd: 0.39888995845459685}
      hip_adduction: {kp: 15.569544736397505, kd: 1.1093318278547508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09775126884982235, phi_a_st: 0.07106151297283736, dphi_b: -0.18821614821953578, dphi_k_st: 0.17758852696460187, dphi_k_sw: 0.07445385508980551, dphi_a_st: 0.04449555199595403, bias: -0.2850660363078574}
      inter_leg: {phi_t_st: 0.20034873371467862, phi_il: -0.058469165710731075, phi_k_st: 0.04816159948919299, phi_k_sw: -0.10352945287522582, phi_a_st: 0.15199216620594266, dphi_il: -0.4370932401936474, bias: 0.794187436773158}
      stance_knee: {phi_k_st: -0.04349129248174274, dphi_k_st: -0.025782695990028474, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.16086686319408036, dphi_k_sw: -0.012735241568327768, bias: -0.17552500324906695}
      stance_ankle: {phi_b: 0.10229810441165216, phi_k_st: -0.012357798133080364, phi_a_st: 0.15146186671459722, phi_a_sw: 0.1651654074418997, dphi_t_st: 0.06985975086135246, dphi_il: 0.1077110544075612, dphi_k_st: -0.07868175791072031, dphi_a_st: 0.02432627191244039, dphi_a_sw: 0.031670946068189036, bias: -0.4139187442546579}
      swing_ankle: {phi_a_sw: 0.032058066505319976, dphi_a_sw: 0.1895463175333797, bias: 0.01660395951596829}
      hip_adduction: {phi_a_st: 0.056938702319418624, dphi_a_st: 0.010246996002149004, phi_roll: 0.0914676330993804, phi_yaw: -0.09029410887948155, phi_add: 0.1694881003909317, dphi_roll: 0.4090167505303368, dphi_yaw: 0.06673040877190481, dphi_add: -0.043531115458900524, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420894557360899, inter_leg: 1.0789481422999672, stance_knee: 0.9816200067140423, swing_knee: 1.0421906367117404, stance_ankle: 0.983611663721074, swing_ankle: 0.9251054897044685, hip_adduction: 1.0320697318891747}
    pd_gains:
      upper_body: {kp: 36.7610550104627, kd: 1.1123060438297894}
      inter_leg: {kp: 28.11238148218006, kd: 0.2580251073994934}
      stance_knee: {kp: 39.62036944698689, kd: 1.1105468606411795}
      swing_knee: {kp: 2.6141807474870546, kd: 0.05487302988174817}
      stance_ankle: {kp: 34.33850922859827, kd: 0.42542544417804484}
      swing_ankle: {kp: 6.629331054992765, kd: 0.40186696671116273}
      hip_adduction: {kp: 15.578427886464322, kd: 1.1543347958604186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08914199893280404, phi_a_st: 0.06711436702489121, dphi_b: -0.14519458587121944, dphi_k_st: 0.1779721414089553, dphi_k_sw: 0.06836321299592037, dphi_a_st: 0.027963317588793377, bias: -0.28523224104168154}
      inter_leg: {phi_t_st: 0.1903149009876106, phi_il: -0.07113470775085082, phi_k_st: 0.042505330745240266, phi_k_sw: -0.11905578781956715, phi_a_st: 0.14998995159490738, dphi_il: -0.4303544588847758, bias: 0.8168109449363401}
      stance_knee: {phi_k_st: -0.0484821434440654, dphi_k_st: -0.017707138333801338, bias: 0.03987402507938776}
      swing_knee: {phi_k_sw: 0.12336822313135977, dphi_k_sw: 0.022648297508483975, bias: -0.16776573117638433}
      stance_ankle: {phi_b: 0.10340588214002178, phi_k_st: -0.01328368261320793, phi_a_st: 0.1552981960938669, phi_a_sw: 0.16623801413717226, dphi_t_st: 0.036457532535575196, dphi_il: 0.10004649367588692, dphi_k_st: -0.07147163224069092, dphi_a_st: 0.012767879817678025, dphi_a_sw: 0.016419960177752643, bias: -0.41278442395394227}
      swing_ankle: {phi_a_sw: 0.012645116906494924, dphi_a_sw: 0.163351671272627, bias: 0.01811914191874093}
      hip_adduction: {phi_a_st: 0.024937550041299432, dphi_a_st: 0.011808791908038886, phi_roll: 0.10206736968196921, phi_yaw: -0.1000291214427486, phi_add: 0.18660587494463524, dphi_roll: 0.3723884305060786, dphi_yaw: 0.07266288911365226, dphi_add: -0.040988541145721334, bias: 0.15658195341495965}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9384113217888443, inter_leg: 1.0089560431349425, stance_knee: 0.9920697204944817, swing_knee: 1.0648951313349848, stance_ankle: 0.9653200770874185, swing_ankle: 0.9352794472412175, hip_adduction: 1.0181398643972939}
    pd_gains:
      upper_body: {kp: 36.7277244814744, kd: 1.1120546891298346}
      inter_leg: {kp: 28.15539673734245, kd: 0.23521691359070745}
      stance_knee: {kp: 39.61048579235302, kd: 1.1142570971925065}
      swing_knee: {kp: 2.6181866410352237, kd: 0.046078435320319994}
      stance_ankle: {kp: 34.310499226046105, kd: 0.4322237248597641}
      swing_ankle: {kp: 6.682412863818961, kd: 0.41922220885527695}
      hip_adduction: {kp: 15.57437702892366, kd: 1.1603274696549302}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10153497795259846, phi_a_st: 0.07833338452023003, dphi_b: -0.14761821624427132, dphi_k_st: 0.1818443842904937, dphi_k_sw: 0.06636307620110343, dphi_a_st: 0.04515847975012891, bias: -0.28392861726158897}
      inter_leg: {phi_t_st: 0.20084392265216336, phi_il: -0.05959501847746695, phi_k_st: 0.03537160085942655, phi_k_sw: -0.12403453141038688, phi_a_st: 0.13697233487900967, dphi_il: -0.418253621754924, bias: 0.8211279981684408}
      stance_knee: {phi_k_st: -0.05058821223514164, dphi_k_st: -0.02714550528602358, bias: 0.03728591499750984}
      swing_knee: {phi_k_sw: 0.14151234479803196, dphi_k_sw: 0.015660115401767042, bias: -0.16938442159761086}
      stance_ankle: {phi_b: 0.08413326107611853, phi_k_st: -0.010727729285110158, phi_a_st: 0.15374167502098335, phi_a_sw: 0.1518228980585703, dphi_t_st: 0.07871005645149197, dphi_il: 0.09814921912051883, dphi_k_st: -0.08207436293314552, dphi_a_st: 0.030452157271955254, dphi_a_sw: 0.01966400901859297, bias: -0.40083476219032943}
      swing_ankle: {phi_a_sw: 0.036201201541171714, dphi_a_sw: 0.16570168226074605, bias: 0.040101181518465506}
      hip_adduction: {phi_a_st: 0.07279052227683457, dphi_a_st: 0.056368425732305015, phi_roll: 0.05643803280654829, phi_yaw: -0.08041346124900094, phi_add: 0.16998087233579434, dphi_roll: 0.39961734202213217, dphi_yaw: 0.08349624198082796, dphi_add: 0.00940400574725678, bias: 0.16771370923693038}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429362126599279, inter_leg: 1.038147226233683, stance_knee: 1.0414728540773237, swing_knee: 1.0599898287159275, stance_ankle: 0.968974549264573, swing_ankle: 0.9120221607095136, hip_adduction: 1.0208625430358083}
    pd_gains:
      upper_body: {kp: 36.7709340519644, kd: 1.0964071892147493}
      inter_leg: {kp: 28.15055631797411, kd: 0.2525921585383335}
      stance_knee: {kp: 39.611035062295194, kd: 1.0773350793990195}
      swing_knee: {kp: 2.550712601172961, kd: 0.05868947475156995}
      stance_ankle: {kp: 34.315733670649486, kd: 0.43269305943823777}
      swing_ankle: {kp: 6.630989994837731, kd: 0.3831078910445663}
      hip_adduction: {kp: 15.625928257644052, kd: 1.143499914014199}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12324120250783532, phi_a_st: 0.055515978105403485, dphi_b: -0.1618728609064136, dphi_k_st: 0.16755605586308517, dphi_k_sw: 0.08816257402971232, dphi_a_st: 0.0457337006891506, bias: -0.28137938202970675}
      inter_leg: {phi_t_st: 0.17596427055608882, phi_il: -0.06434968862106048, phi_k_st: 0.06688769879002275, phi_k_sw: -0.11845980448224111, phi_a_st: 0.10085425873973178, dphi_il: -0.4300465524506012, bias: 0.7912000298900059}
      stance_knee: {phi_k_st: -0.03278932183522034, dphi_k_st: 0.018468750794655205, bias: 0.055513200873030785}
      swing_knee: {phi_k_sw: 0.1229434061455518, dphi_k_sw: 0.026943466081926788, bias: -0.2282829643739684}
      stance_ankle: {phi_b: 0.10257897253425842, phi_k_st: -0.029149730380915825, phi_a_st: 0.14332074350525661, phi_a_sw: 0.1558285693095238, dphi_t_st: 0.07002755248932178, dphi_il: 0.10414335286924617, dphi_k_st: -0.08286860816925336, dphi_a_st: 0.02862338724563029, dphi_a_sw: 0.04070183386203724, bias: -0.4041599911829668}
      swing_ankle: {phi_a_sw: 0.0760395899002131, dphi_a_sw: 0.1439045812151722, bias: 0.027600099921674753}
      hip_adduction: {phi_a_st: 0.10850136644842315, dphi_a_st: 0.015745769165707305, phi_roll: 0.07964023156017029, phi_yaw: -0.05418822273994957, phi_add: 0.1703315476489752, dphi_roll: 0.33509304155924974, dphi_yaw: 0.07350290587720727, dphi_add: -0.040592521817220985, bias: 0.15703490871389117}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9736989642066313, inter_leg: 1.019006279706573, stance_knee: 1.0361430469081552, swing_knee: 1.050261790135855, stance_ankle: 0.9852387144419233, swing_ankle: 0.9395620294330664, hip_adduction: 1.0390893850777079}
    pd_gains:
      upper_body: {kp: 36.770661773764125, kd: 1.1142567751609695}
      inter_leg: {kp: 28.141288329553966, kd: 0.27546615022268894}
      stance_knee: {kp: 39.63034474164123, kd: 1.1039257762291912}
      swing_knee: {kp: 2.588151634323148, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.42305567253985954}
      hip_adduction: {kp: 15.603520335632252, kd: 1.0939991132752949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09217112323994417, phi_a_st: 0.06304367325939475, dphi_b: -0.14924050848599968, dphi_k_st: 0.15445965876932302, dphi_k_sw: 0.071286418881312, dphi_a_st: 0.03485933487262693, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.0740858048892529, phi_k_st: 0.06679289828096151, phi_k_sw: -0.13292949387248787, phi_a_st: 0.15004482251239273, dphi_il: -0.43152129717387677, bias: 0.784417698896909}
      stance_knee: {phi_k_st: -0.05648994829659035, dphi_k_st: -0.042026286342174576, bias: 0.05599802368953179}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.06106500847282936, bias: -0.1834145315954512}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: 0.007836645398043273, phi_a_st: 0.17373778225505154, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.07359401393614108, dphi_il: 0.10123289286097636, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02796443937842874, dphi_a_sw: 0.04185842214453878, bias: -0.40538260663426107}
      swing_ankle: {phi_a_sw: 0.02909157346902196, dphi_a_sw: 0.1512169156651026, bias: 0.0350885396890895}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.03654733909283836, phi_roll: 0.06343134531245014, phi_yaw: -0.07241829491648824, phi_add: 0.16044414923157585, dphi_roll: 0.41387487216693314, dphi_yaw: 0.11594370545057645, dphi_add: -0.0004959627893989835, bias: 0.17577170275902743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9737120724731789, inter_leg: 1.079480709914855, stance_knee: 0.9876456372857366, swing_knee: 1.050756378934951, stance_ankle: 1.0121503529462035, swing_ankle: 0.9390433018266288, hip_adduction: 1.039987187122336}
    pd_gains:
      upper_body: {kp: 36.781638196998905, kd: 1.113232217249982}
      inter_leg: {kp: 28.143380889526636, kd: 0.22682392176954722}
      stance_knee: {kp: 39.63274820058564, kd: 1.0976111109245232}
      swing_knee: {kp: 2.583931111299269, kd: 0.04455593684328951}
      stance_ankle: {kp: 34.30118141126445, kd: 0.4160518789841566}
      swing_ankle: {kp: 6.614179443746346, kd: 0.4094560671072284}
      hip_adduction: {kp: 15.597458936880976, kd: 1.099639413731972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10824110361727111, phi_a_st: 0.058733648468931865, dphi_b: -0.18746722711189168, dphi_k_st: 0.15372955794309062, dphi_k_sw: 0.088371762415659, dphi_a_st: 0.009329664272644127, bias: -0.25631555882440327}
      inter_leg: {phi_t_st: 0.2011783227522, phi_il: -0.06909254299593613, phi_k_st: 0.06172194238861043, phi_k_sw: -0.13428168705684942, phi_a_st: 0.1443161259729793, dphi_il: -0.38863888071266467, bias: 0.7788520841328519}
      stance_knee: {phi_k_st: -0.058632263041472614, dphi_k_st: -0.04867320423785308, bias: 0.028232672212554454}
      swing_knee: {phi_k_sw: 0.1280900808549471, dphi_k_sw: 0.034097998529402665, bias: -0.1828712639235839}
      stance_ankle: {phi_b: 0.08935629863599374, phi_k_st: -0.0033355561592291584, phi_a_st: 0.17009310107269499, phi_a_sw: 0.14877886449246164, dphi_t_st: 0.06735148417624068, dphi_il: 0.09702395162029906, dphi_k_st: -0.1074898108117493, dphi_a_st: 0.026714986158221363, dphi_a_sw: 0.03247950172350843, bias: -0.41340600197327654}
      swing_ankle: {phi_a_sw: 0.0539379333674268, dphi_a_sw: 0.19113732428806485, bias: 0.020648543414461824}
      hip_adduction: {phi_a_st: 0.04169508720851383, dphi_a_st: 0.06469814271051136, phi_roll: 0.054238150228649105, phi_yaw: -0.06766711096071548, phi_add: 0.15868691800114837, dphi_roll: 0.39016615272859434, dphi_yaw: 0.07722436595511187, dphi_add: -0.012078147345125596, bias: 0.1680075800661138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639178451703252, inter_leg: 1.078117335127056, stance_knee: 1.0266033992851276, swing_knee: 1.062945904471829, stance_ankle: 0.9949933831361016, swing_ankle: 0.9139123653977047, hip_adduction: 1.0159665628684433}
    pd_gains:
      upper_body: {kp: 36.74165746756209, kd: 1.1255122427851678}
      inter_leg: {kp: 28.10944067261751, kd: 0.2607431314130537}
      stance_knee: {kp: 39.609969292335855, kd: 1.0754399036784517}
      swing_knee: {kp: 2.627030591649929, kd: 0.040138125216574935}
      stance_ankle: {kp: 34.332957726021675, kd: 0.43292945800447435}
      swing_ankle: {kp: 6.602971353273006, kd: 0.3838243431397974}
      hip_adduction: {kp: 15.607872516054714, kd: 1.1465778736396437}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12042327782044909, phi_a_st: 0.06311230180992107, dphi_b: -0.1616243576419841, dphi_k_st: 0.14495789014653424, dphi_k_sw: 0.08752963811418028, dphi_a_st: 0.07160214967202602, bias: -0.2652167320843085}
      inter_leg: {phi_t_st: 0.19234144732270514, phi_il: -0.08377589617361589, phi_k_st: 0.03633474420462349, phi_k_sw: -0.12006426885487266, phi_a_st: 0.15209122055856525, dphi_il: -0.4163956208933633, bias: 0.8054083332074167}
      stance_knee: {phi_k_st: -0.01762907489136473, dphi_k_st: 0.047031375735265966, bias: 0.05043453655842558}
      swing_knee: {phi_k_sw: 0.1797579523828043, dphi_k_sw: 0.035560305132904375, bias: -0.2089318120176176}
      stance_ankle: {phi_b: 0.09392238602344954, phi_k_st: -0.01220231422175588, phi_a_st: 0.1745380375585209, phi_a_sw: 0.1577149737820386, dphi_t_st: 0.05708365590224393, dphi_il: 0.10429212797552147, dphi_k_st: -0.0926699138157112, dphi_a_st: 0.03558286398763483, dphi_a_sw: 0.01813605241568452, bias: -0.41478356545626255}
      swing_ankle: {phi_a_sw: 0.076417349976113, dphi_a_sw: 0.12865822609679467, bias: 0.03700801408568252}
      hip_adduction: {phi_a_st: 0.10823616337696505, dphi_a_st: 0.07773959381948817, phi_roll: 0.07221617604889992, phi_yaw: -0.09457809256882939, phi_add: 0.18358494444664736, dphi_roll: 0.33141617362904163, dphi_yaw: 0.05481374862281756, dphi_add: -0.04372481375039794, bias: 0.17890601325093713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456062979130672, inter_leg: 1.0170339640754262, stance_knee: 1.0380761000709309, swing_knee: 1.0525567027956213, stance_ankle: 0.9872895426072019, swing_ankle: 0.8668262741283909, hip_adduction: 1.047677935576131}
    pd_gains:
      upper_body: {kp: 36.79133975275978, kd: 1.069683696061907}
      inter_leg: {kp: 28.179501444294903, kd: 0.24271677342560583}
      stance_knee: {kp: 39.621014179371684, kd: 1.0825964098920466}
      swing_knee: {kp: 2.5536062716425034, kd: 0.06243029025317267}
      stance_ankle: {kp: 34.35187923712667, kd: 0.4143924524289974}
      swing_ankle: {kp: 6.636610679756225, kd: 0.3458827546574107}
      hip_adduction: {kp: 15.60966796311766, kd: 1.1753946620872033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10363554405681571, phi_a_st: 0.06449496106854403, dphi_b: -0.1493910042507929, dphi_k_st: 0.1636129611652756, dphi_k_sw: 0.09127238739495858, dphi_a_st: 0.03983633664973611, bias: -0.2590387740182872}
      inter_leg: {phi_t_st: 0.2015090298013545, phi_il: -0.08578424025346368, phi_k_st: 0.059217823918372756, phi_k_sw: -0.1139721142368848, phi_a_st: 0.14041057605627397, dphi_il: -0.39916514513066914, bias: 0.80771290273881}
      stance_knee: {phi_k_st: -0.0391787284991311, dphi_k_st: -0.016173227127150185, bias: 0.05529045805351934}
      swing_knee: {phi_k_sw: 0.16246486141813005, dphi_k_sw: 0.03493224121624186, bias: -0.2529250084029897}
      stance_ankle: {phi_b: 0.11684019562118471, phi_k_st: 0.009888188663460048, phi_a_st: 0.1506559015279716, phi_a_sw: 0.14313913200009334, dphi_t_st: 0.07167223736425006, dphi_il: 0.10121542077948349, dphi_k_st: -0.07626606297492013, dphi_a_st: 0.033884450559035, dphi_a_sw: 0.02815887114143676, bias: -0.4120350207507114}
      swing_ankle: {phi_a_sw: 0.022532174074458476, dphi_a_sw: 0.15949268511775627, bias: 0.04682298270515627}
      hip_adduction: {phi_a_st: 0.10194014218104662, dphi_a_st: 0.04339200654279929, phi_roll: 0.061143894693745565, phi_yaw: -0.06960203493285494, phi_add: 0.1332090209621853, dphi_roll: 0.3713003167063043, dphi_yaw: 0.055460430278999676, dphi_add: -0.028763738222430953, bias: 0.15678978485820658}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9766979462261718, inter_leg: 1.027623048322588, stance_knee: 1.0390656772383977, swing_knee: 1.0594967539822653, stance_ankle: 1.0113804545536154, swing_ankle: 0.9237229858658926, hip_adduction: 1.019263322899223}
    pd_gains:
      upper_body: {kp: 36.77689696773581, kd: 1.118554215612758}
      inter_leg: {kp: 28.145704371836853, kd: 0.2455908210068756}
      stance_knee: {kp: 39.62710774021174, kd: 1.0993662116489844}
      swing_knee: {kp: 2.5493179835311452, kd: 0.05691489039895528}
      stance_ankle: {kp: 34.32042511139822, kd: 0.4280427247445954}
      swing_ankle: {kp: 6.625994525905963, kd: 0.3854907737838843}
      hip_adduction: {kp: 15.629737589984448, kd: 1.1446028562877908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12583586389651435, phi_a_st: 0.06081805305103983, dphi_b: -0.16431965685444136, dphi_k_st: 0.17254869483999266, dphi_k_sw: 0.07917141296100444, dphi_a_st: 0.013239179501848745, bias: -0.2733093151990364}
      inter_leg: {phi_t_st: 0.17894924397704598, phi_il: -0.06546167036429294, phi_k_st: 0.061497889810189096, phi_k_sw: -0.12543560151230995, phi_a_st: 0.1497520997819466, dphi_il: -0.428367373570862, bias: 0.7856392095417429}
      stance_knee: {phi_k_st: -0.03300833023260753, dphi_k_st: 0.01101392405033768, bias: 0.03748756305890565}
      swing_knee: {phi_k_sw: 0.12305084726366301, dphi_k_sw: 0.0336807342568281, bias: -0.18240516653429534}
      stance_ankle: {phi_b: 0.09535808011841963, phi_k_st: -0.017638412971179053, phi_a_st: 0.1427518956921696, phi_a_sw: 0.14544668655781334, dphi_t_st: 0.07145823033562586, dphi_il: 0.1089507923637419, dphi_k_st: -0.0899221420921153, dphi_a_st: 0.028719936417756615, dphi_a_sw: 0.041902148095314076, bias: -0.4072305868895698}
      swing_ankle: {phi_a_sw: 0.08166052529043194, dphi_a_sw: 0.18795448899721828, bias: 0.029186123449190228}
      hip_adduction: {phi_a_st: 0.09023701652283568, dphi_a_st: 0.017346438906998784, phi_roll: 0.08651751031516125, phi_yaw: -0.06860258687515823, phi_add: 0.1705607165867376, dphi_roll: 0.337968161737819, dphi_yaw: 0.06676746985759603, dphi_add: -0.018954176284016536, bias: 0.16046070615857808}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935527489484464, inter_leg: 1.0296907530935255, stance_knee: 0.989945274413647, swing_knee: 1.059238132087533, stance_ankle: 1.0069276767918534, swing_ankle: 0.9385181849268036, hip_adduction: 1.0191737574083795}
    pd_gains:
      upper_body: {kp: 36.72313058900163, kd: 1.088983220995923}
      inter_leg: {kp: 28.150714435223936, kd: 0.2507215834864536}
      stance_knee: {kp: 39.64511594568322, kd: 1.090480030055793}
      swing_knee: {kp: 2.6245988188405636, kd: 0.044143116649102296}
      stance_ankle: {kp: 34.337544082985566, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.616072743808482, kd: 0.40687235939990335}
      hip_adduction: {kp: 15.575513870160867, kd: 1.1093318278547508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13023609359187377, phi_a_st: 0.021925464669517118, dphi_b: -0.18728211917492116, dphi_k_st: 0.1744213613432081, dphi_k_sw: 0.06339634657276917, dphi_a_st: 0.040089143508518645, bias: -0.250237168052487}
      inter_leg: {phi_t_st: 0.20034873371467862, phi_il: -0.058469165710731075, phi_k_st: 0.025435253140133576, phi_k_sw: -0.12368870255936759, phi_a_st: 0.15199216620594266, dphi_il: -0.42287376139783606, bias: 0.794187436773158}
      stance_knee: {phi_k_st: -0.04475086950400497, dphi_k_st: -0.02849754451711582, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.1336567296396919, dphi_k_sw: 0.03318104761101451, bias: -0.17552500324906695}
      stance_ankle: {phi_b: 0.08035299679824402, phi_k_st: -0.01129511551445475, phi_a_st: 0.16158317178700915, phi_a_sw: 0.16461235553050477, dphi_t_st: 0.06985975086135246, dphi_il: 0.09829683951674405, dphi_k_st: -0.07211293777718362, dphi_a_st: 0.032379550947837045, dphi_a_sw: 0.0206577174545442, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.07285756072724485, dphi_a_sw: 0.17582418318649795, bias: 0.02923532644620893}
      hip_adduction: {phi_a_st: 0.06367444394361962, dphi_a_st: 0.004419226615490131, phi_roll: 0.06537563575749207, phi_yaw: -0.0738229812514753, phi_add: 0.1694881003909317, dphi_roll: 0.3664206440569314, dphi_yaw: 0.06176390889941548, dphi_add: -0.02862177213880027, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9668048543366956, inter_leg: 1.0727987457821946, stance_knee: 1.0103207865328967, swing_knee: 1.06741197419904, stance_ankle: 1.0136276730974545, swing_ankle: 0.943835862913127, hip_adduction: 1.0231421873821207}
    pd_gains:
      upper_body: {kp: 36.731123808222065, kd: 1.07634436895635}
      inter_leg: {kp: 28.164833984442687, kd: 0.25912210173922967}
      stance_knee: {kp: 39.62129860845906, kd: 1.0817388676508617}
      swing_knee: {kp: 2.620316138163849, kd: 0.03369147290853934}
      stance_ankle: {kp: 34.33460040838581, kd: 0.41637899386258703}
      swing_ankle: {kp: 6.611778398891309, kd: 0.39030957178841696}
      hip_adduction: {kp: 15.657023266750818, kd: 1.1388030406823313}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13335078619875865, phi_a_st: 0.07005090151616539, dphi_b: -0.1668644307541403, dphi_k_st: 0.14525067139624182, dphi_k_sw: 0.08371016364616701, dphi_a_st: 0.015976684072690747, bias: -0.2690695946983181}
      inter_leg: {phi_t_st: 0.20465992373297534, phi_il: -0.08106826803850425, phi_k_st: 0.05518901275163018, phi_k_sw: -0.1241081575742503, phi_a_st: 0.12862486402819084, dphi_il: -0.38581303008628703, bias: 0.8075345103120865}
      stance_knee: {phi_k_st: -0.05306437136054635, dphi_k_st: -0.03564192805333617, bias: 0.030966491643094295}
      swing_knee: {phi_k_sw: 0.13816788152891213, dphi_k_sw: 0.006836066681590142, bias: -0.1935264866092567}
      stance_ankle: {phi_b: 0.11368614799031297, phi_k_st: -0.006631459561513928, phi_a_st: 0.15563601676891495, phi_a_sw: 0.14883449217512143, dphi_t_st: 0.04870705052174142, dphi_il: 0.08837014272253874, dphi_k_st: -0.09682470581527843, dphi_a_st: 0.03546914159728659, dphi_a_sw: 0.02365064018527805, bias: -0.40044244050569383}
      swing_ankle: {phi_a_sw: 0.05539190715109834, dphi_a_sw: 0.15071980337820354, bias: 0.027734459623550756}
      hip_adduction: {phi_a_st: 0.03500964285467512, dphi_a_st: 0.037126581342509714, phi_roll: 0.06322522077473983, phi_yaw: -0.06633870604292193, phi_add: 0.15730378463924657, dphi_roll: 0.3602665244206263, dphi_yaw: 0.06051446757407103, dphi_add: -0.003243438068027432, bias: 0.17311828492276315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9421639199161821, inter_leg: 1.0193470529199258, stance_knee: 1.025007764316109, swing_knee: 1.0712388919796874, stance_ankle: 0.9963544058878631, swing_ankle: 0.898818751488426, hip_adduction: 1.0130537200364322}
    pd_gains:
      upper_body: {kp: 36.72107587447561, kd: 1.1003240420746434}
      inter_leg: {kp: 28.157076527938255, kd: 0.25221250846543253}
      stance_knee: {kp: 39.63059436753529, kd: 1.1150734757503633}
      swing_knee: {kp: 2.6273198509803346, kd: 0.031143732734623668}
      stance_ankle: {kp: 34.31694786453189, kd: 0.4131515485328237}
      swing_ankle: {kp: 6.6786936421478496, kd: 0.3898450088258226}
      hip_adduction: {kp: 15.57040226192712, kd: 1.1650270279540604}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10269252369911433, phi_a_st: 0.06685302132451479, dphi_b: -0.14801227781111062, dphi_k_st: 0.14897181241238663, dphi_k_sw: 0.07612049720975025, dphi_a_st: 0.038968212406646066, bias: -0.2937561176497996}
      inter_leg: {phi_t_st: 0.18694140087777983, phi_il: -0.09036732035167837, phi_k_st: 0.030026703832484177, phi_k_sw: -0.09657601028702606, phi_a_st: 0.1519110015735563, dphi_il: -0.42101031929582916, bias: 0.7892028670338757}
      stance_knee: {phi_k_st: -0.033343526717503257, dphi_k_st: -0.03516757965426602, bias: 0.05336133762404451}
      swing_knee: {phi_k_sw: 0.12339238954461854, dphi_k_sw: 0.007914880342045915, bias: -0.17575143586548572}
      stance_ankle: {phi_b: 0.08473421554991468, phi_k_st: -0.0327053669346245, phi_a_st: 0.1663064644645293, phi_a_sw: 0.17795189013082488, dphi_t_st: 0.059628412288029065, dphi_il: 0.11168787302930357, dphi_k_st: -0.10786217412451407, dphi_a_st: 0.03738936740722672, dphi_a_sw: 0.025314866634429972, bias: -0.4081705938260019}
      swing_ankle: {phi_a_sw: 0.05410400113039309, dphi_a_sw: 0.1875049680343952, bias: 0.044295695107878494}
      hip_adduction: {phi_a_st: 0.029973997431343918, dphi_a_st: 0.05970955531818351, phi_roll: 0.06828131305899968, phi_yaw: -0.08913807133348557, phi_add: 0.14919711900623842, dphi_roll: 0.40756403826438525, dphi_yaw: 0.07670436823531758, dphi_add: 0.0032527398360448225, bias: 0.15959059681497106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.0268843007814132, stance_knee: 0.989945274413647, swing_knee: 1.0545933940505288, stance_ankle: 0.9720458555270604, swing_ankle: 0.8801641962687947, hip_adduction: 1.0191737574083795}
    pd_gains:
      upper_body: {kp: 36.72313058900163, kd: 1.1250543344905324}
      inter_leg: {kp: 28.141288329553966, kd: 0.27546615022268894}
      stance_knee: {kp: 39.62153426656047, kd: 1.0964472960499172}
      swing_knee: {kp: 2.6284354084872916, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40117330648077953}
      hip_adduction: {kp: 15.569544736397505, kd: 1.1621456363587026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.06667916601775487, dphi_b: -0.14924050848599968, dphi_k_st: 0.1744213613432081, dphi_k_sw: 0.06339634657276917, dphi_a_st: 0.04449555199595403, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.058469165710731075, phi_k_st: 0.06679289828096151, phi_k_sw: -0.09259314815342264, phi_a_st: 0.15199216620594266, dphi_il: -0.4200946011195669, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.04349129248174274, dphi_k_st: -0.0292744039072461, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: -0.012735241568327768, bias: -0.17552500324906695}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: -0.003932692786729191, phi_a_st: 0.15527092157611067, phi_a_sw: 0.16461235553050477, dphi_t_st: 0.05870313675376375, dphi_il: 0.10598361568723885, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.04185842214453878, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.032058066505319976, dphi_a_sw: 0.1512169156651026, bias: 0.038138236968375455}
      hip_adduction: {phi_a_st: 0.06367444394361962, dphi_a_st: 0.05762072866443195, phi_roll: 0.05094029477097515, phi_yaw: -0.0738229812514753, phi_add: 0.16044414923157585, dphi_roll: 0.41387487216693314, dphi_yaw: 0.08254749850492737, dphi_add: 0.0027520594163252523, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467000962038107, inter_leg: 1.080780428195616, stance_knee: 1.0289175368840222, swing_knee: 1.0744958630613706, stance_ankle: 0.9952956367835227, swing_ankle: 0.9072222722452201, hip_adduction: 1.0218132140654945}
    pd_gains:
      upper_body: {kp: 36.731427546321775, kd: 1.1182338928625115}
      inter_leg: {kp: 28.106819683725348, kd: 0.2547582312266988}
      stance_knee: {kp: 39.62736161025607, kd: 1.110408398150416}
      swing_knee: {kp: 2.6122882597534263, kd: 0.0605727050729296}
      stance_ankle: {kp: 34.33575282640076, kd: 0.4154579409913023}
      swing_ankle: {kp: 6.672462095214671, kd: 0.39487491559419813}
      hip_adduction: {kp: 15.569910840497078, kd: 1.160587084333584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09549122801402077, phi_a_st: 0.07204774383458301, dphi_b: -0.14507785304832743, dphi_k_st: 0.15399650471581625, dphi_k_sw: 0.07187818809964466, dphi_a_st: 0.02259755417390983, bias: -0.2914186348651322}
      inter_leg: {phi_t_st: 0.19043555287770322, phi_il: -0.08159178719801383, phi_k_st: 0.029723588426462347, phi_k_sw: -0.11842190678380293, phi_a_st: 0.15452509143831117, dphi_il: -0.4325930242519278, bias: 0.7956602466980472}
      stance_knee: {phi_k_st: -0.05159570196580042, dphi_k_st: 0.04338303757559727, bias: 0.042794545210619046}
      swing_knee: {phi_k_sw: 0.12804073982064304, dphi_k_sw: 0.0024989561752278375, bias: -0.18512857080268683}
      stance_ankle: {phi_b: 0.09710237193266602, phi_k_st: -0.02525961009572511, phi_a_st: 0.16448244949012333, phi_a_sw: 0.15853371677015768, dphi_t_st: 0.0434716639692176, dphi_il: 0.10956138130018199, dphi_k_st: -0.11326604579013733, dphi_a_st: 0.007391814026608013, dphi_a_sw: 0.02341144023747779, bias: -0.4115277001335346}
      swing_ankle: {phi_a_sw: 0.05627263033257374, dphi_a_sw: 0.15782341079248946, bias: 0.038388260735845}
      hip_adduction: {phi_a_st: 0.026511263960583474, dphi_a_st: 0.06495072751294372, phi_roll: 0.04475956776820508, phi_yaw: -0.08223846416368844, phi_add: 0.15811999889917186, dphi_roll: 0.4041985010979867, dphi_yaw: 0.058044809644445104, dphi_add: -0.0051684388526813015, bias: 0.16179840130305786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357509379843623, inter_leg: 1.0625653404138227, stance_knee: 1.0237851314642747, swing_knee: 1.0759034516759611, stance_ankle: 0.9619156886808955, swing_ankle: 0.914826611407682, hip_adduction: 1.0271145991774422}
    pd_gains:
      upper_body: {kp: 36.774717649808856, kd: 1.1090804613616605}
      inter_leg: {kp: 28.17523820662521, kd: 0.26610566129822455}
      stance_knee: {kp: 39.611469244272406, kd: 1.083904973140241}
      swing_knee: {kp: 2.5753563595470146, kd: 0.052553633741084266}
      stance_ankle: {kp: 34.333428934679155, kd: 0.4144542744593063}
      swing_ankle: {kp: 6.60833587064233, kd: 0.3962070250616756}
      hip_adduction: {kp: 15.644666914802736, kd: 1.1308596807336855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13977087978379416, phi_a_st: 0.051661872605701514, dphi_b: -0.16992176649005133, dphi_k_st: 0.16831642859601456, dphi_k_sw: 0.06779003230883321, dphi_a_st: 0.03045550807667711, bias: -0.29057213550045735}
      inter_leg: {phi_t_st: 0.18960041232365651, phi_il: -0.09568095575684406, phi_k_st: 0.039390256334620365, phi_k_sw: -0.0881300058333581, phi_a_st: 0.16505112228326943, dphi_il: -0.4302573524689493, bias: 0.8155613674742881}
      stance_knee: {phi_k_st: -0.04606909873242403, dphi_k_st: -0.025089811167089186, bias: 0.05301250570873846}
      swing_knee: {phi_k_sw: 0.11420919612473619, dphi_k_sw: 0.008285215813672423, bias: -0.1829881780655846}
      stance_ankle: {phi_b: 0.07053986125849676, phi_k_st: -0.014410853059595375, phi_a_st: 0.1434818482605329, phi_a_sw: 0.14660797505580897, dphi_t_st: 0.04678450311256015, dphi_il: 0.10156574430507193, dphi_k_st: -0.116842758722867, dphi_a_st: 0.030579061012946024, dphi_a_sw: 0.029393846689316026, bias: -0.4058032415802235}
      swing_ankle: {phi_a_sw: 0.03360998286398089, dphi_a_sw: 0.1873339319023405, bias: 0.034435789689835586}
      hip_adduction: {phi_a_st: 0.04188618418537951, dphi_a_st: 0.07623503298414505, phi_roll: 0.09218991712830744, phi_yaw: -0.07015727559564693, phi_add: 0.1598711423331397, dphi_roll: 0.359829736406539, dphi_yaw: 0.06536675815648099, dphi_add: -0.03719438490913173, bias: 0.16740162570477687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9611606581653421, inter_leg: 1.073051820494679, stance_knee: 0.9943902858898831, swing_knee: 1.0734194140890636, stance_ankle: 0.9634617134711776, swing_ankle: 0.9372671462245507, hip_adduction: 1.0518986134013524}
    pd_gains:
      upper_body: {kp: 36.75282184615794, kd: 1.133158690001338}
      inter_leg: {kp: 28.17857453523672, kd: 0.2503677559684808}
      stance_knee: {kp: 39.63270077147473, kd: 1.1056939236540348}
      swing_knee: {kp: 2.5832848784873597, kd: 0.0380384173851205}
      stance_ankle: {kp: 34.33124075986678, kd: 0.41306997911237453}
      swing_ankle: {kp: 6.602736390822552, kd: 0.38959585036934397}
      hip_adduction: {kp: 15.575460320482803, kd: 1.1618386342280296}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13275897841186324, phi_a_st: 0.02375975765040273, dphi_b: -0.1824942770535722, dphi_k_st: 0.1673101903812737, dphi_k_sw: 0.060727708743928424, dphi_a_st: -0.015473730338569233, bias: -0.2607547852501212}
      inter_leg: {phi_t_st: 0.19703620366869537, phi_il: -0.07685690258991444, phi_k_st: 0.06582299340968312, phi_k_sw: -0.1223461368867419, phi_a_st: 0.14520645965551626, dphi_il: -0.4289055517913945, bias: 0.7857146527354262}
      stance_knee: {phi_k_st: -0.06349960351753542, dphi_k_st: -0.03496308557397087, bias: 0.04519531551129892}
      swing_knee: {phi_k_sw: 0.17537436323346994, dphi_k_sw: 0.030772536117007827, bias: -0.19878880118048187}
      stance_ankle: {phi_b: 0.11338074049322375, phi_k_st: -0.0017762136622222018, phi_a_st: 0.16366312419341078, phi_a_sw: 0.14036428770304538, dphi_t_st: 0.060151739208728544, dphi_il: 0.1055537457407358, dphi_k_st: -0.075297641379738, dphi_a_st: 0.036821569278179304, dphi_a_sw: 0.032559523859175064, bias: -0.4117429069821919}
      swing_ankle: {phi_a_sw: 0.09467005484740225, dphi_a_sw: 0.18139020281877755, bias: 0.020379626223254302}
      hip_adduction: {phi_a_st: 0.059360340321669626, dphi_a_st: 0.019559928580633476, phi_roll: 0.06497221540363414, phi_yaw: -0.07006480192186802, phi_add: 0.17328813221358627, dphi_roll: 0.41078072462445187, dphi_yaw: 0.0563965239531676, dphi_add: -0.0260899592884474, bias: 0.16183960390257635}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930258338982054, inter_leg: 1.078568018456668, stance_knee: 1.0215058520307212, swing_knee: 1.0463644830475876, stance_ankle: 0.988831992106682, swing_ankle: 0.9288996133210116, hip_adduction: 1.0339532174660362}
    pd_gains:
      upper_body: {kp: 36.736019126447474, kd: 1.0899096943171136}
      inter_leg: {kp: 28.17368084496687, kd: 0.263602288564844}
      stance_knee: {kp: 39.62940372332455, kd: 1.091076969355519}
      swing_knee: {kp: 2.6241392622143236, kd: 0.06527016376013317}
      stance_ankle: {kp: 34.33366825677455, kd: 0.4128387916280599}
      swing_ankle: {kp: 6.625958247791341, kd: 0.40545194893330666}
      hip_adduction: {kp: 15.567808779576104, kd: 1.155146169228617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09767131584008579, phi_a_st: 0.02401144245102612, dphi_b: -0.18556560431117694, dphi_k_st: 0.1495729664804933, dphi_k_sw: 0.09281104073700985, dphi_a_st: 0.03761038489628045, bias: -0.2468082572279696}
      inter_leg: {phi_t_st: 0.22709553543488809, phi_il: -0.08512054000421289, phi_k_st: 0.02026432794018634, phi_k_sw: -0.11720003298419346, phi_a_st: 0.13559342364029642, dphi_il: -0.43008009518233264, bias: 0.8075367040643714}
      stance_knee: {phi_k_st: -0.04235509558526717, dphi_k_st: 0.039736859380718845, bias: 0.04833643818459027}
      swing_knee: {phi_k_sw: 0.16524923467045632, dphi_k_sw: -0.007161848680520762, bias: -0.19584219514521958}
      stance_ankle: {phi_b: 0.09932292160389765, phi_k_st: -0.018686234601884597, phi_a_st: 0.1604261527520234, phi_a_sw: 0.15192470444088618, dphi_t_st: 0.07117682314337921, dphi_il: 0.09652077765045718, dphi_k_st: -0.11614110398989379, dphi_a_st: 0.03016163990781228, dphi_a_sw: 0.020639165896117723, bias: -0.3915779542779834}
      swing_ankle: {phi_a_sw: 0.01660670937795273, dphi_a_sw: 0.16932637953089397, bias: 0.0359569869337357}
      hip_adduction: {phi_a_st: 0.006753459365081816, dphi_a_st: 0.05898123887873292, phi_roll: 0.056994031765812816, phi_yaw: -0.0778271118665286, phi_add: 0.15338446365386715, dphi_roll: 0.361686572680037, dphi_yaw: 0.08546038212163923, dphi_add: -0.02579948207567554, bias: 0.1545017659788935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942286918718371, inter_leg: 1.0165417021282268, stance_knee: 1.043315923412334, swing_knee: 1.0360096582431588, stance_ankle: 0.9749226913543423, swing_ankle: 0.8860606956924485, hip_adduction: 1.0406049360370635}
    pd_gains:
      upper_body: {kp: 36.730852488651834, kd: 1.1213598439023176}
      inter_leg: {kp: 28.15325623408704, kd: 0.25648277459022534}
      stance_knee: {kp: 39.57995762360459, kd: 1.1131386581300373}
      swing_knee: {kp: 2.6222548563478334, kd: 0.06877213186347747}
      stance_ankle: {kp: 34.32329872581357, kd: 0.4114447610565161}
      swing_ankle: {kp: 6.685420261271398, kd: 0.3976852653644111}
      hip_adduction: {kp: 15.57903163927713, kd: 1.0846554402937396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09830182935759688, phi_a_st: 0.06974496066408449, dphi_b: -0.14909327244699308, dphi_k_st: 0.1890130250997315, dphi_k_sw: 0.0645395971400168, dphi_a_st: -0.011150269354374388, bias: -0.28854960958592285}
      inter_leg: {phi_t_st: 0.20184839610598504, phi_il: -0.06312735587485653, phi_k_st: 0.06933882395851045, phi_k_sw: -0.12463872817617395, phi_a_st: 0.16002536399654552, dphi_il: -0.39107827131234707, bias: 0.8014269017239051}
      stance_knee: {phi_k_st: -0.024337752271858224, dphi_k_st: -0.023367281507684252, bias: 0.03532830270195091}
      swing_knee: {phi_k_sw: 0.14521335223006354, dphi_k_sw: 0.049271167728541024, bias: -0.236069903062981}
      stance_ankle: {phi_b: 0.09530078496678067, phi_k_st: 0.01159299037988484, phi_a_st: 0.1482008120670159, phi_a_sw: 0.1727781315086196, dphi_t_st: 0.0471854123122122, dphi_il: 0.10817239939890144, dphi_k_st: -0.07368239282391877, dphi_a_st: 0.02824691999099829, dphi_a_sw: 0.03350628587044705, bias: -0.38952627302439446}
      swing_ankle: {phi_a_sw: 0.03388830730961371, dphi_a_sw: 0.18883106677780712, bias: 0.03426801727630336}
      hip_adduction: {phi_a_st: 0.07921430077331217, dphi_a_st: 0.043453476143164915, phi_roll: 0.05496500134837736, phi_yaw: -0.06432930692518626, phi_add: 0.15872525504144117, dphi_roll: 0.3948813849090667, dphi_yaw: 0.0754984187382668, dphi_add: -0.029102775749160488, bias: 0.15924919258581333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9486873524128814, inter_leg: 1.014316039316784, stance_knee: 1.025389143951049, swing_knee: 1.0577970410683268, stance_ankle: 0.9723738862608099, swing_ankle: 0.8665276808717045, hip_adduction: 1.0453942065501296}
    pd_gains:
      upper_body: {kp: 36.763667526098935, kd: 1.080839999003227}
      inter_leg: {kp: 28.17805411732735, kd: 0.25108786902228697}
      stance_knee: {kp: 39.63184765988632, kd: 1.0920030769417546}
      swing_knee: {kp: 2.5533769832160176, kd: 0.04989117164346479}
      stance_ankle: {kp: 34.34560554423413, kd: 0.4153178445052449}
      swing_ankle: {kp: 6.628432809339045, kd: 0.35577404598387985}
      hip_adduction: {kp: 15.610970683949896, kd: 1.1705435361275407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11068357572375842, phi_a_st: 0.05784076635108629, dphi_b: -0.15488639754479613, dphi_k_st: 0.16723420568683706, dphi_k_sw: 0.08649971889357484, dphi_a_st: 0.03619947061767276, bias: -0.23960448690157846}
      inter_leg: {phi_t_st: 0.19981295846741773, phi_il: -0.08313726836774743, phi_k_st: 0.04552452020847722, phi_k_sw: -0.09908281853253352, phi_a_st: 0.13243678552662497, dphi_il: -0.3910536388197703, bias: 0.799712609741139}
      stance_knee: {phi_k_st: -0.03104650240130915, dphi_k_st: -0.004503959917714841, bias: 0.05318363602087526}
      swing_knee: {phi_k_sw: 0.1800525608796586, dphi_k_sw: 0.020561928561600572, bias: -0.24936217769451677}
      stance_ankle: {phi_b: 0.11226034784953932, phi_k_st: 0.02360310320200392, phi_a_st: 0.1533432784321293, phi_a_sw: 0.13852115580202978, dphi_t_st: 0.058341168924997674, dphi_il: 0.10319147687109846, dphi_k_st: -0.07936378013717531, dphi_a_st: 0.037824778382894955, dphi_a_sw: 0.03193182789179393, bias: -0.4121109780849318}
      swing_ankle: {phi_a_sw: 0.025345647032748664, dphi_a_sw: 0.15697424556893497, bias: 0.035338712653619035}
      hip_adduction: {phi_a_st: 0.1047800721161618, dphi_a_st: 0.05303489817241209, phi_roll: 0.06116691227413883, phi_yaw: -0.05874026602943733, phi_add: 0.15500408191832538, dphi_roll: 0.35884152177409884, dphi_yaw: 0.05893942273686272, dphi_add: -0.019742891021776465, bias: 0.1513482543257939}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935527489484464, inter_leg: 1.0202629621782082, stance_knee: 0.989945274413647, swing_knee: 1.059238132087533, stance_ankle: 0.9690246461400415, swing_ankle: 0.9350426296151073, hip_adduction: 1.0480393689323027}
    pd_gains:
      upper_body: {kp: 36.72313058900163, kd: 1.0707617974709813}
      inter_leg: {kp: 28.174262080246237, kd: 0.24824214825072732}
      stance_knee: {kp: 39.601499640032145, kd: 1.080893759916007}
      swing_knee: {kp: 2.6284354084872916, kd: 0.05296987410281648}
      stance_ankle: {kp: 34.346158530541594, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.632862088714512, kd: 0.40687235939990335}
      hip_adduction: {kp: 15.602964188254601, kd: 1.1749042780950611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10265015981371794, phi_a_st: 0.07106151297283736, dphi_b: -0.15256580592308927, dphi_k_st: 0.17227770001746914, dphi_k_sw: 0.09450370214053669, dphi_a_st: 0.04449555199595403, bias: -0.2850660363078574}
      inter_leg: {phi_t_st: 0.20052707542083514, phi_il: -0.058469165710731075, phi_k_st: 0.025435253140133576, phi_k_sw: -0.11126618347429479, phi_a_st: 0.15199216620594266, dphi_il: -0.4200946011195669, bias: 0.794187436773158}
      stance_knee: {phi_k_st: -0.04349129248174274, dphi_k_st: -0.00939966993148346, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.16667368621803544, dphi_k_sw: -0.012735241568327768, bias: -0.2496467428754923}
      stance_ankle: {phi_b: 0.08035299679824402, phi_k_st: 0.011048627607752671, phi_a_st: 0.15829091311572704, phi_a_sw: 0.14000069652117078, dphi_t_st: 0.06207345024436184, dphi_il: 0.10376421016902973, dphi_k_st: -0.08480775777394473, dphi_a_st: 0.031562374940871205, dphi_a_sw: 0.034530753403710326, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.02048433564829058, dphi_a_sw: 0.1846917559078338, bias: 0.040502810999909045}
      hip_adduction: {phi_a_st: 0.06367444394361962, dphi_a_st: 0.05762072866443195, phi_roll: 0.06112140680433194, phi_yaw: -0.0738229812514753, phi_add: 0.13799556362854906, dphi_roll: 0.3648479049677443, dphi_yaw: 0.08254749850492737, dphi_add: 0.0027520594163252523, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9814503348666915, inter_leg: 1.0697476095581975, stance_knee: 1.009990623596546, swing_knee: 1.0516291765321921, stance_ankle: 0.9705122077241252, swing_ankle: 0.9443782696241207, hip_adduction: 1.028797620306901}
    pd_gains:
      upper_body: {kp: 36.74021703122442, kd: 1.1291474006980278}
      inter_leg: {kp: 28.158681040390718, kd: 0.2654114911232121}
      stance_knee: {kp: 39.6302318409054, kd: 1.085368372739945}
      swing_knee: {kp: 2.632570968412688, kd: 0.0458875308994756}
      stance_ankle: {kp: 34.335639659544185, kd: 0.41002763391888725}
      swing_ankle: {kp: 6.675281892941824, kd: 0.38978992801023726}
      hip_adduction: {kp: 15.563981543745491, kd: 1.1482272473012116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13423599281996676, phi_a_st: 0.06325077775743865, dphi_b: -0.16156282116948267, dphi_k_st: 0.15101885808788962, dphi_k_sw: 0.1017090768243983, dphi_a_st: 0.03158601488722579, bias: -0.25432683192502853}
      inter_leg: {phi_t_st: 0.22122483701850224, phi_il: -0.08433887583413852, phi_k_st: 0.05096310583263751, phi_k_sw: -0.12184730912148992, phi_a_st: 0.12617380676090859, dphi_il: -0.3815967468129276, bias: 0.8078449525483707}
      stance_knee: {phi_k_st: -0.04901351755403217, dphi_k_st: 0.005200116760097195, bias: 0.03920388131293459}
      swing_knee: {phi_k_sw: 0.11484932524102177, dphi_k_sw: 0.007040998022966407, bias: -0.23758382732547634}
      stance_ankle: {phi_b: 0.08933105053948737, phi_k_st: 0.012580030716520755, phi_a_st: 0.16949627561775596, phi_a_sw: 0.1379990020316027, dphi_t_st: 0.049793741616626155, dphi_il: 0.09610027581090569, dphi_k_st: -0.09585174527831998, dphi_a_st: 0.03344212332956727, dphi_a_sw: 0.016365311443780298, bias: -0.4021566392932662}
      swing_ankle: {phi_a_sw: 0.0276528096386043, dphi_a_sw: 0.15859829435616268, bias: 0.032895415345943604}
      hip_adduction: {phi_a_st: 0.030093012130442333, dphi_a_st: 0.03725176105870895, phi_roll: 0.06020813068197436, phi_yaw: -0.06557319983774718, phi_add: 0.16602840998490737, dphi_roll: 0.3488592289224842, dphi_yaw: 0.05550518503043858, dphi_add: -0.00881359915430272, bias: 0.14186667829062038}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590909098660629, inter_leg: 1.0120203312081473, stance_knee: 1.017582286633285, swing_knee: 1.0491240139190325, stance_ankle: 0.9532665159702132, swing_ankle: 0.9354857495413413, hip_adduction: 1.0618250458477956}
    pd_gains:
      upper_body: {kp: 36.739162100793976, kd: 1.1105168862440469}
      inter_leg: {kp: 28.149991062038897, kd: 0.23880704938933955}
      stance_knee: {kp: 39.5876508168364, kd: 1.1185082246070095}
      swing_knee: {kp: 2.6183551877560043, kd: 0.04456545788466936}
      stance_ankle: {kp: 34.30771461476463, kd: 0.4495256763585798}
      swing_ankle: {kp: 6.6779541874602915, kd: 0.4061324131268866}
      hip_adduction: {kp: 15.55887696793347, kd: 1.162240001905471}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09880324448353596, phi_a_st: 0.07138740598060304, dphi_b: -0.1588946459022302, dphi_k_st: 0.18092374018759044, dphi_k_sw: 0.07019756710500544, dphi_a_st: 0.03150526443693683, bias: -0.2893234587533666}
      inter_leg: {phi_t_st: 0.1818924708598116, phi_il: -0.0686187239577595, phi_k_st: 0.03719828955010982, phi_k_sw: -0.12683413820415226, phi_a_st: 0.13289609284103854, dphi_il: -0.38506597115665725, bias: 0.8068674419311743}
      stance_knee: {phi_k_st: -0.05479361201063545, dphi_k_st: -0.02780273637907768, bias: 0.04399079946056563}
      swing_knee: {phi_k_sw: 0.1469875561431586, dphi_k_sw: 0.021230048454948643, bias: -0.17387799709602614}
      stance_ankle: {phi_b: 0.08018120876619168, phi_k_st: 0.008392976207803216, phi_a_st: 0.15452915231150344, phi_a_sw: 0.14001185837488453, dphi_t_st: 0.07082644636847622, dphi_il: 0.10342187177297142, dphi_k_st: -0.08772911953184709, dphi_a_st: 0.0321079188278111, dphi_a_sw: 0.035702331686753776, bias: -0.4015696464060956}
      swing_ankle: {phi_a_sw: 0.035658861105494336, dphi_a_sw: 0.17304374903395986, bias: 0.024371136007131203}
      hip_adduction: {phi_a_st: 0.06591170001763695, dphi_a_st: 0.06049831930533452, phi_roll: 0.0727141751654868, phi_yaw: -0.0824621515931807, phi_add: 0.17083791774819168, dphi_roll: 0.39173052599499897, dphi_yaw: 0.07513242823288611, dphi_add: 0.006595041516051935, bias: 0.1756731989938398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9419430621256417, inter_leg: 1.0788638329094231, stance_knee: 0.9782142945856822, swing_knee: 1.0800787774198728, stance_ankle: 0.9889751690429319, swing_ankle: 0.9418042434690643, hip_adduction: 1.0184996426920665}
    pd_gains:
      upper_body: {kp: 36.736556568526254, kd: 1.1094774555054927}
      inter_leg: {kp: 28.150978420233002, kd: 0.2574213192564325}
      stance_knee: {kp: 39.62299312169806, kd: 1.0519085993824888}
      swing_knee: {kp: 2.6093496957986364, kd: 0.0411055670009206}
      stance_ankle: {kp: 34.337959849740834, kd: 0.42323521361140476}
      swing_ankle: {kp: 6.618264825245994, kd: 0.394903534545642}
      hip_adduction: {kp: 15.586278511813074, kd: 1.161036168831388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13579589963323227, phi_a_st: 0.029035181379319708, dphi_b: -0.17691367658380722, dphi_k_st: 0.15535884789585042, dphi_k_sw: 0.07582432332022594, dphi_a_st: 0.029864598096881103, bias: -0.2861887053779857}
      inter_leg: {phi_t_st: 0.1875905075865212, phi_il: -0.09464450380845305, phi_k_st: 0.041501995329547944, phi_k_sw: -0.1238486008210083, phi_a_st: 0.1451099395834389, dphi_il: -0.43345331592493935, bias: 0.8241215900937691}
      stance_knee: {phi_k_st: -0.04674556865593078, dphi_k_st: 0.03526957572333098, bias: 0.049474614568155294}
      swing_knee: {phi_k_sw: 0.17036523342229573, dphi_k_sw: 0.030482282405851293, bias: -0.16887794174258805}
      stance_ankle: {phi_b: 0.10164182581546305, phi_k_st: -0.025509740054794512, phi_a_st: 0.1633099375124805, phi_a_sw: 0.15949039447347893, dphi_t_st: 0.04384964132841748, dphi_il: 0.1061177349710716, dphi_k_st: -0.07774535926500216, dphi_a_st: 0.018625392423167964, dphi_a_sw: 0.040290803507880835, bias: -0.408229996115464}
      swing_ankle: {phi_a_sw: 0.04721462582995728, dphi_a_sw: 0.19158268804923614, bias: 0.01860038669733276}
      hip_adduction: {phi_a_st: 0.03411480046734219, dphi_a_st: 0.008793853533077024, phi_roll: 0.05039902190652979, phi_yaw: -0.0915282108080396, phi_add: 0.19042580736559328, dphi_roll: 0.41017363641648075, dphi_yaw: 0.059744980609140734, dphi_add: -0.05106259509484961, bias: 0.17000494449293557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9425420170121396, inter_leg: 1.0193579619455302, stance_knee: 1.0324514337808068, swing_knee: 1.0631713727289314, stance_ankle: 0.9568523380745354, swing_ankle: 0.8813873665142364, hip_adduction: 1.0511651277581924}
    pd_gains:
      upper_body: {kp: 36.77747432310452, kd: 1.1252300644475084}
      inter_leg: {kp: 28.158817437631566, kd: 0.23680467728826557}
      stance_knee: {kp: 39.58186393146272, kd: 1.0996022327784123}
      swing_knee: {kp: 2.6437679911010674, kd: 0.05181818282236019}
      stance_ankle: {kp: 34.32743900913479, kd: 0.44671282208863033}
      swing_ankle: {kp: 6.687519462192979, kd: 0.39846391027313893}
      hip_adduction: {kp: 15.612460729005905, kd: 1.169024579215899}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10082911030272049, phi_a_st: 0.06875782682555655, dphi_b: -0.14974552742934952, dphi_k_st: 0.14964166102460236, dphi_k_sw: 0.07114273208618807, dphi_a_st: 0.02974620058006529, bias: -0.31162723324394725}
      inter_leg: {phi_t_st: 0.21725991050034393, phi_il: -0.0851757806336613, phi_k_st: 0.07516945607020734, phi_k_sw: -0.10455667655654574, phi_a_st: 0.14640217699949876, dphi_il: -0.42960056251229417, bias: 0.816236539278022}
      stance_knee: {phi_k_st: -0.036108168871869205, dphi_k_st: -0.03500305861087593, bias: 0.054482747527922856}
      swing_knee: {phi_k_sw: 0.13883392274613604, dphi_k_sw: 0.011536700051894399, bias: -0.24351361648329092}
      stance_ankle: {phi_b: 0.090039877230293, phi_k_st: -0.00611136054391532, phi_a_st: 0.15878087942757405, phi_a_sw: 0.15851814663861097, dphi_t_st: 0.0711810971109171, dphi_il: 0.09555612310317908, dphi_k_st: -0.08507305517703663, dphi_a_st: 0.027993181073641016, dphi_a_sw: 0.039614050321113974, bias: -0.4031071578608175}
      swing_ankle: {phi_a_sw: 0.05215037759797155, dphi_a_sw: 0.1709193198078841, bias: 0.03405498286082058}
      hip_adduction: {phi_a_st: 0.07585379454423402, dphi_a_st: 0.045743032119393796, phi_roll: 0.047646695292018114, phi_yaw: -0.08249285441430136, phi_add: 0.17027063419546482, dphi_roll: 0.41092838964345413, dphi_yaw: 0.11682439319855603, dphi_add: -0.005196014652649999, bias: 0.18913940668798532}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509534628054388, inter_leg: 1.075605211077592, stance_knee: 1.004691955095594, swing_knee: 1.0494112993177949, stance_ankle: 1.0070490023216334, swing_ankle: 0.9335180380237116, hip_adduction: 1.0327258862290214}
    pd_gains:
      upper_body: {kp: 36.74396298773904, kd: 1.0827619205722705}
      inter_leg: {kp: 28.168308766921225, kd: 0.25113989083267907}
      stance_knee: {kp: 39.64832446807699, kd: 1.096836995230486}
      swing_knee: {kp: 2.625926025181086, kd: 0.034409594390843186}
      stance_ankle: {kp: 34.345680736315195, kd: 0.41291362759327865}
      swing_ankle: {kp: 6.620713695479568, kd: 0.38573475579956107}
      hip_adduction: {kp: 15.584649433881443, kd: 1.092393739601999}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13722613217781504, phi_a_st: 0.06869117506278179, dphi_b: -0.15762894919000536, dphi_k_st: 0.1575241416001823, dphi_k_sw: 0.07837866847166203, dphi_a_st: 0.041759120362315404, bias: -0.24909581102180978}
      inter_leg: {phi_t_st: 0.21228496837776528, phi_il: -0.09346727108116457, phi_k_st: 0.05534281780767395, phi_k_sw: -0.11640608621801024, phi_a_st: 0.12613459726944196, dphi_il: -0.4280519297046297, bias: 0.8128281625858821}
      stance_knee: {phi_k_st: -0.05766165818992517, dphi_k_st: -0.03364214562950839, bias: 0.03297255087641495}
      swing_knee: {phi_k_sw: 0.15598654572026224, dphi_k_sw: 0.02821947348868702, bias: -0.18976762115507642}
      stance_ankle: {phi_b: 0.11145255277331938, phi_k_st: -0.006037909445926426, phi_a_st: 0.15879485445075497, phi_a_sw: 0.14624650380294518, dphi_t_st: 0.0656909643914397, dphi_il: 0.09082864780400247, dphi_k_st: -0.09913520427728571, dphi_a_st: 0.031919752374745286, dphi_a_sw: 0.023055105412476934, bias: -0.3908048779753418}
      swing_ankle: {phi_a_sw: 0.051112263974997796, dphi_a_sw: 0.1873263183982668, bias: 0.025967946397919373}
      hip_adduction: {phi_a_st: 0.031996726057823485, dphi_a_st: -0.00017915379879130267, phi_roll: 0.06018147114155315, phi_yaw: -0.06241799263026978, phi_add: 0.16464123946284362, dphi_roll: 0.3636011719601635, dphi_yaw: 0.05578898371619026, dphi_add: -0.0072071768979268215, bias: 0.16313684978553633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382311745314447, inter_leg: 1.020291690569421, stance_knee: 1.0315027104218373, swing_knee: 1.0566557192619366, stance_ankle: 0.9645833423368376, swing_ankle: 0.9319050207918212, hip_adduction: 1.0234960388460368}
    pd_gains:
      upper_body: {kp: 36.775571877115254, kd: 1.118303119017926}
      inter_leg: {kp: 28.144814111995608, kd: 0.24728899455564482}
      stance_knee: {kp: 39.61673532205813, kd: 1.07882469178658}
      swing_knee: {kp: 2.629029439981608, kd: 0.03122757432849581}
      stance_ankle: {kp: 34.302148750441724, kd: 0.4258972194010363}
      swing_ankle: {kp: 6.630687283049641, kd: 0.351858144650238}
      hip_adduction: {kp: 15.579981094689197, kd: 1.1797517175833447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1014176886611483, phi_a_st: 0.05924349474726519, dphi_b: -0.18844853859448296, dphi_k_st: 0.177699806351123, dphi_k_sw: 0.05658194966893988, dphi_a_st: 0.04171867324694962, bias: -0.25106186556786797}
      inter_leg: {phi_t_st: 0.20139262711655773, phi_il: -0.0561056647505491, phi_k_st: 0.022699890073231078, phi_k_sw: -0.09146626896612337, phi_a_st: 0.15450602725941862, dphi_il: -0.4117856723001074, bias: 0.7967306404767862}
      stance_knee: {phi_k_st: -0.04635676665823103, dphi_k_st: -0.020620821853206822, bias: 0.03929366986040631}
      swing_knee: {phi_k_sw: 0.13304166442780482, dphi_k_sw: 0.03625740481182391, bias: -0.18942826026703477}
      stance_ankle: {phi_b: 0.10363825252876636, phi_k_st: 0.013461812031630445, phi_a_st: 0.15790746218634089, phi_a_sw: 0.17316956002806283, dphi_t_st: 0.06521677054552553, dphi_il: 0.10824343603439555, dphi_k_st: -0.08197607417165735, dphi_a_st: 0.029780129218560693, dphi_a_sw: 0.018683477346412198, bias: -0.4146794098164813}
      swing_ankle: {phi_a_sw: 0.029986122457702026, dphi_a_sw: 0.1903183509385417, bias: 0.04437722304826489}
      hip_adduction: {phi_a_st: 0.08994444770868293, dphi_a_st: 0.049131658602776816, phi_roll: 0.06923322846782927, phi_yaw: -0.07914662895204799, phi_add: 0.14481830466521284, dphi_roll: 0.36350596227915666, dphi_yaw: 0.07279998003070047, dphi_add: 0.008090564064054525, bias: 0.17311299602816327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9680527014585304, inter_leg: 1.032241770193431, stance_knee: 1.0402257600342777, swing_knee: 1.0620430344243788, stance_ankle: 0.9690495579849452, swing_ankle: 0.924687129186103, hip_adduction: 1.0561877377168252}
    pd_gains:
      upper_body: {kp: 36.710186448315234, kd: 1.0929581034490081}
      inter_leg: {kp: 28.15794123927156, kd: 0.27660980130129903}
      stance_knee: {kp: 39.60394790833019, kd: 1.0936645429520089}
      swing_knee: {kp: 2.553351014392858, kd: 0.05592991007663716}
      stance_ankle: {kp: 34.3094542603738, kd: 0.4275860816723539}
      swing_ankle: {kp: 6.627505761192484, kd: 0.4178256475890867}
      hip_adduction: {kp: 15.650145015104652, kd: 1.1009257207189544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09799537065450324, phi_a_st: 0.062111864015938996, dphi_b: -0.20744217914922836, dphi_k_st: 0.1692961996399464, dphi_k_sw: 0.07899921699607494, dphi_a_st: 0.02992565457265545, bias: -0.2810001833808599}
      inter_leg: {phi_t_st: 0.1803056405356281, phi_il: -0.06562387311474832, phi_k_st: 0.061130024349266364, phi_k_sw: -0.1326095391676254, phi_a_st: 0.09531758979889932, dphi_il: -0.41899778326509357, bias: 0.7904066762736217}
      stance_knee: {phi_k_st: -0.04520413364839794, dphi_k_st: -0.012627538695260215, bias: 0.04759542603152422}
      swing_knee: {phi_k_sw: 0.12708808952235556, dphi_k_sw: -0.0010614982604477503, bias: -0.2262958868432779}
      stance_ankle: {phi_b: 0.10190859827132649, phi_k_st: 0.008077024504951312, phi_a_st: 0.1462602134230075, phi_a_sw: 0.16334507579018903, dphi_t_st: 0.06316072906220623, dphi_il: 0.09629313508148087, dphi_k_st: -0.10346739217522224, dphi_a_st: 0.024407740520865154, dphi_a_sw: 0.04026362997454203, bias: -0.39450457592725213}
      swing_ankle: {phi_a_sw: 0.04736969795489864, dphi_a_sw: 0.15136155495426412, bias: 0.021769058522165156}
      hip_adduction: {phi_a_st: 0.05621312032458747, dphi_a_st: 0.052564153507632584, phi_roll: 0.08733383725025684, phi_yaw: -0.08204825316890427, phi_add: 0.18009967529962848, dphi_roll: 0.41418781172315144, dphi_yaw: 0.07643359801197305, dphi_add: -0.027702165484109722, bias: 0.1558836066845942}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9507675990854119, inter_leg: 1.0522790138520033, stance_knee: 0.9829490154355253, swing_knee: 1.0621933612705396, stance_ankle: 0.9549409256117228, swing_ankle: 0.8839599449263412, hip_adduction: 1.0651076702312106}
    pd_gains:
      upper_body: {kp: 36.74474971169471, kd: 1.1270690723625283}
      inter_leg: {kp: 28.1733993680605, kd: 0.26259754340482455}
      stance_knee: {kp: 39.620308565060746, kd: 1.0453026383760544}
      swing_knee: {kp: 2.594475524293704, kd: 0.03584889500764316}
      stance_ankle: {kp: 34.33503895756643, kd: 0.41854267526057626}
      swing_ankle: {kp: 6.613201821633919, kd: 0.4050998833021107}
      hip_adduction: {kp: 15.621887894072769, kd: 1.1627159380734542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1014905174538463, phi_a_st: 0.06081661297941711, dphi_b: -0.14811528669526836, dphi_k_st: 0.16726443759460627, dphi_k_sw: 0.061356014876706264, dphi_a_st: 0.05291898379135525, bias: -0.2816571363216599}
      inter_leg: {phi_t_st: 0.2112349225771226, phi_il: -0.091608517876201, phi_k_st: 0.05764258191999202, phi_k_sw: -0.10813789962199477, phi_a_st: 0.1182994157123282, dphi_il: -0.3861521886967042, bias: 0.8214386838721475}
      stance_knee: {phi_k_st: -0.0438064698187679, dphi_k_st: -0.00910515374241703, bias: 0.04262029782337904}
      swing_knee: {phi_k_sw: 0.12925054534536562, dphi_k_sw: -0.005866514639174398, bias: -0.1735967656670168}
      stance_ankle: {phi_b: 0.09434012670147233, phi_k_st: 0.00549261011030273, phi_a_st: 0.1527616486267756, phi_a_sw: 0.14703993417707573, dphi_t_st: 0.0567076499730429, dphi_il: 0.10442861681562549, dphi_k_st: -0.09837102591602266, dphi_a_st: 0.035439884925378945, dphi_a_sw: 0.04078140772111936, bias: -0.4077298577379402}
      swing_ankle: {phi_a_sw: 0.020335038658736513, dphi_a_sw: 0.15678060256312984, bias: 0.048128946665286026}
      hip_adduction: {phi_a_st: 0.036374223629186866, dphi_a_st: 0.045892282232031, phi_roll: 0.04526483699895552, phi_yaw: -0.06854166186784519, phi_add: 0.17332326258225417, dphi_roll: 0.34201481199442874, dphi_yaw: 0.11912807822685802, dphi_add: -0.02897753702228901, bias: 0.16282229286465708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9694887858579161, inter_leg: 1.081786614765937, stance_knee: 0.9778183469514473, swing_knee: 1.0664647234230547, stance_ankle: 1.0102117696506285, swing_ankle: 0.8650342155158935, hip_adduction: 1.0443923831094843}
    pd_gains:
      upper_body: {kp: 36.76957828506291, kd: 1.0793545361728312}
      inter_leg: {kp: 28.174518260268727, kd: 0.25582818936065177}
      stance_knee: {kp: 39.62488129809138, kd: 1.103179003525078}
      swing_knee: {kp: 2.55701678599608, kd: 0.05533576094761828}
      stance_ankle: {kp: 34.29993239755459, kd: 0.4236524447935565}
      swing_ankle: {kp: 6.628139439499353, kd: 0.41367995949076036}
      hip_adduction: {kp: 15.60024893567709, kd: 1.1698977244607904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11320996438411199, phi_a_st: 0.06807318978752552, dphi_b: -0.15319982450264844, dphi_k_st: 0.14769921957074675, dphi_k_sw: 0.09316447284993545, dphi_a_st: 0.004066298730789537, bias: -0.26547148210021004}
      inter_leg: {phi_t_st: 0.19887613494349135, phi_il: -0.07668542507420328, phi_k_st: 0.06189363143177544, phi_k_sw: -0.12905003875086837, phi_a_st: 0.13504676805009802, dphi_il: -0.4003177689404573, bias: 0.7857901025292762}
      stance_knee: {phi_k_st: -0.03997474667526715, dphi_k_st: -0.04564830372988336, bias: 0.04796312318430875}
      swing_knee: {phi_k_sw: 0.12757319186309857, dphi_k_sw: 0.034014107110433435, bias: -0.2458702235733103}
      stance_ankle: {phi_b: 0.11660460649079123, phi_k_st: 0.012496311127891818, phi_a_st: 0.16033652478870147, phi_a_sw: 0.15458031776220868, dphi_t_st: 0.07090591323090216, dphi_il: 0.1106173084739638, dphi_k_st: -0.0773006110394268, dphi_a_st: 0.030104511495525454, dphi_a_sw: 0.04131619321689407, bias: -0.41870891790707787}
      swing_ankle: {phi_a_sw: 0.02968522856188077, dphi_a_sw: 0.18893638918144096, bias: 0.017667562722547762}
      hip_adduction: {phi_a_st: 0.045573038775341385, dphi_a_st: 0.04817176817083619, phi_roll: 0.06134248104144077, phi_yaw: -0.06262293928594423, phi_add: 0.1479948618266745, dphi_roll: 0.3847626984388088, dphi_yaw: 0.057406610865487775, dphi_add: -0.02164201201426377, bias: 0.15724283113368887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442830032948154, inter_leg: 1.0223511588075838, stance_knee: 0.9889124988030319, swing_knee: 1.0568876107765246, stance_ankle: 0.9713211696534547, swing_ankle: 0.9333714595040744, hip_adduction: 1.0169954201877296}
    pd_gains:
      upper_body: {kp: 36.72705921901395, kd: 1.1083733890649419}
      inter_leg: {kp: 28.153808060854892, kd: 0.2575568237782129}
      stance_knee: {kp: 39.58816130998688, kd: 1.0765581301040805}
      swing_knee: {kp: 2.6280988092872986, kd: 0.049781102845193284}
      stance_ankle: {kp: 34.310167163821674, kd: 0.4255229070429481}
      swing_ankle: {kp: 6.658388635251, kd: 0.40858817873266223}
      hip_adduction: {kp: 15.570673508856807, kd: 1.1058886631730775}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10565352635452892, phi_a_st: 0.0752240600947794, dphi_b: -0.18474105167584343, dphi_k_st: 0.1757948310251607, dphi_k_sw: 0.05763272918226099, dphi_a_st: 0.04375979498602044, bias: -0.2817709013313126}
      inter_leg: {phi_t_st: 0.19961489529631285, phi_il: -0.0572970343164246, phi_k_st: 0.022519952339637266, phi_k_sw: -0.08937955821330194, phi_a_st: 0.1543875029833211, dphi_il: -0.4255732023241751, bias: 0.78750844240286}
      stance_knee: {phi_k_st: -0.046949366765694105, dphi_k_st: -0.025844682365907885, bias: 0.034182067156181266}
      swing_knee: {phi_k_sw: 0.13470062215720527, dphi_k_sw: -0.018843583553138032, bias: -0.1771021536468716}
      stance_ankle: {phi_b: 0.08586365563302889, phi_k_st: -0.009055309125779856, phi_a_st: 0.15217045921251743, phi_a_sw: 0.1621430880116624, dphi_t_st: 0.06909755259360383, dphi_il: 0.10616281866211633, dphi_k_st: -0.07423797562071952, dphi_a_st: 0.03338740998832755, dphi_a_sw: 0.01506995169278405, bias: -0.41756280688669856}
      swing_ankle: {phi_a_sw: 0.018924389762069276, dphi_a_sw: 0.18477362940601436, bias: 0.04646855878554803}
      hip_adduction: {phi_a_st: 0.0690494282172432, dphi_a_st: 0.06252222196641205, phi_roll: 0.06148854629477034, phi_yaw: -0.07573301172882387, phi_add: 0.16334600107106434, dphi_roll: 0.3578737578289726, dphi_yaw: 0.08795865149841549, dphi_add: 0.010484887498349565, bias: 0.16603603797384134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9652101194745475, inter_leg: 1.0654308366671026, stance_knee: 1.0078921012751347, swing_knee: 1.0472667371836908, stance_ankle: 1.0126974996178137, swing_ankle: 0.9262538830835609, hip_adduction: 1.0314222747843245}
    pd_gains:
      upper_body: {kp: 36.745168536302955, kd: 1.0701386708915823}
      inter_leg: {kp: 28.164177183040767, kd: 0.2602629012776405}
      stance_knee: {kp: 39.627476465549634, kd: 1.0853683705503563}
      swing_knee: {kp: 2.6197770716164634, kd: 0.04976357528073064}
      stance_ankle: {kp: 34.34103891064111, kd: 0.40170881237595074}
      swing_ankle: {kp: 6.62620814119242, kd: 0.3914984134474926}
      hip_adduction: {kp: 15.654694475538166, kd: 1.1471173053237598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13564894117589418, phi_a_st: 0.06843581143793383, dphi_b: -0.15268251123759016, dphi_k_st: 0.1448839989448189, dphi_k_sw: 0.08299456632078457, dphi_a_st: 0.029073883429179687, bias: -0.26932228936322433}
      inter_leg: {phi_t_st: 0.2139988301997836, phi_il: -0.08007465752846464, phi_k_st: 0.061623220287957886, phi_k_sw: -0.12013709281106867, phi_a_st: 0.12254886249341536, dphi_il: -0.3896399290468127, bias: 0.812661457242346}
      stance_knee: {phi_k_st: -0.05082362322032615, dphi_k_st: -0.03281380551431578, bias: 0.04293294292025805}
      swing_knee: {phi_k_sw: 0.12992508183976909, dphi_k_sw: 0.016377018612138788, bias: -0.1854744989660483}
      stance_ankle: {phi_b: 0.1044601867729665, phi_k_st: -0.0006337245936188073, phi_a_st: 0.1534193438193804, phi_a_sw: 0.13628913177165125, dphi_t_st: 0.05336669268329874, dphi_il: 0.09432284727123073, dphi_k_st: -0.09470635976927205, dphi_a_st: 0.0345571888903212, dphi_a_sw: 0.016604840286919473, bias: -0.4005198614880895}
      swing_ankle: {phi_a_sw: 0.06228398639648612, dphi_a_sw: 0.15311063814575587, bias: 0.0301696468830989}
      hip_adduction: {phi_a_st: 0.03384990877405671, dphi_a_st: 0.03989255383057596, phi_roll: 0.05457996828613168, phi_yaw: -0.07939622730605461, phi_add: 0.16282354252746095, dphi_roll: 0.3453399859294906, dphi_yaw: 0.04884106173289546, dphi_add: 0.002987696277413953, bias: 0.1857956329989032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397495325521746, inter_leg: 1.0195360800085005, stance_knee: 1.0288472293757163, swing_knee: 1.0721702669711468, stance_ankle: 0.9821631740337995, swing_ankle: 0.8649295083740447, hip_adduction: 1.053550789505964}
    pd_gains:
      upper_body: {kp: 36.779135281854565, kd: 1.0738468344833723}
      inter_leg: {kp: 28.17808423835827, kd: 0.24912798227649322}
      stance_knee: {kp: 39.61513342221393, kd: 1.0774463940409817}
      swing_knee: {kp: 2.5925981240245863, kd: 0.05667658101272469}
      stance_ankle: {kp: 34.32931176050334, kd: 0.4092231254679205}
      swing_ankle: {kp: 6.633578130795338, kd: 0.3438754540007962}
      hip_adduction: {kp: 15.606779807301624, kd: 1.1159961087361854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09506068378480195, phi_a_st: 0.030669519126812823, dphi_b: -0.18582506723529235, dphi_k_st: 0.17000764767397153, dphi_k_sw: 0.0990195810479882, dphi_a_st: 0.035238541887220975, bias: -0.27951203137427627}
      inter_leg: {phi_t_st: 0.20106208846678572, phi_il: -0.09048677325659232, phi_k_st: 0.07347483505273698, phi_k_sw: -0.11164165089727694, phi_a_st: 0.15591261072144327, dphi_il: -0.39334533137112043, bias: 0.8119298970352951}
      stance_knee: {phi_k_st: -0.05336657814421969, dphi_k_st: -0.022035851318135034, bias: 0.06351950191214067}
      swing_knee: {phi_k_sw: 0.1668433397197115, dphi_k_sw: 0.02411244419862941, bias: -0.16394728869747618}
      stance_ankle: {phi_b: 0.12184312149644531, phi_k_st: 0.014335859691828857, phi_a_st: 0.1494756071938135, phi_a_sw: 0.15910029123747066, dphi_t_st: 0.05669064691716056, dphi_il: 0.10243840987702287, dphi_k_st: -0.07559458390684824, dphi_a_st: 0.022581942822157506, dphi_a_sw: 0.0273702167489161, bias: -0.40241331653798945}
      swing_ankle: {phi_a_sw: 0.0861965884247794, dphi_a_sw: 0.19100640005531708, bias: 0.015463606926811082}
      hip_adduction: {phi_a_st: 0.053066305679887925, dphi_a_st: 0.005633997381747324, phi_roll: 0.06492175518507685, phi_yaw: -0.07495642647450496, phi_add: 0.12707689400238004, dphi_roll: 0.3754089332195778, dphi_yaw: 0.045345793171162094, dphi_add: -0.017396487784289077, bias: 0.15477386017168712}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413218814330526, inter_leg: 1.032214134188828, stance_knee: 1.03713568445202, swing_knee: 1.0515635058240143, stance_ankle: 0.9644034234862536, swing_ankle: 0.9265775485864671, hip_adduction: 1.0306378307356177}
    pd_gains:
      upper_body: {kp: 36.76756970600571, kd: 1.100814466374056}
      inter_leg: {kp: 28.151985301012832, kd: 0.2603654739617425}
      stance_knee: {kp: 39.604191955694596, kd: 1.091119786610561}
      swing_knee: {kp: 2.552996676066836, kd: 0.051012596364967217}
      stance_ankle: {kp: 34.31525098861201, kd: 0.4321025768128676}
      swing_ankle: {kp: 6.620222865821745, kd: 0.38198158468456167}
      hip_adduction: {kp: 15.622989905595288, kd: 1.147523915947647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12033511477471087, phi_a_st: 0.04966307676034642, dphi_b: -0.16145320353653664, dphi_k_st: 0.16865296768970742, dphi_k_sw: 0.09040415760669566, dphi_a_st: 0.046151275510955395, bias: -0.2887665071388831}
      inter_leg: {phi_t_st: 0.1797353616580674, phi_il: -0.06712932330701324, phi_k_st: 0.052989511041642005, phi_k_sw: -0.12655451454177458, phi_a_st: 0.10004152264380968, dphi_il: -0.4332382881739687, bias: 0.7898542218774968}
      stance_knee: {phi_k_st: -0.04604503860318327, dphi_k_st: 0.014958385275708483, bias: 0.050570041280665466}
      swing_knee: {phi_k_sw: 0.10833975236455057, dphi_k_sw: 0.03622808748402646, bias: -0.23406907277303984}
      stance_ankle: {phi_b: 0.1042706953581473, phi_k_st: -0.01929852000778534, phi_a_st: 0.13763014503019777, phi_a_sw: 0.1453624979856654, dphi_t_st: 0.05986140804363573, dphi_il: 0.10532395897474386, dphi_k_st: -0.09206385020134682, dphi_a_st: 0.03401505737300714, dphi_a_sw: 0.04105765165128961, bias: -0.38993898050146897}
      swing_ankle: {phi_a_sw: 0.06339615504665454, dphi_a_sw: 0.15797428567956487, bias: 0.02875878493533179}
      hip_adduction: {phi_a_st: 0.100036307198724, dphi_a_st: 0.015944573070383328, phi_roll: 0.08097551240148908, phi_yaw: -0.06363832102728212, phi_add: 0.17055304140297095, dphi_roll: 0.3260519369791764, dphi_yaw: 0.07461479582619887, dphi_add: -0.029926811760691507, bias: 0.1547429762600261}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9734956308462106, inter_leg: 1.0788250955984413, stance_knee: 1.0057473019336816, swing_knee: 1.054581654217507, stance_ankle: 1.0202597787381562, swing_ankle: 0.938782948300581, hip_adduction: 1.0325085972762584}
    pd_gains:
      upper_body: {kp: 36.74053954153253, kd: 1.0740408177832501}
      inter_leg: {kp: 28.180539438120185, kd: 0.25941921717837363}
      stance_knee: {kp: 39.62429596685103, kd: 1.0886645657188658}
      swing_knee: {kp: 2.6260688845715365, kd: 0.05236408267272439}
      stance_ankle: {kp: 34.33476749384095, kd: 0.4215729574187192}
      swing_ankle: {kp: 6.618727972831205, kd: 0.3920342630474251}
      hip_adduction: {kp: 15.660444275702556, kd: 1.1423059427765274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13702518390371596, phi_a_st: 0.06377819048448063, dphi_b: -0.15685681842086088, dphi_k_st: 0.14595516400463684, dphi_k_sw: 0.08094078994873782, dphi_a_st: 0.022590900840307144, bias: -0.27322960439264415}
      inter_leg: {phi_t_st: 0.21297484546393514, phi_il: -0.08097851935497846, phi_k_st: 0.06275587438131695, phi_k_sw: -0.1265393686274536, phi_a_st: 0.12368930272179673, dphi_il: -0.3769451480180342, bias: 0.8058877387927592}
      stance_knee: {phi_k_st: -0.045286889974136296, dphi_k_st: -0.04047532136762644, bias: 0.03378804971819224}
      swing_knee: {phi_k_sw: 0.12708590276655818, dphi_k_sw: 0.00960915875950808, bias: -0.17558851138523665}
      stance_ankle: {phi_b: 0.10697896713405707, phi_k_st: -0.008765753838829035, phi_a_st: 0.1635120811203637, phi_a_sw: 0.1422063906212312, dphi_t_st: 0.04252810358547785, dphi_il: 0.0854641773202125, dphi_k_st: -0.09722666399754304, dphi_a_st: 0.04104996228626914, dphi_a_sw: 0.024995729370560032, bias: -0.3991649138751116}
      swing_ankle: {phi_a_sw: 0.056198543033140605, dphi_a_sw: 0.15310867900658406, bias: 0.023525551978398295}
      hip_adduction: {phi_a_st: 0.03775495623954908, dphi_a_st: 0.030608252742470515, phi_roll: 0.05084355593258045, phi_yaw: -0.07075966946363911, phi_add: 0.1633548257180186, dphi_roll: 0.34679783328041797, dphi_yaw: 0.06095642376833731, dphi_add: -0.004539571647410873, bias: 0.1767613897038661}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728427792525403, inter_leg: 1.0802596589062008, stance_knee: 0.989945274413647, swing_knee: 1.059238132087533, stance_ankle: 1.0066760261364989, swing_ankle: 0.9350426296151073, hip_adduction: 1.0343721654420868}
    pd_gains:
      upper_body: {kp: 36.7787485857498, kd: 1.1101295054543907}
      inter_leg: {kp: 28.150714435223936, kd: 0.25860529863171916}
      stance_knee: {kp: 39.601499640032145, kd: 1.0965318196119125}
      swing_knee: {kp: 2.6284354084872916, kd: 0.04613127164374037}
      stance_ankle: {kp: 34.29914121216032, kd: 0.42028605271549135}
      swing_ankle: {kp: 6.656974905594003, kd: 0.41126838923828835}
      hip_adduction: {kp: 15.569544736397505, kd: 1.1016682360067207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10302061948325834, phi_a_st: 0.05984550668169326, dphi_b: -0.18821614821953578, dphi_k_st: 0.15576047379639205, dphi_k_sw: 0.06339634657276917, dphi_a_st: 0.010193291527042372, bias: -0.26302410277851274}
      inter_leg: {phi_t_st: 0.20034873371467862, phi_il: -0.058469165710731075, phi_k_st: 0.025435253140133576, phi_k_sw: -0.13117222254016742, phi_a_st: 0.14959556382443484, dphi_il: -0.3946352538738317, bias: 0.794187436773158}
      stance_knee: {phi_k_st: -0.05191650627348132, dphi_k_st: -0.04609792900559106, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.11898992248152218, dphi_k_sw: -0.012735241568327768, bias: -0.17678971597425938}
      stance_ankle: {phi_b: 0.09691957264115408, phi_k_st: -0.017433602592212192, phi_a_st: 0.1757817635320327, phi_a_sw: 0.1538751027599825, dphi_t_st: 0.06851764786556662, dphi_il: 0.1002010331237251, dphi_k_st: -0.07211293777718362, dphi_a_st: 0.032379550947837045, dphi_a_sw: 0.029363882575298293, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.0538593559798691, dphi_a_sw: 0.18557005252324615, bias: 0.021700983615081458}
      hip_adduction: {phi_a_st: 0.042055571493368096, dphi_a_st: 0.05762072866443195, phi_roll: 0.06537563575749207, phi_yaw: -0.0738229812514753, phi_add: 0.15865302867156575, dphi_roll: 0.3835917719643847, dphi_yaw: 0.08254749850492737, dphi_add: -0.014096490295109934, bias: 0.1588107600216357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9399149805205028, inter_leg: 1.0440623507285922, stance_knee: 0.979245645775424, swing_knee: 1.0643789900043672, stance_ankle: 0.9871423476796478, swing_ankle: 0.9363267707338035, hip_adduction: 1.014461269864319}
    pd_gains:
      upper_body: {kp: 36.759302339891704, kd: 1.1094228562505128}
      inter_leg: {kp: 28.16759123306448, kd: 0.244664579588996}
      stance_knee: {kp: 39.661398441228364, kd: 1.0561377577822986}
      swing_knee: {kp: 2.5879756094258988, kd: 0.049744805690683985}
      stance_ankle: {kp: 34.32934983709671, kd: 0.4259455269642235}
      swing_ankle: {kp: 6.650079479225834, kd: 0.4072781436613323}
      hip_adduction: {kp: 15.645355052852153, kd: 1.1162592768791966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12347946779842954, phi_a_st: 0.06273150477373814, dphi_b: -0.19403838278266183, dphi_k_st: 0.16046761523187728, dphi_k_sw: 0.08683768318900466, dphi_a_st: 0.03511056611964321, bias: -0.2784642031002282}
      inter_leg: {phi_t_st: 0.2100750154547658, phi_il: -0.08700178253662376, phi_k_st: 0.03605081179943405, phi_k_sw: -0.10452182594789171, phi_a_st: 0.16605189633444578, dphi_il: -0.43288066867018904, bias: 0.8159777570489626}
      stance_knee: {phi_k_st: -0.021276613077086434, dphi_k_st: -0.027435204788657797, bias: 0.048473693945765235}
      swing_knee: {phi_k_sw: 0.12137678797087019, dphi_k_sw: 0.0221049408868747, bias: -0.1531194075451563}
      stance_ankle: {phi_b: 0.07596532365380164, phi_k_st: -0.018579685934978298, phi_a_st: 0.1453952934178558, phi_a_sw: 0.1545379291023266, dphi_t_st: 0.05185789171546643, dphi_il: 0.10132499998005967, dphi_k_st: -0.1123972367928528, dphi_a_st: 0.02828859656277928, dphi_a_sw: 0.021171420652954152, bias: -0.40931698645129005}
      swing_ankle: {phi_a_sw: 0.028343196632606094, dphi_a_sw: 0.18492560606857242, bias: 0.026801656492044915}
      hip_adduction: {phi_a_st: 0.07014569587900127, dphi_a_st: 0.02563932766954985, phi_roll: 0.08223158800768147, phi_yaw: -0.08243723290692181, phi_add: 0.15162224326056403, dphi_roll: 0.34990116064482946, dphi_yaw: 0.07116412289613772, dphi_add: -0.028759669342946364, bias: 0.17755315917191333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9610095004635163, inter_leg: 1.0916569885957312, stance_knee: 0.996871853767063, swing_knee: 1.0463991485941122, stance_ankle: 0.9806832978233817, swing_ankle: 0.874902039466257, hip_adduction: 1.044718833250612}
    pd_gains:
      upper_body: {kp: 36.78213561724546, kd: 1.0722081316254135}
      inter_leg: {kp: 28.164447410956306, kd: 0.24287936491904014}
      stance_knee: {kp: 39.615352613304545, kd: 1.1028743563077799}
      swing_knee: {kp: 2.6272363030615415, kd: 0.05477123813214743}
      stance_ankle: {kp: 34.32911903397733, kd: 0.42079585386982005}
      swing_ankle: {kp: 6.6125609229000935, kd: 0.38667469596825665}
      hip_adduction: {kp: 15.595895860120875, kd: 1.1701123119049912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12840078221310222, phi_a_st: 0.06396084420302994, dphi_b: -0.1499032942145295, dphi_k_st: 0.16928725386465662, dphi_k_sw: 0.06178478228900667, dphi_a_st: 0.03297972284020732, bias: -0.2469098385654655}
      inter_leg: {phi_t_st: 0.19638163995442443, phi_il: -0.08720676325169967, phi_k_st: 0.07353351951202877, phi_k_sw: -0.11082704024506311, phi_a_st: 0.13008487711577152, dphi_il: -0.43847384181532517, bias: 0.8086661161666847}
      stance_knee: {phi_k_st: -0.04430609630194607, dphi_k_st: -0.006410589866566711, bias: 0.058685224509197866}
      swing_knee: {phi_k_sw: 0.17638761395806787, dphi_k_sw: 0.041405068173418304, bias: -0.25546742512884235}
      stance_ankle: {phi_b: 0.10194639725187019, phi_k_st: 0.012788468114634086, phi_a_st: 0.1457789220444021, phi_a_sw: 0.1461453274047805, dphi_t_st: 0.06553278053138774, dphi_il: 0.0865484329017718, dphi_k_st: -0.09790643884129475, dphi_a_st: 0.030726866417560332, dphi_a_sw: 0.029933659898112922, bias: -0.4094205624931357}
      swing_ankle: {phi_a_sw: 0.022392642818830383, dphi_a_sw: 0.15114378270955622, bias: 0.02035839327298019}
      hip_adduction: {phi_a_st: 0.016172969074902042, dphi_a_st: 0.05440344088806483, phi_roll: 0.06371038043216343, phi_yaw: -0.06535078048301274, phi_add: 0.17912640669116922, dphi_roll: 0.39012477439828674, dphi_yaw: 0.05870084277330909, dphi_add: -0.025059811728611, bias: 0.15507974962155305}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9508641229340864, inter_leg: 1.017260336144836, stance_knee: 1.0086474106934875, swing_knee: 1.0462335598521315, stance_ankle: 0.9501487115329516, swing_ankle: 0.9357138048285174, hip_adduction: 1.0579461385265125}
    pd_gains:
      upper_body: {kp: 36.74291344287489, kd: 1.1139516438585741}
      inter_leg: {kp: 28.155362532694923, kd: 0.24656594683729252}
      stance_knee: {kp: 39.575751554306954, kd: 1.1107891129353122}
      swing_knee: {kp: 2.629128432336406, kd: 0.03707805710944462}
      stance_ankle: {kp: 34.305750504997846, kd: 0.4498647245002393}
      swing_ankle: {kp: 6.68765316104458, kd: 0.40982862865525577}
      hip_adduction: {kp: 15.557065677271574, kd: 1.1594691081781214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09816452371254514, phi_a_st: 0.06293021017543829, dphi_b: -0.16297072593768808, dphi_k_st: 0.18091700972979508, dphi_k_sw: 0.06530447851714849, dphi_a_st: 0.02975376642064807, bias: -0.2967549056873826}
      inter_leg: {phi_t_st: 0.19245927391896828, phi_il: -0.0734973714094086, phi_k_st: 0.03867508696689672, phi_k_sw: -0.12799539851514544, phi_a_st: 0.1427768388712894, dphi_il: -0.3988958084643086, bias: 0.8211772099011564}
      stance_knee: {phi_k_st: -0.052943300317907144, dphi_k_st: -0.027499765928685093, bias: 0.045242395656506534}
      swing_knee: {phi_k_sw: 0.1387046797509553, dphi_k_sw: 0.009002321197228855, bias: -0.1713268414685548}
      stance_ankle: {phi_b: 0.08605944185867126, phi_k_st: 0.005961095780607394, phi_a_st: 0.16129515208530396, phi_a_sw: 0.15000918367145427, dphi_t_st: 0.07805483358396549, dphi_il: 0.10518998369933666, dphi_k_st: -0.08690139245416546, dphi_a_st: 0.03377889245388746, dphi_a_sw: 0.034430018340047074, bias: -0.4049786084828005}
      swing_ankle: {phi_a_sw: 0.033615015643692715, dphi_a_sw: 0.17144765322312763, bias: 0.031804251345414106}
      hip_adduction: {phi_a_st: 0.06558733891419043, dphi_a_st: 0.05184715883035193, phi_roll: 0.0649045623722575, phi_yaw: -0.07018329092869265, phi_add: 0.16730217879196543, dphi_roll: 0.38983779253673406, dphi_yaw: 0.07178542540251964, dphi_add: 0.007913780820605787, bias: 0.1765200718671423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9539712432351717, inter_leg: 1.0866703604846444, stance_knee: 1.011383782876742, swing_knee: 1.035586733076521, stance_ankle: 0.9750832401596788, swing_ankle: 0.8694840654154453, hip_adduction: 1.0546482994544946}
    pd_gains:
      upper_body: {kp: 36.777905323930135, kd: 1.0794082699532115}
      inter_leg: {kp: 28.188917036423987, kd: 0.2530479076279091}
      stance_knee: {kp: 39.599187952949585, kd: 1.0986119594705561}
      swing_knee: {kp: 2.5537342680083848, kd: 0.053276983514628555}
      stance_ankle: {kp: 34.334982132279656, kd: 0.42510584950347224}
      swing_ankle: {kp: 6.631020473377456, kd: 0.40447054874079336}
      hip_adduction: {kp: 15.599834469672357, kd: 1.1828123873090655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.118236637503925, phi_a_st: 0.06501551931604235, dphi_b: -0.15943839796553955, dphi_k_st: 0.16747730799288557, dphi_k_sw: 0.07704557114574825, dphi_a_st: 0.03414481647559832, bias: -0.24892350794796053}
      inter_leg: {phi_t_st: 0.21609088098427762, phi_il: -0.08459338842157978, phi_k_st: 0.06479355343481692, phi_k_sw: -0.1179563951987875, phi_a_st: 0.11973905015328637, dphi_il: -0.37086703140537103, bias: 0.7888235461971271}
      stance_knee: {phi_k_st: -0.04162809824710527, dphi_k_st: -0.027633941532444212, bias: 0.06740730311061162}
      swing_knee: {phi_k_sw: 0.17588659911423987, dphi_k_sw: 0.027367478701355873, bias: -0.19484236172652106}
      stance_ankle: {phi_b: 0.10226517211103156, phi_k_st: 0.014818244339113912, phi_a_st: 0.15228956951445283, phi_a_sw: 0.1504101187255815, dphi_t_st: 0.05937364661500285, dphi_il: 0.10537646910834668, dphi_k_st: -0.07937616813753579, dphi_a_st: 0.026971746003664192, dphi_a_sw: 0.03675702357414232, bias: -0.40671998895852984}
      swing_ankle: {phi_a_sw: 0.020430911238721917, dphi_a_sw: 0.14590080193018634, bias: 0.013437665531095907}
      hip_adduction: {phi_a_st: 0.05031624754703941, dphi_a_st: 0.05771925882538162, phi_roll: 0.06037056678319526, phi_yaw: -0.06516172109535236, phi_add: 0.1701293031968592, dphi_roll: 0.3583467914157764, dphi_yaw: 0.061120218786647154, dphi_add: -0.0354316665658267, bias: 0.13757811050200358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438521707221923, inter_leg: 1.0490176763884826, stance_knee: 0.9829290606322576, swing_knee: 1.069186229148161, stance_ankle: 0.9962867695787089, swing_ankle: 0.9344989470864475, hip_adduction: 1.0299172991605023}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.1163440010541068}
      inter_leg: {kp: 28.11390785662952, kd: 0.25669464128215835}
      stance_knee: {kp: 39.62459332611596, kd: 1.0580629392336267}
      swing_knee: {kp: 2.5866499415748976, kd: 0.0567140324578979}
      stance_ankle: {kp: 34.33246098472288, kd: 0.42275205652298964}
      swing_ankle: {kp: 6.678623015037514, kd: 0.3963096489751177}
      hip_adduction: {kp: 15.574018463744155, kd: 1.1206482779169848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.027567458430011533, dphi_b: -0.18243387106808145, dphi_k_st: 0.17758852696460187, dphi_k_sw: 0.07513662766208377, dphi_a_st: 0.028587736459146612, bias: -0.2928325093571509}
      inter_leg: {phi_t_st: 0.19912484762392496, phi_il: -0.0867231039776813, phi_k_st: 0.033256968517519477, phi_k_sw: -0.12254472175037806, phi_a_st: 0.14829820078474315, dphi_il: -0.42895093422112324, bias: 0.8214691107030236}
      stance_knee: {phi_k_st: -0.04964063826060971, dphi_k_st: -0.0181230565532298, bias: 0.054733844934644664}
      swing_knee: {phi_k_sw: 0.16086686319408036, dphi_k_sw: 0.0024122313160241026, bias: -0.16871662058310938}
      stance_ankle: {phi_b: 0.10229810441165216, phi_k_st: -0.021227151735372107, phi_a_st: 0.15739705345727598, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.04213365975372853, dphi_il: 0.1046847670552394, dphi_k_st: -0.11214165626250505, dphi_a_st: 0.010275588737651276, dphi_a_sw: 0.024692149207464948, bias: -0.41250375658569943}
      swing_ankle: {phi_a_sw: 0.08431170401632565, dphi_a_sw: 0.1895463175333797, bias: 0.01660395951596829}
      hip_adduction: {phi_a_st: 0.056938702319418624, dphi_a_st: 0.0559458229227002, phi_roll: 0.0914676330993804, phi_yaw: -0.09029410887948155, phi_add: 0.17840729263791577, dphi_roll: 0.4090167505303368, dphi_yaw: 0.06673040877190481, dphi_add: -0.01111965451747585, bias: 0.16514196726416844}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429443226130454, inter_leg: 1.0231328329130962, stance_knee: 1.0199452976402634, swing_knee: 1.036588678595276, stance_ankle: 0.9605611179932562, swing_ankle: 0.9373276219349082, hip_adduction: 1.0623645396905703}
    pd_gains:
      upper_body: {kp: 36.735656543906785, kd: 1.1190664357790643}
      inter_leg: {kp: 28.15922319768687, kd: 0.2276882733044007}
      stance_knee: {kp: 39.58204407352719, kd: 1.1235963772391566}
      swing_knee: {kp: 2.63925455053233, kd: 0.0532925126558904}
      stance_ankle: {kp: 34.319251338253, kd: 0.4509746639989359}
      swing_ankle: {kp: 6.690851071913892, kd: 0.4217154032074342}
      hip_adduction: {kp: 15.582396942650622, kd: 1.1819257543182686}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09869048856714817, phi_a_st: 0.07693529185572183, dphi_b: -0.15905139860428377, dphi_k_st: 0.18636207145109662, dphi_k_sw: 0.05745987122139813, dphi_a_st: 0.021087372211500654, bias: -0.30992530257357237}
      inter_leg: {phi_t_st: 0.19564964654141842, phi_il: -0.07146664184716212, phi_k_st: 0.03579384710642035, phi_k_sw: -0.12305667234666672, phi_a_st: 0.14550447755201967, dphi_il: -0.4087631734648605, bias: 0.8115543363572221}
      stance_knee: {phi_k_st: -0.038570133181688435, dphi_k_st: -0.032163530194951245, bias: 0.043593144194750556}
      swing_knee: {phi_k_sw: 0.14494409452080992, dphi_k_sw: 0.005758050611940815, bias: -0.17724096786929108}
      stance_ankle: {phi_b: 0.07690161467373412, phi_k_st: 0.017446616064531174, phi_a_st: 0.16212198969190933, phi_a_sw: 0.14591681215330138, dphi_t_st: 0.06789921340934786, dphi_il: 0.09089559310136242, dphi_k_st: -0.0818728029672093, dphi_a_st: 0.037204616181178, dphi_a_sw: 0.028831036802217578, bias: -0.40896738998947835}
      swing_ankle: {phi_a_sw: 0.0358587230451007, dphi_a_sw: 0.16551536300595496, bias: 0.03125776446211322}
      hip_adduction: {phi_a_st: 0.0871275846332792, dphi_a_st: 0.04687272916129449, phi_roll: 0.06430621998895715, phi_yaw: -0.07592564252690405, phi_add: 0.16319863197150755, dphi_roll: 0.4072141592982891, dphi_yaw: 0.0661685920903077, dphi_add: -0.007137844623660643, bias: 0.18002709130267336}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9796543660419103, inter_leg: 1.0641032118310414, stance_knee: 1.042557381966498, swing_knee: 1.0642604866008658, stance_ankle: 0.989069242163825, swing_ankle: 0.9106402362154347, hip_adduction: 1.0263998500296716}
    pd_gains:
      upper_body: {kp: 36.75226929848055, kd: 1.1292930902722147}
      inter_leg: {kp: 28.138172102863347, kd: 0.2380410289624854}
      stance_knee: {kp: 39.6327301850095, kd: 1.083174980291815}
      swing_knee: {kp: 2.588885853074972, kd: 0.056617239974386654}
      stance_ankle: {kp: 34.33588113174854, kd: 0.416282951362889}
      swing_ankle: {kp: 6.681650516699854, kd: 0.3959046962041862}
      hip_adduction: {kp: 15.589720314886625, kd: 1.1596333898711273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09784855307407739, phi_a_st: 0.06988258854731821, dphi_b: -0.16449894883165714, dphi_k_st: 0.15874044771203366, dphi_k_sw: 0.060447150034377575, dphi_a_st: 0.013513163358935432, bias: -0.2839385689706059}
      inter_leg: {phi_t_st: 0.20591047168808826, phi_il: -0.08493191725476638, phi_k_st: 0.06887826283850843, phi_k_sw: -0.1312592123332285, phi_a_st: 0.1573094848094159, dphi_il: -0.4362297531532823, bias: 0.812004229130122}
      stance_knee: {phi_k_st: -0.035143225900215666, dphi_k_st: 0.00026444861263980046, bias: 0.05877566239883629}
      swing_knee: {phi_k_sw: 0.14818440524548554, dphi_k_sw: 0.03712572217200451, bias: -0.17539963611370193}
      stance_ankle: {phi_b: 0.09740368936606217, phi_k_st: 0.008460304308438703, phi_a_st: 0.13801094799625735, phi_a_sw: 0.1424276356136133, dphi_t_st: 0.07232564499191102, dphi_il: 0.12091996197262732, dphi_k_st: -0.10519472187174414, dphi_a_st: 0.02950893417929138, dphi_a_sw: 0.03979950745976, bias: -0.4103167506198922}
      swing_ankle: {phi_a_sw: 0.018692492982890732, dphi_a_sw: 0.14773732019627286, bias: 0.02248117013106662}
      hip_adduction: {phi_a_st: 0.01869546307832045, dphi_a_st: 0.05102531287457131, phi_roll: 0.049878665210074766, phi_yaw: -0.076692243963758, phi_add: 0.18087360858490437, dphi_roll: 0.3896830423015459, dphi_yaw: 0.08731772413132173, dphi_add: -0.021936361965211735, bias: 0.15446149086281344}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9620024096942283, inter_leg: 1.0754325488751244, stance_knee: 1.0201337204134115, swing_knee: 1.0639332454998864, stance_ankle: 1.0074203541744349, swing_ankle: 0.8784462814125593, hip_adduction: 1.0367024458228788}
    pd_gains:
      upper_body: {kp: 36.76739225370845, kd: 1.0730652137559042}
      inter_leg: {kp: 28.14514651940513, kd: 0.24519064398137494}
      stance_knee: {kp: 39.637086237649676, kd: 1.0851212015959337}
      swing_knee: {kp: 2.581413366589367, kd: 0.051346464467855575}
      stance_ankle: {kp: 34.29752083056964, kd: 0.4204761337809606}
      swing_ankle: {kp: 6.638984155455407, kd: 0.4112836455536772}
      hip_adduction: {kp: 15.604482321459987, kd: 1.101513122458449}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11633453564966736, phi_a_st: 0.06634254437490747, dphi_b: -0.1647292465789559, dphi_k_st: 0.1700668746511944, dphi_k_sw: 0.07920139180158546, dphi_a_st: 0.02852577336432728, bias: -0.2504917760409606}
      inter_leg: {phi_t_st: 0.20392903711855234, phi_il: -0.07890917422097579, phi_k_st: 0.05268566040128189, phi_k_sw: -0.13085071579496182, phi_a_st: 0.13360251663635175, dphi_il: -0.40655415498964126, bias: 0.8114842113076047}
      stance_knee: {phi_k_st: -0.04082675700680632, dphi_k_st: -0.045045368806288094, bias: 0.057918375506163286}
      swing_knee: {phi_k_sw: 0.1150349093828444, dphi_k_sw: 0.04309839373784742, bias: -0.2502578170507361}
      stance_ankle: {phi_b: 0.10747754696528836, phi_k_st: 0.010963106729911038, phi_a_st: 0.15997872571366084, phi_a_sw: 0.15283693370604529, dphi_t_st: 0.06360166706200199, dphi_il: 0.10624965198244524, dphi_k_st: -0.09996155090246367, dphi_a_st: 0.037300357303636636, dphi_a_sw: 0.027653805146565673, bias: -0.40630685814895046}
      swing_ankle: {phi_a_sw: 0.028477169832789105, dphi_a_sw: 0.15129480362025757, bias: 0.01730467705900006}
      hip_adduction: {phi_a_st: 0.1072624331489051, dphi_a_st: 0.05003645865786778, phi_roll: 0.05640005349212114, phi_yaw: -0.06916352665650409, phi_add: 0.14513054535817274, dphi_roll: 0.362714523072368, dphi_yaw: 0.07279355118583962, dphi_add: -0.014758809310389288, bias: 0.1594333328720518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950983329676, inter_leg: 1.0799546058345477, stance_knee: 1.0167941724292118, swing_knee: 1.0461609518781232, stance_ankle: 0.967041214139173, swing_ankle: 0.8787549587593595, hip_adduction: 1.0583552747290799}
    pd_gains:
      upper_body: {kp: 36.75028493136691, kd: 1.1129603437233766}
      inter_leg: {kp: 28.154518629027468, kd: 0.27944135229403455}
      stance_knee: {kp: 39.63376665766899, kd: 1.1090423075936455}
      swing_knee: {kp: 2.6260696670162016, kd: 0.04084737242662107}
      stance_ankle: {kp: 34.3247016077263, kd: 0.44849818387407364}
      swing_ankle: {kp: 6.681254943911057, kd: 0.4143947861902738}
      hip_adduction: {kp: 15.560255346686416, kd: 1.163141192040628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12855851140194258, phi_a_st: 0.07420233592889126, dphi_b: -0.1603769398792062, dphi_k_st: 0.15402497827540657, dphi_k_sw: 0.0627707086300005, dphi_a_st: 0.0383503562630537, bias: -0.29778991991225157}
      inter_leg: {phi_t_st: 0.19107038657169628, phi_il: -0.08253721535129026, phi_k_st: 0.03680768816412232, phi_k_sw: -0.12650456266180707, phi_a_st: 0.14328937448058784, dphi_il: -0.3903086416949075, bias: 0.8136215995519276}
      stance_knee: {phi_k_st: -0.05209490501287897, dphi_k_st: -0.012123294549314701, bias: 0.05168651591725999}
      swing_knee: {phi_k_sw: 0.16995571840175883, dphi_k_sw: 0.0395743069005141, bias: -0.17088023754755544}
      stance_ankle: {phi_b: 0.09779825163496723, phi_k_st: 0.003673780851107424, phi_a_st: 0.16006917129392842, phi_a_sw: 0.14678470941248084, dphi_t_st: 0.07508268069419524, dphi_il: 0.10125640597266852, dphi_k_st: -0.08515203658816566, dphi_a_st: 0.03347151953157085, dphi_a_sw: 0.03419418966650041, bias: -0.4035323169137203}
      swing_ankle: {phi_a_sw: 0.03224057863574178, dphi_a_sw: 0.14625340975137407, bias: 0.03350148055762041}
      hip_adduction: {phi_a_st: 0.06334348403083152, dphi_a_st: 0.058540050783070514, phi_roll: 0.05122196388855521, phi_yaw: -0.07571294333553973, phi_add: 0.1705319394878758, dphi_roll: 0.39174021583681445, dphi_yaw: 0.07453964177860506, dphi_add: 0.003707316894619554, bias: 0.1778929809314177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332085392582545, inter_leg: 1.0507130993578537, stance_knee: 1.038886692432564, swing_knee: 1.0475678199125298, stance_ankle: 0.9632457642823989, swing_ankle: 0.9357640808188533, hip_adduction: 1.0588433207902193}
    pd_gains:
      upper_body: {kp: 36.7870606640654, kd: 1.1272046505562465}
      inter_leg: {kp: 28.126878810219505, kd: 0.2512489067479329}
      stance_knee: {kp: 39.62043797747198, kd: 1.1191096682232273}
      swing_knee: {kp: 2.574863133358753, kd: 0.04153487036194308}
      stance_ankle: {kp: 34.32328509296952, kd: 0.4408386486008832}
      swing_ankle: {kp: 6.690827956960437, kd: 0.4175159446287385}
      hip_adduction: {kp: 15.603138999793709, kd: 1.1648487831121066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11344289142558232, phi_a_st: 0.06026490079593222, dphi_b: -0.1974062926755911, dphi_k_st: 0.16082456213846036, dphi_k_sw: 0.06373795587285469, dphi_a_st: -0.005708042670346277, bias: -0.2970295618742761}
      inter_leg: {phi_t_st: 0.19864495661737216, phi_il: -0.07865691952711729, phi_k_st: 0.03727069656304891, phi_k_sw: -0.12061930146067082, phi_a_st: 0.14665639493496826, dphi_il: -0.4275124688008522, bias: 0.8128843104881119}
      stance_knee: {phi_k_st: -0.02873858349138885, dphi_k_st: -0.0059372302769330676, bias: 0.04778167545585444}
      swing_knee: {phi_k_sw: 0.12431048285238945, dphi_k_sw: 0.06620199102207087, bias: -0.24641910162822298}
      stance_ankle: {phi_b: 0.09959602886510854, phi_k_st: -0.006577159016578652, phi_a_st: 0.17252161942835506, phi_a_sw: 0.1393859146513513, dphi_t_st: 0.06251787470347299, dphi_il: 0.10457167777833515, dphi_k_st: -0.07631873683588312, dphi_a_st: 0.01278446565649932, dphi_a_sw: 0.021512188911207708, bias: -0.40668463232055263}
      swing_ankle: {phi_a_sw: 0.02477159760519457, dphi_a_sw: 0.1543519426559142, bias: 0.03536343790579445}
      hip_adduction: {phi_a_st: 0.06791482734008092, dphi_a_st: 0.05166824929024999, phi_roll: 0.05688350779269627, phi_yaw: -0.08429390937567433, phi_add: 0.17903447328892383, dphi_roll: 0.40066200235240257, dphi_yaw: 0.10948542169106756, dphi_add: -0.016501293875178548, bias: 0.15343579808539665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9696289614559209, inter_leg: 1.0519901175396493, stance_knee: 0.9941491345353347, swing_knee: 1.0845491856125506, stance_ankle: 0.9703590222619152, swing_ankle: 0.9136244073642997, hip_adduction: 1.0584004290882347}
    pd_gains:
      upper_body: {kp: 36.70681736274309, kd: 1.1142585483036769}
      inter_leg: {kp: 28.163075052303128, kd: 0.28034811222042966}
      stance_knee: {kp: 39.62390757452338, kd: 1.0743159590373552}
      swing_knee: {kp: 2.6287257650398432, kd: 0.06712513503591701}
      stance_ankle: {kp: 34.33423813931815, kd: 0.41228532354804215}
      swing_ankle: {kp: 6.688930543485131, kd: 0.4239477788704758}
      hip_adduction: {kp: 15.657533429153434, kd: 1.1011408114728527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09349538493292159, phi_a_st: 0.08584853840926301, dphi_b: -0.19102164790585224, dphi_k_st: 0.1321521900865647, dphi_k_sw: 0.07220001741754077, dphi_a_st: 0.03396718555782116, bias: -0.2779720097065243}
      inter_leg: {phi_t_st: 0.19287259293793563, phi_il: -0.10104381090434852, phi_k_st: 0.05750571701031349, phi_k_sw: -0.09426549313285269, phi_a_st: 0.17388934501830755, dphi_il: -0.4178224434832041, bias: 0.7990293186244671}
      stance_knee: {phi_k_st: -0.031069411996685274, dphi_k_st: 0.0006656444828125269, bias: 0.05539149680703774}
      swing_knee: {phi_k_sw: 0.12261809732430459, dphi_k_sw: -0.008614188613486375, bias: -0.2450883043970475}
      stance_ankle: {phi_b: 0.08845356275750703, phi_k_st: 0.002013087140643207, phi_a_st: 0.1587482803675922, phi_a_sw: 0.16405455220772389, dphi_t_st: 0.05867459159634365, dphi_il: 0.09971695537393416, dphi_k_st: -0.10748026769393677, dphi_a_st: 0.03108005327140209, dphi_a_sw: 0.035355340530544996, bias: -0.41071534779448415}
      swing_ankle: {phi_a_sw: 0.04187967552347741, dphi_a_sw: 0.1858726098237444, bias: 0.013090125164923486}
      hip_adduction: {phi_a_st: 0.06649929944836291, dphi_a_st: 0.0493046341830761, phi_roll: 0.0561655754038066, phi_yaw: -0.09150382860211899, phi_add: 0.18399693241751786, dphi_roll: 0.42263154914768947, dphi_yaw: 0.07900342431439183, dphi_add: 0.015210507629861671, bias: 0.17855408824804336}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9529444347169929, inter_leg: 1.0091486614327023, stance_knee: 1.0312821116509998, swing_knee: 1.0465285100594084, stance_ankle: 0.9765654411416476, swing_ankle: 0.8673176304607317, hip_adduction: 1.054413179133306}
    pd_gains:
      upper_body: {kp: 36.78526310870696, kd: 1.079355021044438}
      inter_leg: {kp: 28.188356299089257, kd: 0.2505565699352633}
      stance_knee: {kp: 39.62292707902278, kd: 1.096874767510085}
      swing_knee: {kp: 2.555580631699343, kd: 0.059110909201471586}
      stance_ankle: {kp: 34.34920900319211, kd: 0.4225448911486237}
      swing_ankle: {kp: 6.636609042141624, kd: 0.35437363341416833}
      hip_adduction: {kp: 15.602304775343496, kd: 1.1710595366789724}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1142340286480954, phi_a_st: 0.0660853239453863, dphi_b: -0.16034818136996387, dphi_k_st: 0.16627353839710032, dphi_k_sw: 0.09808980739123305, dphi_a_st: 0.025469764197828395, bias: -0.2606067193937206}
      inter_leg: {phi_t_st: 0.21374012770449946, phi_il: -0.08503517859685412, phi_k_st: 0.07264062234899359, phi_k_sw: -0.11190215348846498, phi_a_st: 0.13365878671258777, dphi_il: -0.4024431112457618, bias: 0.8109466648452487}
      stance_knee: {phi_k_st: -0.045047038010478456, dphi_k_st: -0.018482817071945497, bias: 0.05827609345205431}
      swing_knee: {phi_k_sw: 0.15383851232262513, dphi_k_sw: 0.03325916156538096, bias: -0.2416206478695811}
      stance_ankle: {phi_b: 0.11405879220998934, phi_k_st: 0.011277102176832235, phi_a_st: 0.16233705914565852, phi_a_sw: 0.15694907071019462, dphi_t_st: 0.0643992507744278, dphi_il: 0.10106261401793391, dphi_k_st: -0.08321925680861358, dphi_a_st: 0.024610964061730287, dphi_a_sw: 0.030385005823101822, bias: -0.4113385481437827}
      swing_ankle: {phi_a_sw: 0.026742204095969904, dphi_a_sw: 0.14813553488479161, bias: 0.03859556003156944}
      hip_adduction: {phi_a_st: 0.1022080909675864, dphi_a_st: 0.04572223215200523, phi_roll: 0.05941075625003433, phi_yaw: -0.05585261765108632, phi_add: 0.14922359073101074, dphi_roll: 0.3661377687806671, dphi_yaw: 0.05184998550798068, dphi_add: -0.031857645591292894, bias: 0.14698837303244613}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938925265642618, inter_leg: 1.0850275433634946, stance_knee: 1.020785426668389, swing_knee: 1.0450050175940284, stance_ankle: 0.9811961948656492, swing_ankle: 0.9118080346464297, hip_adduction: 1.0147391676307354}
    pd_gains:
      upper_body: {kp: 36.722675714184575, kd: 1.118315947815381}
      inter_leg: {kp: 28.109504556830835, kd: 0.25033170518970743}
      stance_knee: {kp: 39.6408382541483, kd: 1.108152686632982}
      swing_knee: {kp: 2.6078246519766277, kd: 0.05005899562015333}
      stance_ankle: {kp: 34.327821962629976, kd: 0.4103693230623364}
      swing_ankle: {kp: 6.6251315661424695, kd: 0.41156029523317395}
      hip_adduction: {kp: 15.566749151417964, kd: 1.150166295031074}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08612673813062119, phi_a_st: 0.060315772220353364, dphi_b: -0.15418451264995306, dphi_k_st: 0.15627664484242643, dphi_k_sw: 0.08644878421146716, dphi_a_st: 0.024750969163928247, bias: -0.2975186609955075}
      inter_leg: {phi_t_st: 0.2141876366500414, phi_il: -0.08165188426192886, phi_k_st: 0.03131973641829163, phi_k_sw: -0.11023150020872587, phi_a_st: 0.15948114437830765, dphi_il: -0.39285500378717014, bias: 0.8037428834568799}
      stance_knee: {phi_k_st: -0.04494430535429443, dphi_k_st: 0.031228447091658153, bias: 0.047167628305886944}
      swing_knee: {phi_k_sw: 0.11557199435002495, dphi_k_sw: 0.0038202301710754455, bias: -0.19880258025178774}
      stance_ankle: {phi_b: 0.09643586578895269, phi_k_st: -0.011462640748399285, phi_a_st: 0.14869012909037554, phi_a_sw: 0.14985068450293013, dphi_t_st: 0.031532938129480916, dphi_il: 0.09795161244834552, dphi_k_st: -0.11207048531397744, dphi_a_st: 0.023608970913949506, dphi_a_sw: 0.02362717130869516, bias: -0.4073593346626259}
      swing_ankle: {phi_a_sw: 0.015483811306101736, dphi_a_sw: 0.16518633931119991, bias: 0.006277928459117246}
      hip_adduction: {phi_a_st: 0.022533261975578246, dphi_a_st: 0.05223375390962832, phi_roll: 0.038604191684789395, phi_yaw: -0.08356965953571302, phi_add: 0.15449400131416147, dphi_roll: 0.3677544881368035, dphi_yaw: 0.09940873029436388, dphi_add: -0.015839084259132177, bias: 0.16405137688452354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432076230511968, inter_leg: 1.083422710428193, stance_knee: 0.9967024435358023, swing_knee: 1.0597769229701368, stance_ankle: 0.9649838656595121, swing_ankle: 0.9381888593830349, hip_adduction: 1.0118957125012151}
    pd_gains:
      upper_body: {kp: 36.78336327871591, kd: 1.0906316045121556}
      inter_leg: {kp: 28.12537231615928, kd: 0.25650993346176393}
      stance_knee: {kp: 39.60651176245789, kd: 1.0723266030058416}
      swing_knee: {kp: 2.5618432569371965, kd: 0.04340929539219683}
      stance_ankle: {kp: 34.32691819445164, kd: 0.42666657865226026}
      swing_ankle: {kp: 6.61468074992442, kd: 0.3976807915691149}
      hip_adduction: {kp: 15.57269005881639, kd: 1.1717823039514172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12410303773381288, phi_a_st: 0.06667908015819851, dphi_b: -0.1833920985434724, dphi_k_st: 0.16568316989015647, dphi_k_sw: 0.06969015283918552, dphi_a_st: 0.06831009815933008, bias: -0.2655353316798981}
      inter_leg: {phi_t_st: 0.20317021364804091, phi_il: -0.0876505252305146, phi_k_st: 0.02802755473066632, phi_k_sw: -0.12161345261193038, phi_a_st: 0.14692785532628302, dphi_il: -0.3691113145367687, bias: 0.7916474489795688}
      stance_knee: {phi_k_st: -0.05149398142677639, dphi_k_st: -0.021830720509355354, bias: 0.045835737207367444}
      swing_knee: {phi_k_sw: 0.1736344252318726, dphi_k_sw: 0.025438235991825518, bias: -0.20406287904324547}
      stance_ankle: {phi_b: 0.08200429699700688, phi_k_st: -0.00868923551241699, phi_a_st: 0.1406372320038185, phi_a_sw: 0.15879398952254947, dphi_t_st: 0.0486449263485932, dphi_il: 0.10098083995424378, dphi_k_st: -0.09461470984654057, dphi_a_st: 0.02906057094935832, dphi_a_sw: 0.017792953882891555, bias: -0.3974739368957319}
      swing_ankle: {phi_a_sw: 0.08174533171360392, dphi_a_sw: 0.12476138619727875, bias: 0.009968421318726273}
      hip_adduction: {phi_a_st: 0.047526590537007016, dphi_a_st: 0.052789920983735625, phi_roll: 0.051842902896290614, phi_yaw: -0.08038869083723817, phi_add: 0.18331341313888277, dphi_roll: 0.38889585700111445, dphi_yaw: 0.05565756537940257, dphi_add: 0.015859901265510186, bias: 0.16895864921374068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.974946733015, inter_leg: 1.052079067406701, stance_knee: 0.9955230762297838, swing_knee: 1.0853173693161757, stance_ankle: 0.964791781471914, swing_ankle: 0.9112713514154565, hip_adduction: 1.0521589172541415}
    pd_gains:
      upper_body: {kp: 36.7135324292354, kd: 1.115460190580719}
      inter_leg: {kp: 28.15650652764118, kd: 0.27534742970730713}
      stance_knee: {kp: 39.61516930621065, kd: 1.0722045855349827}
      swing_knee: {kp: 2.621221634233781, kd: 0.05382937269072654}
      stance_ankle: {kp: 34.323494045282345, kd: 0.42245038163547516}
      swing_ankle: {kp: 6.680101662053795, kd: 0.41985449962143934}
      hip_adduction: {kp: 15.65106455687213, kd: 1.1083564075877959}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09596821214296108, phi_a_st: 0.0935449002092254, dphi_b: -0.1998805043826051, dphi_k_st: 0.1398431104544157, dphi_k_sw: 0.06496656077483252, dphi_a_st: 0.03643810287906258, bias: -0.27209154932994806}
      inter_leg: {phi_t_st: 0.20194106222844457, phi_il: -0.0900856201242302, phi_k_st: 0.06415417550662127, phi_k_sw: -0.09389899111549364, phi_a_st: 0.16770865131560256, dphi_il: -0.4149256959253029, bias: 0.7917154132395419}
      stance_knee: {phi_k_st: -0.04228524283546912, dphi_k_st: 0.00192583792334925, bias: 0.06190652217290155}
      swing_knee: {phi_k_sw: 0.1294189164681041, dphi_k_sw: -0.007566537453338396, bias: -0.24427695506364996}
      stance_ankle: {phi_b: 0.08206781280625633, phi_k_st: 0.011327655061077347, phi_a_st: 0.15888443224943136, phi_a_sw: 0.1591391305576514, dphi_t_st: 0.048942032072186, dphi_il: 0.09394099196686075, dphi_k_st: -0.10368403626341417, dphi_a_st: 0.015098099389973106, dphi_a_sw: 0.03748484431677012, bias: -0.40808324108816196}
      swing_ankle: {phi_a_sw: 0.04198215796267862, dphi_a_sw: 0.19276905043516754, bias: 0.0017503939765622558}
      hip_adduction: {phi_a_st: 0.06105338359114877, dphi_a_st: 0.05287181188720627, phi_roll: 0.06408746871574073, phi_yaw: -0.08978205388967005, phi_add: 0.18180266919330512, dphi_roll: 0.4126375049234295, dphi_yaw: 0.0888294264101492, dphi_add: 0.019286431278299227, bias: 0.1832221097916102}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9479244327051777, inter_leg: 1.0704835950609315, stance_knee: 0.9932428970376167, swing_knee: 1.0819863668617604, stance_ankle: 0.9766251208375653, swing_ankle: 0.9308285542517959, hip_adduction: 1.0501638722540063}
    pd_gains:
      upper_body: {kp: 36.77060138468673, kd: 1.1208612623042575}
      inter_leg: {kp: 28.17703581284077, kd: 0.2557509171570804}
      stance_knee: {kp: 39.625996644353904, kd: 1.102217313634643}
      swing_knee: {kp: 2.56899873413535, kd: 0.04645241765445793}
      stance_ankle: {kp: 34.336226264649625, kd: 0.40615785781380065}
      swing_ankle: {kp: 6.601196857936593, kd: 0.38844260806749636}
      hip_adduction: {kp: 15.579855835896598, kd: 1.153980059389951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12679006200074394, phi_a_st: 0.01934940718631906, dphi_b: -0.19037877102367454, dphi_k_st: 0.17219568696860596, dphi_k_sw: 0.05894159458227341, dphi_a_st: -0.004572450781936798, bias: -0.25833916335601276}
      inter_leg: {phi_t_st: 0.1901531392368187, phi_il: -0.09370084184715197, phi_k_st: 0.05971340540056336, phi_k_sw: -0.11927469950991278, phi_a_st: 0.15633447147984794, dphi_il: -0.4254313369151028, bias: 0.7928670069894903}
      stance_knee: {phi_k_st: -0.042032266083141014, dphi_k_st: -0.02798570991420124, bias: 0.03939460082269098}
      swing_knee: {phi_k_sw: 0.15926847343607278, dphi_k_sw: 0.03640526997036063, bias: -0.19061483248099775}
      stance_ankle: {phi_b: 0.11462004217194433, phi_k_st: -0.0072475054577416315, phi_a_st: 0.16364418571510736, phi_a_sw: 0.1513551547034157, dphi_t_st: 0.0596847266816638, dphi_il: 0.10956836738644443, dphi_k_st: -0.08498155420768691, dphi_a_st: 0.028637292612853818, dphi_a_sw: 0.03342789791940371, bias: -0.406789915884059}
      swing_ankle: {phi_a_sw: 0.08128187654916967, dphi_a_sw: 0.17680639562004613, bias: 0.026220060032477788}
      hip_adduction: {phi_a_st: 0.05688038894283507, dphi_a_st: 0.012929189802075719, phi_roll: 0.04454218032690188, phi_yaw: -0.07204372432821955, phi_add: 0.17658873451465892, dphi_roll: 0.4021199278192055, dphi_yaw: 0.05742088301207048, dphi_add: -0.0377168910073572, bias: 0.1534838380435517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406170568674878, inter_leg: 1.0548147225084827, stance_knee: 0.9938139433532511, swing_knee: 1.0809079031170497, stance_ankle: 0.9693636319183996, swing_ankle: 0.9336318832974524, hip_adduction: 1.035140867222923}
    pd_gains:
      upper_body: {kp: 36.74665798924856, kd: 1.1169778313564687}
      inter_leg: {kp: 28.155180530484582, kd: 0.25559869852285827}
      stance_knee: {kp: 39.59947568682776, kd: 1.1270029519763236}
      swing_knee: {kp: 2.582583429958697, kd: 0.042201814865841326}
      stance_ankle: {kp: 34.32862602777342, kd: 0.4249170679118561}
      swing_ankle: {kp: 6.6187267337634434, kd: 0.3976960686811248}
      hip_adduction: {kp: 15.567858319068334, kd: 1.124065338153869}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13013430931496725, phi_a_st: 0.02911975949697915, dphi_b: -0.18856394702038123, dphi_k_st: 0.17068098282272126, dphi_k_sw: 0.07464552928770882, dphi_a_st: -0.010358792366568913, bias: -0.2759906634889481}
      inter_leg: {phi_t_st: 0.20492630865798014, phi_il: -0.09225173484744842, phi_k_st: 0.05112496278396641, phi_k_sw: -0.09718753604574289, phi_a_st: 0.16128552004325172, dphi_il: -0.3630489321125301, bias: 0.8303909902678229}
      stance_knee: {phi_k_st: -0.053623118473034664, dphi_k_st: -0.01932763849171555, bias: 0.05266504411929728}
      swing_knee: {phi_k_sw: 0.1652199565924964, dphi_k_sw: 0.016441060112137515, bias: -0.19378823887555222}
      stance_ankle: {phi_b: 0.08507686086954039, phi_k_st: -0.01699341774871057, phi_a_st: 0.15736235768176632, phi_a_sw: 0.16891013496000662, dphi_t_st: 0.05076479567149639, dphi_il: 0.10334046149509186, dphi_k_st: -0.07928648860550128, dphi_a_st: 0.03225295596470592, dphi_a_sw: 0.027979054254161577, bias: -0.40536747833200854}
      swing_ankle: {phi_a_sw: 0.08263027358601617, dphi_a_sw: 0.15086773827778432, bias: 0.013528337652468143}
      hip_adduction: {phi_a_st: 0.04211238476905024, dphi_a_st: 0.049539633615587046, phi_roll: 0.09059131309826104, phi_yaw: -0.09580598209977176, phi_add: 0.17219332523131406, dphi_roll: 0.4038611794013493, dphi_yaw: 0.06437995870245343, dphi_add: -0.0428430658198363, bias: 0.16978988914164744}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568654427975615, inter_leg: 1.0187225631514558, stance_knee: 1.0197561236571644, swing_knee: 1.0465294828627654, stance_ankle: 0.9797333482283863, swing_ankle: 0.8753698739523409, hip_adduction: 1.0397643657577829}
    pd_gains:
      upper_body: {kp: 36.776592564729384, kd: 1.1113143476085319}
      inter_leg: {kp: 28.170720272423726, kd: 0.25615977023568337}
      stance_knee: {kp: 39.621535945081, kd: 1.0891568729537038}
      swing_knee: {kp: 2.561941818338772, kd: 0.0541857628844588}
      stance_ankle: {kp: 34.327068061858384, kd: 0.42132999308299823}
      swing_ankle: {kp: 6.632557514429486, kd: 0.35186864401480167}
      hip_adduction: {kp: 15.653993725391022, kd: 1.1777773914277745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11796300320811876, phi_a_st: 0.0577859200939409, dphi_b: -0.16172678169560528, dphi_k_st: 0.16654227626100507, dphi_k_sw: 0.08536412747549797, dphi_a_st: 0.029030929118100693, bias: -0.2445789630312581}
      inter_leg: {phi_t_st: 0.21074003788777998, phi_il: -0.08545793811567728, phi_k_st: 0.03830146048479421, phi_k_sw: -0.10605587649903551, phi_a_st: 0.12676301950110772, dphi_il: -0.40238408677602, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.054066746236769804, dphi_k_st: -0.010420701974077747, bias: 0.05704901927443483}
      swing_knee: {phi_k_sw: 0.12011149246348182, dphi_k_sw: -0.0006187654004505111, bias: -0.17624574852466166}
      stance_ankle: {phi_b: 0.07085200308380289, phi_k_st: -0.023446000143984097, phi_a_st: 0.15551308273552006, phi_a_sw: 0.15422987519636158, dphi_t_st: 0.04893341161502077, dphi_il: 0.09274730668497154, dphi_k_st: -0.11792503313973317, dphi_a_st: 0.031010132305211477, dphi_a_sw: 0.030768086904634392, bias: -0.41100280593354177}
      swing_ankle: {phi_a_sw: 0.019960196528647823, dphi_a_sw: 0.1954986920368457, bias: 0.030358561440958345}
      hip_adduction: {phi_a_st: 0.10624270214167683, dphi_a_st: 0.05126622690868668, phi_roll: 0.0467750082789158, phi_yaw: -0.06395294984254779, phi_add: 0.14392891783839304, dphi_roll: 0.36377975994839834, dphi_yaw: 0.07063778602011726, dphi_add: -0.03851558259491836, bias: 0.16941534961403312}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.973984984713536, inter_leg: 1.0296907530935255, stance_knee: 1.0200038706499213, swing_knee: 1.0774875458394055, stance_ankle: 1.0069276767918534, swing_ankle: 0.9126884389726245, hip_adduction: 1.0625985352844205}
    pd_gains:
      upper_body: {kp: 36.74184029402616, kd: 1.088983220995923}
      inter_leg: {kp: 28.13228355700151, kd: 0.259697915171003}
      stance_knee: {kp: 39.64511594568322, kd: 1.090480030055793}
      swing_knee: {kp: 2.6245988188405636, kd: 0.044143116649102296}
      stance_ankle: {kp: 34.337544082985566, kd: 0.4067474969035165}
      swing_ankle: {kp: 6.701979089181217, kd: 0.41571629828693807}
      hip_adduction: {kp: 15.647386279118413, kd: 1.1173155388337137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10802083386192719, phi_a_st: 0.021925464669517118, dphi_b: -0.18728211917492116, dphi_k_st: 0.15548940942236253, dphi_k_sw: 0.09163390803808238, dphi_a_st: 0.040089143508518645, bias: -0.250237168052487}
      inter_leg: {phi_t_st: 0.2267196843528453, phi_il: -0.09044205850552495, phi_k_st: 0.05247033772222758, phi_k_sw: -0.10113598310405174, phi_a_st: 0.1636089088365662, dphi_il: -0.4213554156429913, bias: 0.8035205233260897}
      stance_knee: {phi_k_st: -0.030917892233410408, dphi_k_st: -0.02849754451711582, bias: 0.03758993806219131}
      swing_knee: {phi_k_sw: 0.16472617686341234, dphi_k_sw: 0.0145364541648993, bias: -0.19116135332551354}
      stance_ankle: {phi_b: 0.07501245029222631, phi_k_st: -0.01129511551445475, phi_a_st: 0.16158317178700915, phi_a_sw: 0.14501228276499473, dphi_t_st: 0.05879012060597643, dphi_il: 0.08888038185407625, dphi_k_st: -0.13080628582443032, dphi_a_st: 0.02499655479244216, dphi_a_sw: 0.023149845027899095, bias: -0.39169554914945176}
      swing_ankle: {phi_a_sw: 0.033088146865642355, dphi_a_sw: 0.18682518121992275, bias: 0.02923532644620893}
      hip_adduction: {phi_a_st: 0.034926501667201154, dphi_a_st: 0.004419226615490131, phi_roll: 0.05796629821795593, phi_yaw: -0.05838092569711475, phi_add: 0.1733596025600239, dphi_roll: 0.3664206440569314, dphi_yaw: 0.07337698201228077, dphi_add: 0.02547801276899131, bias: 0.17583614738265477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728427792525403, inter_leg: 1.0202629621782082, stance_knee: 1.0298584591163844, swing_knee: 1.0606908130926542, stance_ankle: 0.9810557885294952, swing_ankle: 0.9427256200369304, hip_adduction: 1.0343721654420868}
    pd_gains:
      upper_body: {kp: 36.783952629192335, kd: 1.1162154069037624}
      inter_leg: {kp: 28.174262080246237, kd: 0.24104758129990267}
      stance_knee: {kp: 39.63351522732461, kd: 1.0965318196119125}
      swing_knee: {kp: 2.558119825039012, kd: 0.05296987410281648}
      stance_ankle: {kp: 34.346158530541594, kd: 0.41512413668853404}
      swing_ankle: {kp: 6.6089034529482324, kd: 0.3524649263576984}
      hip_adduction: {kp: 15.602964188254601, kd: 1.1016682360067207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10302061948325834, phi_a_st: 0.05984550668169326, dphi_b: -0.19021902401584184, dphi_k_st: 0.17227770001746914, dphi_k_sw: 0.07905779163107864, dphi_a_st: 0.032282843099506464, bias: -0.25333742786296337}
      inter_leg: {phi_t_st: 0.20553752647768048, phi_il: -0.06883901645905047, phi_k_st: 0.06979047387650063, phi_k_sw: -0.13117222254016742, phi_a_st: 0.14959556382443484, dphi_il: -0.39510237067153015, bias: 0.8098855636754897}
      stance_knee: {phi_k_st: -0.05191650627348132, dphi_k_st: -0.04609792900559106, bias: 0.03399128255928964}
      swing_knee: {phi_k_sw: 0.16667368621803544, dphi_k_sw: 0.03772217327833079, bias: -0.17678971597425938}
      stance_ankle: {phi_b: 0.11625462199226017, phi_k_st: 0.004634555502114507, phi_a_st: 0.15829091311572704, phi_a_sw: 0.1538751027599825, dphi_t_st: 0.06851764786556662, dphi_il: 0.10376421016902973, dphi_k_st: -0.10867400584052082, dphi_a_st: 0.03519855698401268, dphi_a_sw: 0.034530753403710326, bias: -0.41090882995688943}
      swing_ankle: {phi_a_sw: 0.02048433564829058, dphi_a_sw: 0.18557005252324615, bias: 0.021700983615081458}
      hip_adduction: {phi_a_st: 0.042055571493368096, dphi_a_st: 0.05368815854643705, phi_roll: 0.05952854415037476, phi_yaw: -0.06542937012133214, phi_add: 0.15865302867156575, dphi_roll: 0.3667352196305525, dphi_yaw: 0.0524626648176957, dphi_add: -0.0328207622157308, bias: 0.1588107600216357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287233675134529, inter_leg: 1.0862914229629246, stance_knee: 1.0232077816652507, swing_knee: 1.0492153275972447, stance_ankle: 0.9971922449000619, swing_ankle: 0.908246027608241, hip_adduction: 1.0158039382686672}
    pd_gains:
      upper_body: {kp: 36.73671870538523, kd: 1.1110021197304416}
      inter_leg: {kp: 28.176559485079977, kd: 0.26216350651504466}
      stance_knee: {kp: 39.626896305606394, kd: 1.1123574425226612}
      swing_knee: {kp: 2.6192440680175197, kd: 0.049589062817776815}
      stance_ankle: {kp: 34.30215777919089, kd: 0.43772456155404554}
      swing_ankle: {kp: 6.6818775320628, kd: 0.40058393253389746}
      hip_adduction: {kp: 15.575246958478271, kd: 1.1665535131178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09848557045403546, phi_a_st: 0.07091803326526995, dphi_b: -0.18036223778633195, dphi_k_st: 0.1564095456897153, dphi_k_sw: 0.07117983695820691, dphi_a_st: 0.013787235584013801, bias: -0.28796940198757814}
      inter_leg: {phi_t_st: 0.19709962509547285, phi_il: -0.08561070435461224, phi_k_st: 0.03812742352991165, phi_k_sw: -0.13230066823824643, phi_a_st: 0.15287590322161546, dphi_il: -0.43354425045823247, bias: 0.8001832490168563}
      stance_knee: {phi_k_st: -0.04536835651634463, dphi_k_st: 0.03534748070760678, bias: 0.04863532173334337}
      swing_knee: {phi_k_sw: 0.12188679969567291, dphi_k_sw: 0.01297557933477491, bias: -0.18219552409276454}
      stance_ankle: {phi_b: 0.10027529802041733, phi_k_st: -0.003784729587186085, phi_a_st: 0.1730755505343125, phi_a_sw: 0.12330780086411562, dphi_t_st: 0.07639312099007067, dphi_il: 0.11099677450551299, dphi_k_st: -0.10902211725557272, dphi_a_st: 0.011742821441762195, dphi_a_sw: 0.03257326572779921, bias: -0.4031157938532047}
      swing_ankle: {phi_a_sw: 0.024135047996541197, dphi_a_sw: 0.16382694348546697, bias: 0.04669591933482582}
      hip_adduction: {phi_a_st: 0.028704773246340364, dphi_a_st: 0.05939549874042356, phi_roll: 0.04297645370478411, phi_yaw: -0.08182803458708218, phi_add: 0.16019696325042015, dphi_roll: 0.39774620083416207, dphi_yaw: 0.05527527029503277, dphi_add: 0.0040469156557894756, bias: 0.16363467631904458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.070875363062804, stance_knee: 0.9952781566944605, swing_knee: 1.0578572237321258, stance_ankle: 0.9689897132519076, swing_ankle: 0.9333705881423111, hip_adduction: 1.0231253627150447}
    pd_gains:
      upper_body: {kp: 36.73537220117594, kd: 1.1201226881635462}
      inter_leg: {kp: 28.110781891715632, kd: 0.2532551318287567}
      stance_knee: {kp: 39.62875958162228, kd: 1.1046176808119987}
      swing_knee: {kp: 2.57545927738612, kd: 0.05425152198422843}
      stance_ankle: {kp: 34.33670916251329, kd: 0.4145956779269477}
      swing_ankle: {kp: 6.687184349538863, kd: 0.40274051263679966}
      hip_adduction: {kp: 15.576021517354548, kd: 1.1617956844792932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.023582330385896157, dphi_b: -0.18532260472326945, dphi_k_st: 0.15982450120483574, dphi_k_sw: 0.07931741961815672, dphi_a_st: -0.012101740765187777, bias: -0.2614953651318216}
      inter_leg: {phi_t_st: 0.18768272788943252, phi_il: -0.08448121842706018, phi_k_st: 0.056697293555912694, phi_k_sw: -0.12443248716495409, phi_a_st: 0.1477467257806574, dphi_il: -0.43297541937092204, bias: 0.7928575447824283}
      stance_knee: {phi_k_st: -0.05008814208025054, dphi_k_st: -0.03733198694661935, bias: 0.035922499535100925}
      swing_knee: {phi_k_sw: 0.16851232234738076, dphi_k_sw: 0.03746859107263879, bias: -0.19019933392952465}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: 0.0015941191821940114, phi_a_st: 0.1391849329052621, phi_a_sw: 0.12187540382168667, dphi_t_st: 0.06667560639615788, dphi_il: 0.10172710374971107, dphi_k_st: -0.09043382040788368, dphi_a_st: 0.015520399489607366, dphi_a_sw: 0.0349736375230632, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.08498445869351731, dphi_a_sw: 0.15788103597005326, bias: 0.018742145640787466}
      hip_adduction: {phi_a_st: 0.060268047572089714, dphi_a_st: 0.013955315345506454, phi_roll: 0.05207802167810059, phi_yaw: -0.06738721538632696, phi_add: 0.18051219672337096, dphi_roll: 0.4087124533216673, dphi_yaw: 0.06564878172681118, dphi_add: -0.0300650800234131, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9421742545936165, inter_leg: 1.032455320171371, stance_knee: 0.9920955868265793, swing_knee: 1.0438852260708371, stance_ankle: 0.979471776774696, swing_ankle: 0.9397440631793602, hip_adduction: 1.0327322589926722}
    pd_gains:
      upper_body: {kp: 36.77363802985429, kd: 1.117348323926576}
      inter_leg: {kp: 28.176835606983396, kd: 0.24984099759422418}
      stance_knee: {kp: 39.645362128835075, kd: 1.0923137730273356}
      swing_knee: {kp: 2.6277344817504984, kd: 0.04831993098464343}
      stance_ankle: {kp: 34.33505225249999, kd: 0.44178727964045605}
      swing_ankle: {kp: 6.608154246547473, kd: 0.41515651654698377}
      hip_adduction: {kp: 15.569139222540127, kd: 1.0938703005162222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12318140540819199, phi_a_st: 0.06623507274847924, dphi_b: -0.19010937381641477, dphi_k_st: 0.16023739936843878, dphi_k_sw: 0.07523836144201725, dphi_a_st: 0.04504489899450564, bias: -0.25400285474505646}
      inter_leg: {phi_t_st: 0.2286059460127687, phi_il: -0.0689955659718873, phi_k_st: 0.06429169694547898, phi_k_sw: -0.13160240925282404, phi_a_st: 0.14297847098033367, dphi_il: -0.4236061965703786, bias: 0.7834086000743937}
      stance_knee: {phi_k_st: -0.05670630777210414, dphi_k_st: -0.020866452585427474, bias: 0.03273632675947772}
      swing_knee: {phi_k_sw: 0.14456416973621708, dphi_k_sw: 0.03162582474582032, bias: -0.17330723393291164}
      stance_ankle: {phi_b: 0.10827128894859124, phi_k_st: -0.008851010769039873, phi_a_st: 0.1730664088288594, phi_a_sw: 0.1329806373836293, dphi_t_st: 0.07218111447330616, dphi_il: 0.09814543424845949, dphi_k_st: -0.08691796864531616, dphi_a_st: 0.029760642073105824, dphi_a_sw: 0.02952610635786479, bias: -0.39760300201158416}
      swing_ankle: {phi_a_sw: 0.07253768917683923, dphi_a_sw: 0.17476326016953728, bias: 0.030654141244974033}
      hip_adduction: {phi_a_st: 0.06630646321238527, dphi_a_st: 0.05049072463504704, phi_roll: 0.05907490294296597, phi_yaw: -0.08039470043974618, phi_add: 0.18052529533392747, dphi_roll: 0.38701736589614, dphi_yaw: 0.09274301775454079, dphi_add: -0.031975253974933796, bias: 0.17211299779602496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9551514450706455, inter_leg: 1.015745452381566, stance_knee: 1.0278101648150015, swing_knee: 1.0708064551744032, stance_ankle: 0.9847154186565962, swing_ankle: 0.9167491294359755, hip_adduction: 1.0380399404300802}
    pd_gains:
      upper_body: {kp: 36.78241439240902, kd: 1.0747525428820077}
      inter_leg: {kp: 28.10853834004902, kd: 0.2575351135996442}
      stance_knee: {kp: 39.62505782919118, kd: 1.0883721467174814}
      swing_knee: {kp: 2.6257235719485825, kd: 0.04858524316281193}
      stance_ankle: {kp: 34.34055141333436, kd: 0.43004286184769314}
      swing_ankle: {kp: 6.602053833784374, kd: 0.34918661634795445}
      hip_adduction: {kp: 15.628130803689658, kd: 1.1675411646708782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11670663466017349, phi_a_st: 0.0606688849252782, dphi_b: -0.14906870973960193, dphi_k_st: 0.16395343694096468, dphi_k_sw: 0.0832708549554853, dphi_a_st: 0.003458724358784997, bias: -0.2408971002665016}
      inter_leg: {phi_t_st: 0.18992067951485014, phi_il: -0.0830838595310549, phi_k_st: 0.032230351778436056, phi_k_sw: -0.10157232995821981, phi_a_st: 0.10643788018245534, dphi_il: -0.4386718452047696, bias: 0.8043296135130484}
      stance_knee: {phi_k_st: -0.055654360418689375, dphi_k_st: -0.011765284380013789, bias: 0.05347276797266206}
      swing_knee: {phi_k_sw: 0.17134200046589476, dphi_k_sw: 0.02984165154288965, bias: -0.24315335395880888}
      stance_ankle: {phi_b: 0.10901099184900281, phi_k_st: 0.0021419036829767087, phi_a_st: 0.16274588090025383, phi_a_sw: 0.15108482165659157, dphi_t_st: 0.06491320420989777, dphi_il: 0.10527000596728198, dphi_k_st: -0.08691389372089178, dphi_a_st: 0.025464837132135265, dphi_a_sw: 0.038260660597795086, bias: -0.4017826275159081}
      swing_ankle: {phi_a_sw: 0.01753148533019086, dphi_a_sw: 0.15029304122361994, bias: 0.035410619414018296}
      hip_adduction: {phi_a_st: 0.035589345241285326, dphi_a_st: 0.012616071480893623, phi_roll: 0.06312407258339153, phi_yaw: -0.09418685623042551, phi_add: 0.15400544911689032, dphi_roll: 0.3706788540095344, dphi_yaw: 0.06108769172814418, dphi_add: -0.0023842365690927604, bias: 0.16464631065982172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.973984984713536, inter_leg: 1.0416700523702311, stance_knee: 1.0200038706499213, swing_knee: 1.0881920195392805, stance_ankle: 0.9708966180942644, swing_ankle: 0.9158610704751747, hip_adduction: 1.0625985352844205}
    pd_gains:
      upper_body: {kp: 36.72262122006283, kd: 1.111280751006562}
      inter_leg: {kp: 28.160850976543692, kd: 0.259697915171003}
      stance_knee: {kp: 39.62262577501813, kd: 1.0711618982967575}
      swing_knee: {kp: 2.5666751897039397, kd: 0.060222437898354936}
      stance_ankle: {kp: 34.32952216014058, kd: 0.4209525918389369}
      swing_ankle: {kp: 6.701979089181217, kd: 0.39415925796911067}
      hip_adduction: {kp: 15.647386279118413, kd: 1.1045019823836713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10802083386192719, phi_a_st: 0.054720409000806186, dphi_b: -0.19818133555995907, dphi_k_st: 0.1411775280139552, dphi_k_sw: 0.06933559754280885, dphi_a_st: 0.03521499480613949, bias: -0.30331742009216456}
      inter_leg: {phi_t_st: 0.1773050639933533, phi_il: -0.09700780972757418, phi_k_st: 0.05247033772222758, phi_k_sw: -0.10113598310405174, phi_a_st: 0.1636089088365662, dphi_il: -0.4213554156429913, bias: 0.7978848820714829}
      stance_knee: {phi_k_st: -0.030917892233410408, dphi_k_st: -0.02905431747409409, bias: 0.05867665333864079}
      swing_knee: {phi_k_sw: 0.11306515402727323, dphi_k_sw: -0.005349681541400899, bias: -0.24383341441384626}
      stance_ankle: {phi_b: 0.08222711703668238, phi_k_st: -0.01835372445297272, phi_a_st: 0.1543667661595102, phi_a_sw: 0.16675846689964602, dphi_t_st: 0.053999644250581125, dphi_il: 0.08888038185407625, dphi_k_st: -0.10303567252476949, dphi_a_st: 0.02058567171357708, dphi_a_sw: 0.029746931451412204, bias: -0.4114910695076119}
      swing_ankle: {phi_a_sw: 0.033088146865642355, dphi_a_sw: 0.19115524059280442, bias: 0.03112235754565202}
      hip_adduction: {phi_a_st: 0.05986585139203878, dphi_a_st: 0.04937228361352981, phi_roll: 0.0638791852853969, phi_yaw: -0.08992817048807313, phi_add: 0.15397697057540607, dphi_roll: 0.40835612892015094, dphi_yaw: 0.08230955984520354, dphi_add: 0.02547801276899131, bias: 0.17583614738265477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9498090842535318, inter_leg: 1.0618489919481358, stance_knee: 1.0163027033872367, swing_knee: 1.0428293405648819, stance_ankle: 0.9736804211337506, swing_ankle: 0.9329701961381551, hip_adduction: 1.0477601881260246}
    pd_gains:
      upper_body: {kp: 36.747432064714275, kd: 1.130406526831664}
      inter_leg: {kp: 28.13010988759232, kd: 0.24912333765081812}
      stance_knee: {kp: 39.59915593606787, kd: 1.0907632233676816}
      swing_knee: {kp: 2.5765749111292995, kd: 0.050044130886812505}
      stance_ankle: {kp: 34.30636786269256, kd: 0.4271682860666396}
      swing_ankle: {kp: 6.683234531680342, kd: 0.42603813772285065}
      hip_adduction: {kp: 15.57306920397378, kd: 1.1551339400416154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09286339852515099, phi_a_st: 0.06612647802777107, dphi_b: -0.19792907190614895, dphi_k_st: 0.1560449593371692, dphi_k_sw: 0.08544081667065502, dphi_a_st: 0.027604922566875346, bias: -0.2818546835003625}
      inter_leg: {phi_t_st: 0.1924027620539592, phi_il: -0.08517560661095547, phi_k_st: 0.03931800217822819, phi_k_sw: -0.11234671857342217, phi_a_st: 0.1353262873435016, dphi_il: -0.430778443731849, bias: 0.8260089894574223}
      stance_knee: {phi_k_st: -0.04039196800380845, dphi_k_st: 0.003286592720052978, bias: 0.04895975886739436}
      swing_knee: {phi_k_sw: 0.12859847447475978, dphi_k_sw: -0.013671817855506174, bias: -0.25071696136653887}
      stance_ankle: {phi_b: 0.09281868515675747, phi_k_st: 0.0035291894014487426, phi_a_st: 0.17994139051567765, phi_a_sw: 0.13959961873754217, dphi_t_st: 0.052846394952434185, dphi_il: 0.09139467132559059, dphi_k_st: -0.08422444303090358, dphi_a_st: 0.028718249681431534, dphi_a_sw: 0.026859887949262976, bias: -0.40703732210431115}
      swing_ankle: {phi_a_sw: 0.02346209800859247, dphi_a_sw: 0.1592564985971854, bias: 0.04148099708941349}
      hip_adduction: {phi_a_st: 0.07128512938894732, dphi_a_st: 0.03675476174783355, phi_roll: 0.0527125435718614, phi_yaw: -0.07206635514868427, phi_add: 0.15077939726502884, dphi_roll: 0.4078025103952278, dphi_yaw: 0.11747817896745333, dphi_add: -0.006785593156954959, bias: 0.15200441187084482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9477694943100674, inter_leg: 1.0714962621846036, stance_knee: 1.0093512541053362, swing_knee: 1.0750251026431903, stance_ankle: 0.960065711449619, swing_ankle: 0.9166828545284003, hip_adduction: 1.0451172649117535}
    pd_gains:
      upper_body: {kp: 36.77760728398825, kd: 1.1140453528814693}
      inter_leg: {kp: 28.177491188328055, kd: 0.2500110832951152}
      stance_knee: {kp: 39.61809788944017, kd: 1.091178000997805}
      swing_knee: {kp: 2.5691824707472852, kd: 0.04487997611344726}
      stance_ankle: {kp: 34.329155385361496, kd: 0.41372582757076276}
      swing_ankle: {kp: 6.621035912185212, kd: 0.3872022582993241}
      hip_adduction: {kp: 15.651737788186564, kd: 1.1499732660876967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11607544497738281, phi_a_st: 0.06706540552610975, dphi_b: -0.15416130266168127, dphi_k_st: 0.1650390282374684, dphi_k_sw: 0.09437890570771443, dphi_a_st: 0.03432265875667301, bias: -0.29766611690026273}
      inter_leg: {phi_t_st: 0.17974797051561126, phi_il: -0.08600621362405521, phi_k_st: 0.03430573941216642, phi_k_sw: -0.0839917069637603, phi_a_st: 0.12622902129509525, dphi_il: -0.43469465410137126, bias: 0.7910987255426629}
      stance_knee: {phi_k_st: -0.057941026847434615, dphi_k_st: -0.025524359590174826, bias: 0.04719428965754879}
      swing_knee: {phi_k_sw: 0.11638466932065915, dphi_k_sw: -0.0011754444286291047, bias: -0.17742138589088133}
      stance_ankle: {phi_b: 0.06789478117794256, phi_k_st: -0.02934699312743559, phi_a_st: 0.14620172704813975, phi_a_sw: 0.14895451201159446, dphi_t_st: 0.039964645473165444, dphi_il: 0.09585793156591448, dphi_k_st: -0.13398115999342555, dphi_a_st: 0.013830657262260264, dphi_a_sw: 0.03190249058148916, bias: -0.39785064001997317}
      swing_ankle: {phi_a_sw: 0.02487316013848779, dphi_a_sw: 0.19444955772326422, bias: 0.028550526896198372}
      hip_adduction: {phi_a_st: 0.04492104802497854, dphi_a_st: 0.07484933246986196, phi_roll: 0.05746874183762224, phi_yaw: -0.07676739937674583, phi_add: 0.1567072386476712, dphi_roll: 0.3602145285174124, dphi_yaw: 0.0728042733157428, dphi_add: -0.03999896463582305, bias: 0.16915795081941082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9739657008387266, inter_leg: 1.0865135122899332, stance_knee: 1.0284730611279995, swing_knee: 1.0535929344113835, stance_ankle: 0.9799245731927747, swing_ankle: 0.9087578313108418, hip_adduction: 1.0689732418344657}
    pd_gains:
      upper_body: {kp: 36.71860789466456, kd: 1.1100927901084463}
      inter_leg: {kp: 28.115855934278247, kd: 0.26013362268472245}
      stance_knee: {kp: 39.60160784067692, kd: 1.1080670836252227}
      swing_knee: {kp: 2.5659645513643365, kd: 0.05823496617645204}
      stance_ankle: {kp: 34.318548630999125, kd: 0.41714513288897626}
      swing_ankle: {kp: 6.631548941147214, kd: 0.41088897702758037}
      hip_adduction: {kp: 15.57248409417045, kd: 1.1309027147710122}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08848518967999573, phi_a_st: 0.051829562266030714, dphi_b: -0.2015960167148231, dphi_k_st: 0.14596687757444488, dphi_k_sw: 0.08134951148457752, dphi_a_st: 0.059844019737145086, bias: -0.29315656874585083}
      inter_leg: {phi_t_st: 0.2094433047454362, phi_il: -0.09197957369873813, phi_k_st: 0.050524323665402784, phi_k_sw: -0.11085625627820818, phi_a_st: 0.15303591155439847, dphi_il: -0.3956052477415728, bias: 0.8091073349155988}
      stance_knee: {phi_k_st: -0.040437830163007726, dphi_k_st: -0.03634595428806721, bias: 0.05684880717471003}
      swing_knee: {phi_k_sw: 0.10447440699604231, dphi_k_sw: 0.016036269753103214, bias: -0.19370288506928718}
      stance_ankle: {phi_b: 0.0884617756846146, phi_k_st: -0.007918165739438198, phi_a_st: 0.15347167399202838, phi_a_sw: 0.16252480141854533, dphi_t_st: 0.060369522943386864, dphi_il: 0.09334021189555117, dphi_k_st: -0.10831615682897586, dphi_a_st: 0.02312245495004903, dphi_a_sw: 0.029356251137489776, bias: -0.40277987010959665}
      swing_ankle: {phi_a_sw: 0.0305705274753866, dphi_a_sw: 0.1951908897531617, bias: 0.029313444166444973}
      hip_adduction: {phi_a_st: 0.016374367519731335, dphi_a_st: 0.05110035517982983, phi_roll: 0.04707034228668659, phi_yaw: -0.08273392508574116, phi_add: 0.15891585687182885, dphi_roll: 0.4139242096505981, dphi_yaw: 0.08118082404072528, dphi_add: -0.010246567789774208, bias: 0.16298682844987675}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450274517455566, inter_leg: 1.0157208752924456, stance_knee: 1.0367394354992991, swing_knee: 1.0740413379173184, stance_ankle: 0.9937259312347987, swing_ankle: 0.9446432874058369, hip_adduction: 1.0162293327793293}
    pd_gains:
      upper_body: {kp: 36.77054301632888, kd: 1.1154596343065464}
      inter_leg: {kp: 28.117872088068452, kd: 0.25705497405212946}
      stance_knee: {kp: 39.62662593712996, kd: 1.0935414780535324}
      swing_knee: {kp: 2.5891375262713288, kd: 0.053861371324285395}
      stance_ankle: {kp: 34.30428873125837, kd: 0.44611341606134136}
      swing_ankle: {kp: 6.599622772493222, kd: 0.42572564729233253}
      hip_adduction: {kp: 15.567455912758314, kd: 1.1569847682900374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10734089656448258, phi_a_st: 0.06581722862057908, dphi_b: -0.17216345687382067, dphi_k_st: 0.1680055287943759, dphi_k_sw: 0.06188249956927548, dphi_a_st: -0.0039455608942268105, bias: -0.290082231936248}
      inter_leg: {phi_t_st: 0.1807404815764318, phi_il: -0.08691664821442267, phi_k_st: 0.03603120545659743, phi_k_sw: -0.13535557315658434, phi_a_st: 0.11406509459770864, dphi_il: -0.4339892537252654, bias: 0.7998325900917629}
      stance_knee: {phi_k_st: -0.06855546355216831, dphi_k_st: 0.05340862787130553, bias: 0.0466110013486043}
      swing_knee: {phi_k_sw: 0.1781441812236195, dphi_k_sw: 0.03536285848471273, bias: -0.17623165312630035}
      stance_ankle: {phi_b: 0.08403567371268271, phi_k_st: -0.0015086843372047118, phi_a_st: 0.1813311824798199, phi_a_sw: 0.12492575607459827, dphi_t_st: 0.0737044302481659, dphi_il: 0.10087376580196748, dphi_k_st: -0.09382446225445686, dphi_a_st: 0.02593694584689031, dphi_a_sw: 0.04744899349399878, bias: -0.41818962103339247}
      swing_ankle: {phi_a_sw: 0.022549493951270864, dphi_a_sw: 0.16013435281522065, bias: 0.033827452946607786}
      hip_adduction: {phi_a_st: 0.06436838030643276, dphi_a_st: 0.017980634295320666, phi_roll: 0.0689686008252497, phi_yaw: -0.06427362148978882, phi_add: 0.16075444785774246, dphi_roll: 0.3409735701818072, dphi_yaw: 0.06273165263323863, dphi_add: -0.0007795575878243031, bias: 0.17632178368480259}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9503324749004483, inter_leg: 1.0754763594081906, stance_knee: 1.0189204458024554, swing_knee: 1.0693883636894952, stance_ankle: 0.990037423548371, swing_ankle: 0.9062745446861066, hip_adduction: 1.0183884568847854}
    pd_gains:
      upper_body: {kp: 36.733902725592806, kd: 1.1154749902631644}
      inter_leg: {kp: 28.120210281001665, kd: 0.2477473184133272}
      stance_knee: {kp: 39.64775786161258, kd: 1.0839854499602866}
      swing_knee: {kp: 2.6275154152565614, kd: 0.04400842031024362}
      stance_ankle: {kp: 34.337197519353374, kd: 0.43514625811100366}
      swing_ankle: {kp: 6.606998059315579, kd: 0.3843516880953048}
      hip_adduction: {kp: 15.626708081544244, kd: 1.1653179554087616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11222278145270531, phi_a_st: 0.0608769265358376, dphi_b: -0.1648993016486639, dphi_k_st: 0.15446969504127936, dphi_k_sw: 0.062011507191900316, dphi_a_st: -0.005178328262054883, bias: -0.2878995071887565}
      inter_leg: {phi_t_st: 0.1929468891296372, phi_il: -0.08214876186329463, phi_k_st: 0.028152737083091895, phi_k_sw: -0.13008456955187736, phi_a_st: 0.0958227165471847, dphi_il: -0.4380942030399579, bias: 0.7982399665174642}
      stance_knee: {phi_k_st: -0.058734364918187426, dphi_k_st: 0.03481310713740587, bias: 0.044489351678728854}
      swing_knee: {phi_k_sw: 0.17836193986197466, dphi_k_sw: 0.03244315201771256, bias: -0.2255436144971233}
      stance_ankle: {phi_b: 0.08700246108827955, phi_k_st: 1.8712697923504301e-06, phi_a_st: 0.16360901526649957, phi_a_sw: 0.1502385258769758, dphi_t_st: 0.07227664750717375, dphi_il: 0.10069932779174423, dphi_k_st: -0.09549722789680787, dphi_a_st: 0.03074625106028121, dphi_a_sw: 0.04232542400251681, bias: -0.4254552537925795}
      swing_ankle: {phi_a_sw: 0.022751006475699078, dphi_a_sw: 0.14692478992539917, bias: 0.03490183724379152}
      hip_adduction: {phi_a_st: 0.03849913946761132, dphi_a_st: 0.01790478481662421, phi_roll: 0.08455286638148332, phi_yaw: -0.08362771996443101, phi_add: 0.16923858846933926, dphi_roll: 0.32100813685341634, dphi_yaw: 0.0810733875437396, dphi_add: -0.016663773137671145, bias: 0.17969022412642954}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9632940359898797, inter_leg: 1.072843260434374, stance_knee: 0.9835116550573514, swing_knee: 1.047445892865412, stance_ankle: 0.9604178253532414, swing_ankle: 0.8828324891425904, hip_adduction: 1.0199177212401178}
    pd_gains:
      upper_body: {kp: 36.742796944838645, kd: 1.1185464788462358}
      inter_leg: {kp: 28.14204751435707, kd: 0.25294321573540957}
      stance_knee: {kp: 39.63650466405085, kd: 1.0949154511647827}
      swing_knee: {kp: 2.625111999609377, kd: 0.03728957220413095}
      stance_ankle: {kp: 34.305636369138895, kd: 0.4240932886404244}
      swing_ankle: {kp: 6.610166103137294, kd: 0.3870550034505273}
      hip_adduction: {kp: 15.66069822816942, kd: 1.1593919126165515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09938355005508888, phi_a_st: 0.06906580930138174, dphi_b: -0.15500666977664956, dphi_k_st: 0.17682044343378897, dphi_k_sw: 0.06350249602052883, dphi_a_st: 0.04302407294194312, bias: -0.24548729925572557}
      inter_leg: {phi_t_st: 0.2066893895086716, phi_il: -0.08560251975082919, phi_k_st: 0.05630959840424503, phi_k_sw: -0.1297763594874672, phi_a_st: 0.13769781198300515, dphi_il: -0.39171586775255224, bias: 0.809703243347834}
      stance_knee: {phi_k_st: -0.04599086613939274, dphi_k_st: -0.03070943228609717, bias: 0.037593096771559684}
      swing_knee: {phi_k_sw: 0.16919908542829698, dphi_k_sw: 0.04449405352716572, bias: -0.16803651933472277}
      stance_ankle: {phi_b: 0.09646022494124586, phi_k_st: 0.013303089864332991, phi_a_st: 0.1636389324271741, phi_a_sw: 0.1446200900196184, dphi_t_st: 0.0583195987228763, dphi_il: 0.09845564187310467, dphi_k_st: -0.08337984103310724, dphi_a_st: 0.03232319237147903, dphi_a_sw: 0.040748077240380966, bias: -0.4080356485253518}
      swing_ankle: {phi_a_sw: 0.030797295338781012, dphi_a_sw: 0.16727998391209217, bias: 0.03001828831712067}
      hip_adduction: {phi_a_st: 0.06681885940393123, dphi_a_st: 0.05961102730274525, phi_roll: 0.06611533344548977, phi_yaw: -0.08321491228627448, phi_add: 0.16460566875028113, dphi_roll: 0.3882232192462895, dphi_yaw: 0.07734925337566884, dphi_add: -0.008687949681984265, bias: 0.1777275047388881}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9431352529437474, inter_leg: 1.083911785996748, stance_knee: 1.0445328536441574, swing_knee: 1.0854028299953646, stance_ankle: 0.9732884962150673, swing_ankle: 0.8785483662943355, hip_adduction: 1.040485597248516}
    pd_gains:
      upper_body: {kp: 36.775783438980135, kd: 1.104321935487624}
      inter_leg: {kp: 28.156001703042076, kd: 0.2538405760325323}
      stance_knee: {kp: 39.61622664974664, kd: 1.0884538654689717}
      swing_knee: {kp: 2.6219162292127733, kd: 0.05698692709261717}
      stance_ankle: {kp: 34.331659762448034, kd: 0.42230180848239673}
      swing_ankle: {kp: 6.624006321112711, kd: 0.37866904449932537}
      hip_adduction: {kp: 15.613131482431742, kd: 1.0804353899289125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09870525540710917, phi_a_st: 0.07170970650861928, dphi_b: -0.16962551035687193, dphi_k_st: 0.16359327246797922, dphi_k_sw: 0.09076664339772741, dphi_a_st: -0.012071956643524447, bias: -0.29963942482591455}
      inter_leg: {phi_t_st: 0.17968934890373528, phi_il: -0.09540446197486149, phi_k_st: 0.07298671450272616, phi_k_sw: -0.09003926046269475, phi_a_st: 0.11898972362334084, dphi_il: -0.4333736352847319, bias: 0.8056462282826503}
      stance_knee: {phi_k_st: -0.055581822669705176, dphi_k_st: -0.02611034536417287, bias: 0.04294306768679112}
      swing_knee: {phi_k_sw: 0.13199119859742148, dphi_k_sw: 0.05040582561430253, bias: -0.17591110710922736}
      stance_ankle: {phi_b: 0.09440695303055276, phi_k_st: -0.021456450496755056, phi_a_st: 0.14070583832153172, phi_a_sw: 0.14271404073146302, dphi_t_st: 0.04768888250940418, dphi_il: 0.11025807927512912, dphi_k_st: -0.06627173205169194, dphi_a_st: 0.022782443058394893, dphi_a_sw: 0.005102614552427774, bias: -0.394697438771453}
      swing_ankle: {phi_a_sw: 0.0314035257601429, dphi_a_sw: 0.17631097532250517, bias: 0.02415235007978619}
      hip_adduction: {phi_a_st: 0.04914061856452521, dphi_a_st: 0.06271521855317375, phi_roll: 0.05943646087454318, phi_yaw: -0.07232675791185764, phi_add: 0.17197952042072587, dphi_roll: 0.3954004739127863, dphi_yaw: 0.07146041935059579, dphi_add: -0.012811674889281591, bias: 0.1699440702759538}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9564618884725261, inter_leg: 1.0484197282521008, stance_knee: 1.0213761063425157, swing_knee: 1.0434762111988192, stance_ankle: 0.976341725801339, swing_ankle: 0.8869046543796956, hip_adduction: 1.0417595547908418}
    pd_gains:
      upper_body: {kp: 36.76845016777924, kd: 1.0738677111016202}
      inter_leg: {kp: 28.15791218504048, kd: 0.22766125450427405}
      stance_knee: {kp: 39.6202647257507, kd: 1.0886477845726352}
      swing_knee: {kp: 2.6310311919150773, kd: 0.07760040149534508}
      stance_ankle: {kp: 34.31595910401843, kd: 0.3998196072815063}
      swing_ankle: {kp: 6.626567905739527, kd: 0.3498021671008691}
      hip_adduction: {kp: 15.60768697078142, kd: 1.1805927579700077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12152239785723654, phi_a_st: 0.06634693883998687, dphi_b: -0.14854712868641395, dphi_k_st: 0.14695549060663593, dphi_k_sw: 0.08384789330720778, dphi_a_st: 0.021521356911684306, bias: -0.24032743854730776}
      inter_leg: {phi_t_st: 0.19681405247458478, phi_il: -0.08028790484612926, phi_k_st: 0.07133788350437988, phi_k_sw: -0.10945803237502673, phi_a_st: 0.14767936827478703, dphi_il: -0.43507253446017374, bias: 0.8085141847948089}
      stance_knee: {phi_k_st: -0.03912712983687247, dphi_k_st: -0.0001386875695526344, bias: 0.06053484653691709}
      swing_knee: {phi_k_sw: 0.1247457655909729, dphi_k_sw: 0.057108675431808004, bias: -0.23349186171657754}
      stance_ankle: {phi_b: 0.10526718110127084, phi_k_st: 0.010818835616764236, phi_a_st: 0.1570704236666219, phi_a_sw: 0.15175946943447507, dphi_t_st: 0.059662321029814946, dphi_il: 0.09827466884279397, dphi_k_st: -0.08222057340071647, dphi_a_st: 0.023216131308758936, dphi_a_sw: 0.02139464331453949, bias: -0.4041536388154019}
      swing_ankle: {phi_a_sw: 0.08918410240842972, dphi_a_sw: 0.15431898201725017, bias: 0.040745316312222904}
      hip_adduction: {phi_a_st: 0.06084288179708214, dphi_a_st: 0.0451598385573549, phi_roll: 0.059059430396050876, phi_yaw: -0.06626449765068879, phi_add: 0.14042312680475147, dphi_roll: 0.4118528534484662, dphi_yaw: 0.06500552277534061, dphi_add: -0.01942989932264606, bias: 0.1589274418023381}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397117655652072, inter_leg: 1.0667941704011699, stance_knee: 0.9998551950789512, swing_knee: 1.0820688914198744, stance_ankle: 0.9566426471333142, swing_ankle: 0.9511233647698559, hip_adduction: 1.0206461174980266}
    pd_gains:
      upper_body: {kp: 36.745152845023824, kd: 1.079494041581778}
      inter_leg: {kp: 28.16122510449768, kd: 0.2715662933549675}
      stance_knee: {kp: 39.58487269360368, kd: 1.0858538398573256}
      swing_knee: {kp: 2.616822378562116, kd: 0.048556267364890916}
      stance_ankle: {kp: 34.33190322533552, kd: 0.41220320996152876}
      swing_ankle: {kp: 6.606187728408236, kd: 0.3937657827385913}
      hip_adduction: {kp: 15.5724279278291, kd: 1.1732915025146626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11298225831839405, phi_a_st: 0.06351337652972024, dphi_b: -0.16593129170857876, dphi_k_st: 0.14483463555839582, dphi_k_sw: 0.08229158670472757, dphi_a_st: 0.03497501731660974, bias: -0.24875453134310083}
      inter_leg: {phi_t_st: 0.1992353097347508, phi_il: -0.08381920196654666, phi_k_st: 0.0558217302819664, phi_k_sw: -0.11789987295978813, phi_a_st: 0.12302088203637639, dphi_il: -0.3681048050904471, bias: 0.8277712794017403}
      stance_knee: {phi_k_st: -0.05109684625113498, dphi_k_st: -0.022233919061155245, bias: 0.05466635097479615}
      swing_knee: {phi_k_sw: 0.17417449194323603, dphi_k_sw: 0.020872786336847783, bias: -0.18934277218576828}
      stance_ankle: {phi_b: 0.1057557521336561, phi_k_st: 0.0052111560222218335, phi_a_st: 0.16487457658162732, phi_a_sw: 0.14858191087820571, dphi_t_st: 0.08443177926713002, dphi_il: 0.09852716369990841, dphi_k_st: -0.08995500590063694, dphi_a_st: 0.0327447380355875, dphi_a_sw: 0.03126331869758872, bias: -0.40901866648214524}
      swing_ankle: {phi_a_sw: 0.0612800690683282, dphi_a_sw: 0.14999545506803705, bias: 0.012435300568996445}
      hip_adduction: {phi_a_st: 0.039958191057881814, dphi_a_st: 0.03937052590567929, phi_roll: 0.04586499153947478, phi_yaw: -0.07071571168026157, phi_add: 0.16263637039649997, dphi_roll: 0.3542684765137429, dphi_yaw: 0.056109053765351906, dphi_add: 0.002923608840063527, bias: 0.17538851487645726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9481048766782185, inter_leg: 1.0705336977113538, stance_knee: 0.9954389005517656, swing_knee: 1.045097226050343, stance_ankle: 0.9739133080345315, swing_ankle: 0.8737969174711593, hip_adduction: 1.0249003554955678}
    pd_gains:
      upper_body: {kp: 36.757381687319075, kd: 1.1297866987871323}
      inter_leg: {kp: 28.141967400406283, kd: 0.27911487111708116}
      stance_knee: {kp: 39.625101032344794, kd: 1.1124515762357896}
      swing_knee: {kp: 2.628382946716078, kd: 0.04972583754858079}
      stance_ankle: {kp: 34.32026218528965, kd: 0.4262619914605119}
      swing_ankle: {kp: 6.61002739404049, kd: 0.38507793031519333}
      hip_adduction: {kp: 15.568430327257746, kd: 1.165016668239865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1337269294185651, phi_a_st: 0.0729160822923096, dphi_b: -0.16048221026348136, dphi_k_st: 0.1606212108578359, dphi_k_sw: 0.05502386365940567, dphi_a_st: -0.019124402777270563, bias: -0.2470514921124754}
      inter_leg: {phi_t_st: 0.20407494848747074, phi_il: -0.08973824167423837, phi_k_st: 0.06782779413186885, phi_k_sw: -0.1466945689080778, phi_a_st: 0.1308389533511367, dphi_il: -0.43046095592813066, bias: 0.8102834217451308}
      stance_knee: {phi_k_st: -0.044696588194021246, dphi_k_st: -0.03735692339132167, bias: 0.04719395677643433}
      swing_knee: {phi_k_sw: 0.16200281269739347, dphi_k_sw: 0.04460752131295888, bias: -0.19158373167964537}
      stance_ankle: {phi_b: 0.09136719947015401, phi_k_st: 0.003195930254907992, phi_a_st: 0.1503606637688702, phi_a_sw: 0.14535989600330856, dphi_t_st: 0.059626654674499326, dphi_il: 0.09641062912286727, dphi_k_st: -0.09724418927856113, dphi_a_st: 0.03364587498497665, dphi_a_sw: 0.04418892967210571, bias: -0.40788714879505183}
      swing_ankle: {phi_a_sw: 0.052330588117379215, dphi_a_sw: 0.1788373899026198, bias: 0.031505781832839246}
      hip_adduction: {phi_a_st: 0.0614440896276454, dphi_a_st: 0.02403772639935197, phi_roll: 0.05531639855133738, phi_yaw: -0.07656115812085551, phi_add: 0.18122512002887095, dphi_roll: 0.38987881538332936, dphi_yaw: 0.06072406259364703, dphi_add: -0.031146736103719194, bias: 0.1661203082567652}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712115862807033, inter_leg: 1.0218876001474035, stance_knee: 1.0247203463135683, swing_knee: 1.0446947507977398, stance_ankle: 0.9610178900392248, swing_ankle: 0.9352465424207697, hip_adduction: 1.0271755168002088}
    pd_gains:
      upper_body: {kp: 36.73975028230975, kd: 1.1193006849762117}
      inter_leg: {kp: 28.167266928762867, kd: 0.26410156481541586}
      stance_knee: {kp: 39.62595728319367, kd: 1.1145977769039952}
      swing_knee: {kp: 2.623208191691486, kd: 0.05118266916570819}
      stance_ankle: {kp: 34.317881404294994, kd: 0.4503223128168664}
      swing_ankle: {kp: 6.614319361387888, kd: 0.39127208487018833}
      hip_adduction: {kp: 15.575301202172062, kd: 1.1791989631787085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09843645989655889, phi_a_st: 0.06833250408088017, dphi_b: -0.15942311535228668, dphi_k_st: 0.17852851597903935, dphi_k_sw: 0.06416117883190567, dphi_a_st: 0.019730543225385692, bias: -0.26837316832934266}
      inter_leg: {phi_t_st: 0.21443619531934607, phi_il: -0.08848325456844668, phi_k_st: 0.03230623505801058, phi_k_sw: -0.12421358314085032, phi_a_st: 0.14364564393134838, dphi_il: -0.38452653382191926, bias: 0.812705762897055}
      stance_knee: {phi_k_st: -0.046320848562392485, dphi_k_st: -0.029386523025326874, bias: 0.03414080360980116}
      swing_knee: {phi_k_sw: 0.1464847029964049, dphi_k_sw: 0.012264001193502896, bias: -0.18632505001706928}
      stance_ankle: {phi_b: 0.08265603210440228, phi_k_st: 0.010155943937135464, phi_a_st: 0.15919707390486174, phi_a_sw: 0.1430474740141102, dphi_t_st: 0.05106320943572228, dphi_il: 0.09740877855263057, dphi_k_st: -0.09799371649284479, dphi_a_st: 0.036036755072914, dphi_a_sw: 0.02949262271525143, bias: -0.40760463050879187}
      swing_ankle: {phi_a_sw: 0.03204678221865728, dphi_a_sw: 0.15129662114193076, bias: 0.034752969315539464}
      hip_adduction: {phi_a_st: 0.07514505489185072, dphi_a_st: 0.037289889975206436, phi_roll: 0.05306882282185097, phi_yaw: -0.07680878037976478, phi_add: 0.16338827706648712, dphi_roll: 0.3531803021017649, dphi_yaw: 0.06485155999651099, dphi_add: 0.00026027435464495447, bias: 0.17959658492720235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9688174820630516, inter_leg: 1.065028294569242, stance_knee: 1.0132851600106791, swing_knee: 1.060777215222324, stance_ankle: 1.0224242548599303, swing_ankle: 0.9325324308879616, hip_adduction: 1.0273173519143481}
    pd_gains:
      upper_body: {kp: 36.736140197691185, kd: 1.0850700086040317}
      inter_leg: {kp: 28.16130423855896, kd: 0.2625783667693736}
      stance_knee: {kp: 39.61880765646648, kd: 1.0904811542784376}
      swing_knee: {kp: 2.6214230857632, kd: 0.048798155030486005}
      stance_ankle: {kp: 34.33703890616325, kd: 0.41424320523059144}
      swing_ankle: {kp: 6.611039170277436, kd: 0.3976362141180576}
      hip_adduction: {kp: 15.664271142461732, kd: 1.1405068003836587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1310723084967572, phi_a_st: 0.07169256469918245, dphi_b: -0.17205688108978745, dphi_k_st: 0.14089058927830317, dphi_k_sw: 0.07577542300139216, dphi_a_st: 0.017402670956145404, bias: -0.2695972112306112}
      inter_leg: {phi_t_st: 0.22248298994101318, phi_il: -0.09092791374738998, phi_k_st: 0.058368423973900234, phi_k_sw: -0.12172523041195352, phi_a_st: 0.12078554516451534, dphi_il: -0.3833186566863551, bias: 0.823833905776127}
      stance_knee: {phi_k_st: -0.04855586223006808, dphi_k_st: -0.03213479640112963, bias: 0.026464365802890154}
      swing_knee: {phi_k_sw: 0.13021489277097403, dphi_k_sw: 0.01846826119244474, bias: -0.18836141076435606}
      stance_ankle: {phi_b: 0.11399665380483186, phi_k_st: -0.012802514822480265, phi_a_st: 0.1609707261623084, phi_a_sw: 0.14152482714046014, dphi_t_st: 0.03940798237214683, dphi_il: 0.09760276148806249, dphi_k_st: -0.10438844606290713, dphi_a_st: 0.03756589171153673, dphi_a_sw: 0.022315738831153772, bias: -0.403521523554884}
      swing_ankle: {phi_a_sw: 0.059200856229088474, dphi_a_sw: 0.15322226913809764, bias: 0.024022464754255603}
      hip_adduction: {phi_a_st: 0.033377699346941105, dphi_a_st: 0.043244311095976797, phi_roll: 0.05125811478823117, phi_yaw: -0.07531697624254495, phi_add: 0.16567447053138326, dphi_roll: 0.3473310699149589, dphi_yaw: 0.05275024519402898, dphi_add: 0.00957394843912382, bias: 0.1685821509479053}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355967885642553, inter_leg: 1.043655234711586, stance_knee: 0.9919748930786852, swing_knee: 1.0979770652804959, stance_ankle: 0.9788236256089147, swing_ankle: 0.8908266140297114, hip_adduction: 1.0372003212246954}
    pd_gains:
      upper_body: {kp: 36.776405357085686, kd: 1.1201635701572932}
      inter_leg: {kp: 28.161864148801964, kd: 0.24525114007475582}
      stance_knee: {kp: 39.62417470336426, kd: 1.122278732538801}
      swing_knee: {kp: 2.5901241909947554, kd: 0.04458585355577402}
      stance_ankle: {kp: 34.31947804274163, kd: 0.4332718669776621}
      swing_ankle: {kp: 6.600281486518974, kd: 0.392048762777496}
      hip_adduction: {kp: 15.609063428464287, kd: 1.1117914855678919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09542623830880398, phi_a_st: 0.05965354519588192, dphi_b: -0.1911765359474325, dphi_k_st: 0.16227402376503014, dphi_k_sw: 0.07845958001145534, dphi_a_st: 0.03785653448620983, bias: -0.3038979719985566}
      inter_leg: {phi_t_st: 0.21161613526934442, phi_il: -0.09392196457747341, phi_k_st: 0.06106117294824, phi_k_sw: -0.12444907816930091, phi_a_st: 0.16998870575731448, dphi_il: -0.42523069952156073, bias: 0.8096393841363849}
      stance_knee: {phi_k_st: -0.032718952836995246, dphi_k_st: -0.030186157882406747, bias: 0.05354382401998263}
      swing_knee: {phi_k_sw: 0.11631383090889953, dphi_k_sw: 0.05213612223848264, bias: -0.16269342597844197}
      stance_ankle: {phi_b: 0.08953479363187132, phi_k_st: -0.018961742933107296, phi_a_st: 0.14993147514384197, phi_a_sw: 0.1654407902878657, dphi_t_st: 0.050000590367596166, dphi_il: 0.10675175610083407, dphi_k_st: -0.11071240715795107, dphi_a_st: 0.028438924402967154, dphi_a_sw: 0.004905411191300327, bias: -0.4027158327886763}
      swing_ankle: {phi_a_sw: 0.09246495410058313, dphi_a_sw: 0.17862818137941133, bias: 0.018309513755959364}
      hip_adduction: {phi_a_st: 0.06576111882001298, dphi_a_st: 0.014210071947932673, phi_roll: 0.08729997502892121, phi_yaw: -0.06737577679724051, phi_add: 0.1666944133532995, dphi_roll: 0.406101235907926, dphi_yaw: 0.08036546505562879, dphi_add: -0.03169656992334983, bias: 0.16339473689555026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.967624050590249, inter_leg: 1.0736201320855387, stance_knee: 1.01002491105502, swing_knee: 1.0570292474923675, stance_ankle: 1.0146075243332997, swing_ankle: 0.9426402617567007, hip_adduction: 1.0356801176587476}
    pd_gains:
      upper_body: {kp: 36.73528606047366, kd: 1.0787518928054025}
      inter_leg: {kp: 28.164240670251218, kd: 0.26677039595215907}
      stance_knee: {kp: 39.62671670714167, kd: 1.0824942919505463}
      swing_knee: {kp: 2.6210644487011687, kd: 0.04187877464725977}
      stance_ankle: {kp: 34.334725760026316, kd: 0.41655258693169195}
      swing_ankle: {kp: 6.618736399320461, kd: 0.3939402457174432}
      hip_adduction: {kp: 15.648999144882344, kd: 1.1364241718254222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14565616188077962, phi_a_st: 0.07536933153591203, dphi_b: -0.1542526084600984, dphi_k_st: 0.14622956147827726, dphi_k_sw: 0.08019967556468229, dphi_a_st: 0.01903969729081434, bias: -0.27040956639815344}
      inter_leg: {phi_t_st: 0.22149229830355413, phi_il: -0.09698182225626717, phi_k_st: 0.0589994835335235, phi_k_sw: -0.12222704050354201, phi_a_st: 0.12628614122165224, dphi_il: -0.3925783312635217, bias: 0.8184041432812638}
      stance_knee: {phi_k_st: -0.04974665042081061, dphi_k_st: -0.029720619943357555, bias: 0.034139718272557205}
      swing_knee: {phi_k_sw: 0.12057760335898343, dphi_k_sw: 0.01784311638937934, bias: -0.18369054225625941}
      stance_ankle: {phi_b: 0.1042349325520997, phi_k_st: -0.003413637596670845, phi_a_st: 0.16559086341888726, phi_a_sw: 0.14526872883660097, dphi_t_st: 0.05426914062497606, dphi_il: 0.09444523091182676, dphi_k_st: -0.09893707794610081, dphi_a_st: 0.04006086058794908, dphi_a_sw: 0.025419215039237653, bias: -0.3979772965681454}
      swing_ankle: {phi_a_sw: 0.053882164266359105, dphi_a_sw: 0.15138350585146348, bias: 0.03283360236040292}
      hip_adduction: {phi_a_st: 0.037625215995996546, dphi_a_st: 0.041972183694939796, phi_roll: 0.05449123712170973, phi_yaw: -0.06271098334707115, phi_add: 0.16892658248801207, dphi_roll: 0.36155802754507704, dphi_yaw: 0.05565478926927555, dphi_add: 0.005374233790447558, bias: 0.17616714308926468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9441802463055403, inter_leg: 1.0436146382532776, stance_knee: 1.0247137546548253, swing_knee: 1.0425401986415386, stance_ankle: 0.9586070473726528, swing_ankle: 0.9131346527030132, hip_adduction: 1.044473188199298}
    pd_gains:
      upper_body: {kp: 36.70722750398652, kd: 1.1156363068837747}
      inter_leg: {kp: 28.161530865600884, kd: 0.27525162969523737}
      stance_knee: {kp: 39.624978799135945, kd: 1.1099258953310185}
      swing_knee: {kp: 2.626840677783671, kd: 0.05107031269325285}
      stance_ankle: {kp: 34.32209357294431, kd: 0.4520498259099135}
      swing_ankle: {kp: 6.678867805825082, kd: 0.4183070588248803}
      hip_adduction: {kp: 15.635078943709955, kd: 1.179983115749511}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10017606327888665, phi_a_st: 0.0698271538714724, dphi_b: -0.19740718776667185, dphi_k_st: 0.14008650263642805, dphi_k_sw: 0.07191776823314654, dphi_a_st: 0.029219294483850876, bias: -0.27109782183341197}
      inter_leg: {phi_t_st: 0.20516279284401426, phi_il: -0.09024344730111304, phi_k_st: 0.024672102660736592, phi_k_sw: -0.08354231502816882, phi_a_st: 0.14572621174375094, dphi_il: -0.42580200997870155, bias: 0.8214534730472988}
      stance_knee: {phi_k_st: -0.046286179133848464, dphi_k_st: 0.0027472308751662466, bias: 0.03507675074216836}
      swing_knee: {phi_k_sw: 0.12155286954784517, dphi_k_sw: 0.02526678202507744, bias: -0.18199202859784733}
      stance_ankle: {phi_b: 0.07787341560815722, phi_k_st: 0.0036001104698838507, phi_a_st: 0.15201609054885656, phi_a_sw: 0.14017869771676453, dphi_t_st: 0.048687233216627775, dphi_il: 0.08733678703278715, dphi_k_st: -0.08668690169787882, dphi_a_st: 0.023852033145016577, dphi_a_sw: 0.030195875145055402, bias: -0.408091875553967}
      swing_ankle: {phi_a_sw: 0.034493327473377, dphi_a_sw: 0.18748761240930484, bias: 0.015663593205201633}
      hip_adduction: {phi_a_st: 0.0702929918456099, dphi_a_st: 0.0461413462683751, phi_roll: 0.06484079039750358, phi_yaw: -0.07974757028437406, phi_add: 0.16009757256788407, dphi_roll: 0.39783669031386754, dphi_yaw: 0.08433934828049133, dphi_add: 0.015297760737988796, bias: 0.17705946950940873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9711789885906551, inter_leg: 1.0754242059018302, stance_knee: 0.9786737374479633, swing_knee: 1.0566884472814566, stance_ankle: 1.0120278345352427, swing_ankle: 0.9428285811695355, hip_adduction: 1.034236991277259}
    pd_gains:
      upper_body: {kp: 36.78592931944499, kd: 1.1056031571040064}
      inter_leg: {kp: 28.152693817255955, kd: 0.24679964140036953}
      stance_knee: {kp: 39.631011288455355, kd: 1.100629967021296}
      swing_knee: {kp: 2.5781639286681046, kd: 0.03747101499571993}
      stance_ankle: {kp: 34.29531872616363, kd: 0.4216418104311346}
      swing_ankle: {kp: 6.609844022657017, kd: 0.4106412716715607}
      hip_adduction: {kp: 15.588784269887004, kd: 1.0962467816012278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09727496801896483, phi_a_st: 0.05446021915883577, dphi_b: -0.1903513871429993, dphi_k_st: 0.15488895305270114, dphi_k_sw: 0.08338449688308587, dphi_a_st: 0.012528079266770697, bias: -0.2695418458202286}
      inter_leg: {phi_t_st: 0.21069347385313691, phi_il: -0.05860775149307402, phi_k_st: 0.04885421168584366, phi_k_sw: -0.13167770214222801, phi_a_st: 0.1561647438364069, dphi_il: -0.4067878452075856, bias: 0.7790254263164667}
      stance_knee: {phi_k_st: -0.057802242453400876, dphi_k_st: -0.0548327195687712, bias: 0.029035493989639307}
      swing_knee: {phi_k_sw: 0.12621151886471904, dphi_k_sw: 0.03790106467664944, bias: -0.17784878962464082}
      stance_ankle: {phi_b: 0.09779132700668439, phi_k_st: 0.0006187331318823564, phi_a_st: 0.18268997104457696, phi_a_sw: 0.14896830649956608, dphi_t_st: 0.060772249054464114, dphi_il: 0.10092350690774124, dphi_k_st: -0.11089815367908383, dphi_a_st: 0.035512044919980355, dphi_a_sw: 0.02490717127658313, bias: -0.4188745528326943}
      swing_ankle: {phi_a_sw: 0.04840342925624122, dphi_a_sw: 0.19245818436891826, bias: 0.02412357015279988}
      hip_adduction: {phi_a_st: 0.043346572528481106, dphi_a_st: 0.052166208421464556, phi_roll: 0.05351360763293302, phi_yaw: -0.07363792695107352, phi_add: 0.14494900724934626, dphi_roll: 0.37648556087162827, dphi_yaw: 0.0741156002915961, dphi_add: -0.007998842718512932, bias: 0.16458931660613232}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436789661794871, inter_leg: 1.0448078524665296, stance_knee: 1.0348514771706774, swing_knee: 1.1003092176662725, stance_ankle: 0.9502173987793889, swing_ankle: 0.9291308685990779, hip_adduction: 1.0558986172520493}
    pd_gains:
      upper_body: {kp: 36.78208076485916, kd: 1.1231124489317137}
      inter_leg: {kp: 28.14902853075345, kd: 0.2635344433432632}
      stance_knee: {kp: 39.5811312721934, kd: 1.1118861045365407}
      swing_knee: {kp: 2.631281707096623, kd: 0.044344794513966126}
      stance_ankle: {kp: 34.32460420767498, kd: 0.44388893045040284}
      swing_ankle: {kp: 6.60639447065223, kd: 0.3943499667269203}
      hip_adduction: {kp: 15.6082087245111, kd: 1.082745307190448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10688446266700874, phi_a_st: 0.07474935858713058, dphi_b: -0.1427364152762126, dphi_k_st: 0.14783321735966357, dphi_k_sw: 0.061434475427648426, dphi_a_st: -0.010302373901542584, bias: -0.2983385943045833}
      inter_leg: {phi_t_st: 0.1956912391172507, phi_il: -0.06405270607814377, phi_k_st: 0.038393253359677935, phi_k_sw: -0.13349676390466034, phi_a_st: 0.1624016662133382, dphi_il: -0.4234794447965483, bias: 0.8133603176622412}
      stance_knee: {phi_k_st: -0.04901403823444486, dphi_k_st: -0.017116535713879492, bias: 0.04081675664318181}
      swing_knee: {phi_k_sw: 0.11155138570547747, dphi_k_sw: 0.056378742341469286, bias: -0.16457724952478975}
      stance_ankle: {phi_b: 0.09123896066427696, phi_k_st: 0.01036853083939299, phi_a_st: 0.14898871260442784, phi_a_sw: 0.15256220318155922, dphi_t_st: 0.08147090792628285, dphi_il: 0.09712627997131539, dphi_k_st: -0.06355679918903534, dphi_a_st: 0.02651173161915519, dphi_a_sw: 0.006820169449417136, bias: -0.3938946506273398}
      swing_ankle: {phi_a_sw: 0.03302815314207219, dphi_a_sw: 0.17116773413903136, bias: 0.03929321079081993}
      hip_adduction: {phi_a_st: 0.04934645371561958, dphi_a_st: 0.06192259912966399, phi_roll: 0.060605560451070996, phi_yaw: -0.07741776591104395, phi_add: 0.17191812573558982, dphi_roll: 0.38839156960011373, dphi_yaw: 0.07976304734747365, dphi_add: -0.018625542010917404, bias: 0.16697421371434568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.0688281948161422, stance_knee: 1.0124233996289722, swing_knee: 1.0545933940505288, stance_ankle: 0.9720458555270604, swing_ankle: 0.8801641962687947, hip_adduction: 1.0390893850777079}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.1201226881635462}
      inter_leg: {kp: 28.141288329553966, kd: 0.24267506763074653}
      stance_knee: {kp: 39.62153426656047, kd: 1.0964472960499172}
      swing_knee: {kp: 2.586633843558605, kd: 0.05425152198422843}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40117330648077953}
      hip_adduction: {kp: 15.576021517354548, kd: 1.1621456363587026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.06667916601775487, dphi_b: -0.14924050848599968, dphi_k_st: 0.15982450120483574, dphi_k_sw: 0.06493461572062367, dphi_a_st: 0.011431720625513602, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.08572767486972478, phi_k_st: 0.06114010802757035, phi_k_sw: -0.12443248716495409, phi_a_st: 0.1477467257806574, dphi_il: -0.42925539803698926, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.05008814208025054, dphi_k_st: -0.0292744039072461, bias: 0.04891073542510009}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.03746859107263879, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: 0.0015941191821940114, phi_a_st: 0.1391849329052621, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.06667560639615788, dphi_il: 0.11116562637287324, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.04185842214453878, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.020184992226561338, dphi_a_sw: 0.15788103597005326, bias: 0.016351387100566897}
      hip_adduction: {phi_a_st: 0.027400194269423698, dphi_a_st: 0.03654733909283836, phi_roll: 0.05097670278315069, phi_yaw: -0.06220335854408131, phi_add: 0.15911967961334866, dphi_roll: 0.41387487216693314, dphi_yaw: 0.11594370545057645, dphi_add: -0.023440536444358416, bias: 0.16044079830485466}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458748168099287, inter_leg: 1.0850549147840203, stance_knee: 1.0204141635377237, swing_knee: 1.0725806423169562, stance_ankle: 0.9764628475782668, swing_ankle: 0.8803966416460378, hip_adduction: 1.021193300603991}
    pd_gains:
      upper_body: {kp: 36.79068673972189, kd: 1.1309933764454911}
      inter_leg: {kp: 28.14232098333831, kd: 0.27757317018932504}
      stance_knee: {kp: 39.62172902198139, kd: 1.0798852978134135}
      swing_knee: {kp: 2.633209068258187, kd: 0.044787988868517356}
      stance_ankle: {kp: 34.3220981864479, kd: 0.4203927380370319}
      swing_ankle: {kp: 6.607291287122981, kd: 0.39618951818279974}
      hip_adduction: {kp: 15.657775365204241, kd: 1.1594493443702445}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11352296190063337, phi_a_st: 0.06159649297284739, dphi_b: -0.14672137330527257, dphi_k_st: 0.1479410496758179, dphi_k_sw: 0.06522498442489143, dphi_a_st: 0.03784756483990537, bias: -0.25396980528873686}
      inter_leg: {phi_t_st: 0.20754197531203164, phi_il: -0.09333003955634375, phi_k_st: 0.06919422346064656, phi_k_sw: -0.14336489211350648, phi_a_st: 0.13766810199824428, dphi_il: -0.4304940226894912, bias: 0.8075057279859073}
      stance_knee: {phi_k_st: -0.033613726581545204, dphi_k_st: -0.032110778711962266, bias: 0.042653037455570794}
      swing_knee: {phi_k_sw: 0.17747112441405843, dphi_k_sw: 0.03934800074845288, bias: -0.23180564265236087}
      stance_ankle: {phi_b: 0.09478757310630846, phi_k_st: 0.003630829838552729, phi_a_st: 0.1578653362286409, phi_a_sw: 0.16299377691028005, dphi_t_st: 0.05583642980419736, dphi_il: 0.11209488875924511, dphi_k_st: -0.08026322424911, dphi_a_st: 0.018187797787593482, dphi_a_sw: 0.03850808208482668, bias: -0.40343501713397956}
      swing_ankle: {phi_a_sw: 0.05182711359386216, dphi_a_sw: 0.15733484465576097, bias: 0.026096417447468996}
      hip_adduction: {phi_a_st: 0.010688116978299744, dphi_a_st: 0.031020895457246733, phi_roll: 0.04387381036220417, phi_yaw: -0.06384472406674749, phi_add: 0.17616258979621577, dphi_roll: 0.4094911110362247, dphi_yaw: 0.11968621224368853, dphi_add: -0.009029514615663042, bias: 0.16227915311511323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9376195155769238, inter_leg: 1.0806372046716552, stance_knee: 1.0211389129650028, swing_knee: 1.053623352453927, stance_ankle: 0.9766620423944625, swing_ankle: 0.906050930119101, hip_adduction: 1.0167487708316776}
    pd_gains:
      upper_body: {kp: 36.723391702703914, kd: 1.1094542501864078}
      inter_leg: {kp: 28.11491871682213, kd: 0.25667920655427684}
      stance_knee: {kp: 39.630894857102774, kd: 1.1070177838682775}
      swing_knee: {kp: 2.6111695622197764, kd: 0.049347237563455694}
      stance_ankle: {kp: 34.328646883161774, kd: 0.4198474886076529}
      swing_ankle: {kp: 6.618835610715669, kd: 0.41674916762307895}
      hip_adduction: {kp: 15.572443304822265, kd: 1.1472282286925057}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08633900322002319, phi_a_st: 0.06055573277615245, dphi_b: -0.1479711432915641, dphi_k_st: 0.14605921343235292, dphi_k_sw: 0.08344423042087497, dphi_a_st: 0.017444643202382985, bias: -0.2847124856791313}
      inter_leg: {phi_t_st: 0.21364047571139289, phi_il: -0.06810055705697945, phi_k_st: 0.03149978848318703, phi_k_sw: -0.1213662694586772, phi_a_st: 0.1569423453303064, dphi_il: -0.3967384910163702, bias: 0.80961669825406}
      stance_knee: {phi_k_st: -0.05432644926459653, dphi_k_st: 0.036491963749035045, bias: 0.041699837661284336}
      swing_knee: {phi_k_sw: 0.12157765584940484, dphi_k_sw: -0.012499975506007795, bias: -0.19529069834226256}
      stance_ankle: {phi_b: 0.09455840331023066, phi_k_st: -0.02047538300325843, phi_a_st: 0.15293317228730874, phi_a_sw: 0.14977258142971894, dphi_t_st: 0.03829201145986363, dphi_il: 0.09825450240568957, dphi_k_st: -0.10541051024596355, dphi_a_st: 0.022960584203081766, dphi_a_sw: 0.02101895215394295, bias: -0.40845328138994474}
      swing_ankle: {phi_a_sw: 0.016895871146982745, dphi_a_sw: 0.16596408832726592, bias: 0.008122563011579775}
      hip_adduction: {phi_a_st: 0.02014040184523201, dphi_a_st: 0.06101639534215852, phi_roll: 0.051434000122798695, phi_yaw: -0.09304908896629736, phi_add: 0.15630546067813528, dphi_roll: 0.36114506703769916, dphi_yaw: 0.08752974212661754, dphi_add: -0.002519350950107216, bias: 0.15935210505267053}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325912802157937, inter_leg: 1.029507288744315, stance_knee: 0.9931724927976666, swing_knee: 1.05416168783619, stance_ankle: 0.9735544079765628, swing_ankle: 0.9416865669425479, hip_adduction: 1.0185834642272307}
    pd_gains:
      upper_body: {kp: 36.728042929774375, kd: 1.110543342131321}
      inter_leg: {kp: 28.151446107274666, kd: 0.25950545197122993}
      stance_knee: {kp: 39.60085984112731, kd: 1.0829711842472538}
      swing_knee: {kp: 2.6211800651146384, kd: 0.042025118681412656}
      stance_ankle: {kp: 34.32378940124535, kd: 0.4238085030414236}
      swing_ankle: {kp: 6.6636839077313095, kd: 0.41914909155728247}
      hip_adduction: {kp: 15.56613486535817, kd: 1.1051927639432622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0964384037141423, phi_a_st: 0.07463313057482626, dphi_b: -0.19358684590618644, dphi_k_st: 0.17832535696315432, dphi_k_sw: 0.06777352144707675, dphi_a_st: 0.04784769885595411, bias: -0.28292036630577777}
      inter_leg: {phi_t_st: 0.2029911328726812, phi_il: -0.0644773399795824, phi_k_st: 0.02441324592131322, phi_k_sw: -0.09196580062963904, phi_a_st: 0.1428062290347251, dphi_il: -0.4245767961199832, bias: 0.7986122417019098}
      stance_knee: {phi_k_st: -0.04478806330311051, dphi_k_st: -0.03385289869925139, bias: 0.03056554130814667}
      swing_knee: {phi_k_sw: 0.13562114622126528, dphi_k_sw: -0.002742838543211003, bias: -0.16894412532318479}
      stance_ankle: {phi_b: 0.09244101214630207, phi_k_st: -0.016504019060238028, phi_a_st: 0.1594233982768128, phi_a_sw: 0.16684160081738944, dphi_t_st: 0.07429868560402493, dphi_il: 0.1100318324574591, dphi_k_st: -0.06346584390543247, dphi_a_st: 0.031772617538138495, dphi_a_sw: 0.012942929148587, bias: -0.4130721656736537}
      swing_ankle: {phi_a_sw: 0.03435068333509506, dphi_a_sw: 0.18616442882556639, bias: 0.042823795161573225}
      hip_adduction: {phi_a_st: 0.05665390974117284, dphi_a_st: 0.05413279556642207, phi_roll: 0.06928215618658512, phi_yaw: -0.07325064372648261, phi_add: 0.16852950806618208, dphi_roll: 0.36485022222493146, dphi_yaw: 0.08415085132237113, dphi_add: 0.01241443219954914, bias: 0.16810769879430684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9574024351922944, inter_leg: 1.0817670410534639, stance_knee: 0.9851696941073508, swing_knee: 1.0517769769539527, stance_ankle: 0.967379619712322, swing_ankle: 0.8818656896100325, hip_adduction: 1.035100003023214}
    pd_gains:
      upper_body: {kp: 36.75033059675286, kd: 1.126051044491535}
      inter_leg: {kp: 28.139497773890675, kd: 0.28776253481097974}
      stance_knee: {kp: 39.638195587573136, kd: 1.0923250190675766}
      swing_knee: {kp: 2.6334006450761165, kd: 0.05436715156407566}
      stance_ankle: {kp: 34.3247022149745, kd: 0.4231833825687785}
      swing_ankle: {kp: 6.610643267488798, kd: 0.3888181349556228}
      hip_adduction: {kp: 15.661100622180971, kd: 1.1654577706920806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12810757659603342, phi_a_st: 0.06624496761742295, dphi_b: -0.1627096653494543, dphi_k_st: 0.14713070007414067, dphi_k_sw: 0.058595868640690635, dphi_a_st: 0.03164919094948857, bias: -0.24570018136310076}
      inter_leg: {phi_t_st: 0.19281798398544497, phi_il: -0.07876145750691275, phi_k_st: 0.06308887845123194, phi_k_sw: -0.15148540173344477, phi_a_st: 0.1341086038069535, dphi_il: -0.423183860143931, bias: 0.8085589278977171}
      stance_knee: {phi_k_st: -0.046918531641515764, dphi_k_st: -0.01504869326376117, bias: 0.05748063346381215}
      swing_knee: {phi_k_sw: 0.17775659530466204, dphi_k_sw: 0.03835879825205235, bias: -0.16702906661703773}
      stance_ankle: {phi_b: 0.10128617273811959, phi_k_st: 0.0045782046588851155, phi_a_st: 0.14709112505765598, phi_a_sw: 0.14188111487510202, dphi_t_st: 0.06310879853255379, dphi_il: 0.09149435706838119, dphi_k_st: -0.10904303423474611, dphi_a_st: 0.021824318759790587, dphi_a_sw: 0.0464037744152464, bias: -0.41019656502771373}
      swing_ankle: {phi_a_sw: 0.06192507154380023, dphi_a_sw: 0.15223956049176077, bias: 0.03067696156425497}
      hip_adduction: {phi_a_st: 0.03207305844210868, dphi_a_st: 0.0367759643144503, phi_roll: 0.052646837054344225, phi_yaw: -0.07431249250008484, phi_add: 0.16830215643094748, dphi_roll: 0.389373033650124, dphi_yaw: 0.11178968710076048, dphi_add: -0.018098374520585853, bias: 0.1645530967802536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9544217986792276, inter_leg: 1.010775103673592, stance_knee: 1.0261809729925127, swing_knee: 1.065779189714762, stance_ankle: 0.9823319619874177, swing_ankle: 0.8724229273221635, hip_adduction: 1.0468573949991449}
    pd_gains:
      upper_body: {kp: 36.759582772149066, kd: 1.0815339528935255}
      inter_leg: {kp: 28.184684549954113, kd: 0.25220571514006196}
      stance_knee: {kp: 39.62489288707106, kd: 1.0867230329288913}
      swing_knee: {kp: 2.557741251484249, kd: 0.0651777570646963}
      stance_ankle: {kp: 34.34074309967345, kd: 0.40408959432353375}
      swing_ankle: {kp: 6.632185064717551, kd: 0.36436533593216525}
      hip_adduction: {kp: 15.619186433448764, kd: 1.1859195149249555}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11698106773308196, phi_a_st: 0.06488423351786368, dphi_b: -0.14982154097096106, dphi_k_st: 0.16707468391753888, dphi_k_sw: 0.09641622891222862, dphi_a_st: 0.037347271060301876, bias: -0.2530021133316666}
      inter_leg: {phi_t_st: 0.2063901259356982, phi_il: -0.08025471830816502, phi_k_st: 0.06176191410852717, phi_k_sw: -0.10109811161727687, phi_a_st: 0.12332700758249687, dphi_il: -0.3904967273627258, bias: 0.807834246425374}
      stance_knee: {phi_k_st: -0.04034474034632767, dphi_k_st: -0.009187014897970417, bias: 0.04587993655273449}
      swing_knee: {phi_k_sw: 0.18303333230544716, dphi_k_sw: 0.012379795356399948, bias: -0.232695239380519}
      stance_ankle: {phi_b: 0.10785001217508951, phi_k_st: 0.023730189390425937, phi_a_st: 0.1504781559083325, phi_a_sw: 0.14733511135372065, dphi_t_st: 0.060330776602064165, dphi_il: 0.12031959805858158, dphi_k_st: -0.08831697080230573, dphi_a_st: 0.037352992815638454, dphi_a_sw: 0.030629753175945365, bias: -0.4216432279644777}
      swing_ankle: {phi_a_sw: 0.02819590168982304, dphi_a_sw: 0.159725440321348, bias: 0.03403439936191006}
      hip_adduction: {phi_a_st: 0.10827279064714641, dphi_a_st: 0.04432591091055538, phi_roll: 0.04531992707567798, phi_yaw: -0.0621795749347858, phi_add: 0.13816430967018348, dphi_roll: 0.3614739141929373, dphi_yaw: 0.055776328566483874, dphi_add: -0.02508088758020446, bias: 0.15667676328483185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568654427975615, inter_leg: 1.0700385548545226, stance_knee: 1.0210048555572377, swing_knee: 1.0540703308468509, stance_ankle: 1.018388229857269, swing_ankle: 0.8753698739523409, hip_adduction: 1.0397643657577829}
    pd_gains:
      upper_body: {kp: 36.77593454912269, kd: 1.0754738950564418}
      inter_leg: {kp: 28.18626523813845, kd: 0.26410156481541586}
      stance_knee: {kp: 39.621535945081, kd: 1.0860360490320546}
      swing_knee: {kp: 2.623208191691486, kd: 0.044311240460008956}
      stance_ankle: {kp: 34.335550999261045, kd: 0.4134950906392967}
      swing_ankle: {kp: 6.632557514429486, kd: 0.35186864401480167}
      hip_adduction: {kp: 15.601788279183962, kd: 1.1413027347872045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11796300320811876, phi_a_st: 0.06833250408088017, dphi_b: -0.15519093276412504, dphi_k_st: 0.14659162498765138, dphi_k_sw: 0.08536412747549797, dphi_a_st: 0.029030929118100693, bias: -0.2445789630312581}
      inter_leg: {phi_t_st: 0.21443619531934607, phi_il: -0.08545793811567728, phi_k_st: 0.07127477456060113, phi_k_sw: -0.10605587649903551, phi_a_st: 0.128508246420798, dphi_il: -0.38452653382191926, bias: 0.8037981612969008}
      stance_knee: {phi_k_st: -0.04906322254285079, dphi_k_st: -0.029386523025326874, bias: 0.03414080360980116}
      swing_knee: {phi_k_sw: 0.16393288598826078, dphi_k_sw: 0.030911936083142445, bias: -0.18632505001706928}
      stance_ankle: {phi_b: 0.10460445729446498, phi_k_st: -0.006317564291027164, phi_a_st: 0.16262076019050026, phi_a_sw: 0.15422987519636158, dphi_t_st: 0.05969842553458982, dphi_il: 0.10729340396493114, dphi_k_st: -0.09799371649284479, dphi_a_st: 0.036036755072914, dphi_a_sw: 0.03264681342902678, bias: -0.40438590053637824}
      swing_ankle: {phi_a_sw: 0.019960196528647823, dphi_a_sw: 0.15129662114193076, bias: 0.039009005977159415}
      hip_adduction: {phi_a_st: 0.10624270214167683, dphi_a_st: 0.037289889975206436, phi_roll: 0.062230117252967385, phi_yaw: -0.06395294984254779, phi_add: 0.16338827706648712, dphi_roll: 0.36377975994839834, dphi_yaw: 0.05459057409215856, dphi_add: -0.03851558259491836, bias: 0.1736511185516547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941757407532332, inter_leg: 1.0162234113887847, stance_knee: 0.9826459030336474, swing_knee: 1.0846529958583127, stance_ankle: 1.0034824117030858, swing_ankle: 0.9470223034064976, hip_adduction: 1.0219805930387014}
    pd_gains:
      upper_body: {kp: 36.74279892756896, kd: 1.0983697873293394}
      inter_leg: {kp: 28.178608674079484, kd: 0.24945113850275358}
      stance_knee: {kp: 39.64461320752857, kd: 1.0867626705384488}
      swing_knee: {kp: 2.618103313073752, kd: 0.04047642319001939}
      stance_ankle: {kp: 34.34252408505712, kd: 0.42402395013320726}
      swing_ankle: {kp: 6.620330914962316, kd: 0.4139177141687583}
      hip_adduction: {kp: 15.576380495194572, kd: 1.098787134842504}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13187576723974037, phi_a_st: 0.008186675706455275, dphi_b: -0.2007970638427949, dphi_k_st: 0.15286898700656243, dphi_k_sw: 0.06810990637609637, dphi_a_st: 0.034492094553459515, bias: -0.24583083103633965}
      inter_leg: {phi_t_st: 0.22127284225080163, phi_il: -0.09620468150131972, phi_k_st: 0.05359557650433588, phi_k_sw: -0.12136352298776902, phi_a_st: 0.1387607470172109, dphi_il: -0.4194417993289366, bias: 0.81188179187402}
      stance_knee: {phi_k_st: -0.04238203566679349, dphi_k_st: -0.031130431008265732, bias: 0.04154262827234444}
      swing_knee: {phi_k_sw: 0.16162765810501717, dphi_k_sw: 0.027487607557853143, bias: -0.20337332283720144}
      stance_ankle: {phi_b: 0.10247781200210226, phi_k_st: -0.009654690533447363, phi_a_st: 0.17012148063829965, phi_a_sw: 0.14026655201168536, dphi_t_st: 0.06603806173312386, dphi_il: 0.09833128854180903, dphi_k_st: -0.12852811831976932, dphi_a_st: 0.025227287705546497, dphi_a_sw: 0.021637457142528314, bias: -0.38683896318223715}
      swing_ankle: {phi_a_sw: 0.08161418843968091, dphi_a_sw: 0.1735319253560436, bias: 0.038356413644807616}
      hip_adduction: {phi_a_st: 0.005763268452707092, dphi_a_st: 0.009643371001784147, phi_roll: 0.055584579898919184, phi_yaw: -0.06719496237953601, phi_add: 0.1734746404471411, dphi_roll: 0.36188094788460445, dphi_yaw: 0.06511364807142962, dphi_add: -0.02611951534207119, bias: 0.16431966764879516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9495364670941598, inter_leg: 1.0758997372866572, stance_knee: 1.0424810710880597, swing_knee: 1.0531458190609293, stance_ankle: 1.0012651723233386, swing_ankle: 0.8731614938005059, hip_adduction: 1.035375438706794}
    pd_gains:
      upper_body: {kp: 36.7301810977044, kd: 1.1275030547292102}
      inter_leg: {kp: 28.148944382251074, kd: 0.24912986113306904}
      stance_knee: {kp: 39.63211060559744, kd: 1.1167143458943782}
      swing_knee: {kp: 2.548814103856581, kd: 0.056129065661318076}
      stance_ankle: {kp: 34.354203020271285, kd: 0.4299059614933037}
      swing_ankle: {kp: 6.607444059840219, kd: 0.4382420917550401}
      hip_adduction: {kp: 15.60142891936974, kd: 1.147362436419375}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10849728888566174, phi_a_st: 0.058195815829459534, dphi_b: -0.15007272884817335, dphi_k_st: 0.1609713123200939, dphi_k_sw: 0.08469860148690601, dphi_a_st: 0.01697825168715527, bias: -0.2855887500386518}
      inter_leg: {phi_t_st: 0.21026468419188035, phi_il: -0.07306833228208703, phi_k_st: 0.02855250612502778, phi_k_sw: -0.12436309793011603, phi_a_st: 0.147873843042378, dphi_il: -0.4400889735018436, bias: 0.7977924008002889}
      stance_knee: {phi_k_st: -0.03094056652544978, dphi_k_st: 0.03179956265181449, bias: 0.04290659692752018}
      swing_knee: {phi_k_sw: 0.12304990669006913, dphi_k_sw: -0.004258406436845373, bias: -0.1789438728944677}
      stance_ankle: {phi_b: 0.0952224090000437, phi_k_st: -0.008134371982188953, phi_a_st: 0.15160979505261482, phi_a_sw: 0.16015902259931736, dphi_t_st: 0.06787163103427829, dphi_il: 0.11358667965478593, dphi_k_st: -0.08841894762604802, dphi_a_st: 0.04408215804512125, dphi_a_sw: 0.03623136968982848, bias: -0.41562348998193127}
      swing_ankle: {phi_a_sw: 0.05219810094022637, dphi_a_sw: 0.15403618753313442, bias: 0.014547327065864268}
      hip_adduction: {phi_a_st: 0.027101642003456092, dphi_a_st: 0.03651988733614001, phi_roll: 0.05163939553071018, phi_yaw: -0.061390429249580145, phi_add: 0.15737995522111037, dphi_roll: 0.4022438826541086, dphi_yaw: 0.08093674758852736, dphi_add: -0.0479917937163135, bias: 0.15989524782808498}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465360771447516, inter_leg: 1.0783946251720122, stance_knee: 1.0124233996289722, swing_knee: 1.0545933940505288, stance_ankle: 1.0020559278612993, swing_ankle: 0.9066687841363731, hip_adduction: 1.0390893850777079}
    pd_gains:
      upper_body: {kp: 36.72868198478784, kd: 1.1250543344905324}
      inter_leg: {kp: 28.118556792102254, kd: 0.25367644876489714}
      stance_knee: {kp: 39.62153426656047, kd: 1.1166295999845324}
      swing_knee: {kp: 2.629155570061904, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.35210495015069, kd: 0.43612395075933846}
      swing_ankle: {kp: 6.617152397940438, kd: 0.43750378948999086}
      hip_adduction: {kp: 15.576484192308104, kd: 1.1659361790635754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11145332101628784, phi_a_st: 0.06667916601775487, dphi_b: -0.14924050848599968, dphi_k_st: 0.1600418784965079, dphi_k_sw: 0.08124696268415683, dphi_a_st: 0.03485933487262693, bias: -0.28902693293927123}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.07342457728301452, phi_k_st: 0.06679289828096151, phi_k_sw: -0.11888206854826847, phi_a_st: 0.15189530787140879, dphi_il: -0.42925539803698926, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.04959111992388098, dphi_k_st: -0.0292744039072461, bias: 0.04891073542510009}
      swing_knee: {phi_k_sw: 0.18454211947893992, dphi_k_sw: 0.06106500847282936, bias: -0.1784616264843424}
      stance_ankle: {phi_b: 0.08869159141648367, phi_k_st: -0.01998666523414132, phi_a_st: 0.15527092157611067, phi_a_sw: 0.1449818085205622, dphi_t_st: 0.05870313675376375, dphi_il: 0.10451807454759615, dphi_k_st: -0.09240347616195944, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.04185842214453878, bias: -0.40538260663426107}
      swing_ankle: {phi_a_sw: 0.018694247886437372, dphi_a_sw: 0.15000729988073744, bias: 0.04054058417989721}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.059642397493417494, phi_roll: 0.05094029477097515, phi_yaw: -0.0808994720926367, phi_add: 0.16044414923157585, dphi_roll: 0.3989026494826328, dphi_yaw: 0.07909284664303246, dphi_add: -0.03912040942061228, bias: 0.16526440148020693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391960533741053, inter_leg: 1.0490176763884826, stance_knee: 0.9829290606322576, swing_knee: 1.056341978859348, stance_ankle: 0.9803949690319126, swing_ankle: 0.8686636547332645, hip_adduction: 1.0480393689323027}
    pd_gains:
      upper_body: {kp: 36.783952629192335, kd: 1.0707617974709813}
      inter_leg: {kp: 28.174262080246237, kd: 0.24824214825072732}
      stance_knee: {kp: 39.619700869529204, kd: 1.080893759916007}
      swing_knee: {kp: 2.5866499415748976, kd: 0.05296987410281648}
      stance_ankle: {kp: 34.346158530541594, kd: 0.42275205652298964}
      swing_ankle: {kp: 6.614199077173194, kd: 0.39888995845459685}
      hip_adduction: {kp: 15.602964188254601, kd: 1.1749042780950611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10265015981371794, phi_a_st: 0.027567458430011533, dphi_b: -0.15256580592308927, dphi_k_st: 0.17758852696460187, dphi_k_sw: 0.09450370214053669, dphi_a_st: -0.015549803934750417, bias: -0.28058789761503217}
      inter_leg: {phi_t_st: 0.19912484762392496, phi_il: -0.0867231039776813, phi_k_st: 0.04816159948919299, phi_k_sw: -0.10352945287522582, phi_a_st: 0.13339944565498327, dphi_il: -0.39510237067153015, bias: 0.8214691107030236}
      stance_knee: {phi_k_st: -0.04514888240065806, dphi_k_st: -0.0181230565532298, bias: 0.054733844934644664}
      swing_knee: {phi_k_sw: 0.16667368621803544, dphi_k_sw: 0.02606376537083759, bias: -0.16871662058310938}
      stance_ankle: {phi_b: 0.11625462199226017, phi_k_st: 0.011048627607752671, phi_a_st: 0.15829091311572704, phi_a_sw: 0.1651654074418997, dphi_t_st: 0.04824414059471744, dphi_il: 0.10376421016902973, dphi_k_st: -0.07868175791072031, dphi_a_st: 0.031562374940871205, dphi_a_sw: 0.031670946068189036, bias: -0.40788048739412697}
      swing_ankle: {phi_a_sw: 0.08431170401632565, dphi_a_sw: 0.15532372734993244, bias: 0.01660395951596829}
      hip_adduction: {phi_a_st: 0.056938702319418624, dphi_a_st: 0.05368815854643705, phi_roll: 0.0914676330993804, phi_yaw: -0.06542937012133214, phi_add: 0.13799556362854906, dphi_roll: 0.4090167505303368, dphi_yaw: 0.0524626648176957, dphi_add: -0.043531115458900524, bias: 0.15842155183487996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358366380119031, inter_leg: 1.0380219255857128, stance_knee: 1.010873450106768, swing_knee: 1.0685738402880707, stance_ankle: 0.9897096665000886, swing_ankle: 0.940688683405754, hip_adduction: 1.051311629585129}
    pd_gains:
      upper_body: {kp: 36.76157926660998, kd: 1.1116624808844329}
      inter_leg: {kp: 28.180854144147585, kd: 0.25731593292465266}
      stance_knee: {kp: 39.663613721839226, kd: 1.100561586616653}
      swing_knee: {kp: 2.5770545812430594, kd: 0.042083323368525466}
      stance_ankle: {kp: 34.33189242248208, kd: 0.42789476957746575}
      swing_ankle: {kp: 6.614011885107714, kd: 0.38262450570321616}
      hip_adduction: {kp: 15.653667421007537, kd: 1.113933062343728}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10151952458852004, phi_a_st: 0.05370161435989282, dphi_b: -0.19595744292979933, dphi_k_st: 0.1660203023568656, dphi_k_sw: 0.09461774170436262, dphi_a_st: 0.02170019089412936, bias: -0.29600805744638886}
      inter_leg: {phi_t_st: 0.21397043694034446, phi_il: -0.09370893490724591, phi_k_st: 0.03511007414745453, phi_k_sw: -0.08425752940277509, phi_a_st: 0.15914376666271435, dphi_il: -0.4374005268207604, bias: 0.7909188533802679}
      stance_knee: {phi_k_st: -0.05473563434406702, dphi_k_st: -0.022277776873493044, bias: 0.04460813710078991}
      swing_knee: {phi_k_sw: 0.11723325211163935, dphi_k_sw: 0.0017131809347033823, bias: -0.17869716993921383}
      stance_ankle: {phi_b: 0.06517507251087903, phi_k_st: -0.02005602269870166, phi_a_st: 0.14933067720968532, phi_a_sw: 0.15169116383282055, dphi_t_st: 0.05279842207963606, dphi_il: 0.08997761940600794, dphi_k_st: -0.11013269211522687, dphi_a_st: 0.02863271668748197, dphi_a_sw: 0.027103262243075976, bias: -0.40441116523124876}
      swing_ankle: {phi_a_sw: 0.025132919344990713, dphi_a_sw: 0.19122055109142133, bias: 0.020451805248573346}
      hip_adduction: {phi_a_st: 0.05469716164401635, dphi_a_st: 0.06884002978375293, phi_roll: 0.036668472191958824, phi_yaw: -0.08190105589473197, phi_add: 0.15887851873411094, dphi_roll: 0.3656606156078615, dphi_yaw: 0.08202536060263785, dphi_add: -0.01963750608411755, bias: 0.18905511860651888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9664445786169072, inter_leg: 1.0654828571686947, stance_knee: 1.0297524635737911, swing_knee: 1.0647518168436803, stance_ankle: 0.9812731804148415, swing_ankle: 0.9142271950230425, hip_adduction: 1.0207999090441084}
    pd_gains:
      upper_body: {kp: 36.7429894810327, kd: 1.1172240168874015}
      inter_leg: {kp: 28.11270323722408, kd: 0.2479341360852726}
      stance_knee: {kp: 39.61968952965231, kd: 1.086722811184206}
      swing_knee: {kp: 2.5860895159494404, kd: 0.0496104044208743}
      stance_ankle: {kp: 34.33571413572307, kd: 0.41108094315745874}
      swing_ankle: {kp: 6.630857547330394, kd: 0.34618677057751923}
      hip_adduction: {kp: 15.58394432387646, kd: 1.1694516389465057}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09703185668593498, phi_a_st: 0.07592152014897965, dphi_b: -0.17162927729507815, dphi_k_st: 0.16498958060080907, dphi_k_sw: 0.08369719426754295, dphi_a_st: 0.009656666797127747, bias: -0.2509307106071407}
      inter_leg: {phi_t_st: 0.1978696687939634, phi_il: -0.07504488372995187, phi_k_st: 0.06713967757085798, phi_k_sw: -0.1166641879721252, phi_a_st: 0.1428599799641877, dphi_il: -0.4291768637462854, bias: 0.7828229365087483}
      stance_knee: {phi_k_st: -0.047320318406974, dphi_k_st: -0.027731881978255775, bias: 0.038034337233841864}
      swing_knee: {phi_k_sw: 0.17246098232698656, dphi_k_sw: 0.030106376221972746, bias: -0.1793735802414524}
      stance_ankle: {phi_b: 0.09659480672255549, phi_k_st: -0.002640440718957953, phi_a_st: 0.15092323758534235, phi_a_sw: 0.14318618999428093, dphi_t_st: 0.0682137047360447, dphi_il: 0.11299358903400426, dphi_k_st: -0.08828920427314009, dphi_a_st: 0.03653600317289513, dphi_a_sw: 0.034871860987365555, bias: -0.40839211865709885}
      swing_ankle: {phi_a_sw: 0.02352139822612325, dphi_a_sw: 0.14908528531262252, bias: 0.03352924020279108}
      hip_adduction: {phi_a_st: 0.10769675859706707, dphi_a_st: 0.05416799489207072, phi_roll: 0.04773100036840583, phi_yaw: -0.054026224195292086, phi_add: 0.1275295464003192, dphi_roll: 0.36856069775540773, dphi_yaw: 0.04839926967095535, dphi_add: -0.028850956478230452, bias: 0.1750200383079265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9478751172530485, inter_leg: 1.0699959267850092, stance_knee: 0.9907859669603328, swing_knee: 1.077544527766834, stance_ankle: 0.9731018944285896, swing_ankle: 0.9363345337676757, hip_adduction: 1.0530756932340315}
    pd_gains:
      upper_body: {kp: 36.76062480730085, kd: 1.1219449267173982}
      inter_leg: {kp: 28.179623917982077, kd: 0.2471737473730276}
      stance_knee: {kp: 39.63690416620672, kd: 1.107753156181279}
      swing_knee: {kp: 2.5720809500160673, kd: 0.04992451281820904}
      stance_ankle: {kp: 34.338149436214216, kd: 0.41937331719627025}
      swing_ankle: {kp: 6.605331760228979, kd: 0.38983786631958084}
      hip_adduction: {kp: 15.582237271387609, kd: 1.1608679338215107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12529578567087468, phi_a_st: 0.025712479319155428, dphi_b: -0.1836696293885591, dphi_k_st: 0.17623933438360578, dphi_k_sw: 0.060315006205198834, dphi_a_st: -0.013834056185414757, bias: -0.26075558409854976}
      inter_leg: {phi_t_st: 0.1868358769786243, phi_il: -0.0865686132516929, phi_k_st: 0.06171212698556273, phi_k_sw: -0.12716090478832792, phi_a_st: 0.15882282539842196, dphi_il: -0.438719481652945, bias: 0.7870965706368239}
      stance_knee: {phi_k_st: -0.04547838889696433, dphi_k_st: -0.031181289556430108, bias: 0.04125658261016218}
      swing_knee: {phi_k_sw: 0.16804882745986718, dphi_k_sw: 0.03507997107773839, bias: -0.1931702001871828}
      stance_ankle: {phi_b: 0.12199086558068142, phi_k_st: 0.0010276235291734124, phi_a_st: 0.1603822623296921, phi_a_sw: 0.14799251827735785, dphi_t_st: 0.060217755988128334, dphi_il: 0.1070612274256235, dphi_k_st: -0.07720405998544021, dphi_a_st: 0.02564291348487855, dphi_a_sw: 0.037928573884275986, bias: -0.41597443212429225}
      swing_ankle: {phi_a_sw: 0.08287040326389075, dphi_a_sw: 0.17675740854462832, bias: 0.018612909201242825}
      hip_adduction: {phi_a_st: 0.06919013418573737, dphi_a_st: 0.013687397739722353, phi_roll: 0.06039662889356296, phi_yaw: -0.06808149439071848, phi_add: 0.18159778556611875, dphi_roll: 0.41142923566645245, dphi_yaw: 0.06881595985776326, dphi_add: -0.02720482254704636, bias: 0.15973954733356308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712651555122439, inter_leg: 1.0845076796376452, stance_knee: 0.9873473247585629, swing_knee: 1.0473602806099493, stance_ankle: 1.0032160053737589, swing_ankle: 0.9388000324468161, hip_adduction: 1.0347725990304422}
    pd_gains:
      upper_body: {kp: 36.77482336418361, kd: 1.1130417982845933}
      inter_leg: {kp: 28.164311312738413, kd: 0.24489819071123936}
      stance_knee: {kp: 39.64416404104766, kd: 1.0942140299445666}
      swing_knee: {kp: 2.5867077011830206, kd: 0.04298622738550677}
      stance_ankle: {kp: 34.301692631198165, kd: 0.41457095936510274}
      swing_ankle: {kp: 6.613781617421752, kd: 0.4150495383655404}
      hip_adduction: {kp: 15.60717460758952, kd: 1.103759939078599}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10038939539812486, phi_a_st: 0.05628746702446059, dphi_b: -0.19113165054651426, dphi_k_st: 0.16161521063678244, dphi_k_sw: 0.0763549337983637, dphi_a_st: 0.001512086829233393, bias: -0.2624207857004193}
      inter_leg: {phi_t_st: 0.211865381309221, phi_il: -0.06965220969377679, phi_k_st: 0.05954304489750659, phi_k_sw: -0.1339051682161297, phi_a_st: 0.1445788068384648, dphi_il: -0.39941181720173824, bias: 0.7819169257561047}
      stance_knee: {phi_k_st: -0.03966934964408747, dphi_k_st: -0.04686656049368657, bias: 0.038869065685009155}
      swing_knee: {phi_k_sw: 0.11922153136103866, dphi_k_sw: 0.034873541445502504, bias: -0.1852385701855914}
      stance_ankle: {phi_b: 0.09760198371222868, phi_k_st: 0.008883204603648873, phi_a_st: 0.174257070092735, phi_a_sw: 0.15267758277132554, dphi_t_st: 0.06639289494061372, dphi_il: 0.09346223524113001, dphi_k_st: -0.1027945405876774, dphi_a_st: 0.04180793105000306, dphi_a_sw: 0.03065353797406615, bias: -0.4051783753369439}
      swing_ankle: {phi_a_sw: 0.06256131880582146, dphi_a_sw: 0.17938415657029322, bias: 0.01769877862907893}
      hip_adduction: {phi_a_st: 0.046742819302811364, dphi_a_st: 0.053615980560214556, phi_roll: 0.058369214587255504, phi_yaw: -0.06558366724494587, phi_add: 0.15715593556368557, dphi_roll: 0.3817971595741201, dphi_yaw: 0.07154035313712556, dphi_add: -0.007704095896568693, bias: 0.16193912761954146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.0677292375625276, stance_knee: 0.9952781566944605, swing_knee: 1.0794215209514357, stance_ankle: 0.969962562781729, swing_ankle: 0.9333705881423111, hip_adduction: 1.0557728238707866}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1246967672884833}
      inter_leg: {kp: 28.13230154678512, kd: 0.2532551318287567}
      stance_knee: {kp: 39.62875958162228, kd: 1.109013750612884}
      swing_knee: {kp: 2.5808667214749863, kd: 0.04342922476576149}
      stance_ankle: {kp: 34.30813064554611, kd: 0.428630599702138}
      swing_ankle: {kp: 6.6068608375929525, kd: 0.42009930928447115}
      hip_adduction: {kp: 15.573409625908663, kd: 1.1656810405541944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1315393632462713, phi_a_st: 0.023582330385896157, dphi_b: -0.1930919190428536, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.09177912386064258, dphi_a_st: 0.02799435555437487, bias: -0.2843483074617705}
      inter_leg: {phi_t_st: 0.19800290479227298, phi_il: -0.08236133717979205, phi_k_st: 0.056697293555912694, phi_k_sw: -0.12424582382944267, phi_a_st: 0.13840356233298332, dphi_il: -0.4296441499521724, bias: 0.7928575447824283}
      stance_knee: {phi_k_st: -0.04484805776346759, dphi_k_st: -0.03733198694661935, bias: 0.041051813066185314}
      swing_knee: {phi_k_sw: 0.16851232234738076, dphi_k_sw: 0.03912285538580231, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.11105053431157338, phi_k_st: 0.008593348428927427, phi_a_st: 0.16373848214735998, phi_a_sw: 0.1490788067008777, dphi_t_st: 0.05976144996869619, dphi_il: 0.09188837331377024, dphi_k_st: -0.07761384508150233, dphi_a_st: 0.029074932914990786, dphi_a_sw: 0.0349736375230632, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.08498445869351731, dphi_a_sw: 0.1763355213888165, bias: 0.018742145640787466}
      hip_adduction: {phi_a_st: 0.060268047572089714, dphi_a_st: 0.046310531367385395, phi_roll: 0.05475693477800536, phi_yaw: -0.08119361796960849, phi_add: 0.18051219672337096, dphi_roll: 0.4087124533216673, dphi_yaw: 0.06564878172681118, dphi_add: -0.000712357559014833, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406256807101653, inter_leg: 1.045462759477373, stance_knee: 1.0393172350078768, swing_knee: 1.0987440427693305, stance_ankle: 0.9722416974825452, swing_ankle: 0.8886511819410114, hip_adduction: 1.0357695323633087}
    pd_gains:
      upper_body: {kp: 36.78712546644171, kd: 1.1206220070211799}
      inter_leg: {kp: 28.159674388036642, kd: 0.25230011369523603}
      stance_knee: {kp: 39.63581603971553, kd: 1.115274294861529}
      swing_knee: {kp: 2.6345566997399743, kd: 0.07248624972249282}
      stance_ankle: {kp: 34.318238562058866, kd: 0.4079069981712088}
      swing_ankle: {kp: 6.608432080328741, kd: 0.4031253263238724}
      hip_adduction: {kp: 15.600290936333286, kd: 1.086889720734183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11172055517694339, phi_a_st: 0.07105373563513007, dphi_b: -0.14855403005756396, dphi_k_st: 0.14472921341980888, dphi_k_sw: 0.06395259938108343, dphi_a_st: -0.00626159489245651, bias: -0.2990289547064119}
      inter_leg: {phi_t_st: 0.2036043110008078, phi_il: -0.07825360634609022, phi_k_st: 0.08083731865804462, phi_k_sw: -0.12252510082010487, phi_a_st: 0.160303095503527, dphi_il: -0.42167773462320085, bias: 0.8040032715342459}
      stance_knee: {phi_k_st: -0.03750247765093348, dphi_k_st: -0.03043177019125773, bias: 0.04260787828679369}
      swing_knee: {phi_k_sw: 0.11941436170267934, dphi_k_sw: 0.05583289626183769, bias: -0.23730119644865152}
      stance_ankle: {phi_b: 0.0920695391786972, phi_k_st: -0.004934224039790148, phi_a_st: 0.14894513266116252, phi_a_sw: 0.16344219706742436, dphi_t_st: 0.06039853290349281, dphi_il: 0.10750670119273005, dphi_k_st: -0.08660414904825361, dphi_a_st: 0.02131331021656319, dphi_a_sw: 0.008746870669515544, bias: -0.4022554235608155}
      swing_ankle: {phi_a_sw: 0.08348999920554048, dphi_a_sw: 0.17847259567524687, bias: 0.01783317348315931}
      hip_adduction: {phi_a_st: 0.04032611705635783, dphi_a_st: 0.01610101833745521, phi_roll: 0.04978537402366259, phi_yaw: -0.06130017888905355, phi_add: 0.17973282062958654, dphi_roll: 0.4131893478692628, dphi_yaw: 0.07309313986676762, dphi_add: -0.02825109726584011, bias: 0.16540727706485417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9416981433590683, inter_leg: 1.075752017342825, stance_knee: 1.038070368849665, swing_knee: 1.072668693259682, stance_ankle: 1.0091557319592135, swing_ankle: 0.90882643435085, hip_adduction: 1.0056812389229461}
    pd_gains:
      upper_body: {kp: 36.72211936300135, kd: 1.0800987218847498}
      inter_leg: {kp: 28.177142295983366, kd: 0.24796881149159147}
      stance_knee: {kp: 39.62426954457503, kd: 1.0842865228828789}
      swing_knee: {kp: 2.550446116201577, kd: 0.054769838237264}
      stance_ankle: {kp: 34.35024348876503, kd: 0.42993563016135944}
      swing_ankle: {kp: 6.6348114875768225, kd: 0.3576937627861129}
      hip_adduction: {kp: 15.575924209243995, kd: 1.174752026484874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11352032914899245, phi_a_st: 0.0565776666174669, dphi_b: -0.14844955494601908, dphi_k_st: 0.16441680720719956, dphi_k_sw: 0.09835788213326271, dphi_a_st: 0.038158119618459975, bias: -0.2496571437954104}
      inter_leg: {phi_t_st: 0.20160642120197333, phi_il: -0.08602802017550165, phi_k_st: 0.055919981002524835, phi_k_sw: -0.134860120506014, phi_a_st: 0.13738868473854735, dphi_il: -0.43089288101304707, bias: 0.8068241289764005}
      stance_knee: {phi_k_st: -0.04825936836059877, dphi_k_st: -0.005231826503590521, bias: 0.04392900050944179}
      swing_knee: {phi_k_sw: 0.18077234846373733, dphi_k_sw: -0.005465634715874745, bias: -0.1723385384187363}
      stance_ankle: {phi_b: 0.09156566780818949, phi_k_st: 0.015709487833105922, phi_a_st: 0.1642880689221899, phi_a_sw: 0.14970275298064045, dphi_t_st: 0.036426337666969524, dphi_il: 0.10854645335433022, dphi_k_st: -0.08768942965257687, dphi_a_st: 0.0434009282400582, dphi_a_sw: 0.00573661529205446, bias: -0.42185239343706593}
      swing_ankle: {phi_a_sw: 0.02909190021809333, dphi_a_sw: 0.1445373005746666, bias: 0.03890538676528158}
      hip_adduction: {phi_a_st: 0.0972870390256437, dphi_a_st: 0.04480378734193287, phi_roll: 0.04494551017348991, phi_yaw: -0.08492398705342029, phi_add: 0.15470787817216236, dphi_roll: 0.3631293483285677, dphi_yaw: 0.08299640945463813, dphi_add: -0.02329652591876666, bias: 0.1621463979343128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94903573877433, inter_leg: 1.0500380346821379, stance_knee: 0.983063378975288, swing_knee: 1.0722929940161794, stance_ankle: 0.9643669931198338, swing_ankle: 0.9356346101660695, hip_adduction: 1.0508807799137045}
    pd_gains:
      upper_body: {kp: 36.75309810449633, kd: 1.1254632223437187}
      inter_leg: {kp: 28.14529435107882, kd: 0.2522964347912517}
      stance_knee: {kp: 39.62512391876523, kd: 1.1038945712808217}
      swing_knee: {kp: 2.591321841865543, kd: 0.032727316896082916}
      stance_ankle: {kp: 34.33465371672635, kd: 0.4211638613491463}
      swing_ankle: {kp: 6.623053887226083, kd: 0.3892138106407962}
      hip_adduction: {kp: 15.577270237703864, kd: 1.1622537033050977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12662502937312375, phi_a_st: 0.03312409916730462, dphi_b: -0.1846407980155549, dphi_k_st: 0.17354945289619692, dphi_k_sw: 0.07354799119291298, dphi_a_st: -0.010946738265912751, bias: -0.27787687197198396}
      inter_leg: {phi_t_st: 0.19791141374539375, phi_il: -0.09265446195798258, phi_k_st: 0.05144773255293478, phi_k_sw: -0.09709036790045558, phi_a_st: 0.1574153069984969, dphi_il: -0.4316512584433608, bias: 0.7923845137161862}
      stance_knee: {phi_k_st: -0.043992432696240195, dphi_k_st: -0.04533311720319694, bias: 0.04398173974012744}
      swing_knee: {phi_k_sw: 0.17559400603125258, dphi_k_sw: 0.026888384052224327, bias: -0.19057235800940728}
      stance_ankle: {phi_b: 0.10670500875144341, phi_k_st: -0.014155622501290727, phi_a_st: 0.17417693199931333, phi_a_sw: 0.1595218744011499, dphi_t_st: 0.04181640604221739, dphi_il: 0.09579327066163902, dphi_k_st: -0.08304667702227465, dphi_a_st: 0.02397057760254629, dphi_a_sw: 0.03358204448165674, bias: -0.4134547181415637}
      swing_ankle: {phi_a_sw: 0.09248201554179092, dphi_a_sw: 0.19100959556100486, bias: 0.012686185644952382}
      hip_adduction: {phi_a_st: 0.05873835049083333, dphi_a_st: 0.016756228455767467, phi_roll: 0.05893048484051614, phi_yaw: -0.054029263873400235, phi_add: 0.1793234824887233, dphi_roll: 0.41308660514030404, dphi_yaw: 0.06282102022849637, dphi_add: -0.026505999706370034, bias: 0.16178341434370372}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9579015789439033, inter_leg: 1.0802036687178391, stance_knee: 0.9920770951730993, swing_knee: 1.0497103487753565, stance_ankle: 0.9614245552207817, swing_ankle: 0.877859862849648, hip_adduction: 1.0513449409890887}
    pd_gains:
      upper_body: {kp: 36.76003093066492, kd: 1.1144288206506021}
      inter_leg: {kp: 28.141902852190018, kd: 0.2821628945836226}
      stance_knee: {kp: 39.579206626093416, kd: 1.0900702547239083}
      swing_knee: {kp: 2.626172132817179, kd: 0.035998079742914864}
      stance_ankle: {kp: 34.32659276800802, kd: 0.4474420081757594}
      swing_ankle: {kp: 6.615319173985662, kd: 0.4130922743372772}
      hip_adduction: {kp: 15.555660395357325, kd: 1.1592886011454828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10534119307352861, phi_a_st: 0.07794686913039253, dphi_b: -0.15249955711792487, dphi_k_st: 0.17711360660944844, dphi_k_sw: 0.06098980901393956, dphi_a_st: 0.04408207982699873, bias: -0.25710072626516767}
      inter_leg: {phi_t_st: 0.1951753551999399, phi_il: -0.07552325792963276, phi_k_st: 0.059333324163915124, phi_k_sw: -0.14227872012615495, phi_a_st: 0.1248305920169293, dphi_il: -0.43989310238033225, bias: 0.8242311753470973}
      stance_knee: {phi_k_st: -0.052492223509588196, dphi_k_st: -0.016426811785100547, bias: 0.03957950694920118}
      swing_knee: {phi_k_sw: 0.15578903435292069, dphi_k_sw: 0.026347665509452146, bias: -0.1637277198098305}
      stance_ankle: {phi_b: 0.0821698484554387, phi_k_st: -0.004852941325013857, phi_a_st: 0.14769450236135848, phi_a_sw: 0.15164614493079112, dphi_t_st: 0.07758596882986904, dphi_il: 0.08603724199304506, dphi_k_st: -0.07980282839945227, dphi_a_st: 0.03349946674819475, dphi_a_sw: 0.04335677636653099, bias: -0.4092068494505387}
      swing_ankle: {phi_a_sw: 0.06432930509126726, dphi_a_sw: 0.1463833301463579, bias: 0.030826467541711967}
      hip_adduction: {phi_a_st: 0.02148964816869968, dphi_a_st: 0.036004029259893586, phi_roll: 0.06758107445577723, phi_yaw: -0.07216309084141678, phi_add: 0.17138028230200503, dphi_roll: 0.3984143242855187, dphi_yaw: 0.07055415148925298, dphi_add: -0.01639596713263055, bias: 0.16641704959687972}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9731797362321529, inter_leg: 1.0189380560381633, stance_knee: 1.041845267716984, swing_knee: 1.0488424694679046, stance_ankle: 0.9761614149817857, swing_ankle: 0.9295699001879029, hip_adduction: 1.0530782927533484}
    pd_gains:
      upper_body: {kp: 36.77487667717679, kd: 1.118397191938533}
      inter_leg: {kp: 28.17144109016199, kd: 0.257197678943214}
      stance_knee: {kp: 39.6337615825747, kd: 1.1134997506613455}
      swing_knee: {kp: 2.583151510885458, kd: 0.04930877131215599}
      stance_ankle: {kp: 34.30296383287094, kd: 0.4494787594086674}
      swing_ankle: {kp: 6.615371577874477, kd: 0.42447400795803064}
      hip_adduction: {kp: 15.566890626186048, kd: 1.0947641171415605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09937291031231657, phi_a_st: 0.06303337086230948, dphi_b: -0.17317494135076017, dphi_k_st: 0.15604146534704127, dphi_k_sw: 0.07243725648371488, dphi_a_st: 0.0029595734141413654, bias: -0.2852277060001702}
      inter_leg: {phi_t_st: 0.19869135342612984, phi_il: -0.0666133742047981, phi_k_st: 0.05690138143873587, phi_k_sw: -0.12932823638851493, phi_a_st: 0.14868109593158724, dphi_il: -0.4290272043637343, bias: 0.7754588001054161}
      stance_knee: {phi_k_st: -0.05739952183417709, dphi_k_st: -0.039834440968880946, bias: 0.0455290504848198}
      swing_knee: {phi_k_sw: 0.13647982514103027, dphi_k_sw: 0.03464324682678949, bias: -0.1783548616163107}
      stance_ankle: {phi_b: 0.08428792069967422, phi_k_st: 0.0013780239608428366, phi_a_st: 0.1705711396128146, phi_a_sw: 0.13495657112583628, dphi_t_st: 0.07330855794424383, dphi_il: 0.09661860618930715, dphi_k_st: -0.09171478844522303, dphi_a_st: 0.028340241731769196, dphi_a_sw: 0.03357571336536029, bias: -0.39952547108084746}
      swing_ankle: {phi_a_sw: 0.036025077433373076, dphi_a_sw: 0.15662943160783743, bias: 0.04419386420947086}
      hip_adduction: {phi_a_st: 0.06864560941057112, dphi_a_st: 0.055015678629878634, phi_roll: 0.0659020993476884, phi_yaw: -0.06632563825926556, phi_add: 0.15204528731052402, dphi_roll: 0.38099324728182526, dphi_yaw: 0.08336951183895105, dphi_add: 0.007904190063596496, bias: 0.18227355911435014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957166799999169, inter_leg: 1.0847838364299214, stance_knee: 1.0293288187163137, swing_knee: 1.0758357485507355, stance_ankle: 0.9904134649423757, swing_ankle: 0.8987880855883905, hip_adduction: 1.024420954636165}
    pd_gains:
      upper_body: {kp: 36.73383091280851, kd: 1.1390580862731061}
      inter_leg: {kp: 28.12393741170455, kd: 0.25316948690433916}
      stance_knee: {kp: 39.632740734073494, kd: 1.105923279227643}
      swing_knee: {kp: 2.622247662651498, kd: 0.05743739372049249}
      stance_ankle: {kp: 34.33366556870201, kd: 0.41289881600808687}
      swing_ankle: {kp: 6.68084918849436, kd: 0.3963818233592234}
      hip_adduction: {kp: 15.571540318968408, kd: 1.159742429766212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09574874265319712, phi_a_st: 0.07092962533371194, dphi_b: -0.14989186294722617, dphi_k_st: 0.1653175518839991, dphi_k_sw: 0.0758142070188324, dphi_a_st: 0.032351619409645364, bias: -0.2963445861835401}
      inter_leg: {phi_t_st: 0.18821366178936474, phi_il: -0.08438379211973675, phi_k_st: 0.030066570359708552, phi_k_sw: -0.12436479290118724, phi_a_st: 0.14832971913069565, dphi_il: -0.4398919669621478, bias: 0.7975089083089547}
      stance_knee: {phi_k_st: -0.052234042745252, dphi_k_st: 0.03165864357172537, bias: 0.0533828392650902}
      swing_knee: {phi_k_sw: 0.12782104938422928, dphi_k_sw: 0.0041000628858530305, bias: -0.18270087267583326}
      stance_ankle: {phi_b: 0.10286047266168229, phi_k_st: -0.0237379006766205, phi_a_st: 0.16513380137012718, phi_a_sw: 0.14944720995510857, dphi_t_st: 0.04599323482143108, dphi_il: 0.09004500781496687, dphi_k_st: -0.11580507625350325, dphi_a_st: 0.012994883940633042, dphi_a_sw: 0.027251562045373406, bias: -0.41857886400992067}
      swing_ankle: {phi_a_sw: 0.044107743846982954, dphi_a_sw: 0.15850969413218885, bias: 0.039555592737857366}
      hip_adduction: {phi_a_st: 0.023125771041609167, dphi_a_st: 0.056522673804755716, phi_roll: 0.03726984283357712, phi_yaw: -0.08637888604909516, phi_add: 0.16506993609941936, dphi_roll: 0.40267244057807283, dphi_yaw: 0.06009512043897478, dphi_add: -0.0054264330863958415, bias: 0.1620434478602395}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.070875363062804, stance_knee: 0.9952781566944605, swing_knee: 1.0794215209514357, stance_ankle: 0.9689897132519076, swing_ankle: 0.9333705881423111, hip_adduction: 1.04866993023927}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1246967672884833}
      inter_leg: {kp: 28.17808236814091, kd: 0.2532551318287567}
      stance_knee: {kp: 39.62875958162228, kd: 1.109013750612884}
      swing_knee: {kp: 2.57545927738612, kd: 0.04342922476576149}
      stance_ankle: {kp: 34.33198730288223, kd: 0.4145956779269477}
      swing_ankle: {kp: 6.6068608375929525, kd: 0.38861982303224524}
      hip_adduction: {kp: 15.574573996790694, kd: 1.1656810405541944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1315393632462713, phi_a_st: 0.023582330385896157, dphi_b: -0.18532260472326945, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.06476874186604255, dphi_a_st: -0.012101740765187777, bias: -0.2614953651318216}
      inter_leg: {phi_t_st: 0.19800290479227298, phi_il: -0.08448121842706018, phi_k_st: 0.056697293555912694, phi_k_sw: -0.12424582382944267, phi_a_st: 0.14944770409951258, dphi_il: -0.43297541937092204, bias: 0.7928575447824283}
      stance_knee: {phi_k_st: -0.04484805776346759, dphi_k_st: -0.03733198694661935, bias: 0.041051813066185314}
      swing_knee: {phi_k_sw: 0.16851232234738076, dphi_k_sw: 0.03912285538580231, bias: -0.19019933392952465}
      stance_ankle: {phi_b: 0.11105053431157338, phi_k_st: 0.001033917788434973, phi_a_st: 0.16373848214735998, phi_a_sw: 0.1490788067008777, dphi_t_st: 0.05747304838547958, dphi_il: 0.10172710374971107, dphi_k_st: -0.080277144379732, dphi_a_st: 0.031289654459572894, dphi_a_sw: 0.0349736375230632, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.08498445869351731, dphi_a_sw: 0.1763355213888165, bias: 0.018742145640787466}
      hip_adduction: {phi_a_st: 0.060268047572089714, dphi_a_st: 0.013955315345506454, phi_roll: 0.05207802167810059, phi_yaw: -0.06738721538632696, phi_add: 0.18051219672337096, dphi_roll: 0.4087124533216673, dphi_yaw: 0.06564878172681118, dphi_add: -0.0300650800234131, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9424124266525536, inter_leg: 1.0802628234058091, stance_knee: 1.033715147329791, swing_knee: 1.068557580498057, stance_ankle: 0.9930772824283434, swing_ankle: 0.904817077764459, hip_adduction: 1.011633431313733}
    pd_gains:
      upper_body: {kp: 36.73956188317538, kd: 1.127110622174964}
      inter_leg: {kp: 28.111320207447257, kd: 0.26083603922375675}
      stance_knee: {kp: 39.63011958468711, kd: 1.1163331146214102}
      swing_knee: {kp: 2.6112612832119315, kd: 0.05623522493170967}
      stance_ankle: {kp: 34.342430178559034, kd: 0.41800819295522634}
      swing_ankle: {kp: 6.683143996901036, kd: 0.39261785039548797}
      hip_adduction: {kp: 15.573737061643223, kd: 1.1658490384518279}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10048370507644135, phi_a_st: 0.06029599102641618, dphi_b: -0.1448120982384596, dphi_k_st: 0.1656763033547352, dphi_k_sw: 0.0740493737900235, dphi_a_st: 0.027133736172566883, bias: -0.29243570799451435}
      inter_leg: {phi_t_st: 0.18904508010944132, phi_il: -0.09255984986837001, phi_k_st: 0.018153479009458295, phi_k_sw: -0.12000912086934346, phi_a_st: 0.15080853569612374, dphi_il: -0.42577860969932124, bias: 0.8064932070097003}
      stance_knee: {phi_k_st: -0.04529046265502672, dphi_k_st: 0.028709464086380344, bias: 0.04079053545974361}
      swing_knee: {phi_k_sw: 0.1167512456314013, dphi_k_sw: 0.0025786991868210793, bias: -0.19026711772573981}
      stance_ankle: {phi_b: 0.0951761823315808, phi_k_st: -0.008622412744908095, phi_a_st: 0.1632117361412826, phi_a_sw: 0.1468565266058997, dphi_t_st: 0.044075337716109955, dphi_il: 0.0987775760946676, dphi_k_st: -0.11618943148402873, dphi_a_st: 0.01583214838596247, dphi_a_sw: 0.02541687459918667, bias: -0.4129034334289888}
      swing_ankle: {phi_a_sw: 0.04625821958927665, dphi_a_sw: 0.14910930216784726, bias: 0.04236577460941032}
      hip_adduction: {phi_a_st: 0.0278359309481987, dphi_a_st: 0.05752731635706072, phi_roll: 0.041228011724127676, phi_yaw: -0.09153662399044081, phi_add: 0.15511801249075535, dphi_roll: 0.3973019723084809, dphi_yaw: 0.06381451693040373, dphi_add: -0.008752343195730825, bias: 0.17526448579956835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9691891826572429, inter_leg: 1.049203550613154, stance_knee: 0.9971601335129622, swing_knee: 1.0778618952785735, stance_ankle: 0.9660047800339924, swing_ankle: 0.8720954923830984, hip_adduction: 1.0430736357955324}
    pd_gains:
      upper_body: {kp: 36.702851012235264, kd: 1.1101970234947636}
      inter_leg: {kp: 28.162111666914004, kd: 0.27020927854672555}
      stance_knee: {kp: 39.625440361982946, kd: 1.082798816397944}
      swing_knee: {kp: 2.62945533499892, kd: 0.06226916056549624}
      stance_ankle: {kp: 34.33728978723094, kd: 0.41720473416088455}
      swing_ankle: {kp: 6.688627308184831, kd: 0.41612863652861515}
      hip_adduction: {kp: 15.605796666342517, kd: 1.1753754540155283}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11112128822449706, phi_a_st: 0.05165351833583915, dphi_b: -0.14178348612538164, dphi_k_st: 0.13174041823941118, dphi_k_sw: 0.07305000200614892, dphi_a_st: 0.04079045314553493, bias: -0.24697493611914026}
      inter_leg: {phi_t_st: 0.20094270996227642, phi_il: -0.08006207987782496, phi_k_st: 0.060332984539385875, phi_k_sw: -0.08248221354752658, phi_a_st: 0.17090506219293472, dphi_il: -0.4011350467319638, bias: 0.797204734376693}
      stance_knee: {phi_k_st: -0.040169985659342974, dphi_k_st: -0.004597100850116313, bias: 0.05263765529780382}
      swing_knee: {phi_k_sw: 0.13205098892980408, dphi_k_sw: 0.016145077526093322, bias: -0.23712813460262835}
      stance_ankle: {phi_b: 0.08228451526848923, phi_k_st: 0.004156016526868143, phi_a_st: 0.15951774370977256, phi_a_sw: 0.1712243958709202, dphi_t_st: 0.05279692248485918, dphi_il: 0.09962481124614839, dphi_k_st: -0.09970159785366615, dphi_a_st: 0.04692045831990151, dphi_a_sw: 0.03747721288066457, bias: -0.41823379643413117}
      swing_ankle: {phi_a_sw: 0.04387815124188182, dphi_a_sw: 0.156968630905688, bias: 0.012884513367113024}
      hip_adduction: {phi_a_st: 0.05524425161436187, dphi_a_st: 0.04324978540841083, phi_roll: 0.04846530116151072, phi_yaw: -0.06936266770170758, phi_add: 0.18030265680925509, dphi_roll: 0.3628817426632239, dphi_yaw: 0.0577351147890738, dphi_add: 0.019901412827474728, bias: 0.17865041474564877}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9483233438544197, inter_leg: 1.0375563602764515, stance_knee: 0.987117760898788, swing_knee: 1.0567782012433287, stance_ankle: 0.9776402722891215, swing_ankle: 0.928589619822171, hip_adduction: 1.0179175421445974}
    pd_gains:
      upper_body: {kp: 36.770175530243726, kd: 1.1036172298014548}
      inter_leg: {kp: 28.17102063824956, kd: 0.2551426645550744}
      stance_knee: {kp: 39.66218384486722, kd: 1.0553715458612618}
      swing_knee: {kp: 2.5569163331449425, kd: 0.06652359721242429}
      stance_ankle: {kp: 34.31562036696144, kd: 0.43501641781247913}
      swing_ankle: {kp: 6.65923658720734, kd: 0.40541859373123884}
      hip_adduction: {kp: 15.648399056341242, kd: 1.112396652693978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12277491226012152, phi_a_st: 0.07067870844423434, dphi_b: -0.16872826955752251, dphi_k_st: 0.16493795306555956, dphi_k_sw: 0.0725149453162561, dphi_a_st: 0.0383480699539794, bias: -0.27880490158872173}
      inter_leg: {phi_t_st: 0.18120019417848304, phi_il: -0.09241227511587362, phi_k_st: 0.055755853238203104, phi_k_sw: -0.13716760044361298, phi_a_st: 0.09948604062152146, dphi_il: -0.43347169990882756, bias: 0.7961374231272461}
      stance_knee: {phi_k_st: -0.033755955505885935, dphi_k_st: 0.010834201193541152, bias: 0.04403743391975971}
      swing_knee: {phi_k_sw: 0.11509541877965969, dphi_k_sw: 0.035263774895387116, bias: -0.16928525509314216}
      stance_ankle: {phi_b: 0.07507697724932323, phi_k_st: -0.019496959078169646, phi_a_st: 0.13548505061605426, phi_a_sw: 0.15490119406405786, dphi_t_st: 0.0593887477543035, dphi_il: 0.10313553919050074, dphi_k_st: -0.10167418631203418, dphi_a_st: 0.032166224199526416, dphi_a_sw: 0.038827378340741174, bias: -0.4152946246977708}
      swing_ankle: {phi_a_sw: 0.0201561006750985, dphi_a_sw: 0.1786722127723986, bias: 0.015201378233056848}
      hip_adduction: {phi_a_st: 0.10059858493191419, dphi_a_st: 0.012905704086652182, phi_roll: 0.08710999742358984, phi_yaw: -0.08618741595838715, phi_add: 0.18058266186023014, dphi_roll: 0.32519225908406024, dphi_yaw: 0.0790218355001887, dphi_add: -0.0226956294887666, bias: 0.1504269355917678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432354435650597, inter_leg: 1.0657189024217408, stance_knee: 1.0331981245091209, swing_knee: 1.0622051905153609, stance_ankle: 1.0000754444936575, swing_ankle: 0.9352144120026328, hip_adduction: 1.004338493367742}
    pd_gains:
      upper_body: {kp: 36.73327493012213, kd: 1.1246157239500503}
      inter_leg: {kp: 28.124834255961947, kd: 0.2580813191081379}
      stance_knee: {kp: 39.586755633728764, kd: 1.109411854744291}
      swing_knee: {kp: 2.6114745936340795, kd: 0.062254393160232915}
      stance_ankle: {kp: 34.305633510772964, kd: 0.43155249795762735}
      swing_ankle: {kp: 6.681537806020139, kd: 0.42491222596577427}
      hip_adduction: {kp: 15.582265799609631, kd: 1.1711749317196047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09519558292835603, phi_a_st: 0.05577650528176269, dphi_b: -0.1414936625628436, dphi_k_st: 0.16070765476202192, dphi_k_sw: 0.08750966398655459, dphi_a_st: 0.017562690979189232, bias: -0.2913452778327883}
      inter_leg: {phi_t_st: 0.1928064902815873, phi_il: -0.07959520791667485, phi_k_st: 0.04571535842750568, phi_k_sw: -0.1252505991437188, phi_a_st: 0.1372817433360265, dphi_il: -0.42541657892951956, bias: 0.8139596602946984}
      stance_knee: {phi_k_st: -0.052022683927680766, dphi_k_st: 0.00045016321122963443, bias: 0.05243319403178983}
      swing_knee: {phi_k_sw: 0.12106531059864241, dphi_k_sw: 0.003779552199403935, bias: -0.17990696335654927}
      stance_ankle: {phi_b: 0.09862531254396319, phi_k_st: 0.011621862080935, phi_a_st: 0.17547061450986295, phi_a_sw: 0.13992248104521993, dphi_t_st: 0.04730063774340611, dphi_il: 0.1137845557437001, dphi_k_st: -0.10879593701031638, dphi_a_st: 0.00773940954835764, dphi_a_sw: 0.02072069622803807, bias: -0.4109022807966186}
      swing_ankle: {phi_a_sw: 0.05457373014352587, dphi_a_sw: 0.15568069572927445, bias: 0.04197507185140588}
      hip_adduction: {phi_a_st: 0.01766459417048149, dphi_a_st: 0.06709537441634293, phi_roll: 0.04736470353622681, phi_yaw: -0.08569551972515625, phi_add: 0.16850250645050585, dphi_roll: 0.39535382645758377, dphi_yaw: 0.11529844438138613, dphi_add: 0.003141686526053318, bias: 0.1545505446205926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9740929224306007, inter_leg: 1.0427190842443472, stance_knee: 1.0306858952650233, swing_knee: 1.0685753383959606, stance_ankle: 0.9979131294672966, swing_ankle: 0.9062247635294727, hip_adduction: 1.062429297733395}
    pd_gains:
      upper_body: {kp: 36.72436625651993, kd: 1.125880100730672}
      inter_leg: {kp: 28.117562621409967, kd: 0.2651932128362862}
      stance_knee: {kp: 39.588726821759245, kd: 1.0771142541616776}
      swing_knee: {kp: 2.6203959722856696, kd: 0.05073981905159396}
      stance_ankle: {kp: 34.32352643645394, kd: 0.40753958738490687}
      swing_ankle: {kp: 6.697269119493793, kd: 0.43523693059923846}
      hip_adduction: {kp: 15.573353986040626, kd: 1.1650650989812008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10522346878663812, phi_a_st: 0.052387450636036045, dphi_b: -0.20168336421203698, dphi_k_st: 0.14335524404439962, dphi_k_sw: 0.08863144049429017, dphi_a_st: 0.030312362046754783, bias: -0.30215141890974617}
      inter_leg: {phi_t_st: 0.15978854236995665, phi_il: -0.08388428974147255, phi_k_st: 0.02390387628887577, phi_k_sw: -0.12420883262148522, phi_a_st: 0.14260239826857732, dphi_il: -0.41696300407685366, bias: 0.8067584827046397}
      stance_knee: {phi_k_st: -0.042900955801167054, dphi_k_st: 0.026773180166202542, bias: 0.05879444494832963}
      swing_knee: {phi_k_sw: 0.10845246671166964, dphi_k_sw: -0.00029650597388392, bias: -0.22818503290540615}
      stance_ankle: {phi_b: 0.07652216647679944, phi_k_st: -0.014518639179591397, phi_a_st: 0.16301455581080196, phi_a_sw: 0.15908011371483255, dphi_t_st: 0.06033060171451739, dphi_il: 0.0980265882462155, dphi_k_st: -0.11659631991234909, dphi_a_st: 0.03465138483425077, dphi_a_sw: 0.016468933553012183, bias: -0.4142682811600101}
      swing_ankle: {phi_a_sw: 0.02073039232405811, dphi_a_sw: 0.18824891408547909, bias: 0.03843319167467181}
      hip_adduction: {phi_a_st: 0.021659970745804495, dphi_a_st: 0.05820908093699913, phi_roll: 0.03504298472315932, phi_yaw: -0.06633354589842927, phi_add: 0.15064593358945427, dphi_roll: 0.4045761108858617, dphi_yaw: 0.07822535747672354, dphi_add: -0.04474113386686318, bias: 0.15264584622089045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.070875363062804, stance_knee: 1.0200038706499213, swing_knee: 1.0794215209514357, stance_ankle: 0.9929456618664882, swing_ankle: 0.9126884389726245, hip_adduction: 1.04866993023927}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1169924753692744}
      inter_leg: {kp: 28.13228355700151, kd: 0.259697915171003}
      stance_knee: {kp: 39.62875958162228, kd: 1.0711618982967575}
      swing_knee: {kp: 2.5666751897039397, kd: 0.060222437898354936}
      stance_ankle: {kp: 34.33198730288223, kd: 0.4145956779269477}
      swing_ankle: {kp: 6.701979089181217, kd: 0.39415925796911067}
      hip_adduction: {kp: 15.574573996790694, kd: 1.1656810405541944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10802083386192719, phi_a_st: 0.054720409000806186, dphi_b: -0.2008311612360849, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.06476874186604255, dphi_a_st: 0.04043224831730516, bias: -0.2614953651318216}
      inter_leg: {phi_t_st: 0.19800290479227298, phi_il: -0.09044205850552495, phi_k_st: 0.05247033772222758, phi_k_sw: -0.10113598310405174, phi_a_st: 0.14944770409951258, dphi_il: -0.43297541937092204, bias: 0.7928575447824283}
      stance_knee: {phi_k_st: -0.04484805776346759, dphi_k_st: -0.03733198694661935, bias: 0.05925537644211877}
      swing_knee: {phi_k_sw: 0.16851232234738076, dphi_k_sw: 0.03912285538580231, bias: -0.19019933392952465}
      stance_ankle: {phi_b: 0.11105053431157338, phi_k_st: -0.01835372445297272, phi_a_st: 0.14974906882297584, phi_a_sw: 0.16252357459423813, dphi_t_st: 0.05879012060597643, dphi_il: 0.10172710374971107, dphi_k_st: -0.1109511176872128, dphi_a_st: 0.02058567171357708, dphi_a_sw: 0.029746931451412204, bias: -0.3924890523243956}
      swing_ankle: {phi_a_sw: 0.08498445869351731, dphi_a_sw: 0.1763355213888165, bias: 0.018742145640787466}
      hip_adduction: {phi_a_st: 0.034926501667201154, dphi_a_st: 0.07374100111714879, phi_roll: 0.05207802167810059, phi_yaw: -0.05838092569711475, phi_add: 0.18051219672337096, dphi_roll: 0.40835612892015094, dphi_yaw: 0.07337698201228077, dphi_add: -0.0300650800234131, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9738117724310333, inter_leg: 1.0638801223254555, stance_knee: 1.0410908315560592, swing_knee: 1.0584446305808388, stance_ankle: 0.9852995455867516, swing_ankle: 0.9311635194665688, hip_adduction: 1.018249172886714}
    pd_gains:
      upper_body: {kp: 36.78044659796176, kd: 1.0887013024265302}
      inter_leg: {kp: 28.12612705849399, kd: 0.25974285484586723}
      stance_knee: {kp: 39.60896326571462, kd: 1.0727205795104169}
      swing_knee: {kp: 2.5598629726690985, kd: 0.04981937681462763}
      stance_ankle: {kp: 34.32891219619434, kd: 0.4316880204461867}
      swing_ankle: {kp: 6.60808953247876, kd: 0.3870307250965179}
      hip_adduction: {kp: 15.614028127555038, kd: 1.1453594360306074}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1130027793187351, phi_a_st: 0.05810637904649343, dphi_b: -0.1793773745558445, dphi_k_st: 0.15696766279933552, dphi_k_sw: 0.08658684638407446, dphi_a_st: 0.06594522881390656, bias: -0.26855479357719275}
      inter_leg: {phi_t_st: 0.1947714585542338, phi_il: -0.07207600829886214, phi_k_st: 0.02914486403152943, phi_k_sw: -0.11621378634166168, phi_a_st: 0.1481338123109373, dphi_il: -0.4227397230245864, bias: 0.8073418005055639}
      stance_knee: {phi_k_st: -0.013906015906968985, dphi_k_st: 0.02736332946594707, bias: 0.036813668688104234}
      swing_knee: {phi_k_sw: 0.1453183115158882, dphi_k_sw: 0.022276291079584544, bias: -0.20872765435223806}
      stance_ankle: {phi_b: 0.0944792512882374, phi_k_st: -0.013706283802544596, phi_a_st: 0.12977173856375865, phi_a_sw: 0.14098434570664337, dphi_t_st: 0.052882848073853475, dphi_il: 0.10301394036126638, dphi_k_st: -0.09790942795268634, dphi_a_st: 0.032142655752897126, dphi_a_sw: 0.030463988307667417, bias: -0.397042385625323}
      swing_ankle: {phi_a_sw: 0.07871936467694635, dphi_a_sw: 0.1236286993120125, bias: 0.015062529671303285}
      hip_adduction: {phi_a_st: 0.10944394648670448, dphi_a_st: 0.07222415486414609, phi_roll: 0.04339402468809599, phi_yaw: -0.08680020936374575, phi_add: 0.1845495618081105, dphi_roll: 0.384111649701202, dphi_yaw: 0.05874674442427818, dphi_add: -0.040459185217230936, bias: 0.17165179190832414}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938751366559155, inter_leg: 1.0871393479016307, stance_knee: 0.9913939362053058, swing_knee: 1.0875995512782393, stance_ankle: 0.9738219550892598, swing_ankle: 0.9395951445092681, hip_adduction: 1.058980051820289}
    pd_gains:
      upper_body: {kp: 36.7535845743109, kd: 1.1242319893363693}
      inter_leg: {kp: 28.18123076495731, kd: 0.26469459315862687}
      stance_knee: {kp: 39.60149955014863, kd: 1.1115065214037438}
      swing_knee: {kp: 2.5660550408482106, kd: 0.045774570998560686}
      stance_ankle: {kp: 34.327860634016865, kd: 0.41346820401482826}
      swing_ankle: {kp: 6.60677587922505, kd: 0.3891506342818304}
      hip_adduction: {kp: 15.570048782660363, kd: 1.1743170057004795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.125980423861796, phi_a_st: 0.06789248841741335, dphi_b: -0.1854710975120089, dphi_k_st: 0.16634728387440909, dphi_k_sw: 0.06278368101686595, dphi_a_st: -0.012427080299996647, bias: -0.2374243299976974}
      inter_leg: {phi_t_st: 0.2021614831740732, phi_il: -0.09128359255905219, phi_k_st: 0.05490486883748931, phi_k_sw: -0.11971538540998251, phi_a_st: 0.14969204100746786, dphi_il: -0.43877006998403145, bias: 0.7965748869366829}
      stance_knee: {phi_k_st: -0.050123219642663586, dphi_k_st: -0.032741012307488646, bias: 0.038107452166469644}
      swing_knee: {phi_k_sw: 0.1669619084702601, dphi_k_sw: 0.030086884913249193, bias: -0.190004049132062}
      stance_ankle: {phi_b: 0.08483567872138058, phi_k_st: -0.004538408660231181, phi_a_st: 0.1660309553972409, phi_a_sw: 0.15538155890459085, dphi_t_st: 0.0619867205968778, dphi_il: 0.1034124795308134, dphi_k_st: -0.08395477862404313, dphi_a_st: 0.020860595101635356, dphi_a_sw: 0.029253542029650272, bias: -0.4001195285664574}
      swing_ankle: {phi_a_sw: 0.08307315616188088, dphi_a_sw: 0.1474119585465689, bias: 0.018255390991654005}
      hip_adduction: {phi_a_st: 0.062103846581949326, dphi_a_st: 0.019648887979931973, phi_roll: 0.05723404170222418, phi_yaw: -0.060621580944762034, phi_add: 0.17030035143225, dphi_roll: 0.4076866790984475, dphi_yaw: 0.06272001049014111, dphi_add: -0.03397934813110065, bias: 0.15280337870079097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9588934154776978, inter_leg: 1.0235940116083024, stance_knee: 1.0374844249045216, swing_knee: 1.0725726891588947, stance_ankle: 0.9818522119369991, swing_ankle: 0.9372089742679386, hip_adduction: 1.0065049310431617}
    pd_gains:
      upper_body: {kp: 36.7708712343455, kd: 1.1117702853145164}
      inter_leg: {kp: 28.171087694574258, kd: 0.25379946701851985}
      stance_knee: {kp: 39.61429523318679, kd: 1.0946021975933342}
      swing_knee: {kp: 2.5869122324704885, kd: 0.057235366682318385}
      stance_ankle: {kp: 34.3299347065817, kd: 0.42412040819270813}
      swing_ankle: {kp: 6.614880328221927, kd: 0.3756439066219067}
      hip_adduction: {kp: 15.56418042510051, kd: 1.0925621695251144}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10732395774399535, phi_a_st: 0.0634104647957913, dphi_b: -0.16979757456382388, dphi_k_st: 0.1549791446353657, dphi_k_sw: 0.07073141446987623, dphi_a_st: 0.00797946992100675, bias: -0.29687953195481065}
      inter_leg: {phi_t_st: 0.1924291027157427, phi_il: -0.07575747051399151, phi_k_st: 0.03212710940234771, phi_k_sw: -0.1198286356932778, phi_a_st: 0.15720470607421957, dphi_il: -0.41836662284103887, bias: 0.8066977178101482}
      stance_knee: {phi_k_st: -0.05590918040707748, dphi_k_st: -0.045978948282850915, bias: 0.060086382610776104}
      swing_knee: {phi_k_sw: 0.13216916071240542, dphi_k_sw: 0.02923152464204919, bias: -0.17872220471841482}
      stance_ankle: {phi_b: 0.0851619559066235, phi_k_st: 0.015873525059561626, phi_a_st: 0.14702834974637483, phi_a_sw: 0.13256337120115064, dphi_t_st: 0.07617930050528306, dphi_il: 0.1101100127911149, dphi_k_st: -0.10018233278426436, dphi_a_st: 0.02504898075378207, dphi_a_sw: 0.03363891894319085, bias: -0.4043318617078631}
      swing_ankle: {phi_a_sw: 0.0753361788389577, dphi_a_sw: 0.12328649630978127, bias: 0.025342967687996473}
      hip_adduction: {phi_a_st: 0.10618001108202474, dphi_a_st: 0.04204006343594308, phi_roll: 0.0379825218226022, phi_yaw: -0.0820758117220259, phi_add: 0.1555793083160462, dphi_roll: 0.3889805915759652, dphi_yaw: 0.05332641727273396, dphi_add: -0.043701949503567136, bias: 0.17208612476249496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523372376943775, inter_leg: 1.0310260901980421, stance_knee: 0.9812345165667846, swing_knee: 1.0758070927929388, stance_ankle: 1.0071379677212404, swing_ankle: 0.937211482121294, hip_adduction: 1.022758598304387}
    pd_gains:
      upper_body: {kp: 36.74238817728636, kd: 1.0906641311272773}
      inter_leg: {kp: 28.176288415399778, kd: 0.24745805720587075}
      stance_knee: {kp: 39.6419565521766, kd: 1.0868465537371201}
      swing_knee: {kp: 2.621572286481235, kd: 0.04791549955005492}
      stance_ankle: {kp: 34.333117167835056, kd: 0.4065371415797619}
      swing_ankle: {kp: 6.619216616773477, kd: 0.41600709183838597}
      hip_adduction: {kp: 15.566835840134372, kd: 1.0865940822504514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12917160292027272, phi_a_st: 0.02627755143023855, dphi_b: -0.1862715239715119, dphi_k_st: 0.15173082625816434, dphi_k_sw: 0.06647336530130035, dphi_a_st: 0.04138136500655521, bias: -0.2392884007007131}
      inter_leg: {phi_t_st: 0.22197947573287732, phi_il: -0.09338502127898257, phi_k_st: 0.048914641782081124, phi_k_sw: -0.12761025527214312, phi_a_st: 0.13887809318593855, dphi_il: -0.42082628671601696, bias: 0.8043092653344027}
      stance_knee: {phi_k_st: -0.05333665869975096, dphi_k_st: -0.01873686344387565, bias: 0.032686986639388474}
      swing_knee: {phi_k_sw: 0.16618765010535483, dphi_k_sw: 0.03127881531074315, bias: -0.19584705106127853}
      stance_ankle: {phi_b: 0.1056391211492029, phi_k_st: -0.020674133227319452, phi_a_st: 0.16276729381836968, phi_a_sw: 0.15131208096276266, dphi_t_st: 0.06956455257368015, dphi_il: 0.09418239715488426, dphi_k_st: -0.13354960904674248, dphi_a_st: 0.030910422332692044, dphi_a_sw: 0.020557546288894245, bias: -0.3910247913752851}
      swing_ankle: {phi_a_sw: 0.07027714887073022, dphi_a_sw: 0.17338246226990495, bias: 0.030088172565189846}
      hip_adduction: {phi_a_st: 0.0056400513598686645, dphi_a_st: 0.0004544674545811922, phi_roll: 0.05310410638800466, phi_yaw: -0.08525524682659756, phi_add: 0.16484524416218607, dphi_roll: 0.367406510641406, dphi_yaw: 0.0606002996383359, dphi_add: -0.023733872353852294, bias: 0.16933216645848956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9459298101915438, inter_leg: 1.0724811633376903, stance_knee: 1.0179642413415082, swing_knee: 1.0425500042099896, stance_ankle: 0.9957115861046202, swing_ankle: 0.9174351807800217, hip_adduction: 1.049968094792037}
    pd_gains:
      upper_body: {kp: 36.73628224588843, kd: 1.1243030191245253}
      inter_leg: {kp: 28.133418477528146, kd: 0.2450147157924041}
      stance_knee: {kp: 39.589151939709865, kd: 1.080000759706672}
      swing_knee: {kp: 2.5873569519011377, kd: 0.05268918080552595}
      stance_ankle: {kp: 34.317943841389116, kd: 0.42868928850211485}
      swing_ankle: {kp: 6.605924493027192, kd: 0.41886556089483007}
      hip_adduction: {kp: 15.57019380397651, kd: 1.15671840619596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09962699310805133, phi_a_st: 0.06353572681918276, dphi_b: -0.19118909844293575, dphi_k_st: 0.16071307643290872, dphi_k_sw: 0.09271971045985206, dphi_a_st: 0.00013341649070245255, bias: -0.2841193791794086}
      inter_leg: {phi_t_st: 0.18568113652224946, phi_il: -0.08203093516235423, phi_k_st: 0.04072273115056565, phi_k_sw: -0.12099572253811101, phi_a_st: 0.10529586917695842, dphi_il: -0.44055951830119, bias: 0.8109590729639755}
      stance_knee: {phi_k_st: -0.03761603090088453, dphi_k_st: 0.044016651831028854, bias: 0.043433226440397696}
      swing_knee: {phi_k_sw: 0.17744607680171232, dphi_k_sw: -0.0034746487595357445, bias: -0.24067178913315798}
      stance_ankle: {phi_b: 0.08501018291158244, phi_k_st: 0.004480682707637141, phi_a_st: 0.17813973429732224, phi_a_sw: 0.14129470097978591, dphi_t_st: 0.06172100802761244, dphi_il: 0.09772206623816662, dphi_k_st: -0.08905318797658265, dphi_a_st: 0.0293153775229726, dphi_a_sw: 0.04184661848221683, bias: -0.41614502387128843}
      swing_ankle: {phi_a_sw: 0.02255913134809816, dphi_a_sw: 0.14518367479147992, bias: 0.043966501589994045}
      hip_adduction: {phi_a_st: 0.07331598235094361, dphi_a_st: 0.05373195250671491, phi_roll: 0.08390156267160576, phi_yaw: -0.08720859355767215, phi_add: 0.13622941192417845, dphi_roll: 0.3329799686204021, dphi_yaw: 0.07155829583379421, dphi_add: -0.005239417488088427, bias: 0.1490175211674765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9444353033025166, inter_leg: 1.0335857061743219, stance_knee: 1.041495447906155, swing_knee: 1.0565657577167156, stance_ankle: 0.9720908726015781, swing_ankle: 0.8894333116241226, hip_adduction: 1.0229839476346163}
    pd_gains:
      upper_body: {kp: 36.76698563107343, kd: 1.1190294542900356}
      inter_leg: {kp: 28.157145562866152, kd: 0.2562778600093142}
      stance_knee: {kp: 39.615139118399405, kd: 1.0845520583567432}
      swing_knee: {kp: 2.5533360062058645, kd: 0.061388989325474166}
      stance_ankle: {kp: 34.31526497641836, kd: 0.4094551238521755}
      swing_ankle: {kp: 6.625011468521311, kd: 0.39803921729661323}
      hip_adduction: {kp: 15.609167669733624, kd: 1.0800664505873212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12235220662055533, phi_a_st: 0.06441421581396127, dphi_b: -0.16388428122616766, dphi_k_st: 0.14706518116736655, dphi_k_sw: 0.058454613822113005, dphi_a_st: 0.04294377115055083, bias: -0.2989332963133476}
      inter_leg: {phi_t_st: 0.17845542727910502, phi_il: -0.069792626464302, phi_k_st: 0.06447795253546429, phi_k_sw: -0.12625254446314882, phi_a_st: 0.10283922734629543, dphi_il: -0.42649217835946307, bias: 0.7872858778644086}
      stance_knee: {phi_k_st: -0.03918852472782629, dphi_k_st: 0.01810107754981104, bias: 0.04970713788736965}
      swing_knee: {phi_k_sw: 0.12211232033583926, dphi_k_sw: 0.05515835736146225, bias: -0.2300895911853586}
      stance_ankle: {phi_b: 0.09991209197748051, phi_k_st: -0.020216215654772645, phi_a_st: 0.14672997969228463, phi_a_sw: 0.16560242409993245, dphi_t_st: 0.06444948092768496, dphi_il: 0.11040652128625549, dphi_k_st: -0.07862532185977511, dphi_a_st: 0.028319771040351913, dphi_a_sw: 0.04254211423593491, bias: -0.39306931843791004}
      swing_ankle: {phi_a_sw: 0.09127164941250576, dphi_a_sw: 0.15036845652058198, bias: 0.025649800092683465}
      hip_adduction: {phi_a_st: 0.0957166142515552, dphi_a_st: 0.011890258570995954, phi_roll: 0.057759839901220106, phi_yaw: -0.06793437790202482, phi_add: 0.17449749605041692, dphi_roll: 0.4005268867314888, dphi_yaw: 0.07099963201677147, dphi_add: -0.021501973379572183, bias: 0.152469186693386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436997966187145, inter_leg: 1.0737538091083798, stance_knee: 1.0279390476484953, swing_knee: 1.0793978377603897, stance_ankle: 0.9478806220843577, swing_ankle: 0.918589213721611, hip_adduction: 1.0551404605285546}
    pd_gains:
      upper_body: {kp: 36.773620584638586, kd: 1.1095985507391344}
      inter_leg: {kp: 28.167203512907502, kd: 0.2581843790089256}
      stance_knee: {kp: 39.61597442216299, kd: 1.09496950843344}
      swing_knee: {kp: 2.584878213159587, kd: 0.05187823284197311}
      stance_ankle: {kp: 34.330769140937264, kd: 0.4179535746697674}
      swing_ankle: {kp: 6.619853954630988, kd: 0.3881429911723181}
      hip_adduction: {kp: 15.655169190677258, kd: 1.1530105718115022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1052952344431574, phi_a_st: 0.05979903433866178, dphi_b: -0.15899536558124305, dphi_k_st: 0.16867244646656201, dphi_k_sw: 0.08712254598914934, dphi_a_st: 0.034901307352404626, bias: -0.3004819384021953}
      inter_leg: {phi_t_st: 0.1775909730260011, phi_il: -0.09484399482333572, phi_k_st: 0.035011435657445286, phi_k_sw: -0.08452794084494611, phi_a_st: 0.12029934427345369, dphi_il: -0.43356941206608174, bias: 0.7892646365699293}
      stance_knee: {phi_k_st: -0.051792017681553754, dphi_k_st: -0.02347168221730593, bias: 0.03380324912814579}
      swing_knee: {phi_k_sw: 0.12823387325080696, dphi_k_sw: 0.0031797859457404383, bias: -0.16475986796006611}
      stance_ankle: {phi_b: 0.06545212216664732, phi_k_st: -0.01803431519234859, phi_a_st: 0.14592426228028174, phi_a_sw: 0.14527467141435713, dphi_t_st: 0.045662298814776354, dphi_il: 0.09641032050542034, dphi_k_st: -0.1168544474921266, dphi_a_st: 0.01545655647775011, dphi_a_sw: 0.0296064294257999, bias: -0.41556892472110846}
      swing_ankle: {phi_a_sw: 0.02190885945671714, dphi_a_sw: 0.19260073988199286, bias: 0.031074462921879417}
      hip_adduction: {phi_a_st: 0.05117319010871652, dphi_a_st: 0.07230057666719276, phi_roll: 0.04583223013888618, phi_yaw: -0.0709790802655589, phi_add: 0.1562222637464874, dphi_roll: 0.359230400209255, dphi_yaw: 0.06569199119839833, dphi_add: -0.0335713979012186, bias: 0.17443025005618892}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465026445713283, inter_leg: 1.0958385798433845, stance_knee: 0.9953410503112555, swing_knee: 1.049191480440177, stance_ankle: 0.9674125868910316, swing_ankle: 0.9415779489342048, hip_adduction: 1.0616054304036042}
    pd_gains:
      upper_body: {kp: 36.738636928232424, kd: 1.113708653360399}
      inter_leg: {kp: 28.177385795931535, kd: 0.26066291012807385}
      stance_knee: {kp: 39.591312873530875, kd: 1.1282946621744883}
      swing_knee: {kp: 2.6187223124375323, kd: 0.03672916812575781}
      stance_ankle: {kp: 34.33209604245169, kd: 0.43494415379820073}
      swing_ankle: {kp: 6.672921228537673, kd: 0.38845595549350403}
      hip_adduction: {kp: 15.56800835234671, kd: 1.1701872788161103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13334829729532738, phi_a_st: 0.07841185209127176, dphi_b: -0.18709194131065188, dphi_k_st: 0.1701980453929918, dphi_k_sw: 0.061039999920534674, dphi_a_st: 0.030856318289339026, bias: -0.24762363055178796}
      inter_leg: {phi_t_st: 0.19594327117130556, phi_il: -0.06670570510455942, phi_k_st: 0.05369380580655064, phi_k_sw: -0.12667917168378046, phi_a_st: 0.1415348225403633, dphi_il: -0.36797498444590016, bias: 0.79717598697947}
      stance_knee: {phi_k_st: -0.051007899982601336, dphi_k_st: -0.03444457261088668, bias: 0.0576834188950426}
      swing_knee: {phi_k_sw: 0.16737564348539025, dphi_k_sw: 0.02226847846501135, bias: -0.20136097727951288}
      stance_ankle: {phi_b: 0.08638877773843966, phi_k_st: 0.01956665099735108, phi_a_st: 0.1547167216885999, phi_a_sw: 0.1632022917490731, dphi_t_st: 0.08340765412644963, dphi_il: 0.0968836102632724, dphi_k_st: -0.0836337201958052, dphi_a_st: 0.029885918725225762, dphi_a_sw: 0.028810737721984434, bias: -0.404935710760085}
      swing_ankle: {phi_a_sw: 0.027666081218646766, dphi_a_sw: 0.14905657131009398, bias: 0.03249011966939808}
      hip_adduction: {phi_a_st: 0.0697775806287803, dphi_a_st: 0.05318281100888591, phi_roll: 0.0447819844006257, phi_yaw: -0.07536818454653377, phi_add: 0.1635202251298129, dphi_roll: 0.3917918561330821, dphi_yaw: 0.05813026192631046, dphi_add: 0.02115604270619695, bias: 0.17245176993463554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9779279023109101, inter_leg: 1.0449138020242184, stance_knee: 1.0257172167293953, swing_knee: 1.0684093950996356, stance_ankle: 1.0009072192977069, swing_ankle: 0.917787128094902, hip_adduction: 1.0644708423635458}
    pd_gains:
      upper_body: {kp: 36.72078110286504, kd: 1.1195641342874927}
      inter_leg: {kp: 28.12554706860335, kd: 0.2490272296326468}
      stance_knee: {kp: 39.61043065361982, kd: 1.072332058265667}
      swing_knee: {kp: 2.559679946074108, kd: 0.07006998517252433}
      stance_ankle: {kp: 34.32875540738841, kd: 0.409622307432408}
      swing_ankle: {kp: 6.693314965166613, kd: 0.4000010955977056}
      hip_adduction: {kp: 15.649832181522704, kd: 1.1146649737759338}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10661729469230273, phi_a_st: 0.060094852890809194, dphi_b: -0.18659741633519503, dphi_k_st: 0.1416435989532975, dphi_k_sw: 0.09065114003973462, dphi_a_st: 0.0414252088724452, bias: -0.30499403372398387}
      inter_leg: {phi_t_st: 0.180162193134978, phi_il: -0.10424731089880843, phi_k_st: 0.04952847427234917, phi_k_sw: -0.09518567854949272, phi_a_st: 0.1736246746609066, dphi_il: -0.43246650315087054, bias: 0.7932797924921068}
      stance_knee: {phi_k_st: -0.033067305259946084, dphi_k_st: -0.02442385326470778, bias: 0.06725601991429539}
      swing_knee: {phi_k_sw: 0.10550835647052746, dphi_k_sw: 0.016717673625717425, bias: -0.2296342133479181}
      stance_ankle: {phi_b: 0.08375177980589607, phi_k_st: -0.013210045187551707, phi_a_st: 0.15606589024739304, phi_a_sw: 0.1679434921807247, dphi_t_st: 0.05339401495580756, dphi_il: 0.08516430926574393, dphi_k_st: -0.11072624110921962, dphi_a_st: 0.012814476634026592, dphi_a_sw: 0.03509942502604968, bias: -0.3844220266481647}
      swing_ankle: {phi_a_sw: 0.03262353729026078, dphi_a_sw: 0.19194254486708415, bias: 0.02666297185515}
      hip_adduction: {phi_a_st: 0.03257772614796557, dphi_a_st: 0.0714679597175757, phi_roll: 0.060992725223454156, phi_yaw: -0.062163116836690485, phi_add: 0.1582283791958568, dphi_roll: 0.4171216214406276, dphi_yaw: 0.0638804505288162, dphi_add: 0.029565706996487515, bias: 0.1748082454112986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412359746134351, inter_leg: 1.0759299772872388, stance_knee: 1.020000168728768, swing_knee: 1.0760905172721829, stance_ankle: 0.9600813306310224, swing_ankle: 0.9170359429836712, hip_adduction: 1.0606193470189804}
    pd_gains:
      upper_body: {kp: 36.78579507675105, kd: 1.1155784767372647}
      inter_leg: {kp: 28.16925699975409, kd: 0.25599045067824516}
      stance_knee: {kp: 39.608113024913884, kd: 1.0889682975391832}
      swing_knee: {kp: 2.5835776603145852, kd: 0.04485258053214342}
      stance_ankle: {kp: 34.330702690431444, kd: 0.41653461801324904}
      swing_ankle: {kp: 6.619500547451119, kd: 0.3930148427707964}
      hip_adduction: {kp: 15.658584006057964, kd: 1.1502962440621767}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.096900760348045, phi_a_st: 0.05944911042072313, dphi_b: -0.16833476801848926, dphi_k_st: 0.16678175854968924, dphi_k_sw: 0.09447082065717258, dphi_a_st: 0.02874722974445678, bias: -0.300764395627226}
      inter_leg: {phi_t_st: 0.18540903054343813, phi_il: -0.08682858375201019, phi_k_st: 0.04197222562587777, phi_k_sw: -0.08835930896249383, phi_a_st: 0.13950132292760817, dphi_il: -0.44141985053529015, bias: 0.7922181444933709}
      stance_knee: {phi_k_st: -0.05572302619344812, dphi_k_st: -0.03106529690483493, bias: 0.046843402283398346}
      swing_knee: {phi_k_sw: 0.11937452575802632, dphi_k_sw: -0.010333340311316188, bias: -0.17742217435734592}
      stance_ankle: {phi_b: 0.07388069474319019, phi_k_st: -0.021840568322350498, phi_a_st: 0.14567409193758382, phi_a_sw: 0.14743377521850004, dphi_t_st: 0.05195150331829103, dphi_il: 0.09383009787542952, dphi_k_st: -0.11945083426584464, dphi_a_st: 0.017151922070339012, dphi_a_sw: 0.0346184673964266, bias: -0.40671189812046477}
      swing_ankle: {phi_a_sw: 0.026737114071019984, dphi_a_sw: 0.18681649069564138, bias: 0.026865417332966452}
      hip_adduction: {phi_a_st: 0.05185103094751106, dphi_a_st: 0.07476367603585603, phi_roll: 0.04524088590817389, phi_yaw: -0.07207865372950822, phi_add: 0.1580968751001366, dphi_roll: 0.36087428668837174, dphi_yaw: 0.06207313853541841, dphi_add: -0.043106137382550466, bias: 0.1635204604042811}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.070875363062804, stance_knee: 1.0197561236571644, swing_knee: 1.0794215209514357, stance_ankle: 0.9571297144655937, swing_ankle: 0.9333705881423111, hip_adduction: 1.04866993023927}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1246967672884833}
      inter_leg: {kp: 28.170720272423726, kd: 0.25615977023568337}
      stance_knee: {kp: 39.62875958162228, kd: 1.109013750612884}
      swing_knee: {kp: 2.5764876924209035, kd: 0.044347126433121616}
      stance_ankle: {kp: 34.33198730288223, kd: 0.4145956779269477}
      swing_ankle: {kp: 6.618299193539823, kd: 0.38861982303224524}
      hip_adduction: {kp: 15.574573996790694, kd: 1.1536846694809855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10440042753038697, phi_a_st: 0.023582330385896157, dphi_b: -0.18532260472326945, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.06476874186604255, dphi_a_st: -0.012101740765187777, bias: -0.30014216028242235}
      inter_leg: {phi_t_st: 0.19800290479227298, phi_il: -0.08778145930124422, phi_k_st: 0.03830146048479421, phi_k_sw: -0.12424582382944267, phi_a_st: 0.12676301950110772, dphi_il: -0.43297541937092204, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.04484805776346759, dphi_k_st: -0.03733198694661935, bias: 0.046868410763145976}
      swing_knee: {phi_k_sw: 0.12011149246348182, dphi_k_sw: 0.03912285538580231, bias: -0.19019933392952465}
      stance_ankle: {phi_b: 0.11105053431157338, phi_k_st: 0.001033917788434973, phi_a_st: 0.1474646767305108, phi_a_sw: 0.1490788067008777, dphi_t_st: 0.05747304838547958, dphi_il: 0.10172710374971107, dphi_k_st: -0.080277144379732, dphi_a_st: 0.020931122840167612, dphi_a_sw: 0.0349736375230632, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.08498445869351731, dphi_a_sw: 0.1763355213888165, bias: 0.018742145640787466}
      hip_adduction: {phi_a_st: 0.060268047572089714, dphi_a_st: 0.013955315345506454, phi_roll: 0.0467750082789158, phi_yaw: -0.07022095988459964, phi_add: 0.15445147581397692, dphi_roll: 0.4087124533216673, dphi_yaw: 0.06564878172681118, dphi_add: -0.04183563017640391, bias: 0.16941534961403312}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950983329676, inter_leg: 1.078075440724139, stance_knee: 1.0197561236571644, swing_knee: 1.0723433811516465, stance_ankle: 0.967041214139173, swing_ankle: 0.8787549587593595, hip_adduction: 1.0508767023046095}
    pd_gains:
      upper_body: {kp: 36.776592564729384, kd: 1.1113143476085319}
      inter_leg: {kp: 28.170720272423726, kd: 0.25615977023568337}
      stance_knee: {kp: 39.63376665766899, kd: 1.090557504497869}
      swing_knee: {kp: 2.5764876924209035, kd: 0.04562021993581543}
      stance_ankle: {kp: 34.3247016077263, kd: 0.41896611817990487}
      swing_ankle: {kp: 6.612970667416763, kd: 0.3921273648907949}
      hip_adduction: {kp: 15.653993725391022, kd: 1.1536846694809855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10440042753038697, phi_a_st: 0.0577859200939409, dphi_b: -0.16172678169560528, dphi_k_st: 0.15402497827540657, dphi_k_sw: 0.06103913236797413, dphi_a_st: 0.0383503562630537, bias: -0.2468125679812813}
      inter_leg: {phi_t_st: 0.17992973783539057, phi_il: -0.08253721535129026, phi_k_st: 0.03830146048479421, phi_k_sw: -0.08672595377487283, phi_a_st: 0.12676301950110772, dphi_il: -0.4332640480297996, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.045864816970989986, dphi_k_st: -0.012123294549314701, bias: 0.046868410763145976}
      swing_knee: {phi_k_sw: 0.16995571840175883, dphi_k_sw: 0.0395743069005141, bias: -0.17088023754755544}
      stance_ankle: {phi_b: 0.07085200308380289, phi_k_st: 0.003673780851107424, phi_a_st: 0.1474646767305108, phi_a_sw: 0.1440775232402135, dphi_t_st: 0.04893341161502077, dphi_il: 0.09274730668497154, dphi_k_st: -0.11792503313973317, dphi_a_st: 0.020931122840167612, dphi_a_sw: 0.030768086904634392, bias: -0.40776635855257415}
      swing_ankle: {phi_a_sw: 0.027374981573090575, dphi_a_sw: 0.1954986920368457, bias: 0.030358561440958345}
      hip_adduction: {phi_a_st: 0.04621140877459772, dphi_a_st: 0.03492245143904913, phi_roll: 0.0467750082789158, phi_yaw: -0.07022095988459964, phi_add: 0.1794352282360879, dphi_roll: 0.39026065364622275, dphi_yaw: 0.07063778602011726, dphi_add: -0.01704899307284126, bias: 0.16159727185148454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712115862807033, inter_leg: 1.0688281948161422, stance_knee: 1.041820972376879, swing_knee: 1.0578572237321258, stance_ankle: 1.018388229857269, swing_ankle: 0.9151949602434926, hip_adduction: 1.0231253627150447}
    pd_gains:
      upper_body: {kp: 36.73537220117594, kd: 1.1201226881635462}
      inter_leg: {kp: 28.167266928762867, kd: 0.26410156481541586}
      stance_knee: {kp: 39.62595728319367, kd: 1.0860360490320546}
      swing_knee: {kp: 2.623208191691486, kd: 0.044311240460008956}
      stance_ankle: {kp: 34.335550999261045, kd: 0.42266060311347736}
      swing_ankle: {kp: 6.687184349538863, kd: 0.40274051263679966}
      hip_adduction: {kp: 15.656729280548854, kd: 1.1617956844792932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.06833250408088017, dphi_b: -0.15942311535228668, dphi_k_st: 0.14659162498765138, dphi_k_sw: 0.07931741961815672, dphi_a_st: 0.011431720625513602, bias: -0.26837316832934266}
      inter_leg: {phi_t_st: 0.18768272788943252, phi_il: -0.08572767486972478, phi_k_st: 0.06114010802757035, phi_k_sw: -0.1209528899782959, phi_a_st: 0.128508246420798, dphi_il: -0.38452653382191926, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.04906322254285079, dphi_k_st: -0.029386523025326874, bias: 0.035922499535100925}
      swing_knee: {phi_k_sw: 0.15365629510144724, dphi_k_sw: 0.03746859107263879, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.10862520156846694, phi_k_st: 0.0015941191821940114, phi_a_st: 0.16262076019050026, phi_a_sw: 0.12187540382168667, dphi_t_st: 0.06667560639615788, dphi_il: 0.11116562637287324, dphi_k_st: -0.09799371649284479, dphi_a_st: 0.036036755072914, dphi_a_sw: 0.02673729957766751, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.020184992226561338, dphi_a_sw: 0.15788103597005326, bias: 0.016351387100566897}
      hip_adduction: {phi_a_st: 0.027400194269423698, dphi_a_st: 0.037289889975206436, phi_roll: 0.05306882282185097, phi_yaw: -0.06774229743144525, phi_add: 0.15911967961334866, dphi_roll: 0.3869954984967475, dphi_yaw: 0.08998928184994391, dphi_add: 0.00026027435464495447, bias: 0.1736511185516547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9578622668554214, inter_leg: 1.081952828755904, stance_knee: 1.0250535200628537, swing_knee: 1.0605350073637865, stance_ankle: 0.9902409979395609, swing_ankle: 0.8691727546601439, hip_adduction: 1.043774098571936}
    pd_gains:
      upper_body: {kp: 36.765533791006476, kd: 1.127038093546686}
      inter_leg: {kp: 28.115872130157815, kd: 0.2538165811842678}
      stance_knee: {kp: 39.61829475457046, kd: 1.0945758612363055}
      swing_knee: {kp: 2.542680211395478, kd: 0.05286029098601597}
      stance_ankle: {kp: 34.33988854099785, kd: 0.4200575207771439}
      swing_ankle: {kp: 6.684844726916512, kd: 0.3587757298409965}
      hip_adduction: {kp: 15.605006012719723, kd: 1.1614957907412484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10150097366382153, phi_a_st: 0.06004825234603639, dphi_b: -0.1441537238685506, dphi_k_st: 0.16092902653386812, dphi_k_sw: 0.07435842937783625, dphi_a_st: 0.03457511925186668, bias: -0.2991479866089034}
      inter_leg: {phi_t_st: 0.19345390352443, phi_il: -0.08168317192834529, phi_k_st: 0.029052198517824552, phi_k_sw: -0.09969776355518341, phi_a_st: 0.14573229101224028, dphi_il: -0.39129543957650664, bias: 0.7989941305399948}
      stance_knee: {phi_k_st: -0.050218703737314345, dphi_k_st: -0.01357201680552477, bias: 0.053885343625041854}
      swing_knee: {phi_k_sw: 0.11391924666682485, dphi_k_sw: 0.003793613156398498, bias: -0.18853423556505447}
      stance_ankle: {phi_b: 0.09656203076210422, phi_k_st: -0.02029182519418073, phi_a_st: 0.16886329205256115, phi_a_sw: 0.15762258919688926, dphi_t_st: 0.04797525791953801, dphi_il: 0.1047514235414706, dphi_k_st: -0.11172060662828506, dphi_a_st: 0.03489727262605892, dphi_a_sw: 0.0182521221324922, bias: -0.41582084987371937}
      swing_ankle: {phi_a_sw: 0.02963887176268005, dphi_a_sw: 0.1570773462087764, bias: 0.033392013413093294}
      hip_adduction: {phi_a_st: 0.03733475340391023, dphi_a_st: 0.043501893004250274, phi_roll: 0.0462955496004654, phi_yaw: -0.08225046807194246, phi_add: 0.14964174272557565, dphi_roll: 0.4037252734637265, dphi_yaw: 0.05619381425646108, dphi_add: -0.025832628540537264, bias: 0.16849588666738846}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404592132036586, inter_leg: 1.0518421543648284, stance_knee: 0.979963709506757, swing_knee: 1.0654560108769726, stance_ankle: 0.9560653241177846, swing_ankle: 0.8752748161304822, hip_adduction: 1.05690602492102}
    pd_gains:
      upper_body: {kp: 36.745612058063436, kd: 1.1223964572928993}
      inter_leg: {kp: 28.166496404397456, kd: 0.2624457190170906}
      stance_knee: {kp: 39.619513330496105, kd: 1.0517630765048391}
      swing_knee: {kp: 2.571546870200879, kd: 0.03722519086976998}
      stance_ankle: {kp: 34.33496689871364, kd: 0.41372699288193154}
      swing_ankle: {kp: 6.61267550402811, kd: 0.4009768853593626}
      hip_adduction: {kp: 15.611908197834676, kd: 1.1528179250997541}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0995207690988276, phi_a_st: 0.06413535655648635, dphi_b: -0.1458494545542082, dphi_k_st: 0.17210966263485883, dphi_k_sw: 0.07329154782449995, dphi_a_st: 0.05737095952133786, bias: -0.28918449060442225}
      inter_leg: {phi_t_st: 0.2077527993838265, phi_il: -0.09077401465680165, phi_k_st: 0.054173415769367295, phi_k_sw: -0.10991582784285067, phi_a_st: 0.13575209966964005, dphi_il: -0.38393836301785444, bias: 0.8095434335755255}
      stance_knee: {phi_k_st: -0.026431895127256168, dphi_k_st: -0.016884181084940216, bias: 0.052688180067111505}
      swing_knee: {phi_k_sw: 0.13605511171517423, dphi_k_sw: 0.002849779196999878, bias: -0.17166577679308384}
      stance_ankle: {phi_b: 0.08603888166286301, phi_k_st: 0.005595229718649527, phi_a_st: 0.16167731457085546, phi_a_sw: 0.1471785200562817, dphi_t_st: 0.061454254208410476, dphi_il: 0.08821523072685798, dphi_k_st: -0.11340643308884378, dphi_a_st: 0.028746381397946847, dphi_a_sw: 0.03691428769810286, bias: -0.4091695216222949}
      swing_ankle: {phi_a_sw: 0.02553692717430437, dphi_a_sw: 0.14781738480902148, bias: 0.02822780188645061}
      hip_adduction: {phi_a_st: 0.04433392984779095, dphi_a_st: 0.03648957895979525, phi_roll: 0.05602754962911542, phi_yaw: -0.07551716022686564, phi_add: 0.17224133573405234, dphi_roll: 0.3597801599154088, dphi_yaw: 0.11815407527466419, dphi_add: -0.03428359329321019, bias: 0.15165904385881268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9474911993922817, inter_leg: 1.0759045659328483, stance_knee: 1.0398234284219827, swing_knee: 1.0653405262450077, stance_ankle: 0.9944996519774089, swing_ankle: 0.9227413772287199, hip_adduction: 1.0157348539769617}
    pd_gains:
      upper_body: {kp: 36.75812109569004, kd: 1.0888316688377269}
      inter_leg: {kp: 28.125392890787406, kd: 0.26083614027195373}
      stance_knee: {kp: 39.62560506309511, kd: 1.0686590331540395}
      swing_knee: {kp: 2.570783409732731, kd: 0.03828326134512639}
      stance_ankle: {kp: 34.327920317403276, kd: 0.42875643488789683}
      swing_ankle: {kp: 6.614713560462549, kd: 0.3856200418451701}
      hip_adduction: {kp: 15.60856529948239, kd: 1.1597047471452921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13317834804312825, phi_a_st: 0.058862324067657686, dphi_b: -0.1761368373720761, dphi_k_st: 0.16293821338268857, dphi_k_sw: 0.0841138314565025, dphi_a_st: -0.00093116465219336, bias: -0.26346877912052147}
      inter_leg: {phi_t_st: 0.18811963810065813, phi_il: -0.0771773448812117, phi_k_st: 0.025547461369511436, phi_k_sw: -0.10318229351648883, phi_a_st: 0.14424728096967185, dphi_il: -0.41380966816670806, bias: 0.8021305896999367}
      stance_knee: {phi_k_st: -0.04651005383594879, dphi_k_st: -0.04581992015808051, bias: 0.026631870515132425}
      swing_knee: {phi_k_sw: 0.16312353188067835, dphi_k_sw: 0.035121741974340266, bias: -0.21107651645576034}
      stance_ankle: {phi_b: 0.08898538266549098, phi_k_st: -0.008994343459405162, phi_a_st: 0.1383504901901334, phi_a_sw: 0.15211679652184823, dphi_t_st: 0.059081648845141985, dphi_il: 0.10461713559140806, dphi_k_st: -0.09458780976957201, dphi_a_st: 0.022950394692653024, dphi_a_sw: 0.020632805794283136, bias: -0.400269805044803}
      swing_ankle: {phi_a_sw: 0.08288376053835457, dphi_a_sw: 0.12570768929294066, bias: 0.01632356704659078}
      hip_adduction: {phi_a_st: 0.10546915258735293, dphi_a_st: 0.021908827707757764, phi_roll: 0.04332883076765233, phi_yaw: -0.06978008671587498, phi_add: 0.18346313760141517, dphi_roll: 0.4012530901969419, dphi_yaw: 0.06662862393073618, dphi_add: -0.03341646298340607, bias: 0.16304835300166323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9808581271772306, inter_leg: 1.0695104950540053, stance_knee: 1.011723858097007, swing_knee: 1.0553526612436863, stance_ankle: 1.0170340721131412, swing_ankle: 0.9335830033870951, hip_adduction: 1.0263698333040068}
    pd_gains:
      upper_body: {kp: 36.736156444629856, kd: 1.077413140253058}
      inter_leg: {kp: 28.170439962608537, kd: 0.2654701829245503}
      stance_knee: {kp: 39.613071681884534, kd: 1.0834183294193445}
      swing_knee: {kp: 2.627856834476458, kd: 0.043142165846986005}
      stance_ankle: {kp: 34.339135905713256, kd: 0.40734488258566615}
      swing_ankle: {kp: 6.610980540305992, kd: 0.3949504859486997}
      hip_adduction: {kp: 15.651441051620985, kd: 1.1360481971333323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1299327291855258, phi_a_st: 0.0711476151386325, dphi_b: -0.1614187141699589, dphi_k_st: 0.14649116214243224, dphi_k_sw: 0.08347934064176993, dphi_a_st: 0.025429830799986987, bias: -0.2736284255114795}
      inter_leg: {phi_t_st: 0.2087645589032054, phi_il: -0.09809299578791221, phi_k_st: 0.05411124437123066, phi_k_sw: -0.1271174561343958, phi_a_st: 0.1250026834754726, dphi_il: -0.39377909888622126, bias: 0.8146743240522853}
      stance_knee: {phi_k_st: -0.048212848580725054, dphi_k_st: -0.01425526536284609, bias: 0.025862849193785252}
      swing_knee: {phi_k_sw: 0.12823035828644633, dphi_k_sw: 0.01756951454256451, bias: -0.17460354354550645}
      stance_ankle: {phi_b: 0.10815530340619824, phi_k_st: 0.0012043803998772517, phi_a_st: 0.15168816098409743, phi_a_sw: 0.14812539225504, dphi_t_st: 0.05556220583759149, dphi_il: 0.0869942426760736, dphi_k_st: -0.09490416107577616, dphi_a_st: 0.03641704186928032, dphi_a_sw: 0.03170827487226121, bias: -0.4008837571396469}
      swing_ankle: {phi_a_sw: 0.04693954408981497, dphi_a_sw: 0.151961982444606, bias: 0.02682205544397718}
      hip_adduction: {phi_a_st: 0.041839305156713184, dphi_a_st: 0.0345365406581476, phi_roll: 0.05691173851190779, phi_yaw: -0.07056467173158787, phi_add: 0.15708827158580324, dphi_roll: 0.35595741140086967, dphi_yaw: 0.05222711665645464, dphi_add: 0.0013425431153612833, bias: 0.17828140110568572}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499368200603927, inter_leg: 1.0522108745280838, stance_knee: 1.0410706284435378, swing_knee: 1.0923284221958134, stance_ankle: 0.9720458555270604, swing_ankle: 0.9333705881423111, hip_adduction: 1.04866993023927}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1246967672884833}
      inter_leg: {kp: 28.159194774172995, kd: 0.2532551318287567}
      stance_knee: {kp: 39.62153426656047, kd: 1.1175431761338834}
      swing_knee: {kp: 2.57545927738612, kd: 0.0745097301039316}
      stance_ankle: {kp: 34.32235011795145, kd: 0.4145956779269477}
      swing_ankle: {kp: 6.6068608375929525, kd: 0.38861982303224524}
      hip_adduction: {kp: 15.574573996790694, kd: 1.1656810405541944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.023582330385896157, dphi_b: -0.14924050848599968, dphi_k_st: 0.14067094813117412, dphi_k_sw: 0.06476874186604255, dphi_a_st: -0.012101740765187777, bias: -0.2614953651318216}
      inter_leg: {phi_t_st: 0.19800290479227298, phi_il: -0.08448121842706018, phi_k_st: 0.056697293555912694, phi_k_sw: -0.12179687934979073, phi_a_st: 0.14944770409951258, dphi_il: -0.43297541937092204, bias: 0.7928575447824283}
      stance_knee: {phi_k_st: -0.04484805776346759, dphi_k_st: -0.0292744039072461, bias: 0.041051813066185314}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.03912285538580231, bias: -0.19019933392952465}
      stance_ankle: {phi_b: 0.11105053431157338, phi_k_st: 0.001033917788434973, phi_a_st: 0.14870194271907353, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.06037341024009853, dphi_il: 0.10172710374971107, dphi_k_st: -0.080277144379732, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.0349736375230632, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.08577532193832617, dphi_a_sw: 0.17889872586915387, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.060268047572089714, dphi_a_st: 0.013955315345506454, phi_roll: 0.05130128654412387, phi_yaw: -0.06738721538632696, phi_add: 0.18051219672337096, dphi_roll: 0.4087124533216673, dphi_yaw: 0.06564878172681118, dphi_add: -0.0300650800234131, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9677453762273958, inter_leg: 1.0702285725272656, stance_knee: 1.031169238077344, swing_knee: 1.0592185589624503, stance_ankle: 0.9808148008782956, swing_ankle: 0.9285950046475744, hip_adduction: 1.0156005288331538}
    pd_gains:
      upper_body: {kp: 36.778156263169286, kd: 1.0987364779906856}
      inter_leg: {kp: 28.130005677460996, kd: 0.2654015409641759}
      stance_knee: {kp: 39.605054255530824, kd: 1.0654997420024157}
      swing_knee: {kp: 2.5780440214710008, kd: 0.04089704912361761}
      stance_ankle: {kp: 34.32143920856115, kd: 0.42763167717497447}
      swing_ankle: {kp: 6.623099305594239, kd: 0.38310269230247374}
      hip_adduction: {kp: 15.606741733073155, kd: 1.1525969594727936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11810979480088234, phi_a_st: 0.05528319578548906, dphi_b: -0.175405632822513, dphi_k_st: 0.14698848550344115, dphi_k_sw: 0.08188447562553186, dphi_a_st: 0.06655290390567727, bias: -0.26567001117876854}
      inter_leg: {phi_t_st: 0.1967422988598407, phi_il: -0.07040623874297644, phi_k_st: 0.028334507852307376, phi_k_sw: -0.11408408852489658, phi_a_st: 0.15436798885071848, dphi_il: -0.42261768858426485, bias: 0.8088351665710678}
      stance_knee: {phi_k_st: -0.029031638496128297, dphi_k_st: 0.026010638373017307, bias: 0.037444811824163954}
      swing_knee: {phi_k_sw: 0.14592601481101208, dphi_k_sw: 0.0312600338923052, bias: -0.2055375795192948}
      stance_ankle: {phi_b: 0.09233654859447706, phi_k_st: -0.0049627465627151545, phi_a_st: 0.14265519532783796, phi_a_sw: 0.14856918474685551, dphi_t_st: 0.04559401893615805, dphi_il: 0.10780151892130288, dphi_k_st: -0.08637412997055637, dphi_a_st: 0.03136472449134137, dphi_a_sw: 0.025533408699330323, bias: -0.39813355480526885}
      swing_ankle: {phi_a_sw: 0.0715046871398986, dphi_a_sw: 0.1315825616650623, bias: 0.009008801276652548}
      hip_adduction: {phi_a_st: 0.11495145877523426, dphi_a_st: 0.06778055741543319, phi_roll: 0.04658227576748533, phi_yaw: -0.08022851387942075, phi_add: 0.17373497530083917, dphi_roll: 0.3804498869646648, dphi_yaw: 0.054411310373753526, dphi_add: -0.046790414252695665, bias: 0.16335278180757234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396569596500433, inter_leg: 1.0785678001729535, stance_knee: 0.9987682374285295, swing_knee: 1.0827858730809954, stance_ankle: 0.959893564576778, swing_ankle: 0.9414392839016874, hip_adduction: 1.0668814340575843}
    pd_gains:
      upper_body: {kp: 36.73881432623883, kd: 1.1273157895215087}
      inter_leg: {kp: 28.17526457211132, kd: 0.25911701965359707}
      stance_knee: {kp: 39.58978960907632, kd: 1.123454671778095}
      swing_knee: {kp: 2.563148712942725, kd: 0.04534966902819354}
      stance_ankle: {kp: 34.33504977499694, kd: 0.4266803575216978}
      swing_ankle: {kp: 6.612789844849512, kd: 0.39515015750742966}
      hip_adduction: {kp: 15.5776264302177, kd: 1.1653740141368503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12838629320646264, phi_a_st: 0.07319785701958707, dphi_b: -0.18301117329988417, dphi_k_st: 0.15753645776636027, dphi_k_sw: 0.07331910337741003, dphi_a_st: 0.04447619664729406, bias: -0.243483056913655}
      inter_leg: {phi_t_st: 0.18683696893046703, phi_il: -0.08312461121676298, phi_k_st: 0.05878044118938729, phi_k_sw: -0.12902670165408658, phi_a_st: 0.11639930111051972, dphi_il: -0.36633966600541734, bias: 0.787954230112064}
      stance_knee: {phi_k_st: -0.06282308167933595, dphi_k_st: -0.01005202111052071, bias: 0.046918829420814184}
      swing_knee: {phi_k_sw: 0.17395616719083523, dphi_k_sw: 0.025248709449848847, bias: -0.18754830054762373}
      stance_ankle: {phi_b: 0.07959680050245968, phi_k_st: 0.01135448356558683, phi_a_st: 0.17368519248122932, phi_a_sw: 0.1629814087622557, dphi_t_st: 0.07641308368954162, dphi_il: 0.09476997410720547, dphi_k_st: -0.0835460571637601, dphi_a_st: 0.03700872131243587, dphi_a_sw: 0.02816358696359085, bias: -0.41080631126933986}
      swing_ankle: {phi_a_sw: 0.0792848816339714, dphi_a_sw: 0.1520552020876056, bias: 0.019765400497013}
      hip_adduction: {phi_a_st: 0.04892463610604232, dphi_a_st: 0.048927207694116626, phi_roll: 0.05050502624752341, phi_yaw: -0.0729127626386382, phi_add: 0.16356997418637123, dphi_roll: 0.41303839663154146, dphi_yaw: 0.06744651485734532, dphi_add: 0.01507071073010149, bias: 0.15211676907167887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372148458432664, inter_leg: 1.078983581843284, stance_knee: 1.020865443057185, swing_knee: 1.0465294828627654, stance_ankle: 0.9797333482283863, swing_ankle: 0.8753698739523409, hip_adduction: 1.0397643657577829}
    pd_gains:
      upper_body: {kp: 36.718193431226304, kd: 1.073355100974116}
      inter_leg: {kp: 28.112754209219784, kd: 0.2507824821301321}
      stance_knee: {kp: 39.627509706095395, kd: 1.0891568729537038}
      swing_knee: {kp: 2.6110289432025224, kd: 0.0541857628844588}
      stance_ankle: {kp: 34.33451637873628, kd: 0.42132999308299823}
      swing_ankle: {kp: 6.626486035395123, kd: 0.35186864401480167}
      hip_adduction: {kp: 15.568676479039114, kd: 1.1777773914277745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09127767864745884, phi_a_st: 0.056380758598179856, dphi_b: -0.14396833259078362, dphi_k_st: 0.1490473622449089, dphi_k_sw: 0.08251461407287548, dphi_a_st: 0.023171967774535868, bias: -0.2445789630312581}
      inter_leg: {phi_t_st: 0.21074003788777998, phi_il: -0.07379946685497218, phi_k_st: 0.02988710059882732, phi_k_sw: -0.11734513540446546, phi_a_st: 0.1515417987944037, dphi_il: -0.40238408677602, bias: 0.8037981612969008}
      stance_knee: {phi_k_st: -0.03909156440082538, dphi_k_st: -0.010420701974077747, bias: 0.05704901927443483}
      swing_knee: {phi_k_sw: 0.16393288598826078, dphi_k_sw: 0.030911936083142445, bias: -0.1976504783974827}
      stance_ankle: {phi_b: 0.09479457031557176, phi_k_st: -0.016536148440381496, phi_a_st: 0.150427992272218, phi_a_sw: 0.1498752529451347, dphi_t_st: 0.05969842553458982, dphi_il: 0.0965677552908548, dphi_k_st: -0.11228019072688226, dphi_a_st: 0.031010132305211477, dphi_a_sw: 0.03264681342902678, bias: -0.40727762963258424}
      swing_ankle: {phi_a_sw: 0.019960196528647823, dphi_a_sw: 0.15318378679150574, bias: 0.007046637295666134}
      hip_adduction: {phi_a_st: 0.10624270214167683, dphi_a_st: 0.05542013002052548, phi_roll: 0.04569331298990746, phi_yaw: -0.06395294984254779, phi_add: 0.14392891783839304, dphi_roll: 0.36377975994839834, dphi_yaw: 0.059820813042255415, dphi_add: -0.03851558259491836, bias: 0.16053804413606135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371335157452044, inter_leg: 1.0836805237541147, stance_knee: 0.9993587036491538, swing_knee: 1.0799471969411736, stance_ankle: 0.9643063712486906, swing_ankle: 0.9452503797335712, hip_adduction: 1.0639903688382555}
    pd_gains:
      upper_body: {kp: 36.743100577185324, kd: 1.1306715375345746}
      inter_leg: {kp: 28.177332863390458, kd: 0.25808370709699213}
      stance_knee: {kp: 39.590346659908484, kd: 1.1274676094002714}
      swing_knee: {kp: 2.5646420431886563, kd: 0.04517414028738272}
      stance_ankle: {kp: 34.335584403891886, kd: 0.4236112156189588}
      swing_ankle: {kp: 6.607509917262128, kd: 0.39212460166837626}
      hip_adduction: {kp: 15.568332200384146, kd: 1.171588257657216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12283633684452623, phi_a_st: 0.07285764969169478, dphi_b: -0.18563346816629409, dphi_k_st: 0.16693437400479152, dphi_k_sw: 0.06986823478953459, dphi_a_st: 0.030144394082339876, bias: -0.24442368373844842}
      inter_leg: {phi_t_st: 0.20413403663257393, phi_il: -0.08584125190192236, phi_k_st: 0.056300870940037315, phi_k_sw: -0.11970291614755042, phi_a_st: 0.1275669173850417, dphi_il: -0.3711893094671144, bias: 0.7855603185287512}
      stance_knee: {phi_k_st: -0.04256761313132017, dphi_k_st: -0.02744941154641693, bias: 0.047691188684254864}
      swing_knee: {phi_k_sw: 0.17266660043271945, dphi_k_sw: 0.02634296540085819, bias: -0.19761124416319575}
      stance_ankle: {phi_b: 0.08201264754682171, phi_k_st: 0.008385868134073602, phi_a_st: 0.1632852088150124, phi_a_sw: 0.15478526911332574, dphi_t_st: 0.07718859994755176, dphi_il: 0.08643172532684754, dphi_k_st: -0.08307480971309987, dphi_a_st: 0.03850656227878729, dphi_a_sw: 0.03412371166892048, bias: -0.4006251685343629}
      swing_ankle: {phi_a_sw: 0.07661785980414196, dphi_a_sw: 0.14983251729940075, bias: 0.02309725133054632}
      hip_adduction: {phi_a_st: 0.050365091590556854, dphi_a_st: 0.05782231645593988, phi_roll: 0.05674029879182126, phi_yaw: -0.06671781502646061, phi_add: 0.1714538798525421, dphi_roll: 0.418032084673301, dphi_yaw: 0.05942334842038968, dphi_add: 0.02112645310036729, bias: 0.1463284409719548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9583203449568309, inter_leg: 1.0012730995523258, stance_knee: 1.0137626516852847, swing_knee: 1.0697261578354493, stance_ankle: 1.0018736407244282, swing_ankle: 0.9357082949384188, hip_adduction: 1.0564720631413034}
    pd_gains:
      upper_body: {kp: 36.7416417862122, kd: 1.1195970074626589}
      inter_leg: {kp: 28.156131514383066, kd: 0.2539266643607048}
      stance_knee: {kp: 39.57445359982894, kd: 1.1043362424153997}
      swing_knee: {kp: 2.620324552489198, kd: 0.038546978972500395}
      stance_ankle: {kp: 34.34073128575674, kd: 0.4125586145389476}
      swing_ankle: {kp: 6.6193694270554735, kd: 0.4150435128928895}
      hip_adduction: {kp: 15.545014113059931, kd: 1.091213355525499}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10336269291526988, phi_a_st: 0.017804087198279757, dphi_b: -0.15390404891844162, dphi_k_st: 0.17350021633067989, dphi_k_sw: 0.06168740224254223, dphi_a_st: 0.033111186163686496, bias: -0.24978634708884304}
      inter_leg: {phi_t_st: 0.18971100392589668, phi_il: -0.06780279373055313, phi_k_st: 0.02768034813484644, phi_k_sw: -0.12063257243274472, phi_a_st: 0.14262020200333939, dphi_il: -0.4262260144054972, bias: 0.8090496708720033}
      stance_knee: {phi_k_st: -0.045874582677573994, dphi_k_st: -0.032464465983684916, bias: 0.040879395720333694}
      swing_knee: {phi_k_sw: 0.14875547444413995, dphi_k_sw: 0.04332019742486334, bias: -0.1915496077061563}
      stance_ankle: {phi_b: 0.0741569621223795, phi_k_st: -0.011971855940969603, phi_a_st: 0.15923855064446726, phi_a_sw: 0.141298162910036, dphi_t_st: 0.0781318381158814, dphi_il: 0.10233971643334842, dphi_k_st: -0.09280381438357942, dphi_a_st: 0.03676203872298227, dphi_a_sw: 0.03697604536676504, bias: -0.4103692705937643}
      swing_ankle: {phi_a_sw: 0.07973832414606162, dphi_a_sw: 0.159418980350819, bias: 0.026667513667283847}
      hip_adduction: {phi_a_st: 0.007226107380811405, dphi_a_st: 0.0034807879293084465, phi_roll: 0.06537785072440196, phi_yaw: -0.08377147715323403, phi_add: 0.1670469653658864, dphi_roll: 0.40705557490858585, dphi_yaw: 0.08337873196824377, dphi_add: -0.02372651669923906, bias: 0.17905681567082926}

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
    learning_rates: {upper_body: 0.9718339424141021, inter_leg: 1.0238430533486211, stance_knee: 1.0181283629839266, swing_knee: 1.0696953703782777, stance_ankle: 1.019827283746351, swing_ankle: 0.8599447763170502, hip_adduction: 1.0276475540511367}
    pd_gains:
      upper_body: {kp: 36.75908694919518, kd: 1.0800748800237079}
      inter_leg: {kp: 28.127860169094156, kd: 0.29603880102820274}
      stance_knee: {kp: 39.56415696416146, kd: 1.112198302611212}
      swing_knee: {kp: 2.555459188325417, kd: 0.051010945122014276}
      stance_ankle: {kp: 34.32168042067415, kd: 0.4412183213782326}
      swing_ankle: {kp: 6.71052245640515, kd: 0.3613796952259465}
      hip_adduction: {kp: 15.625668522326395, kd: 1.130588370371788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344262653713868, phi_a_st: 0.0962801948447569, dphi_b: -0.21668563225538556, dphi_k_st: 0.12444112017377061, dphi_k_sw: 0.07872614028177541, dphi_a_st: 0.013080422521556927, bias: -0.26338467465159543}
      inter_leg: {phi_t_st: 0.24827460829669507, phi_il: -0.06835774242886654, phi_k_st: 0.0768289543292995, phi_k_sw: -0.0832798014414535, phi_a_st: 0.1583201554265711, dphi_il: -0.38741795065616713, bias: 0.7871308864034275}
      stance_knee: {phi_k_st: -0.07625799426099515, dphi_k_st: 0.003934773250825194, bias: 0.08213066405387973}
      swing_knee: {phi_k_sw: 0.10545300868168854, dphi_k_sw: 0.0046176930210527515, bias: -0.18955378004701776}
      stance_ankle: {phi_b: 0.09052558782351577, phi_k_st: -0.03418142505318712, phi_a_st: 0.14083743679724697, phi_a_sw: 0.13643930959089443, dphi_t_st: 0.04180087008831906, dphi_il: 0.0928691178927487, dphi_k_st: -0.11636500207040813, dphi_a_st: 0.03626955500331698, dphi_a_sw: 0.03172892741165084, bias: -0.3700875992357809}
      swing_ankle: {phi_a_sw: -0.02263282944068987, dphi_a_sw: 0.14156279221158058, bias: 0.07262146014906455}
      hip_adduction: {phi_a_st: 0.06451401448091383, dphi_a_st: 0.024464393378670925, phi_roll: 0.0037230005993443213, phi_yaw: -0.08017984148229353, phi_add: 0.1383442629778761, dphi_roll: 0.3629419266559828, dphi_yaw: 0.11129005438960776, dphi_add: 0.027875411193374763, bias: 0.16487946471407683}

winner_tournament_mean:
  sil: 75.66303593802851
checksum: 75a90255023d7245
