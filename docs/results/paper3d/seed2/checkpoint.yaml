lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 35
generation: 535
evaluations: 80250
generation_rows: 535
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594, 76.79395797708295, 76.71227497617825, 76.26248111503318, 75.75043936435485, 78.46803459865669, 77.16826373249474, 76.41850993832864, 76.46986026294327, 76.40251596138414, 76.8743561573685, 76.87924711672665, 76.48039568467246, 76.44869238664826, 75.9219228344134, 77.61032351598719, 77.07616797324978, 76.52889789479354, 77.403443166427, 75.95328022848585, 76.01979220222985, 77.1685915517181, 75.60592998335811, 76.72727849888054, 76.73475247748897, 76.49555223591906, 77.41490434786338]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528, 529, 530, 531, 532, 533, 534]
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
    learning_rates: {upper_body: 0.953562406780245, inter_leg: 1.0674522861866305, stance_knee: 0.9958356997008069, swing_knee: 1.0755478708246198, stance_ankle: 0.9649030362965614, swing_ankle: 0.9308277378955685, hip_adduction: 1.0469670860047433}
    pd_gains:
      upper_body: {kp: 36.7556103631954, kd: 1.1302682579665675}
      inter_leg: {kp: 28.18082476876906, kd: 0.25703471380304216}
      stance_knee: {kp: 39.63368092736102, kd: 1.1108544008172734}
      swing_knee: {kp: 2.5817511468546246, kd: 0.04794636402105757}
      stance_ankle: {kp: 34.31548675135481, kd: 0.41817958592510746}
      swing_ankle: {kp: 6.601681993326415, kd: 0.3869450808736736}
      hip_adduction: {kp: 15.575673893841198, kd: 1.1632361017333464}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13513254784220302, phi_a_st: 0.023193052643622505, dphi_b: -0.18524205722730588, dphi_k_st: 0.1694819014070812, dphi_k_sw: 0.06797587320789901, dphi_a_st: -0.010555032288756648, bias: -0.25881489208774505}
      inter_leg: {phi_t_st: 0.1983290513284984, phi_il: -0.08859134094831708, phi_k_st: 0.06583679096197669, phi_k_sw: -0.13113988789252307, phi_a_st: 0.1412031862637194, dphi_il: -0.43664144432387053, bias: 0.7960765151857003}
      stance_knee: {phi_k_st: -0.03579013496514383, dphi_k_st: -0.03924257002990017, bias: 0.04423168835679929}
      swing_knee: {phi_k_sw: 0.17724262355544745, dphi_k_sw: 0.04076010986890276, bias: -0.19027912981295794}
      stance_ankle: {phi_b: 0.10930602680576249, phi_k_st: 0.007748710786301098, phi_a_st: 0.17025238108673774, phi_a_sw: 0.15468310005435326, dphi_t_st: 0.05606384960849433, dphi_il: 0.10853633559603786, dphi_k_st: -0.08474087772159501, dphi_a_st: 0.034812186677787585, dphi_a_sw: 0.032888022339381005, bias: -0.4048882164660385}
      swing_ankle: {phi_a_sw: 0.08712115291926875, dphi_a_sw: 0.17281291726688042, bias: 0.02741228182452348}
      hip_adduction: {phi_a_st: 0.054523113256817884, dphi_a_st: 0.00327630333966779, phi_roll: 0.04874052338258109, phi_yaw: -0.06764839252361465, phi_add: 0.18116412466804424, dphi_roll: 0.40597688419083483, dphi_yaw: 0.07279090676628783, dphi_add: -0.030609151420567242, bias: 0.15925486882798923}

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
    learning_rates: {upper_body: 0.9506042605382834, inter_leg: 1.0783936626714037, stance_knee: 1.0214090393112931, swing_knee: 1.0395802032283814, stance_ankle: 0.9853317700608472, swing_ankle: 0.8994696425777032, hip_adduction: 1.0512278410830103}
    pd_gains:
      upper_body: {kp: 36.80125771767212, kd: 1.1163696374714205}
      inter_leg: {kp: 28.114917509200644, kd: 0.2347726303728128}
      stance_knee: {kp: 39.583309206524106, kd: 1.0967129112602176}
      swing_knee: {kp: 2.6001894348879446, kd: 0.04420717963285604}
      stance_ankle: {kp: 34.30763015759403, kd: 0.42372353988014555}
      swing_ankle: {kp: 6.600471516745827, kd: 0.42303104375342737}
      hip_adduction: {kp: 15.572241095533597, kd: 1.1681010895999757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08449621189165764, phi_a_st: 0.05489504369877264, dphi_b: -0.15391831285349508, dphi_k_st: 0.14048717719233922, dphi_k_sw: 0.058290328097852326, dphi_a_st: 0.02868624825805991, bias: -0.28402331792578167}
      inter_leg: {phi_t_st: 0.20145355540325902, phi_il: -0.055475820841196434, phi_k_st: 0.029522071941590778, phi_k_sw: -0.11844208686021393, phi_a_st: 0.1530544160961729, dphi_il: -0.4215119922600721, bias: 0.8074904444340888}
      stance_knee: {phi_k_st: -0.05392786315724712, dphi_k_st: -0.035672602866629814, bias: 0.053088056301620265}
      swing_knee: {phi_k_sw: 0.14071712232655437, dphi_k_sw: -0.012600563395709188, bias: -0.19603988998824878}
      stance_ankle: {phi_b: 0.09599728099889875, phi_k_st: -0.023464638237970546, phi_a_st: 0.14414812886067035, phi_a_sw: 0.14870603096542243, dphi_t_st: 0.048458330292930625, dphi_il: 0.09935233882689652, dphi_k_st: -0.09700562204071282, dphi_a_st: 0.013462516763468166, dphi_a_sw: 0.032839758796884576, bias: -0.4084150421003615}
      swing_ankle: {phi_a_sw: 0.010930480657603454, dphi_a_sw: 0.16620054462418551, bias: 0.046150067856955655}
      hip_adduction: {phi_a_st: 0.03155819878202012, dphi_a_st: 0.05913540727541692, phi_roll: 0.05082189425584704, phi_yaw: -0.08720529765041324, phi_add: 0.16694059393296592, dphi_roll: 0.36412766621266157, dphi_yaw: 0.06410011033817686, dphi_add: -0.010052462902008842, bias: 0.1649833719437203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567814379398697, inter_leg: 1.0123700572816758, stance_knee: 1.0148629753329979, swing_knee: 1.064032602627343, stance_ankle: 0.9460032233072809, swing_ankle: 0.9467869903686544, hip_adduction: 1.0764229232938582}
    pd_gains:
      upper_body: {kp: 36.74928088552115, kd: 1.115460547472357}
      inter_leg: {kp: 28.14878115578736, kd: 0.24874747528511768}
      stance_knee: {kp: 39.57095736946241, kd: 1.1045045841881842}
      swing_knee: {kp: 2.630256918075122, kd: 0.03922500716394888}
      stance_ankle: {kp: 34.31595771089996, kd: 0.453785482898433}
      swing_ankle: {kp: 6.6813774098012795, kd: 0.4089348001696557}
      hip_adduction: {kp: 15.551837738871175, kd: 1.1594731705516617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09252169286800342, phi_a_st: 0.05794084756994982, dphi_b: -0.1742595364582088, dphi_k_st: 0.18900357110393126, dphi_k_sw: 0.06553764585830836, dphi_a_st: 0.027474213003967272, bias: -0.2862094942596549}
      inter_leg: {phi_t_st: 0.1857449818398045, phi_il: -0.07034151590944672, phi_k_st: 0.030785088234531185, phi_k_sw: -0.12453587720803116, phi_a_st: 0.1399350809014913, dphi_il: -0.37620006532349, bias: 0.8316254138875323}
      stance_knee: {phi_k_st: -0.04530707732606659, dphi_k_st: -0.03242633591863961, bias: 0.04203256461110453}
      swing_knee: {phi_k_sw: 0.13618197865936738, dphi_k_sw: 0.00578193363705207, bias: -0.17931913323634574}
      stance_ankle: {phi_b: 0.09302452701783953, phi_k_st: 0.013100276600254642, phi_a_st: 0.16430319074872912, phi_a_sw: 0.14769224288809107, dphi_t_st: 0.07998123717906236, dphi_il: 0.11039117698123954, dphi_k_st: -0.07662404661084578, dphi_a_st: 0.021164208741679923, dphi_a_sw: 0.034446574484830614, bias: -0.4071928035191531}
      swing_ankle: {phi_a_sw: 0.034480032957968636, dphi_a_sw: 0.17190387476184288, bias: 0.02974679477707928}
      hip_adduction: {phi_a_st: 0.06597737033393053, dphi_a_st: 0.03909901592742574, phi_roll: 0.058636957659149995, phi_yaw: -0.0708134518456654, phi_add: 0.16787592723003544, dphi_roll: 0.38310345147877956, dphi_yaw: 0.07695180708481697, dphi_add: 0.011094169556557709, bias: 0.17733261953508186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9550430949133154, inter_leg: 1.0704836639577773, stance_knee: 0.990226157953934, swing_knee: 1.0762794083675797, stance_ankle: 0.9584063960584571, swing_ankle: 0.93030943900491, hip_adduction: 1.044711863809858}
    pd_gains:
      upper_body: {kp: 36.75558765900554, kd: 1.1217741051833585}
      inter_leg: {kp: 28.182021797975562, kd: 0.2617174318400993}
      stance_knee: {kp: 39.63024270534108, kd: 1.111116540591777}
      swing_knee: {kp: 2.5843612419533435, kd: 0.04443642986203133}
      stance_ankle: {kp: 34.312841483501536, kd: 0.41399516947806914}
      swing_ankle: {kp: 6.592763667252651, kd: 0.3768849773859849}
      hip_adduction: {kp: 15.575973766652666, kd: 1.169807641488584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1288186938632363, phi_a_st: 0.020261277998794073, dphi_b: -0.18166103823004237, dphi_k_st: 0.165449514459191, dphi_k_sw: 0.07022811473259837, dphi_a_st: -0.015184532387463945, bias: -0.25701241740131875}
      inter_leg: {phi_t_st: 0.19263960938210195, phi_il: -0.08819695112636841, phi_k_st: 0.06174397571709157, phi_k_sw: -0.1301329469952024, phi_a_st: 0.13491644613093948, dphi_il: -0.4363574255790088, bias: 0.8032274403918254}
      stance_knee: {phi_k_st: -0.0413013367828331, dphi_k_st: -0.04473119093542391, bias: 0.04081953548640066}
      swing_knee: {phi_k_sw: 0.16947905586806958, dphi_k_sw: 0.04104755010328258, bias: -0.1849267248072994}
      stance_ankle: {phi_b: 0.10812891663196907, phi_k_st: 0.0030943675217862763, phi_a_st: 0.17218809957188402, phi_a_sw: 0.14927779492788473, dphi_t_st: 0.05851310672347831, dphi_il: 0.1156273466094141, dphi_k_st: -0.08777169138978304, dphi_a_st: 0.034957965681551045, dphi_a_sw: 0.04250356400547422, bias: -0.39453862564111375}
      swing_ankle: {phi_a_sw: 0.09373155279815619, dphi_a_sw: 0.1768066277244982, bias: 0.026106155604375316}
      hip_adduction: {phi_a_st: 0.0561246605691394, dphi_a_st: 0.00033877278622621715, phi_roll: 0.047923251968670956, phi_yaw: -0.07000194495527355, phi_add: 0.18114163710755798, dphi_roll: 0.40837638365463685, dphi_yaw: 0.06973028220897536, dphi_add: -0.02868381502984998, bias: 0.1584021066033281}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336159769300759, inter_leg: 1.0682582432009506, stance_knee: 1.0136338655236063, swing_knee: 1.059667279737343, stance_ankle: 0.970712479215744, swing_ankle: 0.9252691026710232, hip_adduction: 1.0319166201937962}
    pd_gains:
      upper_body: {kp: 36.75296368991798, kd: 1.075401219880269}
      inter_leg: {kp: 28.183501644241034, kd: 0.23253808651964572}
      stance_knee: {kp: 39.624984015041676, kd: 1.099889044008225}
      swing_knee: {kp: 2.57880411413126, kd: 0.05997396487180395}
      stance_ankle: {kp: 34.31921838878141, kd: 0.44602394810687285}
      swing_ankle: {kp: 6.630443423897597, kd: 0.38877772190898446}
      hip_adduction: {kp: 15.579224568689147, kd: 1.160418555344797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13576187353491426, phi_a_st: 0.05794857353790899, dphi_b: -0.18718504278645356, dphi_k_st: 0.16707033428394613, dphi_k_sw: 0.07769969466982642, dphi_a_st: 0.04168307618154927, bias: -0.295090253806855}
      inter_leg: {phi_t_st: 0.19747268958431158, phi_il: -0.07184273390872525, phi_k_st: 0.07091451792588324, phi_k_sw: -0.1050740737771063, phi_a_st: 0.15014923407137237, dphi_il: -0.43908167321258895, bias: 0.8133591972166706}
      stance_knee: {phi_k_st: -0.03300936086532121, dphi_k_st: -0.048660197230415696, bias: 0.04565166403922284}
      swing_knee: {phi_k_sw: 0.18524340454739813, dphi_k_sw: 0.007916284786519295, bias: -0.2423274267895299}
      stance_ankle: {phi_b: 0.10212642262195956, phi_k_st: 0.006027369157403771, phi_a_st: 0.1566530883785186, phi_a_sw: 0.1578313034850267, dphi_t_st: 0.05784657281827446, dphi_il: 0.10808813009305632, dphi_k_st: -0.0825563531786674, dphi_a_st: 0.03663950232231422, dphi_a_sw: 0.029629599983088586, bias: -0.4156101502637158}
      swing_ankle: {phi_a_sw: 0.07714115340183579, dphi_a_sw: 0.17299493044091682, bias: 0.02909244000364229}
      hip_adduction: {phi_a_st: 0.06248993233905156, dphi_a_st: 0.010742847132006359, phi_roll: 0.030419040964706604, phi_yaw: -0.06410048631657991, phi_add: 0.16341285785332454, dphi_roll: 0.4085550792130431, dphi_yaw: 0.05931215242992492, dphi_add: -0.03590204683877563, bias: 0.16689637034692356}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9721977283693035, inter_leg: 1.0743168600080326, stance_knee: 1.0190279027456273, swing_knee: 1.0698433794013815, stance_ankle: 0.9593668296233351, swing_ankle: 0.9201017511595743, hip_adduction: 1.048072952808144}
    pd_gains:
      upper_body: {kp: 36.774005420006205, kd: 1.1202546901117034}
      inter_leg: {kp: 28.171155601646884, kd: 0.2547260364619562}
      stance_knee: {kp: 39.614324716769985, kd: 1.0784406583862005}
      swing_knee: {kp: 2.5870351560710634, kd: 0.043971521709095227}
      stance_ankle: {kp: 34.30086283424478, kd: 0.4088974884156403}
      swing_ankle: {kp: 6.6007152717109765, kd: 0.3758094869450232}
      hip_adduction: {kp: 15.651456861460376, kd: 1.1115224320876353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10180700353232523, phi_a_st: 0.07175355779809098, dphi_b: -0.17218014302332763, dphi_k_st: 0.1414064517092635, dphi_k_sw: 0.07005081447117775, dphi_a_st: 0.029838500911493378, bias: -0.277048200669861}
      inter_leg: {phi_t_st: 0.20570621834058925, phi_il: -0.09667858906617649, phi_k_st: 0.053143459604189515, phi_k_sw: -0.1288911779882272, phi_a_st: 0.13505164217456686, dphi_il: -0.43419079658078547, bias: 0.7986437016308284}
      stance_knee: {phi_k_st: -0.06393661212250934, dphi_k_st: -0.02757966944359189, bias: 0.05742988594302918}
      swing_knee: {phi_k_sw: 0.12584100249341862, dphi_k_sw: -0.011101802939378283, bias: -0.2490791113779545}
      stance_ankle: {phi_b: 0.08634730104156732, phi_k_st: -0.013182674428456151, phi_a_st: 0.15236624657408987, phi_a_sw: 0.16175695905253337, dphi_t_st: 0.04865344917510942, dphi_il: 0.09073769075428516, dphi_k_st: -0.10021431265805679, dphi_a_st: 0.037088227377215066, dphi_a_sw: 0.028552866600444527, bias: -0.399330453381123}
      swing_ankle: {phi_a_sw: 0.044720688567319415, dphi_a_sw: 0.19932002212892266, bias: 0.018750205946138673}
      hip_adduction: {phi_a_st: 0.05829694157356499, dphi_a_st: 0.07065589311729246, phi_roll: 0.05245526139007188, phi_yaw: -0.059033500436854354, phi_add: 0.15041351760901053, dphi_roll: 0.3848904244121967, dphi_yaw: 0.09119227034723108, dphi_add: -0.06079695373966886, bias: 0.16304426814119574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0363790511535236, stance_knee: 0.9952781566944605, swing_knee: 1.0794215209514357, stance_ankle: 0.9689897132519076, swing_ankle: 0.9395620294330664, hip_adduction: 1.0216083908741678}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1142567751609695}
      inter_leg: {kp: 28.139989391223445, kd: 0.2532551318287567}
      stance_knee: {kp: 39.64410422596639, kd: 1.0897126721100265}
      swing_knee: {kp: 2.57545927738612, kd: 0.04456514689675129}
      stance_ankle: {kp: 34.32235011795145, kd: 0.4257724154664711}
      swing_ankle: {kp: 6.613500640934817, kd: 0.38861982303224524}
      hip_adduction: {kp: 15.5769437839359, kd: 1.1656810405541944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12069305399417184, phi_a_st: 0.024278469474660128, dphi_b: -0.18445132065436715, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.06455473137601755, dphi_a_st: 0.04258419643356316, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.20335947112639025, phi_il: -0.0740858048892529, phi_k_st: 0.056697293555912694, phi_k_sw: -0.12424582382944267, phi_a_st: 0.15004482251239273, dphi_il: -0.4239353962441057, bias: 0.784417698896909}
      stance_knee: {phi_k_st: -0.05648994829659035, dphi_k_st: -0.03733198694661935, bias: 0.043885660399950774}
      swing_knee: {phi_k_sw: 0.12581212818552157, dphi_k_sw: 0.03562271274700749, bias: -0.1834145315954512}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: -0.014072844817403144, phi_a_st: 0.16028717434137876, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.07359401393614108, dphi_il: 0.10123289286097636, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02796443937842874, dphi_a_sw: 0.029644810711041823, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.02909157346902196, dphi_a_sw: 0.1763355213888165, bias: 0.031696122414413094}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.0031750876159597685, phi_roll: 0.06343134531245014, phi_yaw: -0.06738721538632696, phi_add: 0.16044414923157585, dphi_roll: 0.41387487216693314, dphi_yaw: 0.05696529108398263, dphi_add: -0.0004959627893989835, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9381459100871371, inter_leg: 1.064312981369607, stance_knee: 1.02961370719809, swing_knee: 1.087291632211683, stance_ankle: 0.9442328122155844, swing_ankle: 0.912867317972516, hip_adduction: 1.0565491880113411}
    pd_gains:
      upper_body: {kp: 36.771751197049795, kd: 1.127193208217506}
      inter_leg: {kp: 28.172379238162545, kd: 0.26199630969396165}
      stance_knee: {kp: 39.615911197721694, kd: 1.097609935818078}
      swing_knee: {kp: 2.5814753086288436, kd: 0.041845943222039585}
      stance_ankle: {kp: 34.324263923898144, kd: 0.405857527176631}
      swing_ankle: {kp: 6.620777101524386, kd: 0.3914903730292862}
      hip_adduction: {kp: 15.656991407344549, kd: 1.1637155476723162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10047977600609537, phi_a_st: 0.061695420586203725, dphi_b: -0.18151558944320081, dphi_k_st: 0.1738355353518038, dphi_k_sw: 0.06498755063988561, dphi_a_st: -0.021559243096503554, bias: -0.30789799307416704}
      inter_leg: {phi_t_st: 0.19735647663260472, phi_il: -0.08183534643332349, phi_k_st: 0.07295233057456779, phi_k_sw: -0.13943219847591834, phi_a_st: 0.13952127813611392, dphi_il: -0.4272652217555287, bias: 0.7899855390875672}
      stance_knee: {phi_k_st: -0.04326741773249963, dphi_k_st: -0.023249662688184004, bias: 0.028715721331910134}
      swing_knee: {phi_k_sw: 0.13493823076743552, dphi_k_sw: 0.0032755361536160126, bias: -0.1562696650534856}
      stance_ankle: {phi_b: 0.06573024456838696, phi_k_st: -0.023671388509749543, phi_a_st: 0.15936717727619532, phi_a_sw: 0.14231459646972636, dphi_t_st: 0.053131832598207585, dphi_il: 0.10390624433497757, dphi_k_st: -0.11770212298365246, dphi_a_st: 0.026107088280132168, dphi_a_sw: 0.02801223883617589, bias: -0.4157298112926901}
      swing_ankle: {phi_a_sw: 0.042975859733461436, dphi_a_sw: 0.14110753425543743, bias: 0.021596048799300972}
      hip_adduction: {phi_a_st: 0.05097962092656227, dphi_a_st: 0.08414329370344693, phi_roll: 0.03010359795282711, phi_yaw: -0.06328858585274551, phi_add: 0.16624950875651098, dphi_roll: 0.40702338086845813, dphi_yaw: 0.06951146008666621, dphi_add: -0.04139598404001982, bias: 0.1721603792474282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0207687173766995, stance_knee: 0.9883330489831534, swing_knee: 1.0370813998790753, stance_ankle: 0.9511808937226092, swing_ankle: 0.940543790915396, hip_adduction: 1.0305099258084252}
    pd_gains:
      upper_body: {kp: 36.724111310060806, kd: 1.10225802020434}
      inter_leg: {kp: 28.139989391223445, kd: 0.23485361356974604}
      stance_knee: {kp: 39.57470517761856, kd: 1.0897126721100265}
      swing_knee: {kp: 2.6283645624248884, kd: 0.05763811437652081}
      stance_ankle: {kp: 34.352277574246976, kd: 0.45549196420038435}
      swing_ankle: {kp: 6.621894688822713, kd: 0.40273594694134635}
      hip_adduction: {kp: 15.588533824893778, kd: 1.1150645825261076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12069305399417184, phi_a_st: 0.024278469474660128, dphi_b: -0.18445132065436715, dphi_k_st: 0.16396170452395753, dphi_k_sw: 0.07253045970177405, dphi_a_st: 0.04258419643356316, bias: -0.25935609671119186}
      inter_leg: {phi_t_st: 0.21229681412582982, phi_il: -0.06523216104369982, phi_k_st: 0.02889031958528847, phi_k_sw: -0.1235778084221498, phi_a_st: 0.14939476572400734, dphi_il: -0.40248439889431314, bias: 0.79254455201938}
      stance_knee: {phi_k_st: -0.041698271963269154, dphi_k_st: -0.02347458833165081, bias: 0.043885660399950774}
      swing_knee: {phi_k_sw: 0.12581212818552157, dphi_k_sw: 0.013524113951179787, bias: -0.1723658831114565}
      stance_ankle: {phi_b: 0.07288945974811527, phi_k_st: 0.007024008402671127, phi_a_st: 0.16028717434137876, phi_a_sw: 0.16725765649040447, dphi_t_st: 0.06255517124161496, dphi_il: 0.09916658884164208, dphi_k_st: -0.08459082754250831, dphi_a_st: 0.028085978499369002, dphi_a_sw: 0.029255541404085365, bias: -0.424873643644197}
      swing_ankle: {phi_a_sw: 0.06452254262141952, dphi_a_sw: 0.18228606895433463, bias: 0.031696122414413094}
      hip_adduction: {phi_a_st: 0.06757618440097829, dphi_a_st: 0.0031750876159597685, phi_roll: 0.06730559636742396, phi_yaw: -0.06877588750656105, phi_add: 0.15559304774085556, dphi_roll: 0.3646476276605221, dphi_yaw: 0.05696529108398263, dphi_add: -0.013020541475850324, bias: 0.16425930509406092}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428593091164085, inter_leg: 1.0163045356325968, stance_knee: 1.0211389129650028, swing_knee: 1.053623352453927, stance_ankle: 0.9954435461105786, swing_ankle: 0.9530831315732571, hip_adduction: 1.0167487708316776}
    pd_gains:
      upper_body: {kp: 36.723391702703914, kd: 1.0998156809346364}
      inter_leg: {kp: 28.11491871682213, kd: 0.2555057368655056}
      stance_knee: {kp: 39.64594937810863, kd: 1.1070177838682775}
      swing_knee: {kp: 2.6111695622197764, kd: 0.04465984740337538}
      stance_ankle: {kp: 34.34885406460493, kd: 0.4255534381854546}
      swing_ankle: {kp: 6.625691756067433, kd: 0.41929114485066127}
      hip_adduction: {kp: 15.572443304822265, kd: 1.0993291864381611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13068310002127248, phi_a_st: 0.06055573277615245, dphi_b: -0.19841603356493528, dphi_k_st: 0.1609782841809971, dphi_k_sw: 0.08344423042087497, dphi_a_st: 0.017444643202382985, bias: -0.24404774290393025}
      inter_leg: {phi_t_st: 0.2278554850154398, phi_il: -0.09071245457813679, phi_k_st: 0.05631438150600476, phi_k_sw: -0.1213662694586772, phi_a_st: 0.14116364402601936, dphi_il: -0.3967384910163702, bias: 0.80961669825406}
      stance_knee: {phi_k_st: -0.041978776089660025, dphi_k_st: 0.036491963749035045, bias: 0.046469101348347086}
      swing_knee: {phi_k_sw: 0.12157765584940484, dphi_k_sw: 0.0312610046423691, bias: -0.19529069834226256}
      stance_ankle: {phi_b: 0.10221656703806552, phi_k_st: -0.02047538300325843, phi_a_st: 0.15293317228730874, phi_a_sw: 0.14977258142971894, dphi_t_st: 0.05786707220918326, dphi_il: 0.0894454287137842, dphi_k_st: -0.10541051024596355, dphi_a_st: 0.0289889852608988, dphi_a_sw: 0.02101895215394295, bias: -0.39144842294982524}
      swing_ankle: {phi_a_sw: 0.016895871146982745, dphi_a_sw: 0.17674987873703712, bias: 0.008122563011579775}
      hip_adduction: {phi_a_st: 0.02014040184523201, dphi_a_st: 0.06101639534215852, phi_roll: 0.051434000122798695, phi_yaw: -0.060944491403025186, phi_add: 0.17252631704431054, dphi_roll: 0.36043940344333214, dphi_yaw: 0.08752974212661754, dphi_add: -0.002519350950107216, bias: 0.16606507240540025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9526373499349404, inter_leg: 1.06595403540264, stance_knee: 1.0224231048228969, swing_knee: 1.0343201937798139, stance_ankle: 0.975209485143856, swing_ankle: 0.9206336474630791, hip_adduction: 1.052707387565681}
    pd_gains:
      upper_body: {kp: 36.74873953610064, kd: 1.1233282141428966}
      inter_leg: {kp: 28.130515465219222, kd: 0.24405173453494589}
      stance_knee: {kp: 39.59971953021653, kd: 1.0942395160084135}
      swing_knee: {kp: 2.583493244757654, kd: 0.05110514291748255}
      stance_ankle: {kp: 34.30602612909627, kd: 0.4316192559847361}
      swing_ankle: {kp: 6.680039822284296, kd: 0.4256983369395316}
      hip_adduction: {kp: 15.56320868305161, kd: 1.1583716850783705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08148987339029401, phi_a_st: 0.07230905634668201, dphi_b: -0.19388133507965738, dphi_k_st: 0.16065158452142, dphi_k_sw: 0.08330707061527273, dphi_a_st: 0.02128101528926907, bias: -0.29062871263272366}
      inter_leg: {phi_t_st: 0.18149968532727745, phi_il: -0.08468745814363254, phi_k_st: 0.026527321536190886, phi_k_sw: -0.12550532005384638, phi_a_st: 0.12824144937708248, dphi_il: -0.4281353878884788, bias: 0.8265263426162127}
      stance_knee: {phi_k_st: -0.05653222080188801, dphi_k_st: 0.0009513541821082935, bias: 0.05243846009594557}
      swing_knee: {phi_k_sw: 0.13103421549806887, dphi_k_sw: -0.013359173582217559, bias: -0.2526580830669034}
      stance_ankle: {phi_b: 0.08978169871299306, phi_k_st: 0.015495311251573753, phi_a_st: 0.1829351440448432, phi_a_sw: 0.13946780837695563, dphi_t_st: 0.061086449139037956, dphi_il: 0.08015452006887673, dphi_k_st: -0.10246465805586825, dphi_a_st: 0.037083167395853, dphi_a_sw: 0.01668534062704502, bias: -0.4015926707467301}
      swing_ankle: {phi_a_sw: 0.02342158302763825, dphi_a_sw: 0.16055165740583988, bias: 0.03365964359833894}
      hip_adduction: {phi_a_st: 0.08881856542473911, dphi_a_st: 0.04722501124551366, phi_roll: 0.05631785581867737, phi_yaw: -0.07051101314928782, phi_add: 0.13945590052903853, dphi_roll: 0.41625734939028136, dphi_yaw: 0.11003636802866917, dphi_add: -0.002954438865164684, bias: 0.1536154487865665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554324919636075, inter_leg: 1.0857127792471555, stance_knee: 0.9832263019982386, swing_knee: 1.0572422803768122, stance_ankle: 1.0010646660638276, swing_ankle: 0.9480705475076934, hip_adduction: 1.0270314805278657}
    pd_gains:
      upper_body: {kp: 36.798085794576814, kd: 1.1149423453329164}
      inter_leg: {kp: 28.153439173233263, kd: 0.2513944175022167}
      stance_knee: {kp: 39.63029731616183, kd: 1.1009043167619406}
      swing_knee: {kp: 2.592221470699049, kd: 0.031955427535854466}
      stance_ankle: {kp: 34.29343177920522, kd: 0.410650654820462}
      swing_ankle: {kp: 6.618712418045915, kd: 0.42118943760676325}
      hip_adduction: {kp: 15.60890787048179, kd: 1.1175576927615318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0857454753735851, phi_a_st: 0.06250949892433544, dphi_b: -0.18984471120385304, dphi_k_st: 0.16044637575480794, dphi_k_sw: 0.0868173181713553, dphi_a_st: -0.0048382034593712365, bias: -0.2577918665363684}
      inter_leg: {phi_t_st: 0.21782034556578747, phi_il: -0.05740124504136501, phi_k_st: 0.041155547117849724, phi_k_sw: -0.14130044224020064, phi_a_st: 0.15968886658886644, dphi_il: -0.4068206935408345, bias: 0.8013455771666863}
      stance_knee: {phi_k_st: -0.03822054741429993, dphi_k_st: -0.04854794840380459, bias: 0.0280679604705781}
      swing_knee: {phi_k_sw: 0.12696386266055704, dphi_k_sw: 0.0374202123873984, bias: -0.1842862978720661}
      stance_ankle: {phi_b: 0.11167028561417021, phi_k_st: 0.008733081930955866, phi_a_st: 0.16620222423671244, phi_a_sw: 0.15746214163954442, dphi_t_st: 0.06589723758865798, dphi_il: 0.10597020331437464, dphi_k_st: -0.10928860518616235, dphi_a_st: 0.04374034017016902, dphi_a_sw: 0.020660789963663304, bias: -0.41559692594347225}
      swing_ankle: {phi_a_sw: 0.04353749547187005, dphi_a_sw: 0.2069657124723226, bias: 0.03252610079762189}
      hip_adduction: {phi_a_st: 0.04255019913748061, dphi_a_st: 0.05650335386283578, phi_roll: 0.05215490176795996, phi_yaw: -0.0755514741628626, phi_add: 0.15621891598179657, dphi_roll: 0.3783376094436406, dphi_yaw: 0.07556096323873215, dphi_add: -0.012887808929640011, bias: 0.16356029661110819}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360663985995605, inter_leg: 1.0477417943292877, stance_knee: 0.976597964017822, swing_knee: 1.0588678211002192, stance_ankle: 0.9953419025026514, swing_ankle: 0.9213390036338406, hip_adduction: 1.0275447307202707}
    pd_gains:
      upper_body: {kp: 36.76121883069609, kd: 1.1041884083239546}
      inter_leg: {kp: 28.17216117392322, kd: 0.2512811136022472}
      stance_knee: {kp: 39.6129282929692, kd: 1.102195273018664}
      swing_knee: {kp: 2.566056947074509, kd: 0.05405607809869992}
      stance_ankle: {kp: 34.334558640560246, kd: 0.4384139909914623}
      swing_ankle: {kp: 6.612314816738282, kd: 0.39713032117860836}
      hip_adduction: {kp: 15.639647524826525, kd: 1.1574270919837377}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1307936997797297, phi_a_st: 0.024975208139471513, dphi_b: -0.16318335336798193, dphi_k_st: 0.17263579222630915, dphi_k_sw: 0.07113898434950065, dphi_a_st: 0.036800796391150296, bias: -0.25705470079891635}
      inter_leg: {phi_t_st: 0.19786275091611136, phi_il: -0.0885979191460765, phi_k_st: 0.0268375158787516, phi_k_sw: -0.13150711085172861, phi_a_st: 0.1549325224159141, dphi_il: -0.410146161033609, bias: 0.7867952988474906}
      stance_knee: {phi_k_st: -0.050485250657990345, dphi_k_st: -0.02203593569797562, bias: 0.049493337127713734}
      swing_knee: {phi_k_sw: 0.16233645541496297, dphi_k_sw: 0.030108995697547103, bias: -0.17582060178389272}
      stance_ankle: {phi_b: 0.07852026052539675, phi_k_st: -0.032606097657072515, phi_a_st: 0.16129896019950682, phi_a_sw: 0.17080036647230984, dphi_t_st: 0.05208523156985473, dphi_il: 0.09758595866609908, dphi_k_st: -0.07333114007418605, dphi_a_st: 0.03864869776643023, dphi_a_sw: 0.03072358397893727, bias: -0.40327926845392725}
      swing_ankle: {phi_a_sw: 0.026120716689069602, dphi_a_sw: 0.20525276371081383, bias: 0.03537660588156037}
      hip_adduction: {phi_a_st: 0.04465703767077775, dphi_a_st: 0.004570824104836134, phi_roll: 0.05970385842101299, phi_yaw: -0.07600147747703874, phi_add: 0.1714741081045355, dphi_roll: 0.36397535728372327, dphi_yaw: 0.0681080581390363, dphi_add: -0.03836706066821195, bias: 0.1706868080419889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9499796362696833, inter_leg: 1.062488900878238, stance_knee: 1.015752765925762, swing_knee: 1.032405259798088, stance_ankle: 0.9770690203320609, swing_ankle: 0.9511221494058587, hip_adduction: 1.052061554582137}
    pd_gains:
      upper_body: {kp: 36.75666891984881, kd: 1.1156607042965831}
      inter_leg: {kp: 28.148231575910245, kd: 0.2514194996216337}
      stance_knee: {kp: 39.63249835778526, kd: 1.0940992427128224}
      swing_knee: {kp: 2.5852609421384565, kd: 0.04494175855013881}
      stance_ankle: {kp: 34.31848100251398, kd: 0.44384161501211256}
      swing_ankle: {kp: 6.61024199455653, kd: 0.38643591613113054}
      hip_adduction: {kp: 15.571189351373297, kd: 1.167956731830493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09037619916834934, phi_a_st: 0.0619432235756695, dphi_b: -0.19676504199606618, dphi_k_st: 0.1600449891327483, dphi_k_sw: 0.08456130761334092, dphi_a_st: 0.02163785946314601, bias: -0.29565938678297765}
      inter_leg: {phi_t_st: 0.2032205171832555, phi_il: -0.07688508353898191, phi_k_st: 0.0552955176357361, phi_k_sw: -0.12345622647958919, phi_a_st: 0.14503934687176226, dphi_il: -0.43082087343325015, bias: 0.8356394746428729}
      stance_knee: {phi_k_st: -0.04192736256481183, dphi_k_st: 0.007080388547010019, bias: 0.05666078558616371}
      swing_knee: {phi_k_sw: 0.12796395282368764, dphi_k_sw: -0.019360992188745898, bias: -0.1933005336309725}
      stance_ankle: {phi_b: 0.09761700527977726, phi_k_st: 0.009717421331942191, phi_a_st: 0.17801267417403704, phi_a_sw: 0.16654185256632612, dphi_t_st: 0.07473781572749338, dphi_il: 0.08002142029814169, dphi_k_st: -0.09266546131433266, dphi_a_st: 0.02806369618187263, dphi_a_sw: 0.01580623922320375, bias: -0.39098952034436085}
      swing_ankle: {phi_a_sw: 0.026693479792829107, dphi_a_sw: 0.1587807330702729, bias: 0.04017920560554552}
      hip_adduction: {phi_a_st: 0.07555854718048596, dphi_a_st: 0.042740718755593946, phi_roll: 0.06432012619719792, phi_yaw: -0.06843174735574603, phi_add: 0.1480868942890821, dphi_roll: 0.42278558616558476, dphi_yaw: 0.06849181498651583, dphi_add: 0.0025586601942446155, bias: 0.16227912356002064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9738322865305726, inter_leg: 1.0701933443991714, stance_knee: 1.0035948252695444, swing_knee: 1.062344367130913, stance_ankle: 0.9998044378569682, swing_ankle: 0.9009348346973501, hip_adduction: 1.039689189008315}
    pd_gains:
      upper_body: {kp: 36.7718709880415, kd: 1.13325325083671}
      inter_leg: {kp: 28.147362425008556, kd: 0.2620758189574969}
      stance_knee: {kp: 39.63023670102011, kd: 1.1086069919411792}
      swing_knee: {kp: 2.5682047700935375, kd: 0.05380173654306018}
      stance_ankle: {kp: 34.32895323954861, kd: 0.4209350018791955}
      swing_ankle: {kp: 6.610116542119726, kd: 0.38997271528874816}
      hip_adduction: {kp: 15.596848434855527, kd: 1.1630350991812661}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11640429247708393, phi_a_st: 0.052622863930630266, dphi_b: -0.14219437293290477, dphi_k_st: 0.1563808603187319, dphi_k_sw: 0.06021752647723047, dphi_a_st: 0.03012331029224073, bias: -0.2543604886596708}
      inter_leg: {phi_t_st: 0.2038144752534719, phi_il: -0.09738829839934317, phi_k_st: 0.05420957621920094, phi_k_sw: -0.10841807612069243, phi_a_st: 0.14337107615003566, dphi_il: -0.4226004055771444, bias: 0.8099636656144802}
      stance_knee: {phi_k_st: -0.0551375637495349, dphi_k_st: -0.04024842685488927, bias: 0.04479105414548895}
      swing_knee: {phi_k_sw: 0.10660537532451057, dphi_k_sw: 0.05980608783011067, bias: -0.19747920070135697}
      stance_ankle: {phi_b: 0.1135459361630168, phi_k_st: 0.004284204991270189, phi_a_st: 0.1524946337413237, phi_a_sw: 0.14878892895405482, dphi_t_st: 0.06512991534711236, dphi_il: 0.09265646636678823, dphi_k_st: -0.07398606933767181, dphi_a_st: 0.032282970105604415, dphi_a_sw: 0.037052534941753215, bias: -0.40406772490674847}
      swing_ankle: {phi_a_sw: 0.0966948260587361, dphi_a_sw: 0.14169869149687445, bias: 0.0035061608643095835}
      hip_adduction: {phi_a_st: 0.041606571657782414, dphi_a_st: 0.06145259737859238, phi_roll: 0.04214421146512164, phi_yaw: -0.05502164325552748, phi_add: 0.1835731570927809, dphi_roll: 0.40609001754110374, dphi_yaw: 0.06874262114643746, dphi_add: -0.03265713678319675, bias: 0.16699677509999752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9529835302662546, inter_leg: 1.066886672276245, stance_knee: 1.020457479264876, swing_knee: 1.0368441901999095, stance_ankle: 1.0156871128368605, swing_ankle: 0.9225201937857821, hip_adduction: 1.0322101840047997}
    pd_gains:
      upper_body: {kp: 36.78748890189088, kd: 1.1172214327063956}
      inter_leg: {kp: 28.148355118425208, kd: 0.2674117641006778}
      stance_knee: {kp: 39.61641203646505, kd: 1.0786816989648556}
      swing_knee: {kp: 2.625918071065854, kd: 0.0489143224097977}
      stance_ankle: {kp: 34.34198071964187, kd: 0.39998453211363777}
      swing_ankle: {kp: 6.630290422179333, kd: 0.43072604292897904}
      hip_adduction: {kp: 15.582512432096138, kd: 1.1715180279148263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08395583891388778, phi_a_st: 0.07834452675700666, dphi_b: -0.15715202416845844, dphi_k_st: 0.20112954026793944, dphi_k_sw: 0.0937626127462204, dphi_a_st: 0.01938248961806871, bias: -0.3042902082882033}
      inter_leg: {phi_t_st: 0.2114419002954317, phi_il: -0.07792363394074465, phi_k_st: 0.02947972757951898, phi_k_sw: -0.11688599736034766, phi_a_st: 0.12385197112298087, dphi_il: -0.39221984847349034, bias: 0.8130486764187261}
      stance_knee: {phi_k_st: -0.04384098421715135, dphi_k_st: -0.03001044422878541, bias: 0.049182657249383456}
      swing_knee: {phi_k_sw: 0.1275313656441955, dphi_k_sw: 0.021217604765640236, bias: -0.19421707795539409}
      stance_ankle: {phi_b: 0.10195421975010245, phi_k_st: -0.027142044801426426, phi_a_st: 0.14618595164898593, phi_a_sw: 0.15295500260779407, dphi_t_st: 0.05180466388847852, dphi_il: 0.08058792376268262, dphi_k_st: -0.11138104104786697, dphi_a_st: 0.03758113159215302, dphi_a_sw: 0.018580375034634177, bias: -0.40411717522526563}
      swing_ankle: {phi_a_sw: 0.07262219212300818, dphi_a_sw: 0.1780592302084823, bias: 0.027531929967757968}
      hip_adduction: {phi_a_st: 0.04406254316270074, dphi_a_st: 0.016303722087342428, phi_roll: 0.04957745255729766, phi_yaw: -0.07012499592861074, phi_add: 0.1578801001427414, dphi_roll: 0.4118760282070284, dphi_yaw: 0.06747240730810342, dphi_add: -0.006828266278627581, bias: 0.17424120671791657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390347406628571, inter_leg: 1.0733798346817183, stance_knee: 0.9930414143170609, swing_knee: 1.0747236976078383, stance_ankle: 1.0008492117168166, swing_ankle: 0.908702339047359, hip_adduction: 1.0521160493387092}
    pd_gains:
      upper_body: {kp: 36.77188519889209, kd: 1.1274892280298445}
      inter_leg: {kp: 28.110395018105343, kd: 0.26307327161252775}
      stance_knee: {kp: 39.63211991847627, kd: 1.106672751240696}
      swing_knee: {kp: 2.57817852110989, kd: 0.04284743001456727}
      stance_ankle: {kp: 34.30005359858144, kd: 0.4068758000117218}
      swing_ankle: {kp: 6.685412491335828, kd: 0.3925593593224492}
      hip_adduction: {kp: 15.577068865445392, kd: 1.1033648761318489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10121155647262914, phi_a_st: 0.07007736238021045, dphi_b: -0.17871604944369032, dphi_k_st: 0.1698218642240901, dphi_k_sw: 0.05728637624502597, dphi_a_st: 0.030497356496227278, bias: -0.26431513120728817}
      inter_leg: {phi_t_st: 0.2000373874213758, phi_il: -0.06689757796648547, phi_k_st: 0.05351875480904485, phi_k_sw: -0.12022080865511729, phi_a_st: 0.15531521551363564, dphi_il: -0.43934731891774204, bias: 0.7802895418989005}
      stance_knee: {phi_k_st: -0.06130865734310097, dphi_k_st: -0.044918791203895476, bias: 0.041123893670584694}
      swing_knee: {phi_k_sw: 0.10062701756571331, dphi_k_sw: 0.023103866150145556, bias: -0.23321934039094316}
      stance_ankle: {phi_b: 0.09142006765916758, phi_k_st: -0.004418279864410268, phi_a_st: 0.1527074311573193, phi_a_sw: 0.142127466364465, dphi_t_st: 0.060688058246546925, dphi_il: 0.09576585642412903, dphi_k_st: -0.11262207891905807, dphi_a_st: 0.038230724645860616, dphi_a_sw: 0.028136629411310888, bias: -0.4168118740227233}
      swing_ankle: {phi_a_sw: 0.09696248242892348, dphi_a_sw: 0.19667053696628833, bias: 0.024695439430316515}
      hip_adduction: {phi_a_st: 0.05985215471017153, dphi_a_st: 0.0559251664372817, phi_roll: 0.04850581663863078, phi_yaw: -0.06266843671664182, phi_add: 0.18134083894351602, dphi_roll: 0.38374127117368256, dphi_yaw: 0.08608857913300146, dphi_add: -0.04998733573831106, bias: 0.1392256796892435}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9695021394815942, inter_leg: 1.0692691554173863, stance_knee: 1.0100131076863104, swing_knee: 1.0680948573488638, stance_ankle: 1.0124800845387174, swing_ankle: 0.8937617568135406, hip_adduction: 1.0262521082597413}
    pd_gains:
      upper_body: {kp: 36.768567210962594, kd: 1.1336861898491286}
      inter_leg: {kp: 28.168755754602973, kd: 0.2642085499974604}
      stance_knee: {kp: 39.62495763272171, kd: 1.088154398598993}
      swing_knee: {kp: 2.576222059541779, kd: 0.04400924522666663}
      stance_ankle: {kp: 34.35093265495993, kd: 0.3991437755560496}
      swing_ankle: {kp: 6.61592697939266, kd: 0.3985730915796405}
      hip_adduction: {kp: 15.660559144143376, kd: 1.1679397625927128}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09203677145576744, phi_a_st: 0.023477297384028373, dphi_b: -0.14866339136157086, dphi_k_st: 0.1432677325530274, dphi_k_sw: 0.06703436754126357, dphi_a_st: -0.01839876162110957, bias: -0.2703296370510091}
      inter_leg: {phi_t_st: 0.20950816950257115, phi_il: -0.0781448883314018, phi_k_st: 0.06380911359726518, phi_k_sw: -0.124275304845697, phi_a_st: 0.13523052971243557, dphi_il: -0.42621046952084657, bias: 0.7949395417423412}
      stance_knee: {phi_k_st: -0.045369035736663406, dphi_k_st: 0.02290079113661463, bias: 0.04778339239650166}
      swing_knee: {phi_k_sw: 0.120554847011613, dphi_k_sw: 0.015574614610719744, bias: -0.19146724437262072}
      stance_ankle: {phi_b: 0.11459739263279271, phi_k_st: -0.012477249934898765, phi_a_st: 0.1623087952266848, phi_a_sw: 0.14828411649163867, dphi_t_st: 0.04734211108451694, dphi_il: 0.10318707523525798, dphi_k_st: -0.08306694101977843, dphi_a_st: 0.02372690586256717, dphi_a_sw: 0.012817957449215545, bias: -0.4067778828843589}
      swing_ankle: {phi_a_sw: 0.04358562418107951, dphi_a_sw: 0.1554532728332562, bias: 0.022636751808513742}
      hip_adduction: {phi_a_st: 0.031134835773064008, dphi_a_st: 0.03851411683350555, phi_roll: 0.036670158733960866, phi_yaw: -0.06670834404181346, phi_add: 0.16348688466370753, dphi_roll: 0.413446659305689, dphi_yaw: 0.05092150408078773, dphi_add: -0.02281921388550782, bias: 0.16384574436335758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9370484940296064, inter_leg: 1.0374548600377573, stance_knee: 0.9945740859416227, swing_knee: 1.0542383768261026, stance_ankle: 0.9955437168068232, swing_ankle: 0.9376782942935818, hip_adduction: 1.0245837880817117}
    pd_gains:
      upper_body: {kp: 36.735401269591605, kd: 1.0825496433152553}
      inter_leg: {kp: 28.15338894050065, kd: 0.25752193397609613}
      stance_knee: {kp: 39.64896115493966, kd: 1.089627927152707}
      swing_knee: {kp: 2.610139865026527, kd: 0.044025080371130024}
      stance_ankle: {kp: 34.333393973835385, kd: 0.43111828864676305}
      swing_ankle: {kp: 6.62926292110079, kd: 0.39596749772609807}
      hip_adduction: {kp: 15.583701082047648, kd: 1.1160749216253172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1251514428349096, phi_a_st: 0.028334754541483636, dphi_b: -0.1930074143638619, dphi_k_st: 0.16879958133873338, dphi_k_sw: 0.06200212464343917, dphi_a_st: 0.034781399662497034, bias: -0.24805065271228527}
      inter_leg: {phi_t_st: 0.2092136271273697, phi_il: -0.06609761264066252, phi_k_st: 0.03586594402045547, phi_k_sw: -0.1280436709537585, phi_a_st: 0.15014696758283633, dphi_il: -0.4234984977166899, bias: 0.7848770493788619}
      stance_knee: {phi_k_st: -0.04898212842860583, dphi_k_st: -0.028131932412383456, bias: 0.05092415424861796}
      swing_knee: {phi_k_sw: 0.13251268184709764, dphi_k_sw: 0.04016227682532669, bias: -0.1838798670499064}
      stance_ankle: {phi_b: 0.08508373866934053, phi_k_st: -0.004597291713463202, phi_a_st: 0.15890943680470798, phi_a_sw: 0.16482750881938563, dphi_t_st: 0.06393724411674587, dphi_il: 0.09818684034334295, dphi_k_st: -0.07290608671919022, dphi_a_st: 0.03559210803836042, dphi_a_sw: 0.005011936717325693, bias: -0.42370581164789867}
      swing_ankle: {phi_a_sw: 0.08349576797053464, dphi_a_sw: 0.18291755990679298, bias: 0.0292577668636004}
      hip_adduction: {phi_a_st: 0.06973705288980254, dphi_a_st: 0.012811563912304858, phi_roll: 0.06845337554513783, phi_yaw: -0.08461930589989404, phi_add: 0.16908095234165024, dphi_roll: 0.36729784614974204, dphi_yaw: 0.061403351990546536, dphi_add: -0.022797830503320828, bias: 0.17603538135612806}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943622678015873, inter_leg: 1.0739565814740175, stance_knee: 1.045663877641768, swing_knee: 1.0682771437536505, stance_ankle: 1.0118941064962994, swing_ankle: 0.9017503787928871, hip_adduction: 1.0244511339184321}
    pd_gains:
      upper_body: {kp: 36.74818874763489, kd: 1.1185261009580516}
      inter_leg: {kp: 28.115202043424386, kd: 0.2695306999582096}
      stance_knee: {kp: 39.62786641326752, kd: 1.112924039978939}
      swing_knee: {kp: 2.599994839794765, kd: 0.05548385814467071}
      stance_ankle: {kp: 34.33370897435682, kd: 0.42395235011713256}
      swing_ankle: {kp: 6.678524597741208, kd: 0.3891450141696245}
      hip_adduction: {kp: 15.572281838608914, kd: 1.1679316066445815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11119654636117018, phi_a_st: 0.056102316575097386, dphi_b: -0.15062587566433083, dphi_k_st: 0.17025517613446123, dphi_k_sw: 0.07033097449942093, dphi_a_st: 0.022719564758808704, bias: -0.29004042081990755}
      inter_leg: {phi_t_st: 0.18287590526860303, phi_il: -0.09178190388899209, phi_k_st: 0.03114695263605806, phi_k_sw: -0.12368128728639767, phi_a_st: 0.15087715479803027, dphi_il: -0.44444229059523793, bias: 0.8030249879532456}
      stance_knee: {phi_k_st: -0.03874317862765007, dphi_k_st: 0.02199393225475682, bias: 0.052231077452112085}
      swing_knee: {phi_k_sw: 0.11936916830053883, dphi_k_sw: 0.0030990786524499538, bias: -0.20109585569789554}
      stance_ankle: {phi_b: 0.09357855384604677, phi_k_st: 0.0010044747595050467, phi_a_st: 0.1708748416892381, phi_a_sw: 0.15405657301229844, dphi_t_st: 0.03928312709279828, dphi_il: 0.08183905018009732, dphi_k_st: -0.11995302053496787, dphi_a_st: 0.019615081680737292, dphi_a_sw: 0.01890727688237608, bias: -0.4117792262246893}
      swing_ankle: {phi_a_sw: 0.0417663032639338, dphi_a_sw: 0.13450188164233975, bias: 0.04121552398248827}
      hip_adduction: {phi_a_st: 0.03153394022692008, dphi_a_st: 0.05711796109516259, phi_roll: 0.04036069505335296, phi_yaw: -0.09989931360920692, phi_add: 0.1589437519920429, dphi_roll: 0.3980121991798392, dphi_yaw: 0.07694066151405324, dphi_add: -0.014008494227422388, bias: 0.15742101443556944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9708571782007771, inter_leg: 1.0690103696520301, stance_knee: 1.0283196181782273, swing_knee: 1.0639808951530685, stance_ankle: 0.95588315185077, swing_ankle: 0.9111700784715008, hip_adduction: 1.0484714542766467}
    pd_gains:
      upper_body: {kp: 36.77238857257078, kd: 1.1144495434609114}
      inter_leg: {kp: 28.154552005240834, kd: 0.25876265703964013}
      stance_knee: {kp: 39.61563771420078, kd: 1.0914040297473482}
      swing_knee: {kp: 2.5790326570241136, kd: 0.04339784729225542}
      stance_ankle: {kp: 34.301124502495355, kd: 0.4133757014343916}
      swing_ankle: {kp: 6.683957033836487, kd: 0.3873834933778288}
      hip_adduction: {kp: 15.647496821775146, kd: 1.112869093006822}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10699313751122483, phi_a_st: 0.07429875436710383, dphi_b: -0.17177458907255347, dphi_k_st: 0.13904412969707133, dphi_k_sw: 0.075204680836672, dphi_a_st: 0.04130005117205654, bias: -0.2777423329256309}
      inter_leg: {phi_t_st: 0.21736296882478248, phi_il: -0.10603677952690845, phi_k_st: 0.033075418468024476, phi_k_sw: -0.08038933796753374, phi_a_st: 0.1345614390485077, dphi_il: -0.43897038971118646, bias: 0.7797424520797058}
      stance_knee: {phi_k_st: -0.06635958750529185, dphi_k_st: -0.03079277571887737, bias: 0.05884805971422189}
      swing_knee: {phi_k_sw: 0.1285886707532564, dphi_k_sw: 0.03867109865939598, bias: -0.2495684286011105}
      stance_ankle: {phi_b: 0.08734288792936214, phi_k_st: -0.009848317231339278, phi_a_st: 0.15456864458311878, phi_a_sw: 0.17032081328313084, dphi_t_st: 0.059838394542687426, dphi_il: 0.11077798905515161, dphi_k_st: -0.10205003080461847, dphi_a_st: 0.04697715495605792, dphi_a_sw: 0.027055588150558488, bias: -0.3985505529608757}
      swing_ankle: {phi_a_sw: 0.03552647016090821, dphi_a_sw: 0.19362716829835275, bias: 0.01963765961142352}
      hip_adduction: {phi_a_st: 0.06258395680338627, dphi_a_st: 0.07198289913296411, phi_roll: 0.0564394657550194, phi_yaw: -0.05843110652714696, phi_add: 0.14751437839416934, dphi_roll: 0.36204503344295647, dphi_yaw: 0.09547793679841997, dphi_add: -0.045718442982138355, bias: 0.1605799756379197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9398448505890737, inter_leg: 1.0273679326639458, stance_knee: 0.9929473669660823, swing_knee: 1.0789620797748647, stance_ankle: 0.9527700464837652, swing_ankle: 0.9386109366570875, hip_adduction: 1.0286548026814262}
    pd_gains:
      upper_body: {kp: 36.759591578175716, kd: 1.084670336681716}
      inter_leg: {kp: 28.158586797715778, kd: 0.24498589099414486}
      stance_knee: {kp: 39.60953566535956, kd: 1.086936886047853}
      swing_knee: {kp: 2.5844901287146405, kd: 0.03767714289033979}
      stance_ankle: {kp: 34.33354168387503, kd: 0.4267312486756033}
      swing_ankle: {kp: 6.613827723005027, kd: 0.3961403561895217}
      hip_adduction: {kp: 15.574488439511745, kd: 1.1046717644135773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12564752973456328, phi_a_st: 0.05752219026987025, dphi_b: -0.16729161983133584, dphi_k_st: 0.1791641175421497, dphi_k_sw: 0.08080860847775498, dphi_a_st: 0.0376402143897777, bias: -0.2851078346947931}
      inter_leg: {phi_t_st: 0.18283358612025133, phi_il: -0.06183592410812331, phi_k_st: 0.04386077136799467, phi_k_sw: -0.0895590035524786, phi_a_st: 0.1518507245873719, dphi_il: -0.4473433762434869, bias: 0.7756466359273672}
      stance_knee: {phi_k_st: -0.058277349379636356, dphi_k_st: -0.004945349367045783, bias: 0.05027623224850894}
      swing_knee: {phi_k_sw: 0.1632409381750441, dphi_k_sw: 0.0018611390338985727, bias: -0.168409125934044}
      stance_ankle: {phi_b: 0.06732933881786503, phi_k_st: 0.005949228875784426, phi_a_st: 0.17435199359823028, phi_a_sw: 0.165553421058358, dphi_t_st: 0.06192298122392255, dphi_il: 0.0985423209480046, dphi_k_st: -0.06912288451053682, dphi_a_st: 0.035918788377634986, dphi_a_sw: 0.0229419390912205, bias: -0.4204550156956173}
      swing_ankle: {phi_a_sw: 0.07759960015248657, dphi_a_sw: 0.17019312115742818, bias: 0.02181176474195796}
      hip_adduction: {phi_a_st: 0.05266988730720368, dphi_a_st: 0.012807941349256141, phi_roll: 0.051443379102933035, phi_yaw: -0.08085035531956863, phi_add: 0.1456268373452175, dphi_roll: 0.36871759230456097, dphi_yaw: 0.07203155130332291, dphi_add: 0.0143453552765509, bias: 0.169729208593547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393147120032608, inter_leg: 1.0369768737890326, stance_knee: 1.0395074934381243, swing_knee: 1.0808154337627223, stance_ankle: 0.9906224490252833, swing_ankle: 0.9167651684230218, hip_adduction: 1.0332941681082433}
    pd_gains:
      upper_body: {kp: 36.79651608114366, kd: 1.1180149672422652}
      inter_leg: {kp: 28.149108419065413, kd: 0.28115077063027216}
      stance_knee: {kp: 39.62192705721782, kd: 1.072391416544163}
      swing_knee: {kp: 2.633979206695881, kd: 0.06295272167509712}
      stance_ankle: {kp: 34.31948428017492, kd: 0.40239518129636087}
      swing_ankle: {kp: 6.6116171559964965, kd: 0.3949895728845752}
      hip_adduction: {kp: 15.658847180285374, kd: 1.1587273512301166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11536898637691015, phi_a_st: 0.06454209579556346, dphi_b: -0.13838251300647983, dphi_k_st: 0.1429794857481504, dphi_k_sw: 0.0678720186366559, dphi_a_st: -0.015341082154765047, bias: -0.30039423525260356}
      inter_leg: {phi_t_st: 0.21189932023525138, phi_il: -0.07853457383281938, phi_k_st: 0.06702572482723855, phi_k_sw: -0.10115170050626353, phi_a_st: 0.15270030977618637, dphi_il: -0.4284880111306189, bias: 0.8121466541092285}
      stance_knee: {phi_k_st: -0.033906038856041675, dphi_k_st: -0.024100371895361093, bias: 0.055272590136599596}
      swing_knee: {phi_k_sw: 0.1664973274031487, dphi_k_sw: 0.04569586694511856, bias: -0.2408479041996455}
      stance_ankle: {phi_b: 0.09326809994464205, phi_k_st: 0.009461338361960803, phi_a_st: 0.1556524279923492, phi_a_sw: 0.16514069066270412, dphi_t_st: 0.056003979965298004, dphi_il: 0.10360145887089459, dphi_k_st: -0.07948549638312825, dphi_a_st: 0.02731966160656961, dphi_a_sw: 0.03278975321488638, bias: -0.39889907065933766}
      swing_ankle: {phi_a_sw: 0.04538389388666245, dphi_a_sw: 0.15339797795702523, bias: 0.02221673616971218}
      hip_adduction: {phi_a_st: 0.01563820721661073, dphi_a_st: 0.034696515962518944, phi_roll: 0.050497484236845774, phi_yaw: -0.06739983780603297, phi_add: 0.14449701577761057, dphi_roll: 0.3943081086954998, dphi_yaw: 0.07307916016335593, dphi_add: -0.024065979454896216, bias: 0.16080988291493928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9549419386316067, inter_leg: 1.0731522369099615, stance_knee: 1.0044903852912808, swing_knee: 1.0561428735156926, stance_ankle: 1.0185652173585578, swing_ankle: 0.9239610090018996, hip_adduction: 1.0423136112608096}
    pd_gains:
      upper_body: {kp: 36.73405366417612, kd: 1.0591325026590035}
      inter_leg: {kp: 28.162318844103112, kd: 0.25530169358325006}
      stance_knee: {kp: 39.61018444394306, kd: 1.0934695556714331}
      swing_knee: {kp: 2.6286663382858633, kd: 0.035203723796171454}
      stance_ankle: {kp: 34.34735911269823, kd: 0.3974609926340845}
      swing_ankle: {kp: 6.625648412967838, kd: 0.38800801237546073}
      hip_adduction: {kp: 15.653621444970176, kd: 1.159058773207287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13749089972323805, phi_a_st: 0.07362640779774282, dphi_b: -0.14875263589975973, dphi_k_st: 0.15796536300423844, dphi_k_sw: 0.08310361156301788, dphi_a_st: 0.03978500964617227, bias: -0.26900258386076636}
      inter_leg: {phi_t_st: 0.21441149123515804, phi_il: -0.07226803342032706, phi_k_st: 0.07098754604807246, phi_k_sw: -0.13483060055270746, phi_a_st: 0.1353445859953614, dphi_il: -0.38963146735228216, bias: 0.8125400401503525}
      stance_knee: {phi_k_st: -0.04780134654709829, dphi_k_st: -0.032833373482441586, bias: 0.05272349973630248}
      swing_knee: {phi_k_sw: 0.12561280190598956, dphi_k_sw: 0.01810252573781456, bias: -0.19071364060139953}
      stance_ankle: {phi_b: 0.11033089424200564, phi_k_st: -0.018823880620306415, phi_a_st: 0.14486419649536988, phi_a_sw: 0.13890146980101842, dphi_t_st: 0.0614350319540025, dphi_il: 0.09594791975491448, dphi_k_st: -0.09012366830198583, dphi_a_st: 0.03272377549366604, dphi_a_sw: 0.030601122410630587, bias: -0.41060241042197326}
      swing_ankle: {phi_a_sw: 0.07330919641035669, dphi_a_sw: 0.15332157546914713, bias: 0.02292072307342729}
      hip_adduction: {phi_a_st: 0.02716893263855014, dphi_a_st: 0.04800578528880508, phi_roll: 0.0662663484965173, phi_yaw: -0.07913026170867415, phi_add: 0.15385562837495173, dphi_roll: 0.33410892672313436, dphi_yaw: 0.0401940487555886, dphi_add: 0.0009994722555404754, bias: 0.18592335904402918}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9828916623587945, inter_leg: 1.0692965595838255, stance_knee: 0.9838488326614915, swing_knee: 1.0593867867560594, stance_ankle: 1.0058527540686604, swing_ankle: 0.948280995760109, hip_adduction: 1.0406450172773967}
    pd_gains:
      upper_body: {kp: 36.787092680122406, kd: 1.105334643409242}
      inter_leg: {kp: 28.160182304889076, kd: 0.23934107861405945}
      stance_knee: {kp: 39.632507859847195, kd: 1.1071244658073627}
      swing_knee: {kp: 2.577875526580893, kd: 0.027695949411174894}
      stance_ankle: {kp: 34.289136842348725, kd: 0.40461019461117254}
      swing_ankle: {kp: 6.614197382993083, kd: 0.42402255674755734}
      hip_adduction: {kp: 15.592165716455591, kd: 1.1184124562537454}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08737142374449079, phi_a_st: 0.05425053497826722, dphi_b: -0.18943031934519533, dphi_k_st: 0.1458370814692625, dphi_k_sw: 0.09221848967983778, dphi_a_st: 0.002221192119798734, bias: -0.2588226261603812}
      inter_leg: {phi_t_st: 0.20986016948725988, phi_il: -0.05405229915873442, phi_k_st: 0.03618000433996279, phi_k_sw: -0.13608638752108393, phi_a_st: 0.1488545228554162, dphi_il: -0.40201134293831986, bias: 0.8005784655976599}
      stance_knee: {phi_k_st: -0.03155854620201071, dphi_k_st: -0.04927071645187869, bias: 0.02154415887265957}
      swing_knee: {phi_k_sw: 0.11754971307909454, dphi_k_sw: 0.045763153216908374, bias: -0.18177277245447532}
      stance_ankle: {phi_b: 0.09542524175112459, phi_k_st: -0.003584860106530725, phi_a_st: 0.1735306238735981, phi_a_sw: 0.15630627919149773, dphi_t_st: 0.04407985147591011, dphi_il: 0.09990711699145015, dphi_k_st: -0.1073068066471025, dphi_a_st: 0.040837172944418285, dphi_a_sw: 0.026510687722584067, bias: -0.41885854927779353}
      swing_ankle: {phi_a_sw: 0.057333677259879874, dphi_a_sw: 0.20367544422073544, bias: 0.02864538191054079}
      hip_adduction: {phi_a_st: 0.05004592665354892, dphi_a_st: 0.042893985353327405, phi_roll: 0.056450335338289324, phi_yaw: -0.0636185315871364, phi_add: 0.13454184909565112, dphi_roll: 0.36915618866464844, dphi_yaw: 0.07149505030927995, dphi_add: -0.004883339592080042, bias: 0.15799419552888652}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454039703375349, inter_leg: 1.050099086876214, stance_knee: 1.0261350946095718, swing_knee: 1.036194902332738, stance_ankle: 0.9958586899163254, swing_ankle: 0.909936956191235, hip_adduction: 1.0579403332535946}
    pd_gains:
      upper_body: {kp: 36.787280194170584, kd: 1.117329583506622}
      inter_leg: {kp: 28.159364164307284, kd: 0.22209149453396804}
      stance_knee: {kp: 39.58244080841559, kd: 1.104720900205025}
      swing_knee: {kp: 2.614884463242989, kd: 0.04341941707935858}
      stance_ankle: {kp: 34.31123574843033, kd: 0.4143197759663708}
      swing_ankle: {kp: 6.606319451330272, kd: 0.42863369570420917}
      hip_adduction: {kp: 15.581469894317479, kd: 1.1670772548799222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08277530374408756, phi_a_st: 0.07864853725062823, dphi_b: -0.15133248741799898, dphi_k_st: 0.18937433712607807, dphi_k_sw: 0.06402091847396857, dphi_a_st: 0.01824838234074136, bias: -0.3048036007051243}
      inter_leg: {phi_t_st: 0.19286528371496875, phi_il: -0.07685894061479696, phi_k_st: 0.03916360725354289, phi_k_sw: -0.13463331945415824, phi_a_st: 0.14876560085420723, dphi_il: -0.41815848571554026, bias: 0.8131183565425475}
      stance_knee: {phi_k_st: -0.045128748412211844, dphi_k_st: -0.02949300673625297, bias: 0.045371991785930654}
      swing_knee: {phi_k_sw: 0.14490781011261725, dphi_k_sw: 0.006172450958882496, bias: -0.1733441421180747}
      stance_ankle: {phi_b: 0.07284749927503811, phi_k_st: -0.02782798455916466, phi_a_st: 0.15171505004609903, phi_a_sw: 0.16285610301462788, dphi_t_st: 0.06095343392700479, dphi_il: 0.08594171721311247, dphi_k_st: -0.1033954363566333, dphi_a_st: 0.012578162246637067, dphi_a_sw: 0.03547320179132624, bias: -0.41416874697619044}
      swing_ankle: {phi_a_sw: 0.04304987358434614, dphi_a_sw: 0.1790668297807957, bias: 0.03922382343615101}
      hip_adduction: {phi_a_st: 0.04238233468656626, dphi_a_st: 0.007899932801657026, phi_roll: 0.042895877464458165, phi_yaw: -0.07510973359785705, phi_add: 0.16798609871720338, dphi_roll: 0.4133751215475757, dphi_yaw: 0.0614297078789099, dphi_add: -0.015681989953169943, bias: 0.1774398407308257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9407519640165387, inter_leg: 1.052885125364517, stance_knee: 1.0285416243548715, swing_knee: 1.0398242753260125, stance_ankle: 0.9909334165090732, swing_ankle: 0.9081541487729768, hip_adduction: 1.055021925937404}
    pd_gains:
      upper_body: {kp: 36.79193598799738, kd: 1.1160628286724357}
      inter_leg: {kp: 28.16053185084537, kd: 0.23829966912549552}
      stance_knee: {kp: 39.60785320498868, kd: 1.1099727374020165}
      swing_knee: {kp: 2.595589879706415, kd: 0.04599909518388403}
      stance_ankle: {kp: 34.32010320226399, kd: 0.4156581151193078}
      swing_ankle: {kp: 6.59653794980533, kd: 0.3942379598380815}
      hip_adduction: {kp: 15.59306298903846, kd: 1.1561324074343498}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0889861812618953, phi_a_st: 0.06521825079627772, dphi_b: -0.17265568587293995, dphi_k_st: 0.17955485017259368, dphi_k_sw: 0.08951791169785657, dphi_a_st: 0.023151811364386793, bias: -0.301874292517054}
      inter_leg: {phi_t_st: 0.20104935861190323, phi_il: -0.07540311506360442, phi_k_st: 0.021466085335851235, phi_k_sw: -0.13569009079239078, phi_a_st: 0.1484742866333519, dphi_il: -0.42698647372655785, bias: 0.8158038913214829}
      stance_knee: {phi_k_st: -0.042554234477566205, dphi_k_st: -0.02097973768147711, bias: 0.04542326547536497}
      swing_knee: {phi_k_sw: 0.13464992126307354, dphi_k_sw: -0.002162869191515217, bias: -0.1580973941788336}
      stance_ankle: {phi_b: 0.06631542951898019, phi_k_st: -0.015057131993834712, phi_a_st: 0.15408411899235983, phi_a_sw: 0.16572782345638257, dphi_t_st: 0.06755563170560601, dphi_il: 0.09513801276257416, dphi_k_st: -0.11745112748179129, dphi_a_st: 0.01688600300100336, dphi_a_sw: 0.03008809674323992, bias: -0.4092388490125119}
      swing_ankle: {phi_a_sw: 0.03447062413705549, dphi_a_sw: 0.18921992901724405, bias: 0.03820522307013357}
      hip_adduction: {phi_a_st: 0.043325960833426144, dphi_a_st: 0.08426344183972367, phi_roll: 0.04231950041736386, phi_yaw: -0.07070187115728528, phi_add: 0.16311569000958684, dphi_roll: 0.4018663628322326, dphi_yaw: 0.06971018166740753, dphi_add: -0.003635684269946286, bias: 0.17877289848460243}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9417498241012003, inter_leg: 1.0690560910387283, stance_knee: 1.0088481450622686, swing_knee: 1.0674441458563473, stance_ankle: 0.9963180483173028, swing_ankle: 0.9297031039626018, hip_adduction: 1.0296556139996575}
    pd_gains:
      upper_body: {kp: 36.769183410774005, kd: 1.1235587199442503}
      inter_leg: {kp: 28.170930849512768, kd: 0.27006890582888465}
      stance_knee: {kp: 39.616942482772174, kd: 1.1133188490183459}
      swing_knee: {kp: 2.5769399432604674, kd: 0.05932820040235548}
      stance_ankle: {kp: 34.33330589948237, kd: 0.4219040286820975}
      swing_ankle: {kp: 6.684042925662449, kd: 0.388994502501473}
      hip_adduction: {kp: 15.655103792580764, kd: 1.1640847484691677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13815794609314308, phi_a_st: 0.06472987291043092, dphi_b: -0.1815433518649295, dphi_k_st: 0.1590050832981522, dphi_k_sw: 0.05741125796250006, dphi_a_st: 0.029030052351748534, bias: -0.2720381720530126}
      inter_leg: {phi_t_st: 0.21366302086686287, phi_il: -0.10056090793172914, phi_k_st: 0.04784270749935733, phi_k_sw: -0.1307472467099906, phi_a_st: 0.12472978587912624, dphi_il: -0.3897762505194232, bias: 0.8104683734124094}
      stance_knee: {phi_k_st: -0.050407742829559656, dphi_k_st: -0.04261872094999385, bias: 0.032599107586046776}
      swing_knee: {phi_k_sw: 0.10371726263875898, dphi_k_sw: 0.0242925778099404, bias: -0.20221411587853624}
      stance_ankle: {phi_b: 0.1038446324343569, phi_k_st: 0.0024208168564678095, phi_a_st: 0.1601834691523511, phi_a_sw: 0.1393947516592829, dphi_t_st: 0.057613392951295174, dphi_il: 0.08812282455899713, dphi_k_st: -0.09832813083304966, dphi_a_st: 0.030298579785448136, dphi_a_sw: 0.015432994117156734, bias: -0.4088086953054215}
      swing_ankle: {phi_a_sw: 0.09304791989215984, dphi_a_sw: 0.1409722531550702, bias: 0.020945460556448706}
      hip_adduction: {phi_a_st: 0.053105620498800674, dphi_a_st: 0.04239330074019524, phi_roll: 0.06540258966522094, phi_yaw: -0.06396627229840436, phi_add: 0.15771525708461642, dphi_roll: 0.39848180087970764, dphi_yaw: 0.0427729672364909, dphi_add: -0.04027912495834342, bias: 0.1842777650816139}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9632357369202259, inter_leg: 1.0172852289564052, stance_knee: 0.9974010275091906, swing_knee: 1.0613617515483942, stance_ankle: 0.9647437727136701, swing_ankle: 0.8858842942231412, hip_adduction: 1.0433609452769272}
    pd_gains:
      upper_body: {kp: 36.76073003116482, kd: 1.1449437379762883}
      inter_leg: {kp: 28.151266024638588, kd: 0.2727011724035245}
      stance_knee: {kp: 39.61637702927837, kd: 1.085946734331083}
      swing_knee: {kp: 2.5937390908016207, kd: 0.055773208906535324}
      stance_ankle: {kp: 34.32707593482876, kd: 0.4182538757483736}
      swing_ankle: {kp: 6.6168403942322636, kd: 0.39281316884486267}
      hip_adduction: {kp: 15.604189760448358, kd: 1.1498498537612012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10777399231394, phi_a_st: 0.05968635657843123, dphi_b: -0.17067408912559076, dphi_k_st: 0.14992893863815399, dphi_k_sw: 0.06651548625761872, dphi_a_st: 0.028231028084681604, bias: -0.28159604025496004}
      inter_leg: {phi_t_st: 0.20493790418619368, phi_il: -0.08193141074477926, phi_k_st: 0.06785020517316169, phi_k_sw: -0.13868523871189362, phi_a_st: 0.15464216311820395, dphi_il: -0.4268586551358548, bias: 0.794072712639829}
      stance_knee: {phi_k_st: -0.05974862061624868, dphi_k_st: -0.0066375583810559715, bias: 0.05861624149889229}
      swing_knee: {phi_k_sw: 0.1614314614715636, dphi_k_sw: 0.009417185817749994, bias: -0.18102337541051364}
      stance_ankle: {phi_b: 0.09973929337917849, phi_k_st: -0.012994863423024286, phi_a_st: 0.1666826899220137, phi_a_sw: 0.16466829966075064, dphi_t_st: 0.054590365686459294, dphi_il: 0.1104062187424085, dphi_k_st: -0.07809882071422605, dphi_a_st: 0.03692920825325618, dphi_a_sw: 0.04734599315875309, bias: -0.4053715231788291}
      swing_ankle: {phi_a_sw: 0.03895703356394677, dphi_a_sw: 0.20066019003686617, bias: 0.016758099465035824}
      hip_adduction: {phi_a_st: 0.03196552165977273, dphi_a_st: 0.028686156453633312, phi_roll: 0.04829970645305173, phi_yaw: -0.0572332720367982, phi_add: 0.15295516720543711, dphi_roll: 0.39963039468212425, dphi_yaw: 0.0767620477459714, dphi_add: -0.010003589294775352, bias: 0.17632817766433656}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9651233157058754, inter_leg: 1.0221037893693166, stance_knee: 1.012736093083257, swing_knee: 1.0674158283207993, stance_ankle: 0.9685256768224842, swing_ankle: 0.8798391824989452, hip_adduction: 1.0380169058013857}
    pd_gains:
      upper_body: {kp: 36.784523925145244, kd: 1.130969712381742}
      inter_leg: {kp: 28.164555844494632, kd: 0.2893109376130385}
      stance_knee: {kp: 39.62200179464439, kd: 1.0789443038833455}
      swing_knee: {kp: 2.577747461201962, kd: 0.05455654601724777}
      stance_ankle: {kp: 34.31895262997451, kd: 0.41239556669477}
      swing_ankle: {kp: 6.60889813404577, kd: 0.4041801167891166}
      hip_adduction: {kp: 15.597140765856809, kd: 1.0996747195269196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11571327161689199, phi_a_st: 0.0654678634255178, dphi_b: -0.17254419170244512, dphi_k_st: 0.15816524915140723, dphi_k_sw: 0.07905208375394118, dphi_a_st: 0.034936193819090244, bias: -0.2754254252521021}
      inter_leg: {phi_t_st: 0.20308948944816135, phi_il: -0.080404998351569, phi_k_st: 0.07452074318429497, phi_k_sw: -0.1383839027877849, phi_a_st: 0.12926553473766292, dphi_il: -0.4334595054345568, bias: 0.8036960098627698}
      stance_knee: {phi_k_st: -0.05177458102894163, dphi_k_st: -0.02299658781383797, bias: 0.0585944221114529}
      swing_knee: {phi_k_sw: 0.1698541627459933, dphi_k_sw: -0.007812809444242333, bias: -0.17891285294005116}
      stance_ankle: {phi_b: 0.08740564712859997, phi_k_st: 0.005327065690955161, phi_a_st: 0.1516791032548459, phi_a_sw: 0.15889081853280676, dphi_t_st: 0.049202254474424834, dphi_il: 0.10306353300869049, dphi_k_st: -0.10221672429381769, dphi_a_st: 0.01441460475914195, dphi_a_sw: 0.027562511385291682, bias: -0.419706904397442}
      swing_ankle: {phi_a_sw: 0.03678971894544057, dphi_a_sw: 0.1983458626686531, bias: 0.022822931763608525}
      hip_adduction: {phi_a_st: 0.03844377993047154, dphi_a_st: 0.03717939723578948, phi_roll: 0.0550973686124614, phi_yaw: -0.05505744376083848, phi_add: 0.16615691696038767, dphi_roll: 0.3709983275481853, dphi_yaw: 0.08343450715978498, dphi_add: -0.06427394768333877, bias: 0.16227085667835298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9528497100976454, inter_leg: 1.0675366643211779, stance_knee: 0.9953059462846462, swing_knee: 1.0527308375133235, stance_ankle: 1.0084701504859335, swing_ankle: 0.9367678040038996, hip_adduction: 1.0440857721271521}
    pd_gains:
      upper_body: {kp: 36.74350023137003, kd: 1.0716375664873037}
      inter_leg: {kp: 28.161019402401735, kd: 0.2538601646271346}
      stance_knee: {kp: 39.617648459846066, kd: 1.0805465238893701}
      swing_knee: {kp: 2.622259157813197, kd: 0.05319427120347842}
      stance_ankle: {kp: 34.34946120302433, kd: 0.3977108826759343}
      swing_ankle: {kp: 6.631402867838867, kd: 0.39030148299030304}
      hip_adduction: {kp: 15.658724226012366, kd: 1.1446700798621996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12558528317322848, phi_a_st: 0.0743741357127654, dphi_b: -0.15946068140479727, dphi_k_st: 0.15199549437971396, dphi_k_sw: 0.08466919975274576, dphi_a_st: 0.0407125550319699, bias: -0.26990277251933387}
      inter_leg: {phi_t_st: 0.21411509745956359, phi_il: -0.0805654669757219, phi_k_st: 0.06984301427431906, phi_k_sw: -0.11853352667342308, phi_a_st: 0.12586158586985804, dphi_il: -0.3950146766860157, bias: 0.80381904193674}
      stance_knee: {phi_k_st: -0.04304849319411361, dphi_k_st: -0.03233324291516182, bias: 0.0445552893197676}
      swing_knee: {phi_k_sw: 0.11859214630249286, dphi_k_sw: 0.025664020686954808, bias: -0.2021178158134736}
      stance_ankle: {phi_b: 0.10982291851703359, phi_k_st: -0.0025762627014576786, phi_a_st: 0.14236261959359325, phi_a_sw: 0.1544346615184279, dphi_t_st: 0.04667212425880564, dphi_il: 0.09026739066242818, dphi_k_st: -0.0871613907377416, dphi_a_st: 0.026694361156911837, dphi_a_sw: 0.029219076632294207, bias: -0.39625162748378817}
      swing_ankle: {phi_a_sw: 0.07153890421978076, dphi_a_sw: 0.15093065602383188, bias: 0.024168345433615842}
      hip_adduction: {phi_a_st: 0.029040601733952856, dphi_a_st: 0.045116791930397596, phi_roll: 0.05974852358728651, phi_yaw: -0.0742304671029065, phi_add: 0.15091274532694088, dphi_roll: 0.3421106220053325, dphi_yaw: 0.05323851712261218, dphi_add: 0.006642032644139854, bias: 0.18618799477846898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391842117276286, inter_leg: 1.0867133738033732, stance_knee: 0.9949312933703293, swing_knee: 1.0778033665577356, stance_ankle: 0.9676146972616362, swing_ankle: 0.9391712808581808, hip_adduction: 1.0681502355863697}
    pd_gains:
      upper_body: {kp: 36.73481839113196, kd: 1.1237839568473786}
      inter_leg: {kp: 28.163550325923037, kd: 0.26125006517299126}
      stance_knee: {kp: 39.59529146194377, kd: 1.1258584650113654}
      swing_knee: {kp: 2.564870629247234, kd: 0.03933590405068543}
      stance_ankle: {kp: 34.33181378951458, kd: 0.4325456265305793}
      swing_ankle: {kp: 6.61195976360494, kd: 0.39685912436769993}
      hip_adduction: {kp: 15.576089365084187, kd: 1.1577953392208542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338108165437786, phi_a_st: 0.07539143807533086, dphi_b: -0.17557956896135674, dphi_k_st: 0.15677279746534248, dphi_k_sw: 0.07342675879051722, dphi_a_st: 0.047640844113226444, bias: -0.2366787952548692}
      inter_leg: {phi_t_st: 0.18612126742073937, phi_il: -0.08602241905070936, phi_k_st: 0.048352988587830055, phi_k_sw: -0.12456750331692086, phi_a_st: 0.12215943140049117, dphi_il: -0.37954228423055675, bias: 0.785313975245718}
      stance_knee: {phi_k_st: -0.07584983568523351, dphi_k_st: -0.010726633789163022, bias: 0.049529908544862424}
      swing_knee: {phi_k_sw: 0.1770181117892949, dphi_k_sw: 0.020237330182121052, bias: -0.1946228996470267}
      stance_ankle: {phi_b: 0.08133937649641332, phi_k_st: 0.012018419774115592, phi_a_st: 0.1675411878127601, phi_a_sw: 0.15865784275276323, dphi_t_st: 0.08027397367718361, dphi_il: 0.08768890076776424, dphi_k_st: -0.08411723816227354, dphi_a_st: 0.03566424516639655, dphi_a_sw: 0.02075125595513889, bias: -0.4152729268119315}
      swing_ankle: {phi_a_sw: 0.08447956965287652, dphi_a_sw: 0.16017903694600027, bias: 0.026589963333709776}
      hip_adduction: {phi_a_st: 0.045949930440388545, dphi_a_st: 0.04671968486124771, phi_roll: 0.05007307117854701, phi_yaw: -0.07257102080555553, phi_add: 0.1733572015481667, dphi_roll: 0.41759338102777716, dphi_yaw: 0.06773626779528676, dphi_add: 0.013599929460802861, bias: 0.14987841750877354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9528894330494315, inter_leg: 1.0707048189491564, stance_knee: 0.99727659769012, swing_knee: 1.069306701833729, stance_ankle: 0.9487858954507751, swing_ankle: 0.9327778928724144, hip_adduction: 1.041139735965581}
    pd_gains:
      upper_body: {kp: 36.78006388453177, kd: 1.100293457347074}
      inter_leg: {kp: 28.15449459654287, kd: 0.24728457210036847}
      stance_knee: {kp: 39.5688925793151, kd: 1.1113212955380183}
      swing_knee: {kp: 2.6349298629455284, kd: 0.03315696885198533}
      stance_ankle: {kp: 34.29873066788418, kd: 0.41961897866233183}
      swing_ankle: {kp: 6.687599626598556, kd: 0.41434549052456743}
      hip_adduction: {kp: 15.58122824404389, kd: 1.0920509562802676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08194543029801049, phi_a_st: 0.06598828049725104, dphi_b: -0.1945043251783154, dphi_k_st: 0.17498901832326885, dphi_k_sw: 0.06507981117123188, dphi_a_st: 0.023858980619670022, bias: -0.2562101032154042}
      inter_leg: {phi_t_st: 0.21226973971303043, phi_il: -0.04905208108852502, phi_k_st: 0.06325573172173654, phi_k_sw: -0.13436334905644667, phi_a_st: 0.14895261226513026, dphi_il: -0.40236695594107286, bias: 0.7751552581934439}
      stance_knee: {phi_k_st: -0.05591103031497202, dphi_k_st: -0.05173869188748607, bias: 0.02858026418432941}
      swing_knee: {phi_k_sw: 0.13107254675438926, dphi_k_sw: 0.03925166290308517, bias: -0.15977361500732448}
      stance_ankle: {phi_b: 0.09967681435591653, phi_k_st: 0.007069021757480733, phi_a_st: 0.17787800656447095, phi_a_sw: 0.15763490597382707, dphi_t_st: 0.05882186438601072, dphi_il: 0.1031472140717816, dphi_k_st: -0.08615251962605672, dphi_a_st: 0.0348512845847019, dphi_a_sw: 0.01994745104575306, bias: -0.4061562701525054}
      swing_ankle: {phi_a_sw: 0.05921225270655596, dphi_a_sw: 0.19350165905346287, bias: 0.02110545549301149}
      hip_adduction: {phi_a_st: 0.05370112989665215, dphi_a_st: 0.04741634314270425, phi_roll: 0.06811672055431378, phi_yaw: -0.06924345919179886, phi_add: 0.1641113908236369, dphi_roll: 0.37141726734040253, dphi_yaw: 0.06051196942662153, dphi_add: -0.007792189676121772, bias: 0.17092511700995033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337891217217233, inter_leg: 1.0533712583984212, stance_knee: 0.9847780729094807, swing_knee: 1.0619305702852337, stance_ankle: 0.9656648084736703, swing_ankle: 0.914467569147227, hip_adduction: 1.0382150695773176}
    pd_gains:
      upper_body: {kp: 36.76110925683324, kd: 1.1160164241052997}
      inter_leg: {kp: 28.171695262053085, kd: 0.24271351909065117}
      stance_knee: {kp: 39.620161245312225, kd: 1.0738426881938903}
      swing_knee: {kp: 2.56896943457539, kd: 0.05292710680447461}
      stance_ankle: {kp: 34.328310478876084, kd: 0.4211829472851783}
      swing_ankle: {kp: 6.609160972390682, kd: 0.3843158518191043}
      hip_adduction: {kp: 15.637952331979294, kd: 1.1488549072219787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11526611838782894, phi_a_st: 0.06261289378145855, dphi_b: -0.1657060192924126, dphi_k_st: 0.14876537617064062, dphi_k_sw: 0.07019204918154806, dphi_a_st: 0.031396468554220285, bias: -0.2803031821086996}
      inter_leg: {phi_t_st: 0.1865480087069558, phi_il: -0.08839583842364315, phi_k_st: 0.03906027852379025, phi_k_sw: -0.08372042775774342, phi_a_st: 0.15664775829207983, dphi_il: -0.43192436007739615, bias: 0.80207838567162}
      stance_knee: {phi_k_st: -0.05425446327851755, dphi_k_st: -0.020485273493878107, bias: 0.05746819870508414}
      swing_knee: {phi_k_sw: 0.16071516919210763, dphi_k_sw: 0.004238339333104245, bias: -0.17985825250921494}
      stance_ankle: {phi_b: 0.08110339444111421, phi_k_st: -0.012556146089081524, phi_a_st: 0.15916802412874675, phi_a_sw: 0.17441729809896298, dphi_t_st: 0.052460524425974216, dphi_il: 0.09731717912275696, dphi_k_st: -0.12528575032024789, dphi_a_st: 0.023443810783516532, dphi_a_sw: 0.031965696774436274, bias: -0.41308839733188046}
      swing_ankle: {phi_a_sw: 0.02664500218339859, dphi_a_sw: 0.19929765545162695, bias: 0.013699239913044323}
      hip_adduction: {phi_a_st: 0.03779358718703433, dphi_a_st: 0.019845452740637093, phi_roll: 0.04831170322024018, phi_yaw: -0.05987060556303693, phi_add: 0.1561941075701336, dphi_roll: 0.35792881044123726, dphi_yaw: 0.07898780247748426, dphi_add: -0.041423862424030185, bias: 0.17908617916131986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9739594374893323, inter_leg: 1.071594308899351, stance_knee: 0.988789575739113, swing_knee: 1.0701751744143253, stance_ankle: 1.012061939774851, swing_ankle: 0.9363800730816527, hip_adduction: 1.0482838966958148}
    pd_gains:
      upper_body: {kp: 36.790326260084925, kd: 1.1223868017329757}
      inter_leg: {kp: 28.122804367461768, kd: 0.24095291872174546}
      stance_knee: {kp: 39.620708314928834, kd: 1.104369186281529}
      swing_knee: {kp: 2.5844974100376046, kd: 0.02297008458560166}
      stance_ankle: {kp: 34.345130720264436, kd: 0.4125400262872422}
      swing_ankle: {kp: 6.612662356721267, kd: 0.4125396306896141}
      hip_adduction: {kp: 15.631081397654608, kd: 1.1692963521822888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08764898244057531, phi_a_st: 0.053125127305383185, dphi_b: -0.1805652778865746, dphi_k_st: 0.14687692844640857, dphi_k_sw: 0.08859506598810354, dphi_a_st: 0.015264354635249354, bias: -0.26626954584282453}
      inter_leg: {phi_t_st: 0.2039247823806568, phi_il: -0.04578503353630431, phi_k_st: 0.07358581038277232, phi_k_sw: -0.142083151835535, phi_a_st: 0.1337637363056165, dphi_il: -0.39534817713423087, bias: 0.7864585131779789}
      stance_knee: {phi_k_st: -0.059839625791516936, dphi_k_st: 0.02010682447346698, bias: 0.02329776030407251}
      swing_knee: {phi_k_sw: 0.1532695955369884, dphi_k_sw: 0.05164710112901581, bias: -0.19084240607595757}
      stance_ankle: {phi_b: 0.1196789076310662, phi_k_st: -0.0073388976676957065, phi_a_st: 0.1570582124284934, phi_a_sw: 0.14830859644328673, dphi_t_st: 0.05785663637566769, dphi_il: 0.09387959748135047, dphi_k_st: -0.07545320844726147, dphi_a_st: 0.042722043427140845, dphi_a_sw: 0.025885856109537534, bias: -0.40901520942640346}
      swing_ankle: {phi_a_sw: 0.06179380455887345, dphi_a_sw: 0.19396957997913694, bias: 0.02275105449149616}
      hip_adduction: {phi_a_st: 0.035764448200759136, dphi_a_st: 0.045180307097861874, phi_roll: 0.03545071704835064, phi_yaw: -0.06206614971567331, phi_add: 0.14150284325838594, dphi_roll: 0.3689173425872265, dphi_yaw: 0.06261198591610131, dphi_add: -0.00675818135925352, bias: 0.15375187612030014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9709089664187263, inter_leg: 1.0743168600080326, stance_knee: 0.9872835862308685, swing_knee: 1.0833426094542897, stance_ankle: 0.9954435461105786, swing_ankle: 0.9530831315732571, hip_adduction: 1.0205336434927443}
    pd_gains:
      upper_body: {kp: 36.767250346962705, kd: 1.0998156809346364}
      inter_leg: {kp: 28.190412306343628, kd: 0.2538659216936958}
      stance_knee: {kp: 39.64594937810863, kd: 1.0833658108012303}
      swing_knee: {kp: 2.615803533941765, kd: 0.043971521709095227}
      stance_ankle: {kp: 34.32739276264927, kd: 0.4088974884156403}
      swing_ankle: {kp: 6.625691756067433, kd: 0.41929114485066127}
      hip_adduction: {kp: 15.649086926591819, kd: 1.0993291864381611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09216739090514048, phi_a_st: 0.006886960116762957, dphi_b: -0.19841603356493528, dphi_k_st: 0.1414064517092635, dphi_k_sw: 0.08206688069111687, dphi_a_st: 0.032107728770919504, bias: -0.24404774290393025}
      inter_leg: {phi_t_st: 0.2278554850154398, phi_il: -0.09071245457813679, phi_k_st: 0.05631438150600476, phi_k_sw: -0.07987168340180437, phi_a_st: 0.14116364402601936, dphi_il: -0.41227817263981564, bias: 0.7986437016308284}
      stance_knee: {phi_k_st: -0.06393661212250934, dphi_k_st: -0.023748121851969846, bias: 0.05742988594302918}
      swing_knee: {phi_k_sw: 0.11724175163030011, dphi_k_sw: 0.0312610046423691, bias: -0.2490791113779545}
      stance_ankle: {phi_b: 0.09050381361065185, phi_k_st: -0.013061648258239569, phi_a_st: 0.16866976638993061, phi_a_sw: 0.16175695905253337, dphi_t_st: 0.05786707220918326, dphi_il: 0.0894454287137842, dphi_k_st: -0.10021431265805679, dphi_a_st: 0.0289889852608988, dphi_a_sw: 0.023822112671279344, bias: -0.4192706435367276}
      swing_ankle: {phi_a_sw: 0.08449573390055731, dphi_a_sw: 0.19932002212892266, bias: 0.04028816794430756}
      hip_adduction: {phi_a_st: 0.0009478440840391981, dphi_a_st: 0.010677079981781875, phi_roll: 0.05678941567521101, phi_yaw: -0.0605868948740669, phi_add: 0.1499726209188211, dphi_roll: 0.36043940344333214, dphi_yaw: 0.07106974741813678, dphi_add: -0.02542397916525766, bias: 0.1733061668068185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458115623493778, inter_leg: 1.091438414395098, stance_knee: 1.0360720517785795, swing_knee: 1.088340890274239, stance_ankle: 0.9431850567993361, swing_ankle: 0.9070706538669618, hip_adduction: 1.0687919282012033}
    pd_gains:
      upper_body: {kp: 36.78069789369855, kd: 1.1222627481839913}
      inter_leg: {kp: 28.1669103150807, kd: 0.26379707126011676}
      stance_knee: {kp: 39.64510833645706, kd: 1.0856832638038092}
      swing_knee: {kp: 2.5623876119934366, kd: 0.03391854772375186}
      stance_ankle: {kp: 34.32432203907561, kd: 0.441052650326074}
      swing_ankle: {kp: 6.6149450252175, kd: 0.39084093181823826}
      hip_adduction: {kp: 15.57396187871596, kd: 1.1503960624031861}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12264285853747123, phi_a_st: 0.07732217315436699, dphi_b: -0.1451321318361404, dphi_k_st: 0.15875306500991757, dphi_k_sw: 0.0738762159602472, dphi_a_st: 0.027333393367169296, bias: -0.2994092082339416}
      inter_leg: {phi_t_st: 0.18434097757166842, phi_il: -0.08165866279386268, phi_k_st: 0.07832080636902468, phi_k_sw: -0.1143506352656354, phi_a_st: 0.1637794880719946, dphi_il: -0.3848317940656194, bias: 0.7950279203927311}
      stance_knee: {phi_k_st: -0.03932906711410438, dphi_k_st: -0.016189385831778615, bias: 0.024566428999038173}
      swing_knee: {phi_k_sw: 0.1252742536902704, dphi_k_sw: 0.0053857221445628295, bias: -0.19586308076223588}
      stance_ankle: {phi_b: 0.06011949846859514, phi_k_st: -0.005218821566319466, phi_a_st: 0.14719384533175708, phi_a_sw: 0.1764690804869492, dphi_t_st: 0.05077309379974195, dphi_il: 0.10266519305977378, dphi_k_st: -0.07712075705106645, dphi_a_st: 0.03263360758786279, dphi_a_sw: 0.029642532499442445, bias: -0.42001700058007685}
      swing_ankle: {phi_a_sw: 0.022744045603660567, dphi_a_sw: 0.16354583805210932, bias: 0.025500528429866876}
      hip_adduction: {phi_a_st: 0.04790448433292181, dphi_a_st: 0.04285035279289878, phi_roll: 0.0509810097530057, phi_yaw: -0.07231188567562905, phi_add: 0.1710118008612037, dphi_roll: 0.3679601626992748, dphi_yaw: 0.07197097619193604, dphi_add: 0.015693429033782926, bias: 0.17603113751466812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9508805098825946, inter_leg: 1.081382850530108, stance_knee: 1.030213726757415, swing_knee: 1.0740041150317834, stance_ankle: 0.9907420759025493, swing_ankle: 0.8950108751372187, hip_adduction: 1.0235089191643958}
    pd_gains:
      upper_body: {kp: 36.754240081283335, kd: 1.121972379975576}
      inter_leg: {kp: 28.108839177751744, kd: 0.2615643806457221}
      stance_knee: {kp: 39.62523851345413, kd: 1.126190744237468}
      swing_knee: {kp: 2.613271582615019, kd: 0.05831576050671754}
      stance_ankle: {kp: 34.3392940454433, kd: 0.4278154665257464}
      swing_ankle: {kp: 6.681598658318404, kd: 0.3821393936989087}
      hip_adduction: {kp: 15.572086530498769, kd: 1.1602063187858649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09806980432520182, phi_a_st: 0.067870682278818, dphi_b: -0.15643222096570378, dphi_k_st: 0.16304437235987385, dphi_k_sw: 0.06904643158494189, dphi_a_st: 0.03126085477071039, bias: -0.28966896570205874}
      inter_leg: {phi_t_st: 0.19954744925304024, phi_il: -0.09325298062803382, phi_k_st: 0.018313760142401752, phi_k_sw: -0.10290671639250001, phi_a_st: 0.15988130840783965, dphi_il: -0.43178879726447733, bias: 0.8102496565754398}
      stance_knee: {phi_k_st: -0.048508746821432386, dphi_k_st: 0.02387812969891371, bias: 0.0599674678585978}
      swing_knee: {phi_k_sw: 0.11963014174432067, dphi_k_sw: 0.004094584758741406, bias: -0.1969376270939496}
      stance_ankle: {phi_b: 0.08937789034395932, phi_k_st: 0.006588550195991751, phi_a_st: 0.16596833440417227, phi_a_sw: 0.1455849312448452, dphi_t_st: 0.04822307726650688, dphi_il: 0.0913139271597194, dphi_k_st: -0.12305442780506512, dphi_a_st: 0.021236015422053143, dphi_a_sw: 0.022426688919121255, bias: -0.41999234967391263}
      swing_ankle: {phi_a_sw: 0.045494377644265234, dphi_a_sw: 0.1405046692299224, bias: 0.05006339766607685}
      hip_adduction: {phi_a_st: 0.029383874993792115, dphi_a_st: 0.054248126615961276, phi_roll: 0.04851916619739464, phi_yaw: -0.09480404904303286, phi_add: 0.1582066536394715, dphi_roll: 0.39789769708094297, dphi_yaw: 0.0730604528627235, dphi_add: -0.009501772061241432, bias: 0.16086141971692544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9709089664187263, inter_leg: 1.0743168600080326, stance_knee: 1.0190279027456273, swing_knee: 1.0696860429731916, stance_ankle: 1.0010277477550966, swing_ankle: 0.8768688246760706, hip_adduction: 1.0427554932934497}
    pd_gains:
      upper_body: {kp: 36.767250346962705, kd: 1.1324057736236668}
      inter_leg: {kp: 28.171155601646884, kd: 0.2538659216936958}
      stance_knee: {kp: 39.62629582200353, kd: 1.0784406583862005}
      swing_knee: {kp: 2.643818722365622, kd: 0.04248271918196965}
      stance_ankle: {kp: 34.33013666077835, kd: 0.4088974884156403}
      swing_ankle: {kp: 6.685246616417215, kd: 0.3758094869450232}
      hip_adduction: {kp: 15.65961260825018, kd: 1.1493515808093142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09216739090514048, phi_a_st: 0.059910870252587484, dphi_b: -0.16650092446414028, dphi_k_st: 0.14546099915234373, dphi_k_sw: 0.08206688069111687, dphi_a_st: 0.041362561937322996, bias: -0.24360941782422516}
      inter_leg: {phi_t_st: 0.2094170773343479, phi_il: -0.05511808528375593, phi_k_st: 0.03533690836965643, phi_k_sw: -0.07987168340180437, phi_a_st: 0.1419570696421163, dphi_il: -0.41509159303631465, bias: 0.7920509154924589}
      stance_knee: {phi_k_st: -0.06393661212250934, dphi_k_st: -0.032809178207352276, bias: 0.05742988594302918}
      swing_knee: {phi_k_sw: 0.1786544995923981, dphi_k_sw: -0.011101802939378283, bias: -0.2490791113779545}
      stance_ankle: {phi_b: 0.09168635910725452, phi_k_st: -0.013182674428456151, phi_a_st: 0.1575336188315977, phi_a_sw: 0.16175695905253337, dphi_t_st: 0.04865344917510942, dphi_il: 0.10253420808031072, dphi_k_st: -0.10021431265805679, dphi_a_st: 0.016922385059470718, dphi_a_sw: 0.04287466141663328, bias: -0.4192706435367276}
      swing_ankle: {phi_a_sw: 0.03744648137530946, dphi_a_sw: 0.1553755091391431, bias: 0.023617719766064114}
      hip_adduction: {phi_a_st: 0.011343303554401022, dphi_a_st: 0.07065589311729246, phi_roll: 0.04781760188403547, phi_yaw: -0.0641394658069704, phi_add: 0.1499726209188211, dphi_roll: 0.3670109994295598, dphi_yaw: 0.09119227034723108, dphi_add: -0.06079695373966886, bias: 0.1733061668068185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9648662924942841, inter_leg: 1.0369876534062823, stance_knee: 1.0118142652778799, swing_knee: 1.082034825215891, stance_ankle: 0.9818288071443744, swing_ankle: 0.9288010764284463, hip_adduction: 1.0320410453538464}
    pd_gains:
      upper_body: {kp: 36.781671042607606, kd: 1.1176309526419188}
      inter_leg: {kp: 28.146598257383914, kd: 0.25085331390034654}
      stance_knee: {kp: 39.62720845842004, kd: 1.0675979578299117}
      swing_knee: {kp: 2.5822143417643937, kd: 0.08194876080953832}
      stance_ankle: {kp: 34.3150387600141, kd: 0.40324529386649544}
      swing_ankle: {kp: 6.606912246911947, kd: 0.3750912061143701}
      hip_adduction: {kp: 15.6643865128626, kd: 1.1646117922049888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12007763491358524, phi_a_st: 0.058507689986333704, dphi_b: -0.1478505269211858, dphi_k_st: 0.1368064752870536, dphi_k_sw: 0.0828580784557286, dphi_a_st: 0.02753643079137081, bias: -0.2982130510571992}
      inter_leg: {phi_t_st: 0.20130164123141425, phi_il: -0.09208697212717835, phi_k_st: 0.06682887701396366, phi_k_sw: -0.0806682968728165, phi_a_st: 0.15440524607517636, dphi_il: -0.4344841345078056, bias: 0.8023409834763076}
      stance_knee: {phi_k_st: -0.03744662974651096, dphi_k_st: -0.02766409372285324, bias: 0.05696491239725872}
      swing_knee: {phi_k_sw: 0.17629538616523988, dphi_k_sw: -0.008977722856889804, bias: -0.2525309442188069}
      stance_ankle: {phi_b: 0.09569918369146599, phi_k_st: -0.007620367248961379, phi_a_st: 0.15552704162711362, phi_a_sw: 0.16418960929340323, dphi_t_st: 0.05060919322066428, dphi_il: 0.10471278687627128, dphi_k_st: -0.1054862715404537, dphi_a_st: 0.02823507685511165, dphi_a_sw: 0.026115543185420847, bias: -0.4187952982386709}
      swing_ankle: {phi_a_sw: 0.056706752472014635, dphi_a_sw: 0.20371783187808398, bias: 0.012595448624914178}
      hip_adduction: {phi_a_st: 0.05595306073549352, dphi_a_st: 0.02672397716160074, phi_roll: 0.05016086013638958, phi_yaw: -0.05825574265247123, phi_add: 0.15110154578990498, dphi_roll: 0.3947293218368963, dphi_yaw: 0.09336973900627718, dphi_add: -0.06567177244699332, bias: 0.1582011230283629}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933545285448604, inter_leg: 1.0468026590913673, stance_knee: 0.977671419285885, swing_knee: 1.0695959811110838, stance_ankle: 0.9554131830845429, swing_ankle: 0.9077897406959803, hip_adduction: 1.0170410439569597}
    pd_gains:
      upper_body: {kp: 36.76283567237665, kd: 1.1088769910543532}
      inter_leg: {kp: 28.17205601404176, kd: 0.2553166245269168}
      stance_knee: {kp: 39.60960415718292, kd: 1.0915053013991336}
      swing_knee: {kp: 2.5628466265303813, kd: 0.05183302588699945}
      stance_ankle: {kp: 34.33512635550942, kd: 0.43080077832243613}
      swing_ankle: {kp: 6.619084316820637, kd: 0.39854980423532405}
      hip_adduction: {kp: 15.642644193494204, kd: 1.152710072220107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10805486471679641, phi_a_st: 0.0585692419587381, dphi_b: -0.1732125974063644, dphi_k_st: 0.15828404211084338, dphi_k_sw: 0.0741418180001814, dphi_a_st: 0.021442411083906876, bias: -0.27401831359218287}
      inter_leg: {phi_t_st: 0.18688458719408413, phi_il: -0.09821557331189576, phi_k_st: 0.02544534515471889, phi_k_sw: -0.08653359174327856, phi_a_st: 0.16109600029543644, dphi_il: -0.4309449597716602, bias: 0.7886905975156973}
      stance_knee: {phi_k_st: -0.04637139246253498, dphi_k_st: -0.01683534834276034, bias: 0.04460092112607894}
      swing_knee: {phi_k_sw: 0.16670291590768604, dphi_k_sw: -0.0036118434179416795, bias: -0.17515528604712288}
      stance_ankle: {phi_b: 0.07319411351389245, phi_k_st: -0.034304640244453455, phi_a_st: 0.16669234432775926, phi_a_sw: 0.18086186693336617, dphi_t_st: 0.047840555348345, dphi_il: 0.08408954602526353, dphi_k_st: -0.11487928772102289, dphi_a_st: 0.03235747080545605, dphi_a_sw: 0.0323818806448427, bias: -0.4177544592084802}
      swing_ankle: {phi_a_sw: 0.035358807999958726, dphi_a_sw: 0.20218880543366666, bias: 0.00883948342229724}
      hip_adduction: {phi_a_st: 0.04440735568792714, dphi_a_st: 0.014672430055120238, phi_roll: 0.04325378647613536, phi_yaw: -0.07506831498276305, phi_add: 0.17377373904131369, dphi_roll: 0.35831853043663814, dphi_yaw: 0.07293484425199638, dphi_add: -0.042133985197717466, bias: 0.16607029581560515}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9830438568595642, inter_leg: 1.0706189901839407, stance_knee: 0.9876420867616855, swing_knee: 1.0672275080687474, stance_ankle: 0.9574780791013732, swing_ankle: 0.9145187805563691, hip_adduction: 1.0438421827434574}
    pd_gains:
      upper_body: {kp: 36.7989711781711, kd: 1.1220924370210792}
      inter_leg: {kp: 28.16948913323889, kd: 0.24254706722528263}
      stance_knee: {kp: 39.61043219853662, kd: 1.095925764330808}
      swing_knee: {kp: 2.578083564708977, kd: 0.044825149348430404}
      stance_ankle: {kp: 34.33627602048245, kd: 0.4296415697411095}
      swing_ankle: {kp: 6.6206884216621775, kd: 0.39641472170834097}
      hip_adduction: {kp: 15.660682775329931, kd: 1.1521593831762993}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10625259107026067, phi_a_st: 0.05076529765028077, dphi_b: -0.2024514293764104, dphi_k_st: 0.14430628350376423, dphi_k_sw: 0.07537735081550848, dphi_a_st: 0.013874593239034729, bias: -0.2889040507349969}
      inter_leg: {phi_t_st: 0.18409301939404538, phi_il: -0.037837875339015364, phi_k_st: 0.04461240594079913, phi_k_sw: -0.1343001656700136, phi_a_st: 0.1625613966169837, dphi_il: -0.4035231554913988, bias: 0.7914088270974525}
      stance_knee: {phi_k_st: -0.05647134652839836, dphi_k_st: -0.010415638701914467, bias: 0.06059829869102717}
      swing_knee: {phi_k_sw: 0.1390835478013807, dphi_k_sw: -0.012461172653974534, bias: -0.18217340931965817}
      stance_ankle: {phi_b: 0.09968674917012527, phi_k_st: -0.0313873341373611, phi_a_st: 0.1796143526964132, phi_a_sw: 0.17070873651286145, dphi_t_st: 0.049514107341803386, dphi_il: 0.09170236167612437, dphi_k_st: -0.10694423963613553, dphi_a_st: 0.02394870319162515, dphi_a_sw: 0.014923511009897793, bias: -0.4218294563072538}
      swing_ankle: {phi_a_sw: 0.030704358739879492, dphi_a_sw: 0.18151315429324835, bias: 0.019959713008455993}
      hip_adduction: {phi_a_st: 0.04218012613698892, dphi_a_st: 0.006745143533225836, phi_roll: 0.045743971551027156, phi_yaw: -0.07478307331135291, phi_add: 0.14636679113553475, dphi_roll: 0.3757145077474423, dphi_yaw: 0.061269307317547206, dphi_add: -0.042532864539390515, bias: 0.17149990095611128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342891083528457, inter_leg: 1.0382406348574857, stance_knee: 0.9921023150781956, swing_knee: 1.0598854165964235, stance_ankle: 1.003994532582274, swing_ankle: 0.9496849293046656, hip_adduction: 1.0258569467408893}
    pd_gains:
      upper_body: {kp: 36.72129929354045, kd: 1.0805295169211364}
      inter_leg: {kp: 28.137856819618726, kd: 0.24970839917609713}
      stance_knee: {kp: 39.64404000409476, kd: 1.0870396954524688}
      swing_knee: {kp: 2.6327486224706913, kd: 0.046576325549750525}
      stance_ankle: {kp: 34.345491969670945, kd: 0.41949743475106227}
      swing_ankle: {kp: 6.618864203131312, kd: 0.40363588284208524}
      hip_adduction: {kp: 15.5725791234852, kd: 1.1198896837739092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11571401612702299, phi_a_st: 0.03387595737799491, dphi_b: -0.18867419824795612, dphi_k_st: 0.17518015956861055, dphi_k_sw: 0.074069788197808, dphi_a_st: 0.05746277439092043, bias: -0.24917182383624822}
      inter_leg: {phi_t_st: 0.1972763253431482, phi_il: -0.06691789696332534, phi_k_st: 0.023651579139305087, phi_k_sw: -0.12445284755364058, phi_a_st: 0.15604911349195255, dphi_il: -0.42740706139112505, bias: 0.7951109991022451}
      stance_knee: {phi_k_st: -0.045411349514765574, dphi_k_st: -0.023183821583020868, bias: 0.050209757045642234}
      swing_knee: {phi_k_sw: 0.1215325590018152, dphi_k_sw: 0.03330995208513871, bias: -0.17649005960219322}
      stance_ankle: {phi_b: 0.07929192079869431, phi_k_st: -0.013392789256680866, phi_a_st: 0.163710042976483, phi_a_sw: 0.17900314324393285, dphi_t_st: 0.07373537490303277, dphi_il: 0.09156057322367502, dphi_k_st: -0.07240020223302676, dphi_a_st: 0.02462854525276155, dphi_a_sw: 0.029384080094367077, bias: -0.4190043201954558}
      swing_ankle: {phi_a_sw: 0.08105423334887846, dphi_a_sw: 0.18114664843914727, bias: 0.03884131256463951}
      hip_adduction: {phi_a_st: 0.05977723332675719, dphi_a_st: -0.00015122814943481977, phi_roll: 0.06592930638422108, phi_yaw: -0.0849760585837837, phi_add: 0.16212043559849246, dphi_roll: 0.3719629243650936, dphi_yaw: 0.0531324550057653, dphi_add: -0.011939350845603436, bias: 0.1636311172703091}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347612279195552, inter_leg: 1.0105030303963385, stance_knee: 0.9839615867340792, swing_knee: 1.059460497208821, stance_ankle: 1.0119191661564604, swing_ankle: 0.9136178725506073, hip_adduction: 1.023675399016799}
    pd_gains:
      upper_body: {kp: 36.76105911206306, kd: 1.1160064860215853}
      inter_leg: {kp: 28.174199175473404, kd: 0.24715736333258453}
      stance_knee: {kp: 39.62679138099241, kd: 1.1050963447530329}
      swing_knee: {kp: 2.5388351175260615, kd: 0.032353694659024136}
      stance_ankle: {kp: 34.334602927909074, kd: 0.40830631271596085}
      swing_ankle: {kp: 6.6187854646319195, kd: 0.412006338190494}
      hip_adduction: {kp: 15.583188215603615, kd: 1.143251077597399}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1173274599861862, phi_a_st: 0.05518037976644436, dphi_b: -0.2016766120729781, dphi_k_st: 0.15319951850922078, dphi_k_sw: 0.0844473550054841, dphi_a_st: 0.03152276128819876, bias: -0.28391705827544056}
      inter_leg: {phi_t_st: 0.17786462095596653, phi_il: -0.08337012713410402, phi_k_st: 0.05074905577653657, phi_k_sw: -0.08748276410696114, phi_a_st: 0.1653168116740681, dphi_il: -0.4274324173074647, bias: 0.8189138894836714}
      stance_knee: {phi_k_st: -0.030023444415519338, dphi_k_st: 0.008476663592585278, bias: 0.05972831687848756}
      swing_knee: {phi_k_sw: 0.15453192616384223, dphi_k_sw: -0.0018034972796325795, bias: -0.16801103168219866}
      stance_ankle: {phi_b: 0.06715428862271774, phi_k_st: -0.021454928883372113, phi_a_st: 0.1619706572313762, phi_a_sw: 0.17069696681270263, dphi_t_st: 0.05979236889732047, dphi_il: 0.09251520110110927, dphi_k_st: -0.08829281286337558, dphi_a_st: 0.025501873396145087, dphi_a_sw: 0.03347979835508839, bias: -0.4086976656914739}
      swing_ankle: {phi_a_sw: 0.07725993268352174, dphi_a_sw: 0.19598730583029408, bias: 0.007854553980664794}
      hip_adduction: {phi_a_st: 0.0005027371602070287, dphi_a_st: 0.007981900741706046, phi_roll: 0.045157901950593424, phi_yaw: -0.07630087838606738, phi_add: 0.17352031073175408, dphi_roll: 0.3358607281379498, dphi_yaw: 0.07846638446762202, dphi_add: -0.03931805864222929, bias: 0.1679540102696817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373459077345991, inter_leg: 1.0867133738033732, stance_knee: 0.981343071079861, swing_knee: 1.0778033665577356, stance_ankle: 0.9676146972616362, swing_ankle: 0.9177885884360706, hip_adduction: 1.022347822281535}
    pd_gains:
      upper_body: {kp: 36.7677780837851, kd: 1.1062460253498176}
      inter_leg: {kp: 28.163550325923037, kd: 0.26125006517299126}
      stance_knee: {kp: 39.59529146194377, kd: 1.0977099599209585}
      swing_knee: {kp: 2.5676949839408056, kd: 0.03933590405068543}
      stance_ankle: {kp: 34.33181378951458, kd: 0.43124751895755137}
      swing_ankle: {kp: 6.615318284594638, kd: 0.4010969172692859}
      hip_adduction: {kp: 15.576089365084187, kd: 1.1550976200726508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338108165437786, phi_a_st: 0.07539143807533086, dphi_b: -0.16855581518661267, dphi_k_st: 0.15754411530895415, dphi_k_sw: 0.07071707932412201, dphi_a_st: 0.025619605574210908, bias: -0.2366787952548692}
      inter_leg: {phi_t_st: 0.18619024593815978, phi_il: -0.08602241905070936, phi_k_st: 0.032451820811976305, phi_k_sw: -0.08227240614878217, phi_a_st: 0.15646180236650156, dphi_il: -0.4348285847688716, bias: 0.7874477760462036}
      stance_knee: {phi_k_st: -0.07584983568523351, dphi_k_st: -0.010726633789163022, bias: 0.046395957630619}
      swing_knee: {phi_k_sw: 0.1770181117892949, dphi_k_sw: 0.0017323240499413674, bias: -0.1946228996470267}
      stance_ankle: {phi_b: 0.08133937649641332, phi_k_st: -0.03436565811494789, phi_a_st: 0.15783602958110926, phi_a_sw: 0.16764220103919134, dphi_t_st: 0.08027397367718361, dphi_il: 0.0847630180781287, dphi_k_st: -0.08411723816227354, dphi_a_st: 0.03566424516639655, dphi_a_sw: 0.02075125595513889, bias: -0.4152729268119315}
      swing_ankle: {phi_a_sw: 0.03154376597188609, dphi_a_sw: 0.16017903694600027, bias: 0.016736531074265443}
      hip_adduction: {phi_a_st: 0.03906039868364429, dphi_a_st: 0.04671968486124771, phi_roll: 0.05007307117854701, phi_yaw: -0.07257102080555553, phi_add: 0.1653402647239123, dphi_roll: 0.36183713272106605, dphi_yaw: 0.06773626779528676, dphi_add: 0.013599929460802861, bias: 0.14987841750877354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9545907798124859, inter_leg: 1.0140633045194822, stance_knee: 0.9971904042840903, swing_knee: 1.06956960432311, stance_ankle: 0.9841572601898585, swing_ankle: 0.9258404900075669, hip_adduction: 1.022738220143173}
    pd_gains:
      upper_body: {kp: 36.78962799281476, kd: 1.1267421200288532}
      inter_leg: {kp: 28.14586899619386, kd: 0.268741300283423}
      stance_knee: {kp: 39.627802727581745, kd: 1.107791163207288}
      swing_knee: {kp: 2.5830074907863607, kd: 0.04666947109696474}
      stance_ankle: {kp: 34.32400002493304, kd: 0.4167706411300296}
      swing_ankle: {kp: 6.606157729374623, kd: 0.40224445570885237}
      hip_adduction: {kp: 15.612619220861134, kd: 1.0944510352870718}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12552002127175135, phi_a_st: 0.02110464981804614, dphi_b: -0.15317434804105814, dphi_k_st: 0.1655741917187422, dphi_k_sw: 0.06390737533757458, dphi_a_st: 0.039731075413787634, bias: -0.2534945784966415}
      inter_leg: {phi_t_st: 0.21053967593532957, phi_il: -0.08317494596588114, phi_k_st: 0.07397545405606418, phi_k_sw: -0.12738375634961513, phi_a_st: 0.14204843729829247, dphi_il: -0.44021358338934147, bias: 0.81037481699006}
      stance_knee: {phi_k_st: -0.05832650012105915, dphi_k_st: -0.04187475386263749, bias: 0.05968955666625429}
      swing_knee: {phi_k_sw: 0.178166033223919, dphi_k_sw: 0.04547535264367842, bias: -0.18534577667701366}
      stance_ankle: {phi_b: 0.11171608465300181, phi_k_st: 0.002464444407032744, phi_a_st: 0.16427118988621578, phi_a_sw: 0.15826617910372487, dphi_t_st: 0.05970101609650992, dphi_il: 0.1011451669322957, dphi_k_st: -0.08127045549387651, dphi_a_st: 0.008311268397081758, dphi_a_sw: 0.03479916790794276, bias: -0.41374436184133745}
      swing_ankle: {phi_a_sw: 0.08388182701489098, dphi_a_sw: 0.14651062288065242, bias: 0.025009522049124096}
      hip_adduction: {phi_a_st: 0.04412309412020777, dphi_a_st: 0.0407521675095242, phi_roll: 0.052952695034433304, phi_yaw: -0.07394917839632212, phi_add: 0.169250938748856, dphi_roll: 0.4179206530570835, dphi_yaw: 0.11160740999935885, dphi_add: -0.007223991099718297, bias: 0.15820879566548118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331157351801855, inter_leg: 1.0863666638845206, stance_knee: 0.9877108609837766, swing_knee: 1.0477081607771888, stance_ankle: 0.9584498343500136, swing_ankle: 0.907894763954202, hip_adduction: 1.048259146094156}
    pd_gains:
      upper_body: {kp: 36.72109150149917, kd: 1.1278981338998761}
      inter_leg: {kp: 28.16507200923386, kd: 0.258776781715376}
      stance_knee: {kp: 39.64713893647303, kd: 1.1043433461468901}
      swing_knee: {kp: 2.607478582429786, kd: 0.052294895728377304}
      stance_ankle: {kp: 34.3378779057019, kd: 0.4154825269295369}
      swing_ankle: {kp: 6.611001949134861, kd: 0.4189828671428693}
      hip_adduction: {kp: 15.571978853698562, kd: 1.151601262051716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0801986247661099, phi_a_st: 0.06211480999567092, dphi_b: -0.15058071834052847, dphi_k_st: 0.14054920439991314, dphi_k_sw: 0.07291500224270538, dphi_a_st: 0.0310254838480989, bias: -0.2619033654540566}
      inter_leg: {phi_t_st: 0.20796862217786743, phi_il: -0.07712245513360415, phi_k_st: 0.02465526896124981, phi_k_sw: -0.11962808057051638, phi_a_st: 0.12180417032983569, dphi_il: -0.3889233566038086, bias: 0.8023941548389519}
      stance_knee: {phi_k_st: -0.0706159333207421, dphi_k_st: -0.04280686079604772, bias: 0.0434318194098328}
      swing_knee: {phi_k_sw: 0.1274129201930087, dphi_k_sw: -0.013222964095386562, bias: -0.23559662622535193}
      stance_ankle: {phi_b: 0.08997260585921539, phi_k_st: -0.020673510684222633, phi_a_st: 0.1456010768279525, phi_a_sw: 0.1403400460510502, dphi_t_st: 0.049182992341225217, dphi_il: 0.10232110160557137, dphi_k_st: -0.10140981570914842, dphi_a_st: 0.02392668549401982, dphi_a_sw: 0.02306487786775176, bias: -0.4136904111979819}
      swing_ankle: {phi_a_sw: 0.018395683907930664, dphi_a_sw: 0.1669398702979966, bias: 0.005292352665468786}
      hip_adduction: {phi_a_st: 0.06575847443025039, dphi_a_st: 0.06470948525378956, phi_roll: 0.04718443733201575, phi_yaw: -0.0953440305489679, phi_add: 0.15946990713040107, dphi_roll: 0.37423348378754845, dphi_yaw: 0.09241846416097924, dphi_add: -0.0032850738374255533, bias: 0.16251130758408056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373459077345991, inter_leg: 1.0207687173766995, stance_knee: 0.981343071079861, swing_knee: 1.0631683999178296, stance_ankle: 0.9563557582111848, swing_ankle: 0.9177885884360706, hip_adduction: 1.0305099258084252}
    pd_gains:
      upper_body: {kp: 36.774824362195375, kd: 1.1062460253498176}
      inter_leg: {kp: 28.171834773464763, kd: 0.23485361356974604}
      stance_knee: {kp: 39.60882092937859, kd: 1.127055502051566}
      swing_knee: {kp: 2.5676949839408056, kd: 0.05522226122440027}
      stance_ankle: {kp: 34.300752992926874, kd: 0.45549196420038435}
      swing_ankle: {kp: 6.689325241751663, kd: 0.4010969172692859}
      hip_adduction: {kp: 15.644043749665377, kd: 1.095765810275098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10897477437849135, phi_a_st: 0.07138481862050396, dphi_b: -0.16855581518661267, dphi_k_st: 0.15754411530895415, dphi_k_sw: 0.07071707932412201, dphi_a_st: 0.019033700328974796, bias: -0.25935609671119186}
      inter_leg: {phi_t_st: 0.18619024593815978, phi_il: -0.05639132189231292, phi_k_st: 0.032451820811976305, phi_k_sw: -0.08227240614878217, phi_a_st: 0.1417516508781728, dphi_il: -0.4348285847688716, bias: 0.7793008126162677}
      stance_knee: {phi_k_st: -0.035505810076501096, dphi_k_st: -0.01920791113190095, bias: 0.03333850828742856}
      swing_knee: {phi_k_sw: 0.12208877004979597, dphi_k_sw: 0.013524113951179787, bias: -0.17506339735406656}
      stance_ankle: {phi_b: 0.0733264274145384, phi_k_st: -0.03436565811494789, phi_a_st: 0.16872601047676822, phi_a_sw: 0.16764220103919134, dphi_t_st: 0.06255517124161496, dphi_il: 0.09350897127239341, dphi_k_st: -0.11525051931461718, dphi_a_st: 0.0431499205108183, dphi_a_sw: 0.03313757460103616, bias: -0.40908042670079564}
      swing_ankle: {phi_a_sw: 0.03154376597188609, dphi_a_sw: 0.19991177602818083, bias: 0.01691112781203128}
      hip_adduction: {phi_a_st: 0.03906039868364429, dphi_a_st: 0.01176546802192602, phi_roll: 0.04696915060854718, phi_yaw: -0.07485541654487438, phi_add: 0.16848091003525623, dphi_roll: 0.40547255505162155, dphi_yaw: 0.06615746776636934, dphi_add: -0.041018573354309876, bias: 0.16641614256723494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458748168099287, inter_leg: 1.040329016544699, stance_knee: 1.041205808643198, swing_knee: 1.0775777763321799, stance_ankle: 0.9567314832525707, swing_ankle: 0.9160262165111449, hip_adduction: 1.038422248330417}
    pd_gains:
      upper_body: {kp: 36.763424984780386, kd: 1.1164021069197176}
      inter_leg: {kp: 28.15101375013709, kd: 0.2466139907323003}
      stance_knee: {kp: 39.62172902198139, kd: 1.089476556296904}
      swing_knee: {kp: 2.5791094184932444, kd: 0.0391177249156789}
      stance_ankle: {kp: 34.318815841545316, kd: 0.41015074310664235}
      swing_ankle: {kp: 6.616837040757525, kd: 0.3991366662345203}
      hip_adduction: {kp: 15.65926518784554, kd: 1.1487019971682921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10907861675055637, phi_a_st: 0.06159649297284739, dphi_b: -0.1653533373152135, dphi_k_st: 0.16763031106859785, dphi_k_sw: 0.08141880197866916, dphi_a_st: -0.01585835333231998, bias: -0.3020641803516684}
      inter_leg: {phi_t_st: 0.20754197531203164, phi_il: -0.08358233077314231, phi_k_st: 0.06919422346064656, phi_k_sw: -0.08986631194704271, phi_a_st: 0.15210301540484333, dphi_il: -0.4426181224993309, bias: 0.7915433590553701}
      stance_knee: {phi_k_st: -0.045734906661920774, dphi_k_st: -0.025763642709904947, bias: 0.0579054561455679}
      swing_knee: {phi_k_sw: 0.16664451158715782, dphi_k_sw: 0.03934800074845288, bias: -0.23180564265236087}
      stance_ankle: {phi_b: 0.06662242653133285, phi_k_st: 0.003630829838552729, phi_a_st: 0.1578653362286409, phi_a_sw: 0.16720067582313053, dphi_t_st: 0.052171989327753965, dphi_il: 0.1078822501034964, dphi_k_st: -0.08026322424911, dphi_a_st: 0.02587009176804204, dphi_a_sw: 0.027665227951708258, bias: -0.3953480188471941}
      swing_ankle: {phi_a_sw: 0.0244215324585235, dphi_a_sw: 0.19530906650855748, bias: 0.019957073509040666}
      hip_adduction: {phi_a_st: 0.053382639650276696, dphi_a_st: 0.031020895457246733, phi_roll: 0.04387381036220417, phi_yaw: -0.06384472406674749, phi_add: 0.15433133894065224, dphi_roll: 0.3988096760807193, dphi_yaw: 0.07944563496601907, dphi_add: -0.040230728172179445, bias: 0.16227915311511323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943254637430504, inter_leg: 1.0788965195010594, stance_knee: 0.9868130212103198, swing_knee: 1.0762945200448848, stance_ankle: 0.9945769833427957, swing_ankle: 0.9438591273299659, hip_adduction: 1.020940052812737}
    pd_gains:
      upper_body: {kp: 36.77383223026903, kd: 1.0903822420590261}
      inter_leg: {kp: 28.184712833887442, kd: 0.26249148197784156}
      stance_knee: {kp: 39.63235968142011, kd: 1.0918388190431114}
      swing_knee: {kp: 2.5835112157675457, kd: 0.050582950437246386}
      stance_ankle: {kp: 34.34422417610476, kd: 0.42369001473732937}
      swing_ankle: {kp: 6.6281279373081565, kd: 0.3887877188659061}
      hip_adduction: {kp: 15.57040594591016, kd: 1.1680876084652363}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13295969959799606, phi_a_st: 0.06189525040949615, dphi_b: -0.20482553181146737, dphi_k_st: 0.1601214484279508, dphi_k_sw: 0.07276977902028652, dphi_a_st: 0.03556430551007095, bias: -0.24509845959515653}
      inter_leg: {phi_t_st: 0.22660180070647548, phi_il: -0.08766056456902355, phi_k_st: 0.051782885622179496, phi_k_sw: -0.11809723125258699, phi_a_st: 0.14862175236233838, dphi_il: -0.44075447820586533, bias: 0.7748421120430286}
      stance_knee: {phi_k_st: -0.03600931407620238, dphi_k_st: -0.02725235991909014, bias: 0.043018233987419136}
      swing_knee: {phi_k_sw: 0.1546152469942467, dphi_k_sw: 0.01609345696376703, bias: -0.18765966054776137}
      stance_ankle: {phi_b: 0.09662110766239698, phi_k_st: -0.01308593099819334, phi_a_st: 0.16133120208508508, phi_a_sw: 0.1511504242109977, dphi_t_st: 0.0502105595745766, dphi_il: 0.09512088162970321, dphi_k_st: -0.10042095869545731, dphi_a_st: 0.027075456398797656, dphi_a_sw: 0.024818425713097354, bias: -0.38435267906853005}
      swing_ankle: {phi_a_sw: 0.09672840539726736, dphi_a_sw: 0.17156206111512395, bias: 0.019417427373755097}
      hip_adduction: {phi_a_st: -0.005769321574519919, dphi_a_st: 0.05075309788698018, phi_roll: 0.05574739349154009, phi_yaw: -0.058240442563826676, phi_add: 0.1692436546073545, dphi_roll: 0.35646749028004876, dphi_yaw: 0.0738889063910127, dphi_add: -0.02649580742911997, bias: 0.16568263657365187}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9679774490780035, inter_leg: 1.0466100746145772, stance_knee: 0.9949448013834497, swing_knee: 1.0642049980618469, stance_ankle: 0.9921052980430447, swing_ankle: 0.9171953056591463, hip_adduction: 1.0226637772772766}
    pd_gains:
      upper_body: {kp: 36.79237132147353, kd: 1.1208478000410744}
      inter_leg: {kp: 28.17173149057171, kd: 0.24590154794607444}
      stance_knee: {kp: 39.63243056844909, kd: 1.0840565655885122}
      swing_knee: {kp: 2.5874381391358092, kd: 0.031368987624148484}
      stance_ankle: {kp: 34.28891004926106, kd: 0.41372941072856595}
      swing_ankle: {kp: 6.613761646218764, kd: 0.3977664130230231}
      hip_adduction: {kp: 15.663019321954579, kd: 1.116481903324203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1084163232464366, phi_a_st: 0.050707654314352375, dphi_b: -0.18415216708119134, dphi_k_st: 0.1690001890629548, dphi_k_sw: 0.07609265881014883, dphi_a_st: -0.009314563067418067, bias: -0.260972409266347}
      inter_leg: {phi_t_st: 0.21422765754660242, phi_il: -0.09372418774361978, phi_k_st: 0.03733240255346769, phi_k_sw: -0.09889037159701175, phi_a_st: 0.1650364733197341, dphi_il: -0.4061516816881906, bias: 0.7989858870408043}
      stance_knee: {phi_k_st: -0.04079636893564861, dphi_k_st: -0.054256381527905906, bias: 0.06481593427403132}
      swing_knee: {phi_k_sw: 0.1289482835325006, dphi_k_sw: 0.043631022904692236, bias: -0.17390727780852785}
      stance_ankle: {phi_b: 0.10342680482263113, phi_k_st: -0.02081197986427022, phi_a_st: 0.17111228996568564, phi_a_sw: 0.14514829857983105, dphi_t_st: 0.05620232123614692, dphi_il: 0.08384820620488286, dphi_k_st: -0.1139387459019531, dphi_a_st: 0.0381371478655275, dphi_a_sw: 0.0191149236674629, bias: -0.4142439718332253}
      swing_ankle: {phi_a_sw: 0.03334483241661643, dphi_a_sw: 0.19591242165277797, bias: 0.022264716330425482}
      hip_adduction: {phi_a_st: 0.05439806953927387, dphi_a_st: 0.055385184135754724, phi_roll: 0.04961050659279283, phi_yaw: -0.08205750197899885, phi_add: 0.15192879343202204, dphi_roll: 0.3730032641711557, dphi_yaw: 0.08184459107040663, dphi_add: -0.0039911564608503, bias: 0.1626542592287162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509710623867779, inter_leg: 1.0801168291489511, stance_knee: 1.0499201305780446, swing_knee: 1.07067112785256, stance_ankle: 0.9651413686773346, swing_ankle: 0.8955764251523467, hip_adduction: 1.021458306480336}
    pd_gains:
      upper_body: {kp: 36.75164740053724, kd: 1.1233918061958919}
      inter_leg: {kp: 28.166053025309335, kd: 0.26402344559467855}
      stance_knee: {kp: 39.631622196030996, kd: 1.117925733157267}
      swing_knee: {kp: 2.6162630375299725, kd: 0.05930047546131855}
      stance_ankle: {kp: 34.33492206702292, kd: 0.4257263588027528}
      swing_ankle: {kp: 6.614426791922065, kd: 0.39015334835229154}
      hip_adduction: {kp: 15.574035589707819, kd: 1.1652830113094785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09216840672618659, phi_a_st: 0.07627858370438476, dphi_b: -0.1792510366885403, dphi_k_st: 0.17279997992340823, dphi_k_sw: 0.07050095314194306, dphi_a_st: 0.025160686250563728, bias: -0.2937014071517894}
      inter_leg: {phi_t_st: 0.18806374768046874, phi_il: -0.09032646490671804, phi_k_st: 0.022747535802310648, phi_k_sw: -0.11435888676736997, phi_a_st: 0.13366566556633497, dphi_il: -0.3745098195112227, bias: 0.7902556411973403}
      stance_knee: {phi_k_st: -0.06863437857228691, dphi_k_st: -0.009843553431669325, bias: 0.04419528008937331}
      swing_knee: {phi_k_sw: 0.11892095367889094, dphi_k_sw: 0.02215379000125051, bias: -0.2050472854904254}
      stance_ankle: {phi_b: 0.10595380336791903, phi_k_st: 0.00039282886972290265, phi_a_st: 0.1625500435294341, phi_a_sw: 0.1543905379825649, dphi_t_st: 0.047922592668462945, dphi_il: 0.09811068491732651, dphi_k_st: -0.08168586346102331, dphi_a_st: 0.03302581309621996, dphi_a_sw: 0.011075142026814411, bias: -0.4096851355247087}
      swing_ankle: {phi_a_sw: 0.08539608141964909, dphi_a_sw: 0.1390584483170417, bias: 0.03784408160098897}
      hip_adduction: {phi_a_st: 0.03656600958050684, dphi_a_st: 0.06433300810351707, phi_roll: 0.05152132673666962, phi_yaw: -0.07034294662490795, phi_add: 0.16681500551503925, dphi_roll: 0.39529919549389286, dphi_yaw: 0.06604576219109182, dphi_add: -0.018890595542900936, bias: 0.15530116078908304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369373801821006, inter_leg: 1.0803778888345552, stance_knee: 0.9999234833018364, swing_knee: 1.0684200749533956, stance_ankle: 0.9945243511523966, swing_ankle: 0.9186974310206666, hip_adduction: 1.0511904606184483}
    pd_gains:
      upper_body: {kp: 36.7650261519592, kd: 1.1177452794359208}
      inter_leg: {kp: 28.16817058503777, kd: 0.2650609175594562}
      stance_knee: {kp: 39.61339365547381, kd: 1.1013449225000398}
      swing_knee: {kp: 2.5769704013271055, kd: 0.045528875171536407}
      stance_ankle: {kp: 34.330650422839916, kd: 0.41071655790535105}
      swing_ankle: {kp: 6.609353346151026, kd: 0.3904234570577013}
      hip_adduction: {kp: 15.574418051953572, kd: 1.1482125999588453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11375545110290726, phi_a_st: 0.059945389469846636, dphi_b: -0.18082540370592617, dphi_k_st: 0.17129994995191106, dphi_k_sw: 0.06896698574443691, dphi_a_st: 0.02374662645787943, bias: -0.28004390430727716}
      inter_leg: {phi_t_st: 0.2084014377824265, phi_il: -0.09497069171437092, phi_k_st: 0.04662096363308534, phi_k_sw: -0.12631743126702788, phi_a_st: 0.1603174233961566, dphi_il: -0.43750883307803895, bias: 0.794567513439906}
      stance_knee: {phi_k_st: -0.05780166090456268, dphi_k_st: -0.00863302335393075, bias: 0.066976280745951}
      swing_knee: {phi_k_sw: 0.10071671800928707, dphi_k_sw: 0.00246700741604214, bias: -0.19741036055998007}
      stance_ankle: {phi_b: 0.07420975885408015, phi_k_st: -0.01352324194098162, phi_a_st: 0.1682022109027185, phi_a_sw: 0.15706680201153317, dphi_t_st: 0.050302376245801445, dphi_il: 0.08842549948590081, dphi_k_st: -0.11578565840742157, dphi_a_st: 0.03942077546107036, dphi_a_sw: 0.02917306987981164, bias: -0.4039953184878906}
      swing_ankle: {phi_a_sw: 0.09189699032132528, dphi_a_sw: 0.14894313066585238, bias: 0.0161549082882953}
      hip_adduction: {phi_a_st: 0.05835109330767852, dphi_a_st: 0.02081511112740463, phi_roll: 0.046327335425029835, phi_yaw: -0.054447996695218326, phi_add: 0.1507482189738367, dphi_roll: 0.4104379727838716, dphi_yaw: 0.059402447938079424, dphi_add: -0.031091192161524013, bias: 0.17552242613366437}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934819483027468, inter_leg: 1.0720334346850713, stance_knee: 1.014627480562441, swing_knee: 1.0577103245520896, stance_ankle: 0.9642791206100058, swing_ankle: 0.9006213457515474, hip_adduction: 1.0395099263138525}
    pd_gains:
      upper_body: {kp: 36.757882168633216, kd: 1.1086557579461171}
      inter_leg: {kp: 28.18052350945102, kd: 0.25000474407129036}
      stance_knee: {kp: 39.612976992801684, kd: 1.0984828693909772}
      swing_knee: {kp: 2.581630795845438, kd: 0.04188296736687824}
      stance_ankle: {kp: 34.325777379716094, kd: 0.41100922927903255}
      swing_ankle: {kp: 6.607713646890298, kd: 0.39972455664449286}
      hip_adduction: {kp: 15.648393631532008, kd: 1.145374364397236}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08362843126162045, phi_a_st: 0.0659428377119951, dphi_b: -0.1481752184931938, dphi_k_st: 0.16478012670398423, dphi_k_sw: 0.0781493344147004, dphi_a_st: 0.03443806665070894, bias: -0.2908872670578435}
      inter_leg: {phi_t_st: 0.1833611065974815, phi_il: -0.0878015088970832, phi_k_st: 0.04367983529777985, phi_k_sw: -0.08718997038567457, phi_a_st: 0.1599978229152883, dphi_il: -0.43521056903478617, bias: 0.799965079450279}
      stance_knee: {phi_k_st: -0.04393193387325478, dphi_k_st: 0.03939372330944519, bias: 0.04085699940195443}
      swing_knee: {phi_k_sw: 0.12038938345607601, dphi_k_sw: 0.0031130159945022334, bias: -0.20351930440650096}
      stance_ankle: {phi_b: 0.08823760609367333, phi_k_st: -0.008451046248772694, phi_a_st: 0.16065679570947708, phi_a_sw: 0.15303071511512742, dphi_t_st: 0.038065273007978656, dphi_il: 0.09209916431202311, dphi_k_st: -0.10682092609399725, dphi_a_st: 0.027168664175730366, dphi_a_sw: 0.0297167089506852, bias: -0.41165799462570923}
      swing_ankle: {phi_a_sw: 0.02992819326482631, dphi_a_sw: 0.20760996789393235, bias: 0.005026605398707254}
      hip_adduction: {phi_a_st: 0.025219194761295406, dphi_a_st: 0.0662898505013919, phi_roll: 0.05158704076215311, phi_yaw: -0.0987580138151347, phi_add: 0.1512242881801506, dphi_roll: 0.37231654962207844, dphi_yaw: 0.07316193552026456, dphi_add: -0.0435055298990993, bias: 0.18140891600705641}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405552607674341, inter_leg: 1.0719462138731206, stance_knee: 1.01149704338866, swing_knee: 1.0749317564798393, stance_ankle: 0.9744460347332079, swing_ankle: 0.9242441143357342, hip_adduction: 1.041009829201636}
    pd_gains:
      upper_body: {kp: 36.76176435887814, kd: 1.11723122583508}
      inter_leg: {kp: 28.14715964824621, kd: 0.29263153709459455}
      stance_knee: {kp: 39.626507732735284, kd: 1.0986176794007796}
      swing_knee: {kp: 2.575332335173178, kd: 0.03795165109892541}
      stance_ankle: {kp: 34.33123589969192, kd: 0.4103671627247169}
      swing_ankle: {kp: 6.6069284887794675, kd: 0.3915679355979515}
      hip_adduction: {kp: 15.574880554737907, kd: 1.1631125835787335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12855253335474337, phi_a_st: 0.020760141965484726, dphi_b: -0.18871214768547276, dphi_k_st: 0.1482236407766185, dphi_k_sw: 0.06531274230046841, dphi_a_st: 0.03833544426385415, bias: -0.2481099910261021}
      inter_leg: {phi_t_st: 0.20986323654434738, phi_il: -0.08047802582468457, phi_k_st: 0.05406769134607177, phi_k_sw: -0.12558582709685973, phi_a_st: 0.15912135416321638, dphi_il: -0.43165729144150905, bias: 0.7961169542465072}
      stance_knee: {phi_k_st: -0.044405833770055234, dphi_k_st: -0.034272181872184275, bias: 0.05951674086571715}
      swing_knee: {phi_k_sw: 0.18012665396004152, dphi_k_sw: 0.04160974792546169, bias: -0.231183011983857}
      stance_ankle: {phi_b: 0.08870290472832608, phi_k_st: -0.014711595981117535, phi_a_st: 0.1779579440924456, phi_a_sw: 0.17615895442213386, dphi_t_st: 0.07199240841777221, dphi_il: 0.11216606382025025, dphi_k_st: -0.07308741218595706, dphi_a_st: 0.03295806995280086, dphi_a_sw: 0.04286634899671315, bias: -0.42546851266160485}
      swing_ankle: {phi_a_sw: 0.028471135964826817, dphi_a_sw: 0.16198139891166982, bias: 0.018736807708342636}
      hip_adduction: {phi_a_st: 0.04918866170555494, dphi_a_st: 0.019479350497115716, phi_roll: 0.06936239147427584, phi_yaw: -0.06392383493945636, phi_add: 0.16728294816125974, dphi_roll: 0.4188125301075097, dphi_yaw: 0.0595025945361422, dphi_add: -0.009014179450485226, bias: 0.16469739463507607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9722943598120354, inter_leg: 1.0745514630891047, stance_knee: 1.0283827092553004, swing_knee: 1.049306134448386, stance_ankle: 0.9570821984371983, swing_ankle: 0.9166376196726266, hip_adduction: 1.0554913662017087}
    pd_gains:
      upper_body: {kp: 36.79092184263685, kd: 1.1215138467478154}
      inter_leg: {kp: 28.15469033116076, kd: 0.2301764378746063}
      stance_knee: {kp: 39.57683616799609, kd: 1.100915891401764}
      swing_knee: {kp: 2.6108464144976384, kd: 0.05115766697660259}
      stance_ankle: {kp: 34.30563828641148, kd: 0.4202694069686163}
      swing_ankle: {kp: 6.59761282535082, kd: 0.428131720457451}
      hip_adduction: {kp: 15.651494487556251, kd: 1.1074073521755319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09121810102870567, phi_a_st: 0.08573489288042131, dphi_b: -0.1781760307165966, dphi_k_st: 0.136997025724925, dphi_k_sw: 0.06869031073000512, dphi_a_st: 0.03302886403253773, bias: -0.2667362814377209}
      inter_leg: {phi_t_st: 0.19685558501966396, phi_il: -0.0661802198350836, phi_k_st: 0.03277178688633561, phi_k_sw: -0.12849897824672088, phi_a_st: 0.13403707818615201, dphi_il: -0.39042300922470524, bias: 0.8204656908395235}
      stance_knee: {phi_k_st: -0.040896202999688006, dphi_k_st: -0.038073735485566536, bias: 0.05136942319752173}
      swing_knee: {phi_k_sw: 0.12944273243580165, dphi_k_sw: 0.009053669040773201, bias: -0.23283131101278678}
      stance_ankle: {phi_b: 0.08291755354911093, phi_k_st: -0.025546884308724524, phi_a_st: 0.151633030912991, phi_a_sw: 0.15062349669179004, dphi_t_st: 0.057108643471379984, dphi_il: 0.09028684951003524, dphi_k_st: -0.10883963569742076, dphi_a_st: 0.006609613948107871, dphi_a_sw: 0.03395935994145338, bias: -0.3997040669396438}
      swing_ankle: {phi_a_sw: 0.05235659411362619, dphi_a_sw: 0.196756133578161, bias: 0.04201108191132326}
      hip_adduction: {phi_a_st: 0.06092671505707268, dphi_a_st: 0.006522792626201322, phi_roll: 0.042167671085024123, phi_yaw: -0.0834704950043785, phi_add: 0.17188959710283383, dphi_roll: 0.42308535512872786, dphi_yaw: 0.06635512520780308, dphi_add: -0.02041823278703484, bias: 0.1823359479193347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.948450206866728, inter_leg: 1.0674522861866305, stance_knee: 0.9958356997008069, swing_knee: 1.0755478708246198, stance_ankle: 0.9920430248878512, swing_ankle: 0.9308277378955685, hip_adduction: 1.0469670860047433}
    pd_gains:
      upper_body: {kp: 36.78843857940322, kd: 1.1302682579665675}
      inter_leg: {kp: 28.18082476876906, kd: 0.23190113573678134}
      stance_knee: {kp: 39.579171997158845, kd: 1.1022606558630959}
      swing_knee: {kp: 2.615097440254939, kd: 0.04794636402105757}
      stance_ankle: {kp: 34.31029340487221, kd: 0.41817958592510746}
      swing_ankle: {kp: 6.602004541859555, kd: 0.42718668171180163}
      hip_adduction: {kp: 15.583185153975052, kd: 1.1672701291652188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09302125259577422, phi_a_st: 0.08426903337956883, dphi_b: -0.14995830332782012, dphi_k_st: 0.1694819014070812, dphi_k_sw: 0.05793797864789189, dphi_a_st: -0.010555032288756648, bias: -0.3022087721459066}
      inter_leg: {phi_t_st: 0.1983290513284984, phi_il: -0.07436065324373034, phi_k_st: 0.0341244187351526, phi_k_sw: -0.13113988789252307, phi_a_st: 0.15338494661444252, dphi_il: -0.4222918342838989, bias: 0.7960765151857003}
      stance_knee: {phi_k_st: -0.03649102170550882, dphi_k_st: -0.03530909660411219, bias: 0.04423168835679929}
      swing_knee: {phi_k_sw: 0.17724262355544745, dphi_k_sw: 0.008052612004255956, bias: -0.18016507161894899}
      stance_ankle: {phi_b: 0.07515860795510071, phi_k_st: 0.007748710786301098, phi_a_st: 0.17025238108673774, phi_a_sw: 0.15468310005435326, dphi_t_st: 0.05606384960849433, dphi_il: 0.08920692631821574, dphi_k_st: -0.1021472493004444, dphi_a_st: 0.00915829701101015, dphi_a_sw: 0.03166806797945247, bias: -0.4048882164660385}
      swing_ankle: {phi_a_sw: 0.08712115291926875, dphi_a_sw: 0.17281291726688042, bias: 0.044353816848894737}
      hip_adduction: {phi_a_st: 0.03719671819478376, dphi_a_st: 0.00327630333966779, phi_roll: 0.04874052338258109, phi_yaw: -0.07820473574340205, phi_add: 0.16551526728176383, dphi_roll: 0.4129799451626803, dphi_yaw: 0.06553414750236944, dphi_add: -0.030609151420567242, bias: 0.17548505192457983}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458748168099287, inter_leg: 1.0412553755160674, stance_knee: 1.0142059201302902, swing_knee: 1.0696860429731916, stance_ankle: 1.0010277477550966, swing_ankle: 0.8768688246760706, hip_adduction: 1.0233587180502801}
    pd_gains:
      upper_body: {kp: 36.79068673972189, kd: 1.1164021069197176}
      inter_leg: {kp: 28.137858519907777, kd: 0.27757317018932504}
      stance_knee: {kp: 39.62172902198139, kd: 1.0798852978134135}
      swing_knee: {kp: 2.633209068258187, kd: 0.04248271918196965}
      stance_ankle: {kp: 34.33013666077835, kd: 0.4188712788214519}
      swing_ankle: {kp: 6.607566960198141, kd: 0.4093259544190598}
      hip_adduction: {kp: 15.65961260825018, kd: 1.1493515808093142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13175042292068065, phi_a_st: 0.06159649297284739, dphi_b: -0.1917105663630962, dphi_k_st: 0.14546099915234373, dphi_k_sw: 0.06522498442489143, dphi_a_st: -0.01585835333231998, bias: -0.24360941782422516}
      inter_leg: {phi_t_st: 0.20754197531203164, phi_il: -0.05511808528375593, phi_k_st: 0.03499581646122184, phi_k_sw: -0.11920859106941606, phi_a_st: 0.15210301540484333, dphi_il: -0.41509159303631465, bias: 0.8075057279859073}
      stance_knee: {phi_k_st: -0.0469285501536614, dphi_k_st: -0.025763642709904947, bias: 0.037871791038889595}
      swing_knee: {phi_k_sw: 0.17747112441405843, dphi_k_sw: 0.039820855854388874, bias: -0.23150697166397355}
      stance_ankle: {phi_b: 0.09168635910725452, phi_k_st: -0.012342235660865664, phi_a_st: 0.1578653362286409, phi_a_sw: 0.15477140892361918, dphi_t_st: 0.0594674171187104, dphi_il: 0.10507166168013558, dphi_k_st: -0.0721653875437234, dphi_a_st: 0.016922385059470718, dphi_a_sw: 0.027665227951708258, bias: -0.3953480188471941}
      swing_ankle: {phi_a_sw: 0.05182711359386216, dphi_a_sw: 0.15733484465576097, bias: 0.026096417447468996}
      hip_adduction: {phi_a_st: 0.011343303554401022, dphi_a_st: 0.031020895457246733, phi_roll: 0.04781760188403547, phi_yaw: -0.0641394658069704, phi_add: 0.14672415228772848, dphi_roll: 0.3670109994295598, dphi_yaw: 0.062355629560809124, dphi_add: -0.022362173435031253, bias: 0.17029991500632666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9754576059319953, inter_leg: 1.0095205855466352, stance_knee: 0.9822691811186222, swing_knee: 1.0630299599761437, stance_ankle: 1.0028989861915323, swing_ankle: 0.9522170665712534, hip_adduction: 1.0168766326188072}
    pd_gains:
      upper_body: {kp: 36.77616216692909, kd: 1.1227562035716931}
      inter_leg: {kp: 28.178920977024493, kd: 0.2511308959033622}
      stance_knee: {kp: 39.62668567204938, kd: 1.1007882312378112}
      swing_knee: {kp: 2.5493727066437377, kd: 0.060132825477239416}
      stance_ankle: {kp: 34.32106103130461, kd: 0.427741859121872}
      swing_ankle: {kp: 6.620873140959824, kd: 0.41208716178288757}
      hip_adduction: {kp: 15.58315024077434, kd: 1.1339367822262625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12740315061634724, phi_a_st: 0.05567560215506616, dphi_b: -0.20365124721703526, dphi_k_st: 0.1593266246442672, dphi_k_sw: 0.06879933793538082, dphi_a_st: 0.04202275435406462, bias: -0.24596769051640108}
      inter_leg: {phi_t_st: 0.17722587396712508, phi_il: -0.09702032654096464, phi_k_st: 0.06033842355878856, phi_k_sw: -0.11807360056574036, phi_a_st: 0.15556658813098556, dphi_il: -0.4265975156750442, bias: 0.8091119384768161}
      stance_knee: {phi_k_st: -0.03083101629397531, dphi_k_st: 0.00972580639097215, bias: 0.037139381407573786}
      swing_knee: {phi_k_sw: 0.16611857542933733, dphi_k_sw: 0.034017344767598955, bias: -0.184157538153762}
      stance_ankle: {phi_b: 0.10278661277392565, phi_k_st: -0.011868671950370767, phi_a_st: 0.16768593559062966, phi_a_sw: 0.14276634670579275, dphi_t_st: 0.07248245464284879, dphi_il: 0.09264455809612274, dphi_k_st: -0.09463750995747701, dphi_a_st: 0.0308603409577139, dphi_a_sw: 0.04078229123497477, bias: -0.38943435422409484}
      swing_ankle: {phi_a_sw: 0.08292037043472418, dphi_a_sw: 0.182940168266069, bias: 0.028540298640509505}
      hip_adduction: {phi_a_st: 0.0072525869769493444, dphi_a_st: 0.009812634718459789, phi_roll: 0.05610585302954065, phi_yaw: -0.06605266311482755, phi_add: 0.16950607330818862, dphi_roll: 0.33986048894797644, dphi_yaw: 0.0718453733790117, dphi_add: -0.02160601951758097, bias: 0.1719268757270943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388454110180762, inter_leg: 1.0743168600080326, stance_knee: 0.9908544058946654, swing_knee: 1.0698433794013815, stance_ankle: 0.9593439630128662, swing_ankle: 0.9201017511595743, hip_adduction: 1.0427554932934497}
    pd_gains:
      upper_body: {kp: 36.767250346962705, kd: 1.1224279901723384}
      inter_leg: {kp: 28.173739484495936, kd: 0.2538659216936958}
      stance_knee: {kp: 39.614324716769985, kd: 1.0784406583862005}
      swing_knee: {kp: 2.580779043069838, kd: 0.043971521709095227}
      stance_ankle: {kp: 34.32739276264927, kd: 0.4088974884156403}
      swing_ankle: {kp: 6.685246616417215, kd: 0.3991366662345203}
      hip_adduction: {kp: 15.65926518784554, kd: 1.1115224320876353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10907861675055637, phi_a_st: 0.059910870252587484, dphi_b: -0.16650092446414028, dphi_k_st: 0.1414064517092635, dphi_k_sw: 0.08206688069111687, dphi_a_st: 0.02248065867818127, bias: -0.277048200669861}
      inter_leg: {phi_t_st: 0.20570621834058925, phi_il: -0.0902237822172938, phi_k_st: 0.03533690836965643, phi_k_sw: -0.08986631194704271, phi_a_st: 0.13505164217456686, dphi_il: -0.4426181224993309, bias: 0.7915433590553701}
      stance_knee: {phi_k_st: -0.06393661212250934, dphi_k_st: -0.015606471954988339, bias: 0.05742988594302918}
      swing_knee: {phi_k_sw: 0.16664451158715782, dphi_k_sw: -0.0007583463821124832, bias: -0.2490791113779545}
      stance_ankle: {phi_b: 0.06662242653133285, phi_k_st: -0.028665812663554027, phi_a_st: 0.1583500916680745, phi_a_sw: 0.16720067582313053, dphi_t_st: 0.052171989327753965, dphi_il: 0.09875148853788907, dphi_k_st: -0.10021431265805679, dphi_a_st: 0.019200213454602242, dphi_a_sw: 0.03010745725297927, bias: -0.4192706435367276}
      swing_ankle: {phi_a_sw: 0.03744648137530946, dphi_a_sw: 0.19530906650855748, bias: 0.018750205946138673}
      hip_adduction: {phi_a_st: 0.05829694157356499, dphi_a_st: 0.07065589311729246, phi_roll: 0.0521087927067465, phi_yaw: -0.075342124630732, phi_add: 0.1499726209188211, dphi_roll: 0.36355222109367585, dphi_yaw: 0.07235796610879712, dphi_add: -0.06079695373966886, bias: 0.1733061668068185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9706930352793663, inter_leg: 1.0223897321025213, stance_knee: 0.9932070653489061, swing_knee: 1.0674169727416536, stance_ankle: 0.9883210532080514, swing_ankle: 0.877432210997523, hip_adduction: 1.0186561227284627}
    pd_gains:
      upper_body: {kp: 36.78947004262666, kd: 1.078819770522867}
      inter_leg: {kp: 28.139231901113888, kd: 0.25624919531061213}
      stance_knee: {kp: 39.64632455786039, kd: 1.0959277184215037}
      swing_knee: {kp: 2.611116615255969, kd: 0.06293558506696019}
      stance_ankle: {kp: 34.323535107918715, kd: 0.42846298484814194}
      swing_ankle: {kp: 6.621380645521308, kd: 0.38709453333632615}
      hip_adduction: {kp: 15.606839963477702, kd: 1.1020149132309423}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10761542967196125, phi_a_st: 0.06755815097437907, dphi_b: -0.1924873481600228, dphi_k_st: 0.16482318285503475, dphi_k_sw: 0.06220194494580607, dphi_a_st: 0.04234699212667698, bias: -0.2516951182894919}
      inter_leg: {phi_t_st: 0.1987002415133957, phi_il: -0.06599886424298444, phi_k_st: 0.0658716385685669, phi_k_sw: -0.1289772214940352, phi_a_st: 0.15810019907094808, dphi_il: -0.43001739799186706, bias: 0.8001445846370527}
      stance_knee: {phi_k_st: -0.057306004777525996, dphi_k_st: -0.03660198853068102, bias: 0.05890125692126013}
      swing_knee: {phi_k_sw: 0.12616225405797804, dphi_k_sw: 0.06882230161032789, bias: -0.18662324015304582}
      stance_ankle: {phi_b: 0.09936665244063639, phi_k_st: -0.0151504426094382, phi_a_st: 0.16111193419762954, phi_a_sw: 0.16397266470776758, dphi_t_st: 0.05296583979417604, dphi_il: 0.09823554846609733, dphi_k_st: -0.07319234302585388, dphi_a_st: 0.023577329393114323, dphi_a_sw: 0.0484152219261668, bias: -0.39766946355518845}
      swing_ankle: {phi_a_sw: 0.028003320720210598, dphi_a_sw: 0.17717658022628416, bias: 0.027791504950909367}
      hip_adduction: {phi_a_st: 0.06021439184396034, dphi_a_st: 0.032798382135460054, phi_roll: 0.07270906173932089, phi_yaw: -0.06811758329998277, phi_add: 0.16517930925069085, dphi_roll: 0.41140945309278787, dphi_yaw: 0.11903044345057347, dphi_add: -0.009385401076883971, bias: 0.164038408567752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9819049549205868, inter_leg: 1.0202779332596366, stance_knee: 1.0154687702247458, swing_knee: 1.0796003666162295, stance_ankle: 1.0026231722576389, swing_ankle: 0.8862870760871497, hip_adduction: 1.0218008956326798}
    pd_gains:
      upper_body: {kp: 36.78496130449125, kd: 1.105231534448146}
      inter_leg: {kp: 28.161971234085133, kd: 0.24196551222962462}
      stance_knee: {kp: 39.635845861056914, kd: 1.1049724322684495}
      swing_knee: {kp: 2.5928864774129017, kd: 0.05781315985883082}
      stance_ankle: {kp: 34.29547512254109, kd: 0.41039719732395474}
      swing_ankle: {kp: 6.620968556992915, kd: 0.39062742881718265}
      hip_adduction: {kp: 15.603384272110379, kd: 1.1092297040961745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12167670095495324, phi_a_st: 0.0607712608148163, dphi_b: -0.1409523765849138, dphi_k_st: 0.16107227346089742, dphi_k_sw: 0.06723802915304082, dphi_a_st: 0.0048494835203936725, bias: -0.2589147659676811}
      inter_leg: {phi_t_st: 0.21468888387920187, phi_il: -0.04527464835729338, phi_k_st: 0.045876446514521954, phi_k_sw: -0.13049535440554677, phi_a_st: 0.14833823696539974, dphi_il: -0.40164389065133216, bias: 0.8075830073956073}
      stance_knee: {phi_k_st: -0.05729220231350033, dphi_k_st: -0.03710573878807173, bias: 0.06041059050121583}
      swing_knee: {phi_k_sw: 0.18055189007587322, dphi_k_sw: 0.05961930203339951, bias: -0.17152005145733948}
      stance_ankle: {phi_b: 0.10386873040426485, phi_k_st: 0.011700764744913428, phi_a_st: 0.1754154796479914, phi_a_sw: 0.1628164560775345, dphi_t_st: 0.05533856744557671, dphi_il: 0.10641946788016515, dphi_k_st: -0.08265273909799295, dphi_a_st: 0.039890627313189764, dphi_a_sw: 0.03750352562302299, bias: -0.40919142947665804}
      swing_ankle: {phi_a_sw: 0.04067644571590978, dphi_a_sw: 0.14360392870167155, bias: 0.026463500822379808}
      hip_adduction: {phi_a_st: 0.048424129664348316, dphi_a_st: 0.030351780489542176, phi_roll: 0.059147358086240706, phi_yaw: -0.06852969596676751, phi_add: 0.15614499971020918, dphi_roll: 0.37859697381909574, dphi_yaw: 0.11509034431436732, dphi_add: -0.0026056320225573554, bias: 0.15570610043604785}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9402024511043248, inter_leg: 1.053149859239525, stance_knee: 1.0019776954195851, swing_knee: 1.034158732041669, stance_ankle: 0.9774533391773144, swing_ankle: 0.9056588917232546, hip_adduction: 1.0640114055051386}
    pd_gains:
      upper_body: {kp: 36.751587281999505, kd: 1.1140172874218208}
      inter_leg: {kp: 28.15184802829488, kd: 0.2335038765180393}
      stance_knee: {kp: 39.59884677857897, kd: 1.1055907602129755}
      swing_knee: {kp: 2.574810495741222, kd: 0.0580541262907752}
      stance_ankle: {kp: 34.31053482893663, kd: 0.4307732366225115}
      swing_ankle: {kp: 6.684256119143065, kd: 0.42162716565903924}
      hip_adduction: {kp: 15.585609563490037, kd: 1.1706906788318778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09393055747870216, phi_a_st: 0.08962995380167274, dphi_b: -0.20466383796287224, dphi_k_st: 0.15620022693097158, dphi_k_sw: 0.08901088953070274, dphi_a_st: 0.022690591974114084, bias: -0.2927594525714147}
      inter_leg: {phi_t_st: 0.1894504056101122, phi_il: -0.08049522264749351, phi_k_st: 0.030059225990546598, phi_k_sw: -0.11868833394639165, phi_a_st: 0.14815644413236273, dphi_il: -0.43389052230701874, bias: 0.8115984076122923}
      stance_knee: {phi_k_st: -0.0522377867818742, dphi_k_st: -0.0287428155868705, bias: 0.043291655605202865}
      swing_knee: {phi_k_sw: 0.1423124867343559, dphi_k_sw: 0.0049499694355221125, bias: -0.18338061426543192}
      stance_ankle: {phi_b: 0.0914683375566879, phi_k_st: -0.024683198790036345, phi_a_st: 0.18034251819691077, phi_a_sw: 0.15479971899075393, dphi_t_st: 0.061557267307460244, dphi_il: 0.082491607704302, dphi_k_st: -0.0902651317674397, dphi_a_st: 0.008535234215636699, dphi_a_sw: 0.021769948277697196, bias: -0.4124551076590514}
      swing_ankle: {phi_a_sw: 0.04126893247799209, dphi_a_sw: 0.16025276644820874, bias: 0.03612578515023984}
      hip_adduction: {phi_a_st: 0.07609261026899782, dphi_a_st: 0.03659512748830287, phi_roll: 0.05121513979884555, phi_yaw: -0.0711075921553851, phi_add: 0.15474199707892508, dphi_roll: 0.41889600946524186, dphi_yaw: 0.10762769825740637, dphi_add: -0.015844789062238747, bias: 0.14935168325452708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9472319834936332, inter_leg: 1.0186476697816462, stance_knee: 1.0144120737079323, swing_knee: 1.0302595832128774, stance_ankle: 0.9437774373298964, swing_ankle: 0.9373698002280616, hip_adduction: 1.061770810716489}
    pd_gains:
      upper_body: {kp: 36.77549408806464, kd: 1.1013549391100406}
      inter_leg: {kp: 28.154398225162545, kd: 0.2596644991025325}
      stance_knee: {kp: 39.567155638134665, kd: 1.1157596337162519}
      swing_knee: {kp: 2.6383943643675596, kd: 0.059558264763684136}
      stance_ankle: {kp: 34.30359252083229, kd: 0.4505515557244147}
      swing_ankle: {kp: 6.691560325603533, kd: 0.4139017569570172}
      hip_adduction: {kp: 15.551787143239357, kd: 1.0928871352384801}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09189352624781054, phi_a_st: 0.06426827666079672, dphi_b: -0.1879808817505686, dphi_k_st: 0.1557914144122609, dphi_k_sw: 0.07093931076890041, dphi_a_st: 0.0279208619329879, bias: -0.2905413473619797}
      inter_leg: {phi_t_st: 0.2141780048578644, phi_il: -0.05190758336726297, phi_k_st: 0.06368300986541614, phi_k_sw: -0.14444576123750938, phi_a_st: 0.1432650383944663, dphi_il: -0.4024346891565988, bias: 0.774607252738204}
      stance_knee: {phi_k_st: -0.05833232343120971, dphi_k_st: -0.01429846126285381, bias: 0.030031994681574484}
      swing_knee: {phi_k_sw: 0.124220052200201, dphi_k_sw: 0.003710802912385458, bias: -0.17533137154891365}
      stance_ankle: {phi_b: 0.09987620090401633, phi_k_st: 0.005937444064821303, phi_a_st: 0.16298521386163828, phi_a_sw: 0.15204559564139736, dphi_t_st: 0.06285331509068905, dphi_il: 0.09727376127822912, dphi_k_st: -0.08191268637789641, dphi_a_st: 0.05384131398976382, dphi_a_sw: 0.03385063942568944, bias: -0.4071650576181721}
      swing_ankle: {phi_a_sw: 0.03066196330397416, dphi_a_sw: 0.1853058052298849, bias: 0.015085583879017322}
      hip_adduction: {phi_a_st: 0.044510630070524936, dphi_a_st: 0.05359668422098434, phi_roll: 0.06217766895775437, phi_yaw: -0.07384282313829713, phi_add: 0.18639554001280584, dphi_roll: 0.3865424377033536, dphi_yaw: 0.07212369193744984, dphi_add: -0.019595956422763315, bias: 0.1856533112711332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938993605150064, inter_leg: 1.0832571665292359, stance_knee: 1.0430416672192877, swing_knee: 1.0695685488154894, stance_ankle: 0.9777288689922227, swing_ankle: 0.8952458252678197, hip_adduction: 1.0044054683633767}
    pd_gains:
      upper_body: {kp: 36.749950276055074, kd: 1.1083937837432063}
      inter_leg: {kp: 28.116050710638888, kd: 0.2513852711667198}
      stance_knee: {kp: 39.63464500565255, kd: 1.1206856105157168}
      swing_knee: {kp: 2.60659849916727, kd: 0.05240741558914121}
      stance_ankle: {kp: 34.33245663132243, kd: 0.4186968424948778}
      swing_ankle: {kp: 6.612478904937063, kd: 0.41162663161736457}
      hip_adduction: {kp: 15.569666860891251, kd: 1.153507766217653}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08230008258808548, phi_a_st: 0.05514629672904609, dphi_b: -0.15376770063983794, dphi_k_st: 0.14687591891794627, dphi_k_sw: 0.08330871059044584, dphi_a_st: 0.027782330738917824, bias: -0.2803169861784288}
      inter_leg: {phi_t_st: 0.21046050073803402, phi_il: -0.06599623495201393, phi_k_st: 0.03319744757953409, phi_k_sw: -0.11438260212576079, phi_a_st: 0.15493842326358734, dphi_il: -0.39845692717111447, bias: 0.8145133694333524}
      stance_knee: {phi_k_st: -0.060506613223607175, dphi_k_st: 0.030884126121398372, bias: 0.048612998278988455}
      swing_knee: {phi_k_sw: 0.12081258742916373, dphi_k_sw: 0.005069695898650781, bias: -0.20292067283053028}
      stance_ankle: {phi_b: 0.09544646871027186, phi_k_st: 0.0017633307704427027, phi_a_st: 0.16352755288758503, phi_a_sw: 0.14536762879348974, dphi_t_st: 0.04522934323502384, dphi_il: 0.09883841792379534, dphi_k_st: -0.10693513165543453, dphi_a_st: 0.011320708645634139, dphi_a_sw: 0.019605719427371767, bias: -0.41673120853842044}
      swing_ankle: {phi_a_sw: 0.0410508878172095, dphi_a_sw: 0.13114930082128942, bias: 0.04106361596847802}
      hip_adduction: {phi_a_st: 0.04003699363817161, dphi_a_st: 0.04925595079772411, phi_roll: 0.049903985606525994, phi_yaw: -0.09163067477218974, phi_add: 0.14994571848908894, dphi_roll: 0.3584414075855768, dphi_yaw: 0.06975387215953371, dphi_add: -0.011363861099632435, bias: 0.15576645744683074}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936577018436681, inter_leg: 1.021461984073175, stance_knee: 1.0222719783782528, swing_knee: 1.0738839904831778, stance_ankle: 0.967479646039046, swing_ankle: 0.9352340082211836, hip_adduction: 1.0688808114316393}
    pd_gains:
      upper_body: {kp: 36.73859835618887, kd: 1.127357272653433}
      inter_leg: {kp: 28.168628130110243, kd: 0.2571880096440265}
      stance_knee: {kp: 39.59865825505856, kd: 1.1202449432489028}
      swing_knee: {kp: 2.6296051633647504, kd: 0.0366638031486872}
      stance_ankle: {kp: 34.329998660112004, kd: 0.44805998527112717}
      swing_ankle: {kp: 6.685784684465322, kd: 0.3966325793574208}
      hip_adduction: {kp: 15.584419054188231, kd: 1.156011606650385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10198998287760853, phi_a_st: 0.06747863200112479, dphi_b: -0.17165254541584352, dphi_k_st: 0.19120853398468063, dphi_k_sw: 0.06362794364602249, dphi_a_st: 0.050725974120460204, bias: -0.29253379168047455}
      inter_leg: {phi_t_st: 0.18725665767299904, phi_il: -0.08618540918995074, phi_k_st: 0.036500111448464136, phi_k_sw: -0.123194629945, phi_a_st: 0.1192025028518916, dphi_il: -0.37346675646981264, bias: 0.7795504407148064}
      stance_knee: {phi_k_st: -0.05122833941166214, dphi_k_st: -0.004741147866442648, bias: 0.04972984211182098}
      swing_knee: {phi_k_sw: 0.17171824801794816, dphi_k_sw: 0.011215868331427346, bias: -0.1789715766874993}
      stance_ankle: {phi_b: 0.09983896903037787, phi_k_st: 0.0088976878595367, phi_a_st: 0.16085276916484767, phi_a_sw: 0.15888862156331954, dphi_t_st: 0.08580387518315301, dphi_il: 0.09050718864962413, dphi_k_st: -0.08991552464794787, dphi_a_st: 0.035253713910008415, dphi_a_sw: 0.02258650355144163, bias: -0.3997988567837106}
      swing_ankle: {phi_a_sw: 0.03084159303329422, dphi_a_sw: 0.16058986509186154, bias: 0.029961513784825936}
      hip_adduction: {phi_a_st: 0.06659899314965503, dphi_a_st: 0.04752355135526074, phi_roll: 0.055180611523441336, phi_yaw: -0.06232982169395969, phi_add: 0.1805476771194667, dphi_roll: 0.3854655874069526, dphi_yaw: 0.06904463327154384, dphi_add: 0.0018546348131846246, bias: 0.15749466281038177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9451587283833113, inter_leg: 1.0653864981863956, stance_knee: 1.043672683403946, swing_knee: 1.0646727741720123, stance_ankle: 0.9928363317675027, swing_ankle: 0.9257132355405435, hip_adduction: 1.0334760007254093}
    pd_gains:
      upper_body: {kp: 36.73265099342028, kd: 1.0772659583916868}
      inter_leg: {kp: 28.15098073747594, kd: 0.2737160670971616}
      stance_knee: {kp: 39.629086156689134, kd: 1.0881315893274515}
      swing_knee: {kp: 2.6226853432084494, kd: 0.061567897632213174}
      stance_ankle: {kp: 34.31906381054633, kd: 0.41383110507493487}
      swing_ankle: {kp: 6.600000030978704, kd: 0.38848601273258065}
      hip_adduction: {kp: 15.652779844918577, kd: 1.1617813286111682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11040985641660869, phi_a_st: 0.07003407358860987, dphi_b: -0.15712306269495768, dphi_k_st: 0.1430262969104247, dphi_k_sw: 0.07202831608898054, dphi_a_st: -0.01720211482040778, bias: -0.3056532995728761}
      inter_leg: {phi_t_st: 0.2174730821083886, phi_il: -0.0855541168049574, phi_k_st: 0.07118232658583899, phi_k_sw: -0.10123020563658185, phi_a_st: 0.1439990563751408, dphi_il: -0.4300201140967336, bias: 0.8037131159033523}
      stance_knee: {phi_k_st: -0.03783187017777702, dphi_k_st: -0.029373145729297525, bias: 0.06454952698595726}
      swing_knee: {phi_k_sw: 0.18337222348078838, dphi_k_sw: 0.02689392025806478, bias: -0.23491851470319844}
      stance_ankle: {phi_b: 0.10816966924806029, phi_k_st: 0.002143792061566903, phi_a_st: 0.14819034239431617, phi_a_sw: 0.15888214084835836, dphi_t_st: 0.053775503697159, dphi_il: 0.09941564955243826, dphi_k_st: -0.09032968100818216, dphi_a_st: 0.029544095770407407, dphi_a_sw: 0.036207683177877134, bias: -0.3905330907391713}
      swing_ankle: {phi_a_sw: 0.07961427844908871, dphi_a_sw: 0.15463034748904006, bias: 0.027187734404295526}
      hip_adduction: {phi_a_st: 0.03344586188341924, dphi_a_st: 0.03318679624515612, phi_roll: 0.06134661403244087, phi_yaw: -0.07184004456220841, phi_add: 0.15241381881144206, dphi_roll: 0.39620326979205084, dphi_yaw: 0.05693028833714848, dphi_add: -0.021031916061597763, bias: 0.18835541602674113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9415917722222705, inter_leg: 1.0472440026788497, stance_knee: 0.9760200395191707, swing_knee: 1.0823196501362957, stance_ankle: 0.9488265818373355, swing_ankle: 0.9113521045260508, hip_adduction: 1.0623001536585306}
    pd_gains:
      upper_body: {kp: 36.77721613336772, kd: 1.1160949812002086}
      inter_leg: {kp: 28.17005538809956, kd: 0.2478757986414831}
      stance_knee: {kp: 39.59889507798439, kd: 1.093012318985963}
      swing_knee: {kp: 2.6435815815525676, kd: 0.05123123656075435}
      stance_ankle: {kp: 34.324083997891115, kd: 0.4016469754358604}
      swing_ankle: {kp: 6.624468749805788, kd: 0.4044004941951484}
      hip_adduction: {kp: 15.645337735572623, kd: 1.1445442575225173}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1100748246286416, phi_a_st: 0.062203531351298295, dphi_b: -0.14676098267370596, dphi_k_st: 0.14433673174246556, dphi_k_sw: 0.07004740982350859, dphi_a_st: 0.026128227598217257, bias: -0.2829684816865443}
      inter_leg: {phi_t_st: 0.16104273115234732, phi_il: -0.0961556215975288, phi_k_st: 0.036281467608905264, phi_k_sw: -0.12076523344510545, phi_a_st: 0.15494549784114164, dphi_il: -0.430208458970909, bias: 0.7968939690643114}
      stance_knee: {phi_k_st: -0.05371769435933555, dphi_k_st: -0.016560130863971678, bias: 0.0287973497344078}
      swing_knee: {phi_k_sw: 0.1212145642438276, dphi_k_sw: 0.0024316124493664057, bias: -0.17018803871456836}
      stance_ankle: {phi_b: 0.06589744662588176, phi_k_st: -0.0275503783330248, phi_a_st: 0.14921257912903887, phi_a_sw: 0.16941740918223275, dphi_t_st: 0.04737593140320761, dphi_il: 0.08820079779197934, dphi_k_st: -0.11555930667225978, dphi_a_st: 0.03198630448671757, dphi_a_sw: 0.034665454796706845, bias: -0.41063430672326884}
      swing_ankle: {phi_a_sw: 0.01279340862481569, dphi_a_sw: 0.2011028990250277, bias: 0.016938252763478972}
      hip_adduction: {phi_a_st: 0.021599005932528188, dphi_a_st: 0.012873568197678459, phi_roll: 0.042621811925690395, phi_yaw: -0.07014523815482299, phi_add: 0.18230516154456358, dphi_roll: 0.3721214864274029, dphi_yaw: 0.06931221813018744, dphi_add: -0.02749076300653401, bias: 0.18051779949764113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393165851756744, inter_leg: 1.032771957491245, stance_knee: 0.9885617139768634, swing_knee: 1.084482920565401, stance_ankle: 0.955970383510238, swing_ankle: 0.943673555746451, hip_adduction: 1.0612796652204963}
    pd_gains:
      upper_body: {kp: 36.74238933777545, kd: 1.0876793414551817}
      inter_leg: {kp: 28.147089055195387, kd: 0.2576336825435641}
      stance_knee: {kp: 39.64240637604905, kd: 1.0910156452938895}
      swing_knee: {kp: 2.6277110948286824, kd: 0.0580743504921179}
      stance_ankle: {kp: 34.33421074527859, kd: 0.42482993835469707}
      swing_ankle: {kp: 6.61631888162354, kd: 0.3945550575421536}
      hip_adduction: {kp: 15.574672541508185, kd: 1.1042336245994273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12853932476418944, phi_a_st: 0.020510891815618115, dphi_b: -0.196164858587147, dphi_k_st: 0.1721752090529109, dphi_k_sw: 0.06175472047099049, dphi_a_st: 0.041229170455529804, bias: -0.24039959234878555}
      inter_leg: {phi_t_st: 0.19744652010628821, phi_il: -0.05943293645925443, phi_k_st: 0.061263742048328934, phi_k_sw: -0.11824508310098086, phi_a_st: 0.15874819354533423, dphi_il: -0.363952712016298, bias: 0.7842701204863686}
      stance_knee: {phi_k_st: -0.06351336905089698, dphi_k_st: -0.0012898754371218919, bias: 0.04871602159829848}
      swing_knee: {phi_k_sw: 0.13334470948344757, dphi_k_sw: 0.03397732957827983, bias: -0.18482646713834763}
      stance_ankle: {phi_b: 0.07973100109721215, phi_k_st: 0.018743805661753363, phi_a_st: 0.17569842746736364, phi_a_sw: 0.16637076025820036, dphi_t_st: 0.06301619753140672, dphi_il: 0.09078279512296895, dphi_k_st: -0.0723848206555714, dphi_a_st: 0.037279404972179624, dphi_a_sw: 0.014025491262566801, bias: -0.4298793360799098}
      swing_ankle: {phi_a_sw: 0.07456431078405945, dphi_a_sw: 0.17443360689209705, bias: 0.03093956150497674}
      hip_adduction: {phi_a_st: 0.05098765397989778, dphi_a_st: 0.004934191220433932, phi_roll: 0.0601020299915789, phi_yaw: -0.07106069030915808, phi_add: 0.16531504324141402, dphi_roll: 0.3637878849382928, dphi_yaw: 0.06408394059761367, dphi_add: 0.0118380656705441, bias: 0.17311708680090182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420253122554889, inter_leg: 1.067494354961513, stance_knee: 1.010402485626904, swing_knee: 1.0797152175555058, stance_ankle: 0.9429473267778128, swing_ankle: 0.9063386015656506, hip_adduction: 1.048844418576286}
    pd_gains:
      upper_body: {kp: 36.72367643199862, kd: 1.1043799367141927}
      inter_leg: {kp: 28.169209266274834, kd: 0.26721740142895434}
      stance_knee: {kp: 39.614986933787186, kd: 1.0849367515048745}
      swing_knee: {kp: 2.607239748189112, kd: 0.048232873996448926}
      stance_ankle: {kp: 34.32583673082758, kd: 0.41746673736532613}
      swing_ankle: {kp: 6.628455506266875, kd: 0.3949999593356356}
      hip_adduction: {kp: 15.654534994797283, kd: 1.1580534531317703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10615479550634437, phi_a_st: 0.055003268777727335, dphi_b: -0.17309714825171474, dphi_k_st: 0.172328935096374, dphi_k_sw: 0.05286603142599641, dphi_a_st: 0.03870024363938759, bias: -0.24246699615501602}
      inter_leg: {phi_t_st: 0.17324795346406574, phi_il: -0.0647466716977896, phi_k_st: 0.024211077958970376, phi_k_sw: -0.06484058598724508, phi_a_st: 0.10562346644213788, dphi_il: -0.4248729855497544, bias: 0.7902908838319432}
      stance_knee: {phi_k_st: -0.04724810379845327, dphi_k_st: -0.02727800473610168, bias: 0.04778849746036747}
      swing_knee: {phi_k_sw: 0.1384712157347727, dphi_k_sw: 0.04010516984607525, bias: -0.18470936503829968}
      stance_ankle: {phi_b: 0.0793021968570945, phi_k_st: 4.2183657633424604e-05, phi_a_st: 0.1736672931599825, phi_a_sw: 0.16559016229942988, dphi_t_st: 0.06647585430663122, dphi_il: 0.09483882170758981, dphi_k_st: -0.1163582549956796, dphi_a_st: 0.015282103620673325, dphi_a_sw: 0.0017623089832730357, bias: -0.41518962179276997}
      swing_ankle: {phi_a_sw: 0.016525129330860124, dphi_a_sw: 0.1993234887452271, bias: 0.03420773446475907}
      hip_adduction: {phi_a_st: 0.05890984278103298, dphi_a_st: 0.00730390013143316, phi_roll: 0.038298513950996094, phi_yaw: -0.08204838809313329, phi_add: 0.16070327991429084, dphi_roll: 0.3521230585040039, dphi_yaw: 0.06692274886459221, dphi_add: -0.04606441502464961, bias: 0.16894822796827685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.946596020899145, inter_leg: 1.0259488676323019, stance_knee: 0.9827470020051667, swing_knee: 1.039998471414368, stance_ankle: 0.9516716696826275, swing_ankle: 0.9308065954383072, hip_adduction: 1.0374118995840316}
    pd_gains:
      upper_body: {kp: 36.77229880508089, kd: 1.103437492508177}
      inter_leg: {kp: 28.153242308116024, kd: 0.23249290017282342}
      stance_knee: {kp: 39.57565115786756, kd: 1.128389605062376}
      swing_knee: {kp: 2.6486683653401046, kd: 0.060454560570422256}
      stance_ankle: {kp: 34.30530858699284, kd: 0.4571628674635984}
      swing_ankle: {kp: 6.690418211001063, kd: 0.4142484619457786}
      hip_adduction: {kp: 15.589784895748737, kd: 1.0891465322924254}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08649729463290062, phi_a_st: 0.06966153742014243, dphi_b: -0.18407014232269409, dphi_k_st: 0.16504235424239375, dphi_k_sw: 0.07100865679837966, dphi_a_st: 0.010362851467430476, bias: -0.2563432197993547}
      inter_leg: {phi_t_st: 0.21369469606760477, phi_il: -0.0541718995366058, phi_k_st: 0.060889967679379646, phi_k_sw: -0.13606443063525603, phi_a_st: 0.14902285349667968, dphi_il: -0.40253261881234986, bias: 0.7765508227427569}
      stance_knee: {phi_k_st: -0.03635846825892462, dphi_k_st: -0.033708933147191325, bias: 0.03655447992776538}
      swing_knee: {phi_k_sw: 0.12288841193922971, dphi_k_sw: 0.010245529939004537, bias: -0.17668023836044944}
      stance_ankle: {phi_b: 0.08571859720237465, phi_k_st: 0.009891163190166443, phi_a_st: 0.16999228716770626, phi_a_sw: 0.14707741908839903, dphi_t_st: 0.05897455644055134, dphi_il: 0.09605909136619231, dphi_k_st: -0.0869354808844098, dphi_a_st: 0.03787648932879307, dphi_a_sw: 0.03310867701922819, bias: -0.41183638049958216}
      swing_ankle: {phi_a_sw: 0.06589924961013703, dphi_a_sw: 0.18181367030410514, bias: 0.020540958491081313}
      hip_adduction: {phi_a_st: 0.04391658054967554, dphi_a_st: 0.048260190584343776, phi_roll: 0.058245435097723716, phi_yaw: -0.06848777136400423, phi_add: 0.1743323877455037, dphi_roll: 0.4086286608657186, dphi_yaw: 0.057435900489864286, dphi_add: -0.012016211572639518, bias: 0.16322741375168812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9591992122560723, inter_leg: 1.0609239997122308, stance_knee: 1.0178873550160625, swing_knee: 1.0280746510399357, stance_ankle: 0.9765960234120847, swing_ankle: 0.923241000500226, hip_adduction: 1.0532376610714103}
    pd_gains:
      upper_body: {kp: 36.75299783664864, kd: 1.122234292262213}
      inter_leg: {kp: 28.135358312079042, kd: 0.24240938685033028}
      stance_knee: {kp: 39.60596040553907, kd: 1.0938950109349257}
      swing_knee: {kp: 2.5812985076956645, kd: 0.05185506541676685}
      stance_ankle: {kp: 34.31300382534526, kd: 0.43290282982397604}
      swing_ankle: {kp: 6.688839948423069, kd: 0.42767123295066795}
      hip_adduction: {kp: 15.576829182692908, kd: 1.1616081590195453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10126823206371252, phi_a_st: 0.06907913480932963, dphi_b: -0.19628241668301225, dphi_k_st: 0.1634976313403718, dphi_k_sw: 0.08526196302499674, dphi_a_st: 0.022508609684227656, bias: -0.29879245323670756}
      inter_leg: {phi_t_st: 0.18311772925675768, phi_il: -0.07523682071623682, phi_k_st: 0.03210906848028637, phi_k_sw: -0.11835064966563852, phi_a_st: 0.13011855250025303, dphi_il: -0.43911554232607386, bias: 0.8222816725918879}
      stance_knee: {phi_k_st: -0.048773485185335856, dphi_k_st: 0.005171311148337597, bias: 0.05689712775420323}
      swing_knee: {phi_k_sw: 0.1288284002375866, dphi_k_sw: -0.016128119428793882, bias: -0.2504070627192809}
      stance_ankle: {phi_b: 0.08922125936937081, phi_k_st: 0.016897406118301487, phi_a_st: 0.1756507078995087, phi_a_sw: 0.14354311477141155, dphi_t_st: 0.057566758627911156, dphi_il: 0.095494330592377, dphi_k_st: -0.09602468340236206, dphi_a_st: 0.039440366976572716, dphi_a_sw: 0.007929937616526314, bias: -0.40049834761746334}
      swing_ankle: {phi_a_sw: 0.024989860204604218, dphi_a_sw: 0.16168147439470826, bias: 0.04225656574831163}
      hip_adduction: {phi_a_st: 0.07447236406815291, dphi_a_st: 0.046748983431480436, phi_roll: 0.05794627480439724, phi_yaw: -0.0670365279533439, phi_add: 0.140188061703386, dphi_roll: 0.4205950373727733, dphi_yaw: 0.11633053510299404, dphi_add: -0.007800187872887367, bias: 0.14974890372985739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440515647124341, inter_leg: 1.0284790218790227, stance_knee: 1.0157276893548595, swing_knee: 1.0790584629521331, stance_ankle: 0.9556838897486568, swing_ankle: 0.9395555627042501, hip_adduction: 1.0537022445001354}
    pd_gains:
      upper_body: {kp: 36.74245680041956, kd: 1.0870878905812822}
      inter_leg: {kp: 28.15073559457204, kd: 0.2603315851454767}
      stance_knee: {kp: 39.64245246209134, kd: 1.0913299128686984}
      swing_knee: {kp: 2.639794520459925, kd: 0.026330433144700426}
      stance_ankle: {kp: 34.322533308459114, kd: 0.4237167430883621}
      swing_ankle: {kp: 6.688455325696958, kd: 0.4025792720593579}
      hip_adduction: {kp: 15.572827339019197, kd: 1.1099623273335384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0963104497505639, phi_a_st: 0.0594778281311136, dphi_b: -0.17648985831067668, dphi_k_st: 0.18171062937650848, dphi_k_sw: 0.0629227369116295, dphi_a_st: 0.03100759720856669, bias: -0.24127696692025208}
      inter_leg: {phi_t_st: 0.1873488337553728, phi_il: -0.054936366210393155, phi_k_st: 0.03755836008865374, phi_k_sw: -0.12779065710825824, phi_a_st: 0.1649194941942796, dphi_il: -0.38207530551101515, bias: 0.8234508295973981}
      stance_knee: {phi_k_st: -0.05596605602889917, dphi_k_st: -0.011472399936801556, bias: 0.04993189299455812}
      swing_knee: {phi_k_sw: 0.13165958804681877, dphi_k_sw: 0.006310123728132259, bias: -0.1757643260405333}
      stance_ankle: {phi_b: 0.08998677247376001, phi_k_st: 0.011667801620795984, phi_a_st: 0.1672393081006169, phi_a_sw: 0.16211050487627454, dphi_t_st: 0.08764503517009592, dphi_il: 0.09908069823376282, dphi_k_st: -0.07604506555890049, dphi_a_st: 0.024589733833064596, dphi_a_sw: 0.047017527455744536, bias: -0.42904231255750097}
      swing_ankle: {phi_a_sw: 0.08087288177916072, dphi_a_sw: 0.17447424398975772, bias: 0.02956201057346793}
      hip_adduction: {phi_a_st: 0.06265083140667424, dphi_a_st: 0.005929063351672994, phi_roll: 0.05606918801207775, phi_yaw: -0.06754381992827792, phi_add: 0.16348827070682928, dphi_roll: 0.3628027763718598, dphi_yaw: 0.07921118405981932, dphi_add: 0.008563495287409986, bias: 0.1831426457838223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458748168099287, inter_leg: 1.070875363062804, stance_knee: 1.041205808643198, swing_knee: 1.0794215209514357, stance_ankle: 0.9829338451611594, swing_ankle: 0.9140662487268834, hip_adduction: 1.04866993023927}
    pd_gains:
      upper_body: {kp: 36.75969569372122, kd: 1.1142567751609695}
      inter_leg: {kp: 28.141288329553966, kd: 0.2532551318287567}
      stance_knee: {kp: 39.63034474164123, kd: 1.1039257762291912}
      swing_knee: {kp: 2.633209068258187, kd: 0.0680229479220742}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.607291287122981, kd: 0.39618951818279974}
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
      upper_body: {phi_b: 0.11352296190063337, phi_a_st: 0.06159649297284739, dphi_b: -0.14414844705866983, dphi_k_st: 0.16891270376658132, dphi_k_sw: 0.071286418881312, dphi_a_st: -0.012101740765187777, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.20754197531203164, phi_il: -0.08358233077314231, phi_k_st: 0.06919422346064656, phi_k_sw: -0.12424582382944267, phi_a_st: 0.15004482251239273, dphi_il: -0.43297541937092204, bias: 0.8075057279859073}
      stance_knee: {phi_k_st: -0.05648994829659035, dphi_k_st: -0.025763642709904947, bias: 0.06378417231237163}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.06106500847282936, bias: -0.23180564265236087}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: 0.003630829838552729, phi_a_st: 0.17373778225505154, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.0594674171187104, dphi_il: 0.1078822501034964, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02587009176804204, dphi_a_sw: 0.027665227951708258, bias: -0.41048876528013817}
      swing_ankle: {phi_a_sw: 0.05182711359386216, dphi_a_sw: 0.15733484465576097, bias: 0.026096417447468996}
      hip_adduction: {phi_a_st: 0.010688116978299744, dphi_a_st: 0.031020895457246733, phi_roll: 0.06343134531245014, phi_yaw: -0.06738721538632696, phi_add: 0.16044414923157585, dphi_roll: 0.41387487216693314, dphi_yaw: 0.07944563496601907, dphi_add: -0.0004959627893989835, bias: 0.15725902022637728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430360214183027, inter_leg: 1.0867133738033732, stance_knee: 0.9949312933703293, swing_knee: 1.0831018044853589, stance_ankle: 0.9676146972616362, swing_ankle: 0.9139667513269119, hip_adduction: 1.0681502355863697}
    pd_gains:
      upper_body: {kp: 36.774767806968455, kd: 1.1237839568473786}
      inter_leg: {kp: 28.164512832886626, kd: 0.26125006517299126}
      stance_knee: {kp: 39.59529146194377, kd: 1.0984052367673682}
      swing_knee: {kp: 2.564870629247234, kd: 0.03933590405068543}
      stance_ankle: {kp: 34.32991699554705, kd: 0.4325456265305793}
      swing_ankle: {kp: 6.61195976360494, kd: 0.40652636431922345}
      hip_adduction: {kp: 15.65413274055465, kd: 1.1577953392208542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12283620724794697, phi_a_st: 0.08017684067613948, dphi_b: -0.17557956896135674, dphi_k_st: 0.1452288881103282, dphi_k_sw: 0.05955897368041582, dphi_a_st: 0.047640844113226444, bias: -0.2366787952548692}
      inter_leg: {phi_t_st: 0.16747471270929076, phi_il: -0.0726098529654423, phi_k_st: 0.07692954147137775, phi_k_sw: -0.12456750331692086, phi_a_st: 0.16232497520137332, dphi_il: -0.4219318683374751, bias: 0.785313975245718}
      stance_knee: {phi_k_st: -0.07584983568523351, dphi_k_st: -0.010726633789163022, bias: 0.030134015628436765}
      swing_knee: {phi_k_sw: 0.12444129594892274, dphi_k_sw: 0.005609698225524772, bias: -0.23778162425403943}
      stance_ankle: {phi_b: 0.08133937649641332, phi_k_st: -0.006537698933160698, phi_a_st: 0.1675411878127601, phi_a_sw: 0.1738252141594086, dphi_t_st: 0.047868173893144975, dphi_il: 0.08768890076776424, dphi_k_st: -0.11992243532512473, dphi_a_st: 0.03566424516639655, dphi_a_sw: 0.02075125595513889, bias: -0.4152729268119315}
      swing_ankle: {phi_a_sw: 0.02053304600043915, dphi_a_sw: 0.18863205134086622, bias: 0.04042994057018499}
      hip_adduction: {phi_a_st: 0.049692461025370734, dphi_a_st: 0.0125439437893792, phi_roll: 0.05007307117854701, phi_yaw: -0.06601990521021459, phi_add: 0.1733572015481667, dphi_roll: 0.41759338102777716, dphi_yaw: 0.06615884015559631, dphi_add: -0.03176589229088538, bias: 0.1711942165507282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9844295833604099, inter_leg: 1.0756791612085468, stance_knee: 0.9821958318466143, swing_knee: 1.0593765954099212, stance_ankle: 1.0044372763313658, swing_ankle: 0.948298842053691, hip_adduction: 1.0468185410728634}
    pd_gains:
      upper_body: {kp: 36.78282100631078, kd: 1.1136297821171703}
      inter_leg: {kp: 28.156513343789946, kd: 0.24141723144964072}
      stance_knee: {kp: 39.636709457344644, kd: 1.1054306520502357}
      swing_knee: {kp: 2.5664877714251966, kd: 0.04005178045999155}
      stance_ankle: {kp: 34.29998734458588, kd: 0.41156395390690137}
      swing_ankle: {kp: 6.61000131842725, kd: 0.416220691959157}
      hip_adduction: {kp: 15.591608097766494, kd: 1.0923825492031152}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09309668887235031, phi_a_st: 0.05483522043302582, dphi_b: -0.20242337831490043, dphi_k_st: 0.15453144932659385, dphi_k_sw: 0.0858611422555067, dphi_a_st: 0.014758413712641649, bias: -0.271903962835295}
      inter_leg: {phi_t_st: 0.21436745022888834, phi_il: -0.04042944233562138, phi_k_st: 0.04747301671195865, phi_k_sw: -0.12862549091839012, phi_a_st: 0.15259690644355636, dphi_il: -0.4098785586266569, bias: 0.7752063800342612}
      stance_knee: {phi_k_st: -0.059068398214355895, dphi_k_st: -0.05056320674013015, bias: 0.020271661977558666}
      swing_knee: {phi_k_sw: 0.1427999680581508, dphi_k_sw: 0.037444134675441575, bias: -0.16700999540549055}
      stance_ankle: {phi_b: 0.09684051281467616, phi_k_st: -0.0010162672097233905, phi_a_st: 0.18524745395359052, phi_a_sw: 0.16127986566721786, dphi_t_st: 0.05081768876570394, dphi_il: 0.10159940469763445, dphi_k_st: -0.10643678928642059, dphi_a_st: 0.037134356570642395, dphi_a_sw: 0.01663817601570039, bias: -0.41163904979349597}
      swing_ankle: {phi_a_sw: 0.061370363000120096, dphi_a_sw: 0.1982259341801501, bias: 0.01996906594849368}
      hip_adduction: {phi_a_st: 0.04802791055846623, dphi_a_st: 0.040789721051630826, phi_roll: 0.04987950653685699, phi_yaw: -0.060045866735900594, phi_add: 0.13603462226003316, dphi_roll: 0.3735766748333095, dphi_yaw: 0.06939024381503205, dphi_add: -0.014007908875224554, bias: 0.17994041859626056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9623152019096437, inter_leg: 1.0824354542708425, stance_knee: 0.9824451079317814, swing_knee: 1.0534506635235579, stance_ankle: 0.9991435318318855, swing_ankle: 0.9434523052281678, hip_adduction: 1.0203583925228181}
    pd_gains:
      upper_body: {kp: 36.794292838999986, kd: 1.1091844159594797}
      inter_leg: {kp: 28.150376466047085, kd: 0.2568303864846693}
      stance_knee: {kp: 39.649193583830034, kd: 1.0962752627454595}
      swing_knee: {kp: 2.61606286674618, kd: 0.028040823275054236}
      stance_ankle: {kp: 34.29368955654076, kd: 0.431629947251145}
      swing_ankle: {kp: 6.623900292663838, kd: 0.41683238658814137}
      hip_adduction: {kp: 15.606922540763335, kd: 1.107539050145053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13020299508834315, phi_a_st: 0.06115548614598967, dphi_b: -0.18707201280480407, dphi_k_st: 0.1742162793680178, dphi_k_sw: 0.051000440062027676, dphi_a_st: 0.040340144615059075, bias: -0.2516852665111498}
      inter_leg: {phi_t_st: 0.21490804054151738, phi_il: -0.04896838921572772, phi_k_st: 0.027215660582388168, phi_k_sw: -0.12773498068284228, phi_a_st: 0.15367670644088177, dphi_il: -0.41373583417718873, bias: 0.7897135724959786}
      stance_knee: {phi_k_st: -0.04603807006232563, dphi_k_st: -0.02704355680858141, bias: 0.048840056802573424}
      swing_knee: {phi_k_sw: 0.12149766087353497, dphi_k_sw: 0.03544200956400728, bias: -0.1867626667590169}
      stance_ankle: {phi_b: 0.08476407107189206, phi_k_st: -0.009311803976987403, phi_a_st: 0.17004587177654695, phi_a_sw: 0.154309315555262, dphi_t_st: 0.062910574275785, dphi_il: 0.0966956278038996, dphi_k_st: -0.11250661770459695, dphi_a_st: 0.03761235915331035, dphi_a_sw: 0.020728135487413746, bias: -0.4170877545472992}
      swing_ankle: {phi_a_sw: 0.04379417506707807, dphi_a_sw: 0.1775289528034171, bias: 0.030339670811925033}
      hip_adduction: {phi_a_st: 0.06325117691203147, dphi_a_st: 0.011997043805899547, phi_roll: 0.05571200756479399, phi_yaw: -0.07264722494481782, phi_add: 0.16684622374251418, dphi_roll: 0.36347746715724494, dphi_yaw: 0.06721346605323286, dphi_add: -0.008311673258844885, bias: 0.1668324657984971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.974418892234582, inter_leg: 1.0467051504963103, stance_knee: 0.9905778747630273, swing_knee: 1.0647566211848296, stance_ankle: 0.9571248050756731, swing_ankle: 0.9120138298512251, hip_adduction: 1.043881552100223}
    pd_gains:
      upper_body: {kp: 36.75514277828968, kd: 1.1110701483895395}
      inter_leg: {kp: 28.166742862524874, kd: 0.2573957318162432}
      stance_knee: {kp: 39.61083477197213, kd: 1.0724999366323873}
      swing_knee: {kp: 2.5829447958701985, kd: 0.038755031046949745}
      stance_ankle: {kp: 34.322671422733386, kd: 0.42186247032456664}
      swing_ankle: {kp: 6.684431550960074, kd: 0.3773599449908808}
      hip_adduction: {kp: 15.654127685319121, kd: 1.1459598128004258}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09966642331168958, phi_a_st: 0.060133763787091565, dphi_b: -0.16541422409960566, dphi_k_st: 0.13524105267489542, dphi_k_sw: 0.07637247032771885, dphi_a_st: 0.028782948669405905, bias: -0.2763571609167355}
      inter_leg: {phi_t_st: 0.20283712990709196, phi_il: -0.08630162552810075, phi_k_st: 0.03602727927111957, phi_k_sw: -0.08946314884162623, phi_a_st: 0.1514810056425625, dphi_il: -0.4225196485265091, bias: 0.8089871666511025}
      stance_knee: {phi_k_st: -0.07102715956603813, dphi_k_st: -0.024213115978169334, bias: 0.0651567676333343}
      swing_knee: {phi_k_sw: 0.1164060492999039, dphi_k_sw: 0.006584097614839255, bias: -0.25135658990510423}
      stance_ankle: {phi_b: 0.08515020123673935, phi_k_st: -0.006442333510108676, phi_a_st: 0.15777745782250707, phi_a_sw: 0.16607698213122615, dphi_t_st: 0.045676437363413244, dphi_il: 0.10754445521539721, dphi_k_st: -0.10097608476557983, dphi_a_st: 0.01849039909100694, dphi_a_sw: 0.03317343748886403, bias: -0.4156035708763845}
      swing_ankle: {phi_a_sw: 0.03266919550387576, dphi_a_sw: 0.2009321670084375, bias: 0.01986702736141225}
      hip_adduction: {phi_a_st: 0.032175750986445956, dphi_a_st: 0.021280394790921718, phi_roll: 0.05520392434068092, phi_yaw: -0.06644699121902879, phi_add: 0.15400669391810703, dphi_roll: 0.3753777264423443, dphi_yaw: 0.09469370077030496, dphi_add: -0.06277680115241867, bias: 0.17699106985679222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9669218778119102, inter_leg: 1.071373663853248, stance_knee: 1.032364782579181, swing_knee: 1.0318626711096706, stance_ankle: 0.9601951276865884, swing_ankle: 0.9179799421429348, hip_adduction: 1.0556572287547568}
    pd_gains:
      upper_body: {kp: 36.769341596664106, kd: 1.116479200095248}
      inter_leg: {kp: 28.15847390258002, kd: 0.25340187778639556}
      stance_knee: {kp: 39.587502469909204, kd: 1.1071737694878305}
      swing_knee: {kp: 2.616809378810297, kd: 0.04243276661798792}
      stance_ankle: {kp: 34.338848365807564, kd: 0.41071989480406146}
      swing_ankle: {kp: 6.695805559858938, kd: 0.42832898496535077}
      hip_adduction: {kp: 15.650291190338551, kd: 1.1665928250253534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09449223769640241, phi_a_st: 0.07034570084794026, dphi_b: -0.1634267002394556, dphi_k_st: 0.14838825905148903, dphi_k_sw: 0.08338952608454027, dphi_a_st: 0.014164732688013246, bias: -0.2741941779682074}
      inter_leg: {phi_t_st: 0.20483346608586314, phi_il: -0.09267119393904946, phi_k_st: 0.03442871347182655, phi_k_sw: -0.13425403466724184, phi_a_st: 0.12922270826825055, dphi_il: -0.420743522198844, bias: 0.8036042029970053}
      stance_knee: {phi_k_st: -0.041908831023746894, dphi_k_st: -0.027478849032658428, bias: 0.041705582941670406}
      swing_knee: {phi_k_sw: 0.14442547300438996, dphi_k_sw: 0.007870647244686073, bias: -0.17205968097534413}
      stance_ankle: {phi_b: 0.07262208550809046, phi_k_st: -0.018565622277486347, phi_a_st: 0.15862367360025637, phi_a_sw: 0.16656092037179593, dphi_t_st: 0.042432770114240986, dphi_il: 0.10641730498190655, dphi_k_st: -0.09079607449743853, dphi_a_st: 0.0026547563128164007, dphi_a_sw: 0.03783428965271969, bias: -0.4134002813199037}
      swing_ankle: {phi_a_sw: 0.0295724933272557, dphi_a_sw: 0.19579484473635173, bias: 0.029565123168662406}
      hip_adduction: {phi_a_st: 0.055037849829265864, dphi_a_st: 0.0653921282169315, phi_roll: 0.06513796266099368, phi_yaw: -0.060172344550085965, phi_add: 0.15097050064781523, dphi_roll: 0.40645125999499143, dphi_yaw: 0.07259824551591505, dphi_add: -0.013740000846298644, bias: 0.1673795325553919}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331255458510961, inter_leg: 1.042625533043392, stance_knee: 0.9901456332422152, swing_knee: 1.0659144502550209, stance_ankle: 0.9617341823535284, swing_ankle: 0.9174609886254405, hip_adduction: 1.0388235201511689}
    pd_gains:
      upper_body: {kp: 36.75852377495698, kd: 1.1117719949520384}
      inter_leg: {kp: 28.17202198117264, kd: 0.2488130369655722}
      stance_knee: {kp: 39.61082788135552, kd: 1.087172509923118}
      swing_knee: {kp: 2.578003347029579, kd: 0.05134336903172713}
      stance_ankle: {kp: 34.327854567811755, kd: 0.4181448209768282}
      swing_ankle: {kp: 6.60850012687287, kd: 0.3927088248441637}
      hip_adduction: {kp: 15.649070951894831, kd: 1.1476416057413765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10957415413552174, phi_a_st: 0.062659247438877, dphi_b: -0.16581660698405365, dphi_k_st: 0.16200048276405152, dphi_k_sw: 0.0721942212069276, dphi_a_st: 0.031407106298725646, bias: -0.28077807955206946}
      inter_leg: {phi_t_st: 0.1852314506021184, phi_il: -0.08339361859566619, phi_k_st: 0.04207895154976675, phi_k_sw: -0.09087843301110993, phi_a_st: 0.15660700581221884, dphi_il: -0.4365473789172839, bias: 0.7947067524571912}
      stance_knee: {phi_k_st: -0.05378479803629302, dphi_k_st: -0.01120684394370452, bias: 0.06777465977897514}
      swing_knee: {phi_k_sw: 0.16682024953123403, dphi_k_sw: 0.007915905510027643, bias: -0.17750107386232178}
      stance_ankle: {phi_b: 0.07885182916239075, phi_k_st: -0.014700225408496513, phi_a_st: 0.15646798678300675, phi_a_sw: 0.16546871018771797, dphi_t_st: 0.050721325836324195, dphi_il: 0.09500007553299646, dphi_k_st: -0.1153045058827782, dphi_a_st: 0.026658057132643548, dphi_a_sw: 0.029977605172931757, bias: -0.4104184577943974}
      swing_ankle: {phi_a_sw: 0.03154779659637153, dphi_a_sw: 0.20136990080192402, bias: 0.01647204237742198}
      hip_adduction: {phi_a_st: 0.03478586246313674, dphi_a_st: 0.024783414904745074, phi_roll: 0.05310330638587849, phi_yaw: -0.06427782942509556, phi_add: 0.15196583961544122, dphi_roll: 0.3660813742252772, dphi_yaw: 0.07821952574673721, dphi_add: -0.040582583728909424, bias: 0.17650065531853054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292896731015365, inter_leg: 1.0167868824651376, stance_knee: 0.9949626848585879, swing_knee: 1.0328170842468312, stance_ankle: 0.9573368867847417, swing_ankle: 0.9337033918857992, hip_adduction: 1.0276319900657958}
    pd_gains:
      upper_body: {kp: 36.76954863622879, kd: 1.102786673455141}
      inter_leg: {kp: 28.16808386873515, kd: 0.24817005904109732}
      stance_knee: {kp: 39.573753988049866, kd: 1.1228437868750119}
      swing_knee: {kp: 2.6393683650607294, kd: 0.05800556913566077}
      stance_ankle: {kp: 34.30162242168334, kd: 0.46375556077625457}
      swing_ankle: {kp: 6.69415974946561, kd: 0.39515122170763956}
      hip_adduction: {kp: 15.644285743760122, kd: 1.0790410144877762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10359730130157299, phi_a_st: 0.05626153857739422, dphi_b: -0.16546947897966313, dphi_k_st: 0.16266939053930946, dphi_k_sw: 0.07511430392184922, dphi_a_st: 0.02026257720752873, bias: -0.2629309304459899}
      inter_leg: {phi_t_st: 0.20944439863064937, phi_il: -0.09254587701011709, phi_k_st: 0.05558901646167731, phi_k_sw: -0.13450646322674895, phi_a_st: 0.15823535832350982, dphi_il: -0.4421920861197573, bias: 0.7888435916156736}
      stance_knee: {phi_k_st: -0.051765146972440466, dphi_k_st: -0.030727391394208093, bias: 0.03422304839146368}
      swing_knee: {phi_k_sw: 0.12512136230330453, dphi_k_sw: -0.0015025841985353153, bias: -0.17574751853502998}
      stance_ankle: {phi_b: 0.07212775009846918, phi_k_st: -0.03986869452637662, phi_a_st: 0.15336944374192424, phi_a_sw: 0.16164825714890904, dphi_t_st: 0.05891427979917551, dphi_il: 0.08702735133037058, dphi_k_st: -0.08510302203333199, dphi_a_st: 0.03645431064022875, dphi_a_sw: 0.03357371905254913, bias: -0.411569838537947}
      swing_ankle: {phi_a_sw: 0.06617835127693375, dphi_a_sw: 0.1763716783024969, bias: 0.019987617598339877}
      hip_adduction: {phi_a_st: 0.04402573461535109, dphi_a_st: 0.052169525474212025, phi_roll: 0.041355392704774105, phi_yaw: -0.07466536213018364, phi_add: 0.15747279265272762, dphi_roll: 0.4026094347413902, dphi_yaw: 0.07563485129464977, dphi_add: -0.04449877950969994, bias: 0.1711943075466267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430419686987761, inter_leg: 1.0746775363755634, stance_knee: 0.9852864488641664, swing_knee: 1.0642843972861824, stance_ankle: 1.0035630904650628, swing_ankle: 0.9125428178167347, hip_adduction: 1.033545743525454}
    pd_gains:
      upper_body: {kp: 36.7904629090288, kd: 1.1252125221697353}
      inter_leg: {kp: 28.14591837857676, kd: 0.2492184547241131}
      stance_knee: {kp: 39.615006025338694, kd: 1.1150591327256676}
      swing_knee: {kp: 2.5908127643031893, kd: 0.033465243985655056}
      stance_ankle: {kp: 34.32873578951532, kd: 0.42448051855377417}
      swing_ankle: {kp: 6.608036365231013, kd: 0.4151522883196118}
      hip_adduction: {kp: 15.592258255551412, kd: 1.09386114697595}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08713841402935671, phi_a_st: 0.053685773186965255, dphi_b: -0.16662716410257616, dphi_k_st: 0.17371278665490533, dphi_k_sw: 0.09576621500564696, dphi_a_st: 0.03152074808626755, bias: -0.2734670600642663}
      inter_leg: {phi_t_st: 0.22101485607384194, phi_il: -0.09012846531812253, phi_k_st: 0.04057508945644104, phi_k_sw: -0.08468300383071627, phi_a_st: 0.15616750429498785, dphi_il: -0.40214167615025925, bias: 0.7914009672886493}
      stance_knee: {phi_k_st: -0.04215313944927024, dphi_k_st: -0.04601290036348562, bias: 0.05055277023382521}
      swing_knee: {phi_k_sw: 0.1740176876436275, dphi_k_sw: -0.006672805613559972, bias: -0.16744376949422168}
      stance_ankle: {phi_b: 0.07179663281640915, phi_k_st: -0.032706430939763394, phi_a_st: 0.18240512626581698, phi_a_sw: 0.15501266432055283, dphi_t_st: 0.04853932642885723, dphi_il: 0.10203510703492309, dphi_k_st: -0.12456292380687815, dphi_a_st: 0.023092366783380724, dphi_a_sw: 0.01926419221152592, bias: -0.4038412459762662}
      swing_ankle: {phi_a_sw: 0.06333846843234041, dphi_a_sw: 0.1967091106525261, bias: 0.022724574081185334}
      hip_adduction: {phi_a_st: 0.05233552216002791, dphi_a_st: 0.006167580227214544, phi_roll: 0.051399325641949045, phi_yaw: -0.06424803878145445, phi_add: 0.14640011249810767, dphi_roll: 0.3704332578591891, dphi_yaw: 0.06341489952183246, dphi_add: -0.03782751478604615, bias: 0.16422093239381985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9762470041609754, inter_leg: 1.07954985672448, stance_knee: 0.9870605099871477, swing_knee: 1.055371023563255, stance_ankle: 0.9655387755491595, swing_ankle: 0.9115452930789286, hip_adduction: 1.0586495238512437}
    pd_gains:
      upper_body: {kp: 36.77597049253627, kd: 1.119175454452493}
      inter_leg: {kp: 28.148832073251498, kd: 0.2631351892813861}
      stance_knee: {kp: 39.64075572678749, kd: 1.1011501090607456}
      swing_knee: {kp: 2.5917346844039666, kd: 0.05062467846905978}
      stance_ankle: {kp: 34.301181343811336, kd: 0.4087806245063114}
      swing_ankle: {kp: 6.596484087633298, kd: 0.3965206685267976}
      hip_adduction: {kp: 15.648035271599117, kd: 1.1057208861296368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10363809475373159, phi_a_st: 0.07967342090261395, dphi_b: -0.17072634510322557, dphi_k_st: 0.13726457642385903, dphi_k_sw: 0.06982998020350077, dphi_a_st: 0.042294777811828624, bias: -0.2614782419953201}
      inter_leg: {phi_t_st: 0.20067721033890698, phi_il: -0.06518473296847385, phi_k_st: 0.046763316341162764, phi_k_sw: -0.11791718425523515, phi_a_st: 0.11572161843262745, dphi_il: -0.39502305787139974, bias: 0.7824449814181658}
      stance_knee: {phi_k_st: -0.05948724196816821, dphi_k_st: -0.034928006917270486, bias: 0.048033650575776056}
      swing_knee: {phi_k_sw: 0.1296703519882786, dphi_k_sw: 0.04008321265190608, bias: -0.2381937345677288}
      stance_ankle: {phi_b: 0.08677712971421628, phi_k_st: 0.000981311816036212, phi_a_st: 0.15289017218891904, phi_a_sw: 0.1583008305178927, dphi_t_st: 0.0564595172680733, dphi_il: 0.08488946101577119, dphi_k_st: -0.11182282873322517, dphi_a_st: 0.03755291572634482, dphi_a_sw: 0.035128199216700594, bias: -0.3935223505341955}
      swing_ankle: {phi_a_sw: 0.04443244009569093, dphi_a_sw: 0.19894442839050977, bias: 0.023392562896638772}
      hip_adduction: {phi_a_st: 0.06000069957807424, dphi_a_st: 0.06402297055516636, phi_roll: 0.05572754285273833, phi_yaw: -0.05861790508915958, phi_add: 0.14859006838932787, dphi_roll: 0.3783978654784312, dphi_yaw: 0.09579877234126684, dphi_add: -0.04290858575206174, bias: 0.16782997823982426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9444233444338179, inter_leg: 1.019293633344634, stance_knee: 0.9951523265421539, swing_knee: 1.038371091462265, stance_ankle: 0.9479092010329672, swing_ankle: 0.9334753932596392, hip_adduction: 1.0260345509679387}
    pd_gains:
      upper_body: {kp: 36.77457002387468, kd: 1.098909340558394}
      inter_leg: {kp: 28.15368356654, kd: 0.2374744385051575}
      stance_knee: {kp: 39.57312094221285, kd: 1.1244620387347608}
      swing_knee: {kp: 2.635615096030599, kd: 0.06359380549442216}
      stance_ankle: {kp: 34.30454336818082, kd: 0.457682344747466}
      swing_ankle: {kp: 6.687512998754466, kd: 0.413908580077804}
      hip_adduction: {kp: 15.593237315825247, kd: 1.099291223306706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09402487369720552, phi_a_st: 0.06851501723662479, dphi_b: -0.18645779504608942, dphi_k_st: 0.165692629671893, dphi_k_sw: 0.07934610402715483, dphi_a_st: 0.01697036247985279, bias: -0.25900280721004393}
      inter_leg: {phi_t_st: 0.2120065667636381, phi_il: -0.06230015152077213, phi_k_st: 0.06677554463403766, phi_k_sw: -0.13062828202861465, phi_a_st: 0.1447760426753368, dphi_il: -0.40014717953940854, bias: 0.7811019463247594}
      stance_knee: {phi_k_st: -0.03525198032065647, dphi_k_st: -0.045586539247278506, bias: 0.032047341816694185}
      swing_knee: {phi_k_sw: 0.1172855292939615, dphi_k_sw: 0.010829754223918428, bias: -0.16884721037960965}
      stance_ankle: {phi_b: 0.0689839489093417, phi_k_st: 0.0072042054239066, phi_a_st: 0.17269628788238983, phi_a_sw: 0.15491250843427218, dphi_t_st: 0.06263786537753, dphi_il: 0.09759919749133014, dphi_k_st: -0.08353565998535754, dphi_a_st: 0.04218272238125524, dphi_a_sw: 0.02518917122289828, bias: -0.4067242553942418}
      swing_ankle: {phi_a_sw: 0.06637889234665753, dphi_a_sw: 0.18277741334160494, bias: 0.01940711671653601}
      hip_adduction: {phi_a_st: 0.046866818705166846, dphi_a_st: 0.05428783630624492, phi_roll: 0.0650325784077727, phi_yaw: -0.07032415172447962, phi_add: 0.1604814336470192, dphi_roll: 0.40434807677749074, dphi_yaw: 0.06278388963203352, dphi_add: -0.0026104081887977186, bias: 0.17198620334721823}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445349314894803, inter_leg: 1.0133419194038988, stance_knee: 1.0132851564805632, swing_knee: 1.0649062748970661, stance_ankle: 0.9819695816617859, swing_ankle: 0.9157448688314491, hip_adduction: 1.0437771164892333}
    pd_gains:
      upper_body: {kp: 36.742107004262344, kd: 1.1282591812083067}
      inter_leg: {kp: 28.135463650791348, kd: 0.24408346965429276}
      stance_knee: {kp: 39.59823932015461, kd: 1.097028174582422}
      swing_knee: {kp: 2.5771764230389302, kd: 0.060757105832390565}
      stance_ankle: {kp: 34.30304995034502, kd: 0.45327128725101756}
      swing_ankle: {kp: 6.622405734207325, kd: 0.35099157262793956}
      hip_adduction: {kp: 15.594241119440554, kd: 1.1526720952955047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10143543224739478, phi_a_st: 0.060941352590701534, dphi_b: -0.20417814683123267, dphi_k_st: 0.1667293681909203, dphi_k_sw: 0.07989599478285539, dphi_a_st: 0.024617359879139943, bias: -0.29506647264641944}
      inter_leg: {phi_t_st: 0.18050574573439843, phi_il: -0.07888990656309314, phi_k_st: 0.04578519994015548, phi_k_sw: -0.12942415408128863, phi_a_st: 0.12436595677783886, dphi_il: -0.4247715321454323, bias: 0.799326999212036}
      stance_knee: {phi_k_st: -0.06101215705013752, dphi_k_st: 0.0031393086283869514, bias: 0.06100660434511241}
      swing_knee: {phi_k_sw: 0.13390959387114723, dphi_k_sw: 0.002749012039182534, bias: -0.2538389276423326}
      stance_ankle: {phi_b: 0.0951125787961581, phi_k_st: 0.0016649374016642678, phi_a_st: 0.16523958683408047, phi_a_sw: 0.1412876567630482, dphi_t_st: 0.055655794239407044, dphi_il: 0.10600321401532171, dphi_k_st: -0.0867440714111873, dphi_a_st: 0.03445950443347431, dphi_a_sw: 0.024697266543158312, bias: -0.40093375544863036}
      swing_ankle: {phi_a_sw: 0.05384393349791289, dphi_a_sw: 0.14895891850813428, bias: 0.03201760579247431}
      hip_adduction: {phi_a_st: 0.10938196878441234, dphi_a_st: 0.05217018503813633, phi_roll: 0.04783850596844426, phi_yaw: -0.06367758260748324, phi_add: 0.16323258417900266, dphi_roll: 0.41304390045142536, dphi_yaw: 0.11499170194647242, dphi_add: -0.028951348734587736, bias: 0.1565060002748019}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0363790511535236, stance_knee: 0.9883330489831534, swing_knee: 1.0639797851251624, stance_ankle: 0.9442328122155844, swing_ankle: 0.940543790915396, hip_adduction: 1.0216083908741678}
    pd_gains:
      upper_body: {kp: 36.724111310060806, kd: 1.0893431831660185}
      inter_leg: {kp: 28.172379238162545, kd: 0.26199630969396165}
      stance_knee: {kp: 39.64410422596639, kd: 1.0897126721100265}
      swing_knee: {kp: 2.6283645624248884, kd: 0.04456514689675129}
      stance_ankle: {kp: 34.352277574246976, kd: 0.4257724154664711}
      swing_ankle: {kp: 6.621894688822713, kd: 0.40273594694134635}
      hip_adduction: {kp: 15.5769437839359, kd: 1.1572727461225205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10047977600609537, phi_a_st: 0.024278469474660128, dphi_b: -0.16847475907593035, dphi_k_st: 0.17705187616237889, dphi_k_sw: 0.06455473137601755, dphi_a_st: 0.037372998462070414, bias: -0.30459059666413696}
      inter_leg: {phi_t_st: 0.17893606324280462, phi_il: -0.06523216104369982, phi_k_st: 0.027300419897950807, phi_k_sw: -0.1235778084221498, phi_a_st: 0.11549049842921079, dphi_il: -0.4272652217555287, bias: 0.7906092791344064}
      stance_knee: {phi_k_st: -0.04326741773249963, dphi_k_st: -0.02347458833165081, bias: 0.028715721331910134}
      swing_knee: {phi_k_sw: 0.12581212818552157, dphi_k_sw: 0.03562271274700749, bias: -0.1723658831114565}
      stance_ankle: {phi_b: 0.0770518672199652, phi_k_st: -0.023671388509749543, phi_a_st: 0.16028717434137876, phi_a_sw: 0.14231459646972636, dphi_t_st: 0.07255648153146944, dphi_il: 0.09715360507375953, dphi_k_st: -0.07545918638315156, dphi_a_st: 0.028085978499369002, dphi_a_sw: 0.029644810711041823, bias: -0.424873643644197}
      swing_ankle: {phi_a_sw: 0.07902666457762338, dphi_a_sw: 0.19678288830575266, bias: 0.031696122414413094}
      hip_adduction: {phi_a_st: 0.06757618440097829, dphi_a_st: 0.0031750876159597685, phi_roll: 0.06445352254849396, phi_yaw: -0.0781856912890167, phi_add: 0.1652143402749307, dphi_roll: 0.3646476276605221, dphi_yaw: 0.05696529108398263, dphi_add: -0.02155389704217273, bias: 0.1721603792474282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9791847202141444, inter_leg: 1.0754318171784967, stance_knee: 0.9904255979014973, swing_knee: 1.0370813998790753, stance_ankle: 1.0083914659125277, swing_ankle: 0.9420431807593908, hip_adduction: 1.034843878464822}
    pd_gains:
      upper_body: {kp: 36.78924330160088, kd: 1.10225802020434}
      inter_leg: {kp: 28.152461590499207, kd: 0.23485361356974604}
      stance_knee: {kp: 39.57470517761856, kd: 1.1081428402644844}
      swing_knee: {kp: 2.5779375258071817, kd: 0.03190211587193072}
      stance_ankle: {kp: 34.300752992926874, kd: 0.45549196420038435}
      swing_ankle: {kp: 6.689325241751663, kd: 0.4128801678081363}
      hip_adduction: {kp: 15.588533824893778, kd: 1.0890126020676412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09818742734239912, phi_a_st: 0.053712085504154246, dphi_b: -0.1867377813560803, dphi_k_st: 0.16396170452395753, dphi_k_sw: 0.08778091651694478, dphi_a_st: 0.012175045988404508, bias: -0.27330993778377427}
      inter_leg: {phi_t_st: 0.21743224979311532, phi_il: -0.05639132189231292, phi_k_st: 0.04795227879120347, phi_k_sw: -0.13506889869753785, phi_a_st: 0.1541877362641306, dphi_il: -0.402774332572134, bias: 0.7793008126162677}
      stance_knee: {phi_k_st: -0.05976271146619827, dphi_k_st: -0.05250348502897537, bias: 0.022000874017331296}
      swing_knee: {phi_k_sw: 0.13901852893748876, dphi_k_sw: 0.041983675909547866, bias: -0.17506339735406656}
      stance_ankle: {phi_b: 0.09943671575479397, phi_k_st: 0.0022790860480783586, phi_a_st: 0.18001861515399525, phi_a_sw: 0.15322058146506365, dphi_t_st: 0.06255517124161496, dphi_il: 0.09761744275781774, dphi_k_st: -0.08459082754250831, dphi_a_st: 0.0431499205108183, dphi_a_sw: 0.02215234836948096, bias: -0.40908042670079564}
      swing_ankle: {phi_a_sw: 0.06086773815622862, dphi_a_sw: 0.19359683030165561, bias: 0.01691112781203128}
      hip_adduction: {phi_a_st: 0.04462282459131529, dphi_a_st: 0.05126163394039635, phi_roll: 0.06730559636742396, phi_yaw: -0.06677608542993758, phi_add: 0.13821733727734734, dphi_roll: 0.37311392692617495, dphi_yaw: 0.06615746776636934, dphi_add: -0.013020541475850324, bias: 0.16657683176457563}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942373536720912, inter_leg: 1.0732400515536211, stance_knee: 0.9823989508496174, swing_knee: 1.058476409648, stance_ankle: 1.0091653305161339, swing_ankle: 0.9241674562506026, hip_adduction: 1.0245847581009795}
    pd_gains:
      upper_body: {kp: 36.79299235477691, kd: 1.1109531114476014}
      inter_leg: {kp: 28.1728949566863, kd: 0.24187202288362955}
      stance_knee: {kp: 39.61092772603384, kd: 1.096811361842239}
      swing_knee: {kp: 2.585031705465178, kd: 0.05716771524402767}
      stance_ankle: {kp: 34.300974782301346, kd: 0.4311920217628685}
      swing_ankle: {kp: 6.606004513196255, kd: 0.42502750653202637}
      hip_adduction: {kp: 15.647067733022585, kd: 1.1494827025361043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08625415216782133, phi_a_st: 0.06098070350135879, dphi_b: -0.1823718075038741, dphi_k_st: 0.15230326848334183, dphi_k_sw: 0.06486569930189809, dphi_a_st: 0.002882783353792303, bias: -0.26492728265482185}
      inter_leg: {phi_t_st: 0.18165646762701948, phi_il: -0.08641728141174633, phi_k_st: 0.03091089706699978, phi_k_sw: -0.1332484843933029, phi_a_st: 0.1568142358369057, dphi_il: -0.43636465527054963, bias: 0.7980975212155621}
      stance_knee: {phi_k_st: -0.054500227384695704, dphi_k_st: -0.026434169361162302, bias: 0.052126665980208785}
      swing_knee: {phi_k_sw: 0.1570597784307367, dphi_k_sw: 0.005202370898183761, bias: -0.1798317836781616}
      stance_ankle: {phi_b: 0.10905841504980932, phi_k_st: -0.038247429263750174, phi_a_st: 0.17632828020350907, phi_a_sw: 0.16729654410994096, dphi_t_st: 0.047586469589879644, dphi_il: 0.07586967756329951, dphi_k_st: -0.11103801908424976, dphi_a_st: 0.03704763698419926, dphi_a_sw: 0.020717342861444818, bias: -0.4109874439595161}
      swing_ankle: {phi_a_sw: 0.03260705742150186, dphi_a_sw: 0.1934290700404591, bias: 0.03233806410409164}
      hip_adduction: {phi_a_st: 0.04468153714012134, dphi_a_st: 0.01598936879833528, phi_roll: 0.04794004607637638, phi_yaw: -0.07536734237669225, phi_add: 0.16734060956247768, dphi_roll: 0.3828465215413011, dphi_yaw: 0.07132913355016393, dphi_add: -0.05301415136389048, bias: 0.16418317290681467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9603704253810019, inter_leg: 1.0607476506971611, stance_knee: 1.0067195208350523, swing_knee: 1.0532653863055186, stance_ankle: 1.0073926410648375, swing_ankle: 0.936135774338748, hip_adduction: 1.029055066472528}
    pd_gains:
      upper_body: {kp: 36.741756863419255, kd: 1.0692920469681}
      inter_leg: {kp: 28.153992418326045, kd: 0.26446223935315794}
      stance_knee: {kp: 39.62198757447294, kd: 1.0883301135874281}
      swing_knee: {kp: 2.6255036003571863, kd: 0.03824783553074011}
      stance_ankle: {kp: 34.34501807887543, kd: 0.3998450665503429}
      swing_ankle: {kp: 6.623543427917551, kd: 0.385062283094289}
      hip_adduction: {kp: 15.649903993814254, kd: 1.15695765708781}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13109087714590045, phi_a_st: 0.06759097165430741, dphi_b: -0.1595130201204426, dphi_k_st: 0.15433489496218816, dphi_k_sw: 0.08061455781751534, dphi_a_st: 0.029719560244755746, bias: -0.28152636074721654}
      inter_leg: {phi_t_st: 0.21362195742599735, phi_il: -0.0788238456971581, phi_k_st: 0.054621056182607694, phi_k_sw: -0.11058023707546831, phi_a_st: 0.11841592192461273, dphi_il: -0.38959854566975355, bias: 0.8032730381130525}
      stance_knee: {phi_k_st: -0.05108724014084772, dphi_k_st: -0.030836148541788913, bias: 0.03973420070402782}
      swing_knee: {phi_k_sw: 0.12409724119581664, dphi_k_sw: 0.02674115365790975, bias: -0.19471567111803198}
      stance_ankle: {phi_b: 0.10139082257716944, phi_k_st: -0.008137377322504583, phi_a_st: 0.13140260028127068, phi_a_sw: 0.13498762343031487, dphi_t_st: 0.05979447545706196, dphi_il: 0.09691685612613539, dphi_k_st: -0.09026694434352943, dphi_a_st: 0.025132360827150698, dphi_a_sw: 0.017046231395370662, bias: -0.40789617532139216}
      swing_ankle: {phi_a_sw: 0.07300091390834883, dphi_a_sw: 0.14609576195187507, bias: 0.014853013582928431}
      hip_adduction: {phi_a_st: 0.04008200286145616, dphi_a_st: 0.034471761615619406, phi_roll: 0.045160503168997154, phi_yaw: -0.08109444169730923, phi_add: 0.16094880456048483, dphi_roll: 0.34627633369937305, dphi_yaw: 0.048630172327614386, dphi_add: 0.004867796607534501, bias: 0.18463543016333225}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393254287512525, inter_leg: 1.0710701062633021, stance_knee: 1.0180252326311487, swing_knee: 1.0750181671873984, stance_ankle: 0.9391591946823884, swing_ankle: 0.9153895462974233, hip_adduction: 1.0502772575599586}
    pd_gains:
      upper_body: {kp: 36.77088651725212, kd: 1.1050810036798095}
      inter_leg: {kp: 28.175452343189487, kd: 0.25329297393066846}
      stance_knee: {kp: 39.61101481528139, kd: 1.0896150433522946}
      swing_knee: {kp: 2.5812052992130323, kd: 0.04737786137815888}
      stance_ankle: {kp: 34.3452032825041, kd: 0.43526743869386925}
      swing_ankle: {kp: 6.6114705024778795, kd: 0.4036584427718982}
      hip_adduction: {kp: 15.571261833563545, kd: 1.1564850427140028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09765839345982821, phi_a_st: 0.058412398964947015, dphi_b: -0.18754330259030325, dphi_k_st: 0.17650187480174467, dphi_k_sw: 0.08889770994436655, dphi_a_st: 0.04437037773909239, bias: -0.2522492409292911}
      inter_leg: {phi_t_st: 0.20787639440686645, phi_il: -0.06343456347046936, phi_k_st: 0.03842071330525974, phi_k_sw: -0.1281696832204804, phi_a_st: 0.14984769166737047, dphi_il: -0.432993434162277, bias: 0.7925253196611184}
      stance_knee: {phi_k_st: -0.04227256323753113, dphi_k_st: -0.03533700734665581, bias: 0.048905144438609584}
      swing_knee: {phi_k_sw: 0.1330314175274008, dphi_k_sw: -0.0007524350905030023, bias: -0.15299751055145955}
      stance_ankle: {phi_b: 0.08207194993937825, phi_k_st: -0.01927064931467898, phi_a_st: 0.1620406597708673, phi_a_sw: 0.14257884755399575, dphi_t_st: 0.07430499238241572, dphi_il: 0.09512256503302907, dphi_k_st: -0.116905297200305, dphi_a_st: 0.023346212600663285, dphi_a_sw: 0.03214214664211643, bias: -0.42245043236947516}
      swing_ankle: {phi_a_sw: 0.07789358534864986, dphi_a_sw: 0.17727409654251822, bias: 0.03425998394037408}
      hip_adduction: {phi_a_st: 0.07751196504587562, dphi_a_st: 0.0799663706431795, phi_roll: 0.04369597908557713, phi_yaw: -0.08968364716230422, phi_add: 0.16709201377459376, dphi_roll: 0.3642128468654708, dphi_yaw: 0.06900289233990062, dphi_add: -0.02092619278968533, bias: 0.17320277963271433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9727177292414667, inter_leg: 1.0326274721637951, stance_knee: 0.9794278788753995, swing_knee: 1.0650065614108177, stance_ankle: 0.9988318359724883, swing_ankle: 0.9378648026333348, hip_adduction: 1.0265328407660237}
    pd_gains:
      upper_body: {kp: 36.79201160321849, kd: 1.1092228433891307}
      inter_leg: {kp: 28.16265900562266, kd: 0.2521825148239356}
      stance_knee: {kp: 39.62795313801975, kd: 1.089326341292797}
      swing_knee: {kp: 2.5868467094293943, kd: 0.04471068627802055}
      stance_ankle: {kp: 34.288431933084574, kd: 0.4049512463558774}
      swing_ankle: {kp: 6.632425832077241, kd: 0.41775044899511826}
      hip_adduction: {kp: 15.60544263461893, kd: 1.1165454078569597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1091370881947427, phi_a_st: 0.05875479340740748, dphi_b: -0.17819701818127381, dphi_k_st: 0.17134638396116955, dphi_k_sw: 0.06843320310322251, dphi_a_st: -0.0015438806792767372, bias: -0.25568960922765527}
      inter_leg: {phi_t_st: 0.20049534983550737, phi_il: -0.05406874956982196, phi_k_st: 0.03335922888248362, phi_k_sw: -0.1277253593841236, phi_a_st: 0.14793887675240167, dphi_il: -0.4290134385950768, bias: 0.7982482759596279}
      stance_knee: {phi_k_st: -0.045139172982444395, dphi_k_st: -0.02560737224221669, bias: 0.049381928889469046}
      swing_knee: {phi_k_sw: 0.11328930725210282, dphi_k_sw: 0.054820826740565785, bias: -0.1725195919047222}
      stance_ankle: {phi_b: 0.10375422042907537, phi_k_st: -0.008117673800707128, phi_a_st: 0.1746277499269166, phi_a_sw: 0.15126983385731788, dphi_t_st: 0.067202423995626, dphi_il: 0.0917698808355644, dphi_k_st: -0.08138480997523995, dphi_a_st: 0.031335704644942605, dphi_a_sw: 0.02640464664216027, bias: -0.4221982064363785}
      swing_ankle: {phi_a_sw: 0.04420967508892819, dphi_a_sw: 0.19812410876437087, bias: 0.030959282356237086}
      hip_adduction: {phi_a_st: 0.05040115690293315, dphi_a_st: 0.0006298313324731011, phi_roll: 0.06243833959800596, phi_yaw: -0.08186588364869703, phi_add: 0.1581162030129421, dphi_roll: 0.3777180635521469, dphi_yaw: 0.055243384677865395, dphi_add: -0.026958031830144745, bias: 0.16595962565150166}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9492911214156664, inter_leg: 1.0202829944346123, stance_knee: 1.0069190018987697, swing_knee: 1.0686280777799508, stance_ankle: 0.9904712960415817, swing_ankle: 0.9616597755526616, hip_adduction: 1.0210750095789385}
    pd_gains:
      upper_body: {kp: 36.730351903374846, kd: 1.1043509383805672}
      inter_leg: {kp: 28.188132611079002, kd: 0.2454371323722361}
      stance_knee: {kp: 39.64217732053505, kd: 1.120293550078332}
      swing_knee: {kp: 2.6352840306955105, kd: 0.04984705989421404}
      stance_ankle: {kp: 34.310993146247654, kd: 0.45260079304058276}
      swing_ankle: {kp: 6.691339400502856, kd: 0.42251761287910167}
      hip_adduction: {kp: 15.565240897875755, kd: 1.0978025879746396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13113547438734138, phi_a_st: 0.007753960626088697, dphi_b: -0.20645506491972698, dphi_k_st: 0.19361816990159939, dphi_k_sw: 0.07086281400743345, dphi_a_st: 0.02712985775294141, bias: -0.2912798881974184}
      inter_leg: {phi_t_st: 0.18984835482779802, phi_il: -0.09540419726824759, phi_k_st: 0.050186036194810636, phi_k_sw: -0.12871541896872218, phi_a_st: 0.14641847359978646, dphi_il: -0.38905881480447757, bias: 0.8191875466525705}
      stance_knee: {phi_k_st: -0.06351108669246633, dphi_k_st: -0.028860929378252013, bias: 0.04583960557498255}
      swing_knee: {phi_k_sw: 0.15430203190136105, dphi_k_sw: 0.03348315108329584, bias: -0.17487798072307736}
      stance_ankle: {phi_b: 0.09201229540702704, phi_k_st: -0.012064207007226888, phi_a_st: 0.16277157823783658, phi_a_sw: 0.12697305502372294, dphi_t_st: 0.09041676585469102, dphi_il: 0.09365521180381772, dphi_k_st: -0.0880267736963296, dphi_a_st: 0.029353724700093713, dphi_a_sw: 0.0358511235974574, bias: -0.393960783429271}
      swing_ankle: {phi_a_sw: 0.08152042961549454, dphi_a_sw: 0.18071265086405544, bias: 0.039195677210265914}
      hip_adduction: {phi_a_st: 0.0650365417948446, dphi_a_st: 0.012461930466143462, phi_roll: 0.052915708551661826, phi_yaw: -0.062240045642930265, phi_add: 0.18431305823212055, dphi_roll: 0.355318590420301, dphi_yaw: 0.08206806982480729, dphi_add: 0.007315156562843034, bias: 0.18117174005881986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372436063249264, inter_leg: 1.0353364421922209, stance_knee: 0.9798300771549858, swing_knee: 1.065795483835919, stance_ankle: 0.9570566200215825, swing_ankle: 0.9177297725455555, hip_adduction: 1.0291490726811712}
    pd_gains:
      upper_body: {kp: 36.759561730980536, kd: 1.1061343771336642}
      inter_leg: {kp: 28.165995392491887, kd: 0.2509057610088927}
      stance_knee: {kp: 39.60592414745405, kd: 1.0924672203169972}
      swing_knee: {kp: 2.5617003237575924, kd: 0.051247341935286087}
      stance_ankle: {kp: 34.32768951413447, kd: 0.42803883768286977}
      swing_ankle: {kp: 6.611612871771117, kd: 0.4073199816792378}
      hip_adduction: {kp: 15.642366511071385, kd: 1.1520108308621577}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10124296497875142, phi_a_st: 0.057060407167995056, dphi_b: -0.17115977918697325, dphi_k_st: 0.15258050411227805, dphi_k_sw: 0.07676341916815585, dphi_a_st: 0.016374333210790203, bias: -0.2865679454123718}
      inter_leg: {phi_t_st: 0.19318330857236754, phi_il: -0.09042693215817695, phi_k_st: 0.030806618833887467, phi_k_sw: -0.08133480935654933, phi_a_st: 0.1559945048423012, dphi_il: -0.44211890826559497, bias: 0.7809345543137707}
      stance_knee: {phi_k_st: -0.05388706584911099, dphi_k_st: -0.01864193245034913, bias: 0.03914006957707794}
      swing_knee: {phi_k_sw: 0.15895164198736272, dphi_k_sw: 0.0011462835707939903, bias: -0.17587180623961032}
      stance_ankle: {phi_b: 0.07754069716589362, phi_k_st: -0.0320422922312783, phi_a_st: 0.16019491947184178, phi_a_sw: 0.16656646810014647, dphi_t_st: 0.05317057373889033, dphi_il: 0.08255009111229326, dphi_k_st: -0.11798087310069831, dphi_a_st: 0.034645910869356054, dphi_a_sw: 0.028146132795386067, bias: -0.4107923281006312}
      swing_ankle: {phi_a_sw: 0.034278183338518, dphi_a_sw: 0.20465751906557583, bias: 0.025106856724951478}
      hip_adduction: {phi_a_st: 0.045533671591737455, dphi_a_st: 0.014790910039284798, phi_roll: 0.060908170562485285, phi_yaw: -0.07813985905522823, phi_add: 0.1694375449517751, dphi_roll: 0.36647299027553415, dphi_yaw: 0.08830083258331387, dphi_add: -0.04629206830146768, bias: 0.16626884712578935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353078598058195, inter_leg: 1.036754616650441, stance_knee: 0.9979279132036174, swing_knee: 1.0675888847229167, stance_ankle: 0.9535186434926737, swing_ankle: 0.9232296629251943, hip_adduction: 1.0286709914760885}
    pd_gains:
      upper_body: {kp: 36.76731748222085, kd: 1.1218191494583016}
      inter_leg: {kp: 28.178283523893278, kd: 0.24329703575647266}
      stance_knee: {kp: 39.60711623593425, kd: 1.080440834871791}
      swing_knee: {kp: 2.580121473451303, kd: 0.03244577516105081}
      stance_ankle: {kp: 34.3284244712644, kd: 0.42335554493964866}
      swing_ankle: {kp: 6.610401234917525, kd: 0.39682994763327756}
      hip_adduction: {kp: 15.65881288841833, kd: 1.1514280685495744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10748734425396092, phi_a_st: 0.0622555110451514, dphi_b: -0.16429039561484407, dphi_k_st: 0.16619022291513402, dphi_k_sw: 0.08287518679356042, dphi_a_st: 0.021892935934294717, bias: -0.27855956415673755}
      inter_leg: {phi_t_st: 0.17438010264629997, phi_il: -0.09547019800111489, phi_k_st: 0.040411031154235576, phi_k_sw: -0.08995378681704208, phi_a_st: 0.15491542819409607, dphi_il: -0.442819450223442, bias: 0.7890414748586436}
      stance_knee: {phi_k_st: -0.04740427775012403, dphi_k_st: -0.013090592654082713, bias: 0.0585297069064349}
      swing_knee: {phi_k_sw: 0.16402270285189346, dphi_k_sw: 0.0025666446214853613, bias: -0.17069691271593804}
      stance_ankle: {phi_b: 0.06934999825087017, phi_k_st: -0.02537097659979977, phi_a_st: 0.15264752654827135, phi_a_sw: 0.1731368961226057, dphi_t_st: 0.052483186992209635, dphi_il: 0.09227007685038366, dphi_k_st: -0.131829685561549, dphi_a_st: 0.030970961272778843, dphi_a_sw: 0.03524603065805404, bias: -0.41042682370264344}
      swing_ankle: {phi_a_sw: 0.028787574030175622, dphi_a_sw: 0.19319443516983278, bias: 0.016586523919884757}
      hip_adduction: {phi_a_st: 0.05318594595573443, dphi_a_st: 0.0032160257847225547, phi_roll: 0.05198837378501552, phi_yaw: -0.07689625670234156, phi_add: 0.16090490782207648, dphi_roll: 0.36241829291713096, dphi_yaw: 0.06221226659981609, dphi_add: -0.04588776052635434, bias: 0.16968919648618075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385213403568596, inter_leg: 1.0643916920873777, stance_knee: 1.0340937949910385, swing_knee: 1.0335975048701103, stance_ankle: 0.9772390284815482, swing_ankle: 0.9248327826066716, hip_adduction: 1.0162009907130982}
    pd_gains:
      upper_body: {kp: 36.74627729352939, kd: 1.1161739156982027}
      inter_leg: {kp: 28.132218297315433, kd: 0.23400261232027392}
      stance_knee: {kp: 39.606298585246776, kd: 1.0957162648939431}
      swing_knee: {kp: 2.6043545193040645, kd: 0.057418478115669754}
      stance_ankle: {kp: 34.305206504895374, kd: 0.41785218865441426}
      swing_ankle: {kp: 6.682831974450314, kd: 0.42390481968465393}
      hip_adduction: {kp: 15.569001794313396, kd: 1.1469639680534713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08466799499218548, phi_a_st: 0.06399473455457642, dphi_b: -0.19457129861690964, dphi_k_st: 0.16898189113556963, dphi_k_sw: 0.07418340018677289, dphi_a_st: 0.025082142813516967, bias: -0.2939779273355661}
      inter_leg: {phi_t_st: 0.19982073556692456, phi_il: -0.09854504452786854, phi_k_st: 0.04071554197038479, phi_k_sw: -0.1146162492602848, phi_a_st: 0.15553191216990234, dphi_il: -0.43801110656250636, bias: 0.821288881810545}
      stance_knee: {phi_k_st: -0.053285959523945284, dphi_k_st: 0.026556490910213303, bias: 0.048710458611362854}
      swing_knee: {phi_k_sw: 0.1069529325825188, dphi_k_sw: -0.013411651491227208, bias: -0.2523111031301095}
      stance_ankle: {phi_b: 0.09637896525418602, phi_k_st: 0.008140990718919789, phi_a_st: 0.1793928496238123, phi_a_sw: 0.1490407927354248, dphi_t_st: 0.06181377328680437, dphi_il: 0.09695321716355887, dphi_k_st: -0.0985862340351006, dphi_a_st: 0.018799333330023454, dphi_a_sw: 0.010510347836101845, bias: -0.3993856785087168}
      swing_ankle: {phi_a_sw: 0.026619450826483915, dphi_a_sw: 0.15968076780219168, bias: 0.0512152526545183}
      hip_adduction: {phi_a_st: 0.03455649662262784, dphi_a_st: 0.05750739726651729, phi_roll: 0.04773717681991514, phi_yaw: -0.08109791384390513, phi_add: 0.1623178564107805, dphi_roll: 0.41718528011850026, dphi_yaw: 0.0844594581651491, dphi_add: -0.0064125848670772345, bias: 0.1641226734262352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465924889609725, inter_leg: 1.0171011726465768, stance_knee: 0.9893326639789252, swing_knee: 1.0896512045484488, stance_ankle: 1.0077504917339808, swing_ankle: 0.9479367521738918, hip_adduction: 1.0226125091536118}
    pd_gains:
      upper_body: {kp: 36.74256600325723, kd: 1.0978630731464232}
      inter_leg: {kp: 28.187756530508143, kd: 0.2540859394149573}
      stance_knee: {kp: 39.656197073924055, kd: 1.081099287361586}
      swing_knee: {kp: 2.6071124707344104, kd: 0.04271324955471042}
      stance_ankle: {kp: 34.35165458402711, kd: 0.43281641699545154}
      swing_ankle: {kp: 6.630792782493417, kd: 0.4288692977405521}
      hip_adduction: {kp: 15.577616835493208, kd: 1.0888378710007929}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1196543633134809, phi_a_st: 0.0027283502735745493, dphi_b: -0.1983824750582645, dphi_k_st: 0.16241128376641004, dphi_k_sw: 0.061774755343591496, dphi_a_st: 0.03457886724068338, bias: -0.24133582174368537}
      inter_leg: {phi_t_st: 0.23353566198544976, phi_il: -0.08643978265432471, phi_k_st: 0.06666103980053764, phi_k_sw: -0.11407101548657987, phi_a_st: 0.14773901917790802, dphi_il: -0.4150700149638742, bias: 0.8130921128505886}
      stance_knee: {phi_k_st: -0.036099579566380685, dphi_k_st: -0.0198408268145469, bias: 0.05278841821108097}
      swing_knee: {phi_k_sw: 0.15676569481624988, dphi_k_sw: 0.0381015281384398, bias: -0.20915103488019665}
      stance_ankle: {phi_b: 0.09655288262222285, phi_k_st: -0.015437503240263009, phi_a_st: 0.16606999799806657, phi_a_sw: 0.13212767938375447, dphi_t_st: 0.061305229130125996, dphi_il: 0.08691751133074214, dphi_k_st: -0.12419086625543067, dphi_a_st: 0.02874871081407697, dphi_a_sw: 0.02209354444438625, bias: -0.3857759639557738}
      swing_ankle: {phi_a_sw: 0.08893015012352334, dphi_a_sw: 0.18100075872867835, bias: 0.03885571087822736}
      hip_adduction: {phi_a_st: -0.00707839091872237, dphi_a_st: 0.01021981886823053, phi_roll: 0.05972583113326985, phi_yaw: -0.05800020889768401, phi_add: 0.16611805514646705, dphi_roll: 0.36682265600583697, dphi_yaw: 0.07886022176775868, dphi_add: -0.025743184559164755, bias: 0.16739780443227698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9623561564467805, inter_leg: 1.0763066427305894, stance_knee: 1.0319006425516244, swing_knee: 1.08147681625143, stance_ankle: 0.9715445815164067, swing_ankle: 0.8941105868144759, hip_adduction: 1.0488372792187133}
    pd_gains:
      upper_body: {kp: 36.77034400004766, kd: 1.1247068470924977}
      inter_leg: {kp: 28.120281727483142, kd: 0.2623447508281535}
      stance_knee: {kp: 39.620860314648645, kd: 1.0917499809902023}
      swing_knee: {kp: 2.5781514674691492, kd: 0.0421752420363492}
      stance_ankle: {kp: 34.3400205433321, kd: 0.4066517888091607}
      swing_ankle: {kp: 6.615549038612473, kd: 0.39691699361431754}
      hip_adduction: {kp: 15.618449037187657, kd: 1.1675820363446237}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08685455484488676, phi_a_st: 0.019560915827987028, dphi_b: -0.17736718770898377, dphi_k_st: 0.16792559643165397, dphi_k_sw: 0.06792604211833078, dphi_a_st: -0.01782611869998013, bias: -0.30220253708267}
      inter_leg: {phi_t_st: 0.1966783458609668, phi_il: -0.08851228329426487, phi_k_st: 0.06740184603596798, phi_k_sw: -0.1447986322880812, phi_a_st: 0.14519918024623782, dphi_il: -0.42479699504911833, bias: 0.7820830846495889}
      stance_knee: {phi_k_st: -0.03999137718800428, dphi_k_st: 0.01745097818994545, bias: 0.04314566894721353}
      swing_knee: {phi_k_sw: 0.14834625830144824, dphi_k_sw: 0.05671751628861568, bias: -0.1856325031467617}
      stance_ankle: {phi_b: 0.110501832156445, phi_k_st: -0.005654422364355141, phi_a_st: 0.16365711286535675, phi_a_sw: 0.14393231799990655, dphi_t_st: 0.05944707300681984, dphi_il: 0.10889681910094255, dphi_k_st: -0.06252024276915226, dphi_a_st: 0.021371499027920855, dphi_a_sw: 0.030067613164530754, bias: -0.4021412927379282}
      swing_ankle: {phi_a_sw: 0.04867623759733289, dphi_a_sw: 0.137845750714316, bias: 0.02447514813846742}
      hip_adduction: {phi_a_st: 0.038390410773618516, dphi_a_st: 0.01186160136936731, phi_roll: 0.022668167768414127, phi_yaw: -0.04869694815273464, phi_add: 0.17382497731277013, dphi_roll: 0.4071316675280308, dphi_yaw: 0.06641922426612089, dphi_add: -0.015296471571647374, bias: 0.15558767405833904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445768113239255, inter_leg: 1.019006279706573, stance_knee: 1.0385480637704725, swing_knee: 1.0725806423169562, stance_ankle: 0.9852387144419233, swing_ankle: 0.8979430897054023, hip_adduction: 1.0222144370329043}
    pd_gains:
      upper_body: {kp: 36.79068673972189, kd: 1.1309933764454911}
      inter_leg: {kp: 28.14232098333831, kd: 0.2612023717784567}
      stance_knee: {kp: 39.63034474164123, kd: 1.1180132185559593}
      swing_knee: {kp: 2.6115075492447617, kd: 0.05669299301323696}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.387774632211916}
      hip_adduction: {kp: 15.574347799954271, kd: 1.0939991132752949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11352296190063337, phi_a_st: 0.06304367325939475, dphi_b: -0.14672137330527257, dphi_k_st: 0.16847127381372118, dphi_k_sw: 0.071286418881312, dphi_a_st: 0.027922638198443032, bias: -0.29052509286842737}
      inter_leg: {phi_t_st: 0.20754197531203164, phi_il: -0.0740858048892529, phi_k_st: 0.023801807345001064, phi_k_sw: -0.1163415117332838, phi_a_st: 0.1580179461849124, dphi_il: -0.4368434864659166, bias: 0.8091031531418915}
      stance_knee: {phi_k_st: -0.04854363108484722, dphi_k_st: 0.026027294483875765, bias: 0.050960092201917766}
      swing_knee: {phi_k_sw: 0.17747112441405843, dphi_k_sw: 0.0037798569469012283, bias: -0.200393935577055}
      stance_ankle: {phi_b: 0.09478757310630846, phi_k_st: 0.003630829838552729, phi_a_st: 0.1665860864473248, phi_a_sw: 0.14875015249726706, dphi_t_st: 0.04764114390745253, dphi_il: 0.10123289286097636, dphi_k_st: -0.11540115002394434, dphi_a_st: 0.015237870624009511, dphi_a_sw: 0.025159154272386103, bias: -0.42110363062024364}
      swing_ankle: {phi_a_sw: 0.04218347999228687, dphi_a_sw: 0.1512169156651026, bias: 0.026096417447468996}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.03654733909283836, phi_roll: 0.04547134284124916, phi_yaw: -0.07241829491648824, phi_add: 0.16058963257444106, dphi_roll: 0.40297164195383767, dphi_yaw: 0.11594370545057645, dphi_add: -0.009029514615663042, bias: 0.16227915311511323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9789770958100934, inter_leg: 1.0255387578037156, stance_knee: 1.0133596307943344, swing_knee: 1.067293296467568, stance_ankle: 0.9891604768594141, swing_ankle: 0.8747618466800892, hip_adduction: 1.0275589038835007}
    pd_gains:
      upper_body: {kp: 36.774878751753455, kd: 1.1314344467218052}
      inter_leg: {kp: 28.137251293275444, kd: 0.2516791767183516}
      stance_knee: {kp: 39.62206457692471, kd: 1.095290212689825}
      swing_knee: {kp: 2.545599174935518, kd: 0.055147747012630796}
      stance_ankle: {kp: 34.32815772301375, kd: 0.43209751588858014}
      swing_ankle: {kp: 6.6140476174131635, kd: 0.4143531739573464}
      hip_adduction: {kp: 15.611386816663464, kd: 1.15033774688261}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10563734346278662, phi_a_st: 0.05759519041446731, dphi_b: -0.15521105849678798, dphi_k_st: 0.16581664721558434, dphi_k_sw: 0.06292430309403753, dphi_a_st: 0.02896125440888959, bias: -0.2445231483097724}
      inter_leg: {phi_t_st: 0.20611260404828857, phi_il: -0.10012686615595978, phi_k_st: 0.07283090501477507, phi_k_sw: -0.11970932613034971, phi_a_st: 0.14662359071095946, dphi_il: -0.41870271750585003, bias: 0.8154857851130658}
      stance_knee: {phi_k_st: -0.028360873482205815, dphi_k_st: 0.0008831037148156039, bias: 0.029403530250622395}
      swing_knee: {phi_k_sw: 0.17883155444504906, dphi_k_sw: 0.07004043539919688, bias: -0.1850977067072688}
      stance_ankle: {phi_b: 0.09299551956678716, phi_k_st: 0.0004931481629167219, phi_a_st: 0.15447727928717875, phi_a_sw: 0.16319009002608076, dphi_t_st: 0.06925891271364618, dphi_il: 0.09993064006676695, dphi_k_st: -0.08640857172357803, dphi_a_st: 0.029813241529737747, dphi_a_sw: 0.039566847730662304, bias: -0.40175561005735355}
      swing_ankle: {phi_a_sw: 0.0760096515313456, dphi_a_sw: 0.14826750074923586, bias: 0.026945778307864075}
      hip_adduction: {phi_a_st: 0.04952150907575682, dphi_a_st: 0.01212114049778902, phi_roll: 0.04858170017755107, phi_yaw: -0.07637737995485067, phi_add: 0.16007329837663442, dphi_roll: 0.4181407698470645, dphi_yaw: 0.11569005786706339, dphi_add: -0.009035895470739318, bias: 0.16384723585547875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9652177330916656, inter_leg: 1.0766359009424344, stance_knee: 1.02961370719809, swing_knee: 1.087291632211683, stance_ankle: 0.9740036398249459, swing_ankle: 0.8971863545870112, hip_adduction: 1.045775340665555}
    pd_gains:
      upper_body: {kp: 36.750277542211286, kd: 1.1232769399350349}
      inter_leg: {kp: 28.120868690699492, kd: 0.2612023717784567}
      stance_knee: {kp: 39.62132688554036, kd: 1.1180132185559593}
      swing_knee: {kp: 2.6115075492447617, kd: 0.05669299301323696}
      stance_ankle: {kp: 34.333656123107275, kd: 0.42278265654869446}
      swing_ankle: {kp: 6.685633460327873, kd: 0.387774632211916}
      hip_adduction: {kp: 15.623113233453138, kd: 1.1637155476723162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09642158157154807, phi_a_st: 0.05789494902706089, dphi_b: -0.14799040095611293, dphi_k_st: 0.16847127381372118, dphi_k_sw: 0.06498755063988561, dphi_a_st: 0.027922638198443032, bias: -0.30789799307416704}
      inter_leg: {phi_t_st: 0.19735647663260472, phi_il: -0.09554242127790273, phi_k_st: 0.07295233057456779, phi_k_sw: -0.1163415117332838, phi_a_st: 0.1580179461849124, dphi_il: -0.42350224080501075, bias: 0.8091031531418915}
      stance_knee: {phi_k_st: -0.04377497760780456, dphi_k_st: 0.024508289354105144, bias: 0.04636857651909166}
      swing_knee: {phi_k_sw: 0.1632929476284595, dphi_k_sw: 0.0037798569469012283, bias: -0.18679846568439992}
      stance_ankle: {phi_b: 0.11368831817039865, phi_k_st: -0.0002152137630223698, phi_a_st: 0.15936717727619532, phi_a_sw: 0.14739799532509062, dphi_t_st: 0.04764114390745253, dphi_il: 0.09387490644471888, dphi_k_st: -0.07307921804857216, dphi_a_st: 0.015237870624009511, dphi_a_sw: 0.036039025111558404, bias: -0.4098657157093533}
      swing_ankle: {phi_a_sw: 0.04218347999228687, dphi_a_sw: 0.14110753425543743, bias: 0.04305007040561213}
      hip_adduction: {phi_a_st: 0.03293335669203982, dphi_a_st: 0.008954526422101521, phi_roll: 0.03010359795282711, phi_yaw: -0.06328858585274551, phi_add: 0.16624950875651098, dphi_roll: 0.40297164195383767, dphi_yaw: 0.06453875568064728, dphi_add: -0.012003530201860187, bias: 0.16799717444531864}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.944360433722185, inter_leg: 1.0354413445044803, stance_knee: 0.9915063178412988, swing_knee: 1.0239865336602108, stance_ankle: 1.007199896156917, swing_ankle: 0.9292203128987145, hip_adduction: 1.020091268327694}
    pd_gains:
      upper_body: {kp: 36.72509323961742, kd: 1.0966673643334497}
      inter_leg: {kp: 28.151756512117313, kd: 0.2530302621440208}
      stance_knee: {kp: 39.57508042654508, kd: 1.1338409889182617}
      swing_knee: {kp: 2.620462151017401, kd: 0.05963253708447179}
      stance_ankle: {kp: 34.33647318248663, kd: 0.4494313283111723}
      swing_ankle: {kp: 6.6258673388625295, kd: 0.41788212800828795}
      hip_adduction: {kp: 15.5725391789913, kd: 1.1082197792056436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1280141930939257, phi_a_st: 0.06753456901691775, dphi_b: -0.18696085506847304, dphi_k_st: 0.17646330848070033, dphi_k_sw: 0.07228109299940469, dphi_a_st: 0.032397349715351124, bias: -0.2535461605630952}
      inter_leg: {phi_t_st: 0.21353611456884883, phi_il: -0.053871279463953065, phi_k_st: 0.06581649524811237, phi_k_sw: -0.1333296384260558, phi_a_st: 0.1364478760250687, dphi_il: -0.4071640035978457, bias: 0.7843344678356307}
      stance_knee: {phi_k_st: -0.04466276033596928, dphi_k_st: -0.033221168469673615, bias: 0.04444112177149889}
      swing_knee: {phi_k_sw: 0.1319802484702019, dphi_k_sw: 0.028428342384940436, bias: -0.17959882646246497}
      stance_ankle: {phi_b: 0.07811061143551254, phi_k_st: -0.01799363329115817, phi_a_st: 0.17127265368766675, phi_a_sw: 0.16726803081712938, dphi_t_st: 0.06146405574673838, dphi_il: 0.09606746999173835, dphi_k_st: -0.08044516241661698, dphi_a_st: 0.037558876509352905, dphi_a_sw: 0.010621446077470268, bias: -0.41002637715767243}
      swing_ankle: {phi_a_sw: 0.07765092820055237, dphi_a_sw: 0.18426606161211834, bias: 0.02189685692129828}
      hip_adduction: {phi_a_st: 0.0480296391373548, dphi_a_st: 0.06169605142164189, phi_roll: 0.05489405093635733, phi_yaw: -0.07528074733232448, phi_add: 0.16552047591934935, dphi_roll: 0.4116648149494162, dphi_yaw: 0.05713074496011375, dphi_add: -0.011365981322067925, bias: 0.16361957245432765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0613454256345531, stance_knee: 0.9883330489831534, swing_knee: 1.0639797851251624, stance_ankle: 1.006807186826698, swing_ankle: 0.940543790915396, hip_adduction: 1.0519294962457306}
    pd_gains:
      upper_body: {kp: 36.724111310060806, kd: 1.1193079215921022}
      inter_leg: {kp: 28.130352517814497, kd: 0.2521082068204157}
      stance_knee: {kp: 39.60112818393622, kd: 1.0897126721100265}
      swing_knee: {kp: 2.6283645624248884, kd: 0.04456514689675129}
      stance_ankle: {kp: 34.308166402780174, kd: 0.4324500898807327}
      swing_ankle: {kp: 6.621894688822713, kd: 0.40273594694134635}
      hip_adduction: {kp: 15.5769437839359, kd: 1.1624521220390238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09185144184366954, phi_a_st: 0.0667018802754904, dphi_b: -0.19923522994572482, dphi_k_st: 0.15803994455569997, dphi_k_sw: 0.06455473137601755, dphi_a_st: 0.04258419643356316, bias: -0.2950860907964324}
      inter_leg: {phi_t_st: 0.18490659556859493, phi_il: -0.0774008103244694, phi_k_st: 0.03398248353036082, phi_k_sw: -0.1235778084221498, phi_a_st: 0.14939476572400734, dphi_il: -0.4239353962441057, bias: 0.821522040500639}
      stance_knee: {phi_k_st: -0.041698271963269154, dphi_k_st: -0.02347458833165081, bias: 0.05099189767392365}
      swing_knee: {phi_k_sw: 0.12581212818552157, dphi_k_sw: -0.019100201952428456, bias: -0.1723658831114565}
      stance_ankle: {phi_b: 0.0770518672199652, phi_k_st: -0.014072844817403144, phi_a_st: 0.16028717434137876, phi_a_sw: 0.16725765649040447, dphi_t_st: 0.07255648153146944, dphi_il: 0.09916658884164208, dphi_k_st: -0.0923593508403026, dphi_a_st: 0.028085978499369002, dphi_a_sw: 0.029644810711041823, bias: -0.40284178888716476}
      swing_ankle: {phi_a_sw: 0.07902666457762338, dphi_a_sw: 0.18228606895433463, bias: 0.031696122414413094}
      hip_adduction: {phi_a_st: 0.07759115434028493, dphi_a_st: 0.0031750876159597685, phi_roll: 0.052261817856851224, phi_yaw: -0.07261141148790698, phi_add: 0.15559304774085556, dphi_roll: 0.3646476276605221, dphi_yaw: 0.05696529108398263, dphi_add: -0.02155389704217273, bias: 0.15501797744247806}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9658495752718969, inter_leg: 1.0178677915106644, stance_knee: 1.0232299300651633, swing_knee: 1.0865363257951208, stance_ankle: 0.9730658178451632, swing_ankle: 0.9394753564317596, hip_adduction: 1.0383009212031387}
    pd_gains:
      upper_body: {kp: 36.77535510284433, kd: 1.1198122505220023}
      inter_leg: {kp: 28.122042486798048, kd: 0.2561363679828698}
      stance_knee: {kp: 39.62615157241045, kd: 1.0935963169348255}
      swing_knee: {kp: 2.5417394387335612, kd: 0.05435212748626121}
      stance_ankle: {kp: 34.3371957716713, kd: 0.40113945331617323}
      swing_ankle: {kp: 6.62679237260178, kd: 0.38624978221275696}
      hip_adduction: {kp: 15.629070655434726, kd: 1.1472271274113393}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08763251392542785, phi_a_st: 0.06044148837693178, dphi_b: -0.2033154327579298, dphi_k_st: 0.15586527023032598, dphi_k_sw: 0.06728075446941967, dphi_a_st: 0.042474306656030025, bias: -0.3036197005431951}
      inter_leg: {phi_t_st: 0.18019101722288122, phi_il: -0.08208836186073126, phi_k_st: 0.05102117006129853, phi_k_sw: -0.11560236065457416, phi_a_st: 0.14290020544976403, dphi_il: -0.42101499901893974, bias: 0.7804918922590498}
      stance_knee: {phi_k_st: -0.03983039256838369, dphi_k_st: 0.01724205650070556, bias: 0.028153239386005644}
      swing_knee: {phi_k_sw: 0.16132217310937924, dphi_k_sw: 0.04801339621195153, bias: -0.18215655831088623}
      stance_ankle: {phi_b: 0.11330794362918457, phi_k_st: -0.01876480674842942, phi_a_st: 0.16045247715971633, phi_a_sw: 0.1475415211606242, dphi_t_st: 0.04648672133155038, dphi_il: 0.09828411686899886, dphi_k_st: -0.09297583293952022, dphi_a_st: 0.016638409064673634, dphi_a_sw: 0.034808272696000925, bias: -0.3875381015850977}
      swing_ankle: {phi_a_sw: 0.0793726663220974, dphi_a_sw: 0.14331581810853466, bias: 0.023780444400618123}
      hip_adduction: {phi_a_st: 0.03710950465386689, dphi_a_st: 0.010976753180795832, phi_roll: 0.054404203848616904, phi_yaw: -0.07448657102485236, phi_add: 0.16199189889912075, dphi_roll: 0.40160035899584035, dphi_yaw: 0.05095027343558739, dphi_add: -0.010691218586687307, bias: 0.1665378163588546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450281293016822, inter_leg: 1.0721869212075352, stance_knee: 0.9931969501528761, swing_knee: 1.0773534342238662, stance_ankle: 0.9731785743630782, swing_ankle: 0.9342671967440231, hip_adduction: 1.0485007948933354}
    pd_gains:
      upper_body: {kp: 36.758704766402374, kd: 1.1161774530252595}
      inter_leg: {kp: 28.167081021485256, kd: 0.2497830774071117}
      stance_knee: {kp: 39.630912517548865, kd: 1.1065648092798552}
      swing_knee: {kp: 2.571483091829337, kd: 0.0454047622618004}
      stance_ankle: {kp: 34.329495780427756, kd: 0.41492501788578307}
      swing_ankle: {kp: 6.609206977394959, kd: 0.3990768336783157}
      hip_adduction: {kp: 15.582449327672297, kd: 1.1507618590642206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13649539464978244, phi_a_st: 0.020336546073993437, dphi_b: -0.18880453782527254, dphi_k_st: 0.15957780415926048, dphi_k_sw: 0.06653876448549988, dphi_a_st: -0.015848704484438883, bias: -0.2599299448264948}
      inter_leg: {phi_t_st: 0.2115785078663108, phi_il: -0.09179999464283792, phi_k_st: 0.04628007321093954, phi_k_sw: -0.13135233890760212, phi_a_st: 0.14766185019682368, dphi_il: -0.3809431699599566, bias: 0.791261209818333}
      stance_knee: {phi_k_st: -0.06244398570634363, dphi_k_st: -0.03736904589591947, bias: 0.05128535574630311}
      swing_knee: {phi_k_sw: 0.12780268227203492, dphi_k_sw: 0.06052714033854211, bias: -0.20004668441415105}
      stance_ankle: {phi_b: 0.09306657382550299, phi_k_st: -0.009366619258547804, phi_a_st: 0.16625438261539507, phi_a_sw: 0.1564697716171587, dphi_t_st: 0.07355768072452286, dphi_il: 0.09362100725299215, dphi_k_st: -0.08060533988196847, dphi_a_st: 0.03128298751171726, dphi_a_sw: 0.022721237563726987, bias: -0.4214412584790935}
      swing_ankle: {phi_a_sw: 0.07918754079651838, dphi_a_sw: 0.16928473957681972, bias: 0.03519965581752413}
      hip_adduction: {phi_a_st: 0.04086593047224203, dphi_a_st: 0.03842811154598082, phi_roll: 0.06478384732178748, phi_yaw: -0.07836259479821582, phi_add: 0.16295834622202746, dphi_roll: 0.4186964889656137, dphi_yaw: 0.06209467690680611, dphi_add: 0.0012131294713051792, bias: 0.1579865562793073}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9433882624951441, inter_leg: 1.0757588385359254, stance_knee: 1.048563465260228, swing_knee: 1.0646877533236625, stance_ankle: 1.003253549741479, swing_ankle: 0.9068089653368463, hip_adduction: 1.0392336926015457}
    pd_gains:
      upper_body: {kp: 36.78196903612355, kd: 1.1196222814193868}
      inter_leg: {kp: 28.14702880980542, kd: 0.26645244812061797}
      stance_knee: {kp: 39.62871642137326, kd: 1.079174728890218}
      swing_knee: {kp: 2.6363450287131625, kd: 0.07304424593730387}
      stance_ankle: {kp: 34.29628013297372, kd: 0.41376301250808406}
      swing_ankle: {kp: 6.613180166050839, kd: 0.3872440905017807}
      hip_adduction: {kp: 15.598891049062559, kd: 1.0792448409404864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08624668736591248, phi_a_st: 0.046022702637125636, dphi_b: -0.19557387196384296, dphi_k_st: 0.15435841534148753, dphi_k_sw: 0.06250796075587724, dphi_a_st: 0.006404870209038786, bias: -0.27276042598069555}
      inter_leg: {phi_t_st: 0.21091217589030067, phi_il: -0.03389180379475222, phi_k_st: 0.05271481874466182, phi_k_sw: -0.10165737334708079, phi_a_st: 0.15876425206710837, dphi_il: -0.43696251675993164, bias: 0.8050756877217161}
      stance_knee: {phi_k_st: -0.0417500566539193, dphi_k_st: -0.023459959238341644, bias: 0.05684742991282426}
      swing_knee: {phi_k_sw: 0.12934424634356165, dphi_k_sw: 0.03863418523627997, bias: -0.24139552646146278}
      stance_ankle: {phi_b: 0.10415220716284788, phi_k_st: 0.00519148250227924, phi_a_st: 0.18253217664477348, phi_a_sw: 0.16039019049267794, dphi_t_st: 0.044008908775748506, dphi_il: 0.09205314958882453, dphi_k_st: -0.10290745006467858, dphi_a_st: 0.03699602755406407, dphi_a_sw: 0.01674460790361713, bias: -0.4002975463533914}
      swing_ankle: {phi_a_sw: 0.046912854847198204, dphi_a_sw: 0.16220778727338855, bias: 0.029402738101514107}
      hip_adduction: {phi_a_st: 0.011387758977570722, dphi_a_st: 0.05052535240527446, phi_roll: 0.049626546479974054, phi_yaw: -0.07083466643380477, phi_add: 0.1442469979722971, dphi_roll: 0.37184854425368125, dphi_yaw: 0.06977186927540956, dphi_add: -0.02037117804638085, bias: 0.16782467264809298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9634299229016918, inter_leg: 1.0797618863554628, stance_knee: 0.9802500986297064, swing_knee: 1.0558112773997768, stance_ankle: 1.007196782621601, swing_ankle: 0.9416264110877387, hip_adduction: 1.0337797428098054}
    pd_gains:
      upper_body: {kp: 36.78873958738171, kd: 1.1108707481672202}
      inter_leg: {kp: 28.153213009850827, kd: 0.25696528964055787}
      stance_knee: {kp: 39.62892476142175, kd: 1.0978566353272627}
      swing_knee: {kp: 2.585851329302495, kd: 0.02525539646676738}
      stance_ankle: {kp: 34.29701390223449, kd: 0.41072180833289107}
      swing_ankle: {kp: 6.609105846694246, kd: 0.41439759346073995}
      hip_adduction: {kp: 15.60625264473024, kd: 1.1066351948258295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09763662793272095, phi_a_st: 0.061336824364771864, dphi_b: -0.17778703092247733, dphi_k_st: 0.1542534662879688, dphi_k_sw: 0.09238974256672303, dphi_a_st: -0.002106503200416155, bias: -0.2601779415431289}
      inter_leg: {phi_t_st: 0.21774974873178324, phi_il: -0.04781330244904487, phi_k_st: 0.031663559353595175, phi_k_sw: -0.14065490904518144, phi_a_st: 0.15834788449261694, dphi_il: -0.4131940700399214, bias: 0.7931406346657058}
      stance_knee: {phi_k_st: -0.026382731636139658, dphi_k_st: -0.06311912937111089, bias: 0.025421859526564252}
      swing_knee: {phi_k_sw: 0.12364260799910658, dphi_k_sw: 0.04617117472464014, bias: -0.1792366676382836}
      stance_ankle: {phi_b: 0.11329107501880094, phi_k_st: 0.0026977180108791695, phi_a_st: 0.17563871478653562, phi_a_sw: 0.152370425707374, dphi_t_st: 0.06420706161536527, dphi_il: 0.09864186872693662, dphi_k_st: -0.10834642376867137, dphi_a_st: 0.04354890485332898, dphi_a_sw: 0.027707431105010658, bias: -0.4150746519148107}
      swing_ankle: {phi_a_sw: 0.043253244092389426, dphi_a_sw: 0.20528015646376202, bias: 0.02018972472087203}
      hip_adduction: {phi_a_st: 0.04052676650417781, dphi_a_st: 0.04120607135297685, phi_roll: 0.0638992183640015, phi_yaw: -0.06998972143940747, phi_add: 0.1529441039638988, dphi_roll: 0.3871180618890887, dphi_yaw: 0.07023343219035029, dphi_add: -0.011734353045379349, bias: 0.15736525512851074}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9427596691727516, inter_leg: 1.026763751848504, stance_knee: 0.9905657992684085, swing_knee: 1.0275590067015743, stance_ankle: 0.9605963071099356, swing_ankle: 0.9328395075768522, hip_adduction: 1.071061256494664}
    pd_gains:
      upper_body: {kp: 36.741266358981406, kd: 1.1075701847127009}
      inter_leg: {kp: 28.156239133345803, kd: 0.25132112041807}
      stance_knee: {kp: 39.57626633150533, kd: 1.0808366564619403}
      swing_knee: {kp: 2.6456769009659866, kd: 0.048208645189507106}
      stance_ankle: {kp: 34.32755531561218, kd: 0.4552622493511882}
      swing_ankle: {kp: 6.694044474755055, kd: 0.3943519275391897}
      hip_adduction: {kp: 15.56831038720277, kd: 1.0897372243735848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09161263614415341, phi_a_st: 0.023492813366712814, dphi_b: -0.1938834938828317, dphi_k_st: 0.17466663192446163, dphi_k_sw: 0.06489055612459409, dphi_a_st: 0.014319282688938634, bias: -0.25948809031304315}
      inter_leg: {phi_t_st: 0.18877600516702558, phi_il: -0.052012585769087204, phi_k_st: 0.061387349773350426, phi_k_sw: -0.14364182036149264, phi_a_st: 0.14339349080595426, dphi_il: -0.4012586114330162, bias: 0.776180229618156}
      stance_knee: {phi_k_st: -0.06642701342098714, dphi_k_st: -0.011626548907673093, bias: 0.04360016600909867}
      swing_knee: {phi_k_sw: 0.11956088524664994, dphi_k_sw: 0.017676388231872536, bias: -0.1774466757218916}
      stance_ankle: {phi_b: 0.07488240524385259, phi_k_st: 0.017764807675934538, phi_a_st: 0.16484551302329334, phi_a_sw: 0.16627482950976238, dphi_t_st: 0.06346258676512052, dphi_il: 0.09002347129502049, dphi_k_st: -0.08092974302858089, dphi_a_st: 0.04015033716734313, dphi_a_sw: 0.01909526639699379, bias: -0.4109595032768027}
      swing_ankle: {phi_a_sw: 0.060811948155218176, dphi_a_sw: 0.17807095406865556, bias: 0.027591933361302834}
      hip_adduction: {phi_a_st: 0.0501753288582388, dphi_a_st: 0.00998947932965362, phi_roll: 0.06327324373548313, phi_yaw: -0.07570579951324967, phi_add: 0.16487604155795402, dphi_roll: 0.40977630087269107, dphi_yaw: 0.06825308779341344, dphi_add: -0.014788806104671925, bias: 0.16492550375090342}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443621501020599, inter_leg: 1.0436761813290947, stance_knee: 1.0367195754244736, swing_knee: 1.0586689391582937, stance_ankle: 0.9834305773629637, swing_ankle: 0.9093887397028076, hip_adduction: 1.035171598957578}
    pd_gains:
      upper_body: {kp: 36.79461038022694, kd: 1.1104636315632486}
      inter_leg: {kp: 28.155982738938796, kd: 0.28232898912501114}
      stance_knee: {kp: 39.619887129671014, kd: 1.0754014480169163}
      swing_knee: {kp: 2.5734043726695264, kd: 0.06374860681001493}
      stance_ankle: {kp: 34.336262502441386, kd: 0.4085218949744965}
      swing_ankle: {kp: 6.61823961284849, kd: 0.3933438206520485}
      hip_adduction: {kp: 15.661752398325067, kd: 1.1568348209526307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1144803259389861, phi_a_st: 0.06284923049295735, dphi_b: -0.17695670053889692, dphi_k_st: 0.1712686908729853, dphi_k_sw: 0.0574409039380305, dphi_a_st: 0.03253739707171376, bias: -0.27719760561175005}
      inter_leg: {phi_t_st: 0.20897940896880146, phi_il: -0.08830627811671997, phi_k_st: 0.0733597625936471, phi_k_sw: -0.10067005433433938, phi_a_st: 0.16521795503748005, dphi_il: -0.4304238132785895, bias: 0.8096329402947292}
      stance_knee: {phi_k_st: -0.05504102877892703, dphi_k_st: -0.03094286819996852, bias: 0.04461186415622155}
      swing_knee: {phi_k_sw: 0.1744027890891899, dphi_k_sw: 0.04250564440883787, bias: -0.23253322495677034}
      stance_ankle: {phi_b: 0.06668549304844876, phi_k_st: -0.030430193521037874, phi_a_st: 0.15534988667192437, phi_a_sw: 0.15815643635170057, dphi_t_st: 0.04632690189711281, dphi_il: 0.0759437369652609, dphi_k_st: -0.07999039802025468, dphi_a_st: 0.024511010193119208, dphi_a_sw: 0.034273526485195695, bias: -0.4181538303087988}
      swing_ankle: {phi_a_sw: 0.05409073363316073, dphi_a_sw: 0.19628105580990785, bias: 0.02249220807689216}
      hip_adduction: {phi_a_st: 0.036842503955398835, dphi_a_st: 0.033593129946657835, phi_roll: 0.04014384847188458, phi_yaw: -0.068642792409889, phi_add: 0.1702989563645688, dphi_roll: 0.3654547959625831, dphi_yaw: 0.08478516781824892, dphi_add: -0.03748363608856351, bias: 0.1659695622777243}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333384393367704, inter_leg: 1.0457048677666432, stance_knee: 1.0466813478755506, swing_knee: 1.0730645509651613, stance_ankle: 0.9672774539052821, swing_ankle: 0.9163228262145758, hip_adduction: 1.0324161231111872}
    pd_gains:
      upper_body: {kp: 36.768083883571215, kd: 1.1118463159862328}
      inter_leg: {kp: 28.17576976835463, kd: 0.2423359468276137}
      stance_knee: {kp: 39.6165478508196, kd: 1.0934558167638944}
      swing_knee: {kp: 2.6305137513115326, kd: 0.06610860739492852}
      stance_ankle: {kp: 34.318296853632376, kd: 0.41786992220940483}
      swing_ankle: {kp: 6.608460432669362, kd: 0.40122907844236405}
      hip_adduction: {kp: 15.65409905309602, kd: 1.1648159758241183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11302771886325638, phi_a_st: 0.05583868971846879, dphi_b: -0.14611760250602435, dphi_k_st: 0.13785719521290948, dphi_k_sw: 0.07288064751497711, dphi_a_st: 0.03130839402038245, bias: -0.2784828125507968}
      inter_leg: {phi_t_st: 0.2135509373071267, phi_il: -0.08738790542308097, phi_k_st: 0.06851590556914235, phi_k_sw: -0.08437755759299974, phi_a_st: 0.14509181843179736, dphi_il: -0.43183200647043735, bias: 0.7980459722156142}
      stance_knee: {phi_k_st: -0.03411112335812403, dphi_k_st: -0.014064943679192626, bias: 0.05731089259547477}
      swing_knee: {phi_k_sw: 0.1875882116291692, dphi_k_sw: 0.0011951455483799776, bias: -0.2364930543248555}
      stance_ankle: {phi_b: 0.09430944149911133, phi_k_st: -0.03133650597450773, phi_a_st: 0.15708911050397242, phi_a_sw: 0.16873284858868462, dphi_t_st: 0.05323793079468641, dphi_il: 0.10942808538872895, dphi_k_st: -0.12043581931773079, dphi_a_st: 0.025468654130925156, dphi_a_sw: 0.0363033451255708, bias: -0.40197317822571593}
      swing_ankle: {phi_a_sw: 0.020916907798394467, dphi_a_sw: 0.1576417876947281, bias: 0.01794176056906501}
      hip_adduction: {phi_a_st: -0.00043715713042919227, dphi_a_st: 0.03619853799509738, phi_roll: 0.03313995569926556, phi_yaw: -0.0705002834494681, phi_add: 0.1648301784409946, dphi_roll: 0.3587827519004519, dphi_yaw: 0.0863285823746086, dphi_add: -0.01846309827267462, bias: 0.15714722490803748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330344944927478, inter_leg: 1.0380128865467717, stance_knee: 0.9848118677162795, swing_knee: 1.0651023991024204, stance_ankle: 0.9603545029409516, swing_ankle: 0.9231711589754318, hip_adduction: 1.0282805877852652}
    pd_gains:
      upper_body: {kp: 36.758493172460824, kd: 1.1098681035466702}
      inter_leg: {kp: 28.165287160785706, kd: 0.24600027852479875}
      stance_knee: {kp: 39.61421683265684, kd: 1.0865713849862373}
      swing_knee: {kp: 2.580000234300911, kd: 0.04249078501957801}
      stance_ankle: {kp: 34.32780766308355, kd: 0.414281367718048}
      swing_ankle: {kp: 6.603269689138228, kd: 0.3972781247755181}
      hip_adduction: {kp: 15.652475750913348, kd: 1.1487711034281403}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10910143524314317, phi_a_st: 0.06391999629523584, dphi_b: -0.16676575080296685, dphi_k_st: 0.164577497783279, dphi_k_sw: 0.07424012597106083, dphi_a_st: 0.03565736927924064, bias: -0.27987903861888763}
      inter_leg: {phi_t_st: 0.18883533018948268, phi_il: -0.08289900848279569, phi_k_st: 0.04175175844919124, phi_k_sw: -0.09314235763188632, phi_a_st: 0.1480066878791717, dphi_il: -0.43072351878703663, bias: 0.7956691696514608}
      stance_knee: {phi_k_st: -0.056451745793721086, dphi_k_st: -0.00622076089444087, bias: 0.06452948396981494}
      swing_knee: {phi_k_sw: 0.16610101069151192, dphi_k_sw: 0.006977375575913551, bias: -0.18235681820334626}
      stance_ankle: {phi_b: 0.07843795454742315, phi_k_st: -0.009630673308642972, phi_a_st: 0.1589140234898793, phi_a_sw: 0.16543616640551664, dphi_t_st: 0.045892039452385194, dphi_il: 0.09177581330871291, dphi_k_st: -0.10669752550286435, dphi_a_st: 0.023626749550227286, dphi_a_sw: 0.024459934968510372, bias: -0.40586255308103353}
      swing_ankle: {phi_a_sw: 0.03281238184325403, dphi_a_sw: 0.20477483271556626, bias: 0.016347103828918633}
      hip_adduction: {phi_a_st: 0.03758323692911609, dphi_a_st: 0.028593166907262255, phi_roll: 0.04984897893394989, phi_yaw: -0.06130426682490833, phi_add: 0.15273506843166562, dphi_roll: 0.36472311123861534, dphi_yaw: 0.08691599284933405, dphi_add: -0.03211301761293333, bias: 0.170788674452989}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936999310365275, inter_leg: 1.0188605835986633, stance_knee: 0.9883626185640083, swing_knee: 1.0362407942730436, stance_ankle: 0.9522607688202042, swing_ankle: 0.9330556042490111, hip_adduction: 1.0281862446606977}
    pd_gains:
      upper_body: {kp: 36.776315075946535, kd: 1.0964815997738324}
      inter_leg: {kp: 28.152629512120434, kd: 0.2382258351474132}
      stance_knee: {kp: 39.571268595269906, kd: 1.125628193600482}
      swing_knee: {kp: 2.63966682575849, kd: 0.05861827485617791}
      stance_ankle: {kp: 34.30348860440179, kd: 0.45533954683659184}
      swing_ankle: {kp: 6.691230851341002, kd: 0.4176184152610704}
      hip_adduction: {kp: 15.588531573306675, kd: 1.1084205235229467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09573005969844803, phi_a_st: 0.06985914423341778, dphi_b: -0.1915563838534827, dphi_k_st: 0.1614707515779405, dphi_k_sw: 0.07013452822523254, dphi_a_st: 0.01537740652813401, bias: -0.25615249395652884}
      inter_leg: {phi_t_st: 0.21726497993602334, phi_il: -0.06293332078676124, phi_k_st: 0.06280363012427191, phi_k_sw: -0.13567326543788857, phi_a_st: 0.13584632929688184, dphi_il: -0.40198108795886855, bias: 0.7755370787258979}
      stance_knee: {phi_k_st: -0.03433516312010304, dphi_k_st: -0.03132216572331847, bias: 0.03478843308292809}
      swing_knee: {phi_k_sw: 0.11492204778281209, dphi_k_sw: 0.006703366729334078, bias: -0.17935792890072205}
      stance_ankle: {phi_b: 0.07229411491126267, phi_k_st: 0.0028572760042458577, phi_a_st: 0.16010869157480387, phi_a_sw: 0.1483768602152821, dphi_t_st: 0.059734852887685666, dphi_il: 0.09625678949810514, dphi_k_st: -0.08553804249942398, dphi_a_st: 0.036131076069730976, dphi_a_sw: 0.027049059557517227, bias: -0.4119306168567301}
      swing_ankle: {phi_a_sw: 0.07537719503988449, dphi_a_sw: 0.18475571707971755, bias: 0.021492509902989343}
      hip_adduction: {phi_a_st: 0.048599721459210814, dphi_a_st: 0.046691917873950224, phi_roll: 0.06239747350873742, phi_yaw: -0.07012086752014819, phi_add: 0.16937070429592552, dphi_roll: 0.4030157732684418, dphi_yaw: 0.06694396724354791, dphi_add: -0.013517382440158397, bias: 0.16950367320911888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9403881220955544, inter_leg: 1.0915535386851232, stance_knee: 1.0034865747859458, swing_knee: 1.069516422558333, stance_ankle: 1.0004275694011049, swing_ankle: 0.8848882895313646, hip_adduction: 1.0237586305729103}
    pd_gains:
      upper_body: {kp: 36.728622507695114, kd: 1.1378693809584581}
      inter_leg: {kp: 28.141159974846545, kd: 0.2873990522013855}
      stance_knee: {kp: 39.62845254404978, kd: 1.09599958606136}
      swing_knee: {kp: 2.643559613681656, kd: 0.04714433707011437}
      stance_ankle: {kp: 34.33555261643659, kd: 0.42452473051233625}
      swing_ankle: {kp: 6.601398999492578, kd: 0.4051406447288714}
      hip_adduction: {kp: 15.655893581117843, kd: 1.1624308504906542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1295360394848787, phi_a_st: 0.015011028416235585, dphi_b: -0.17964571344366487, dphi_k_st: 0.14442552178336535, dphi_k_sw: 0.07270090679534218, dphi_a_st: 0.04113076643170766, bias: -0.23698403077988453}
      inter_leg: {phi_t_st: 0.20821434993063456, phi_il: -0.04604897148730672, phi_k_st: 0.029982859838456322, phi_k_sw: -0.1279651698050021, phi_a_st: 0.14295320672132472, dphi_il: -0.41872681687034113, bias: 0.7832288814159556}
      stance_knee: {phi_k_st: -0.0426603662432308, dphi_k_st: -0.03565095482284387, bias: 0.04140041373964283}
      swing_knee: {phi_k_sw: 0.1818308229266892, dphi_k_sw: 0.04674816858908386, bias: -0.22757463020456897}
      stance_ankle: {phi_b: 0.09771595736015268, phi_k_st: -0.01165341074040317, phi_a_st: 0.15629805070339703, phi_a_sw: 0.15341483707539327, dphi_t_st: 0.05669698838394735, dphi_il: 0.11074412375660513, dphi_k_st: -0.07493972848897461, dphi_a_st: 0.009779254656165443, dphi_a_sw: 0.031376463372330854, bias: -0.433106375351679}
      swing_ankle: {phi_a_sw: 0.05462977426889913, dphi_a_sw: 0.1495292467889247, bias: 0.027839260532080908}
      hip_adduction: {phi_a_st: 0.02209081247035944, dphi_a_st: 0.025764217315895007, phi_roll: 0.04563969066820478, phi_yaw: -0.06507477531884073, phi_add: 0.16939805163850902, dphi_roll: 0.3687669659154948, dphi_yaw: 0.06118912493566507, dphi_add: -0.0033842887564357388, bias: 0.1681340672839327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443147449064034, inter_leg: 1.0207687173766995, stance_knee: 0.9904255979014973, swing_knee: 1.0370813998790753, stance_ankle: 0.9511808937226092, swing_ankle: 0.9343947843451735, hip_adduction: 1.0305099258084252}
    pd_gains:
      upper_body: {kp: 36.774824362195375, kd: 1.10225802020434}
      inter_leg: {kp: 28.14878819747008, kd: 0.23485361356974604}
      stance_knee: {kp: 39.57470517761856, kd: 1.127055502051566}
      swing_knee: {kp: 2.639460615036487, kd: 0.05763811437652081}
      stance_ankle: {kp: 34.300752992926874, kd: 0.45549196420038435}
      swing_ankle: {kp: 6.689325241751663, kd: 0.41477998138551514}
      hip_adduction: {kp: 15.588533824893778, kd: 1.095765810275098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09818742734239912, phi_a_st: 0.07138481862050396, dphi_b: -0.1867377813560803, dphi_k_st: 0.16396170452395753, dphi_k_sw: 0.07253045970177405, dphi_a_st: 0.019033700328974796, bias: -0.25935609671119186}
      inter_leg: {phi_t_st: 0.21229681412582982, phi_il: -0.05639132189231292, phi_k_st: 0.061989708420225574, phi_k_sw: -0.13506889869753785, phi_a_st: 0.1417516508781728, dphi_il: -0.40248439889431314, bias: 0.7793008126162677}
      stance_knee: {phi_k_st: -0.035505810076501096, dphi_k_st: -0.03281899035464481, bias: 0.03333850828742856}
      swing_knee: {phi_k_sw: 0.12208877004979597, dphi_k_sw: 0.013524113951179787, bias: -0.17506339735406656}
      stance_ankle: {phi_b: 0.07288945974811527, phi_k_st: 0.007024008402671127, phi_a_st: 0.16872601047676822, phi_a_sw: 0.150373139222684, dphi_t_st: 0.06255517124161496, dphi_il: 0.09350897127239341, dphi_k_st: -0.08459082754250831, dphi_a_st: 0.0431499205108183, dphi_a_sw: 0.029255541404085365, bias: -0.40908042670079564}
      swing_ankle: {phi_a_sw: 0.06452254262141952, dphi_a_sw: 0.17842038648425607, bias: 0.01691112781203128}
      hip_adduction: {phi_a_st: 0.04462282459131529, dphi_a_st: 0.05088055450800127, phi_roll: 0.06730559636742396, phi_yaw: -0.06877588750656105, phi_add: 0.16848091003525623, dphi_roll: 0.40547255505162155, dphi_yaw: 0.06615746776636934, dphi_add: -0.013020541475850324, bias: 0.16641614256723494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9534273346903015, inter_leg: 1.0721730534000005, stance_knee: 0.9981096418170495, swing_knee: 1.0821611066865542, stance_ankle: 0.975521727527062, swing_ankle: 0.9451999595519963, hip_adduction: 1.0425286791106485}
    pd_gains:
      upper_body: {kp: 36.78183689847262, kd: 1.1204175211993068}
      inter_leg: {kp: 28.148324805507958, kd: 0.26200818116702457}
      stance_knee: {kp: 39.61254730426197, kd: 1.083850638591397}
      swing_knee: {kp: 2.5865681514710106, kd: 0.03726409899954364}
      stance_ankle: {kp: 34.32552529302564, kd: 0.40933812593282193}
      swing_ankle: {kp: 6.6155990469943555, kd: 0.3956594099545728}
      hip_adduction: {kp: 15.577692199083362, kd: 1.157052455210437}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13146303440487006, phi_a_st: 0.0605274329500025, dphi_b: -0.1711700569812946, dphi_k_st: 0.16190420956721147, dphi_k_sw: 0.09221740860939044, dphi_a_st: -0.02070745682335072, bias: -0.29951128736687815}
      inter_leg: {phi_t_st: 0.19601379081326165, phi_il: -0.08548376872547797, phi_k_st: 0.02295330881310803, phi_k_sw: -0.12779578519688256, phi_a_st: 0.11120218842217208, dphi_il: -0.43031718514217915, bias: 0.8014959110376246}
      stance_knee: {phi_k_st: -0.036618592481456436, dphi_k_st: -0.03770474519060021, bias: 0.02963133383805913}
      swing_knee: {phi_k_sw: 0.1410723563773381, dphi_k_sw: 0.004976351104189704, bias: -0.15811001560833432}
      stance_ankle: {phi_b: 0.06597870586862577, phi_k_st: -0.007201295032049749, phi_a_st: 0.170373685772068, phi_a_sw: 0.13538984003457658, dphi_t_st: 0.0493797934472744, dphi_il: 0.098796536103202, dphi_k_st: -0.12265473147081932, dphi_a_st: 0.018618374881607478, dphi_a_sw: 0.024122361602280727, bias: -0.41265755139412336}
      swing_ankle: {phi_a_sw: 0.023577029398773597, dphi_a_sw: 0.19816652280167918, bias: 0.041771192732253784}
      hip_adduction: {phi_a_st: 0.03802448566752717, dphi_a_st: 0.0909270903755135, phi_roll: 0.06603280696023996, phi_yaw: -0.07108700243103143, phi_add: 0.1732687165519985, dphi_roll: 0.42304027222493423, dphi_yaw: 0.08348256870310607, dphi_add: -0.03437307164276316, bias: 0.1788151990525439}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9716083135967611, inter_leg: 1.0462549688609142, stance_knee: 0.9925373655851226, swing_knee: 1.0615693762862823, stance_ankle: 0.9606895202330863, swing_ankle: 0.9164464909183713, hip_adduction: 1.0404311124571919}
    pd_gains:
      upper_body: {kp: 36.75412066626988, kd: 1.1078955624227989}
      inter_leg: {kp: 28.164278768649858, kd: 0.25491225182615795}
      stance_knee: {kp: 39.64855996038282, kd: 1.0912057346654027}
      swing_knee: {kp: 2.5757783294270444, kd: 0.047008861433050185}
      stance_ankle: {kp: 34.333667404602586, kd: 0.41469854311171295}
      swing_ankle: {kp: 6.597710146893773, kd: 0.39759509959351863}
      hip_adduction: {kp: 15.651980696715578, kd: 1.1035994532592754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09920786464936147, phi_a_st: 0.07196152156190427, dphi_b: -0.16083285307733747, dphi_k_st: 0.16256525701323066, dphi_k_sw: 0.06972605118621626, dphi_a_st: 0.03208220002247478, bias: -0.251846954407913}
      inter_leg: {phi_t_st: 0.18187363980912652, phi_il: -0.08632649237436221, phi_k_st: 0.043606798849975516, phi_k_sw: -0.08203416815306812, phi_a_st: 0.1226199918197002, dphi_il: -0.4229703511696465, bias: 0.7987252156986656}
      stance_knee: {phi_k_st: -0.06233589929763305, dphi_k_st: -0.044173441686407536, bias: 0.04128972751679207}
      swing_knee: {phi_k_sw: 0.12515769663953435, dphi_k_sw: -0.0017901465133593284, bias: -0.18816874019270305}
      stance_ankle: {phi_b: 0.0889212830153913, phi_k_st: 0.0003841843814388615, phi_a_st: 0.14472068672069102, phi_a_sw: 0.15047006658726503, dphi_t_st: 0.049770833803506276, dphi_il: 0.08807792183099676, dphi_k_st: -0.11060975181630753, dphi_a_st: 0.03985315663867163, dphi_a_sw: 0.031958348253845414, bias: -0.4124896363994572}
      swing_ankle: {phi_a_sw: 0.05224733403371339, dphi_a_sw: 0.20357669077287086, bias: 0.015566651242877854}
      hip_adduction: {phi_a_st: 0.05726121350348335, dphi_a_st: 0.06223208309453255, phi_roll: 0.060989114948817744, phi_yaw: -0.058908750179589214, phi_add: 0.14978751156790848, dphi_roll: 0.36805683556763735, dphi_yaw: 0.07862026973785176, dphi_add: -0.03735237337072843, bias: 0.1549746507986102}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9709089664187263, inter_leg: 1.0743168600080326, stance_knee: 1.0190279027456273, swing_knee: 1.0698433794013815, stance_ankle: 0.9593439630128662, swing_ankle: 0.9201017511595743, hip_adduction: 1.0427554932934497}
    pd_gains:
      upper_body: {kp: 36.727414245849566, kd: 1.0852304928744594}
      inter_leg: {kp: 28.150376466047085, kd: 0.2568303864846693}
      stance_knee: {kp: 39.649193583830034, kd: 1.0784406583862005}
      swing_knee: {kp: 2.580779043069838, kd: 0.053802288371071996}
      stance_ankle: {kp: 34.328296383175235, kd: 0.4088974884156403}
      swing_ankle: {kp: 6.623900292663838, kd: 0.3758094869450232}
      hip_adduction: {kp: 15.579210677772837, kd: 1.1115224320876353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09216739090514048, phi_a_st: 0.059910870252587484, dphi_b: -0.16650092446414028, dphi_k_st: 0.1742162793680178, dphi_k_sw: 0.08206688069111687, dphi_a_st: 0.032107728770919504, bias: -0.2516852665111498}
      inter_leg: {phi_t_st: 0.20570621834058925, phi_il: -0.09667858906617649, phi_k_st: 0.03533690836965643, phi_k_sw: -0.07987168340180437, phi_a_st: 0.13505164217456686, dphi_il: -0.43419079658078547, bias: 0.7897135724959786}
      stance_knee: {phi_k_st: -0.04603807006232563, dphi_k_st: -0.02757966944359189, bias: 0.048840056802573424}
      swing_knee: {phi_k_sw: 0.1347059194914373, dphi_k_sw: 0.03544200956400728, bias: -0.2490791113779545}
      stance_ankle: {phi_b: 0.09050381361065185, phi_k_st: -0.013182674428456151, phi_a_st: 0.16930278084828532, phi_a_sw: 0.16175695905253337, dphi_t_st: 0.058987070190969756, dphi_il: 0.09487683839343082, dphi_k_st: -0.06948719442432309, dphi_a_st: 0.019200213454602242, dphi_a_sw: 0.009421504987271342, bias: -0.4192706435367276}
      swing_ankle: {phi_a_sw: 0.0749985117578756, dphi_a_sw: 0.19932002212892266, bias: 0.018750205946138673}
      hip_adduction: {phi_a_st: 0.06325117691203147, dphi_a_st: 0.011997043805899547, phi_roll: 0.0521087927067465, phi_yaw: -0.0839125368165779, phi_add: 0.1499726209188211, dphi_roll: 0.3635704033086216, dphi_yaw: 0.06167561158806508, dphi_add: -0.022703875787101625, bias: 0.1668324657984971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9759843256746782, inter_leg: 1.0686214073108082, stance_knee: 0.9887039514478131, swing_knee: 1.0755433906542968, stance_ankle: 0.9575010809310078, swing_ankle: 0.9212563144698386, hip_adduction: 1.0308116785513326}
    pd_gains:
      upper_body: {kp: 36.789728266481866, kd: 1.11345024981474}
      inter_leg: {kp: 28.148838660183145, kd: 0.2769088631372261}
      stance_knee: {kp: 39.642707579509846, kd: 1.0936216440261515}
      swing_knee: {kp: 2.6393608994109043, kd: 0.039646320243282664}
      stance_ankle: {kp: 34.29001813031782, kd: 0.41803338530803197}
      swing_ankle: {kp: 6.601985437584665, kd: 0.39028394098291946}
      hip_adduction: {kp: 15.661546609218956, kd: 1.1101418933184055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12317473469291981, phi_a_st: 0.07262028525861428, dphi_b: -0.1740894433027179, dphi_k_st: 0.14267368555316662, dphi_k_sw: 0.0658629794192782, dphi_a_st: -0.007810535757308244, bias: -0.3056765204885005}
      inter_leg: {phi_t_st: 0.18818528134277002, phi_il: -0.0665276752029177, phi_k_st: 0.04873437202341307, phi_k_sw: -0.10506536559947363, phi_a_st: 0.15092581715792613, dphi_il: -0.4186218350773462, bias: 0.7899627626673265}
      stance_knee: {phi_k_st: -0.03773886078431303, dphi_k_st: -0.02346368939214007, bias: 0.06210153542938141}
      swing_knee: {phi_k_sw: 0.12150555597851535, dphi_k_sw: 0.036631436890758796, bias: -0.23684212268523183}
      stance_ankle: {phi_b: 0.09912838458729678, phi_k_st: 0.006910039956476141, phi_a_st: 0.15447750293407397, phi_a_sw: 0.15287694819348666, dphi_t_st: 0.06557643858006544, dphi_il: 0.11074022843573401, dphi_k_st: -0.1147350966118593, dphi_a_st: 0.03347955055884512, dphi_a_sw: 0.02745450542969611, bias: -0.389176537399636}
      swing_ankle: {phi_a_sw: 0.04516623574254323, dphi_a_sw: 0.20016444110885231, bias: 0.02810339390148076}
      hip_adduction: {phi_a_st: 0.0650334396464152, dphi_a_st: 0.03582952060672561, phi_roll: 0.05748948897269288, phi_yaw: -0.06192581477869322, phi_add: 0.14422119045603, dphi_roll: 0.3972724451774982, dphi_yaw: 0.07185429996244189, dphi_add: -0.04177176444356887, bias: 0.16122549866597852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9791847202141444, inter_leg: 1.0766080817608588, stance_knee: 0.9888968255758892, swing_knee: 1.0647574056991382, stance_ankle: 1.0083914659125277, swing_ankle: 0.9420431807593908, hip_adduction: 1.034843878464822}
    pd_gains:
      upper_body: {kp: 36.774005420006205, kd: 1.106049767800075}
      inter_leg: {kp: 28.157319653573477, kd: 0.24359789387562725}
      stance_knee: {kp: 39.63608153580757, kd: 1.1081428402644844}
      swing_knee: {kp: 2.5870351560710634, kd: 0.044340939306677124}
      stance_ankle: {kp: 34.30086283424478, kd: 0.413390899640561}
      swing_ankle: {kp: 6.610454860940253, kd: 0.4128801678081363}
      hip_adduction: {kp: 15.58959767024935, kd: 1.0890126020676412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08886477764082136, phi_a_st: 0.07175355779809098, dphi_b: -0.17218014302332763, dphi_k_st: 0.14118587762065965, dphi_k_sw: 0.07005081447117775, dphi_a_st: 0.012175045988404508, bias: -0.2588929773657102}
      inter_leg: {phi_t_st: 0.21743224979311532, phi_il: -0.06879580270747365, phi_k_st: 0.04795227879120347, phi_k_sw: -0.1288911779882272, phi_a_st: 0.12356159732825965, dphi_il: -0.402774332572134, bias: 0.7803719841143253}
      stance_knee: {phi_k_st: -0.05976271146619827, dphi_k_st: -0.05250348502897537, bias: 0.022000874017331296}
      swing_knee: {phi_k_sw: 0.13901852893748876, dphi_k_sw: 0.041983675909547866, bias: -0.16780678341453062}
      stance_ankle: {phi_b: 0.08634730104156732, phi_k_st: 0.0022790860480783586, phi_a_st: 0.15236624657408987, phi_a_sw: 0.14866075057245193, dphi_t_st: 0.05279250726869745, dphi_il: 0.09073769075428516, dphi_k_st: -0.10911742808760855, dphi_a_st: 0.037088227377215066, dphi_a_sw: 0.02215234836948096, bias: -0.399330453381123}
      swing_ankle: {phi_a_sw: 0.06086773815622862, dphi_a_sw: 0.1976310978327568, bias: 0.022324009528746046}
      hip_adduction: {phi_a_st: 0.059663309493266946, dphi_a_st: 0.0669055558199187, phi_roll: 0.05372377085044262, phi_yaw: -0.059033500436854354, phi_add: 0.15041351760901053, dphi_roll: 0.37311392692617495, dphi_yaw: 0.0631983183060126, dphi_add: -0.04528005969858298, bias: 0.16304426814119574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9185086403320266, inter_leg: 1.0441716382408261, stance_knee: 0.989352819849504, swing_knee: 1.0590564018639579, stance_ankle: 1.000988520128393, swing_ankle: 0.9485758900061825, hip_adduction: 1.0253281448400524}
    pd_gains:
      upper_body: {kp: 36.72678118758664, kd: 1.0907788230118238}
      inter_leg: {kp: 28.168083169195665, kd: 0.24256010083332216}
      stance_knee: {kp: 39.657423933050474, kd: 1.0873769517972867}
      swing_knee: {kp: 2.5665627235811774, kd: 0.05811389272209201}
      stance_ankle: {kp: 34.33266869456996, kd: 0.4382012155598823}
      swing_ankle: {kp: 6.620845019035347, kd: 0.39567903283979067}
      hip_adduction: {kp: 15.654840876861766, kd: 1.107925553096069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10247632867611278, phi_a_st: 0.05989955273772535, dphi_b: -0.19587852820488158, dphi_k_st: 0.18010739808707338, dphi_k_sw: 0.07403305625129994, dphi_a_st: 0.04369214322380575, bias: -0.24660739615932586}
      inter_leg: {phi_t_st: 0.1976636513147695, phi_il: -0.060977644077824626, phi_k_st: 0.03876845981902313, phi_k_sw: -0.0792792849517691, phi_a_st: 0.15365976637986406, dphi_il: -0.41106522679728497, bias: 0.7884645199927233}
      stance_knee: {phi_k_st: -0.03834860008317678, dphi_k_st: -0.031268209974954865, bias: 0.051798040840137435}
      swing_knee: {phi_k_sw: 0.16567314790319124, dphi_k_sw: -0.0013319594827161901, bias: -0.1762843518439004}
      stance_ankle: {phi_b: 0.07473040209646974, phi_k_st: -0.010702019722590973, phi_a_st: 0.16494826732400178, phi_a_sw: 0.17425016939431456, dphi_t_st: 0.06064591752023502, dphi_il: 0.09042788254066265, dphi_k_st: -0.11578319280091512, dphi_a_st: 0.03780180437862592, dphi_a_sw: 0.0072541180453947526, bias: -0.41035527542471895}
      swing_ankle: {phi_a_sw: 0.027168426843561924, dphi_a_sw: 0.20065214348295632, bias: 0.02406083660593638}
      hip_adduction: {phi_a_st: 0.06373832365963618, dphi_a_st: 0.008920464678837881, phi_roll: 0.047057777984675545, phi_yaw: -0.0785397452909663, phi_add: 0.17263432213957383, dphi_roll: 0.36067327811589156, dphi_yaw: 0.08016586821771683, dphi_add: -0.013531882635511583, bias: 0.17323386344270952}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9403742956861239, inter_leg: 1.0712514625375873, stance_knee: 1.0154448305781316, swing_knee: 1.0640754609363823, stance_ankle: 0.9639165562382737, swing_ankle: 0.946987636717901, hip_adduction: 1.043398026020837}
    pd_gains:
      upper_body: {kp: 36.76806694137115, kd: 1.1032359660199205}
      inter_leg: {kp: 28.185889225006402, kd: 0.2630471239337767}
      stance_knee: {kp: 39.65045985364639, kd: 1.0819176210170565}
      swing_knee: {kp: 2.575756660673468, kd: 0.035836571649349246}
      stance_ankle: {kp: 34.34613952490369, kd: 0.41153229482593057}
      swing_ankle: {kp: 6.622189214481211, kd: 0.37919467832597364}
      hip_adduction: {kp: 15.581380137722926, kd: 1.1089554993634485}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1288291264194694, phi_a_st: 0.060697004516851845, dphi_b: -0.1719117027574769, dphi_k_st: 0.1321686875178671, dphi_k_sw: 0.06617595920998777, dphi_a_st: 0.03500019164215519, bias: -0.25399482096774645}
      inter_leg: {phi_t_st: 0.20848487592658935, phi_il: -0.10179662569694568, phi_k_st: 0.035082987517404296, phi_k_sw: -0.12963739890308718, phi_a_st: 0.13324126304367256, dphi_il: -0.42983057056521073, bias: 0.7989933457153485}
      stance_knee: {phi_k_st: -0.07051951367358912, dphi_k_st: -0.03134292876979789, bias: 0.050348514824332974}
      swing_knee: {phi_k_sw: 0.1608959021128795, dphi_k_sw: -0.015150002188436878, bias: -0.24930685858988283}
      stance_ankle: {phi_b: 0.09814210486591729, phi_k_st: -0.017362882486738514, phi_a_st: 0.1598635496489796, phi_a_sw: 0.1325495477389213, dphi_t_st: 0.05986597785395378, dphi_il: 0.10915666629452458, dphi_k_st: -0.09980431942809039, dphi_a_st: 0.01838224318974532, dphi_a_sw: 0.04091252943651408, bias: -0.4233714978240462}
      swing_ankle: {phi_a_sw: 0.040258705275797044, dphi_a_sw: 0.17753534091265716, bias: 0.016629864408307136}
      hip_adduction: {phi_a_st: 0.0533455865335806, dphi_a_st: 0.06680500890320241, phi_roll: 0.053384406738894434, phi_yaw: -0.06267598938947325, phi_add: 0.17990960897567926, dphi_roll: 0.35795224245140495, dphi_yaw: 0.07189316247805567, dphi_add: -0.06266561925703537, bias: 0.17532710055046072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567889847332102, inter_leg: 1.0669476973580927, stance_knee: 1.0198518341182792, swing_knee: 1.0391338663716114, stance_ankle: 0.9498237130202574, swing_ankle: 0.9135420721552499, hip_adduction: 1.053685383691939}
    pd_gains:
      upper_body: {kp: 36.7689615218582, kd: 1.1029176967822978}
      inter_leg: {kp: 28.16304831163314, kd: 0.2348377450284019}
      stance_knee: {kp: 39.58188467345661, kd: 1.1029650344241497}
      swing_knee: {kp: 2.6142182843220683, kd: 0.053532511357181296}
      stance_ankle: {kp: 34.330151768522924, kd: 0.41672918267219383}
      swing_ankle: {kp: 6.621550613856584, kd: 0.4268736138580373}
      hip_adduction: {kp: 15.585527268359792, kd: 1.1565549031561593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0939895331827416, phi_a_st: 0.06890139436937485, dphi_b: -0.1538356021332947, dphi_k_st: 0.17614116211006434, dphi_k_sw: 0.0548193306952727, dphi_a_st: 0.029982036823058708, bias: -0.3058870998272981}
      inter_leg: {phi_t_st: 0.17789348019509915, phi_il: -0.10673455854305855, phi_k_st: 0.030109686084974035, phi_k_sw: -0.13516187241173838, phi_a_st: 0.10622285279937412, dphi_il: -0.4227660191225469, bias: 0.8116828302533655}
      stance_knee: {phi_k_st: -0.03511248443676269, dphi_k_st: -0.023043620623872794, bias: 0.028201369267924353}
      swing_knee: {phi_k_sw: 0.13597503083116658, dphi_k_sw: 0.0155635848286539, bias: -0.1494284906281427}
      stance_ankle: {phi_b: 0.06714003087365811, phi_k_st: -0.023786617640449915, phi_a_st: 0.1482565612664594, phi_a_sw: 0.1387208815356354, dphi_t_st: 0.05785316798294801, dphi_il: 0.08859486929916446, dphi_k_st: -0.11517034850230858, dphi_a_st: 0.004529684276438374, dphi_a_sw: 0.041203932083608355, bias: -0.40769171736972737}
      swing_ankle: {phi_a_sw: 0.04452515143823995, dphi_a_sw: 0.18260263891738238, bias: 0.044108364606227635}
      hip_adduction: {phi_a_st: 0.027004729622299557, dphi_a_st: 0.08203905034330025, phi_roll: 0.04508241836608119, phi_yaw: -0.07414434387057668, phi_add: 0.1627905180819039, dphi_roll: 0.3468566070005822, dphi_yaw: 0.06757299212809127, dphi_add: -0.03585247914788411, bias: 0.16638976268709588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0163045356325968, stance_knee: 0.9872835862308685, swing_knee: 1.0833426094542897, stance_ankle: 0.9954435461105786, swing_ankle: 0.9530831315732571, hip_adduction: 1.0205336434927443}
    pd_gains:
      upper_body: {kp: 36.739782549710995, kd: 1.0893431831660185}
      inter_leg: {kp: 28.139989391223445, kd: 0.2521082068204157}
      stance_knee: {kp: 39.64410422596639, kd: 1.0897126721100265}
      swing_knee: {kp: 2.6283645624248884, kd: 0.04465984740337538}
      stance_ankle: {kp: 34.34885406460493, kd: 0.4257724154664711}
      swing_ankle: {kp: 6.621894688822713, kd: 0.40273594694134635}
      hip_adduction: {kp: 15.579770782083262, kd: 1.0993291864381611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13068310002127248, phi_a_st: 0.024278469474660128, dphi_b: -0.18445132065436715, dphi_k_st: 0.17773805651228455, dphi_k_sw: 0.06455473137601755, dphi_a_st: 0.03381408959684368, bias: -0.24833471536390786}
      inter_leg: {phi_t_st: 0.2278554850154398, phi_il: -0.06523216104369982, phi_k_st: 0.02889031958528847, phi_k_sw: -0.12277627263844973, phi_a_st: 0.14939476572400734, dphi_il: -0.4239353962441057, bias: 0.79254455201938}
      stance_knee: {phi_k_st: -0.041978776089660025, dphi_k_st: -0.02347458833165081, bias: 0.043885660399950774}
      swing_knee: {phi_k_sw: 0.15626124739812988, dphi_k_sw: 0.03562271274700749, bias: -0.1723658831114565}
      stance_ankle: {phi_b: 0.10221656703806552, phi_k_st: -0.014072844817403144, phi_a_st: 0.16028717434137876, phi_a_sw: 0.16725765649040447, dphi_t_st: 0.05786707220918326, dphi_il: 0.09916658884164208, dphi_k_st: -0.07545918638315156, dphi_a_st: 0.0289889852608988, dphi_a_sw: 0.029644810711041823, bias: -0.424873643644197}
      swing_ankle: {phi_a_sw: 0.07902666457762338, dphi_a_sw: 0.17674987873703712, bias: 0.04028816794430756}
      hip_adduction: {phi_a_st: 0.0009478440840391981, dphi_a_st: 0.010677079981781875, phi_roll: 0.06445352254849396, phi_yaw: -0.0781856912890167, phi_add: 0.15559304774085556, dphi_roll: 0.3646476276605221, dphi_yaw: 0.07106974741813678, dphi_add: -0.02542397916525766, bias: 0.16606507240540025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450716148099538, inter_leg: 1.0616590703066089, stance_knee: 0.9989040294687235, swing_knee: 1.0755739370683572, stance_ankle: 0.9717888808610706, swing_ankle: 0.932330706713732, hip_adduction: 1.0325403678045986}
    pd_gains:
      upper_body: {kp: 36.754849523385275, kd: 1.07403976670401}
      inter_leg: {kp: 28.163351859053318, kd: 0.253305874125494}
      stance_knee: {kp: 39.62281269568293, kd: 1.1024275190581097}
      swing_knee: {kp: 2.5745440424874473, kd: 0.052131780992800164}
      stance_ankle: {kp: 34.34114007330603, kd: 0.3918724437553061}
      swing_ankle: {kp: 6.628568476132284, kd: 0.39018144406328775}
      hip_adduction: {kp: 15.567569586271766, kd: 1.1483009191848959}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12293850016282348, phi_a_st: 0.0692648731755269, dphi_b: -0.15686856523429132, dphi_k_st: 0.13740225747867202, dphi_k_sw: 0.0870034337528215, dphi_a_st: -0.01406775286805477, bias: -0.25242409489315765}
      inter_leg: {phi_t_st: 0.227106082159522, phi_il: -0.07801756210641213, phi_k_st: 0.0561711214471842, phi_k_sw: -0.12635022826884362, phi_a_st: 0.12378746299874173, dphi_il: -0.4242199519224512, bias: 0.8087453033544141}
      stance_knee: {phi_k_st: -0.0502743490254451, dphi_k_st: -0.0326547990050161, bias: 0.03965645038598063}
      swing_knee: {phi_k_sw: 0.12663277876473075, dphi_k_sw: 0.0670562805005139, bias: -0.1867971953203445}
      stance_ankle: {phi_b: 0.0941782055767732, phi_k_st: 0.01249344096428678, phi_a_st: 0.17247808614871, phi_a_sw: 0.15837144068017783, dphi_t_st: 0.05216538181618663, dphi_il: 0.09467514035397533, dphi_k_st: -0.08641994249781682, dphi_a_st: 0.024000880949500848, dphi_a_sw: 0.03728937955968256, bias: -0.41122145808242255}
      swing_ankle: {phi_a_sw: 0.03091136850697481, dphi_a_sw: 0.18136210162451047, bias: 0.03327349864615816}
      hip_adduction: {phi_a_st: 0.037168250791363225, dphi_a_st: 0.04793669259452651, phi_roll: 0.06756029877527364, phi_yaw: -0.06954530758606674, phi_add: 0.16015031838141966, dphi_roll: 0.4161075091604024, dphi_yaw: 0.06643912451108078, dphi_add: 0.0017755698689447305, bias: 0.18460089026812287}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9383752462414068, inter_leg: 1.0352840235638114, stance_knee: 0.9883940108828569, swing_knee: 1.0639043897729268, stance_ankle: 0.9914783261549002, swing_ankle: 0.9412342771115229, hip_adduction: 1.0146611502061473}
    pd_gains:
      upper_body: {kp: 36.72741420098112, kd: 1.0834371850448123}
      inter_leg: {kp: 28.157740228306203, kd: 0.25952992623943827}
      stance_knee: {kp: 39.64145963820179, kd: 1.088219404073837}
      swing_knee: {kp: 2.624875688072425, kd: 0.045687960537369066}
      stance_ankle: {kp: 34.35032882275155, kd: 0.42121136244027435}
      swing_ankle: {kp: 6.624140972108722, kd: 0.404547901376387}
      hip_adduction: {kp: 15.582076374474742, kd: 1.1079486860874421}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12594767603411128, phi_a_st: 0.024967656707162143, dphi_b: -0.18772922030821734, dphi_k_st: 0.17694065072904416, dphi_k_sw: 0.051822198277728444, dphi_a_st: 0.03543257705007946, bias: -0.2486934996251083}
      inter_leg: {phi_t_st: 0.20142652582803844, phi_il: -0.06016167250837316, phi_k_st: 0.028789128059540283, phi_k_sw: -0.13223052153288806, phi_a_st: 0.14713433555099648, dphi_il: -0.4114290392856223, bias: 0.7817917255300548}
      stance_knee: {phi_k_st: -0.04290593482218777, dphi_k_st: -0.021384177293171956, bias: 0.04855521626056595}
      swing_knee: {phi_k_sw: 0.1349340984189384, dphi_k_sw: 0.03556120450750822, bias: -0.190478018537415}
      stance_ankle: {phi_b: 0.08439097523140261, phi_k_st: -0.009443889824295002, phi_a_st: 0.1756348897453728, phi_a_sw: 0.17250102280710689, dphi_t_st: 0.050883511325516585, dphi_il: 0.09621752431609419, dphi_k_st: -0.07029895241601503, dphi_a_st: 0.02581730586517205, dphi_a_sw: 0.010083373054041344, bias: -0.4286428534086467}
      swing_ankle: {phi_a_sw: 0.08314362693568687, dphi_a_sw: 0.19740964043309903, bias: 0.022687084766600887}
      hip_adduction: {phi_a_st: 0.07085461876039402, dphi_a_st: 0.008453228614841778, phi_roll: 0.0649283877182516, phi_yaw: -0.07785010464863165, phi_add: 0.15221507367758236, dphi_roll: 0.36217102577103727, dphi_yaw: 0.056312275669328435, dphi_add: -0.015697872827728845, bias: 0.1602402645018975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369837617663824, inter_leg: 1.0306280586914478, stance_knee: 0.991405923181486, swing_knee: 1.0691859102293428, stance_ankle: 1.0080358717821574, swing_ankle: 0.9470320368683087, hip_adduction: 1.017536668155141}
    pd_gains:
      upper_body: {kp: 36.72802512324343, kd: 1.0864514681711188}
      inter_leg: {kp: 28.14246259329013, kd: 0.2557602473934178}
      stance_knee: {kp: 39.64119344215069, kd: 1.0894984845247133}
      swing_knee: {kp: 2.629362889759248, kd: 0.042186017347694914}
      stance_ankle: {kp: 34.359289686328694, kd: 0.42510080232986647}
      swing_ankle: {kp: 6.622381188457638, kd: 0.40093793496779945}
      hip_adduction: {kp: 15.56889502607925, kd: 1.1119962027136463}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12066177166624716, phi_a_st: 0.009891790850410885, dphi_b: -0.19424247268025546, dphi_k_st: 0.18465228222723543, dphi_k_sw: 0.06029969572127663, dphi_a_st: 0.04913378620879771, bias: -0.250927297960792}
      inter_leg: {phi_t_st: 0.2098919436536578, phi_il: -0.05951196719328401, phi_k_st: 0.025039892250692503, phi_k_sw: -0.11361217960209664, phi_a_st: 0.14732261638953062, dphi_il: -0.43531611174364077, bias: 0.7915649270571725}
      stance_knee: {phi_k_st: -0.041751765216578786, dphi_k_st: -0.025887636618132377, bias: 0.036693225537114925}
      swing_knee: {phi_k_sw: 0.13169110299172263, dphi_k_sw: 0.02953919346949296, bias: -0.1613352634184293}
      stance_ankle: {phi_b: 0.07767666224145818, phi_k_st: -0.009775960044937491, phi_a_st: 0.1657439428706461, phi_a_sw: 0.16892840070781473, dphi_t_st: 0.07682376864141899, dphi_il: 0.10055753447436788, dphi_k_st: -0.06973016283122556, dphi_a_st: 0.029350007759138364, dphi_a_sw: 0.02737182378384431, bias: -0.424073920152894}
      swing_ankle: {phi_a_sw: 0.0774953276163829, dphi_a_sw: 0.1804723561601103, bias: 0.03204692199121709}
      hip_adduction: {phi_a_st: 0.059592338928886296, dphi_a_st: 0.006513997193806179, phi_roll: 0.05489359296396591, phi_yaw: -0.08020103379818756, phi_add: 0.15428466733677274, dphi_roll: 0.3604701723398806, dphi_yaw: 0.06431089658830988, dphi_add: -0.014626823829208251, bias: 0.17326769081434545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462720779026258, inter_leg: 1.0550227215243342, stance_knee: 0.991471702091624, swing_knee: 1.0685710991511128, stance_ankle: 0.9672638207985174, swing_ankle: 0.9360695412434358, hip_adduction: 1.043976803033274}
    pd_gains:
      upper_body: {kp: 36.76590970850772, kd: 1.135905484251369}
      inter_leg: {kp: 28.172948316816456, kd: 0.2635397922055174}
      stance_knee: {kp: 39.637655668875524, kd: 1.1144033233723047}
      swing_knee: {kp: 2.5848919790153913, kd: 0.03298199356398402}
      stance_ankle: {kp: 34.327896900666246, kd: 0.4232255084929027}
      swing_ankle: {kp: 6.610116730361628, kd: 0.39116826184164005}
      hip_adduction: {kp: 15.58174281767712, kd: 1.1697393982327484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13140746274212717, phi_a_st: 0.021453209585422538, dphi_b: -0.18550570671121416, dphi_k_st: 0.17156310557496426, dphi_k_sw: 0.07098252995103335, dphi_a_st: -0.015835928202344446, bias: -0.2616767712992989}
      inter_leg: {phi_t_st: 0.1927812799580992, phi_il: -0.07504225226211454, phi_k_st: 0.06092354575082559, phi_k_sw: -0.11807141323319487, phi_a_st: 0.13481705826276166, dphi_il: -0.439181860287518, bias: 0.772766959186628}
      stance_knee: {phi_k_st: -0.0601323960291412, dphi_k_st: -0.036448050905500275, bias: 0.05086310700637183}
      swing_knee: {phi_k_sw: 0.12851423360157116, dphi_k_sw: 0.040360824291983385, bias: -0.17756465367120983}
      stance_ankle: {phi_b: 0.10073626891923176, phi_k_st: 0.006799888601290518, phi_a_st: 0.1785995198404592, phi_a_sw: 0.1611593816198658, dphi_t_st: 0.08471340568052563, dphi_il: 0.10261576456759577, dphi_k_st: -0.08269847416381959, dphi_a_st: 0.02058708477823148, dphi_a_sw: 0.030251492298282112, bias: -0.4060993862095799}
      swing_ankle: {phi_a_sw: 0.03130602051403007, dphi_a_sw: 0.17216694266589894, bias: 0.031523878600481114}
      hip_adduction: {phi_a_st: 0.05503233582952283, dphi_a_st: 0.03782676461555761, phi_roll: 0.06543033312531628, phi_yaw: -0.07776226748301965, phi_add: 0.14592182344567053, dphi_roll: 0.40729419469048705, dphi_yaw: 0.06130567322792965, dphi_add: 0.010844535544657228, bias: 0.1585251717004483}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9791847202141444, inter_leg: 1.0754318171784967, stance_knee: 0.991561857913611, swing_knee: 1.0534506635235579, stance_ankle: 0.9991435318318855, swing_ankle: 0.9380996296920777, hip_adduction: 1.034843878464822}
    pd_gains:
      upper_body: {kp: 36.78924330160088, kd: 1.0852304928744594}
      inter_leg: {kp: 28.152461590499207, kd: 0.2568303864846693}
      stance_knee: {kp: 39.63608153580757, kd: 1.1081428402644844}
      swing_knee: {kp: 2.5779375258071817, kd: 0.03190211587193072}
      stance_ankle: {kp: 34.29743390472844, kd: 0.431629947251145}
      swing_ankle: {kp: 6.610454860940253, kd: 0.4128801678081363}
      hip_adduction: {kp: 15.579210677772837, kd: 1.0890126020676412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13020299508834315, phi_a_st: 0.053712085504154246, dphi_b: -0.19175655322193105, dphi_k_st: 0.1742162793680178, dphi_k_sw: 0.051000440062027676, dphi_a_st: 0.040340144615059075, bias: -0.27330993778377427}
      inter_leg: {phi_t_st: 0.21743224979311532, phi_il: -0.06155007131297415, phi_k_st: 0.027215660582388168, phi_k_sw: -0.13304698713235008, phi_a_st: 0.1541877362641306, dphi_il: -0.402774332572134, bias: 0.7897135724959786}
      stance_knee: {phi_k_st: -0.05976271146619827, dphi_k_st: -0.05250348502897537, bias: 0.048840056802573424}
      swing_knee: {phi_k_sw: 0.1347059194914373, dphi_k_sw: 0.03544200956400728, bias: -0.16780678341453062}
      stance_ankle: {phi_b: 0.08476407107189206, phi_k_st: -0.009311803976987403, phi_a_st: 0.16930278084828532, phi_a_sw: 0.16619848641457516, dphi_t_st: 0.058987070190969756, dphi_il: 0.09487683839343082, dphi_k_st: -0.10911742808760855, dphi_a_st: 0.03966731637581482, dphi_a_sw: 0.02215234836948096, bias: -0.4210177250266458}
      swing_ankle: {phi_a_sw: 0.06086773815622862, dphi_a_sw: 0.1775289528034171, bias: 0.022324009528746046}
      hip_adduction: {phi_a_st: 0.06325117691203147, dphi_a_st: 0.05126163394039635, phi_roll: 0.059225001206168755, phi_yaw: -0.06677608542993758, phi_add: 0.16684622374251418, dphi_roll: 0.37311392692617495, dphi_yaw: 0.0631983183060126, dphi_add: -0.006510996479796063, bias: 0.1668324657984971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546421458513428, inter_leg: 1.0613454256345531, stance_knee: 0.989945274413647, swing_knee: 1.0363948281124946, stance_ankle: 0.9766086736396159, swing_ankle: 0.925460861066139, hip_adduction: 1.0519294962457306}
    pd_gains:
      upper_body: {kp: 36.746524780233415, kd: 1.1193079215921022}
      inter_leg: {kp: 28.150714435223936, kd: 0.24589652279565682}
      stance_knee: {kp: 39.64511594568322, kd: 1.091128684299738}
      swing_knee: {kp: 2.5778995249447947, kd: 0.04534966902819354}
      stance_ankle: {kp: 34.308166402780174, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.680892812961031, kd: 0.39515015750742966}
      hip_adduction: {kp: 15.5776264302177, kd: 1.1624521220390238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12838629320646264, phi_a_st: 0.021925464669517118, dphi_b: -0.19923522994572482, dphi_k_st: 0.1744213613432081, dphi_k_sw: 0.08441282380380498, dphi_a_st: 0.040089143508518645, bias: -0.2950860907964324}
      inter_leg: {phi_t_st: 0.18490659556859493, phi_il: -0.058469165710731075, phi_k_st: 0.03398248353036082, phi_k_sw: -0.12368870255936759, phi_a_st: 0.1240269273897071, dphi_il: -0.36633966600541734, bias: 0.821522040500639}
      stance_knee: {phi_k_st: -0.046296347494294385, dphi_k_st: 0.0080828932319316, bias: 0.046918829420814184}
      swing_knee: {phi_k_sw: 0.13184993365082845, dphi_k_sw: -0.019100201952428456, bias: -0.17552500324906695}
      stance_ankle: {phi_b: 0.09663015179302797, phi_k_st: 0.01135448356558683, phi_a_st: 0.17368519248122932, phi_a_sw: 0.16461235553050477, dphi_t_st: 0.06025870421231293, dphi_il: 0.08849496478742701, dphi_k_st: -0.0923593508403026, dphi_a_st: 0.032780336383866876, dphi_a_sw: 0.0206577174545442, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.025211736742016252, dphi_a_sw: 0.15951576375553514, bias: 0.02923532644620893}
      hip_adduction: {phi_a_st: 0.07759115434028493, dphi_a_st: 0.043774776096727905, phi_roll: 0.05050502624752341, phi_yaw: -0.0729127626386382, phi_add: 0.16356997418637123, dphi_roll: 0.41784421914844666, dphi_yaw: 0.06176390889941548, dphi_add: -0.0036041802079429404, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445768113239255, inter_leg: 1.0686743241926921, stance_knee: 1.0385480637704725, swing_knee: 1.0700662673200103, stance_ankle: 0.9978027696575852, swing_ankle: 0.8979430897054023, hip_adduction: 1.0222144370329043}
    pd_gains:
      upper_body: {kp: 36.750277542211286, kd: 1.1232769399350349}
      inter_leg: {kp: 28.165533208444895, kd: 0.261202695688128}
      stance_knee: {kp: 39.62171351624648, kd: 1.0905614768879475}
      swing_knee: {kp: 2.6236588482737506, kd: 0.05669299301323696}
      stance_ankle: {kp: 34.34621499586439, kd: 0.42278265654869446}
      swing_ankle: {kp: 6.685633460327873, kd: 0.387774632211916}
      hip_adduction: {kp: 15.574347799954271, kd: 1.1518841532539443}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13317737933855062, phi_a_st: 0.05789494902706089, dphi_b: -0.14799040095611293, dphi_k_st: 0.16847127381372118, dphi_k_sw: 0.07277769066794348, dphi_a_st: 0.027922638198443032, bias: -0.29052509286842737}
      inter_leg: {phi_t_st: 0.21748906214631353, phi_il: -0.09554242127790273, phi_k_st: 0.023801807345001064, phi_k_sw: -0.1163415117332838, phi_a_st: 0.12491763850913366, dphi_il: -0.3942526561495336, bias: 0.8091031531418915}
      stance_knee: {phi_k_st: -0.0483760797044678, dphi_k_st: -0.03178801307057626, bias: 0.050960092201917766}
      swing_knee: {phi_k_sw: 0.11709668230027553, dphi_k_sw: 0.021410810514518475, bias: -0.200393935577055}
      stance_ankle: {phi_b: 0.1064855892802608, phi_k_st: -0.003990659910336592, phi_a_st: 0.143640880604315, phi_a_sw: 0.14875015249726706, dphi_t_st: 0.05515279773900043, dphi_il: 0.094553973987244, dphi_k_st: -0.08898774532962682, dphi_a_st: 0.015237870624009511, dphi_a_sw: 0.025159154272386103, bias: -0.40373399950386024}
      swing_ankle: {phi_a_sw: 0.04218347999228687, dphi_a_sw: 0.13621365886244738, bias: 0.025067265675950107}
      hip_adduction: {phi_a_st: 0.03429489933498626, dphi_a_st: 0.0579456710761351, phi_roll: 0.04547134284124916, phi_yaw: -0.08599441264878456, phi_add: 0.16058963257444106, dphi_roll: 0.34126429721086715, dphi_yaw: 0.051708976327127204, dphi_add: -0.010995353558613844, bias: 0.18540454946695226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9367342329183769, inter_leg: 1.0724390212290187, stance_knee: 0.9964505288042695, swing_knee: 1.0740939582567743, stance_ankle: 1.0020745908040805, swing_ankle: 0.937621629888917, hip_adduction: 1.021516352666301}
    pd_gains:
      upper_body: {kp: 36.7194461356233, kd: 1.079194179172447}
      inter_leg: {kp: 28.156147160542954, kd: 0.2607213854269162}
      stance_knee: {kp: 39.61346317056777, kd: 1.0951240340885573}
      swing_knee: {kp: 2.584061632140227, kd: 0.03637593286288659}
      stance_ankle: {kp: 34.31929852209759, kd: 0.4142394802751728}
      swing_ankle: {kp: 6.623798881266788, kd: 0.38853599751475754}
      hip_adduction: {kp: 15.57962641925714, kd: 1.1619077572651049}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12907349317198225, phi_a_st: 0.024699779304147334, dphi_b: -0.1675689889811969, dphi_k_st: 0.17394538632055265, dphi_k_sw: 0.0475421790129802, dphi_a_st: 0.041679971871687885, bias: -0.25140373505718033}
      inter_leg: {phi_t_st: 0.18584134478295813, phi_il: -0.051766142684077504, phi_k_st: 0.02188632196762159, phi_k_sw: -0.12238664429232718, phi_a_st: 0.14910033328760364, dphi_il: -0.4254168223950403, bias: 0.7930274444784761}
      stance_knee: {phi_k_st: -0.0396562904988574, dphi_k_st: -0.014861311893043062, bias: 0.019386540608833304}
      swing_knee: {phi_k_sw: 0.13947677187743532, dphi_k_sw: 0.0390315581163107, bias: -0.19008949335536401}
      stance_ankle: {phi_b: 0.062169500993621174, phi_k_st: -0.02088177483949577, phi_a_st: 0.17246357825996647, phi_a_sw: 0.170401604244502, dphi_t_st: 0.06645092902086554, dphi_il: 0.09483397393803489, dphi_k_st: -0.06934942504720451, dphi_a_st: 0.042216671044045896, dphi_a_sw: 0.02488246117171361, bias: -0.42093889778666127}
      swing_ankle: {phi_a_sw: 0.017340456561343174, dphi_a_sw: 0.18319059657241157, bias: 0.0434845916314603}
      hip_adduction: {phi_a_st: 0.05268994105102424, dphi_a_st: 0.004977933164418497, phi_roll: 0.037415225968095135, phi_yaw: -0.07875723931587808, phi_add: 0.162593722821542, dphi_roll: 0.3719435568465992, dphi_yaw: 0.07490953456937144, dphi_add: -0.04086029350699774, bias: 0.16437005461068127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395456487993984, inter_leg: 1.0483926163752, stance_knee: 0.9915090112052642, swing_knee: 1.069336172294874, stance_ankle: 1.0082003948284501, swing_ankle: 0.9391074883430773, hip_adduction: 1.0245131807238201}
    pd_gains:
      upper_body: {kp: 36.72214050995562, kd: 1.088164209704498}
      inter_leg: {kp: 28.14345221923511, kd: 0.2506736490429901}
      stance_knee: {kp: 39.6410568011806, kd: 1.0797674768070842}
      swing_knee: {kp: 2.6314988663839074, kd: 0.03441637563719938}
      stance_ankle: {kp: 34.35928441137154, kd: 0.4301308793585009}
      swing_ankle: {kp: 6.626227725022848, kd: 0.40508078332022035}
      hip_adduction: {kp: 15.573714105262352, kd: 1.1147473486270387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12225234809689585, phi_a_st: 0.024032041476491527, dphi_b: -0.19306045058585078, dphi_k_st: 0.1792843543501998, dphi_k_sw: 0.06335333344159812, dphi_a_st: 0.04154797399797418, bias: -0.24267731805462892}
      inter_leg: {phi_t_st: 0.20216170431359626, phi_il: -0.06779779740975946, phi_k_st: 0.026588025000955105, phi_k_sw: -0.12531363133936352, phi_a_st: 0.15181696430848876, dphi_il: -0.4096561687996492, bias: 0.7971533168963255}
      stance_knee: {phi_k_st: -0.04151855997275433, dphi_k_st: -0.01928363655960421, bias: 0.04759106399045855}
      swing_knee: {phi_k_sw: 0.12789411862938765, dphi_k_sw: 0.024085699499500506, bias: -0.1779216907253933}
      stance_ankle: {phi_b: 0.08353756642704832, phi_k_st: -0.019417490392163804, phi_a_st: 0.1673752614923056, phi_a_sw: 0.1711604384694477, dphi_t_st: 0.0652888614378228, dphi_il: 0.10849979360861911, dphi_k_st: -0.07564396243734846, dphi_a_st: 0.03205296474405235, dphi_a_sw: 0.025889664335567473, bias: -0.4151541659922656}
      swing_ankle: {phi_a_sw: 0.0783978472111614, dphi_a_sw: 0.19362228001695242, bias: 0.031684471271166956}
      hip_adduction: {phi_a_st: 0.07227166215387482, dphi_a_st: -0.0011696090282259687, phi_roll: 0.06331408660125111, phi_yaw: -0.07908909867123168, phi_add: 0.1491813823105767, dphi_roll: 0.3611120324524462, dphi_yaw: 0.05739013530566235, dphi_add: -0.019471270779775847, bias: 0.16983898584165563}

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
      upper_body: {kp: 36.774005420006205, kd: 1.1094542501864078}
      inter_leg: {kp: 28.157319653573477, kd: 0.25667920655427684}
      stance_knee: {kp: 39.630894857102774, kd: 1.090714612115717}
      swing_knee: {kp: 2.5870351560710634, kd: 0.044340939306677124}
      stance_ankle: {kp: 34.30086283424478, kd: 0.413390899640561}
      swing_ankle: {kp: 6.6007152717109765, kd: 0.41674916762307895}
      hip_adduction: {kp: 15.651456861460376, kd: 1.107845688587192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08633900322002319, phi_a_st: 0.06055573277615245, dphi_b: -0.1479711432915641, dphi_k_st: 0.14605921343235292, dphi_k_sw: 0.08344423042087497, dphi_a_st: 0.017444643202382985, bias: -0.2588929773657102}
      inter_leg: {phi_t_st: 0.21364047571139289, phi_il: -0.06879580270747365, phi_k_st: 0.053143459604189515, phi_k_sw: -0.1213662694586772, phi_a_st: 0.1569423453303064, dphi_il: -0.3969145938093369, bias: 0.7757377721335988}
      stance_knee: {phi_k_st: -0.05432644926459653, dphi_k_st: -0.03664230070473118, bias: 0.041699837661284336}
      swing_knee: {phi_k_sw: 0.12584100249341862, dphi_k_sw: -0.012499975506007795, bias: -0.23430839710523}
      stance_ankle: {phi_b: 0.09455840331023066, phi_k_st: -0.02047538300325843, phi_a_st: 0.15293317228730874, phi_a_sw: 0.14977258142971894, dphi_t_st: 0.03829201145986363, dphi_il: 0.09073769075428516, dphi_k_st: -0.11104633725432937, dphi_a_st: 0.037088227377215066, dphi_a_sw: 0.02101895215394295, bias: -0.399330453381123}
      swing_ankle: {phi_a_sw: 0.016895871146982745, dphi_a_sw: 0.16596408832726592, bias: 0.008122563011579775}
      hip_adduction: {phi_a_st: 0.02014040184523201, dphi_a_st: 0.06101639534215852, phi_roll: 0.05245526139007188, phi_yaw: -0.059033500436854354, phi_add: 0.15630546067813528, dphi_roll: 0.36114506703769916, dphi_yaw: 0.09240149053760835, dphi_add: -0.002519350950107216, bias: 0.16304426814119574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9453715424923812, inter_leg: 1.0325307370361005, stance_knee: 0.9913490631694212, swing_knee: 1.0587702588711116, stance_ankle: 0.9604295813311103, swing_ankle: 0.9210241152450531, hip_adduction: 1.0375309893291782}
    pd_gains:
      upper_body: {kp: 36.75350545471755, kd: 1.111776288635317}
      inter_leg: {kp: 28.16729996450122, kd: 0.24927762262425884}
      stance_knee: {kp: 39.610353780107324, kd: 1.0861880038580614}
      swing_knee: {kp: 2.5717713151749746, kd: 0.0578836397779757}
      stance_ankle: {kp: 34.33404868627253, kd: 0.42071544012087525}
      swing_ankle: {kp: 6.610345288778716, kd: 0.3887543761077711}
      hip_adduction: {kp: 15.651165817984797, kd: 1.1614587607542008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11221642793096005, phi_a_st: 0.057484638572569295, dphi_b: -0.16066161812630952, dphi_k_st: 0.16309654505583396, dphi_k_sw: 0.07617611519693658, dphi_a_st: 0.0259825642131898, bias: -0.2859126134716693}
      inter_leg: {phi_t_st: 0.19268245644283305, phi_il: -0.08093759820250787, phi_k_st: 0.04650813550859708, phi_k_sw: -0.0925720876962012, phi_a_st: 0.16143407776572988, dphi_il: -0.43462183150988215, bias: 0.8041086053954096}
      stance_knee: {phi_k_st: -0.05888728771144715, dphi_k_st: -0.012927829575454915, bias: 0.07078943735959932}
      swing_knee: {phi_k_sw: 0.1714124127136855, dphi_k_sw: 0.020266815923956863, bias: -0.17685788727320012}
      stance_ankle: {phi_b: 0.07384648058148033, phi_k_st: -0.017256499634591676, phi_a_st: 0.14930987902800288, phi_a_sw: 0.17229640076639552, dphi_t_st: 0.050657286738971706, dphi_il: 0.10414234241840539, dphi_k_st: -0.11093624909045365, dphi_a_st: 0.023886202044191347, dphi_a_sw: 0.03097967827025066, bias: -0.4096849843104951}
      swing_ankle: {phi_a_sw: 0.04191244264342423, dphi_a_sw: 0.20487628333698532, bias: 0.01895513597084095}
      hip_adduction: {phi_a_st: 0.026909354042056695, dphi_a_st: 0.028407867421221603, phi_roll: 0.05806508484888461, phi_yaw: -0.07261219095983314, phi_add: 0.15650497178096534, dphi_roll: 0.3611273678051622, dphi_yaw: 0.0864387050651323, dphi_add: -0.04862400259444841, bias: 0.1684151244317347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292429801498779, inter_leg: 1.0685571916136536, stance_knee: 1.0135543425272897, swing_knee: 1.0528842404955843, stance_ankle: 1.0096922472240795, swing_ankle: 0.9342044706772406, hip_adduction: 1.020661500941622}
    pd_gains:
      upper_body: {kp: 36.73387579915323, kd: 1.0733324590391877}
      inter_leg: {kp: 28.173886985792517, kd: 0.2553704972590984}
      stance_knee: {kp: 39.61709753760261, kd: 1.0960943013875302}
      swing_knee: {kp: 2.6239625219166496, kd: 0.05779339606387477}
      stance_ankle: {kp: 34.33612838096056, kd: 0.3961467250880023}
      swing_ankle: {kp: 6.6309471342110955, kd: 0.38452487723771617}
      hip_adduction: {kp: 15.579776737136347, kd: 1.152791168974694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13062886778062519, phi_a_st: 0.0240858518667364, dphi_b: -0.20133740102004372, dphi_k_st: 0.1704271155098592, dphi_k_sw: 0.052027108459020734, dphi_a_st: 0.03442400298451913, bias: -0.24717605613046004}
      inter_leg: {phi_t_st: 0.2118283629444155, phi_il: -0.08119618320648866, phi_k_st: 0.024112061894346393, phi_k_sw: -0.1195840214415992, phi_a_st: 0.12437885237698351, dphi_il: -0.4074679958985967, bias: 0.8016057831945446}
      stance_knee: {phi_k_st: -0.047007538748687544, dphi_k_st: -0.03686837096747695, bias: 0.04820881385885735}
      swing_knee: {phi_k_sw: 0.12788067126491287, dphi_k_sw: 0.019503161317319957, bias: -0.19409173007801592}
      stance_ankle: {phi_b: 0.08827796666916408, phi_k_st: -0.009331401800910622, phi_a_st: 0.14778705471350834, phi_a_sw: 0.1701213569509152, dphi_t_st: 0.06378672640349226, dphi_il: 0.09844270307382202, dphi_k_st: -0.08513391909790284, dphi_a_st: 0.029040500940324655, dphi_a_sw: 0.015848529662353613, bias: -0.4069663006175395}
      swing_ankle: {phi_a_sw: 0.07446525739688865, dphi_a_sw: 0.15804960739291468, bias: 0.02389310215204445}
      hip_adduction: {phi_a_st: 0.025529659363872532, dphi_a_st: 0.04234758912506291, phi_roll: 0.060122781380292756, phi_yaw: -0.07704527229297035, phi_add: 0.15253418964252397, dphi_roll: 0.3646281237391058, dphi_yaw: 0.04846894473312599, dphi_add: 0.0013365887394578386, bias: 0.18890041885951478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461275762557819, inter_leg: 1.084914403544781, stance_knee: 1.026468525133518, swing_knee: 1.0513957181558884, stance_ankle: 0.9821069840491902, swing_ankle: 0.9106907034038705, hip_adduction: 1.0140038434973593}
    pd_gains:
      upper_body: {kp: 36.72786887829703, kd: 1.1171269872090182}
      inter_leg: {kp: 28.111348638652245, kd: 0.260246375277409}
      stance_knee: {kp: 39.63327780178799, kd: 1.1025341457592477}
      swing_knee: {kp: 2.6221333755652316, kd: 0.04274597483155145}
      stance_ankle: {kp: 34.331523773168534, kd: 0.4193174789948495}
      swing_ankle: {kp: 6.616606624785639, kd: 0.41490729684474675}
      hip_adduction: {kp: 15.576376065954435, kd: 1.1488253585365023}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08760737304804543, phi_a_st: 0.05241861956807818, dphi_b: -0.15313333911721494, dphi_k_st: 0.14124263703326512, dphi_k_sw: 0.08142571125788022, dphi_a_st: 0.010979189467748066, bias: -0.2797924584492523}
      inter_leg: {phi_t_st: 0.21805500880216722, phi_il: -0.06867021864495869, phi_k_st: 0.03402802818174855, phi_k_sw: -0.12002638646799246, phi_a_st: 0.15743074443118082, dphi_il: -0.39772213118737737, bias: 0.813093488366724}
      stance_knee: {phi_k_st: -0.05737941633327102, dphi_k_st: 0.03681419033778049, bias: 0.046248114429873276}
      swing_knee: {phi_k_sw: 0.1279058096936231, dphi_k_sw: -0.007888843374855882, bias: -0.19618337572501185}
      stance_ankle: {phi_b: 0.09852652536555118, phi_k_st: -0.017825070403333216, phi_a_st: 0.15321373092932425, phi_a_sw: 0.14087727436759195, dphi_t_st: 0.040443944410182675, dphi_il: 0.09426329002789019, dphi_k_st: -0.09710599240909204, dphi_a_st: 0.02201336469089977, dphi_a_sw: 0.020975635488878465, bias: -0.4001686714824716}
      swing_ankle: {phi_a_sw: 0.014519987292499474, dphi_a_sw: 0.1648594198047085, bias: 0.010483728284670327}
      hip_adduction: {phi_a_st: 0.017638891829397547, dphi_a_st: 0.055656518209277035, phi_roll: 0.04686914904991651, phi_yaw: -0.09595226367535822, phi_add: 0.14995904959034115, dphi_roll: 0.36333952105309464, dphi_yaw: 0.08690034779780048, dphi_add: -0.0007897336893141708, bias: 0.16965293290377764}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9793967339793967, inter_leg: 1.0709234180770513, stance_knee: 0.9886312964616466, swing_knee: 1.0611672648297987, stance_ankle: 1.0126282070035566, swing_ankle: 0.938188757856736, hip_adduction: 1.0351225938431976}
    pd_gains:
      upper_body: {kp: 36.78120807954416, kd: 1.1087243601983419}
      inter_leg: {kp: 28.150350504629554, kd: 0.23565616246593069}
      stance_knee: {kp: 39.637570843320276, kd: 1.1048634668619253}
      swing_knee: {kp: 2.5788434784156276, kd: 0.023298041660285634}
      stance_ankle: {kp: 34.29187181578175, kd: 0.41553786759883465}
      swing_ankle: {kp: 6.6043809712599035, kd: 0.4136053163634127}
      hip_adduction: {kp: 15.587825915496866, kd: 1.0926831655787166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08362925683317439, phi_a_st: 0.06013198882548729, dphi_b: -0.19561412478303827, dphi_k_st: 0.14883099780204487, dphi_k_sw: 0.09084189396284734, dphi_a_st: 0.015058347941499375, bias: -0.2735144381849024}
      inter_leg: {phi_t_st: 0.220949837678914, phi_il: -0.04474143143328084, phi_k_st: 0.04486031688271254, phi_k_sw: -0.13276492172180387, phi_a_st: 0.15029631465343185, dphi_il: -0.4067175298229991, bias: 0.7803222310037712}
      stance_knee: {phi_k_st: -0.06036331557734959, dphi_k_st: -0.05573777029545633, bias: 0.025337392580646503}
      swing_knee: {phi_k_sw: 0.13858766729434224, dphi_k_sw: 0.04769348724184105, bias: -0.16688771635486482}
      stance_ankle: {phi_b: 0.10897733766863227, phi_k_st: -0.004463578609065939, phi_a_st: 0.17277557954284098, phi_a_sw: 0.14520389841505538, dphi_t_st: 0.05461036945868166, dphi_il: 0.09148627663791635, dphi_k_st: -0.11378233823830369, dphi_a_st: 0.0457239752235465, dphi_a_sw: 0.016400507740804524, bias: -0.4105093041887944}
      swing_ankle: {phi_a_sw: 0.059651194062056365, dphi_a_sw: 0.20042058151568604, bias: 0.015288927477992445}
      hip_adduction: {phi_a_st: 0.051512784139844565, dphi_a_st: 0.05612112862653643, phi_roll: 0.04019536088193575, phi_yaw: -0.06993187263481893, phi_add: 0.1415187073883463, dphi_roll: 0.37074015467376364, dphi_yaw: 0.06065009206528013, dphi_add: -0.008877408630202853, bias: 0.16253807802094405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627666073672533, inter_leg: 1.0166462386716526, stance_knee: 1.0268726958537295, swing_knee: 1.0713101572979853, stance_ankle: 1.0010164280262928, swing_ankle: 0.939352697040511, hip_adduction: 1.012881782931252}
    pd_gains:
      upper_body: {kp: 36.79677998432618, kd: 1.1076196447129134}
      inter_leg: {kp: 28.156751854289894, kd: 0.2593543054804926}
      stance_knee: {kp: 39.623788568596844, kd: 1.108069940683122}
      swing_knee: {kp: 2.5797584486549208, kd: 0.030318622103278025}
      stance_ankle: {kp: 34.325898998390926, kd: 0.4051798585113584}
      swing_ankle: {kp: 6.615233334014345, kd: 0.39680639588660194}
      hip_adduction: {kp: 15.607444866207869, kd: 1.0939394918461123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11460556904344094, phi_a_st: 0.05775357051758532, dphi_b: -0.18094649562917775, dphi_k_st: 0.15673093538085037, dphi_k_sw: 0.0710255428113696, dphi_a_st: 0.037528619803599006, bias: -0.2634439942756878}
      inter_leg: {phi_t_st: 0.21552524393491854, phi_il: -0.05531569707910274, phi_k_st: 0.06557528266101419, phi_k_sw: -0.14290812560336255, phi_a_st: 0.1528501443714869, dphi_il: -0.42010468098288506, bias: 0.8133382470851054}
      stance_knee: {phi_k_st: -0.06264064783283077, dphi_k_st: -0.04746063151567112, bias: 0.02070490988538268}
      swing_knee: {phi_k_sw: 0.1887726399128194, dphi_k_sw: 0.0385408637191883, bias: -0.18483954974062428}
      stance_ankle: {phi_b: 0.09231296246537585, phi_k_st: -0.0040375326302903875, phi_a_st: 0.15202776613288363, phi_a_sw: 0.16043457676852269, dphi_t_st: 0.05866787857962773, dphi_il: 0.10159323928277801, dphi_k_st: -0.08240171277413443, dphi_a_st: 0.020362987516816974, dphi_a_sw: 0.020804537588528526, bias: -0.40951315343222483}
      swing_ankle: {phi_a_sw: 0.04483745152700618, dphi_a_sw: 0.1418285016389281, bias: 0.03748036094068256}
      hip_adduction: {phi_a_st: 0.0503991620702652, dphi_a_st: 0.032970678324203036, phi_roll: 0.04990192177230914, phi_yaw: -0.06649371613684134, phi_add: 0.16300522239546597, dphi_roll: 0.40310802648011207, dphi_yaw: 0.10847898079618193, dphi_add: -0.00792101993010147, bias: 0.15819080855605042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331867203441534, inter_leg: 1.0473816698949188, stance_knee: 0.9798565277756474, swing_knee: 1.0635409099252229, stance_ankle: 1.000087819297783, swing_ankle: 0.9391539089181257, hip_adduction: 1.0245648007883623}
    pd_gains:
      upper_body: {kp: 36.72829532646841, kd: 1.0795932139825823}
      inter_leg: {kp: 28.139402841465945, kd: 0.25267922997797987}
      stance_knee: {kp: 39.64868383867532, kd: 1.0961175562949044}
      swing_knee: {kp: 2.6287450849424308, kd: 0.033039865336695784}
      stance_ankle: {kp: 34.345649459157066, kd: 0.4309922376108794}
      swing_ankle: {kp: 6.620681210715138, kd: 0.4069108048034055}
      hip_adduction: {kp: 15.581907020995862, kd: 1.1196060156567993}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13032152444227843, phi_a_st: 0.026649373737934544, dphi_b: -0.18254998200092337, dphi_k_st: 0.18396904891782764, dphi_k_sw: 0.06338301709152777, dphi_a_st: 0.03890270804338679, bias: -0.26024293535992704}
      inter_leg: {phi_t_st: 0.1955561283778853, phi_il: -0.06104292120468008, phi_k_st: 0.025717092018467776, phi_k_sw: -0.12127126283176824, phi_a_st: 0.1451132318785436, dphi_il: -0.42704207434701286, bias: 0.79557319479856}
      stance_knee: {phi_k_st: -0.03796157873624396, dphi_k_st: -0.020006456217058398, bias: 0.04021395613950505}
      swing_knee: {phi_k_sw: 0.12211616360970945, dphi_k_sw: 0.037619006887598234, bias: -0.17549434588503587}
      stance_ankle: {phi_b: 0.07417566097890162, phi_k_st: -0.015216212297515101, phi_a_st: 0.1540806363575706, phi_a_sw: 0.16537984049819543, dphi_t_st: 0.07932244355564483, dphi_il: 0.10051821388299687, dphi_k_st: -0.07804445329812465, dphi_a_st: 0.026568574290338674, dphi_a_sw: 0.03202759525634241, bias: -0.42724899062512073}
      swing_ankle: {phi_a_sw: 0.07783004951078104, dphi_a_sw: 0.1819883626064766, bias: 0.0303626261062793}
      hip_adduction: {phi_a_st: 0.07071685202369829, dphi_a_st: -0.00440044243245898, phi_roll: 0.0571029278405967, phi_yaw: -0.07563308566291085, phi_add: 0.1456713214351113, dphi_roll: 0.36566717922126196, dphi_yaw: 0.06479839748286703, dphi_add: -0.022801207016149246, bias: 0.16694102311794817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9690690546086335, inter_leg: 1.0144066979032933, stance_knee: 0.980161179557949, swing_knee: 1.0666858675729005, stance_ankle: 1.0108478322529002, swing_ankle: 0.9368566076022707, hip_adduction: 1.019074314675865}
    pd_gains:
      upper_body: {kp: 36.77283481526112, kd: 1.1211439900605784}
      inter_leg: {kp: 28.15848514686575, kd: 0.24587974652112776}
      stance_knee: {kp: 39.63029515874006, kd: 1.0956660783146253}
      swing_knee: {kp: 2.545910194365554, kd: 0.025271299393786938}
      stance_ankle: {kp: 34.31523149905406, kd: 0.41807455414131406}
      swing_ankle: {kp: 6.622890623205705, kd: 0.41226444081079106}
      hip_adduction: {kp: 15.5812187856125, kd: 1.1377655052008204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08431589427623673, phi_a_st: 0.05924711659429837, dphi_b: -0.19741465486663565, dphi_k_st: 0.1484986876389952, dphi_k_sw: 0.08348942818953171, dphi_a_st: 0.010737681710333662, bias: -0.24792404551263791}
      inter_leg: {phi_t_st: 0.20975313998566397, phi_il: -0.10169596582638461, phi_k_st: 0.05084452510839074, phi_k_sw: -0.13692349314589577, phi_a_st: 0.15585548983948347, dphi_il: -0.4263406106484901, bias: 0.7725004814788473}
      stance_knee: {phi_k_st: -0.029628693758488932, dphi_k_st: -0.05844847233388077, bias: 0.029878177136632197}
      swing_knee: {phi_k_sw: 0.12762670170837762, dphi_k_sw: 0.04027342596100524, bias: -0.18072686384811296}
      stance_ankle: {phi_b: 0.10159457347189865, phi_k_st: -0.017761582055683258, phi_a_st: 0.1824431762004769, phi_a_sw: 0.1529414360551229, dphi_t_st: 0.07926208677287037, dphi_il: 0.09883360709101915, dphi_k_st: -0.11463569442630063, dphi_a_st: 0.03886794786505681, dphi_a_sw: 0.02197372897888053, bias: -0.40912946422165875}
      swing_ankle: {phi_a_sw: 0.05383476112155437, dphi_a_sw: 0.1882670451511297, bias: 0.038476096937170946}
      hip_adduction: {phi_a_st: 0.016808558153686513, dphi_a_st: 0.016413452114088758, phi_roll: 0.04505346397921141, phi_yaw: -0.07254692190330483, phi_add: 0.17572300327719378, dphi_roll: 0.3764019732472092, dphi_yaw: 0.0692236167866307, dphi_add: -0.011836530422527861, bias: 0.16272634804536903}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430408433486245, inter_leg: 1.085999284165462, stance_knee: 0.9875801674844781, swing_knee: 1.0901797971423293, stance_ankle: 0.976837545943386, swing_ankle: 0.891478628355696, hip_adduction: 1.020221533444998}
    pd_gains:
      upper_body: {kp: 36.766677263464565, kd: 1.1060236259247567}
      inter_leg: {kp: 28.119510126433088, kd: 0.26022953687226946}
      stance_knee: {kp: 39.60879299120561, kd: 1.106453697343113}
      swing_knee: {kp: 2.56581355418981, kd: 0.04360308291522973}
      stance_ankle: {kp: 34.336142491485425, kd: 0.40213827033224175}
      swing_ankle: {kp: 6.6314866307835825, kd: 0.40340641423155815}
      hip_adduction: {kp: 15.64127161315908, kd: 1.1495070792387545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.080107903851956, phi_a_st: 0.005964795516657325, dphi_b: -0.182630765846897, dphi_k_st: 0.16540819182831756, dphi_k_sw: 0.06595296403785443, dphi_a_st: 0.026909280335679502, bias: -0.30086426007870865}
      inter_leg: {phi_t_st: 0.1983637022233049, phi_il: -0.09264221647448319, phi_k_st: 0.0807474216043955, phi_k_sw: -0.08575588944767501, phi_a_st: 0.13466584907307355, dphi_il: -0.4170496296106271, bias: 0.7861130656797732}
      stance_knee: {phi_k_st: -0.05508513195930427, dphi_k_st: -0.02896256406038183, bias: 0.04870840197105753}
      swing_knee: {phi_k_sw: 0.1613572976451589, dphi_k_sw: 0.0016547733138363115, bias: -0.1630443716388515}
      stance_ankle: {phi_b: 0.07152081204568753, phi_k_st: -0.03717275090607072, phi_a_st: 0.1572253531397007, phi_a_sw: 0.16949156698702905, dphi_t_st: 0.03908101525292343, dphi_il: 0.09997390834143076, dphi_k_st: -0.10910533201388152, dphi_a_st: 0.02463907165283122, dphi_a_sw: 0.02790914573407767, bias: -0.40919813490416435}
      swing_ankle: {phi_a_sw: 0.02968797723504978, dphi_a_sw: 0.2041558628987698, bias: 0.021745379416599448}
      hip_adduction: {phi_a_st: 0.04706520546584634, dphi_a_st: 0.015774441992157752, phi_roll: 0.031000011929814216, phi_yaw: -0.07832276236611482, phi_add: 0.16175126786535993, dphi_roll: 0.40867834857130053, dphi_yaw: 0.06212919439176292, dphi_add: -0.04009143675354213, bias: 0.1587198333467414}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9709089664187263, inter_leg: 1.0163045356325968, stance_knee: 0.9872835862308685, swing_knee: 1.0833426094542897, stance_ankle: 0.9593439630128662, swing_ankle: 0.9201017511595743, hip_adduction: 1.0427554932934497}
    pd_gains:
      upper_body: {kp: 36.767250346962705, kd: 1.0998156809346364}
      inter_leg: {kp: 28.190412306343628, kd: 0.2555057368655056}
      stance_knee: {kp: 39.64594937810863, kd: 1.0833658108012303}
      swing_knee: {kp: 2.580779043069838, kd: 0.04465984740337538}
      stance_ankle: {kp: 34.34885406460493, kd: 0.4255534381854546}
      swing_ankle: {kp: 6.625691756067433, kd: 0.3758094869450232}
      hip_adduction: {kp: 15.649086926591819, kd: 1.1115224320876353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13068310002127248, phi_a_st: 0.006886960116762957, dphi_b: -0.19841603356493528, dphi_k_st: 0.1414064517092635, dphi_k_sw: 0.06939653361180997, dphi_a_st: 0.032107728770919504, bias: -0.277048200669861}
      inter_leg: {phi_t_st: 0.2278554850154398, phi_il: -0.09667858906617649, phi_k_st: 0.05631438150600476, phi_k_sw: -0.12277627263844973, phi_a_st: 0.13505164217456686, dphi_il: -0.41227817263981564, bias: 0.7986437016308284}
      stance_knee: {phi_k_st: -0.06393661212250934, dphi_k_st: -0.023748121851969846, bias: 0.05742988594302918}
      swing_knee: {phi_k_sw: 0.11724175163030011, dphi_k_sw: 0.0312610046423691, bias: -0.2033354745847794}
      stance_ankle: {phi_b: 0.10221656703806552, phi_k_st: -0.013061648258239569, phi_a_st: 0.1583500916680745, phi_a_sw: 0.13140518689414188, dphi_t_st: 0.04865344917510942, dphi_il: 0.0894454287137842, dphi_k_st: -0.10021431265805679, dphi_a_st: 0.0289889852608988, dphi_a_sw: 0.03010745725297927, bias: -0.39144842294982524}
      swing_ankle: {phi_a_sw: 0.08449573390055731, dphi_a_sw: 0.17674987873703712, bias: 0.04028816794430756}
      hip_adduction: {phi_a_st: 0.05829694157356499, dphi_a_st: 0.010677079981781875, phi_roll: 0.05678941567521101, phi_yaw: -0.060944491403025186, phi_add: 0.1499726209188211, dphi_roll: 0.3635704033086216, dphi_yaw: 0.07106974741813678, dphi_add: -0.02542397916525766, bias: 0.16606507240540025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9441566014858566, inter_leg: 1.0856599251272736, stance_knee: 1.0165246334675946, swing_knee: 1.0470656358651367, stance_ankle: 0.9699185071134341, swing_ankle: 0.9022410624972123, hip_adduction: 1.014155731391732}
    pd_gains:
      upper_body: {kp: 36.72352327865216, kd: 1.1046246911628887}
      inter_leg: {kp: 28.113921231323626, kd: 0.2591872052722363}
      stance_knee: {kp: 39.61960910697613, kd: 1.1116141219473215}
      swing_knee: {kp: 2.6029157777154612, kd: 0.04803586591985572}
      stance_ankle: {kp: 34.325870888099736, kd: 0.435488138802206}
      swing_ankle: {kp: 6.620619170866039, kd: 0.4197424929398992}
      hip_adduction: {kp: 15.573859128124042, kd: 1.1468312248154304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08672034255412375, phi_a_st: 0.059246400809431055, dphi_b: -0.14110100367713596, dphi_k_st: 0.14625772369354165, dphi_k_sw: 0.0822266772173963, dphi_a_st: 0.029359300217682398, bias: -0.28169455002682436}
      inter_leg: {phi_t_st: 0.2142199512608169, phi_il: -0.06483526259170098, phi_k_st: 0.03630788759463423, phi_k_sw: -0.1141208647609179, phi_a_st: 0.1514381385708679, dphi_il: -0.40390640764899477, bias: 0.8113343912076444}
      stance_knee: {phi_k_st: -0.057408017339087763, dphi_k_st: 0.04035223989426452, bias: 0.03915839615491908}
      swing_knee: {phi_k_sw: 0.12212449474854607, dphi_k_sw: -0.020503453060912835, bias: -0.19597700730745402}
      stance_ankle: {phi_b: 0.09541206180611764, phi_k_st: -0.010182742173092058, phi_a_st: 0.15343028007398374, phi_a_sw: 0.14841717919857497, dphi_t_st: 0.03645293193397877, dphi_il: 0.1041735031955623, dphi_k_st: -0.10212798302877718, dphi_a_st: 0.02629482778248675, dphi_a_sw: 0.0208134617991533, bias: -0.4108172611914233}
      swing_ankle: {phi_a_sw: 0.024168842260734708, dphi_a_sw: 0.16547043557778449, bias: 0.010713923154826556}
      hip_adduction: {phi_a_st: 0.015170052195576794, dphi_a_st: 0.05323868000951582, phi_roll: 0.0545060056423363, phi_yaw: -0.09730891305390782, phi_add: 0.1580748941152019, dphi_roll: 0.366551337926705, dphi_yaw: 0.09239149380153476, dphi_add: -0.0021614001902656886, bias: 0.16328351095912147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9621257240012037, inter_leg: 1.0828589248795584, stance_knee: 0.9905344786320704, swing_knee: 1.0642510006786472, stance_ankle: 0.9991106419729692, swing_ankle: 0.9155164358661705, hip_adduction: 1.043827982499623}
    pd_gains:
      upper_body: {kp: 36.76151526466378, kd: 1.1046665255149741}
      inter_leg: {kp: 28.149400582495602, kd: 0.2500620412274626}
      stance_knee: {kp: 39.60678570082268, kd: 1.0901787443160484}
      swing_knee: {kp: 2.5712204819204363, kd: 0.030324708607017456}
      stance_ankle: {kp: 34.299767513754766, kd: 0.412397869468735}
      swing_ankle: {kp: 6.616701549607722, kd: 0.41844950106909556}
      hip_adduction: {kp: 15.603583391017118, kd: 1.1233515722870466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08705913180025836, phi_a_st: 0.062072319258375856, dphi_b: -0.16399154541684796, dphi_k_st: 0.16709356845008316, dphi_k_sw: 0.07868924080997276, dphi_a_st: 0.022364099949608286, bias: -0.27915374133048443}
      inter_leg: {phi_t_st: 0.2160689839064156, phi_il: -0.04496350688002065, phi_k_st: 0.04599203601276058, phi_k_sw: -0.09364317050545778, phi_a_st: 0.1556242523455818, dphi_il: -0.440666280034185, bias: 0.8004753440166108}
      stance_knee: {phi_k_st: -0.040757153557541836, dphi_k_st: -0.017183021804566483, bias: 0.029421693611577506}
      swing_knee: {phi_k_sw: 0.16052683700764958, dphi_k_sw: 0.03672821821912712, bias: -0.1738147354795998}
      stance_ankle: {phi_b: 0.08037633925686702, phi_k_st: -0.018049168527626804, phi_a_st: 0.17050896666465623, phi_a_sw: 0.15733243760292576, dphi_t_st: 0.062369858254160165, dphi_il: 0.08863336752953238, dphi_k_st: -0.11639985725215403, dphi_a_st: 0.028778011524748036, dphi_a_sw: 0.029558503496275215, bias: -0.40872868228943593}
      swing_ankle: {phi_a_sw: 0.03864179710155039, dphi_a_sw: 0.1963937270471712, bias: 0.02256779605331714}
      hip_adduction: {phi_a_st: 0.04594182098481824, dphi_a_st: 0.05472583057594505, phi_roll: 0.0553754104627228, phi_yaw: -0.0748831444028447, phi_add: 0.1492314945766762, dphi_roll: 0.38753912094971715, dphi_yaw: 0.08319193226361539, dphi_add: -0.002738129609232343, bias: 0.16377544544328293}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935527489484464, inter_leg: 1.0740834593628745, stance_knee: 1.000898638523104, swing_knee: 1.0705841136667387, stance_ankle: 0.959893564576778, swing_ankle: 0.9024625140512372, hip_adduction: 1.0492647721142239}
    pd_gains:
      upper_body: {kp: 36.76807360399723, kd: 1.088983220995923}
      inter_leg: {kp: 28.108297816456528, kd: 0.26449956855492385}
      stance_knee: {kp: 39.63373914780772, kd: 1.1061215478799191}
      swing_knee: {kp: 2.5751275831954707, kd: 0.04539078757869681}
      stance_ankle: {kp: 34.33504977499694, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.681997197835487, kd: 0.38917101644680796}
      hip_adduction: {kp: 15.569952491776217, kd: 1.163960221466279}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10214249809214093, phi_a_st: 0.0567715619144265, dphi_b: -0.18728211917492116, dphi_k_st: 0.1744213613432081, dphi_k_sw: 0.06530658696238878, dphi_a_st: 0.040089143508518645, bias: -0.26345946714982327}
      inter_leg: {phi_t_st: 0.18683696893046703, phi_il: -0.09530869771980213, phi_k_st: 0.05878044118938729, phi_k_sw: -0.12368870255936759, phi_a_st: 0.15199216620594266, dphi_il: -0.44023209092685284, bias: 0.787954230112064}
      stance_knee: {phi_k_st: -0.06282308167933595, dphi_k_st: -0.01005202111052071, bias: 0.046918829420814184}
      swing_knee: {phi_k_sw: 0.10465929875903449, dphi_k_sw: 0.013369113469248236, bias: -0.19486483577068914}
      stance_ankle: {phi_b: 0.08035299679824402, phi_k_st: 0.005569180361176698, phi_a_st: 0.17368519248122932, phi_a_sw: 0.16461235553050477, dphi_t_st: 0.06985975086135246, dphi_il: 0.09428663177128475, dphi_k_st: -0.07211293777718362, dphi_a_st: 0.032379550947837045, dphi_a_sw: 0.028388617398399676, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.0965615779859302, dphi_a_sw: 0.17582418318649795, bias: 0.02923532644620893}
      hip_adduction: {phi_a_st: 0.04892463610604232, dphi_a_st: 0.054924869588881806, phi_roll: 0.05050502624752341, phi_yaw: -0.06040306168744594, phi_add: 0.16356997418637123, dphi_roll: 0.4005180078787753, dphi_yaw: 0.06617166135156148, dphi_add: -0.034589116387533356, bias: 0.15442378207633922}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462119677404803, inter_leg: 1.0419838713254292, stance_knee: 1.006583735434176, swing_knee: 1.0738035312413312, stance_ankle: 0.958840764972829, swing_ankle: 0.9202814309478922, hip_adduction: 1.0267420448978704}
    pd_gains:
      upper_body: {kp: 36.77023122299772, kd: 1.1235031241984972}
      inter_leg: {kp: 28.176374378402105, kd: 0.24046450508893455}
      stance_knee: {kp: 39.614793815150726, kd: 1.090544399054452}
      swing_knee: {kp: 2.5793927853900818, kd: 0.05218649093898096}
      stance_ankle: {kp: 34.33033596773946, kd: 0.4260302342336436}
      swing_ankle: {kp: 6.617621202878437, kd: 0.40462071663889404}
      hip_adduction: {kp: 15.6568373202702, kd: 1.145452078099404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1242482643721801, phi_a_st: 0.07114898577877944, dphi_b: -0.16863618737800298, dphi_k_st: 0.1466500650661701, dphi_k_sw: 0.08422542343996957, dphi_a_st: 0.017292701434300273, bias: -0.27450488481285146}
      inter_leg: {phi_t_st: 0.17594056047135356, phi_il: -0.09593380288358735, phi_k_st: 0.06396048570199375, phi_k_sw: -0.12736572358903953, phi_a_st: 0.11861502930118571, dphi_il: -0.4485057425708307, bias: 0.7950009384856815}
      stance_knee: {phi_k_st: -0.04323224250361549, dphi_k_st: -0.0277849533518532, bias: 0.036300671550477566}
      swing_knee: {phi_k_sw: 0.12192916812308503, dphi_k_sw: -0.0016161948952080926, bias: -0.17148412795346374}
      stance_ankle: {phi_b: 0.10531530501799367, phi_k_st: -0.026528906541644838, phi_a_st: 0.15039803841757035, phi_a_sw: 0.16922355544981207, dphi_t_st: 0.058157619490623175, dphi_il: 0.09070399676152778, dphi_k_st: -0.12765362156016397, dphi_a_st: 0.02488067948536369, dphi_a_sw: 0.03374839246540432, bias: -0.4064307251923509}
      swing_ankle: {phi_a_sw: 0.0684606182016518, dphi_a_sw: 0.1475157921162026, bias: 0.02852132304330133}
      hip_adduction: {phi_a_st: 0.06219580665352614, dphi_a_st: 0.03873880422607758, phi_roll: 0.0450691915984455, phi_yaw: -0.07485447623354563, phi_add: 0.15508055718855077, dphi_roll: 0.34273213423271137, dphi_yaw: 0.07086277604576761, dphi_add: -0.03648778724030057, bias: 0.19479174610514904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9652177330916656, inter_leg: 1.042625533043392, stance_knee: 0.9901456332422152, swing_knee: 1.0659144502550209, stance_ankle: 0.9617341823535284, swing_ankle: 0.8971863545870112, hip_adduction: 1.045775340665555}
    pd_gains:
      upper_body: {kp: 36.75852377495698, kd: 1.127193208217506}
      inter_leg: {kp: 28.120868690699492, kd: 0.2488130369655722}
      stance_knee: {kp: 39.61082788135552, kd: 1.097609935818078}
      swing_knee: {kp: 2.5792924649121187, kd: 0.043414368517036464}
      stance_ankle: {kp: 34.33712992639003, kd: 0.4181448209768282}
      swing_ankle: {kp: 6.6164131358477665, kd: 0.3927088248441637}
      hip_adduction: {kp: 15.649070951894831, kd: 1.1637155476723162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08695613790780732, phi_a_st: 0.062659247438877, dphi_b: -0.18151558944320081, dphi_k_st: 0.16200048276405152, dphi_k_sw: 0.06498755063988561, dphi_a_st: -0.021559243096503554, bias: -0.28077807955206946}
      inter_leg: {phi_t_st: 0.19735647663260472, phi_il: -0.08183534643332349, phi_k_st: 0.04207895154976675, phi_k_sw: -0.09087843301110993, phi_a_st: 0.15660700581221884, dphi_il: -0.4365473789172839, bias: 0.7899855390875672}
      stance_knee: {phi_k_st: -0.04377497760780456, dphi_k_st: -0.01120684394370452, bias: 0.04636857651909166}
      swing_knee: {phi_k_sw: 0.16682024953123403, dphi_k_sw: 0.007915905510027643, bias: -0.18679846568439992}
      stance_ankle: {phi_b: 0.11368831817039865, phi_k_st: -0.014700225408496513, phi_a_st: 0.15936717727619532, phi_a_sw: 0.14739799532509062, dphi_t_st: 0.050721325836324195, dphi_il: 0.10390624433497757, dphi_k_st: -0.07307921804857216, dphi_a_st: 0.026658057132643548, dphi_a_sw: 0.036039025111558404, bias: -0.4098657157093533}
      swing_ankle: {phi_a_sw: 0.03154779659637153, dphi_a_sw: 0.14110753425543743, bias: 0.01647204237742198}
      hip_adduction: {phi_a_st: 0.03293335669203982, dphi_a_st: 0.008954526422101521, phi_roll: 0.05310330638587849, phi_yaw: -0.06328858585274551, phi_add: 0.16624950875651098, dphi_roll: 0.3660813742252772, dphi_yaw: 0.07821952574673721, dphi_add: -0.012003530201860187, bias: 0.17650065531853054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462393871368149, inter_leg: 1.0760464197137487, stance_knee: 1.0350839280208788, swing_knee: 1.0666546688678429, stance_ankle: 0.9908726509146563, swing_ankle: 0.8957159747632608, hip_adduction: 1.0128327055481092}
    pd_gains:
      upper_body: {kp: 36.748528299749715, kd: 1.1191040238006549}
      inter_leg: {kp: 28.113776143790773, kd: 0.2577462275207582}
      stance_knee: {kp: 39.63922172383869, kd: 1.1149309801083491}
      swing_knee: {kp: 2.6164353677158214, kd: 0.060047002980641515}
      stance_ankle: {kp: 34.334782115217564, kd: 0.4181019054199166}
      swing_ankle: {kp: 6.697801595995504, kd: 0.3853003060401763}
      hip_adduction: {kp: 15.571371923707112, kd: 1.1619710256354583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08805129722584269, phi_a_st: 0.059139472628470344, dphi_b: -0.14857934964201625, dphi_k_st: 0.17041384006052698, dphi_k_sw: 0.06658663263988289, dphi_a_st: 0.02708569271220594, bias: -0.28355182381191457}
      inter_leg: {phi_t_st: 0.18804505800558213, phi_il: -0.08627715719582019, phi_k_st: 0.023697932968047696, phi_k_sw: -0.12031376515621922, phi_a_st: 0.16297749693574093, dphi_il: -0.43732326764198926, bias: 0.8011720227275422}
      stance_knee: {phi_k_st: -0.04346009472912851, dphi_k_st: 0.023826651508275447, bias: 0.04314556400680087}
      swing_knee: {phi_k_sw: 0.11283836069936151, dphi_k_sw: 0.00808598121297395, bias: -0.20045899721439897}
      stance_ankle: {phi_b: 0.10699606705664408, phi_k_st: -0.0012173216728623504, phi_a_st: 0.17579860370886932, phi_a_sw: 0.15600096754294346, dphi_t_st: 0.05740733586919196, dphi_il: 0.09413260103217848, dphi_k_st: -0.11704751664375176, dphi_a_st: 0.009820680219342515, dphi_a_sw: 0.021299646793811362, bias: -0.4254389841708685}
      swing_ankle: {phi_a_sw: 0.02988746593794684, dphi_a_sw: 0.13326668602182, bias: 0.043639804096126666}
      hip_adduction: {phi_a_st: 0.03591912649162803, dphi_a_st: 0.06022929643381544, phi_roll: 0.03567237464327652, phi_yaw: -0.08730225963609717, phi_add: 0.15947634933082094, dphi_roll: 0.39726016383982266, dphi_yaw: 0.07035288420799318, dphi_add: -0.013567618988313443, bias: 0.17595737089669444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942913047179807, inter_leg: 1.0474927427781415, stance_knee: 0.9997804977685507, swing_knee: 1.0610739107538911, stance_ankle: 0.9550807198538611, swing_ankle: 0.9208952297471811, hip_adduction: 1.0299434195487274}
    pd_gains:
      upper_body: {kp: 36.76532221662748, kd: 1.105427864420122}
      inter_leg: {kp: 28.1771250443729, kd: 0.2543395824482067}
      stance_knee: {kp: 39.61220705688977, kd: 1.0858890800806384}
      swing_knee: {kp: 2.5763760667150795, kd: 0.05493020103773636}
      stance_ankle: {kp: 34.32952577487268, kd: 0.41468438323258566}
      swing_ankle: {kp: 6.607635004568012, kd: 0.3909616087391621}
      hip_adduction: {kp: 15.648833927433296, kd: 1.14578758561061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10910145549304684, phi_a_st: 0.06194882713250329, dphi_b: -0.16517858742761868, dphi_k_st: 0.160659378659284, dphi_k_sw: 0.07629882814839224, dphi_a_st: 0.0389934437759816, bias: -0.28324561395652414}
      inter_leg: {phi_t_st: 0.1921698899735121, phi_il: -0.09327613589349161, phi_k_st: 0.046875666424012814, phi_k_sw: -0.08676938807216532, phi_a_st: 0.15758701887462567, dphi_il: -0.43711745905850763, bias: 0.7917676487480856}
      stance_knee: {phi_k_st: -0.039700433091610615, dphi_k_st: -0.0072484153528060945, bias: 0.054756700295732014}
      swing_knee: {phi_k_sw: 0.15171052805622554, dphi_k_sw: 0.00046651224225927653, bias: -0.17430839261488137}
      stance_ankle: {phi_b: 0.06036592802295403, phi_k_st: -0.021725840230101094, phi_a_st: 0.15302738543675454, phi_a_sw: 0.1719011312449982, dphi_t_st: 0.046174689479985986, dphi_il: 0.09309503403755354, dphi_k_st: -0.13251948176101416, dphi_a_st: 0.0200804064072092, dphi_a_sw: 0.02878124061592204, bias: -0.41937553174959774}
      swing_ankle: {phi_a_sw: 0.01987555702495896, dphi_a_sw: 0.20557468139401058, bias: 0.01937433356561745}
      hip_adduction: {phi_a_st: 0.04284832653294378, dphi_a_st: 0.026925435677551336, phi_roll: 0.05166369919209254, phi_yaw: -0.06519800994360259, phi_add: 0.15329884237850472, dphi_roll: 0.36432687455984025, dphi_yaw: 0.08510335906041815, dphi_add: -0.03500747717955962, bias: 0.18503715251421826}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374461963481615, inter_leg: 1.0920376147508695, stance_knee: 0.9973325848770178, swing_knee: 1.0700644029672979, stance_ankle: 0.9588908603027587, swing_ankle: 0.9388645477843576, hip_adduction: 1.0616053417110571}
    pd_gains:
      upper_body: {kp: 36.73402940834877, kd: 1.1178937677849463}
      inter_leg: {kp: 28.158784332658165, kd: 0.2531526046969713}
      stance_knee: {kp: 39.59470366882441, kd: 1.129061122978568}
      swing_knee: {kp: 2.5543598909681413, kd: 0.03597465275277617}
      stance_ankle: {kp: 34.34037296495429, kd: 0.43375584381625454}
      swing_ankle: {kp: 6.611453003288307, kd: 0.3954818141946265}
      hip_adduction: {kp: 15.578738663609544, kd: 1.1631090023267692}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13514878853721615, phi_a_st: 0.06863119908380812, dphi_b: -0.1742324032535465, dphi_k_st: 0.15566528190415035, dphi_k_sw: 0.07433129232621848, dphi_a_st: 0.05261391214385944, bias: -0.24564736827221234}
      inter_leg: {phi_t_st: 0.18773930861938848, phi_il: -0.09283062585383313, phi_k_st: 0.04987743085024888, phi_k_sw: -0.12085592953989292, phi_a_st: 0.11820687405078993, dphi_il: -0.3791681845152123, bias: 0.7816711917533148}
      stance_knee: {phi_k_st: -0.07256815633112741, dphi_k_st: -0.006787134886809814, bias: 0.04609153012117638}
      swing_knee: {phi_k_sw: 0.17863360177183757, dphi_k_sw: 0.022035728878985927, bias: -0.18407759732303017}
      stance_ankle: {phi_b: 0.08609448700911332, phi_k_st: 0.011281763979072643, phi_a_st: 0.17149091001908062, phi_a_sw: 0.15499130608173733, dphi_t_st: 0.0811367095630007, dphi_il: 0.08584551167796103, dphi_k_st: -0.0797626354339402, dphi_a_st: 0.039122899122222846, dphi_a_sw: 0.030471440328727728, bias: -0.4199189161286738}
      swing_ankle: {phi_a_sw: 0.08893435748560945, dphi_a_sw: 0.16503609877981296, bias: 0.02392296287852875}
      hip_adduction: {phi_a_st: 0.049648519573276824, dphi_a_st: 0.050016732273382866, phi_roll: 0.047234644768506494, phi_yaw: -0.06731871992793874, phi_add: 0.1713536993046981, dphi_roll: 0.4247072356363973, dphi_yaw: 0.06587315592313522, dphi_add: 0.01096689128297942, bias: 0.1523810716747292}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430969544128379, inter_leg: 1.0911682566308984, stance_knee: 1.0362258872534553, swing_knee: 1.0807534770580003, stance_ankle: 0.9657532156060202, swing_ankle: 0.9330931899859528, hip_adduction: 1.069249935074407}
    pd_gains:
      upper_body: {kp: 36.734522992688746, kd: 1.1228319895590064}
      inter_leg: {kp: 28.161152207140248, kd: 0.26438136518455707}
      stance_knee: {kp: 39.605374295777786, kd: 1.1223629591840196}
      swing_knee: {kp: 2.650236005604114, kd: 0.06753296139142663}
      stance_ankle: {kp: 34.32618578057004, kd: 0.4045160299199878}
      swing_ankle: {kp: 6.599739338790688, kd: 0.40211426733138855}
      hip_adduction: {kp: 15.643854891100132, kd: 1.1576746045249613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13674628388529253, phi_a_st: 0.0857667181278238, dphi_b: -0.15121479932536686, dphi_k_st: 0.1386268057482633, dphi_k_sw: 0.07763324245539244, dphi_a_st: 0.05030756855099545, bias: -0.2397730108725453}
      inter_leg: {phi_t_st: 0.1757630551150994, phi_il: -0.06922516968698497, phi_k_st: 0.08713923987188722, phi_k_sw: -0.13445723561708725, phi_a_st: 0.12211444323449858, dphi_il: -0.3814630229560352, bias: 0.8108999103377271}
      stance_knee: {phi_k_st: -0.0361595965051802, dphi_k_st: -0.015929153961101707, bias: 0.053251027616667744}
      swing_knee: {phi_k_sw: 0.16103508397434993, dphi_k_sw: 0.012816728436991685, bias: -0.2357085929663761}
      stance_ankle: {phi_b: 0.07944299085766475, phi_k_st: 0.010469599409606354, phi_a_st: 0.1493520376324795, phi_a_sw: 0.16323119255496643, dphi_t_st: 0.08511959620522631, dphi_il: 0.08831163495171605, dphi_k_st: -0.08503622893144167, dphi_a_st: 0.011565960196986799, dphi_a_sw: 0.0352647970459936, bias: -0.41873256212264687}
      swing_ankle: {phi_a_sw: 0.08204538453137701, dphi_a_sw: 0.15806636727044177, bias: 0.03428019714771167}
      hip_adduction: {phi_a_st: 0.04342161956260891, dphi_a_st: 0.020480271905924958, phi_roll: 0.05039249716625966, phi_yaw: -0.07244254619075267, phi_add: 0.17218277542390292, dphi_roll: 0.42398257754886276, dphi_yaw: 0.05631391941401684, dphi_add: -0.022851173666761693, bias: 0.16605861625789875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379468088796953, inter_leg: 1.0363790511535236, stance_knee: 1.0385480637704725, swing_knee: 1.0700662673200103, stance_ankle: 0.9978027696575852, swing_ankle: 0.940543790915396, hip_adduction: 1.0216083908741678}
    pd_gains:
      upper_body: {kp: 36.724111310060806, kd: 1.1232769399350349}
      inter_leg: {kp: 28.113566361651724, kd: 0.2612023717784567}
      stance_knee: {kp: 39.64410422596639, kd: 1.0897126721100265}
      swing_knee: {kp: 2.6283645624248884, kd: 0.04456514689675129}
      stance_ankle: {kp: 34.333656123107275, kd: 0.4257724154664711}
      swing_ankle: {kp: 6.685633460327873, kd: 0.387774632211916}
      hip_adduction: {kp: 15.5769437839359, kd: 1.1150645825261076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12069305399417184, phi_a_st: 0.05789494902706089, dphi_b: -0.18445132065436715, dphi_k_st: 0.17773805651228455, dphi_k_sw: 0.07277769066794348, dphi_a_st: 0.027922638198443032, bias: -0.24833471536390786}
      inter_leg: {phi_t_st: 0.20335947112639025, phi_il: -0.06523216104369982, phi_k_st: 0.02889031958528847, phi_k_sw: -0.1235778084221498, phi_a_st: 0.14939476572400734, dphi_il: -0.4239353962441057, bias: 0.79254455201938}
      stance_knee: {phi_k_st: -0.04854363108484722, dphi_k_st: 0.026027294483875765, bias: 0.050960092201917766}
      swing_knee: {phi_k_sw: 0.11709668230027553, dphi_k_sw: 0.0037798569469012283, bias: -0.200393935577055}
      stance_ankle: {phi_b: 0.0770518672199652, phi_k_st: -0.0002152137630223698, phi_a_st: 0.1665860864473248, phi_a_sw: 0.14875015249726706, dphi_t_st: 0.07255648153146944, dphi_il: 0.09387490644471888, dphi_k_st: -0.11540115002394434, dphi_a_st: 0.015237870624009511, dphi_a_sw: 0.029644810711041823, bias: -0.424873643644197}
      swing_ankle: {phi_a_sw: 0.04218347999228687, dphi_a_sw: 0.18228606895433463, bias: 0.031696122414413094}
      hip_adduction: {phi_a_st: 0.06757618440097829, dphi_a_st: 0.0579456710761351, phi_roll: 0.06445352254849396, phi_yaw: -0.0781856912890167, phi_add: 0.15559304774085556, dphi_roll: 0.40297164195383767, dphi_yaw: 0.07147193816110857, dphi_add: -0.02155389704217273, bias: 0.16425930509406092}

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
checksum: 9613b34a818e1a20
