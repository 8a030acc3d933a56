lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 32
generation: 532
evaluations: 79800
generation_rows: 532
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594, 76.79395797708295, 76.71227497617825, 76.26248111503318, 75.75043936435485, 78.46803459865669, 77.16826373249474, 76.41850993832864, 76.46986026294327, 76.40251596138414, 76.8743561573685, 76.87924711672665, 76.48039568467246, 76.44869238664826, 75.9219228344134, 77.61032351598719, 77.07616797324978, 76.52889789479354, 77.403443166427, 75.95328022848585, 76.01979220222985, 77.1685915517181, 75.60592998335811, 76.72727849888054]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528, 529, 530, 531]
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
    learning_rates: {upper_body: 0.9368790100393235, inter_leg: 1.078198033059523, stance_knee: 1.0255676398773828, swing_knee: 1.0492475755010409, stance_ankle: 0.9803547846198076, swing_ankle: 0.9214441475693959, hip_adduction: 1.037771966213388}
    pd_gains:
      upper_body: {kp: 36.73044792790232, kd: 1.1230744422579464}
      inter_leg: {kp: 28.144824362927036, kd: 0.2730475679941892}
      stance_knee: {kp: 39.61971170325411, kd: 1.106724324556554}
      swing_knee: {kp: 2.6308157996916304, kd: 0.042178460660827165}
      stance_ankle: {kp: 34.326079378906606, kd: 0.41558160465807786}
      swing_ankle: {kp: 6.615948141364034, kd: 0.4153681646913941}
      hip_adduction: {kp: 15.650003224791705, kd: 1.1595062731858141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09615538152749165, phi_a_st: 0.06670928504810916, dphi_b: -0.15575771095050836, dphi_k_st: 0.1578438398687087, dphi_k_sw: 0.0682093882045995, dphi_a_st: 0.03691740120997865, bias: -0.2603531431191677}
      inter_leg: {phi_t_st: 0.1994473050742085, phi_il: -0.08954866328796364, phi_k_st: 0.05454378084584147, phi_k_sw: -0.1214095435530644, phi_a_st: 0.14594667670273168, dphi_il: -0.39050278645276476, bias: 0.8216944467574754}
      stance_knee: {phi_k_st: -0.04641212460015955, dphi_k_st: -0.025019539403647158, bias: 0.04639128662161367}
      swing_knee: {phi_k_sw: 0.14799209726676948, dphi_k_sw: 0.023817569854374197, bias: -0.2019545385006753}
      stance_ankle: {phi_b: 0.10559142215847107, phi_k_st: -0.0023899833381729524, phi_a_st: 0.15554383440430222, phi_a_sw: 0.11901380474271754, dphi_t_st: 0.06309896829446078, dphi_il: 0.09053819703238004, dphi_k_st: -0.10151305704053067, dphi_a_st: 0.01538643401999953, dphi_a_sw: 0.04708146450643674, bias: -0.41460168114297474}
      swing_ankle: {phi_a_sw: 0.020751881208390218, dphi_a_sw: 0.15230617021990278, bias: 0.008925280582846733}
      hip_adduction: {phi_a_st: 0.025537778941950133, dphi_a_st: 0.05110582991224752, phi_roll: 0.05297415373211478, phi_yaw: -0.0648216851464341, phi_add: 0.16275045046891454, dphi_roll: 0.3556730660890813, dphi_yaw: 0.09072080728679982, dphi_add: -0.015755995113925954, bias: 0.16695604601380734}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728427792525403, inter_leg: 1.0802596589062008, stance_knee: 0.9770949689427093, swing_knee: 1.0606908130926542, stance_ankle: 1.0066760261364989, swing_ankle: 0.9427256200369304, hip_adduction: 1.0343721654420868}
    pd_gains:
      upper_body: {kp: 36.7787485857498, kd: 1.1162154069037624}
      inter_leg: {kp: 28.157081104903035, kd: 0.24104758129990267}
      stance_knee: {kp: 39.63351522732461, kd: 1.0965318196119125}
      swing_knee: {kp: 2.5815884516228476, kd: 0.04613127164374037}
      stance_ankle: {kp: 34.29914121216032, kd: 0.42028605271549135}
      swing_ankle: {kp: 6.6089034529482324, kd: 0.41126838923828835}
      hip_adduction: {kp: 15.603126946166729, kd: 1.1016682360067207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10302061948325834, phi_a_st: 0.05984550668169326, dphi_b: -0.19021902401584184, dphi_k_st: 0.15576047379639205, dphi_k_sw: 0.07905779163107864, dphi_a_st: 0.010193291527042372, bias: -0.26302410277851274}
      inter_leg: {phi_t_st: 0.20553752647768048, phi_il: -0.06883901645905047, phi_k_st: 0.05598275379470829, phi_k_sw: -0.13117222254016742, phi_a_st: 0.14959556382443484, dphi_il: -0.3946352538738317, bias: 0.7798393803128418}
      stance_knee: {phi_k_st: -0.05191650627348132, dphi_k_st: -0.04609792900559106, bias: 0.03399128255928964}
      swing_knee: {phi_k_sw: 0.11898992248152218, dphi_k_sw: 0.03772217327833079, bias: -0.17678971597425938}
      stance_ankle: {phi_b: 0.09691957264115408, phi_k_st: 0.004634555502114507, phi_a_st: 0.1757817635320327, phi_a_sw: 0.1538751027599825, dphi_t_st: 0.06851764786556662, dphi_il: 0.1002010331237251, dphi_k_st: -0.10867400584052082, dphi_a_st: 0.03519855698401268, dphi_a_sw: 0.029363882575298293, bias: -0.41090882995688943}
      swing_ankle: {phi_a_sw: 0.0538593559798691, dphi_a_sw: 0.18557005252324615, bias: 0.021700983615081458}
      hip_adduction: {phi_a_st: 0.042055571493368096, dphi_a_st: 0.05608032432712387, phi_roll: 0.05952854415037476, phi_yaw: -0.07488924980395952, phi_add: 0.15865302867156575, dphi_roll: 0.3835917719643847, dphi_yaw: 0.0794710211712364, dphi_add: -0.014096490295109934, bias: 0.1588107600216357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276908551067536, inter_leg: 1.0747043983712155, stance_knee: 1.0397977351639094, swing_knee: 1.0528412494481587, stance_ankle: 0.9850979340019652, swing_ankle: 0.9449970679872035, hip_adduction: 1.0533782299655687}
    pd_gains:
      upper_body: {kp: 36.77130796166542, kd: 1.0704985293170797}
      inter_leg: {kp: 28.168676349384267, kd: 0.2627158316745533}
      stance_knee: {kp: 39.636383438771226, kd: 1.1091206005342014}
      swing_knee: {kp: 2.589712560033911, kd: 0.04838129338934252}
      stance_ankle: {kp: 34.29162672036981, kd: 0.4264291340468013}
      swing_ankle: {kp: 6.609987400080417, kd: 0.4058947978087778}
      hip_adduction: {kp: 15.603553051215476, kd: 1.1015777858366367}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11185747597434431, phi_a_st: 0.049801319806484466, dphi_b: -0.1777805172158531, dphi_k_st: 0.14350762233804318, dphi_k_sw: 0.07728791375550971, dphi_a_st: 0.008362261386493727, bias: -0.2604543859905047}
      inter_leg: {phi_t_st: 0.20819369501687346, phi_il: -0.06896447610938568, phi_k_st: 0.061508344764395304, phi_k_sw: -0.13481730685106272, phi_a_st: 0.1543239833340708, dphi_il: -0.4396771296101986, bias: 0.7754041454824737}
      stance_knee: {phi_k_st: -0.05380631587584548, dphi_k_st: -0.02797007457499632, bias: 0.05894351377596598}
      swing_knee: {phi_k_sw: 0.19150701012662338, dphi_k_sw: 0.035113161056861006, bias: -0.18821389255258944}
      stance_ankle: {phi_b: 0.09092202989461373, phi_k_st: -0.003326886296595302, phi_a_st: 0.1652911650175354, phi_a_sw: 0.15585029530991443, dphi_t_st: 0.0657322109540694, dphi_il: 0.10134737047449603, dphi_k_st: -0.0968412405643932, dphi_a_st: 0.025548956808365247, dphi_a_sw: 0.031151408059119992, bias: -0.4067614649300898}
      swing_ankle: {phi_a_sw: 0.07016756106787983, dphi_a_sw: 0.1818460774917245, bias: 0.02400260398618729}
      hip_adduction: {phi_a_st: 0.01949540932797343, dphi_a_st: 0.059448114100564005, phi_roll: 0.053745456342844514, phi_yaw: -0.07209977535352362, phi_add: 0.1681641628445095, dphi_roll: 0.41162502559733744, dphi_yaw: 0.08638648060199947, dphi_add: -0.013318574465497756, bias: 0.17022658858889866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432076230511968, inter_leg: 1.083422710428193, stance_knee: 0.9967024435358023, swing_knee: 1.0844348159448913, stance_ankle: 0.9649838656595121, swing_ankle: 0.9381888593830349, hip_adduction: 1.059731637471388}
    pd_gains:
      upper_body: {kp: 36.7461112292203, kd: 1.1310897277984917}
      inter_leg: {kp: 28.174390315460784, kd: 0.25650993346176393}
      stance_knee: {kp: 39.5949933020709, kd: 1.1219538323462641}
      swing_knee: {kp: 2.5608085347313523, kd: 0.045750770724626334}
      stance_ankle: {kp: 34.33062056805488, kd: 0.42158351256340987}
      swing_ankle: {kp: 6.612046077460753, kd: 0.3976807915691149}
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
      upper_body: {phi_b: 0.12410303773381288, phi_a_st: 0.06667908015819851, dphi_b: -0.1833920985434724, dphi_k_st: 0.16568316989015647, dphi_k_sw: 0.06969015283918552, dphi_a_st: 0.03472071716034428, bias: -0.2461395588116316}
      inter_leg: {phi_t_st: 0.20317021364804091, phi_il: -0.0876505252305146, phi_k_st: 0.05873204313155326, phi_k_sw: -0.12161345261193038, phi_a_st: 0.11919679498135755, dphi_il: -0.3691113145367687, bias: 0.7916474489795688}
      stance_knee: {phi_k_st: -0.05149398142677639, dphi_k_st: -0.021830720509355354, bias: 0.045835737207367444}
      swing_knee: {phi_k_sw: 0.1736344252318726, dphi_k_sw: 0.025438235991825518, bias: -0.19458441072298363}
      stance_ankle: {phi_b: 0.08200429699700688, phi_k_st: 0.011055339399623918, phi_a_st: 0.16030261300877316, phi_a_sw: 0.15879398952254947, dphi_t_st: 0.07641797187644686, dphi_il: 0.09642364867829188, dphi_k_st: -0.08503505273860512, dphi_a_st: 0.029407776957772285, dphi_a_sw: 0.03384355235914187, bias: -0.40277537316241513}
      swing_ankle: {phi_a_sw: 0.08174533171360392, dphi_a_sw: 0.14790296241038225, bias: 0.009968421318726273}
      hip_adduction: {phi_a_st: 0.047526590537007016, dphi_a_st: 0.052789920983735625, phi_roll: 0.051842902896290614, phi_yaw: -0.07254919321469959, phi_add: 0.1733928334473535, dphi_roll: 0.41134083386640535, dphi_yaw: 0.06163477005551149, dphi_add: 0.015859901265510186, bias: 0.1457928616586792}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358854269740217, inter_leg: 1.064370968749403, stance_knee: 1.0380769935165373, swing_knee: 1.0625614203197875, stance_ankle: 0.9691061937001885, swing_ankle: 0.9331266174231542, hip_adduction: 1.0256292198398067}
    pd_gains:
      upper_body: {kp: 36.757262017604305, kd: 1.1000526085480045}
      inter_leg: {kp: 28.1185447855907, kd: 0.22917284138145358}
      stance_knee: {kp: 39.61024116533769, kd: 1.053086369864229}
      swing_knee: {kp: 2.5555184501431634, kd: 0.04860403032758455}
      stance_ankle: {kp: 34.33824208394959, kd: 0.42186318908498377}
      swing_ankle: {kp: 6.627305216294283, kd: 0.3976530411891796}
      hip_adduction: {kp: 15.618439885036514, kd: 1.1511742369869291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12545517256979666, phi_a_st: 0.055432537940952015, dphi_b: -0.2045965133143891, dphi_k_st: 0.12186840841984979, dphi_k_sw: 0.07693437963855634, dphi_a_st: 0.03946114556558472, bias: -0.27745544132489697}
      inter_leg: {phi_t_st: 0.18404497867329242, phi_il: -0.06027998925321666, phi_k_st: 0.032391300213836474, phi_k_sw: -0.10919177476332574, phi_a_st: 0.1423027391337715, dphi_il: -0.4325107628063218, bias: 0.8067694344435143}
      stance_knee: {phi_k_st: -0.04383208698545619, dphi_k_st: -0.016923401377050402, bias: 0.028468033108274747}
      swing_knee: {phi_k_sw: 0.1167629634501682, dphi_k_sw: 0.033351871476458864, bias: -0.24207893455244106}
      stance_ankle: {phi_b: 0.09646919740732768, phi_k_st: -0.016122062765003123, phi_a_st: 0.175509534663025, phi_a_sw: 0.14705350132859596, dphi_t_st: 0.06328821219885332, dphi_il: 0.09289518775052566, dphi_k_st: -0.089301754977052, dphi_a_st: 0.027396011584033, dphi_a_sw: 0.004301225488959461, bias: -0.40130585131143554}
      swing_ankle: {phi_a_sw: 0.07290728124232783, dphi_a_sw: 0.15407915087610194, bias: 0.03545142085211792}
      hip_adduction: {phi_a_st: 0.07977477929696676, dphi_a_st: 0.08472677568803162, phi_roll: 0.042956236393414914, phi_yaw: -0.06190403275060066, phi_add: 0.17386676626335776, dphi_roll: 0.3663046309665874, dphi_yaw: 0.05348374772662067, dphi_add: -0.030243956342960093, bias: 0.16743485958000295}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454149159365571, inter_leg: 1.0825568587368914, stance_knee: 0.9975664777854266, swing_knee: 1.0639696744502998, stance_ankle: 0.9734232215885783, swing_ankle: 0.9400782585882131, hip_adduction: 1.0591794167672977}
    pd_gains:
      upper_body: {kp: 36.767100986990805, kd: 1.121285733529773}
      inter_leg: {kp: 28.161006865327327, kd: 0.25524437734142763}
      stance_knee: {kp: 39.5932474446664, kd: 1.1063517488503576}
      swing_knee: {kp: 2.5681680382479897, kd: 0.03878706828505813}
      stance_ankle: {kp: 34.321545282287666, kd: 0.4195089910165307}
      swing_ankle: {kp: 6.697400101101427, kd: 0.3962191200203411}
      hip_adduction: {kp: 15.636969071381559, kd: 1.1581509010159161}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09689049886485147, phi_a_st: 0.06745928258819489, dphi_b: -0.15836995389028213, dphi_k_st: 0.17945064630244492, dphi_k_sw: 0.06837899654267306, dphi_a_st: 0.031542773994821506, bias: -0.24334119135959206}
      inter_leg: {phi_t_st: 0.20122724727319527, phi_il: -0.0802697067850467, phi_k_st: 0.06346813147195887, phi_k_sw: -0.13923843256243082, phi_a_st: 0.12021627058667804, dphi_il: -0.3959863970020321, bias: 0.7873506430212451}
      stance_knee: {phi_k_st: -0.019778589118222507, dphi_k_st: -0.016962278759165554, bias: 0.03851892729954978}
      swing_knee: {phi_k_sw: 0.12382111776364789, dphi_k_sw: 0.02308444835250948, bias: -0.24383748437668218}
      stance_ankle: {phi_b: 0.0758400887104839, phi_k_st: 0.015609947802573423, phi_a_st: 0.15323986765590727, phi_a_sw: 0.16190689708168332, dphi_t_st: 0.05540385431421738, dphi_il: 0.09605595013446278, dphi_k_st: -0.09090136837584899, dphi_a_st: 0.05238159177532061, dphi_a_sw: 0.012013958061158826, bias: -0.4115440208378233}
      swing_ankle: {phi_a_sw: 0.0668144703281827, dphi_a_sw: 0.18039046385801202, bias: 0.025318232314716322}
      hip_adduction: {phi_a_st: 0.06803573745930282, dphi_a_st: 0.05681573244985649, phi_roll: 0.05364057240162883, phi_yaw: -0.09504495660308536, phi_add: 0.18646234718861865, dphi_roll: 0.4051302656629148, dphi_yaw: 0.08635549381081116, dphi_add: 0.0064167418486563346, bias: 0.14570167155270622}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340339632527533, inter_leg: 1.0576371736568266, stance_knee: 1.030903948932435, swing_knee: 1.0694269205152624, stance_ankle: 0.9932441087819524, swing_ankle: 0.9393203421659481, hip_adduction: 1.0573846118265195}
    pd_gains:
      upper_body: {kp: 36.747935210011725, kd: 1.1167650024476945}
      inter_leg: {kp: 28.144960184939613, kd: 0.2365632316050202}
      stance_knee: {kp: 39.623340196052425, kd: 1.0880498542764008}
      swing_knee: {kp: 2.58177993993634, kd: 0.043737979338342274}
      stance_ankle: {kp: 34.350002388976236, kd: 0.41972151902434424}
      swing_ankle: {kp: 6.616704532969335, kd: 0.40325609418596836}
      hip_adduction: {kp: 15.606801478766359, kd: 1.1637010596921378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10371556249702536, phi_a_st: 0.051607134560140745, dphi_b: -0.15959517754665564, dphi_k_st: 0.17765522095357883, dphi_k_sw: 0.09368624108285041, dphi_a_st: 0.035442195846859745, bias: -0.28436954604323716}
      inter_leg: {phi_t_st: 0.17503404129358355, phi_il: -0.08752230986861083, phi_k_st: 0.04049900383540448, phi_k_sw: -0.1248123174887478, phi_a_st: 0.11704220561914981, dphi_il: -0.4311470212789785, bias: 0.8079320766726711}
      stance_knee: {phi_k_st: -0.030919844763829623, dphi_k_st: -0.01318999209998158, bias: 0.033221390327312}
      swing_knee: {phi_k_sw: 0.11762484855139181, dphi_k_sw: 0.01487029290769809, bias: -0.17764753098776162}
      stance_ankle: {phi_b: 0.09481124562541846, phi_k_st: 0.002164306016526555, phi_a_st: 0.16885761689950396, phi_a_sw: 0.13971345444174038, dphi_t_st: 0.0648236362316943, dphi_il: 0.09157727042241319, dphi_k_st: -0.11738839703135479, dphi_a_st: 0.01590919570655602, dphi_a_sw: 0.02035630621277453, bias: -0.4058490014472027}
      swing_ankle: {phi_a_sw: 0.033739904453801116, dphi_a_sw: 0.16633154211488835, bias: 0.02934754520903365}
      hip_adduction: {phi_a_st: 0.07998281524346819, dphi_a_st: 0.07933561531829265, phi_roll: 0.06862332909194035, phi_yaw: -0.06264743390892981, phi_add: 0.15656774588510575, dphi_roll: 0.3715040510128916, dphi_yaw: 0.06254078069985136, dphi_add: -0.02500418326472222, bias: 0.16540711065604913}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372556414262495, inter_leg: 1.0841113328073986, stance_knee: 0.989118192789272, swing_knee: 1.05438153572393, stance_ankle: 0.9720415411863532, swing_ankle: 0.8762944583524714, hip_adduction: 1.0500610535541313}
    pd_gains:
      upper_body: {kp: 36.75851417220302, kd: 1.1212055132242909}
      inter_leg: {kp: 28.174978092614744, kd: 0.24816521911347292}
      stance_knee: {kp: 39.62573798307495, kd: 1.1145024563483987}
      swing_knee: {kp: 2.562749432769571, kd: 0.04781826148342554}
      stance_ankle: {kp: 34.32553415940064, kd: 0.4124589814537221}
      swing_ankle: {kp: 6.662897283059422, kd: 0.403918521435192}
      hip_adduction: {kp: 15.647718788233144, kd: 1.1614348251971858}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09960061797702872, phi_a_st: 0.06617191854135542, dphi_b: -0.16372913850589954, dphi_k_st: 0.17186778443215983, dphi_k_sw: 0.07319587425171947, dphi_a_st: 0.03565588119551774, bias: -0.2465702023826737}
      inter_leg: {phi_t_st: 0.20627085365563713, phi_il: -0.08507912161038549, phi_k_st: 0.038603220923884865, phi_k_sw: -0.11108148397114345, phi_a_st: 0.13800720928979912, dphi_il: -0.3795515354790374, bias: 0.7880230799163334}
      stance_knee: {phi_k_st: -0.0317382078847335, dphi_k_st: -0.025523177912511182, bias: 0.053689608030835834}
      swing_knee: {phi_k_sw: 0.18182727276595043, dphi_k_sw: 0.02351958510145066, bias: -0.20132966290311052}
      stance_ankle: {phi_b: 0.07920569898619043, phi_k_st: 0.0074236610691638645, phi_a_st: 0.14907583377572284, phi_a_sw: 0.15693984974073308, dphi_t_st: 0.037292777742208856, dphi_il: 0.0916393954275665, dphi_k_st: -0.08039647270006267, dphi_a_st: 0.03195130585554283, dphi_a_sw: 0.02230196532244667, bias: -0.41074353821219345}
      swing_ankle: {phi_a_sw: 0.0534282085317359, dphi_a_sw: 0.14382345737814226, bias: 0.03622809588617051}
      hip_adduction: {phi_a_st: 0.0781307195651781, dphi_a_st: 0.03541048422862654, phi_roll: 0.06013655518788293, phi_yaw: -0.07758549871685647, phi_add: 0.1589847412746157, dphi_roll: 0.39492496482775435, dphi_yaw: 0.08973039782110208, dphi_add: 0.020632674034686174, bias: 0.1586396242443992}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568801023038068, inter_leg: 1.0694780928646488, stance_knee: 1.027792081979894, swing_knee: 1.0613238612715223, stance_ankle: 0.9930344617965492, swing_ankle: 0.9170355912340384, hip_adduction: 1.014881425427392}
    pd_gains:
      upper_body: {kp: 36.7245864169724, kd: 1.1254003084525945}
      inter_leg: {kp: 28.113235942407655, kd: 0.2578899021528512}
      stance_knee: {kp: 39.61690294711966, kd: 1.1184059703384361}
      swing_knee: {kp: 2.6301301419195293, kd: 0.060263949121339574}
      stance_ankle: {kp: 34.35506043444334, kd: 0.42952402911790266}
      swing_ankle: {kp: 6.680110088830852, kd: 0.4347297309226383}
      hip_adduction: {kp: 15.564032667895468, kd: 1.1682036257495982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09317056099830959, phi_a_st: 0.07042124133203548, dphi_b: -0.1688742977155216, dphi_k_st: 0.1514032191593045, dphi_k_sw: 0.08394080090782996, dphi_a_st: 0.027663989816462703, bias: -0.2899748388295286}
      inter_leg: {phi_t_st: 0.18669412832267532, phi_il: -0.08588641602360231, phi_k_st: 0.04107047716802892, phi_k_sw: -0.12059171630297409, phi_a_st: 0.14475376195576306, dphi_il: -0.3913884012297429, bias: 0.802454262394742}
      stance_knee: {phi_k_st: -0.04817340097526586, dphi_k_st: 0.04038363507688989, bias: 0.0469273127715405}
      swing_knee: {phi_k_sw: 0.1839945774220806, dphi_k_sw: 0.004276313903189504, bias: -0.18418174152256359}
      stance_ankle: {phi_b: 0.09173761248541296, phi_k_st: 0.011081127723478742, phi_a_st: 0.16500617372491275, phi_a_sw: 0.15820521729148124, dphi_t_st: 0.044030334962121456, dphi_il: 0.1108997608796259, dphi_k_st: -0.08649711753639465, dphi_a_st: 0.01564886628906131, dphi_a_sw: 0.01655916339186387, bias: -0.41229235351588867}
      swing_ankle: {phi_a_sw: 0.04378202574427908, dphi_a_sw: 0.16093143638825688, bias: 0.035963088609785365}
      hip_adduction: {phi_a_st: 0.03438416648731828, dphi_a_st: 0.04880153098018387, phi_roll: 0.0438961573564406, phi_yaw: -0.08627932876057723, phi_add: 0.16348654112455827, dphi_roll: 0.4088904459012149, dphi_yaw: 0.060663689262826156, dphi_add: -0.003055687532297858, bias: 0.16451476641483279}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9547037275190419, inter_leg: 1.0168850332027755, stance_knee: 0.983495234568284, swing_knee: 1.0546389374154361, stance_ankle: 0.9801662055267594, swing_ankle: 0.8751890856031439, hip_adduction: 1.041862442695892}
    pd_gains:
      upper_body: {kp: 36.777401471548075, kd: 1.0772250853362524}
      inter_leg: {kp: 28.17237841209189, kd: 0.25823347519245893}
      stance_knee: {kp: 39.61436750207604, kd: 1.0804796719209322}
      swing_knee: {kp: 2.5805914784524338, kd: 0.040207349888610584}
      stance_ankle: {kp: 34.347045728259154, kd: 0.421882306655304}
      swing_ankle: {kp: 6.630790023883742, kd: 0.3538374526891601}
      hip_adduction: {kp: 15.611499194500773, kd: 1.1509203125128722}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11121406316891776, phi_a_st: 0.05887001751423938, dphi_b: -0.1508452500130374, dphi_k_st: 0.16632044896295406, dphi_k_sw: 0.08096085589684644, dphi_a_st: 0.053464799236812216, bias: -0.24828627985917662}
      inter_leg: {phi_t_st: 0.19178340025316393, phi_il: -0.08920326214003534, phi_k_st: 0.036543530243124636, phi_k_sw: -0.11155796909972891, phi_a_st: 0.12354656493550865, dphi_il: -0.39174831557228673, bias: 0.8107412046889685}
      stance_knee: {phi_k_st: -0.03750391645993185, dphi_k_st: -0.005784650589242147, bias: 0.05721877255125228}
      swing_knee: {phi_k_sw: 0.13459442230793636, dphi_k_sw: 0.005306475393940218, bias: -0.1772278891174647}
      stance_ankle: {phi_b: 0.11282934222908877, phi_k_st: 0.004354881847530554, phi_a_st: 0.16084009946935587, phi_a_sw: 0.18753305253506358, dphi_t_st: 0.05160059624062435, dphi_il: 0.0979580174624368, dphi_k_st: -0.1141776755342998, dphi_a_st: 0.02656736236083207, dphi_a_sw: 0.04162649631109929, bias: -0.4076000196304485}
      swing_ankle: {phi_a_sw: 0.02299424200710243, dphi_a_sw: 0.16125146486564815, bias: 0.03793948145206673}
      hip_adduction: {phi_a_st: 0.03017078083088803, dphi_a_st: 0.05195066390770685, phi_roll: 0.05982616822051559, phi_yaw: -0.06710751473275064, phi_add: 0.14901732592894196, dphi_roll: 0.3816764147056938, dphi_yaw: 0.11970313226422968, dphi_add: -0.030784623952320525, bias: 0.15221227932455006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457135769768392, inter_leg: 1.0283355990142855, stance_knee: 0.9969337905470372, swing_knee: 1.050599698290596, stance_ankle: 0.9758955321123096, swing_ankle: 0.9404238788813163, hip_adduction: 1.0582943723408769}
    pd_gains:
      upper_body: {kp: 36.74728623307427, kd: 1.1306442970313297}
      inter_leg: {kp: 28.167395716747787, kd: 0.2450716990373821}
      stance_knee: {kp: 39.6023729236504, kd: 1.1157916243708972}
      swing_knee: {kp: 2.5516030888603445, kd: 0.06390627828493134}
      stance_ankle: {kp: 34.329067147128676, kd: 0.41116285386276147}
      swing_ankle: {kp: 6.662479275753279, kd: 0.40317303611381994}
      hip_adduction: {kp: 15.634316945349656, kd: 1.162188160659638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09147218291395506, phi_a_st: 0.053210584444193756, dphi_b: -0.15060919193631422, dphi_k_st: 0.17837971489144996, dphi_k_sw: 0.07122241286136091, dphi_a_st: 0.040159068342437106, bias: -0.24500924238992716}
      inter_leg: {phi_t_st: 0.20270105854707243, phi_il: -0.0828547278526988, phi_k_st: 0.04477607367965012, phi_k_sw: -0.12434446824228026, phi_a_st: 0.13047682721619663, dphi_il: -0.37406915386098555, bias: 0.7881752119328553}
      stance_knee: {phi_k_st: -0.03691556766067572, dphi_k_st: -0.031025247775263776, bias: 0.043307352502723266}
      swing_knee: {phi_k_sw: 0.17896983520544005, dphi_k_sw: 0.02192416030390028, bias: -0.2504326999743732}
      stance_ankle: {phi_b: 0.0815001599195057, phi_k_st: 0.002711428386717297, phi_a_st: 0.14569729605440096, phi_a_sw: 0.15935041007211487, dphi_t_st: 0.0814205562789516, dphi_il: 0.0909223005415326, dphi_k_st: -0.07972920935109946, dphi_a_st: 0.030589038788851844, dphi_a_sw: 0.02034398685575929, bias: -0.39727203158864044}
      swing_ankle: {phi_a_sw: 0.061736901434361106, dphi_a_sw: 0.15117961252762754, bias: 0.021010502940951158}
      hip_adduction: {phi_a_st: 0.07094460977799458, dphi_a_st: 0.052688171594665045, phi_roll: 0.05577227097983526, phi_yaw: -0.09003213711675012, phi_add: 0.16424840950607605, dphi_roll: 0.40382324851727563, dphi_yaw: 0.08713050604530694, dphi_add: 0.011122790944822773, bias: 0.14431207021494563}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9511481920706414, inter_leg: 1.01562328250249, stance_knee: 0.993620920138505, swing_knee: 1.0466672554894683, stance_ankle: 0.9795611402735948, swing_ankle: 0.9342714665436154, hip_adduction: 1.0609413255703954}
    pd_gains:
      upper_body: {kp: 36.75030118083126, kd: 1.136063927559416}
      inter_leg: {kp: 28.174037727872832, kd: 0.23422386343440643}
      stance_knee: {kp: 39.60038216883423, kd: 1.1133525507623006}
      swing_knee: {kp: 2.625706439966226, kd: 0.04503501150360104}
      stance_ankle: {kp: 34.31442757463704, kd: 0.4562708226893791}
      swing_ankle: {kp: 6.6799661330859585, kd: 0.416831221594006}
      hip_adduction: {kp: 15.575247250684955, kd: 1.1551579055688022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10371586814657445, phi_a_st: 0.06882441777597671, dphi_b: -0.14908254484845967, dphi_k_st: 0.180180107630508, dphi_k_sw: 0.06119684275804942, dphi_a_st: 0.038623210247402, bias: -0.29629093677042057}
      inter_leg: {phi_t_st: 0.19557592412644914, phi_il: -0.061931937558936466, phi_k_st: 0.016553521899057216, phi_k_sw: -0.12413211267753275, phi_a_st: 0.15095014434821047, dphi_il: -0.39592801511442016, bias: 0.8195407038993846}
      stance_knee: {phi_k_st: -0.033630851241929646, dphi_k_st: -0.019942207014848015, bias: 0.04932458008361139}
      swing_knee: {phi_k_sw: 0.1783783478197113, dphi_k_sw: 0.010790003395067445, bias: -0.19020472074037617}
      stance_ankle: {phi_b: 0.08402105336821174, phi_k_st: 0.013248473710333525, phi_a_st: 0.16501359331326532, phi_a_sw: 0.1604962473609772, dphi_t_st: 0.0720516281375704, dphi_il: 0.08305466182468821, dphi_k_st: -0.07553635331885478, dphi_a_st: 0.038349582562125256, dphi_a_sw: 0.028586229892632473, bias: -0.3982376636527021}
      swing_ankle: {phi_a_sw: 0.03902615296860644, dphi_a_sw: 0.16863778222638492, bias: 0.030450709198136992}
      hip_adduction: {phi_a_st: 0.06383115737760812, dphi_a_st: 0.057146701065074926, phi_roll: 0.055017217889408006, phi_yaw: -0.07939500351604975, phi_add: 0.15052715076737494, dphi_roll: 0.41400262170723234, dphi_yaw: 0.07596505945722544, dphi_add: 0.008407467181249871, bias: 0.18477323788946226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379225508581107, inter_leg: 1.0439057076360048, stance_knee: 0.9857033159943713, swing_knee: 1.0719251275905652, stance_ankle: 0.9833725927260208, swing_ankle: 0.9392790098246266, hip_adduction: 1.0164007673118487}
    pd_gains:
      upper_body: {kp: 36.75874541317816, kd: 1.099088708639174}
      inter_leg: {kp: 28.163247350421898, kd: 0.25012699764582413}
      stance_knee: {kp: 39.66118785615163, kd: 1.0706720963310237}
      swing_knee: {kp: 2.5724027609766216, kd: 0.05477851107332379}
      stance_ankle: {kp: 34.32866808769786, kd: 0.42300616677791364}
      swing_ankle: {kp: 6.659318991232026, kd: 0.4173838905999986}
      hip_adduction: {kp: 15.650743004784784, kd: 1.1086203727446928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1203726571465534, phi_a_st: 0.06820751250172079, dphi_b: -0.17724385713100707, dphi_k_st: 0.17853876548770015, dphi_k_sw: 0.07346409364236234, dphi_a_st: 0.05028332550738454, bias: -0.2836661706866542}
      inter_leg: {phi_t_st: 0.19675751265498936, phi_il: -0.09073019675890752, phi_k_st: 0.0338492968332583, phi_k_sw: -0.09977933495099683, phi_a_st: 0.16000071116877473, dphi_il: -0.42732323659397997, bias: 0.8130344440809939}
      stance_knee: {phi_k_st: -0.03284099002329112, dphi_k_st: -0.022122318530017022, bias: 0.046573884663843865}
      swing_knee: {phi_k_sw: 0.12140576583830988, dphi_k_sw: 0.014341628134845593, bias: -0.172383023868949}
      stance_ankle: {phi_b: 0.07891386484682812, phi_k_st: -0.018623784916754146, phi_a_st: 0.16290904973480563, phi_a_sw: 0.1654530417027245, dphi_t_st: 0.03995263526516984, dphi_il: 0.09765106343937627, dphi_k_st: -0.11971130140285578, dphi_a_st: 0.03184352042864837, dphi_a_sw: 0.034056863964731746, bias: -0.41092739834701864}
      swing_ankle: {phi_a_sw: 0.03540482160756896, dphi_a_sw: 0.19483357877885127, bias: 0.03491020137876171}
      hip_adduction: {phi_a_st: 0.05859623976841335, dphi_a_st: 0.03952103612973774, phi_roll: 0.0852904039273465, phi_yaw: -0.08842748609692054, phi_add: 0.16551500987243253, dphi_roll: 0.3552376466610629, dphi_yaw: 0.08205242597206117, dphi_add: -0.022726918567395272, bias: 0.1728097219478424}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9559418982471602, inter_leg: 1.058363850414424, stance_knee: 1.041820972376879, swing_knee: 1.0578572237321258, stance_ankle: 0.9863714201774153, swing_ankle: 0.9221536439112079, hip_adduction: 1.0503563031246326}
    pd_gains:
      upper_body: {kp: 36.76698563107343, kd: 1.0974798497420886}
      inter_leg: {kp: 28.16976460969145, kd: 0.24267506763074653}
      stance_knee: {kp: 39.609741476214644, kd: 1.101410997771514}
      swing_knee: {kp: 2.5533360062058645, kd: 0.038279595085262706}
      stance_ankle: {kp: 34.332061552158436, kd: 0.4336479968360681}
      swing_ankle: {kp: 6.608667270234911, kd: 0.3975779424292785}
      hip_adduction: {kp: 15.618526579061413, kd: 1.1452132827551984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10713098105261372, phi_a_st: 0.05852475130297633, dphi_b: -0.16791324887204798, dphi_k_st: 0.1492748537404416, dphi_k_sw: 0.0808292584170125, dphi_a_st: 0.04294377115055083, bias: -0.2773419345212056}
      inter_leg: {phi_t_st: 0.17845542727910502, phi_il: -0.08572767486972478, phi_k_st: 0.03044894689436536, phi_k_sw: -0.12750250249793424, phi_a_st: 0.14526919641089606, dphi_il: -0.43437322193196226, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.05435738003089613, dphi_k_st: 0.01810107754981104, bias: 0.06122452473245387}
      swing_knee: {phi_k_sw: 0.1558865984983436, dphi_k_sw: 0.03159317600254273, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.1002989959021886, phi_k_st: 0.0015941191821940114, phi_a_st: 0.14152348530337597, phi_a_sw: 0.13372188889208933, dphi_t_st: 0.06667560639615788, dphi_il: 0.10341357814351697, dphi_k_st: -0.09653413454087721, dphi_a_st: 0.028319771040351913, dphi_a_sw: 0.027994760467076156, bias: -0.394831509475289}
      swing_ankle: {phi_a_sw: 0.047788837076716564, dphi_a_sw: 0.15036845652058198, bias: 0.016351387100566897}
      hip_adduction: {phi_a_st: 0.0957166142515552, dphi_a_st: 0.045985575627674795, phi_roll: 0.04145644474432165, phi_yaw: -0.06793437790202482, phi_add: 0.17449749605041692, dphi_roll: 0.40681069331494835, dphi_yaw: 0.08457322078685565, dphi_add: -0.02989518701647221, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400555503739617, inter_leg: 1.0731122279723857, stance_knee: 1.0124233996289722, swing_knee: 1.0411376419795932, stance_ankle: 0.9648594516159328, swing_ankle: 0.8801641962687947, hip_adduction: 1.0276811511346917}
    pd_gains:
      upper_body: {kp: 36.749043104311625, kd: 1.1250543344905324}
      inter_leg: {kp: 28.141288329553966, kd: 0.27546615022268894}
      stance_knee: {kp: 39.62117041352839, kd: 1.0964472960499172}
      swing_knee: {kp: 2.5469595791765105, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.338993424996296, kd: 0.43280370425028336}
      swing_ankle: {kp: 6.615441880641447, kd: 0.40117330648077953}
      hip_adduction: {kp: 15.654230168309333, kd: 1.1621456363587026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1302512465444616, phi_a_st: 0.05108310461370623, dphi_b: -0.168481365442394, dphi_k_st: 0.16964223345539062, dphi_k_sw: 0.08502204270596068, dphi_a_st: 0.03350010125369427, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.22493554553910697, phi_il: -0.07033543047437303, phi_k_st: 0.044212853911318815, phi_k_sw: -0.11403825748883518, phi_a_st: 0.13105128296274945, dphi_il: -0.40779874340716554, bias: 0.8144207463320606}
      stance_knee: {phi_k_st: -0.052479559287159847, dphi_k_st: -0.002080818091157375, bias: 0.046338743510285246}
      swing_knee: {phi_k_sw: 0.16963620046928016, dphi_k_sw: 0.025462457153762517, bias: -0.18444608366327947}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: 0.0007218440976680777, phi_a_st: 0.1494476851021674, phi_a_sw: 0.15065843571760487, dphi_t_st: 0.06312044415257773, dphi_il: 0.11162556522242909, dphi_k_st: -0.10845273581616101, dphi_a_st: 0.022618921168476865, dphi_a_sw: 0.005007575438629029, bias: -0.39961222277213415}
      swing_ankle: {phi_a_sw: 0.06815246517781842, dphi_a_sw: 0.1607345740931454, bias: 0.029777448298452285}
      hip_adduction: {phi_a_st: 0.01017586689796103, dphi_a_st: 0.03654733909283836, phi_roll: 0.05094029477097515, phi_yaw: -0.07819453000298687, phi_add: 0.16044414923157585, dphi_roll: 0.3674680967182825, dphi_yaw: 0.11594370545057645, dphi_add: -0.024822534171107493, bias: 0.15739902503041503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9512727716634581, inter_leg: 1.0333447853148459, stance_knee: 0.9860991838391606, swing_knee: 1.0412939452328318, stance_ankle: 0.9637703888992901, swing_ankle: 0.9397276201937734, hip_adduction: 1.0562819042383875}
    pd_gains:
      upper_body: {kp: 36.75389730494423, kd: 1.1306571733627726}
      inter_leg: {kp: 28.171849191823046, kd: 0.2535165835051397}
      stance_knee: {kp: 39.64082971053905, kd: 1.1143119016798262}
      swing_knee: {kp: 2.6259477510551643, kd: 0.03586348229481407}
      stance_ankle: {kp: 34.33753437183728, kd: 0.430086758117518}
      swing_ankle: {kp: 6.663678922103685, kd: 0.4017315570445887}
      hip_adduction: {kp: 15.679991601824897, kd: 1.1623925427255943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09501699834127571, phi_a_st: 0.05446876358770404, dphi_b: -0.16315953419798962, dphi_k_st: 0.1761221033738989, dphi_k_sw: 0.08338432191292779, dphi_a_st: 0.033545210333086585, bias: -0.2409638260469018}
      inter_leg: {phi_t_st: 0.22103778119777887, phi_il: -0.065199948339827, phi_k_st: 0.04554478393802106, phi_k_sw: -0.13271969508889825, phi_a_st: 0.1274219824427857, dphi_il: -0.40940504635182373, bias: 0.8133336060595758}
      stance_knee: {phi_k_st: -0.04375738029141478, dphi_k_st: -0.02749997060607444, bias: 0.046621488804977816}
      swing_knee: {phi_k_sw: 0.17035673402902518, dphi_k_sw: 0.023962652801323127, bias: -0.2438958284715466}
      stance_ankle: {phi_b: 0.08116487167101552, phi_k_st: 0.002355585539376352, phi_a_st: 0.15046239726346536, phi_a_sw: 0.15909395535929852, dphi_t_st: 0.08219394754289111, dphi_il: 0.09097719805538829, dphi_k_st: -0.13468398154991043, dphi_a_st: 0.017625722906089575, dphi_a_sw: 0.005741462461621679, bias: -0.40653334246764966}
      swing_ankle: {phi_a_sw: 0.07335857748203047, dphi_a_sw: 0.14526218632472124, bias: 0.033483628669046174}
      hip_adduction: {phi_a_st: 0.004749358225467027, dphi_a_st: 0.05673623976078034, phi_roll: 0.06095768809370817, phi_yaw: -0.086172819206284, phi_add: 0.1662171048441996, dphi_roll: 0.40120771439773534, dphi_yaw: 0.06344181173960335, dphi_add: 0.007515325319228033, bias: 0.16136688931303636}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438033808030842, inter_leg: 1.0731023147117984, stance_knee: 1.0056804430234059, swing_knee: 1.0393221571654685, stance_ankle: 0.9728552714637141, swing_ankle: 0.9366420861474147, hip_adduction: 1.020036141643988}
    pd_gains:
      upper_body: {kp: 36.76832814967955, kd: 1.0807556066144988}
      inter_leg: {kp: 28.153220686334123, kd: 0.25173980359001086}
      stance_knee: {kp: 39.63046449318221, kd: 1.0916329465258774}
      swing_knee: {kp: 2.6272703274232176, kd: 0.03726200353969047}
      stance_ankle: {kp: 34.32474938205184, kd: 0.41924750786921694}
      swing_ankle: {kp: 6.690475901989665, kd: 0.391914240590554}
      hip_adduction: {kp: 15.673160536643556, kd: 1.131762027800132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10821789083456627, phi_a_st: 0.08400516331141077, dphi_b: -0.1504008303884048, dphi_k_st: 0.15627408306036247, dphi_k_sw: 0.058184886757890734, dphi_a_st: 0.00854363715249809, bias: -0.25024077577141096}
      inter_leg: {phi_t_st: 0.20399076675681302, phi_il: -0.08098770755913541, phi_k_st: 0.06152870735436753, phi_k_sw: -0.13620169006074717, phi_a_st: 0.15046518676505619, dphi_il: -0.4388870321740326, bias: 0.833146146581034}
      stance_knee: {phi_k_st: -0.023371821865398726, dphi_k_st: -0.036543481938086736, bias: 0.05401650386486617}
      swing_knee: {phi_k_sw: 0.12093222914095726, dphi_k_sw: 0.03678513680174287, bias: -0.16401165438720203}
      stance_ankle: {phi_b: 0.09991982811001644, phi_k_st: 0.004473939732603379, phi_a_st: 0.1508478108051417, phi_a_sw: 0.14888277777769546, dphi_t_st: 0.051721299061845395, dphi_il: 0.09490419836940928, dphi_k_st: -0.09521921204329556, dphi_a_st: 0.04483719430522242, dphi_a_sw: 0.01697555411965985, bias: -0.399916685888908}
      swing_ankle: {phi_a_sw: 0.06390293190998642, dphi_a_sw: 0.18660737134883534, bias: 0.040199249667092395}
      hip_adduction: {phi_a_st: 0.027344449180179056, dphi_a_st: 0.039460935497064524, phi_roll: 0.05440700107969635, phi_yaw: -0.0775399488493547, phi_add: 0.1869981134432284, dphi_roll: 0.3829990687207012, dphi_yaw: 0.0855332323483104, dphi_add: -0.00354012642879256, bias: 0.1674951748938692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9802644216161321, inter_leg: 1.0478967984088452, stance_knee: 0.9930542246914333, swing_knee: 1.086786589308749, stance_ankle: 0.9728412881184134, swing_ankle: 0.9245610197355546, hip_adduction: 1.0357266670700707}
    pd_gains:
      upper_body: {kp: 36.71665476450684, kd: 1.1202274947370274}
      inter_leg: {kp: 28.14889882667513, kd: 0.2799131851412623}
      stance_knee: {kp: 39.63609103964924, kd: 1.071946170154802}
      swing_knee: {kp: 2.6157193890138126, kd: 0.064932158147199}
      stance_ankle: {kp: 34.33455556356834, kd: 0.4134047146336453}
      swing_ankle: {kp: 6.6955106253187475, kd: 0.4256819582185891}
      hip_adduction: {kp: 15.647272758745926, kd: 1.109973802346753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10455735364768697, phi_a_st: 0.09254436100895262, dphi_b: -0.19391329867883905, dphi_k_st: 0.13816630038330652, dphi_k_sw: 0.07029640276391932, dphi_a_st: 0.0393271177893046, bias: -0.2850823832575459}
      inter_leg: {phi_t_st: 0.19385270996998402, phi_il: -0.09181466759345727, phi_k_st: 0.06146011564271313, phi_k_sw: -0.10044805482874447, phi_a_st: 0.16144127461411567, dphi_il: -0.4109137044271443, bias: 0.8087197703379494}
      stance_knee: {phi_k_st: -0.022402514650501037, dphi_k_st: -0.00678885931622185, bias: 0.042739749090616876}
      swing_knee: {phi_k_sw: 0.13308758151124955, dphi_k_sw: -0.005524486339360157, bias: -0.25298590432610496}
      stance_ankle: {phi_b: 0.07394005632858254, phi_k_st: 0.004145406716378756, phi_a_st: 0.15744694886883373, phi_a_sw: 0.1604185292436631, dphi_t_st: 0.05833464035375575, dphi_il: 0.10168712092952883, dphi_k_st: -0.10146410185916518, dphi_a_st: 0.03260608452971612, dphi_a_sw: 0.03529474109756679, bias: -0.41679787780159405}
      swing_ankle: {phi_a_sw: 0.03219681351230019, dphi_a_sw: 0.19163989323688305, bias: 0.024851315182615803}
      hip_adduction: {phi_a_st: 0.05385812574378431, dphi_a_st: 0.05605478029270235, phi_roll: 0.06719306468349683, phi_yaw: -0.08581457766704274, phi_add: 0.1806892145591617, dphi_roll: 0.41632032771803845, dphi_yaw: 0.08771561696964714, dphi_add: 0.028585037742038424, bias: 0.17627027226218814}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567476268931286, inter_leg: 1.021738557460834, stance_knee: 1.0279733615895212, swing_knee: 1.0511792223255452, stance_ankle: 1.003020337088663, swing_ankle: 0.931364478855419, hip_adduction: 1.022294223600199}
    pd_gains:
      upper_body: {kp: 36.71905962059645, kd: 1.0719267969352189}
      inter_leg: {kp: 28.170704366126547, kd: 0.24673696125110836}
      stance_knee: {kp: 39.61275866848886, kd: 1.0952685469118553}
      swing_knee: {kp: 2.5582708753494083, kd: 0.041352812244268206}
      stance_ankle: {kp: 34.34222866403883, kd: 0.42932868628023796}
      swing_ankle: {kp: 6.60558586821922, kd: 0.3590607258839334}
      hip_adduction: {kp: 15.667754602960812, kd: 1.1075761079338335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14324594680881986, phi_a_st: 0.057565424028827104, dphi_b: -0.14986004690688007, dphi_k_st: 0.1495787401042104, dphi_k_sw: 0.0951244639952279, dphi_a_st: 0.027814619719066538, bias: -0.2529573211609051}
      inter_leg: {phi_t_st: 0.22054471215377847, phi_il: -0.07389533858813009, phi_k_st: 0.05951359781163586, phi_k_sw: -0.1195295300045922, phi_a_st: 0.13090005257918483, dphi_il: -0.40278170491730964, bias: 0.7961152738634537}
      stance_knee: {phi_k_st: -0.05918011374262707, dphi_k_st: -0.007412448653901381, bias: 0.051653534651679274}
      swing_knee: {phi_k_sw: 0.15927123704890134, dphi_k_sw: 0.033100069073646494, bias: -0.1738404373187477}
      stance_ankle: {phi_b: 0.11839727425299948, phi_k_st: -0.0032439646482383807, phi_a_st: 0.16324257898377031, phi_a_sw: 0.14916349019761319, dphi_t_st: 0.06203738005661877, dphi_il: 0.10540357558549178, dphi_k_st: -0.13225202170107142, dphi_a_st: 0.021874581622237568, dphi_a_sw: 0.02915097911568418, bias: -0.4041786256307598}
      swing_ankle: {phi_a_sw: 0.017572197389300992, dphi_a_sw: 0.15479938318159986, bias: 0.03717811317568292}
      hip_adduction: {phi_a_st: 0.01263119918674704, dphi_a_st: 0.04972631657287672, phi_roll: 0.059157853666463776, phi_yaw: -0.0703977198449133, phi_add: 0.15460703434705628, dphi_roll: 0.3739242313163497, dphi_yaw: 0.057950144360523766, dphi_add: -0.02472936110885765, bias: 0.15002583451257584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327858907580638, inter_leg: 1.0786221495299337, stance_knee: 1.0197561236571644, swing_knee: 1.0760486083176999, stance_ankle: 0.9863714201774153, swing_ankle: 0.9133626797504897, hip_adduction: 1.0503563031246326}
    pd_gains:
      upper_body: {kp: 36.771174866958205, kd: 1.1179930388064292}
      inter_leg: {kp: 28.16976460969145, kd: 0.24267506763074653}
      stance_knee: {kp: 39.594036199703744, kd: 1.090557504497869}
      swing_knee: {kp: 2.586633843558605, kd: 0.038279595085262706}
      stance_ankle: {kp: 34.3369422048103, kd: 0.41556325747672895}
      swing_ankle: {kp: 6.618299193539823, kd: 0.40274051263679966}
      hip_adduction: {kp: 15.576021517354548, kd: 1.1675881530856989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10440042753038697, phi_a_st: 0.05852475130297633, dphi_b: -0.16791324887204798, dphi_k_st: 0.16654227626100507, dphi_k_sw: 0.07577962067463571, dphi_a_st: 0.011431720625513602, bias: -0.30014216028242235}
      inter_leg: {phi_t_st: 0.17992973783539057, phi_il: -0.08572767486972478, phi_k_st: 0.06114010802757035, phi_k_sw: -0.12443248716495409, phi_a_st: 0.12676301950110772, dphi_il: -0.43437322193196226, bias: 0.7940704016471655}
      stance_knee: {phi_k_st: -0.05435738003089613, dphi_k_st: -0.027497188258927663, bias: 0.042185548422234286}
      swing_knee: {phi_k_sw: 0.12495115866866348, dphi_k_sw: 0.008315559998302186, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.09220797035360244, phi_k_st: -0.021117527184816128, phi_a_st: 0.14692325333416342, phi_a_sw: 0.14708172307310902, dphi_t_st: 0.06667560639615788, dphi_il: 0.08054821361887454, dphi_k_st: -0.11792503313973317, dphi_a_st: 0.032256611912191285, dphi_a_sw: 0.01878686588116417, bias: -0.40183723642500346}
      swing_ankle: {phi_a_sw: 0.030384311164555658, dphi_a_sw: 0.18167919089180656, bias: 0.016351387100566897}
      hip_adduction: {phi_a_st: 0.039297965332467204, dphi_a_st: 0.045985575627674795, phi_roll: 0.0467750082789158, phi_yaw: -0.07204825258085426, phi_add: 0.1599450461379729, dphi_roll: 0.3869954984967475, dphi_yaw: 0.07113201585832063, dphi_add: -0.00878641650962717, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9591018830270366, inter_leg: 1.0825912184349955, stance_knee: 1.0355373280871196, swing_knee: 1.0730475865426754, stance_ankle: 0.9912556878585758, swing_ankle: 0.9178078032104778, hip_adduction: 1.0103678909889755}
    pd_gains:
      upper_body: {kp: 36.734219583864586, kd: 1.1223993185598236}
      inter_leg: {kp: 28.10796680432107, kd: 0.2546001285030648}
      stance_knee: {kp: 39.61365016532937, kd: 1.1162888388755294}
      swing_knee: {kp: 2.633656779753946, kd: 0.04282437381657819}
      stance_ankle: {kp: 34.347201643625716, kd: 0.4405484434167978}
      swing_ankle: {kp: 6.6722770544617, kd: 0.43382749572507445}
      hip_adduction: {kp: 15.57354481854598, kd: 1.1722045944338702}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09369534628017823, phi_a_st: 0.0700076522749092, dphi_b: -0.1793628391315351, dphi_k_st: 0.15375588155866154, dphi_k_sw: 0.06254892650740734, dphi_a_st: 0.02566232121609724, bias: -0.29693850800861726}
      inter_leg: {phi_t_st: 0.18662470570179654, phi_il: -0.0752213214562836, phi_k_st: 0.032697246216828735, phi_k_sw: -0.12961410657374445, phi_a_st: 0.14885181035999276, dphi_il: -0.3895091960289627, bias: 0.8049589233959582}
      stance_knee: {phi_k_st: -0.052041385448399806, dphi_k_st: 0.04680868441513378, bias: 0.03845871389452049}
      swing_knee: {phi_k_sw: 0.1811944604434635, dphi_k_sw: 0.000408209427268256, bias: -0.186087530449773}
      stance_ankle: {phi_b: 0.09770397044401567, phi_k_st: 0.0015861223074535873, phi_a_st: 0.17253400727118448, phi_a_sw: 0.1515620644672502, dphi_t_st: 0.041032640637513516, dphi_il: 0.09914260263694442, dphi_k_st: -0.0950110057154115, dphi_a_st: 0.01564941719149074, dphi_a_sw: 0.016217625839614988, bias: -0.406657358989295}
      swing_ankle: {phi_a_sw: 0.04513261476162689, dphi_a_sw: 0.16027011579347333, bias: 0.042472248130813066}
      hip_adduction: {phi_a_st: 0.03174524761945628, dphi_a_st: 0.06580112935637847, phi_roll: 0.04521606607049846, phi_yaw: -0.07951238976996908, phi_add: 0.15563277816575347, dphi_roll: 0.403826211067593, dphi_yaw: 0.05313767802408902, dphi_add: -0.013562778653310726, bias: 0.1713999273019698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9685535193907692, inter_leg: 1.0168337970134438, stance_knee: 1.0283589131127235, swing_knee: 1.0554059683413346, stance_ankle: 1.0124495672837486, swing_ankle: 0.9377741977775246, hip_adduction: 1.0517701813356641}
    pd_gains:
      upper_body: {kp: 36.730192449890964, kd: 1.1157140841778452}
      inter_leg: {kp: 28.162749920736456, kd: 0.25920908772122153}
      stance_knee: {kp: 39.587881541066764, kd: 1.1040760931046436}
      swing_knee: {kp: 2.633371106758879, kd: 0.0321236029160847}
      stance_ankle: {kp: 34.293342886696955, kd: 0.45418595453573496}
      swing_ankle: {kp: 6.6111894899940715, kd: 0.42632646210416125}
      hip_adduction: {kp: 15.606689520810006, kd: 1.1735445463169973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10075081403398502, phi_a_st: 0.059846529861591086, dphi_b: -0.19133695773133405, dphi_k_st: 0.18173864013792473, dphi_k_sw: 0.07834002480134808, dphi_a_st: 0.021956537959669363, bias: -0.28899881716876225}
      inter_leg: {phi_t_st: 0.18923044333612715, phi_il: -0.07430152239470988, phi_k_st: 0.044323255829154355, phi_k_sw: -0.12268317010292178, phi_a_st: 0.13154138639180254, dphi_il: -0.3952537775549569, bias: 0.780371926647713}
      stance_knee: {phi_k_st: -0.027209558249434947, dphi_k_st: -0.019708053324657228, bias: 0.040076702160220586}
      swing_knee: {phi_k_sw: 0.12930368710897655, dphi_k_sw: 0.031217167484353985, bias: -0.18892436923104652}
      stance_ankle: {phi_b: 0.08700411902801483, phi_k_st: -0.0025818513479854985, phi_a_st: 0.17371627613080715, phi_a_sw: 0.1573342721052134, dphi_t_st: 0.05868163835337785, dphi_il: 0.11590958307538933, dphi_k_st: -0.0806906963609097, dphi_a_st: 0.03013278395562001, dphi_a_sw: 0.03184848455259652, bias: -0.4076686255677642}
      swing_ankle: {phi_a_sw: 0.01794281985620512, dphi_a_sw: 0.15728611204955095, bias: 0.025871231577906946}
      hip_adduction: {phi_a_st: 0.07318213448186768, dphi_a_st: 0.06369607676440794, phi_roll: 0.06676814024856155, phi_yaw: -0.06509932338412953, phi_add: 0.16086486550255408, dphi_roll: 0.407031133280064, dphi_yaw: 0.07415377580944549, dphi_add: -0.003804465881329136, bias: 0.16833783658642873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950983329676, inter_leg: 1.0799546058345477, stance_knee: 0.9923987828873378, swing_knee: 1.0457169756399256, stance_ankle: 0.967041214139173, swing_ankle: 0.8787549587593595, hip_adduction: 1.0238165972559135}
    pd_gains:
      upper_body: {kp: 36.75028493136691, kd: 1.1292049486162599}
      inter_leg: {kp: 28.14026351838191, kd: 0.27944135229403455}
      stance_knee: {kp: 39.63376665766899, kd: 1.0971746265887208}
      swing_knee: {kp: 2.627220852529578, kd: 0.04562021993581543}
      stance_ankle: {kp: 34.3247016077263, kd: 0.4198732586160101}
      swing_ankle: {kp: 6.612970667416763, kd: 0.3921273648907949}
      hip_adduction: {kp: 15.665165639682975, kd: 1.1596104934524976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12855851140194258, phi_a_st: 0.06747598143148834, dphi_b: -0.1541686267543285, dphi_k_st: 0.15402497827540657, dphi_k_sw: 0.06103913236797413, dphi_a_st: 0.0383503562630537, bias: -0.2468125679812813}
      inter_leg: {phi_t_st: 0.19803826281968806, phi_il: -0.08253721535129026, phi_k_st: 0.05981187913095643, phi_k_sw: -0.14132073199149073, phi_a_st: 0.1317468776501081, dphi_il: -0.4332640480297996, bias: 0.8136215995519276}
      stance_knee: {phi_k_st: -0.045864816970989986, dphi_k_st: -0.012123294549314701, bias: 0.05168651591725999}
      swing_knee: {phi_k_sw: 0.16995571840175883, dphi_k_sw: 0.0395743069005141, bias: -0.17088023754755544}
      stance_ankle: {phi_b: 0.09779825163496723, phi_k_st: 0.003673780851107424, phi_a_st: 0.14794005371903485, phi_a_sw: 0.1440775232402135, dphi_t_st: 0.0626442521962018, dphi_il: 0.09403950813110222, dphi_k_st: -0.09896037825433608, dphi_a_st: 0.031060545682951746, dphi_a_sw: 0.04173682929763632, bias: -0.40776635855257415}
      swing_ankle: {phi_a_sw: 0.0617629520326341, dphi_a_sw: 0.14625340975137407, bias: 0.024312553709637467}
      hip_adduction: {phi_a_st: 0.021024513058298812, dphi_a_st: 0.03492245143904913, phi_roll: 0.05122196388855521, phi_yaw: -0.07571294333553973, phi_add: 0.1794352282360879, dphi_roll: 0.39026065364622275, dphi_yaw: 0.12015044667877371, dphi_add: -0.01704899307284126, bias: 0.16159727185148454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9444353033025166, inter_leg: 1.0518384410929797, stance_knee: 1.041495447906155, swing_knee: 1.0945345543449656, stance_ankle: 0.9805161920785759, swing_ankle: 0.8894333116241226, hip_adduction: 1.0396028130231467}
    pd_gains:
      upper_body: {kp: 36.77890985121393, kd: 1.1190294542900356}
      inter_leg: {kp: 28.157145562866152, kd: 0.25372993735460353}
      stance_knee: {kp: 39.615139118399405, kd: 1.119759116911491}
      swing_knee: {kp: 2.6236271642430307, kd: 0.06693564860788226}
      stance_ankle: {kp: 34.32280624137416, kd: 0.4094551238521755}
      swing_ankle: {kp: 6.608281056690575, kd: 0.39803921729661323}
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
      upper_body: {phi_b: 0.10734428085730831, phi_a_st: 0.06441421581396127, dphi_b: -0.14620895790726415, dphi_k_st: 0.14706518116736655, dphi_k_sw: 0.058454613822113005, dphi_a_st: -0.012632852788191297, bias: -0.2989332963133476}
      inter_leg: {phi_t_st: 0.1969552575353362, phi_il: -0.069792626464302, phi_k_st: 0.06805554329420671, phi_k_sw: -0.12625254446314882, phi_a_st: 0.15318978450431825, dphi_il: -0.42649217835946307, bias: 0.8073914642424325}
      stance_knee: {phi_k_st: -0.034461646538555074, dphi_k_st: -0.02635643175754823, bias: 0.0496051058600819}
      swing_knee: {phi_k_sw: 0.12186618939162568, dphi_k_sw: 0.05515835736146225, bias: -0.23849006755772142}
      stance_ankle: {phi_b: 0.09991209197748051, phi_k_st: 0.0027748858256362897, phi_a_st: 0.14672997969228463, phi_a_sw: 0.16560242409993245, dphi_t_st: 0.05154976644821847, dphi_il: 0.11040652128625549, dphi_k_st: -0.07862532185977511, dphi_a_st: 0.028179191649235855, dphi_a_sw: 0.010125044232512193, bias: -0.39306931843791004}
      swing_ankle: {phi_a_sw: 0.09127164941250576, dphi_a_sw: 0.18664125952620658, bias: 0.022493928437047703}
      hip_adduction: {phi_a_st: 0.04299366585012382, dphi_a_st: 0.008093738248774213, phi_roll: 0.057759839901220106, phi_yaw: -0.06359149083219524, phi_add: 0.17218182341428906, dphi_roll: 0.4005268867314888, dphi_yaw: 0.07020973823590157, dphi_add: -0.021501973379572183, bias: 0.1596947922731421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454766274400069, inter_leg: 1.0616087203997049, stance_knee: 1.0309341470285718, swing_knee: 1.0684285078109006, stance_ankle: 0.9602277004533946, swing_ankle: 0.9098825948885938, hip_adduction: 1.026999121552348}
    pd_gains:
      upper_body: {kp: 36.73286678247994, kd: 1.116213991816704}
      inter_leg: {kp: 28.105032311150907, kd: 0.2594706009798124}
      stance_knee: {kp: 39.61419187100613, kd: 1.100008118392125}
      swing_knee: {kp: 2.623186878045825, kd: 0.05255646037287185}
      stance_ankle: {kp: 34.32994813192335, kd: 0.4182967779508657}
      swing_ankle: {kp: 6.681564610815526, kd: 0.3839518713010613}
      hip_adduction: {kp: 15.57388051930921, kd: 1.1541592980178526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10040111209795546, phi_a_st: 0.06132317067379418, dphi_b: -0.17449128612410905, dphi_k_st: 0.1693832156337907, dphi_k_sw: 0.06504593840636047, dphi_a_st: 0.02444122827739486, bias: -0.29002777254378553}
      inter_leg: {phi_t_st: 0.18321773067022532, phi_il: -0.09246125004815495, phi_k_st: 0.04217949825648988, phi_k_sw: -0.09075375292056254, phi_a_st: 0.14945086111045233, dphi_il: -0.43937754688611647, bias: 0.7976897340101093}
      stance_knee: {phi_k_st: -0.05359978179634699, dphi_k_st: -0.020698558463904216, bias: 0.03009246196525571}
      swing_knee: {phi_k_sw: 0.11950159317316561, dphi_k_sw: 0.0003743637797262499, bias: -0.20857666609890632}
      stance_ankle: {phi_b: 0.1002808595156162, phi_k_st: -0.027273013766472263, phi_a_st: 0.1575129969837459, phi_a_sw: 0.13419093032023366, dphi_t_st: 0.05048534798281384, dphi_il: 0.09923850268115035, dphi_k_st: -0.1012140419315593, dphi_a_st: 0.01749307176896875, dphi_a_sw: 0.01984078268139241, bias: -0.41351470885671887}
      swing_ankle: {phi_a_sw: 0.026486396010544335, dphi_a_sw: 0.15319697064902818, bias: 0.005350506711456803}
      hip_adduction: {phi_a_st: 0.07631066084493748, dphi_a_st: 0.044274017889128554, phi_roll: 0.08523988897727983, phi_yaw: -0.06491104044166102, phi_add: 0.15722361244777808, dphi_roll: 0.35645124691221464, dphi_yaw: 0.06605270171492891, dphi_add: -0.040753383468642615, bias: 0.16741999540438443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322340435874875, inter_leg: 1.0888605552080215, stance_knee: 1.029698244490596, swing_knee: 1.0604970628187478, stance_ankle: 0.9849149861564044, swing_ankle: 0.8726292912473441, hip_adduction: 1.0297813930170683}
    pd_gains:
      upper_body: {kp: 36.747221685095774, kd: 1.1160998530646087}
      inter_leg: {kp: 28.1411169622072, kd: 0.23013268092913186}
      stance_knee: {kp: 39.629360972804804, kd: 1.1127826309584639}
      swing_knee: {kp: 2.5801295077102555, kd: 0.06031477947402574}
      stance_ankle: {kp: 34.340832836179466, kd: 0.4118202218655875}
      swing_ankle: {kp: 6.682134247242299, kd: 0.39513992043696017}
      hip_adduction: {kp: 15.60664404769076, kd: 1.156570423588522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10827934124351812, phi_a_st: 0.05477123501815098, dphi_b: -0.19911365486585264, dphi_k_st: 0.17879837537387475, dphi_k_sw: 0.07538934520610721, dphi_a_st: 0.03670895600773729, bias: -0.2887070318408441}
      inter_leg: {phi_t_st: 0.19605611516041163, phi_il: -0.08786690058708756, phi_k_st: 0.042337484485341345, phi_k_sw: -0.11486471639802817, phi_a_st: 0.12342418980526178, dphi_il: -0.38419810286828615, bias: 0.7998884179162264}
      stance_knee: {phi_k_st: -0.0578836899278087, dphi_k_st: -0.017331075754313564, bias: 0.05233952778900418}
      swing_knee: {phi_k_sw: 0.13927157503906593, dphi_k_sw: 0.013468176277291079, bias: -0.1872682797565709}
      stance_ankle: {phi_b: 0.09834706959477846, phi_k_st: -4.550578358965317e-05, phi_a_st: 0.1723782147870424, phi_a_sw: 0.13827578266592092, dphi_t_st: 0.047257589405942727, dphi_il: 0.0981388121823396, dphi_k_st: -0.09127675013929613, dphi_a_st: 0.032456459495501744, dphi_a_sw: 0.03604636883115761, bias: -0.39375444634950413}
      swing_ankle: {phi_a_sw: 0.04067729075250222, dphi_a_sw: 0.17505283170042044, bias: 0.030928451859956938}
      hip_adduction: {phi_a_st: 0.05038574306663494, dphi_a_st: 0.051799324807283935, phi_roll: 0.057171400197461135, phi_yaw: -0.055599943169916746, phi_add: 0.1581872136134043, dphi_roll: 0.37668426222840934, dphi_yaw: 0.05800469289353493, dphi_add: -0.005766724891712117, bias: 0.1661308086037718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935527489484464, inter_leg: 1.0268843007814132, stance_knee: 0.989945274413647, swing_knee: 1.059238132087533, stance_ankle: 0.9690246461400415, swing_ankle: 0.9350426296151073, hip_adduction: 1.0191737574083795}
    pd_gains:
      upper_body: {kp: 36.72313058900163, kd: 1.1101295054543907}
      inter_leg: {kp: 28.150714435223936, kd: 0.25860529863171916}
      stance_knee: {kp: 39.601499640032145, kd: 1.0784002341604773}
      swing_knee: {kp: 2.6284354084872916, kd: 0.03867694631983317}
      stance_ankle: {kp: 34.31436967705174, kd: 0.4276606623385475}
      swing_ankle: {kp: 6.656974905594003, kd: 0.40687235939990335}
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
      upper_body: {phi_b: 0.09775126884982235, phi_a_st: 0.07106151297283736, dphi_b: -0.18821614821953578, dphi_k_st: 0.1744213613432081, dphi_k_sw: 0.06339634657276917, dphi_a_st: 0.04449555199595403, bias: -0.2850660363078574}
      inter_leg: {phi_t_st: 0.20034873371467862, phi_il: -0.058469165710731075, phi_k_st: 0.025435253140133576, phi_k_sw: -0.09259314815342264, phi_a_st: 0.15199216620594266, dphi_il: -0.4200946011195669, bias: 0.794187436773158}
      stance_knee: {phi_k_st: -0.04349129248174274, dphi_k_st: -0.025782695990028474, bias: 0.03823321952261536}
      swing_knee: {phi_k_sw: 0.1336567296396919, dphi_k_sw: -0.012735241568327768, bias: -0.17552500324906695}
      stance_ankle: {phi_b: 0.08035299679824402, phi_k_st: -0.017433602592212192, phi_a_st: 0.15146186671459722, phi_a_sw: 0.16461235553050477, dphi_t_st: 0.06985975086135246, dphi_il: 0.1077110544075612, dphi_k_st: -0.07211293777718362, dphi_a_st: 0.032379550947837045, dphi_a_sw: 0.0206577174545442, bias: -0.42261498730522257}
      swing_ankle: {phi_a_sw: 0.032058066505319976, dphi_a_sw: 0.1846917559078338, bias: 0.038138236968375455}
      hip_adduction: {phi_a_st: 0.06367444394361962, dphi_a_st: 0.05762072866443195, phi_roll: 0.06537563575749207, phi_yaw: -0.0738229812514753, phi_add: 0.1694881003909317, dphi_roll: 0.3648479049677443, dphi_yaw: 0.08254749850492737, dphi_add: 0.0027520594163252523, bias: 0.1695378567097614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9448313860290517, inter_leg: 1.0218876001474035, stance_knee: 1.0247203463135683, swing_knee: 1.0446947507977398, stance_ankle: 0.9610178900392248, swing_ankle: 0.9352465424207697, hip_adduction: 1.0564524548893675}
    pd_gains:
      upper_body: {kp: 36.736678393699954, kd: 1.1193006849762117}
      inter_leg: {kp: 28.15827394242123, kd: 0.23748828711690345}
      stance_knee: {kp: 39.58512725241223, kd: 1.1145977769039952}
      swing_knee: {kp: 2.641836116260862, kd: 0.05118266916570819}
      stance_ankle: {kp: 34.317881404294994, kd: 0.4503223128168664}
      swing_ankle: {kp: 6.681959333832051, kd: 0.41864833105697025}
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
      upper_body: {phi_b: 0.09843645989655889, phi_a_st: 0.066846521113, dphi_b: -0.16325356546490608, dphi_k_st: 0.17852851597903935, dphi_k_sw: 0.06416117883190567, dphi_a_st: 0.02127055478698173, bias: -0.3065197809903382}
      inter_leg: {phi_t_st: 0.20080770709985613, phi_il: -0.06528174894200728, phi_k_st: 0.03230623505801058, phi_k_sw: -0.12421358314085032, phi_a_st: 0.14364564393134838, dphi_il: -0.3992696220546131, bias: 0.8184104578358193}
      stance_knee: {phi_k_st: -0.046320848562392485, dphi_k_st: -0.029802667860215182, bias: 0.04148581347299558}
      swing_knee: {phi_k_sw: 0.1464847029964049, dphi_k_sw: 0.012264001193502896, bias: -0.1753456545895443}
      stance_ankle: {phi_b: 0.08265603210440228, phi_k_st: 0.010155943937135464, phi_a_st: 0.15919707390486174, phi_a_sw: 0.1430474740141102, dphi_t_st: 0.06836889302504842, dphi_il: 0.09740877855263057, dphi_k_st: -0.08162479801608924, dphi_a_st: 0.03729441111474365, dphi_a_sw: 0.02949262271525143, bias: -0.40760463050879187}
      swing_ankle: {phi_a_sw: 0.03204678221865728, dphi_a_sw: 0.169805878615709, bias: 0.034752969315539464}
      hip_adduction: {phi_a_st: 0.07514505489185072, dphi_a_st: 0.04620576176720093, phi_roll: 0.05988504484330705, phi_yaw: -0.07680878037976478, phi_add: 0.16893897016743462, dphi_roll: 0.40524620430840935, dphi_yaw: 0.06485155999651099, dphi_add: -0.005054664211783036, bias: 0.17959658492720235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9326530337695266, inter_leg: 1.0770137853086064, stance_knee: 1.030593696862395, swing_knee: 1.0462332597011796, stance_ankle: 0.9968919835441842, swing_ankle: 0.939135892487079, hip_adduction: 1.0331140378877548}
    pd_gains:
      upper_body: {kp: 36.773418549633405, kd: 1.0783650969834466}
      inter_leg: {kp: 28.15346008911709, kd: 0.2502503649383931}
      stance_knee: {kp: 39.63082491181161, kd: 1.0931571984378434}
      swing_knee: {kp: 2.622853911762866, kd: 0.04639354322728194}
      stance_ankle: {kp: 34.3114617759335, kd: 0.4156501262189306}
      swing_ankle: {kp: 6.699920667131866, kd: 0.3970511712310341}
      hip_adduction: {kp: 15.568496887969177, kd: 1.1633239541223126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11596543582803749, phi_a_st: 0.07747025417800074, dphi_b: -0.15254421649078495, dphi_k_st: 0.1656968684180518, dphi_k_sw: 0.06373821764226524, dphi_a_st: 0.0056584092818581355, bias: -0.2950262329264653}
      inter_leg: {phi_t_st: 0.1818177699156492, phi_il: -0.07943387191773296, phi_k_st: 0.051746667861476414, phi_k_sw: -0.1360272282359132, phi_a_st: 0.15049813809962, dphi_il: -0.3963004892847722, bias: 0.8113740043653506}
      stance_knee: {phi_k_st: -0.029282119022319097, dphi_k_st: 0.042336319099314915, bias: 0.05046183984997873}
      swing_knee: {phi_k_sw: 0.17672055801458883, dphi_k_sw: 0.005626091945400722, bias: -0.18492809215782535}
      stance_ankle: {phi_b: 0.10292752240700499, phi_k_st: -0.009982281118117154, phi_a_st: 0.1477557318314527, phi_a_sw: 0.1484805104460338, dphi_t_st: 0.05110017145798324, dphi_il: 0.0961393719415849, dphi_k_st: -0.09291129930703759, dphi_a_st: 0.007916532768672241, dphi_a_sw: 0.011470911177585422, bias: -0.4178921332017972}
      swing_ankle: {phi_a_sw: 0.05455476858423583, dphi_a_sw: 0.15605340668077886, bias: 0.03774604383548811}
      hip_adduction: {phi_a_st: 0.019516504528911512, dphi_a_st: 0.03387072913043565, phi_roll: 0.05274803663461371, phi_yaw: -0.0829611606133766, phi_add: 0.18570476894166615, dphi_roll: 0.396258998337276, dphi_yaw: 0.06105414182603144, dphi_add: -0.0178424280181445, bias: 0.16609832522576518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.0583491484515624, stance_knee: 0.983495234568284, swing_knee: 1.0576757639389083, stance_ankle: 0.9558386438526429, swing_ankle: 0.8801641962687947, hip_adduction: 1.0583548766813349}
    pd_gains:
      upper_body: {kp: 36.749043104311625, kd: 1.1250543344905324}
      inter_leg: {kp: 28.17237841209189, kd: 0.25823347519245893}
      stance_knee: {kp: 39.61436750207604, kd: 1.0549224781706577}
      swing_knee: {kp: 2.5805914784524338, kd: 0.040207349888610584}
      stance_ankle: {kp: 34.33891373648234, kd: 0.421882306655304}
      swing_ankle: {kp: 6.6127261619236695, kd: 0.40117330648077953}
      hip_adduction: {kp: 15.611499194500773, kd: 1.1621456363587026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10083441599481442, phi_a_st: 0.05887001751423938, dphi_b: -0.1524217565728681, dphi_k_st: 0.16632044896295406, dphi_k_sw: 0.06587550267547027, dphi_a_st: 0.053464799236812216, bias: -0.2860411693898578}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.09014653948204511, phi_k_st: 0.0587842960289954, phi_k_sw: -0.11403825748883518, phi_a_st: 0.12354656493550865, dphi_il: -0.39174831557228673, bias: 0.8144207463320606}
      stance_knee: {phi_k_st: -0.03750391645993185, dphi_k_st: -0.00846984760003429, bias: 0.046338743510285246}
      swing_knee: {phi_k_sw: 0.13459442230793636, dphi_k_sw: 0.005306475393940218, bias: -0.1772278891174647}
      stance_ankle: {phi_b: 0.08591394246440104, phi_k_st: 0.004354881847530554, phi_a_st: 0.15527092157611067, phi_a_sw: 0.1472020773445555, dphi_t_st: 0.05870313675376375, dphi_il: 0.09296975297340064, dphi_k_st: -0.10845273581616101, dphi_a_st: 0.02796001938741564, dphi_a_sw: 0.04162649631109929, bias: -0.4076000196304485}
      swing_ankle: {phi_a_sw: 0.023126793477706686, dphi_a_sw: 0.1512169156651026, bias: 0.03300316901639562}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.03654733909283836, phi_roll: 0.05094029477097515, phi_yaw: -0.0687468854007239, phi_add: 0.1711549589008077, dphi_roll: 0.35289159671467313, dphi_yaw: 0.11970313226422968, dphi_add: -0.03565449400114497, bias: 0.15739902503041503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9301578830881904, inter_leg: 1.070752037483141, stance_knee: 1.03216233983772, swing_knee: 1.0573409280233446, stance_ankle: 1.021599555008602, swing_ankle: 0.9432261650354614, hip_adduction: 1.031789316965199}
    pd_gains:
      upper_body: {kp: 36.737287513580846, kd: 1.1156205963307477}
      inter_leg: {kp: 28.17136314636694, kd: 0.25076141460716267}
      stance_knee: {kp: 39.634186819499234, kd: 1.1134698521891822}
      swing_knee: {kp: 2.5566386885671446, kd: 0.042980507429193016}
      stance_ankle: {kp: 34.35107300478374, kd: 0.4215399972769226}
      swing_ankle: {kp: 6.67682736088784, kd: 0.3556402347036693}
      hip_adduction: {kp: 15.648886595708577, kd: 1.157177394489634}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.109092305066679, phi_a_st: 0.052557893993510844, dphi_b: -0.16392931734202737, dphi_k_st: 0.16277690966998565, dphi_k_sw: 0.08297948183378503, dphi_a_st: 0.029910082406375, bias: -0.2869157834614769}
      inter_leg: {phi_t_st: 0.20179409005186177, phi_il: -0.08532882644840552, phi_k_st: 0.07698290976694809, phi_k_sw: -0.13041183839784512, phi_a_st: 0.12420413220928452, dphi_il: -0.38726987366360305, bias: 0.8030778804321229}
      stance_knee: {phi_k_st: -0.054187120552758136, dphi_k_st: 0.033225125053547216, bias: 0.06659711208017942}
      swing_knee: {phi_k_sw: 0.15020734188412949, dphi_k_sw: 0.0018222319430481679, bias: -0.18494822789901888}
      stance_ankle: {phi_b: 0.09670081708559114, phi_k_st: 0.003413956931476865, phi_a_st: 0.1615956051787016, phi_a_sw: 0.13364532689982586, dphi_t_st: 0.05568573113958072, dphi_il: 0.07959393563486697, dphi_k_st: -0.08953554753696549, dphi_a_st: 0.029594895026317684, dphi_a_sw: 0.014666755340583319, bias: -0.41183658662368583}
      swing_ankle: {phi_a_sw: 0.022007534061525894, dphi_a_sw: 0.14670229378325308, bias: 0.029765740929853624}
      hip_adduction: {phi_a_st: 0.03219176653379655, dphi_a_st: 0.03673429068920121, phi_roll: 0.06446019658663057, phi_yaw: -0.0676530950017591, phi_add: 0.15912253118666503, dphi_roll: 0.3661712711698414, dphi_yaw: 0.0801924311956622, dphi_add: -0.008491670405746454, bias: 0.1743519120203136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341024018586543, inter_leg: 1.0707822699134393, stance_knee: 1.022342340141472, swing_knee: 1.0483825645917733, stance_ankle: 0.972836171970616, swing_ankle: 0.9564627256051055, hip_adduction: 1.0325546698339736}
    pd_gains:
      upper_body: {kp: 36.73920154529391, kd: 1.124860646630789}
      inter_leg: {kp: 28.13681725038448, kd: 0.24819418704840052}
      stance_knee: {kp: 39.61207238526433, kd: 1.0837050866657474}
      swing_knee: {kp: 2.576457393773889, kd: 0.04173621774400209}
      stance_ankle: {kp: 34.32900693023992, kd: 0.43242275429839133}
      swing_ankle: {kp: 6.625560693675483, kd: 0.4042113108407448}
      hip_adduction: {kp: 15.664274896950074, kd: 1.1583919084863836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1203166313886871, phi_a_st: 0.047683700549341686, dphi_b: -0.1970120923619594, dphi_k_st: 0.16255876088486532, dphi_k_sw: 0.09767166985012377, dphi_a_st: 0.03051782871129507, bias: -0.2849306301120901}
      inter_leg: {phi_t_st: 0.19787977990587605, phi_il: -0.0772247946900147, phi_k_st: 0.05487255013762211, phi_k_sw: -0.11525009295905815, phi_a_st: 0.1407429625377304, dphi_il: -0.4177603756087201, bias: 0.8045254282772202}
      stance_knee: {phi_k_st: -0.050730617873950265, dphi_k_st: -0.005052911624105924, bias: 0.04851591324965672}
      swing_knee: {phi_k_sw: 0.14677702060616038, dphi_k_sw: 0.0009663824586829458, bias: -0.24255555604835558}
      stance_ankle: {phi_b: 0.100879405516626, phi_k_st: 0.009527683875603897, phi_a_st: 0.15817456218615247, phi_a_sw: 0.14278196216123767, dphi_t_st: 0.06730343557586535, dphi_il: 0.09445215301845464, dphi_k_st: -0.06985701840140515, dphi_a_st: 0.027786176367778075, dphi_a_sw: 0.0363215128643078, bias: -0.3863609804329847}
      swing_ankle: {phi_a_sw: 0.04718864631045928, dphi_a_sw: 0.1455220451280372, bias: 0.02392611299086692}
      hip_adduction: {phi_a_st: 0.0426386459291194, dphi_a_st: 0.04738928353865719, phi_roll: 0.06232905445877241, phi_yaw: -0.08166839397796613, phi_add: 0.13957405443158255, dphi_roll: 0.36168305309327214, dphi_yaw: 0.1150246484968534, dphi_add: -0.006573247999289365, bias: 0.1505073600440635}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243051463993027, inter_leg: 1.0620953415771426, stance_knee: 0.9977710473035529, swing_knee: 1.0749035609210962, stance_ankle: 0.9749013424342229, swing_ankle: 0.9296122784399071, hip_adduction: 1.0263631749871047}
    pd_gains:
      upper_body: {kp: 36.7501185951098, kd: 1.1188285226152457}
      inter_leg: {kp: 28.166645837505687, kd: 0.2594753758737204}
      stance_knee: {kp: 39.64837355035231, kd: 1.0647077090782893}
      swing_knee: {kp: 2.5772719106289412, kd: 0.053441106869531234}
      stance_ankle: {kp: 34.32719836977153, kd: 0.4286823760635299}
      swing_ankle: {kp: 6.651768477574792, kd: 0.41891054653971976}
      hip_adduction: {kp: 15.65488577393067, kd: 1.103990605109824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11468248135892749, phi_a_st: 0.07579414073845349, dphi_b: -0.1829303342087419, dphi_k_st: 0.18020511211526072, dphi_k_sw: 0.07595344577082326, dphi_a_st: 0.0417165739716779, bias: -0.28283133686929157}
      inter_leg: {phi_t_st: 0.20118390149051787, phi_il: -0.0910151775013044, phi_k_st: 0.047414390468036874, phi_k_sw: -0.09167570058539923, phi_a_st: 0.16439855909388093, dphi_il: -0.42038725689472944, bias: 0.8141635030401376}
      stance_knee: {phi_k_st: -0.037759952051159076, dphi_k_st: -0.02479230883470181, bias: 0.04853661985937111}
      swing_knee: {phi_k_sw: 0.12483669162687604, dphi_k_sw: 0.027440166418671877, bias: -0.17356064855240166}
      stance_ankle: {phi_b: 0.08664449114477694, phi_k_st: -0.02227761638668589, phi_a_st: 0.1551651394883676, phi_a_sw: 0.1706697703080288, dphi_t_st: 0.0458190458579261, dphi_il: 0.09816205130890795, dphi_k_st: -0.12283698106855194, dphi_a_st: 0.030249556860953677, dphi_a_sw: 0.03465421147719434, bias: -0.41150778883906286}
      swing_ankle: {phi_a_sw: 0.03177060400048048, dphi_a_sw: 0.18937736327644025, bias: 0.017257946696621427}
      hip_adduction: {phi_a_st: 0.060358933289375076, dphi_a_st: 0.04451058155910909, phi_roll: 0.08452698102274032, phi_yaw: -0.09472008028799186, phi_add: 0.1604026006690454, dphi_roll: 0.3563591455752487, dphi_yaw: 0.07730062364816653, dphi_add: -0.03780227636988065, bias: 0.1727936185853883}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9680516700048687, inter_leg: 1.0731872622371559, stance_knee: 1.0366299907160839, swing_knee: 1.0839196988975477, stance_ankle: 0.9833125781244713, swing_ankle: 0.9170455090562686, hip_adduction: 1.0485616428092501}
    pd_gains:
      upper_body: {kp: 36.732075929277286, kd: 1.1259849373012685}
      inter_leg: {kp: 28.109649471480118, kd: 0.262959217211156}
      stance_knee: {kp: 39.626489997239034, kd: 1.1021060063571577}
      swing_knee: {kp: 2.6246720433106323, kd: 0.06979314266353981}
      stance_ankle: {kp: 34.337940071028925, kd: 0.41911747527297377}
      swing_ankle: {kp: 6.681201306232871, kd: 0.4270965831407735}
      hip_adduction: {kp: 15.573434969482138, kd: 1.109862194138297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09281500172386652, phi_a_st: 0.06731563213683238, dphi_b: -0.16397592369213418, dphi_k_st: 0.16926049822805905, dphi_k_sw: 0.08384793384563387, dphi_a_st: 0.03285497140931062, bias: -0.293607766234742}
      inter_leg: {phi_t_st: 0.19922549600455475, phi_il: -0.08729607372551386, phi_k_st: 0.04464769891320419, phi_k_sw: -0.09568697630897498, phi_a_st: 0.15388917944842448, dphi_il: -0.39129190322843677, bias: 0.7959848874292019}
      stance_knee: {phi_k_st: -0.032574238994162855, dphi_k_st: -0.0068440317434564765, bias: 0.057067059222433165}
      swing_knee: {phi_k_sw: 0.1392986073964824, dphi_k_sw: 0.018969788248145426, bias: -0.20138417066255773}
      stance_ankle: {phi_b: 0.0794946621521275, phi_k_st: -0.0019806841174555365, phi_a_st: 0.15265875291793854, phi_a_sw: 0.1642188484902021, dphi_t_st: 0.05385531253226866, dphi_il: 0.10851244979684466, dphi_k_st: -0.10784015628481194, dphi_a_st: 0.015497766749366438, dphi_a_sw: 0.03396115828230895, bias: -0.4109616230166726}
      swing_ankle: {phi_a_sw: 0.029857834654884563, dphi_a_sw: 0.18933980181668258, bias: 0.02770504660563295}
      hip_adduction: {phi_a_st: 0.05913284077875314, dphi_a_st: 0.05093184203746496, phi_roll: 0.04074558549782129, phi_yaw: -0.09281980746728152, phi_add: 0.15589732921822003, dphi_roll: 0.40339271372857616, dphi_yaw: 0.08027373821346294, dphi_add: 0.02399487420877435, bias: 0.17101081469599197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487511584614094, inter_leg: 1.022310371257636, stance_knee: 1.0220135115730766, swing_knee: 1.0364809765892418, stance_ankle: 0.9958854256926999, swing_ankle: 0.9013093509216258, hip_adduction: 1.0597811130149963}
    pd_gains:
      upper_body: {kp: 36.73071390231226, kd: 1.0833813869458786}
      inter_leg: {kp: 28.147664934664082, kd: 0.23761497020782202}
      stance_knee: {kp: 39.64334514434699, kd: 1.0878184741097403}
      swing_knee: {kp: 2.627658269497193, kd: 0.06317788989192633}
      stance_ankle: {kp: 34.33217882266004, kd: 0.42869777357796246}
      swing_ankle: {kp: 6.607013105235563, kd: 0.3873376654101131}
      hip_adduction: {kp: 15.63200034119383, kd: 1.1037919562860548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11772550853894148, phi_a_st: 0.0668681689793951, dphi_b: -0.16891400476571136, dphi_k_st: 0.16800811640281066, dphi_k_sw: 0.07080962770956817, dphi_a_st: 9.799752960655897e-05, bias: -0.2938278472876691}
      inter_leg: {phi_t_st: 0.1887098220671134, phi_il: -0.06957236803928508, phi_k_st: 0.06541408438870314, phi_k_sw: -0.13379817232181543, phi_a_st: 0.09734684262242432, dphi_il: -0.43452168124492146, bias: 0.7789411104991836}
      stance_knee: {phi_k_st: -0.043394804644182855, dphi_k_st: 0.008714415912646711, bias: 0.040925151975899174}
      swing_knee: {phi_k_sw: 0.11700706143514222, dphi_k_sw: 0.03482933314735009, bias: -0.24104126909343848}
      stance_ankle: {phi_b: 0.06481830388823266, phi_k_st: -0.004520390318325002, phi_a_st: 0.16622550309020762, phi_a_sw: 0.1462467131311952, dphi_t_st: 0.06518705204732173, dphi_il: 0.07139004997088808, dphi_k_st: -0.08149727277544612, dphi_a_st: 0.03617907873013322, dphi_a_sw: 0.04652813556423195, bias: -0.4161062702074694}
      swing_ankle: {phi_a_sw: 0.03573268410205244, dphi_a_sw: 0.15949314127244105, bias: 0.02841266097893521}
      hip_adduction: {phi_a_st: 0.04805891454218054, dphi_a_st: 0.008923314639959396, phi_roll: 0.08308584985580504, phi_yaw: -0.07795854115619581, phi_add: 0.18737802355565755, dphi_roll: 0.3213125661344007, dphi_yaw: 0.08127745900218473, dphi_add: -0.01666958031867791, bias: 0.15313531001464992}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393414583218394, inter_leg: 1.0633590318362292, stance_knee: 1.0266729724359933, swing_knee: 1.046194286938668, stance_ankle: 0.9839572769194401, swing_ankle: 0.9171954581988119, hip_adduction: 1.0437494065373056}
    pd_gains:
      upper_body: {kp: 36.73282767572793, kd: 1.1167528745942106}
      inter_leg: {kp: 28.177874188882072, kd: 0.24011168080556144}
      stance_knee: {kp: 39.62991782496199, kd: 1.0887540910367681}
      swing_knee: {kp: 2.626121489326121, kd: 0.05246723306879997}
      stance_ankle: {kp: 34.342291803442166, kd: 0.4160769696851722}
      swing_ankle: {kp: 6.679886499512371, kd: 0.3525089515242848}
      hip_adduction: {kp: 15.581662733524551, kd: 1.1561933948328575}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12129128771877724, phi_a_st: 0.06930089166066254, dphi_b: -0.16637522446304195, dphi_k_st: 0.16443244741348997, dphi_k_sw: 0.07903824312807796, dphi_a_st: 0.03454369207892604, bias: -0.25905357728502837}
      inter_leg: {phi_t_st: 0.21589131704107922, phi_il: -0.06977781248335171, phi_k_st: 0.06867249746266489, phi_k_sw: -0.1178582147433273, phi_a_st: 0.12748715241127795, dphi_il: -0.3901235186546904, bias: 0.7761799396231547}
      stance_knee: {phi_k_st: -0.059951230142185154, dphi_k_st: -0.017336284128128647, bias: 0.06070722579180602}
      swing_knee: {phi_k_sw: 0.15969881712874515, dphi_k_sw: 0.017350109316469933, bias: -0.19897703900630853}
      stance_ankle: {phi_b: 0.08671142904259538, phi_k_st: -0.0032128218139626298, phi_a_st: 0.1586056194197662, phi_a_sw: 0.12486413358647773, dphi_t_st: 0.06401933562188761, dphi_il: 0.1123624526649543, dphi_k_st: -0.1059141109783339, dphi_a_st: 0.03297787281977076, dphi_a_sw: 0.02543575133415329, bias: -0.41183928900825406}
      swing_ankle: {phi_a_sw: 0.012960824813230572, dphi_a_sw: 0.16547947844645558, bias: 0.0032468552673993317}
      hip_adduction: {phi_a_st: 0.01913423039092521, dphi_a_st: 0.05158552177951714, phi_roll: 0.07306659660421101, phi_yaw: -0.07735014414647721, phi_add: 0.16205505736009115, dphi_roll: 0.39390106324587176, dphi_yaw: 0.09159951949323751, dphi_add: -0.014253461509434974, bias: 0.18385707330240894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400555503739617, inter_leg: 1.0274761319446015, stance_knee: 1.0241052006449718, swing_knee: 1.0411376419795932, stance_ankle: 0.9829201135807258, swing_ankle: 0.9249110480507117, hip_adduction: 1.0519900560793025}
    pd_gains:
      upper_body: {kp: 36.73576984723494, kd: 1.0924280408561204}
      inter_leg: {kp: 28.149658069244726, kd: 0.2557289924214712}
      stance_knee: {kp: 39.64364734708619, kd: 1.0845520583567432}
      swing_knee: {kp: 2.627223701709446, kd: 0.062207380483093794}
      stance_ankle: {kp: 34.338993424996296, kd: 0.43280370425028336}
      swing_ankle: {kp: 6.6042230406369296, kd: 0.38458800112220104}
      hip_adduction: {kp: 15.626575610638056, kd: 1.1031973973363305}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11312480476360857, phi_a_st: 0.05108310461370623, dphi_b: -0.18168172630390328, dphi_k_st: 0.16994611000757334, dphi_k_sw: 0.06911246539036216, dphi_a_st: -0.00245775402462578, bias: -0.2510500217794686}
      inter_leg: {phi_t_st: 0.1850750988107837, phi_il: -0.07033543047437303, phi_k_st: 0.06447795253546429, phi_k_sw: -0.13502179463454178, phi_a_st: 0.10283922734629543, dphi_il: -0.40779874340716554, bias: 0.8173170579965551}
      stance_knee: {phi_k_st: -0.051447272426787996, dphi_k_st: -0.002080818091157375, bias: 0.042661507422543904}
      swing_knee: {phi_k_sw: 0.12211232033583926, dphi_k_sw: 0.025462457153762517, bias: -0.18444608366327947}
      stance_ankle: {phi_b: 0.10742381086423447, phi_k_st: -0.004733217619980867, phi_a_st: 0.167365701784566, phi_a_sw: 0.14648012322972706, dphi_t_st: 0.06444948092768496, dphi_il: 0.07075477316617569, dphi_k_st: -0.13252167414973748, dphi_a_st: 0.022618921168476865, dphi_a_sw: 0.005007575438629029, bias: -0.39961222277213415}
      swing_ankle: {phi_a_sw: 0.028340592235868767, dphi_a_sw: 0.15151507140545373, bias: 0.029777448298452285}
      hip_adduction: {phi_a_st: 0.01017586689796103, dphi_a_st: 0.05697870677225851, phi_roll: 0.04855564983414775, phi_yaw: -0.0745896284883561, phi_add: 0.1753828469335253, dphi_roll: 0.3674680967182825, dphi_yaw: 0.07099963201677147, dphi_add: -0.024822534171107493, bias: 0.152469186693386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295937211934562, inter_leg: 1.073501559223771, stance_knee: 0.9873950571987649, swing_knee: 1.039224416895059, stance_ankle: 1.0049451404075374, swing_ankle: 0.940241030273428, hip_adduction: 1.052790113777584}
    pd_gains:
      upper_body: {kp: 36.71906302747096, kd: 1.0752191607535946}
      inter_leg: {kp: 28.158239859879426, kd: 0.2485418987281602}
      stance_knee: {kp: 39.631332296989605, kd: 1.1210794125733436}
      swing_knee: {kp: 2.6384106488405763, kd: 0.04444035725652432}
      stance_ankle: {kp: 34.32202064907951, kd: 0.44217576000065056}
      swing_ankle: {kp: 6.669940947079279, kd: 0.3896967655233543}
      hip_adduction: {kp: 15.666885071368453, kd: 1.154570796683157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09809613557754511, phi_a_st: 0.04767864282631779, dphi_b: -0.1621306978880144, dphi_k_st: 0.16182314640498016, dphi_k_sw: 0.08226852996921079, dphi_a_st: 0.01672945965356144, bias: -0.2730089817883027}
      inter_leg: {phi_t_st: 0.20920237089250002, phi_il: -0.08093405149374189, phi_k_st: 0.06046146232866503, phi_k_sw: -0.12750531941183058, phi_a_st: 0.14571655480420076, dphi_il: -0.44203512200276246, bias: 0.795854520660069}
      stance_knee: {phi_k_st: -0.03922864071702053, dphi_k_st: -0.009995080904022619, bias: 0.05870290120595351}
      swing_knee: {phi_k_sw: 0.18449080510638372, dphi_k_sw: 0.018338704348870884, bias: -0.23865491229190658}
      stance_ankle: {phi_b: 0.0880224699499003, phi_k_st: -0.01736112157267178, phi_a_st: 0.16241264357164348, phi_a_sw: 0.16915624373001606, dphi_t_st: 0.07882083929818401, dphi_il: 0.09810134153243612, dphi_k_st: -0.11604024307145534, dphi_a_st: 0.025487025863834313, dphi_a_sw: 0.03557654808531156, bias: -0.420802349450554}
      swing_ankle: {phi_a_sw: 0.07585870638123376, dphi_a_sw: 0.1790935722421171, bias: 0.02587007196604554}
      hip_adduction: {phi_a_st: 0.03948157869005969, dphi_a_st: 0.044910648611498474, phi_roll: 0.060609524288687044, phi_yaw: -0.06362959055255658, phi_add: 0.1635423048631108, dphi_roll: 0.40291153383518086, dphi_yaw: 0.07749237030681877, dphi_add: -0.005076899099505386, bias: 0.1616457789949576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9547037275190419, inter_leg: 1.0168850332027755, stance_knee: 0.994134102119636, swing_knee: 1.0522896051416741, stance_ankle: 0.9801662055267594, swing_ankle: 0.8751890856031439, hip_adduction: 1.041862442695892}
    pd_gains:
      upper_body: {kp: 36.749950266362376, kd: 1.0772250853362524}
      inter_leg: {kp: 28.17560088949591, kd: 0.24496698342841877}
      stance_knee: {kp: 39.6201054975006, kd: 1.0804796719209322}
      swing_knee: {kp: 2.564391159169259, kd: 0.05337327626794844}
      stance_ankle: {kp: 34.32632476503456, kd: 0.41667292356776814}
      swing_ankle: {kp: 6.659818705201681, kd: 0.3538374526891601}
      hip_adduction: {kp: 15.63874139745861, kd: 1.1708574279918615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0969468376042987, phi_a_st: 0.06277690192319837, dphi_b: -0.15289400093268624, dphi_k_st: 0.16931460390341393, dphi_k_sw: 0.09663103920098734, dphi_a_st: 0.03597232128098753, bias: -0.24828627985917662}
      inter_leg: {phi_t_st: 0.19910710001648058, phi_il: -0.08639308273244277, phi_k_st: 0.047887693683077444, phi_k_sw: -0.1346350164749504, phi_a_st: 0.12475917944446555, dphi_il: -0.38389840786157575, bias: 0.7904995408574005}
      stance_knee: {phi_k_st: -0.03809943185374403, dphi_k_st: -0.02618158286312914, bias: 0.05470943112510653}
      swing_knee: {phi_k_sw: 0.16742204946879363, dphi_k_sw: 0.020203610597015063, bias: -0.24711581296236476}
      stance_ankle: {phi_b: 0.07868057764453013, phi_k_st: 0.012818391533235765, phi_a_st: 0.1487926686451251, phi_a_sw: 0.152421548730745, dphi_t_st: 0.059435685033535836, dphi_il: 0.10580464704322236, dphi_k_st: -0.08165434068040688, dphi_a_st: 0.030933863671175912, dphi_a_sw: 0.02136305697197502, bias: -0.4048043922697541}
      swing_ankle: {phi_a_sw: 0.02299424200710243, dphi_a_sw: 0.14529300161174893, bias: 0.030504660099956126}
      hip_adduction: {phi_a_st: 0.10784474175936687, dphi_a_st: 0.04852316819313848, phi_roll: 0.05817011872570507, phi_yaw: -0.06710751473275064, phi_add: 0.14901732592894196, dphi_roll: 0.36515896786238145, dphi_yaw: 0.0849975923964868, dphi_add: 0.006701411501287582, bias: 0.149831281576676}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9543561744208161, inter_leg: 1.0179802678271817, stance_knee: 1.028882485463086, swing_knee: 1.0620012730571873, stance_ankle: 0.9809648026605682, swing_ankle: 0.8690976961662749, hip_adduction: 1.0428998818364041}
    pd_gains:
      upper_body: {kp: 36.76550716333167, kd: 1.075210644222388}
      inter_leg: {kp: 28.179402911460745, kd: 0.24809106313742355}
      stance_knee: {kp: 39.62509323850001, kd: 1.0895587469926833}
      swing_knee: {kp: 2.552851951648918, kd: 0.05841977338592641}
      stance_ankle: {kp: 34.34461089912994, kd: 0.4120050568849449}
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
      upper_body: {phi_b: 0.11399568658297193, phi_a_st: 0.05909182729716335, dphi_b: -0.14747953835516225, dphi_k_st: 0.17192564515860792, dphi_k_sw: 0.09216183638503245, dphi_a_st: 0.0372762573449249, bias: -0.2495643729747788}
      inter_leg: {phi_t_st: 0.2024063302943382, phi_il: -0.08244663159096349, phi_k_st: 0.05954091930206701, phi_k_sw: -0.10816040775732061, phi_a_st: 0.12879197185591948, dphi_il: -0.39407560859574353, bias: 0.802828469826753}
      stance_knee: {phi_k_st: -0.0349299727396795, dphi_k_st: -0.010216325293942835, bias: 0.05361268705222296}
      swing_knee: {phi_k_sw: 0.17766113512704845, dphi_k_sw: 0.019398007076048874, bias: -0.24383625878705967}
      stance_ankle: {phi_b: 0.11275495819251961, phi_k_st: 0.01909422286538598, phi_a_st: 0.15590767504214392, phi_a_sw: 0.1502598804495013, dphi_t_st: 0.06251090275559289, dphi_il: 0.10531222280875831, dphi_k_st: -0.08529113039114322, dphi_a_st: 0.036246109710356536, dphi_a_sw: 0.031362915473566066, bias: -0.41788399095282286}
      swing_ankle: {phi_a_sw: 0.026396809536546474, dphi_a_sw: 0.15663140703313472, bias: 0.033312956109458086}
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
    learning_rates: {upper_body: 0.974350480563871, inter_leg: 1.0537285193919497, stance_knee: 0.9929787922830182, swing_knee: 1.0881920195392805, stance_ankle: 0.9708966180942644, swing_ankle: 0.9158610704751747, hip_adduction: 1.0496212054656768}
    pd_gains:
      upper_body: {kp: 36.70826055786526, kd: 1.111280751006562}
      inter_leg: {kp: 28.160850976543692, kd: 0.2758813508882342}
      stance_knee: {kp: 39.62262577501813, kd: 1.0810409720110608}
      swing_knee: {kp: 2.625697009616123, kd: 0.05979052737270427}
      stance_ankle: {kp: 34.32952216014058, kd: 0.4209525918389369}
      swing_ankle: {kp: 6.6863383626694315, kd: 0.4210340333032094}
      hip_adduction: {kp: 15.648709736640699, kd: 1.1045019823836713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09876979291578004, phi_a_st: 0.08255649207165294, dphi_b: -0.19818133555995907, dphi_k_st: 0.137800726935025, dphi_k_sw: 0.06933559754280885, dphi_a_st: 0.03521499480613949, bias: -0.2787534363466192}
      inter_leg: {phi_t_st: 0.20202014138198415, phi_il: -0.09700780972757418, phi_k_st: 0.058546200761098496, phi_k_sw: -0.08981017426769086, phi_a_st: 0.1650547334875305, dphi_il: -0.4167292632859817, bias: 0.7978848820714829}
      stance_knee: {phi_k_st: -0.03542077623653926, dphi_k_st: -0.004189944681687238, bias: 0.05867665333864079}
      swing_knee: {phi_k_sw: 0.12798345952944487, dphi_k_sw: -0.005349681541400899, bias: -0.24383341441384626}
      stance_ankle: {phi_b: 0.08222711703668238, phi_k_st: 0.0051854417994777685, phi_a_st: 0.1543667661595102, phi_a_sw: 0.16675846689964602, dphi_t_st: 0.053999644250581125, dphi_il: 0.09641182999594519, dphi_k_st: -0.10303567252476949, dphi_a_st: 0.022808217142562592, dphi_a_sw: 0.03495047215628827, bias: -0.4114910695076119}
      swing_ankle: {phi_a_sw: 0.04071488150290613, dphi_a_sw: 0.19115524059280442, bias: 0.011873519424993203}
      hip_adduction: {phi_a_st: 0.05986585139203878, dphi_a_st: 0.04937228361352981, phi_roll: 0.05893154228395673, phi_yaw: -0.08992817048807313, phi_add: 0.1771255687095648, dphi_roll: 0.410990415041214, dphi_yaw: 0.08230955984520354, dphi_add: 0.021686500398562646, bias: 0.1784549854187498}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9351976557950015, inter_leg: 1.046496290475175, stance_knee: 1.032949946717692, swing_knee: 1.0883127272852828, stance_ankle: 0.9691260321260904, swing_ankle: 0.8892481073715948, hip_adduction: 1.052207472839847}
    pd_gains:
      upper_body: {kp: 36.734492238752075, kd: 1.1181847010744828}
      inter_leg: {kp: 28.157802831626526, kd: 0.23739308545433596}
      stance_knee: {kp: 39.583037390470636, kd: 1.1168280357862235}
      swing_knee: {kp: 2.629053126801113, kd: 0.050798255398578386}
      stance_ankle: {kp: 34.318901589451436, kd: 0.4459526083275628}
      swing_ankle: {kp: 6.614444061008774, kd: 0.40768738427136053}
      hip_adduction: {kp: 15.57550190013116, kd: 1.166186724937417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0976300999745438, phi_a_st: 0.06793685370348432, dphi_b: -0.15832117529238382, dphi_k_st: 0.1418251463440107, dphi_k_sw: 0.06884739822577293, dphi_a_st: -0.006300578140051322, bias: -0.30356316780122256}
      inter_leg: {phi_t_st: 0.1997537539721144, phi_il: -0.07046777643102517, phi_k_st: 0.0663774569516497, phi_k_sw: -0.12069690096924782, phi_a_st: 0.16158829182279674, dphi_il: -0.38532528457467385, bias: 0.8161350482615479}
      stance_knee: {phi_k_st: -0.04989480989407033, dphi_k_st: -0.02674117107646841, bias: 0.05306337160041102}
      swing_knee: {phi_k_sw: 0.1298293807442212, dphi_k_sw: 0.06737579926225407, bias: -0.17559678498713732}
      stance_ankle: {phi_b: 0.09967194854596383, phi_k_st: -0.0038009450136597144, phi_a_st: 0.1470230633118251, phi_a_sw: 0.14057602913248476, dphi_t_st: 0.07490474019577847, dphi_il: 0.11144248114096289, dphi_k_st: -0.08275955477242374, dphi_a_st: 0.02402948113439423, dphi_a_sw: 0.01794824583482533, bias: -0.41159758593904816}
      swing_ankle: {phi_a_sw: 0.02995605585578328, dphi_a_sw: 0.17769933729842144, bias: 0.0426386113590155}
      hip_adduction: {phi_a_st: 0.06965092382642435, dphi_a_st: 0.016036910651271462, phi_roll: 0.06092957774876223, phi_yaw: -0.0719930965551693, phi_add: 0.1738175830793641, dphi_roll: 0.41282612766478977, dphi_yaw: 0.06976016830740969, dphi_add: -0.0036239881159274416, bias: 0.1850234257232775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353785270847776, inter_leg: 1.077851026777837, stance_knee: 1.0379659992089372, swing_knee: 1.0694576730703333, stance_ankle: 0.9887996212713442, swing_ankle: 0.9104928678256254, hip_adduction: 1.036370183161589}
    pd_gains:
      upper_body: {kp: 36.77223671296521, kd: 1.1106827398973196}
      inter_leg: {kp: 28.137107702667965, kd: 0.2530511167305542}
      stance_knee: {kp: 39.61697032736755, kd: 1.092339047983304}
      swing_knee: {kp: 2.5668977302878475, kd: 0.03567261353424611}
      stance_ankle: {kp: 34.340115785771225, kd: 0.4162413894676319}
      swing_ankle: {kp: 6.683224252730881, kd: 0.3952202755453616}
      hip_adduction: {kp: 15.580436681012491, kd: 1.1677830548015804}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10365601541045198, phi_a_st: 0.07442907188861458, dphi_b: -0.16040307987196628, dphi_k_st: 0.1665909491609302, dphi_k_sw: 0.09959765080266215, dphi_a_st: 0.03727262990076466, bias: -0.30745901006763465}
      inter_leg: {phi_t_st: 0.17806301876742056, phi_il: -0.09000442509160829, phi_k_st: 0.045342571062228235, phi_k_sw: -0.11924607886659512, phi_a_st: 0.12646789618983975, dphi_il: -0.4027780035370222, bias: 0.8050539746995401}
      stance_knee: {phi_k_st: -0.05729709099293105, dphi_k_st: -0.026050523525131493, bias: 0.04458386132574453}
      swing_knee: {phi_k_sw: 0.11759547581003442, dphi_k_sw: 0.007785136300379837, bias: -0.17761195078212438}
      stance_ankle: {phi_b: 0.09368615831570463, phi_k_st: -0.018689045921947464, phi_a_st: 0.14585992982334645, phi_a_sw: 0.1453644356793575, dphi_t_st: 0.05190954081802503, dphi_il: 0.10565742369270156, dphi_k_st: -0.1173375848771574, dphi_a_st: 0.02171301491341395, dphi_a_sw: 0.013230826555663138, bias: -0.40840456115227064}
      swing_ankle: {phi_a_sw: 0.03412135336928951, dphi_a_sw: 0.15813812542942832, bias: 0.027753257611960454}
      hip_adduction: {phi_a_st: 0.046121192241212625, dphi_a_st: 0.05042220885387204, phi_roll: 0.04702392344920397, phi_yaw: -0.06814537175062323, phi_add: 0.16161924533533825, dphi_roll: 0.3570414202313432, dphi_yaw: 0.050635028055391176, dphi_add: -0.033134416398777095, bias: 0.16830077426855802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554665456068735, inter_leg: 1.0119450163300012, stance_knee: 1.0167941724292118, swing_knee: 1.0461609518781232, stance_ankle: 0.950663839023244, swing_ankle: 0.9328119658972777, hip_adduction: 1.0583552747290799}
    pd_gains:
      upper_body: {kp: 36.74119778728615, kd: 1.1129603437233766}
      inter_leg: {kp: 28.154518629027468, kd: 0.2395661986162962}
      stance_knee: {kp: 39.57761122316409, kd: 1.1090423075936455}
      swing_knee: {kp: 2.6260696670162016, kd: 0.04084737242662107}
      stance_ankle: {kp: 34.30899600927138, kd: 0.44849818387407364}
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
      upper_body: {phi_b: 0.10303110033134819, phi_a_st: 0.07420233592889126, dphi_b: -0.1603769398792062, dphi_k_st: 0.17860465492147687, dphi_k_sw: 0.0627707086300005, dphi_a_st: 0.030547167603870648, bias: -0.29778991991225157}
      inter_leg: {phi_t_st: 0.19107038657169628, phi_il: -0.07029558693163591, phi_k_st: 0.03680768816412232, phi_k_sw: -0.12650456266180707, phi_a_st: 0.14328937448058784, dphi_il: -0.3903086416949075, bias: 0.8126108940588816}
      stance_knee: {phi_k_st: -0.05209490501287897, dphi_k_st: -0.0247550869785581, bias: 0.04085668655528277}
      swing_knee: {phi_k_sw: 0.14525911929187962, dphi_k_sw: 0.01764604392381594, bias: -0.17252598343570735}
      stance_ankle: {phi_b: 0.08361851286699018, phi_k_st: 0.012258300720099542, phi_a_st: 0.16006917129392842, phi_a_sw: 0.14678470941248084, dphi_t_st: 0.07508268069419524, dphi_il: 0.10125640597266852, dphi_k_st: -0.08515203658816566, dphi_a_st: 0.03347151953157085, dphi_a_sw: 0.03419418966650041, bias: -0.4035323169137203}
      swing_ankle: {phi_a_sw: 0.03224057863574178, dphi_a_sw: 0.16651907267149585, bias: 0.03350148055762041}
      hip_adduction: {phi_a_st: 0.06334348403083152, dphi_a_st: 0.058540050783070514, phi_roll: 0.06438791179040212, phi_yaw: -0.07976783299666408, phi_add: 0.1705319394878758, dphi_roll: 0.39174021583681445, dphi_yaw: 0.07453964177860506, dphi_add: 0.003707316894619554, bias: 0.1778929809314177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9532235712993158, inter_leg: 1.065408341120446, stance_knee: 1.0440723101646356, swing_knee: 1.0578273176233977, stance_ankle: 0.9637834013371568, swing_ankle: 0.875831311371975, hip_adduction: 1.016799874973303}
    pd_gains:
      upper_body: {kp: 36.78466184788994, kd: 1.0936586279281644}
      inter_leg: {kp: 28.1366975611441, kd: 0.26145236411155864}
      stance_knee: {kp: 39.60317460797335, kd: 1.104464937756323}
      swing_knee: {kp: 2.574142302872458, kd: 0.05852407519653963}
      stance_ankle: {kp: 34.32911001271678, kd: 0.41367810884751455}
      swing_ankle: {kp: 6.623774484658878, kd: 0.3845281287881895}
      hip_adduction: {kp: 15.601199780556458, kd: 1.1649244813114066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12167725127177133, phi_a_st: 0.0619018380506506, dphi_b: -0.17396536898645074, dphi_k_st: 0.16962050057646832, dphi_k_sw: 0.0834682446193502, dphi_a_st: 0.038693072687529195, bias: -0.2853274143503868}
      inter_leg: {phi_t_st: 0.20207892130714164, phi_il: -0.06746989916280244, phi_k_st: 0.03691581133532072, phi_k_sw: -0.1157803667370535, phi_a_st: 0.12624428222562134, dphi_il: -0.38844903784925855, bias: 0.7998233414795086}
      stance_knee: {phi_k_st: -0.03221904988132365, dphi_k_st: 0.02167759626029231, bias: 0.05143383565391656}
      swing_knee: {phi_k_sw: 0.14268817810496023, dphi_k_sw: 0.0025142010599276815, bias: -0.19877928963727873}
      stance_ankle: {phi_b: 0.08891556018856342, phi_k_st: -0.017170300394522806, phi_a_st: 0.1477969237758932, phi_a_sw: 0.13823848626717128, dphi_t_st: 0.04984190950670229, dphi_il: 0.10940276572841262, dphi_k_st: -0.09547372323791914, dphi_a_st: 0.0307237260227341, dphi_a_sw: 0.01954510488543683, bias: -0.3986937222710374}
      swing_ankle: {phi_a_sw: 0.0649999496368927, dphi_a_sw: 0.13425577501936084, bias: 0.0387012173216737}
      hip_adduction: {phi_a_st: 0.10987270004889188, dphi_a_st: 0.08146147094334902, phi_roll: 0.052350502111916115, phi_yaw: -0.06593675556009478, phi_add: 0.17110038613144513, dphi_roll: 0.3604137180709337, dphi_yaw: 0.05027611876478695, dphi_add: -0.031228120966802553, bias: 0.17523836056396636}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9345093654507542, inter_leg: 1.07853539657333, stance_knee: 1.020606724359823, swing_knee: 1.0595389750234274, stance_ankle: 1.0061776154040056, swing_ankle: 0.9167330548822745, hip_adduction: 1.0145966503627593}
    pd_gains:
      upper_body: {kp: 36.72914288821578, kd: 1.1339217033521627}
      inter_leg: {kp: 28.14082936104253, kd: 0.2541409678291262}
      stance_knee: {kp: 39.62960634835631, kd: 1.1178546200223414}
      swing_knee: {kp: 2.6141782814627432, kd: 0.04304879561525021}
      stance_ankle: {kp: 34.32771116861661, kd: 0.41421167310610807}
      swing_ankle: {kp: 6.620034242550678, kd: 0.3958001667395764}
      hip_adduction: {kp: 15.579251184691323, kd: 1.1615788983859632}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11300200899387385, phi_a_st: 0.06102659698164924, dphi_b: -0.14497595306081737, dphi_k_st: 0.15590812989183067, dphi_k_sw: 0.08830104792774382, dphi_a_st: 0.030596324981883156, bias: -0.28869868767217943}
      inter_leg: {phi_t_st: 0.1801897383636597, phi_il: -0.07572536102922282, phi_k_st: 0.03621980457436074, phi_k_sw: -0.10975525698103594, phi_a_st: 0.15196189234688062, dphi_il: -0.4219950396449117, bias: 0.8026354118225482}
      stance_knee: {phi_k_st: -0.0510159534400712, dphi_k_st: 0.03425653551418574, bias: 0.045322950453443867}
      swing_knee: {phi_k_sw: 0.12615487652933818, dphi_k_sw: -0.008777701603631068, bias: -0.17300159514218935}
      stance_ankle: {phi_b: 0.09924124064991748, phi_k_st: -0.0172045785072965, phi_a_st: 0.14727473922289586, phi_a_sw: 0.1507972467372177, dphi_t_st: 0.05193049272911356, dphi_il: 0.10148553852761749, dphi_k_st: -0.11744107373163726, dphi_a_st: 0.034705183875527915, dphi_a_sw: 0.030241274308575664, bias: -0.40758693034295157}
      swing_ankle: {phi_a_sw: 0.019471071036273817, dphi_a_sw: 0.1689754040557493, bias: 0.04824029761876763}
      hip_adduction: {phi_a_st: 0.03223626532869184, dphi_a_st: 0.05759185190492739, phi_roll: 0.04862638770503277, phi_yaw: -0.07620358040661736, phi_add: 0.15942491287603142, dphi_roll: 0.3692033857147488, dphi_yaw: 0.07647582326259843, dphi_add: -0.03541062270483228, bias: 0.170977735959743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9386360389732915, inter_leg: 1.0790347247569727, stance_knee: 1.0427137646723248, swing_knee: 1.036523338835558, stance_ankle: 0.9533218779219953, swing_ankle: 0.9353269449839211, hip_adduction: 1.0430394996419428}
    pd_gains:
      upper_body: {kp: 36.787579341314, kd: 1.1138873794944015}
      inter_leg: {kp: 28.16345170145003, kd: 0.23677023281149642}
      stance_knee: {kp: 39.610226848818456, kd: 1.1098782352538363}
      swing_knee: {kp: 2.5649113200783513, kd: 0.043888873366048}
      stance_ankle: {kp: 34.31626015625832, kd: 0.44190915607495}
      swing_ankle: {kp: 6.674233081415449, kd: 0.41772113963956986}
      hip_adduction: {kp: 15.573841635267334, kd: 1.1633339234881857}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10014910049111987, phi_a_st: 0.07187529632798385, dphi_b: -0.15838951751299946, dphi_k_st: 0.17153308482419732, dphi_k_sw: 0.08422379770889507, dphi_a_st: 0.027752492102595682, bias: -0.3018075445265103}
      inter_leg: {phi_t_st: 0.19902195798280944, phi_il: -0.07177159755840795, phi_k_st: 0.037614176767013736, phi_k_sw: -0.12138594933132267, phi_a_st: 0.14371513171692465, dphi_il: -0.39957545616922435, bias: 0.8055199758264298}
      stance_knee: {phi_k_st: -0.04583973604092207, dphi_k_st: -0.03169139570166454, bias: 0.04708144173155029}
      swing_knee: {phi_k_sw: 0.13291238858838306, dphi_k_sw: 0.012139430602579973, bias: -0.18860452101134245}
      stance_ankle: {phi_b: 0.09357192697734495, phi_k_st: 0.009590211291332371, phi_a_st: 0.1667171727043866, phi_a_sw: 0.133586989322193, dphi_t_st: 0.041500592553364385, dphi_il: 0.09640491716809352, dphi_k_st: -0.09161368741213809, dphi_a_st: 0.03330411013168763, dphi_a_sw: 0.014159913196564605, bias: -0.41364405495925677}
      swing_ankle: {phi_a_sw: 0.04997467541733305, dphi_a_sw: 0.18583702619280004, bias: 0.04158944598009675}
      hip_adduction: {phi_a_st: 0.04534979355345979, dphi_a_st: 0.04721942106108377, phi_roll: 0.05160635335631883, phi_yaw: -0.07249649576929909, phi_add: 0.1698227794564993, dphi_roll: 0.40208190696437135, dphi_yaw: 0.07418212261611437, dphi_add: 0.0016345118534396418, bias: 0.17467782437605367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350249464614199, inter_leg: 1.04781134353287, stance_knee: 0.9917730261489556, swing_knee: 1.070278051289236, stance_ankle: 0.9754919759024826, swing_ankle: 0.933958431750418, hip_adduction: 1.0116334989837317}
    pd_gains:
      upper_body: {kp: 36.754992134352065, kd: 1.110942578359318}
      inter_leg: {kp: 28.161225567616086, kd: 0.2571914779704701}
      stance_knee: {kp: 39.653196027740094, kd: 1.062256868654324}
      swing_knee: {kp: 2.5827151016520773, kd: 0.05545504997382814}
      stance_ankle: {kp: 34.330331555628604, kd: 0.42819736655924856}
      swing_ankle: {kp: 6.661956259041805, kd: 0.4037628016250049}
      hip_adduction: {kp: 15.643218054977988, kd: 1.1072103077886566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12259541427048076, phi_a_st: 0.06215583960068066, dphi_b: -0.18237289111391422, dphi_k_st: 0.16809841937978742, dphi_k_sw: 0.07718064787728209, dphi_a_st: 0.04997120284125083, bias: -0.2844753241369196}
      inter_leg: {phi_t_st: 0.20416782441273776, phi_il: -0.09186842148195194, phi_k_st: 0.04123845077032732, phi_k_sw: -0.10413515635640318, phi_a_st: 0.15398710314797948, dphi_il: -0.4089043839851032, bias: 0.8107451304799282}
      stance_knee: {phi_k_st: -0.03508733981928241, dphi_k_st: -0.015680271768387214, bias: 0.04878253399872647}
      swing_knee: {phi_k_sw: 0.12526283964095783, dphi_k_sw: 0.017755847783065264, bias: -0.17657769099010884}
      stance_ankle: {phi_b: 0.07772921953314403, phi_k_st: -0.01605011519780078, phi_a_st: 0.1546947200174079, phi_a_sw: 0.1583766962024311, dphi_t_st: 0.04874322217043133, dphi_il: 0.0948680506254383, dphi_k_st: -0.12134285594724659, dphi_a_st: 0.030229212277157247, dphi_a_sw: 0.032050101885294335, bias: -0.4071376113332251}
      swing_ankle: {phi_a_sw: 0.03694241633095757, dphi_a_sw: 0.1973640916515345, bias: 0.02004902730119358}
      hip_adduction: {phi_a_st: 0.07376892615103538, dphi_a_st: 0.042032506161525, phi_roll: 0.0956789766793286, phi_yaw: -0.08232787431252814, phi_add: 0.17033973899065347, dphi_roll: 0.3485936233021937, dphi_yaw: 0.07865746746294265, dphi_add: -0.03152769244730769, bias: 0.16976574547091727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355482417068971, inter_leg: 1.0775033462637045, stance_knee: 0.9876500016064083, swing_knee: 1.0620786041078467, stance_ankle: 1.0008101757291925, swing_ankle: 0.9353591480322491, hip_adduction: 1.0531014357888082}
    pd_gains:
      upper_body: {kp: 36.72331876987104, kd: 1.0763694678826257}
      inter_leg: {kp: 28.157914760288637, kd: 0.24354323534467176}
      stance_knee: {kp: 39.63103324871056, kd: 1.120581499035608}
      swing_knee: {kp: 2.5960922484020794, kd: 0.04415681684821321}
      stance_ankle: {kp: 34.28219455283552, kd: 0.4569335956960588}
      swing_ankle: {kp: 6.6658001171870875, kd: 0.3869623166379016}
      hip_adduction: {kp: 15.594167183014562, kd: 1.151847203974508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09773393175916152, phi_a_st: 0.06278364070459293, dphi_b: -0.19086377737115398, dphi_k_st: 0.15146571294247357, dphi_k_sw: 0.057353308643351954, dphi_a_st: 0.014068118894831266, bias: -0.2674219935712218}
      inter_leg: {phi_t_st: 0.2124643295226493, phi_il: -0.07088405820811292, phi_k_st: 0.04838268494006858, phi_k_sw: -0.1246307894519778, phi_a_st: 0.15593199269632257, dphi_il: -0.43675629511293335, bias: 0.7896090636996833}
      stance_knee: {phi_k_st: -0.03880145279004222, dphi_k_st: -0.019915576186462364, bias: 0.04146351061420792}
      swing_knee: {phi_k_sw: 0.18405680480074293, dphi_k_sw: 0.017080505413498055, bias: -0.23736010018757073}
      stance_ankle: {phi_b: 0.07390625853898533, phi_k_st: -0.000833136202567566, phi_a_st: 0.14710351863676346, phi_a_sw: 0.17119757047115636, dphi_t_st: 0.07497931921357578, dphi_il: 0.09542936678053819, dphi_k_st: -0.10973755566510215, dphi_a_st: 0.029419183729699032, dphi_a_sw: 0.0475653020500345, bias: -0.41408950754586465}
      swing_ankle: {phi_a_sw: 0.06719721877662742, dphi_a_sw: 0.1830482117053253, bias: 0.023424805564979823}
      hip_adduction: {phi_a_st: 0.021918163250196625, dphi_a_st: 0.04581012378426395, phi_roll: 0.06450856613262511, phi_yaw: -0.07514020652648001, phi_add: 0.17128998653585148, dphi_roll: 0.4025954120991581, dphi_yaw: 0.08615511186418123, dphi_add: -0.01371670112011735, bias: 0.17484270195154364}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9455164709359893, inter_leg: 1.042386237885976, stance_knee: 1.0288019346423396, swing_knee: 1.063447843024443, stance_ankle: 0.9859619080208274, swing_ankle: 0.9111640467015761, hip_adduction: 1.0104194885673714}
    pd_gains:
      upper_body: {kp: 36.724528099632444, kd: 1.0857122012365987}
      inter_leg: {kp: 28.134189615389356, kd: 0.23478583239464457}
      stance_knee: {kp: 39.64149949334833, kd: 1.1063501574408496}
      swing_knee: {kp: 2.629686345980521, kd: 0.06413506209220382}
      stance_ankle: {kp: 34.325080429014065, kd: 0.41533072801095183}
      swing_ankle: {kp: 6.6238106747614784, kd: 0.3957305821933917}
      hip_adduction: {kp: 15.62885172164465, kd: 1.1073946591049524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1189466865201479, phi_a_st: 0.0651014799768262, dphi_b: -0.17640438906606537, dphi_k_st: 0.16087839611645552, dphi_k_sw: 0.06547096190388169, dphi_a_st: 0.026299195274925746, bias: -0.2800862219705109}
      inter_leg: {phi_t_st: 0.1821286321948178, phi_il: -0.06695353170233526, phi_k_st: 0.03315228057708121, phi_k_sw: -0.11911692018378597, phi_a_st: 0.1379362328607972, dphi_il: -0.4369461674405131, bias: 0.7969010466190904}
      stance_knee: {phi_k_st: -0.05289730520184153, dphi_k_st: 0.0006877655139394873, bias: 0.04669129182614865}
      swing_knee: {phi_k_sw: 0.1178932473660305, dphi_k_sw: 0.04282483474783449, bias: -0.23642775188941048}
      stance_ankle: {phi_b: 0.06664813469159918, phi_k_st: 0.0032424721628188553, phi_a_st: 0.15018918047462776, phi_a_sw: 0.13728330185102325, dphi_t_st: 0.06741635526801447, dphi_il: 0.07649408434323243, dphi_k_st: -0.10830099447170322, dphi_a_st: 0.04693396891369167, dphi_a_sw: 0.04237140524088469, bias: -0.41722696101449774}
      swing_ankle: {phi_a_sw: 0.019418943109918266, dphi_a_sw: 0.16614450180473792, bias: 0.041623000458014627}
      hip_adduction: {phi_a_st: 0.0423312682656841, dphi_a_st: 0.011499488524948974, phi_roll: 0.08244478872615739, phi_yaw: -0.0808353906438723, phi_add: 0.15534887861743457, dphi_roll: 0.3586851602206573, dphi_yaw: 0.07976309549377228, dphi_add: -0.024434474437290583, bias: 0.15654264910732907}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9739881018993907, inter_leg: 1.0877533183957406, stance_knee: 1.0432045518617625, swing_knee: 1.062164183945337, stance_ankle: 0.9909855936549705, swing_ankle: 0.9430572174219883, hip_adduction: 1.0490806985898578}
    pd_gains:
      upper_body: {kp: 36.77511336556215, kd: 1.1168882942926879}
      inter_leg: {kp: 28.165224314129517, kd: 0.25192422073107507}
      stance_knee: {kp: 39.63051744167501, kd: 1.1153480337716812}
      swing_knee: {kp: 2.5965946493078653, kd: 0.031361073674083514}
      stance_ankle: {kp: 34.29232298147683, kd: 0.4230667856525465}
      swing_ankle: {kp: 6.603170925418306, kd: 0.39691244167718087}
      hip_adduction: {kp: 15.572672316257636, kd: 1.1472352676574193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10334746454680002, phi_a_st: 0.056378200932859196, dphi_b: -0.18097683481813243, dphi_k_st: 0.14253839803431287, dphi_k_sw: 0.05419419950318608, dphi_a_st: 0.019815884494443638, bias: -0.29985807314656665}
      inter_leg: {phi_t_st: 0.17976013726850604, phi_il: -0.08511714630469315, phi_k_st: 0.06296079350043876, phi_k_sw: -0.11695048753058884, phi_a_st: 0.14437799983924815, dphi_il: -0.43344332226845234, bias: 0.79084491808833}
      stance_knee: {phi_k_st: -0.05334362641032362, dphi_k_st: -0.031811639664868385, bias: 0.05939968019774447}
      swing_knee: {phi_k_sw: 0.18995832628329837, dphi_k_sw: 0.04047452164400144, bias: -0.18837118095777747}
      stance_ankle: {phi_b: 0.09120552880566349, phi_k_st: -0.004713326356389774, phi_a_st: 0.15505633296961635, phi_a_sw: 0.17127238662923427, dphi_t_st: 0.07152560781824907, dphi_il: 0.09225276692788732, dphi_k_st: -0.10208541115129592, dphi_a_st: 0.036733450504851474, dphi_a_sw: 0.03747994061216885, bias: -0.4092358812020678}
      swing_ankle: {phi_a_sw: 0.06570985858267646, dphi_a_sw: 0.17001177047641863, bias: 0.01600881208804288}
      hip_adduction: {phi_a_st: 0.015231623372954993, dphi_a_st: 0.05481093937232523, phi_roll: 0.07082619819194308, phi_yaw: -0.06397117902159222, phi_add: 0.17045404099096087, dphi_roll: 0.3804940098497821, dphi_yaw: 0.0854630971523535, dphi_add: -0.004388644014043371, bias: 0.1747398350511885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391960533741053, inter_leg: 1.0490176763884826, stance_knee: 0.9829290606322576, swing_knee: 1.069186229148161, stance_ankle: 0.9803949690319126, swing_ankle: 0.9344989470864475, hip_adduction: 1.0299172991605023}
    pd_gains:
      upper_body: {kp: 36.75909171719627, kd: 1.1163440010541068}
      inter_leg: {kp: 28.151185941654383, kd: 0.25669464128215835}
      stance_knee: {kp: 39.62459332611596, kd: 1.0580629392336267}
      swing_knee: {kp: 2.5866499415748976, kd: 0.04606403232714342}
      stance_ankle: {kp: 34.33246098472288, kd: 0.42275205652298964}
      swing_ankle: {kp: 6.614199077173194, kd: 0.39888995845459685}
      hip_adduction: {kp: 15.580252324605242, kd: 1.1206482779169848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13389073427323941, phi_a_st: 0.027567458430011533, dphi_b: -0.18243387106808145, dphi_k_st: 0.17758852696460187, dphi_k_sw: 0.07445385508980551, dphi_a_st: -0.015549803934750417, bias: -0.28058789761503217}
      inter_leg: {phi_t_st: 0.19912484762392496, phi_il: -0.0867231039776813, phi_k_st: 0.04816159948919299, phi_k_sw: -0.10352945287522582, phi_a_st: 0.15941666967454166, dphi_il: -0.4370932401936474, bias: 0.8214691107030236}
      stance_knee: {phi_k_st: -0.04964063826060971, dphi_k_st: -0.0181230565532298, bias: 0.054733844934644664}
      swing_knee: {phi_k_sw: 0.16086686319408036, dphi_k_sw: 0.02606376537083759, bias: -0.16871662058310938}
      stance_ankle: {phi_b: 0.10229810441165216, phi_k_st: -0.012357798133080364, phi_a_st: 0.15739705345727598, phi_a_sw: 0.1651654074418997, dphi_t_st: 0.04824414059471744, dphi_il: 0.102256595463758, dphi_k_st: -0.07868175791072031, dphi_a_st: 0.02432627191244039, dphi_a_sw: 0.031670946068189036, bias: -0.4139187442546579}
      swing_ankle: {phi_a_sw: 0.08431170401632565, dphi_a_sw: 0.1895463175333797, bias: 0.01660395951596829}
      hip_adduction: {phi_a_st: 0.056938702319418624, dphi_a_st: 0.010246996002149004, phi_roll: 0.0914676330993804, phi_yaw: -0.09029410887948155, phi_add: 0.17840729263791577, dphi_roll: 0.4090167505303368, dphi_yaw: 0.06673040877190481, dphi_add: -0.043531115458900524, bias: 0.16514196726416844}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9368248961544795, inter_leg: 1.0254266331464512, stance_knee: 0.9826630343319992, swing_knee: 1.0709140216519208, stance_ankle: 0.9722330187933288, swing_ankle: 0.9164151344223278, hip_adduction: 1.0106891906568358}
    pd_gains:
      upper_body: {kp: 36.72895462431551, kd: 1.1219657506822849}
      inter_leg: {kp: 28.162170237658177, kd: 0.2599591623696641}
      stance_knee: {kp: 39.59402652849534, kd: 1.0691534626740524}
      swing_knee: {kp: 2.6174421536893537, kd: 0.037798665040940774}
      stance_ankle: {kp: 34.32282010804024, kd: 0.4192769272279331}
      swing_ankle: {kp: 6.666422321838379, kd: 0.4136743916469976}
      hip_adduction: {kp: 15.57181942562404, kd: 1.118326862843396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08818658263227197, phi_a_st: 0.06550304869270117, dphi_b: -0.18601001621722763, dphi_k_st: 0.1711275749119577, dphi_k_sw: 0.06384450427557495, dphi_a_st: 0.041619898917025513, bias: -0.28076365688365373}
      inter_leg: {phi_t_st: 0.18704135161160743, phi_il: -0.07033237696997882, phi_k_st: 0.032897489234726116, phi_k_sw: -0.09038690747140682, phi_a_st: 0.15852382159257516, dphi_il: -0.410520967090935, bias: 0.8104602939590869}
      stance_knee: {phi_k_st: -0.04815505418081567, dphi_k_st: -0.02406614616470625, bias: 0.04469916857778384}
      swing_knee: {phi_k_sw: 0.1285208903478772, dphi_k_sw: -0.0213517793061576, bias: -0.17313876816213625}
      stance_ankle: {phi_b: 0.07915177358424785, phi_k_st: -0.01690262815335554, phi_a_st: 0.14873303970420776, phi_a_sw: 0.161165244771151, dphi_t_st: 0.05977631813644582, dphi_il: 0.10867181885210805, dphi_k_st: -0.07513573971124422, dphi_a_st: 0.02635864986255927, dphi_a_sw: 0.017836499855259546, bias: -0.4178414037635149}
      swing_ankle: {phi_a_sw: 0.038821682204719876, dphi_a_sw: 0.18756247038930143, bias: 0.03949960465322695}
      hip_adduction: {phi_a_st: 0.07257314876485285, dphi_a_st: 0.06199548877327493, phi_roll: 0.07067703450528826, phi_yaw: -0.0762438891931558, phi_add: 0.1768682015941385, dphi_roll: 0.3571997928132525, dphi_yaw: 0.07886191181809388, dphi_add: 0.003494376093345655, bias: 0.16735710629630787}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9315326136433463, inter_leg: 1.0603749511276945, stance_knee: 1.0174019378432648, swing_knee: 1.0729671059442902, stance_ankle: 1.0103475079924389, swing_ankle: 0.9422303067177482, hip_adduction: 1.047686221287006}
    pd_gains:
      upper_body: {kp: 36.72789727293662, kd: 1.105927370679653}
      inter_leg: {kp: 28.17313137943047, kd: 0.2562244991753939}
      stance_knee: {kp: 39.624567535868486, kd: 1.0540892574804233}
      swing_knee: {kp: 2.5696456818634115, kd: 0.05516808172093058}
      stance_ankle: {kp: 34.286334565162186, kd: 0.46657466032502914}
      swing_ankle: {kp: 6.626397147199327, kd: 0.39627297134896877}
      hip_adduction: {kp: 15.651327606115423, kd: 1.1476858909789962}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1152093866166054, phi_a_st: 0.057431689409846304, dphi_b: -0.17738279550743805, dphi_k_st: 0.16606818767534257, dphi_k_sw: 0.05386075238744177, dphi_a_st: 0.026363903313668738, bias: -0.26535653915192076}
      inter_leg: {phi_t_st: 0.21256183443926152, phi_il: -0.07861578455773419, phi_k_st: 0.06510536541133449, phi_k_sw: -0.09149694599086429, phi_a_st: 0.15003031047443643, dphi_il: -0.4377504436188132, bias: 0.7831529418715614}
      stance_knee: {phi_k_st: -0.05226801302516676, dphi_k_st: -0.03825502882260666, bias: 0.05088884925675732}
      swing_knee: {phi_k_sw: 0.12825915608393149, dphi_k_sw: 0.031411611158632, bias: -0.24214701503154085}
      stance_ankle: {phi_b: 0.07074916020961061, phi_k_st: -0.022864947636926668, phi_a_st: 0.15040072397467977, phi_a_sw: 0.14735290841352428, dphi_t_st: 0.04865767206186104, dphi_il: 0.09726652212680834, dphi_k_st: -0.11273902727718449, dphi_a_st: 0.024291800741092606, dphi_a_sw: 0.04092544741582805, bias: -0.4178708028654365}
      swing_ankle: {phi_a_sw: 0.022527573134491507, dphi_a_sw: 0.167902610542038, bias: 0.03155080545691768}
      hip_adduction: {phi_a_st: 0.03172987948637641, dphi_a_st: 0.03862471176768079, phi_roll: 0.09041293563005252, phi_yaw: -0.06205184318291299, phi_add: 0.1444483760650655, dphi_roll: 0.36193037962878183, dphi_yaw: 0.08307040231369786, dphi_add: -0.003887991641588503, bias: 0.17815587957850768}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9272164227340366, inter_leg: 1.052405543315115, stance_knee: 0.9914530581936196, swing_knee: 1.0717301856087937, stance_ankle: 0.9863704648427881, swing_ankle: 0.9305771038564654, hip_adduction: 1.0588389212191578}
    pd_gains:
      upper_body: {kp: 36.772139375935424, kd: 1.1145445726835892}
      inter_leg: {kp: 28.132610625419176, kd: 0.25890131616718864}
      stance_knee: {kp: 39.65130639457139, kd: 1.0879392704950797}
      swing_knee: {kp: 2.5765192970096504, kd: 0.04396146301489004}
      stance_ankle: {kp: 34.3429425197656, kd: 0.42927194162846743}
      swing_ankle: {kp: 6.622609742632204, kd: 0.4024283399722818}
      hip_adduction: {kp: 15.657370549010633, kd: 1.159370045683797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11201617900806324, phi_a_st: 0.06270384647006326, dphi_b: -0.18118918552289925, dphi_k_st: 0.17591033538244635, dphi_k_sw: 0.09558782515511272, dphi_a_st: 0.04261591664014236, bias: -0.27298473817524355}
      inter_leg: {phi_t_st: 0.18724867330350708, phi_il: -0.0866899414436644, phi_k_st: 0.03796696348960009, phi_k_sw: -0.09396343916543683, phi_a_st: 0.17236259113896107, dphi_il: -0.4149419392709347, bias: 0.8090067336776497}
      stance_knee: {phi_k_st: -0.05696270191444344, dphi_k_st: -0.03530033130549711, bias: 0.037297891317564086}
      swing_knee: {phi_k_sw: 0.12685271351287, dphi_k_sw: 0.007025829810582432, bias: -0.1696881358781731}
      stance_ankle: {phi_b: 0.08618859423621421, phi_k_st: -0.029821768441766407, phi_a_st: 0.15350073628906016, phi_a_sw: 0.1678382950429086, dphi_t_st: 0.04785563029539598, dphi_il: 0.09060549666048857, dphi_k_st: -0.12061180592751153, dphi_a_st: 0.022607302032984992, dphi_a_sw: 0.009498325245983678, bias: -0.39808553724696477}
      swing_ankle: {phi_a_sw: 0.02896504118381631, dphi_a_sw: 0.16680444468924163, bias: 0.028922692809824034}
      hip_adduction: {phi_a_st: 0.04714775331459757, dphi_a_st: 0.07548595543517327, phi_roll: 0.04572942133999691, phi_yaw: -0.05077115352230503, phi_add: 0.1596831963933365, dphi_roll: 0.354070543375084, dphi_yaw: 0.08334328769063643, dphi_add: -0.03465709369508202, bias: 0.1736364304918233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327094049183806, inter_leg: 1.019410061459892, stance_knee: 0.9890216233559364, swing_knee: 1.0368555541058062, stance_ankle: 1.0112405721323365, swing_ankle: 0.9194541131232877, hip_adduction: 1.0255313922967935}
    pd_gains:
      upper_body: {kp: 36.727970596684685, kd: 1.082514823040827}
      inter_leg: {kp: 28.165589080082448, kd: 0.24962970370845547}
      stance_knee: {kp: 39.64286537599025, kd: 1.097768372235505}
      swing_knee: {kp: 2.614047676243133, kd: 0.038005419414372014}
      stance_ankle: {kp: 34.340793980000754, kd: 0.4293678740246466}
      swing_ankle: {kp: 6.612973683643917, kd: 0.4238932441024638}
      hip_adduction: {kp: 15.67234065973802, kd: 1.0989645990820511}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14339252705824704, phi_a_st: 0.04822224108911891, dphi_b: -0.17153473811539596, dphi_k_st: 0.16097522794334435, dphi_k_sw: 0.08165772567393281, dphi_a_st: 0.03103688914533145, bias: -0.2479435916274544}
      inter_leg: {phi_t_st: 0.22741018744830246, phi_il: -0.06695214301135224, phi_k_st: 0.050731356641249205, phi_k_sw: -0.12647438639120206, phi_a_st: 0.12932384618252749, dphi_il: -0.3987039094252385, bias: 0.8088321021906385}
      stance_knee: {phi_k_st: -0.052032757152736045, dphi_k_st: -0.0036688007800230386, bias: 0.03752277046079357}
      swing_knee: {phi_k_sw: 0.16976223535663046, dphi_k_sw: 0.01607764706856531, bias: -0.18421402378974885}
      stance_ankle: {phi_b: 0.10934101465450663, phi_k_st: -0.012142414519217107, phi_a_st: 0.14494204538486558, phi_a_sw: 0.14657238151952917, dphi_t_st: 0.057105298836791496, dphi_il: 0.10911884835436499, dphi_k_st: -0.13497870517873264, dphi_a_st: 0.02193534555122454, dphi_a_sw: 0.004661322350914892, bias: -0.39495063681975706}
      swing_ankle: {phi_a_sw: 0.0716785049614204, dphi_a_sw: 0.16553352980113883, bias: 0.03189731362781416}
      hip_adduction: {phi_a_st: 0.007313888664682241, dphi_a_st: 0.05931872240873303, phi_roll: 0.049601088935306833, phi_yaw: -0.07401449100957082, phi_add: 0.16001027324780606, dphi_roll: 0.37123724177576584, dphi_yaw: 0.054271136538129865, dphi_add: -0.02266938924541533, bias: 0.16438278811067658}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9684400624302989, inter_leg: 1.0754236109540507, stance_knee: 1.0469243378643447, swing_knee: 1.0607155897349536, stance_ankle: 0.9777197706242663, swing_ankle: 0.8962043464541787, hip_adduction: 1.0567816699049857}
    pd_gains:
      upper_body: {kp: 36.76117726073803, kd: 1.121101629243414}
      inter_leg: {kp: 28.161652833684034, kd: 0.24417920524305667}
      stance_knee: {kp: 39.6431457278923, kd: 1.0945869450256547}
      swing_knee: {kp: 2.587830862876936, kd: 0.03873655499406167}
      stance_ankle: {kp: 34.328289227262616, kd: 0.4160605374174242}
      swing_ankle: {kp: 6.608744874779399, kd: 0.4050425718802611}
      hip_adduction: {kp: 15.5769322696442, kd: 1.0942286689770608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10908805343780326, phi_a_st: 0.05417370162922365, dphi_b: -0.1640383438709302, dphi_k_st: 0.1529131059056886, dphi_k_sw: 0.07636225781758782, dphi_a_st: 0.009691310520423936, bias: -0.2898837519357633}
      inter_leg: {phi_t_st: 0.18052456545028103, phi_il: -0.08391102213227063, phi_k_st: 0.06273152131382848, phi_k_sw: -0.11873635803783442, phi_a_st: 0.1367263979930314, dphi_il: -0.43976311186799405, bias: 0.7832320951499686}
      stance_knee: {phi_k_st: -0.057141438745781065, dphi_k_st: -0.04276869359824171, bias: 0.061249679022147806}
      swing_knee: {phi_k_sw: 0.1222484270504075, dphi_k_sw: 0.03460399845683823, bias: -0.1832967997920464}
      stance_ankle: {phi_b: 0.08508364574972935, phi_k_st: 0.009136893806749436, phi_a_st: 0.13008262835888998, phi_a_sw: 0.16622402334388472, dphi_t_st: 0.06937283043431373, dphi_il: 0.07680202739590977, dphi_k_st: -0.08799998201207637, dphi_a_st: 0.02739056452678852, dphi_a_sw: 0.028223878147927303, bias: -0.4035946142134782}
      swing_ankle: {phi_a_sw: 0.04568932288788682, dphi_a_sw: 0.18132792877163156, bias: 0.018276872802326205}
      hip_adduction: {phi_a_st: 0.03428571656540799, dphi_a_st: 0.04167385918692724, phi_roll: 0.05843127904490241, phi_yaw: -0.0831703642228312, phi_add: 0.1797808031052298, dphi_roll: 0.38838244791143717, dphi_yaw: 0.0791154817140023, dphi_add: -0.009788076440447257, bias: 0.16922196610678789}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9414661625964728, inter_leg: 1.042318947746807, stance_knee: 0.9883092678753468, swing_knee: 1.0668238506896328, stance_ankle: 0.9825204245717731, swing_ankle: 0.9343904532084018, hip_adduction: 1.0191173590517002}
    pd_gains:
      upper_body: {kp: 36.75876424212669, kd: 1.1111424004368593}
      inter_leg: {kp: 28.163288131104917, kd: 0.2486488989997324}
      stance_knee: {kp: 39.65760820646469, kd: 1.062499151836014}
      swing_knee: {kp: 2.5833221205011925, kd: 0.0491539254393341}
      stance_ankle: {kp: 34.3256462300877, kd: 0.4327582623535513}
      swing_ankle: {kp: 6.658240262629909, kd: 0.40803865535678274}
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
      upper_body: {phi_b: 0.1146297159291736, phi_a_st: 0.06110786016781441, dphi_b: -0.1913500494194611, dphi_k_st: 0.1667859364151604, dphi_k_sw: 0.08128864496163171, dphi_a_st: 0.040993645065760614, bias: -0.2790327129440877}
      inter_leg: {phi_t_st: 0.20712037265667346, phi_il: -0.0949939237863279, phi_k_st: 0.043832719355584006, phi_k_sw: -0.09480216596485258, phi_a_st: 0.16530460728934335, dphi_il: -0.4238750379465819, bias: 0.8113760482313984}
      stance_knee: {phi_k_st: -0.0315366695619897, dphi_k_st: -0.025521678472967952, bias: 0.043097989097168485}
      swing_knee: {phi_k_sw: 0.12170649815880778, dphi_k_sw: 0.022580836700256072, bias: -0.16737767186020558}
      stance_ankle: {phi_b: 0.08319922965016363, phi_k_st: -0.017577021456850746, phi_a_st: 0.14413706528544934, phi_a_sw: 0.1575889139288711, dphi_t_st: 0.054847153890369364, dphi_il: 0.09950823706941107, dphi_k_st: -0.11128818841427482, dphi_a_st: 0.0269904401177279, dphi_a_sw: 0.03179127440845263, bias: -0.40974762863943803}
      swing_ankle: {phi_a_sw: 0.022655428653723345, dphi_a_sw: 0.18081865997169866, bias: 0.026573391827228864}
      hip_adduction: {phi_a_st: 0.06960411694137786, dphi_a_st: 0.042018637486021304, phi_roll: 0.08691917041622377, phi_yaw: -0.08482272118339325, phi_add: 0.16211792679121412, dphi_roll: 0.35526960644047445, dphi_yaw: 0.07772783640601975, dphi_add: -0.02833833470548947, bias: 0.18051386860098337}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324388676655057, inter_leg: 1.0677292375625276, stance_knee: 1.0170696348248445, swing_knee: 1.050518250982891, stance_ankle: 0.9774216320350713, swing_ankle: 0.9338104809174332, hip_adduction: 1.0391388129104724}
    pd_gains:
      upper_body: {kp: 36.76498614264436, kd: 1.128752039241175}
      inter_leg: {kp: 28.16139225080967, kd: 0.2486976184262309}
      stance_knee: {kp: 39.613908876391214, kd: 1.0867982836747208}
      swing_knee: {kp: 2.5808667214749863, kd: 0.0405191501649578}
      stance_ankle: {kp: 34.325099567779304, kd: 0.41868480512442796}
      swing_ankle: {kp: 6.692125940929835, kd: 0.4005884640365631}
      hip_adduction: {kp: 15.66557696604489, kd: 1.1539715488085691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11276192194175758, phi_a_st: 0.051540681387315296, dphi_b: -0.1930919190428536, dphi_k_st: 0.16182921214175972, dphi_k_sw: 0.0663044515827, dphi_a_st: 0.02799435555437487, bias: -0.2843483074617705}
      inter_leg: {phi_t_st: 0.19264377431773883, phi_il: -0.08877390150943835, phi_k_st: 0.060461741244893105, phi_k_sw: -0.14077916860605436, phi_a_st: 0.15052067397328478, dphi_il: -0.4363585841527231, bias: 0.8107167426599395}
      stance_knee: {phi_k_st: -0.04653028375157808, dphi_k_st: -0.004388370660141484, bias: 0.048637659176587855}
      swing_knee: {phi_k_sw: 0.12297628504483829, dphi_k_sw: 0.012442007936305595, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.09678004394662795, phi_k_st: 0.008593348428927427, phi_a_st: 0.15208240283882843, phi_a_sw: 0.14663201022512856, dphi_t_st: 0.05327593545622342, dphi_il: 0.09188837331377024, dphi_k_st: -0.09718581635624357, dphi_a_st: 0.029074932914990786, dphi_a_sw: 0.016266964906170148, bias: -0.40290241626827605}
      swing_ankle: {phi_a_sw: 0.061062700907849696, dphi_a_sw: 0.18251981161960867, bias: 0.022221249726037937}
      hip_adduction: {phi_a_st: 0.04450123999118076, dphi_a_st: 0.034924365115141895, phi_roll: 0.05475693477800536, phi_yaw: -0.08593373450471073, phi_add: 0.18538334457555988, dphi_roll: 0.3549706743695902, dphi_yaw: 0.08681646806850472, dphi_add: -0.006082695331475119, bias: 0.16827339314162543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.949005849103355, inter_leg: 1.0375626842016585, stance_knee: 1.0147999057078243, swing_knee: 1.0445903022007188, stance_ankle: 0.9927928456323584, swing_ankle: 0.9370928543972795, hip_adduction: 1.0325629744699825}
    pd_gains:
      upper_body: {kp: 36.73406415131575, kd: 1.115614693607698}
      inter_leg: {kp: 28.15737053321597, kd: 0.2252434746145178}
      stance_knee: {kp: 39.62621024854251, kd: 1.0922688769960387}
      swing_knee: {kp: 2.622338081388135, kd: 0.05387094431640299}
      stance_ankle: {kp: 34.33495860602238, kd: 0.4242518288868705}
      swing_ankle: {kp: 6.615844895893717, kd: 0.3470095061103501}
      hip_adduction: {kp: 15.598833137264284, kd: 1.1684507895869103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11915858335512432, phi_a_st: 0.05417707947893536, dphi_b: -0.1516128065397383, dphi_k_st: 0.17813811742988278, dphi_k_sw: 0.07776844345731075, dphi_a_st: 0.0345630538898545, bias: -0.2634000026361954}
      inter_leg: {phi_t_st: 0.19876099238604047, phi_il: -0.07848385631003713, phi_k_st: 0.06200236090160673, phi_k_sw: -0.13019092644316585, phi_a_st: 0.13098749418164893, dphi_il: -0.3905607052499136, bias: 0.7837165763886118}
      stance_knee: {phi_k_st: -0.06552155738156472, dphi_k_st: -0.04004679634856626, bias: 0.044343715384981795}
      swing_knee: {phi_k_sw: 0.12697589395052358, dphi_k_sw: 0.016464553839258777, bias: -0.1859825770229004}
      stance_ankle: {phi_b: 0.08243516303717632, phi_k_st: -0.0007549041369016556, phi_a_st: 0.15578915291726872, phi_a_sw: 0.15358777269031673, dphi_t_st: 0.06637461451858422, dphi_il: 0.08185099612700542, dphi_k_st: -0.08698727929375379, dphi_a_st: 0.032884676963206905, dphi_a_sw: 0.02832127927105871, bias: -0.40174610092877266}
      swing_ankle: {phi_a_sw: 0.0482956530560023, dphi_a_sw: 0.18475653293735061, bias: 0.028887498313496223}
      hip_adduction: {phi_a_st: 0.04147463750661885, dphi_a_st: 0.04123905936746015, phi_roll: 0.06031179695222599, phi_yaw: -0.0718766817014143, phi_add: 0.1681563830341125, dphi_roll: 0.3973597317305801, dphi_yaw: 0.07608282507114096, dphi_add: -0.0022320230500035496, bias: 0.18552913341581143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491322320444634, inter_leg: 1.0812889010424414, stance_knee: 1.0315583676518638, swing_knee: 1.0722507255196636, stance_ankle: 0.9666772333515019, swing_ankle: 0.9299851321373602, hip_adduction: 1.0137162515718183}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.119960444767858}
      inter_leg: {kp: 28.152250728186875, kd: 0.25275482768191054}
      stance_knee: {kp: 39.598440122970665, kd: 1.1126241991426362}
      swing_knee: {kp: 2.6276348940778687, kd: 0.03854717215264992}
      stance_ankle: {kp: 34.348696606313, kd: 0.42248586262792204}
      swing_ankle: {kp: 6.660694919940303, kd: 0.4317849310166679}
      hip_adduction: {kp: 15.574018463744155, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.0667325252415142, dphi_b: -0.19016408210980495, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.07513662766208377, dphi_a_st: 0.028587736459146612, bias: -0.28190924233678566}
      inter_leg: {phi_t_st: 0.1951954955654419, phi_il: -0.07956154272486578, phi_k_st: 0.02642482709755515, phi_k_sw: -0.12254472175037806, phi_a_st: 0.15321595589289635, dphi_il: -0.41374170559924417, bias: 0.802203838701509}
      stance_knee: {phi_k_st: -0.043413850220549215, dphi_k_st: 0.04022786945445772, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.005239862591606266, bias: -0.17906732369734785}
      stance_ankle: {phi_b: 0.09032846637315876, phi_k_st: 0.0029108284416107695, phi_a_st: 0.16867666023489336, phi_a_sw: 0.16671176657807107, dphi_t_st: 0.04213365975372853, dphi_il: 0.1046847670552394, dphi_k_st: -0.0962466593036647, dphi_a_st: 0.010275588737651276, dphi_a_sw: 0.02000211864128314, bias: -0.41250375658569943}
      swing_ankle: {phi_a_sw: 0.03320010468078045, dphi_a_sw: 0.15457119644956607, bias: 0.04144271208772811}
      hip_adduction: {phi_a_st: 0.07066010986044145, dphi_a_st: 0.06321719037573124, phi_roll: 0.06565129716673947, phi_yaw: -0.08703308226291805, phi_add: 0.1684239201918096, dphi_roll: 0.39987362792879233, dphi_yaw: 0.08351884455159782, dphi_add: 0.0008361833903444155, bias: 0.16819308758253498}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930034304137086, inter_leg: 1.067952418612294, stance_knee: 0.9860539415257334, swing_knee: 1.0542415089855857, stance_ankle: 1.007345386180852, swing_ankle: 0.9404016089514249, hip_adduction: 1.0509732940870655}
    pd_gains:
      upper_body: {kp: 36.785955268689634, kd: 1.1166407667545417}
      inter_leg: {kp: 28.162157007363735, kd: 0.25205394744737164}
      stance_knee: {kp: 39.62884875838852, kd: 1.116160590315705}
      swing_knee: {kp: 2.5973028188874463, kd: 0.05684535956164948}
      stance_ankle: {kp: 34.341027616832065, kd: 0.4095074798391407}
      swing_ankle: {kp: 6.682203206557654, kd: 0.3893721454507088}
      hip_adduction: {kp: 15.60515222021484, kd: 1.16074226600208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09981696359298839, phi_a_st: 0.055852480012635375, dphi_b: -0.16383398442629926, dphi_k_st: 0.1682049462655083, dphi_k_sw: 0.0607131059888564, dphi_a_st: 0.030550421175395644, bias: -0.28420549358990066}
      inter_leg: {phi_t_st: 0.19343134946359045, phi_il: -0.08373034637458193, phi_k_st: 0.039675943353537683, phi_k_sw: -0.11243524917041119, phi_a_st: 0.12313561611718343, dphi_il: -0.43342493774442464, bias: 0.8046760335914578}
      stance_knee: {phi_k_st: -0.046576979273318685, dphi_k_st: 0.031467556003230625, bias: 0.0529581966882405}
      swing_knee: {phi_k_sw: 0.18461872501525495, dphi_k_sw: 0.0110223267925772, bias: -0.18993107783008767}
      stance_ankle: {phi_b: 0.09564369699552175, phi_k_st: -0.003911834205753041, phi_a_st: 0.15965209785580528, phi_a_sw: 0.16501165863055606, dphi_t_st: 0.045679858871537256, dphi_il: 0.1012595324155495, dphi_k_st: -0.10927095276885064, dphi_a_st: 0.0323920051421191, dphi_a_sw: 0.016445032279543033, bias: -0.4146270548738966}
      swing_ankle: {phi_a_sw: 0.06780652848343408, dphi_a_sw: 0.15228195702490066, bias: 0.035191755907094245}
      hip_adduction: {phi_a_st: 0.01840539654098344, dphi_a_st: 0.04980311682200375, phi_roll: 0.051086931118487416, phi_yaw: -0.06950154689516914, phi_add: 0.1587191187033269, dphi_roll: 0.3594891474492033, dphi_yaw: 0.08304666696232355, dphi_add: -0.004250138108179473, bias: 0.17308614727485064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9424939664195319, inter_leg: 1.0784451839909004, stance_knee: 1.0135014951103463, swing_knee: 1.0529540585709325, stance_ankle: 0.951580114625974, swing_ankle: 0.8818501048947962, hip_adduction: 1.0387408416029182}
    pd_gains:
      upper_body: {kp: 36.79113270131943, kd: 1.1298921471644585}
      inter_leg: {kp: 28.13845144491886, kd: 0.279321033734993}
      stance_knee: {kp: 39.62499251056257, kd: 1.0947297399196492}
      swing_knee: {kp: 2.630179783561293, kd: 0.0539144160350967}
      stance_ankle: {kp: 34.33708690795171, kd: 0.413983972131841}
      swing_ankle: {kp: 6.609948275680272, kd: 0.4063862878277267}
      hip_adduction: {kp: 15.651951691180576, kd: 1.1579342585289265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1263711702923738, phi_a_st: 0.06657981900507845, dphi_b: -0.1575606585117348, dphi_k_st: 0.18001680425159416, dphi_k_sw: 0.05966605664595745, dphi_a_st: 0.03809658348729009, bias: -0.2933080834848316}
      inter_leg: {phi_t_st: 0.21783516910614606, phi_il: -0.08534907922567588, phi_k_st: 0.05736032299452666, phi_k_sw: -0.12817061853142336, phi_a_st: 0.14861060423184336, dphi_il: -0.4288244583034791, bias: 0.7983047442019806}
      stance_knee: {phi_k_st: -0.034013846110368895, dphi_k_st: -0.021607466947834976, bias: 0.04990812881943731}
      swing_knee: {phi_k_sw: 0.1585916893662681, dphi_k_sw: 0.013169047218259067, bias: -0.23436071018784624}
      stance_ankle: {phi_b: 0.09741512466679705, phi_k_st: 0.0023515183819584266, phi_a_st: 0.15153009732475198, phi_a_sw: 0.16337499957430043, dphi_t_st: 0.06891890165203007, dphi_il: 0.10958041489370934, dphi_k_st: -0.11519803348231197, dphi_a_st: 0.030273087694480522, dphi_a_sw: 0.01356163223140053, bias: -0.3984640618690574}
      swing_ankle: {phi_a_sw: 0.08249690490571182, dphi_a_sw: 0.18908920096315715, bias: 0.01487400397745221}
      hip_adduction: {phi_a_st: 0.045140022888896174, dphi_a_st: 0.026504858759925573, phi_roll: 0.05034541335449559, phi_yaw: -0.060934548487630455, phi_add: 0.17810245969068503, dphi_roll: 0.4149418082788584, dphi_yaw: 0.11256960404923273, dphi_add: -0.018260583229874477, bias: 0.16242216320011788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428720016920741, inter_leg: 1.078075440724139, stance_knee: 1.0197561236571644, swing_knee: 1.0723433811516465, stance_ankle: 0.9571297144655937, swing_ankle: 0.917395250178988, hip_adduction: 1.0508767023046095}
    pd_gains:
      upper_body: {kp: 36.776592564729384, kd: 1.1113143476085319}
      inter_leg: {kp: 28.170720272423726, kd: 0.25615977023568337}
      stance_knee: {kp: 39.607905477942126, kd: 1.090557504497869}
      swing_knee: {kp: 2.5764876924209035, kd: 0.044347126433121616}
      stance_ankle: {kp: 34.327068061858384, kd: 0.41896611817990487}
      swing_ankle: {kp: 6.618299193539823, kd: 0.38694899365558727}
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
      upper_body: {phi_b: 0.10440042753038697, phi_a_st: 0.0577859200939409, dphi_b: -0.16172678169560528, dphi_k_st: 0.16654227626100507, dphi_k_sw: 0.0934727678113321, dphi_a_st: 0.026549253585853742, bias: -0.30014216028242235}
      inter_leg: {phi_t_st: 0.17992973783539057, phi_il: -0.08778145930124422, phi_k_st: 0.03830146048479421, phi_k_sw: -0.08672595377487283, phi_a_st: 0.12676301950110772, dphi_il: -0.4347613413921144, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.054066746236769804, dphi_k_st: -0.022287727959178966, bias: 0.046868410763145976}
      swing_knee: {phi_k_sw: 0.12011149246348182, dphi_k_sw: -0.0006187654004505111, bias: -0.17624574852466166}
      stance_ankle: {phi_b: 0.07085200308380289, phi_k_st: -0.023446000143984097, phi_a_st: 0.1474646767305108, phi_a_sw: 0.14708172307310902, dphi_t_st: 0.04893341161502077, dphi_il: 0.09274730668497154, dphi_k_st: -0.11792503313973317, dphi_a_st: 0.020931122840167612, dphi_a_sw: 0.030768086904634392, bias: -0.41100280593354177}
      swing_ankle: {phi_a_sw: 0.027374981573090575, dphi_a_sw: 0.1954986920368457, bias: 0.030358561440958345}
      hip_adduction: {phi_a_st: 0.04621140877459772, dphi_a_st: 0.07271592234279045, phi_roll: 0.0467750082789158, phi_yaw: -0.07022095988459964, phi_add: 0.15445147581397692, dphi_roll: 0.36077623087863187, dphi_yaw: 0.07063778602011726, dphi_add: -0.04183563017640391, bias: 0.16941534961403312}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9349878066759457, inter_leg: 1.0678022923127497, stance_knee: 1.020324337496464, swing_knee: 1.0395413347390505, stance_ankle: 0.9606065300346822, swing_ankle: 0.93992906406397, hip_adduction: 1.0445535811103983}
    pd_gains:
      upper_body: {kp: 36.73385647398261, kd: 1.1180712938146897}
      inter_leg: {kp: 28.149598148883175, kd: 0.24712823600979666}
      stance_knee: {kp: 39.616722501768166, kd: 1.0929214551493343}
      swing_knee: {kp: 2.6416790269677803, kd: 0.044497645606017544}
      stance_ankle: {kp: 34.321633576322746, kd: 0.42681771890500353}
      swing_ankle: {kp: 6.6918847895269185, kd: 0.3922159213330067}
      hip_adduction: {kp: 15.674696427862868, kd: 1.16499251440642}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09612701770361806, phi_a_st: 0.054992024556239, dphi_b: -0.1958775094235802, dphi_k_st: 0.1639916520616785, dphi_k_sw: 0.09143564753149296, dphi_a_st: 0.023585368966910103, bias: -0.281366716435722}
      inter_leg: {phi_t_st: 0.19553586627143166, phi_il: -0.08107954990500553, phi_k_st: 0.03871484321192822, phi_k_sw: -0.12392220647050994, phi_a_st: 0.14022454688548697, dphi_il: -0.40049051813231196, bias: 0.7947453113552332}
      stance_knee: {phi_k_st: -0.0477701628206061, dphi_k_st: -0.02504976854995508, bias: 0.03841053004443147}
      swing_knee: {phi_k_sw: 0.15373587561276209, dphi_k_sw: 0.01379907892072589, bias: -0.19269581605947408}
      stance_ankle: {phi_b: 0.09296414372540591, phi_k_st: 0.0055907316826739, phi_a_st: 0.16698483243391107, phi_a_sw: 0.13922282587435403, dphi_t_st: 0.05923149876539326, dphi_il: 0.0914343291517341, dphi_k_st: -0.07571398888359077, dphi_a_st: 0.036328829735609754, dphi_a_sw: 0.038463330454402055, bias: -0.4045700535705887}
      swing_ankle: {phi_a_sw: 0.0232629175756628, dphi_a_sw: 0.14074120320977795, bias: 0.03915490882449923}
      hip_adduction: {phi_a_st: 0.0760128706648218, dphi_a_st: 0.07352884764224818, phi_roll: 0.058550926916660154, phi_yaw: -0.07426205342141984, phi_add: 0.16399615520393632, dphi_roll: 0.40448699811008276, dphi_yaw: 0.07392128358977294, dphi_add: 0.008552634887738522, bias: 0.15305826541260126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9547037275190419, inter_leg: 1.0168850332027755, stance_knee: 0.9892457074019975, swing_knee: 1.0546389374154361, stance_ankle: 0.9836034260283105, swing_ankle: 0.9328724961880579, hip_adduction: 1.041862442695892}
    pd_gains:
      upper_body: {kp: 36.75332515320863, kd: 1.1120318312258133}
      inter_leg: {kp: 28.157454880382748, kd: 0.2462418700371564}
      stance_knee: {kp: 39.6201054975006, kd: 1.0603210232691906}
      swing_knee: {kp: 2.5809374831287992, kd: 0.05337327626794844}
      stance_ankle: {kp: 34.347045728259154, kd: 0.41667292356776814}
      swing_ankle: {kp: 6.65702725922201, kd: 0.3538374526891601}
      hip_adduction: {kp: 15.597697321595128, kd: 1.1708574279918615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11121406316891776, phi_a_st: 0.059396194985993675, dphi_b: -0.1825075682207133, dphi_k_st: 0.16931460390341393, dphi_k_sw: 0.0679681410058426, dphi_a_st: 0.04220022879717625, bias: -0.24828627985917662}
      inter_leg: {phi_t_st: 0.198855745701027, phi_il: -0.08920326214003534, phi_k_st: 0.06435577474429346, phi_k_sw: -0.09860934254156789, phi_a_st: 0.12979987934771495, dphi_il: -0.39117059154393485, bias: 0.8008466417164493}
      stance_knee: {phi_k_st: -0.03659906509902933, dphi_k_st: -0.005784650589242147, bias: 0.05029533464444924}
      swing_knee: {phi_k_sw: 0.16742204946879363, dphi_k_sw: 0.020203610597015063, bias: -0.17240250717058428}
      stance_ankle: {phi_b: 0.08224413868205643, phi_k_st: -0.018385461296507793, phi_a_st: 0.1529152109311888, phi_a_sw: 0.164896353986394, dphi_t_st: 0.059435685033535836, dphi_il: 0.10580464704322236, dphi_k_st: -0.08073673235209342, dphi_a_st: 0.02376874788632157, dphi_a_sw: 0.036337269446345924, bias: -0.41162108213304294}
      swing_ankle: {phi_a_sw: 0.02821450930810379, dphi_a_sw: 0.19085931841433237, bias: 0.019345463877358134}
      hip_adduction: {phi_a_st: 0.06917687666048507, dphi_a_st: 0.040284764903183695, phi_roll: 0.09086173590521485, phi_yaw: -0.08787349292930861, phi_add: 0.14901732592894196, dphi_roll: 0.3578515910327486, dphi_yaw: 0.05419642458979281, dphi_add: -0.030784623952320525, bias: 0.17570819580239552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445280358957503, inter_leg: 1.0335857061743219, stance_knee: 1.0388360940340344, swing_knee: 1.0565657577167156, stance_ankle: 0.9720908726015781, swing_ankle: 0.9221536439112079, hip_adduction: 1.0229839476346163}
    pd_gains:
      upper_body: {kp: 36.76698563107343, kd: 1.0974798497420886}
      inter_leg: {kp: 28.149658069244726, kd: 0.2562778600093142}
      stance_knee: {kp: 39.609741476214644, kd: 1.0845520583567432}
      swing_knee: {kp: 2.5533360062058645, kd: 0.061388989325474166}
      stance_ankle: {kp: 34.31526497641836, kd: 0.4336479968360681}
      swing_ankle: {kp: 6.625011468521311, kd: 0.38458800112220104}
      hip_adduction: {kp: 15.626575610638056, kd: 1.1452132827551984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12235220662055533, phi_a_st: 0.059941881037968686, dphi_b: -0.16388428122616766, dphi_k_st: 0.16994611000757334, dphi_k_sw: 0.0808292584170125, dphi_a_st: 0.04294377115055083, bias: -0.2773419345212056}
      inter_leg: {phi_t_st: 0.17845542727910502, phi_il: -0.06666838593162207, phi_k_st: 0.06447795253546429, phi_k_sw: -0.12750250249793424, phi_a_st: 0.10283922734629543, dphi_il: -0.43420992123580493, bias: 0.7872858778644086}
      stance_knee: {phi_k_st: -0.03918852472782629, dphi_k_st: 0.01810107754981104, bias: 0.04970713788736965}
      swing_knee: {phi_k_sw: 0.12211232033583926, dphi_k_sw: 0.03218951981584586, bias: -0.2300895911853586}
      stance_ankle: {phi_b: 0.1002989959021886, phi_k_st: -0.020216215654772645, phi_a_st: 0.14152348530337597, phi_a_sw: 0.14648012322972706, dphi_t_st: 0.06444948092768496, dphi_il: 0.10341357814351697, dphi_k_st: -0.08897692803702109, dphi_a_st: 0.028319771040351913, dphi_a_sw: 0.04254211423593491, bias: -0.394831509475289}
      swing_ankle: {phi_a_sw: 0.0714766324938061, dphi_a_sw: 0.15036845652058198, bias: 0.025649800092683465}
      hip_adduction: {phi_a_st: 0.0957166142515552, dphi_a_st: 0.011890258570995954, phi_roll: 0.08479380652371085, phi_yaw: -0.06793437790202482, phi_add: 0.17449749605041692, dphi_roll: 0.32888668719002184, dphi_yaw: 0.07099963201677147, dphi_add: -0.02989518701647221, bias: 0.152469186693386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930034304137086, inter_leg: 1.067952418612294, stance_knee: 0.9860539415257334, swing_knee: 1.0722507255196636, stance_ankle: 0.9952191873304217, swing_ankle: 0.9131645662453551, hip_adduction: 1.0509732940870655}
    pd_gains:
      upper_body: {kp: 36.721533383010275, kd: 1.0801127706733917}
      inter_leg: {kp: 28.162157007363735, kd: 0.25205394744737164}
      stance_knee: {kp: 39.61501041823228, kd: 1.1141968325681606}
      swing_knee: {kp: 2.5973028188874463, kd: 0.047739218933924736}
      stance_ankle: {kp: 34.29000527681456, kd: 0.45884908235351035}
      swing_ankle: {kp: 6.664170411628497, kd: 0.3893721454507088}
      hip_adduction: {kp: 15.574018463744155, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.06588991954695834, dphi_b: -0.16950470944616694, dphi_k_st: 0.15690175056262376, dphi_k_sw: 0.07513662766208377, dphi_a_st: 0.028587736459146612, bias: -0.2664498729778569}
      inter_leg: {phi_t_st: 0.21195039082755582, phi_il: -0.07956154272486578, phi_k_st: 0.05824234804246395, phi_k_sw: -0.12949245401931805, phi_a_st: 0.15294571106910598, dphi_il: -0.3914395070496627, bias: 0.7822138852776451}
      stance_knee: {phi_k_st: -0.046576979273318685, dphi_k_st: -0.027401285464735768, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.005239862591606266, bias: -0.1881836520394468}
      stance_ankle: {phi_b: 0.07585992897047789, phi_k_st: 0.0029108284416107695, phi_a_st: 0.16001161026341282, phi_a_sw: 0.16501165863055606, dphi_t_st: 0.04213365975372853, dphi_il: 0.09500191397495465, dphi_k_st: -0.10927095276885064, dphi_a_st: 0.024576223151763468, dphi_a_sw: 0.03581925898684796, bias: -0.4195035422061586}
      swing_ankle: {phi_a_sw: 0.06780652848343408, dphi_a_sw: 0.15457119644956607, bias: 0.04144271208772811}
      hip_adduction: {phi_a_st: 0.030119163004762695, dphi_a_st: 0.0559458229227002, phi_roll: 0.04370613489931587, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.39987362792879233, dphi_yaw: 0.08304666696232355, dphi_add: -0.01111965451747585, bias: 0.17111359073815482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9598689233429647, inter_leg: 1.0152562286162838, stance_knee: 1.0235066010192715, swing_knee: 1.0477234372563955, stance_ankle: 0.9843153171298552, swing_ankle: 0.8797150533569542, hip_adduction: 1.0442902272364942}
    pd_gains:
      upper_body: {kp: 36.777763183923916, kd: 1.0862532927388668}
      inter_leg: {kp: 28.192015374371515, kd: 0.2317531489439779}
      stance_knee: {kp: 39.62067448667415, kd: 1.080289597578341}
      swing_knee: {kp: 2.558765415389829, kd: 0.05263647076438323}
      stance_ankle: {kp: 34.34717656105663, kd: 0.41061222842138956}
      swing_ankle: {kp: 6.630831608490633, kd: 0.3470783396178046}
      hip_adduction: {kp: 15.596716271249491, kd: 1.1641406533738685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1059517891684491, phi_a_st: 0.05537561110870533, dphi_b: -0.15451050798719956, dphi_k_st: 0.1715819439281282, dphi_k_sw: 0.09633258647404895, dphi_a_st: 0.03201879562858455, bias: -0.2491029243944731}
      inter_leg: {phi_t_st: 0.19768310612792805, phi_il: -0.08999168921325713, phi_k_st: 0.05092733810727709, phi_k_sw: -0.10493652250868467, phi_a_st: 0.12898512497222964, dphi_il: -0.3855373318409864, bias: 0.8011243073346582}
      stance_knee: {phi_k_st: -0.044325168386252584, dphi_k_st: -0.0035427035546386418, bias: 0.058883173459917094}
      swing_knee: {phi_k_sw: 0.1709121958060823, dphi_k_sw: 0.01832765574294291, bias: -0.2468733107693654}
      stance_ankle: {phi_b: 0.11236571345123625, phi_k_st: 0.010173300480992737, phi_a_st: 0.16731136651657252, phi_a_sw: 0.14659801684322674, dphi_t_st: 0.060754715747568626, dphi_il: 0.10175606879014557, dphi_k_st: -0.0866516421310397, dphi_a_st: 0.030938240237972297, dphi_a_sw: 0.035655148799442385, bias: -0.41004810247262063}
      swing_ankle: {phi_a_sw: 0.022489415465976458, dphi_a_sw: 0.15716737313935797, bias: 0.03008096080813993}
      hip_adduction: {phi_a_st: 0.11003862769623018, dphi_a_st: 0.04870149491415864, phi_roll: 0.06247544988147575, phi_yaw: -0.0656844674687629, phi_add: 0.1393803842070839, dphi_roll: 0.3639881468760713, dphi_yaw: 0.055489288147140624, dphi_add: -0.022345216213408327, bias: 0.15250191406661506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361201440768842, inter_leg: 1.0725654680193912, stance_knee: 1.0335032424342272, swing_knee: 1.074657362149694, stance_ankle: 1.0056669232986526, swing_ankle: 0.9071601328205301, hip_adduction: 1.014310607904716}
    pd_gains:
      upper_body: {kp: 36.73318753347192, kd: 1.1180997443592873}
      inter_leg: {kp: 28.138261974898967, kd: 0.25045390215869}
      stance_knee: {kp: 39.614811841162236, kd: 1.0968169405195873}
      swing_knee: {kp: 2.5513299034048527, kd: 0.04166372196896178}
      stance_ankle: {kp: 34.35214053495094, kd: 0.42900755053653516}
      swing_ankle: {kp: 6.607522125648591, kd: 0.42833721426593097}
      hip_adduction: {kp: 15.578983970241765, kd: 1.1717444395017989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13477494540102872, phi_a_st: 0.06815188885992624, dphi_b: -0.16679929132731988, dphi_k_st: 0.16294097102592586, dphi_k_sw: 0.07829332329746354, dphi_a_st: 0.031033130342315716, bias: -0.2885849746126349}
      inter_leg: {phi_t_st: 0.21143509562884563, phi_il: -0.08347655255747566, phi_k_st: 0.04980144877509186, phi_k_sw: -0.11511324157596528, phi_a_st: 0.14891933801199514, dphi_il: -0.41707535095676934, bias: 0.8102711498490928}
      stance_knee: {phi_k_st: -0.055256678307514205, dphi_k_st: 0.04053301326967204, bias: 0.0524531152333714}
      swing_knee: {phi_k_sw: 0.17028235239278958, dphi_k_sw: 0.00523339023150104, bias: -0.18559434672055997}
      stance_ankle: {phi_b: 0.09657898719306236, phi_k_st: -0.00229547739060907, phi_a_st: 0.1702774171991543, phi_a_sw: 0.15434014740610574, dphi_t_st: 0.06043154257134464, dphi_il: 0.09090051241257817, dphi_k_st: -0.10161394442392206, dphi_a_st: 0.03462102446143558, dphi_a_sw: 0.0420205750130633, bias: -0.4027636644219083}
      swing_ankle: {phi_a_sw: 0.04293413951945283, dphi_a_sw: 0.15526569450059913, bias: 0.041223356474723}
      hip_adduction: {phi_a_st: 0.04481415797474643, dphi_a_st: 0.04175711234286125, phi_roll: 0.05539745866919206, phi_yaw: -0.09898151736401498, phi_add: 0.1551265168223209, dphi_roll: 0.4003685943975724, dphi_yaw: 0.06442699509887383, dphi_add: -0.018635691467605228, bias: 0.1500101336155461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9710218442873516, inter_leg: 1.049497448129576, stance_knee: 1.0405092192901098, swing_knee: 1.0546276315812786, stance_ankle: 0.9847828088816273, swing_ankle: 0.9299274063801494, hip_adduction: 1.0440802636084958}
    pd_gains:
      upper_body: {kp: 36.75189957175685, kd: 1.1217152778677428}
      inter_leg: {kp: 28.169238579673724, kd: 0.23236307538025885}
      stance_knee: {kp: 39.65928939890239, kd: 1.061036789497833}
      swing_knee: {kp: 2.5874909094435585, kd: 0.044892374609657164}
      stance_ankle: {kp: 34.32633921689222, kd: 0.4211506192796647}
      swing_ankle: {kp: 6.656855152763542, kd: 0.4008146029888979}
      hip_adduction: {kp: 15.656475324324, kd: 1.1002972697071722}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10643943728024857, phi_a_st: 0.049985820734531214, dphi_b: -0.17530417447243843, dphi_k_st: 0.1685322480730346, dphi_k_sw: 0.06698614478065992, dphi_a_st: 0.03396402130805361, bias: -0.2933603497239815}
      inter_leg: {phi_t_st: 0.19441107430227392, phi_il: -0.07794019728188346, phi_k_st: 0.063343591811838, phi_k_sw: -0.09442416903003853, phi_a_st: 0.15597017674622263, dphi_il: -0.4330284418766006, bias: 0.7822112202461871}
      stance_knee: {phi_k_st: -0.05673116455539691, dphi_k_st: -0.029647498804833625, bias: 0.05256561898075883}
      swing_knee: {phi_k_sw: 0.1256108970806238, dphi_k_sw: 0.012947530284577423, bias: -0.19505781991219467}
      stance_ankle: {phi_b: 0.07956020220555397, phi_k_st: -0.017770892126838526, phi_a_st: 0.13819803028035, phi_a_sw: 0.15899805182288052, dphi_t_st: 0.05652852123205058, dphi_il: 0.08401371774361353, dphi_k_st: -0.09756806793241488, dphi_a_st: 0.0343488271161787, dphi_a_sw: 0.042337214845538866, bias: -0.41580578521637557}
      swing_ankle: {phi_a_sw: 0.058473596936062903, dphi_a_sw: 0.18492275997227886, bias: 0.011887606337134387}
      hip_adduction: {phi_a_st: 0.04102271252793077, dphi_a_st: 0.04422573843712435, phi_roll: 0.055545643698849734, phi_yaw: -0.06882996819674762, phi_add: 0.16972660136735396, dphi_roll: 0.3886927211191935, dphi_yaw: 0.08799476879418018, dphi_add: -0.01622997269550488, bias: 0.16986422682061045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9378217454789497, inter_leg: 1.0661613081764323, stance_knee: 0.9905732551459705, swing_knee: 1.064077774396849, stance_ankle: 0.9689003744736889, swing_ankle: 0.9279333396884915, hip_adduction: 1.0420114505321343}
    pd_gains:
      upper_body: {kp: 36.725428160348635, kd: 1.1195850189614687}
      inter_leg: {kp: 28.166817021524302, kd: 0.23935275168198955}
      stance_knee: {kp: 39.628400527438515, kd: 1.073872139969329}
      swing_knee: {kp: 2.565467854033897, kd: 0.07216264929374899}
      stance_ankle: {kp: 34.323765061208654, kd: 0.42077292385418924}
      swing_ankle: {kp: 6.617296744208238, kd: 0.3571286259961025}
      hip_adduction: {kp: 15.576721562643755, kd: 1.1092294329863899}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09742717465752276, phi_a_st: 0.05492826803591998, dphi_b: -0.19562873711579443, dphi_k_st: 0.17108940184645857, dphi_k_sw: 0.07857217327339625, dphi_a_st: 0.047818718102103544, bias: -0.25812031948585035}
      inter_leg: {phi_t_st: 0.19289502349619783, phi_il: -0.061745444168627366, phi_k_st: 0.031787105017472776, phi_k_sw: -0.0978921309549132, phi_a_st: 0.15895157039970156, dphi_il: -0.41485434494210205, bias: 0.781334964073866}
      stance_knee: {phi_k_st: -0.06421745430942795, dphi_k_st: -0.024878078390674383, bias: 0.051562945954910504}
      swing_knee: {phi_k_sw: 0.14542021856487242, dphi_k_sw: 0.024329154446144075, bias: -0.18477117606041965}
      stance_ankle: {phi_b: 0.07079601871661244, phi_k_st: 0.005782185324049738, phi_a_st: 0.15383410428462313, phi_a_sw: 0.1590212086178039, dphi_t_st: 0.06682485665101201, dphi_il: 0.10400057276313167, dphi_k_st: -0.07903704850897543, dphi_a_st: 0.022042256830134024, dphi_a_sw: 0.015505320111485262, bias: -0.4001985274545295}
      swing_ankle: {phi_a_sw: 0.036037642238259414, dphi_a_sw: 0.1907324047024855, bias: 0.04224844924043076}
      hip_adduction: {phi_a_st: 0.07032493358937049, dphi_a_st: 0.0743493784121102, phi_roll: 0.051137648800366343, phi_yaw: -0.07878941561474648, phi_add: 0.15823352395395293, dphi_roll: 0.35727996955738867, dphi_yaw: 0.07484543249567277, dphi_add: 0.0024204300804967598, bias: 0.17600186304568108}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930034304137086, inter_leg: 1.0620097771816377, stance_knee: 0.9860539415257334, swing_knee: 1.0542415089855857, stance_ankle: 1.007345386180852, swing_ankle: 0.9404016089514249, hip_adduction: 1.0509732940870655}
    pd_gains:
      upper_body: {kp: 36.776592564729384, kd: 1.0801127706733917}
      inter_leg: {kp: 28.162157007363735, kd: 0.2573770880848479}
      stance_knee: {kp: 39.607905477942126, kd: 1.0523162010625005}
      swing_knee: {kp: 2.5973028188874463, kd: 0.04815281049766388}
      stance_ankle: {kp: 34.29000527681456, kd: 0.45884908235351035}
      swing_ankle: {kp: 6.626975107507388, kd: 0.3893721454507088}
      hip_adduction: {kp: 15.653993725391022, kd: 1.1518750014557024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12279240146002277, phi_a_st: 0.055852480012635375, dphi_b: -0.17984364546284362, dphi_k_st: 0.15690175056262376, dphi_k_sw: 0.0607131059888564, dphi_a_st: 0.026549253585853742, bias: -0.2664498729778569}
      inter_leg: {phi_t_st: 0.18963189546278578, phi_il: -0.07390207184307124, phi_k_st: 0.05824234804246395, phi_k_sw: -0.08672595377487283, phi_a_st: 0.15294571106910598, dphi_il: -0.43342493774442464, bias: 0.7924370292217812}
      stance_knee: {phi_k_st: -0.04324814090554414, dphi_k_st: -0.027401285464735768, bias: 0.046868410763145976}
      swing_knee: {phi_k_sw: 0.18461872501525495, dphi_k_sw: 0.019964750655606517, bias: -0.24290464091565647}
      stance_ankle: {phi_b: 0.07585992897047789, phi_k_st: -0.003911834205753041, phi_a_st: 0.16001161026341282, phi_a_sw: 0.16501165863055606, dphi_t_st: 0.07780639517293632, dphi_il: 0.09500191397495465, dphi_k_st: -0.11802824332479472, dphi_a_st: 0.024576223151763468, dphi_a_sw: 0.030768086904634392, bias: -0.4195035422061586}
      swing_ankle: {phi_a_sw: 0.027374981573090575, dphi_a_sw: 0.1954986920368457, bias: 0.025564877711734702}
      hip_adduction: {phi_a_st: 0.01840539654098344, dphi_a_st: 0.04202661991096297, phi_roll: 0.06177419829476872, phi_yaw: -0.07022095988459964, phi_add: 0.15445147581397692, dphi_roll: 0.36077623087863187, dphi_yaw: 0.08304666696232355, dphi_add: -0.04183563017640391, bias: 0.16770178026713753}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346528988779871, inter_leg: 1.055907786488489, stance_knee: 1.027026991320865, swing_knee: 1.0371793703104963, stance_ankle: 0.9572360720076394, swing_ankle: 0.9191335458855232, hip_adduction: 1.049782555224254}
    pd_gains:
      upper_body: {kp: 36.76891303914225, kd: 1.0837307261174023}
      inter_leg: {kp: 28.175125453407123, kd: 0.2572107215332227}
      stance_knee: {kp: 39.60326789292343, kd: 1.0989868378487933}
      swing_knee: {kp: 2.5767500575021525, kd: 0.0340391616207385}
      stance_ankle: {kp: 34.33532260464207, kd: 0.42420965345370565}
      swing_ankle: {kp: 6.612632612482418, kd: 0.38693059494491994}
      hip_adduction: {kp: 15.608777786484197, kd: 1.1520048369747424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12579035577574713, phi_a_st: 0.05879435128754587, dphi_b: -0.1671450785827984, dphi_k_st: 0.15311966277709504, dphi_k_sw: 0.09256483994857828, dphi_a_st: 0.026201212837433874, bias: -0.2973322976734775}
      inter_leg: {phi_t_st: 0.18526075249646826, phi_il: -0.07355783152954397, phi_k_st: 0.04404570768478357, phi_k_sw: -0.11479166464309028, phi_a_st: 0.12902636873846124, dphi_il: -0.4351380558651833, bias: 0.796467698458257}
      stance_knee: {phi_k_st: -0.04532947492032776, dphi_k_st: -0.024751773048084062, bias: 0.04776638940478412}
      swing_knee: {phi_k_sw: 0.12227661147451122, dphi_k_sw: 0.0023238508958832098, bias: -0.17818092994999848}
      stance_ankle: {phi_b: 0.06818917451252046, phi_k_st: 0.002313929526862311, phi_a_st: 0.1493009796937818, phi_a_sw: 0.14832111401788628, dphi_t_st: 0.06311705330497691, dphi_il: 0.1015637785582502, dphi_k_st: -0.1168243860012872, dphi_a_st: 0.028574462831731966, dphi_a_sw: 0.02078741370504817, bias: -0.4111358675016858}
      swing_ankle: {phi_a_sw: 0.05595260873272453, dphi_a_sw: 0.18780806723923282, bias: 0.038018832201761804}
      hip_adduction: {phi_a_st: 0.09034458448321811, dphi_a_st: 0.048083261771331674, phi_roll: 0.06381435868728852, phi_yaw: -0.07320382988551068, phi_add: 0.15734500791506514, dphi_roll: 0.3524061191539312, dphi_yaw: 0.06658482639357882, dphi_add: 0.0035822950126194004, bias: 0.16164100099984874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9613251125722482, inter_leg: 1.0834390029349723, stance_knee: 0.9778522665053232, swing_knee: 1.0552171170675755, stance_ankle: 0.9911334211811937, swing_ankle: 0.9310778434628459, hip_adduction: 1.0336684187828666}
    pd_gains:
      upper_body: {kp: 36.76624503967296, kd: 1.08250497525022}
      inter_leg: {kp: 28.16610164595155, kd: 0.26065534898733034}
      stance_knee: {kp: 39.6287980652202, kd: 1.10129469883479}
      swing_knee: {kp: 2.6164137017615827, kd: 0.03752957217996824}
      stance_ankle: {kp: 34.29307601267476, kd: 0.42806664369123165}
      swing_ankle: {kp: 6.60714629985615, kd: 0.3994889701111006}
      hip_adduction: {kp: 15.597118730552022, kd: 1.1283890668465615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10293550246995245, phi_a_st: 0.0607347677291162, dphi_b: -0.1700405545477949, dphi_k_st: 0.15900196913950057, dphi_k_sw: 0.08307227495021782, dphi_a_st: 0.02180075426201106, bias: -0.30197364603640425}
      inter_leg: {phi_t_st: 0.20511258315866723, phi_il: -0.09726016279207497, phi_k_st: 0.06390165108831844, phi_k_sw: -0.11961922592941884, phi_a_st: 0.1164021159325287, dphi_il: -0.3914438313619644, bias: 0.783662793064764}
      stance_knee: {phi_k_st: -0.05487768516225667, dphi_k_st: -0.041661238828598963, bias: 0.05332806356460623}
      swing_knee: {phi_k_sw: 0.117936312586111, dphi_k_sw: 0.03829978786769361, bias: -0.20567649419307657}
      stance_ankle: {phi_b: 0.08190341695789505, phi_k_st: -0.008319916003510642, phi_a_st: 0.13730695432037054, phi_a_sw: 0.16212972457136537, dphi_t_st: 0.0675601484055148, dphi_il: 0.07687291385153973, dphi_k_st: -0.09503638939849494, dphi_a_st: 0.025946489202782315, dphi_a_sw: 0.03233563715225546, bias: -0.40564549608421224}
      swing_ankle: {phi_a_sw: 0.05218143136271235, dphi_a_sw: 0.17788810053661314, bias: 0.01590820645999241}
      hip_adduction: {phi_a_st: 0.03991168216515966, dphi_a_st: 0.04825264114485234, phi_roll: 0.05217321938644915, phi_yaw: -0.0703096836726106, phi_add: 0.16556893301144457, dphi_roll: 0.3815320984360629, dphi_yaw: 0.07875177711677771, dphi_add: -0.01189757176876783, bias: 0.18313451457398686}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9559418982471602, inter_leg: 1.0786221495299337, stance_knee: 1.041820972376879, swing_knee: 1.0565657577167156, stance_ankle: 0.9863714201774153, swing_ankle: 0.9221536439112079, hip_adduction: 1.0503563031246326}
    pd_gains:
      upper_body: {kp: 36.76698563107343, kd: 1.0974798497420886}
      inter_leg: {kp: 28.121609217864123, kd: 0.2562778600093142}
      stance_knee: {kp: 39.609741476214644, kd: 1.072877524480022}
      swing_knee: {kp: 2.586633843558605, kd: 0.038279595085262706}
      stance_ankle: {kp: 34.31526497641836, kd: 0.4336479968360681}
      swing_ankle: {kp: 6.608667270234911, kd: 0.3975779424292785}
      hip_adduction: {kp: 15.576021517354548, kd: 1.1452132827551984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10713098105261372, phi_a_st: 0.05852475130297633, dphi_b: -0.16791324887204798, dphi_k_st: 0.1492748537404416, dphi_k_sw: 0.0808292584170125, dphi_a_st: 0.04294377115055083, bias: -0.2773419345212056}
      inter_leg: {phi_t_st: 0.18768272788943252, phi_il: -0.06666838593162207, phi_k_st: 0.03044894689436536, phi_k_sw: -0.12443248716495409, phi_a_st: 0.14526919641089606, dphi_il: -0.43420992123580493, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.03918852472782629, dphi_k_st: -0.04354106671910041, bias: 0.06122452473245387}
      swing_knee: {phi_k_sw: 0.12495115866866348, dphi_k_sw: 0.03746859107263879, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.09013929244643201, phi_k_st: -0.020216215654772645, phi_a_st: 0.1391849329052621, phi_a_sw: 0.13372188889208933, dphi_t_st: 0.06667560639615788, dphi_il: 0.10341357814351697, dphi_k_st: -0.09043382040788368, dphi_a_st: 0.03277967102815724, dphi_a_sw: 0.027994760467076156, bias: -0.4095243417731658}
      swing_ankle: {phi_a_sw: 0.047788837076716564, dphi_a_sw: 0.15036845652058198, bias: 0.013888151375391695}
      hip_adduction: {phi_a_st: 0.0957166142515552, dphi_a_st: 0.08352703639585261, phi_roll: 0.04145644474432165, phi_yaw: -0.06793437790202482, phi_add: 0.1783734373804622, dphi_roll: 0.3869954984967475, dphi_yaw: 0.08457322078685565, dphi_add: -0.02989518701647221, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329816453229887, inter_leg: 1.0753813495211473, stance_knee: 0.9829266174846325, swing_knee: 1.050361204495651, stance_ankle: 1.0120943708016905, swing_ankle: 0.9120798722199154, hip_adduction: 1.0195532312088076}
    pd_gains:
      upper_body: {kp: 36.73296695657818, kd: 1.1256937818817192}
      inter_leg: {kp: 28.11302074425152, kd: 0.2519893016179238}
      stance_knee: {kp: 39.63293458063491, kd: 1.115639117803861}
      swing_knee: {kp: 2.622217505477939, kd: 0.05286614263275552}
      stance_ankle: {kp: 34.286787397342586, kd: 0.42010223140547615}
      swing_ankle: {kp: 6.690376559948933, kd: 0.4104804473005667}
      hip_adduction: {kp: 15.575620682174174, kd: 1.152455421646396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09976011559501191, phi_a_st: 0.06259116291008561, dphi_b: -0.1784169279536537, dphi_k_st: 0.15939243986620585, dphi_k_sw: 0.07331455041295182, dphi_a_st: 0.022666235222821397, bias: -0.28544882928719534}
      inter_leg: {phi_t_st: 0.21064085072573402, phi_il: -0.07507853482136546, phi_k_st: 0.0418031390773868, phi_k_sw: -0.1175556210495486, phi_a_st: 0.14435933073468726, dphi_il: -0.4342564252716969, bias: 0.7867913418858602}
      stance_knee: {phi_k_st: -0.04683502052530986, dphi_k_st: -0.02885785937820054, bias: 0.048096310702842336}
      swing_knee: {phi_k_sw: 0.15083223704047874, dphi_k_sw: 0.019229758691090285, bias: -0.2396652909927434}
      stance_ankle: {phi_b: 0.09924659862526049, phi_k_st: -0.00565898379405117, phi_a_st: 0.15572618311508088, phi_a_sw: 0.16699626103564352, dphi_t_st: 0.06357613474824829, dphi_il: 0.10720729313160367, dphi_k_st: -0.10621052991794122, dphi_a_st: 0.019782343504738176, dphi_a_sw: 0.04041487396113226, bias: -0.41632556215142363}
      swing_ankle: {phi_a_sw: 0.0656523562199491, dphi_a_sw: 0.18329972644958542, bias: -0.0001232459007146653}
      hip_adduction: {phi_a_st: 0.02914624260847451, dphi_a_st: 0.05709700210692083, phi_roll: 0.0622797691897665, phi_yaw: -0.06597288990040728, phi_add: 0.16639290705603188, dphi_roll: 0.3909473570782709, dphi_yaw: 0.08040385377239918, dphi_add: -0.007110310698087348, bias: 0.16252786664067942}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9318536891725648, inter_leg: 1.0591605832239694, stance_knee: 0.9844812588312414, swing_knee: 1.0512264155589077, stance_ankle: 1.003022134736567, swing_ankle: 0.9414303174821881, hip_adduction: 1.045066301176055}
    pd_gains:
      upper_body: {kp: 36.72729799629254, kd: 1.0800170285762147}
      inter_leg: {kp: 28.156078504779387, kd: 0.25425911343253504}
      stance_knee: {kp: 39.634288721808694, kd: 1.1092531863977952}
      swing_knee: {kp: 2.595086873956655, kd: 0.04730901333473749}
      stance_ankle: {kp: 34.290747395822926, kd: 0.4503033486361773}
      swing_ankle: {kp: 6.667655107313381, kd: 0.38804414992827885}
      hip_adduction: {kp: 15.60055125401445, kd: 1.1430825570894958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09895184896667841, phi_a_st: 0.04778713848052145, dphi_b: -0.17741874093305593, dphi_k_st: 0.15512986008302612, dphi_k_sw: 0.0638522132550627, dphi_a_st: 0.011819926546308753, bias: -0.26639332365363083}
      inter_leg: {phi_t_st: 0.2175910135900644, phi_il: -0.06988662625361, phi_k_st: 0.05509989266471225, phi_k_sw: -0.12092789512962494, phi_a_st: 0.15959164255528258, dphi_il: -0.44017423886636936, bias: 0.776694060080842}
      stance_knee: {phi_k_st: -0.040711990831545815, dphi_k_st: -0.019617463556226695, bias: 0.046636642264793464}
      swing_knee: {phi_k_sw: 0.1938844829806544, dphi_k_sw: 0.015561381429040795, bias: -0.23963412613138943}
      stance_ankle: {phi_b: 0.06395361751579696, phi_k_st: -0.00499675386852076, phi_a_st: 0.1560532948600758, phi_a_sw: 0.1633471232717, dphi_t_st: 0.0790220091637701, dphi_il: 0.08909260337458404, dphi_k_st: -0.11295979831548755, dphi_a_st: 0.025242085459931462, dphi_a_sw: 0.033377935804690576, bias: -0.4140510340729333}
      swing_ankle: {phi_a_sw: 0.0671815264522509, dphi_a_sw: 0.1774719334243619, bias: 0.019803916743845434}
      hip_adduction: {phi_a_st: 0.015434981358114302, dphi_a_st: 0.044410243132090695, phi_roll: 0.058034009661599176, phi_yaw: -0.06777280429719916, phi_add: 0.17214004036413896, dphi_roll: 0.3911366866363155, dphi_yaw: 0.08210363920439853, dphi_add: 0.002804519305627918, bias: 0.16859245986638494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9366536537392274, inter_leg: 1.019812257891608, stance_knee: 1.0281477660590574, swing_knee: 1.0455355173477976, stance_ankle: 0.9461536814791098, swing_ankle: 0.9399844155535082, hip_adduction: 1.0339094709495618}
    pd_gains:
      upper_body: {kp: 36.73560303946092, kd: 1.112217131317258}
      inter_leg: {kp: 28.162349885009395, kd: 0.2474640826724264}
      stance_knee: {kp: 39.647590021208934, kd: 1.1152259344323412}
      swing_knee: {kp: 2.6193608022954042, kd: 0.038019552860604156}
      stance_ankle: {kp: 34.30267252894721, kd: 0.4285687951937651}
      swing_ankle: {kp: 6.623537936558273, kd: 0.40671862426843247}
      hip_adduction: {kp: 15.681244487062532, kd: 1.1718494391436263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1419573556680148, phi_a_st: 0.07024712004925954, dphi_b: -0.1744164595973475, dphi_k_st: 0.160045766710954, dphi_k_sw: 0.06313724145120865, dphi_a_st: 0.032603742065057624, bias: -0.30278931650920626}
      inter_leg: {phi_t_st: 0.22058411537291683, phi_il: -0.08175713610600666, phi_k_st: 0.019853763735853243, phi_k_sw: -0.11768448582472747, phi_a_st: 0.1333875325753258, dphi_il: -0.40321212810835955, bias: 0.8106873937159192}
      stance_knee: {phi_k_st: -0.048058630235722315, dphi_k_st: -0.023036944537261506, bias: 0.03686457535984853}
      swing_knee: {phi_k_sw: 0.17293414380754757, dphi_k_sw: 0.02433698929776474, bias: -0.18674875926127202}
      stance_ankle: {phi_b: 0.10288965135538267, phi_k_st: 0.014606812367472357, phi_a_st: 0.15015935391655588, phi_a_sw: 0.15299121168599694, dphi_t_st: 0.06704697167928104, dphi_il: 0.09617838612615098, dphi_k_st: -0.1272314286088716, dphi_a_st: 0.032309501334048175, dphi_a_sw: 0.023781530455265976, bias: -0.39844827598012283}
      swing_ankle: {phi_a_sw: 0.022966302883552663, dphi_a_sw: 0.16849674327940792, bias: 0.03954476867550234}
      hip_adduction: {phi_a_st: 0.004269875686377486, dphi_a_st: 0.0526353264837515, phi_roll: 0.05144860380967125, phi_yaw: -0.07388033290667076, phi_add: 0.1690678489140361, dphi_roll: 0.39711354764728635, dphi_yaw: 0.060228785680544704, dphi_add: -0.028798531760005488, bias: 0.1591185570288793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400555503739617, inter_leg: 1.0274761319446015, stance_knee: 0.9860539415257334, swing_knee: 1.0542415089855857, stance_ankle: 1.0048714408067956, swing_ankle: 0.9404016089514249, hip_adduction: 1.0276811511346917}
    pd_gains:
      upper_body: {kp: 36.721533383010275, kd: 1.0801127706733917}
      inter_leg: {kp: 28.168995049028617, kd: 0.25205394744737164}
      stance_knee: {kp: 39.64922922700244, kd: 1.1141968325681606}
      swing_knee: {kp: 2.6190307864052285, kd: 0.04815281049766388}
      stance_ankle: {kp: 34.338993424996296, kd: 0.43280370425028336}
      swing_ankle: {kp: 6.664170411628497, kd: 0.4175265581785548}
      hip_adduction: {kp: 15.670696115414923, kd: 1.1518750014557024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09981696359298839, phi_a_st: 0.05108310461370623, dphi_b: -0.17984364546284362, dphi_k_st: 0.15690175056262376, dphi_k_sw: 0.08502204270596068, dphi_a_st: 0.01852833346858558, bias: -0.2510500217794686}
      inter_leg: {phi_t_st: 0.21195039082755582, phi_il: -0.07033543047437303, phi_k_st: 0.05824234804246395, phi_k_sw: -0.12460319164552257, phi_a_st: 0.15294571106910598, dphi_il: -0.40779874340716554, bias: 0.7822138852776451}
      stance_knee: {phi_k_st: -0.046576979273318685, dphi_k_st: -0.002080818091157375, bias: 0.042661507422543904}
      swing_knee: {phi_k_sw: 0.18461872501525495, dphi_k_sw: 0.025462457153762517, bias: -0.18444608366327947}
      stance_ankle: {phi_b: 0.10742381086423447, phi_k_st: -0.003911834205753041, phi_a_st: 0.16001161026341282, phi_a_sw: 0.15065843571760487, dphi_t_st: 0.06312044415257773, dphi_il: 0.09500191397495465, dphi_k_st: -0.10927095276885064, dphi_a_st: 0.022618921168476865, dphi_a_sw: 0.005007575438629029, bias: -0.4195035422061586}
      swing_ankle: {phi_a_sw: 0.06780652848343408, dphi_a_sw: 0.17872881234940746, bias: 0.029777448298452285}
      hip_adduction: {phi_a_st: 0.01840539654098344, dphi_a_st: 0.04980311682200375, phi_roll: 0.04855564983414775, phi_yaw: -0.07819453000298687, phi_add: 0.1505355467092236, dphi_roll: 0.3674680967182825, dphi_yaw: 0.06199268853362917, dphi_add: -0.024822534171107493, bias: 0.1634111195116065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.973984984713536, inter_leg: 1.0416700523702311, stance_knee: 1.0200038706499213, swing_knee: 1.0783109284022776, stance_ankle: 0.9929456618664882, swing_ankle: 0.9126884389726245, hip_adduction: 1.0625985352844205}
    pd_gains:
      upper_body: {kp: 36.72262122006283, kd: 1.1169924753692744}
      inter_leg: {kp: 28.13228355700151, kd: 0.259697915171003}
      stance_knee: {kp: 39.599325427987445, kd: 1.0711618982967575}
      swing_knee: {kp: 2.5666751897039397, kd: 0.060222437898354936}
      stance_ankle: {kp: 34.32378828036956, kd: 0.4067474969035165}
      swing_ankle: {kp: 6.701979089181217, kd: 0.39415925796911067}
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
      upper_body: {phi_b: 0.10802083386192719, phi_a_st: 0.054720409000806186, dphi_b: -0.2008311612360849, dphi_k_st: 0.1411775280139552, dphi_k_sw: 0.09163390803808238, dphi_a_st: 0.04043224831730516, bias: -0.30331742009216456}
      inter_leg: {phi_t_st: 0.1773050639933533, phi_il: -0.09044205850552495, phi_k_st: 0.05247033772222758, phi_k_sw: -0.10113598310405174, phi_a_st: 0.1636089088365662, dphi_il: -0.4213554156429913, bias: 0.8035205233260897}
      stance_knee: {phi_k_st: -0.030917892233410408, dphi_k_st: -0.02905431747409409, bias: 0.05925537644211877}
      swing_knee: {phi_k_sw: 0.11306515402727323, dphi_k_sw: 0.0145364541648993, bias: -0.234114911272231}
      stance_ankle: {phi_b: 0.07501245029222631, phi_k_st: -0.01835372445297272, phi_a_st: 0.14974906882297584, phi_a_sw: 0.16252357459423813, dphi_t_st: 0.05879012060597643, dphi_il: 0.08888038185407625, dphi_k_st: -0.1109511176872128, dphi_a_st: 0.02058567171357708, dphi_a_sw: 0.029746931451412204, bias: -0.3924890523243956}
      swing_ankle: {phi_a_sw: 0.033088146865642355, dphi_a_sw: 0.18682518121992275, bias: 0.03112235754565202}
      hip_adduction: {phi_a_st: 0.034926501667201154, dphi_a_st: 0.07374100111714879, phi_roll: 0.0638791852853969, phi_yaw: -0.05838092569711475, phi_add: 0.15397697057540607, dphi_roll: 0.40835612892015094, dphi_yaw: 0.07337698201228077, dphi_add: 0.02547801276899131, bias: 0.17583614738265477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491322320444634, inter_leg: 1.0812889010424414, stance_knee: 1.0315583676518638, swing_knee: 1.0722507255196636, stance_ankle: 0.9952191873304217, swing_ankle: 0.9131645662453551, hip_adduction: 1.017909294141017}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.119960444767858}
      inter_leg: {kp: 28.11390785662952, kd: 0.2553885516899976}
      stance_knee: {kp: 39.61501041823228, kd: 1.1126241991426362}
      swing_knee: {kp: 2.62883036099115, kd: 0.047739218933924736}
      stance_ankle: {kp: 34.348696606313, kd: 0.43013749583367905}
      swing_ankle: {kp: 6.678623015037514, kd: 0.4317849310166679}
      hip_adduction: {kp: 15.574018463744155, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.06588991954695834, dphi_b: -0.16950470944616694, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.07513662766208377, dphi_a_st: 0.028587736459146612, bias: -0.29324809232652577}
      inter_leg: {phi_t_st: 0.18767489181019734, phi_il: -0.07956154272486578, phi_k_st: 0.033828101150765025, phi_k_sw: -0.12254472175037806, phi_a_st: 0.14738989212546744, dphi_il: -0.3914395070496627, bias: 0.8015500638286621}
      stance_knee: {phi_k_st: -0.05357910824698698, dphi_k_st: 0.04022786945445772, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.005239862591606266, bias: -0.1881836520394468}
      stance_ankle: {phi_b: 0.09032846637315876, phi_k_st: 0.0029108284416107695, phi_a_st: 0.16867666023489336, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.04213365975372853, dphi_il: 0.1046847670552394, dphi_k_st: -0.0962466593036647, dphi_a_st: 0.010275588737651276, dphi_a_sw: 0.016948269074528018, bias: -0.41250375658569943}
      swing_ankle: {phi_a_sw: 0.05064368723862541, dphi_a_sw: 0.15457119644956607, bias: 0.04144271208772811}
      hip_adduction: {phi_a_st: 0.030119163004762695, dphi_a_st: 0.0559458229227002, phi_roll: 0.04370613489931587, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.39987362792879233, dphi_yaw: 0.05580137483066137, dphi_add: -0.01111965451747585, bias: 0.17111359073815482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9392359945156643, inter_leg: 1.0690629496967399, stance_knee: 1.0156545773751158, swing_knee: 1.0367290239759406, stance_ankle: 0.9729321060384828, swing_ankle: 0.9105200152671947, hip_adduction: 1.0575130658197829}
    pd_gains:
      upper_body: {kp: 36.775833215795096, kd: 1.1063740283707473}
      inter_leg: {kp: 28.12766994758027, kd: 0.267364189976294}
      stance_knee: {kp: 39.61698499027593, kd: 1.085411696868038}
      swing_knee: {kp: 2.6360461183691544, kd: 0.042994932727106014}
      stance_ankle: {kp: 34.328965037719676, kd: 0.4395627853911639}
      swing_ankle: {kp: 6.615663562478642, kd: 0.39545012938368995}
      hip_adduction: {kp: 15.604350625791946, kd: 1.1663125642359868}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09839486077966979, phi_a_st: 0.07192392134248757, dphi_b: -0.15474743632188298, dphi_k_st: 0.16551011880923067, dphi_k_sw: 0.08927642044560136, dphi_a_st: 0.03460704352811565, bias: -0.29634196927275375}
      inter_leg: {phi_t_st: 0.18539613189169174, phi_il: -0.06633400617839762, phi_k_st: 0.053869844658376034, phi_k_sw: -0.1229420327532078, phi_a_st: 0.13549357741230456, dphi_il: -0.43950551870334276, bias: 0.7960886616612541}
      stance_knee: {phi_k_st: -0.05401068631715692, dphi_k_st: -0.004318961020731177, bias: 0.042414128105990226}
      swing_knee: {phi_k_sw: 0.1509085051085107, dphi_k_sw: 0.00914280848338973, bias: -0.1756457776709886}
      stance_ankle: {phi_b: 0.08762261735621522, phi_k_st: -0.011323876562215347, phi_a_st: 0.15587390783679253, phi_a_sw: 0.15042505980824458, dphi_t_st: 0.07885967875167227, dphi_il: 0.10396182380737226, dphi_k_st: -0.10965957894151834, dphi_a_st: 0.03886800188646143, dphi_a_sw: 0.02038236915174058, bias: -0.39871520157252144}
      swing_ankle: {phi_a_sw: 0.06999027895441692, dphi_a_sw: 0.13723898629408374, bias: 0.04000057443478158}
      hip_adduction: {phi_a_st: 0.04657262549854455, dphi_a_st: 0.03593919443536271, phi_roll: 0.05272398518308363, phi_yaw: -0.05527785640122386, phi_add: 0.18074493241284317, dphi_roll: 0.3690315417552569, dphi_yaw: 0.06811657883841475, dphi_add: -0.030781807660039993, bias: 0.1571692873859791}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9408448177803802, inter_leg: 1.0847193970397562, stance_knee: 1.0424488709647406, swing_knee: 1.0689603756016248, stance_ankle: 0.9951631273618142, swing_ankle: 0.9116797245418389, hip_adduction: 1.0183335967236855}
    pd_gains:
      upper_body: {kp: 36.74228130786191, kd: 1.1160398447718425}
      inter_leg: {kp: 28.11353595628536, kd: 0.2506884622608148}
      stance_knee: {kp: 39.60685552535347, kd: 1.1135768612634507}
      swing_knee: {kp: 2.6343544701743715, kd: 0.046788885428287436}
      stance_ankle: {kp: 34.35082622587552, kd: 0.43138062489431295}
      swing_ankle: {kp: 6.684867580674475, kd: 0.43230559964627385}
      hip_adduction: {kp: 15.577374045515715, kd: 1.1588008018008513}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09801293426461655, phi_a_st: 0.0648401374663607, dphi_b: -0.1752763983980295, dphi_k_st: 0.1569572139184354, dphi_k_sw: 0.07325764349388708, dphi_a_st: 0.028592800571862916, bias: -0.293902079689362}
      inter_leg: {phi_t_st: 0.18665180222752722, phi_il: -0.08129545770951337, phi_k_st: 0.036709845903074856, phi_k_sw: -0.12583397742406105, phi_a_st: 0.15646439315458496, dphi_il: -0.3886920569432927, bias: 0.8000586230608726}
      stance_knee: {phi_k_st: -0.060790583005140654, dphi_k_st: 0.045672873941517984, bias: 0.05150888513889917}
      swing_knee: {phi_k_sw: 0.1824180446935276, dphi_k_sw: 0.0019912828438118507, bias: -0.1886704547481774}
      stance_ankle: {phi_b: 0.09602743404212086, phi_k_st: 0.0016480816019204883, phi_a_st: 0.16267421938816107, phi_a_sw: 0.15883694882179142, dphi_t_st: 0.05406429511248072, dphi_il: 0.11212778536801152, dphi_k_st: -0.09998496745317322, dphi_a_st: 0.017145337730005282, dphi_a_sw: 0.020836275375000372, bias: -0.4129466513806761}
      swing_ankle: {phi_a_sw: 0.054439512666374965, dphi_a_sw: 0.1552055488082458, bias: 0.044119670558800755}
      hip_adduction: {phi_a_st: 0.026715289246715578, dphi_a_st: 0.05919361718177012, phi_roll: 0.038968217058052874, phi_yaw: -0.08217064042523088, phi_add: 0.1598812623070517, dphi_roll: 0.3973589242412308, dphi_yaw: 0.05423123646390758, dphi_add: -0.011052724535400021, bias: 0.17322972553148555}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9365035540915712, inter_leg: 1.067434306643125, stance_knee: 1.0329986606203407, swing_knee: 1.0518517748910543, stance_ankle: 0.9738373417556858, swing_ankle: 0.8676924755281258, hip_adduction: 1.052856685190185}
    pd_gains:
      upper_body: {kp: 36.72204779772155, kd: 1.0792607506704426}
      inter_leg: {kp: 28.12925974447022, kd: 0.24795939328541805}
      stance_knee: {kp: 39.6165166906528, kd: 1.1178770861290381}
      swing_knee: {kp: 2.5684046962196243, kd: 0.04275706641463539}
      stance_ankle: {kp: 34.344706859463116, kd: 0.4604409885504046}
      swing_ankle: {kp: 6.657818247601923, kd: 0.38875924442269566}
      hip_adduction: {kp: 15.608192135872914, kd: 1.1589970328966201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09864208860296472, phi_a_st: 0.07275928437339697, dphi_b: -0.16735062694695688, dphi_k_st: 0.1525617177848057, dphi_k_sw: 0.06836875590478114, dphi_a_st: 0.02806290854175649, bias: -0.26587200492037455}
      inter_leg: {phi_t_st: 0.22227247796145955, phi_il: -0.06064467231705776, phi_k_st: 0.04979933460423686, phi_k_sw: -0.10132136242953972, phi_a_st: 0.11595823977425422, dphi_il: -0.4392392354378411, bias: 0.780852462208348}
      stance_knee: {phi_k_st: -0.04476273908888, dphi_k_st: 0.029430270798607605, bias: 0.05159872346125176}
      swing_knee: {phi_k_sw: 0.1354143956411622, dphi_k_sw: 0.013397894102858902, bias: -0.24331697091029617}
      stance_ankle: {phi_b: 0.08910395818988474, phi_k_st: 0.010209225361516007, phi_a_st: 0.16344121288579064, phi_a_sw: 0.16661561879699255, dphi_t_st: 0.04711194947735611, dphi_il: 0.0992970842346263, dphi_k_st: -0.08990756327960436, dphi_a_st: 0.03841922535857231, dphi_a_sw: 0.035706934217286934, bias: -0.41295232519923786}
      swing_ankle: {phi_a_sw: 0.048214228119156786, dphi_a_sw: 0.17573501759897925, bias: 0.021692184592193377}
      hip_adduction: {phi_a_st: 0.013907415549177295, dphi_a_st: 0.05328327867553329, phi_roll: 0.06354427706173967, phi_yaw: -0.06302899946198627, phi_add: 0.16598614748055662, dphi_roll: 0.36236059813967375, dphi_yaw: 0.09672765219886086, dphi_add: -0.010482578451960866, bias: 0.1826776666468012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438521707221923, inter_leg: 1.078256407194229, stance_knee: 1.033760658051588, swing_knee: 1.0522896051416741, stance_ankle: 0.969232900965096, swing_ankle: 0.941745151511857, hip_adduction: 1.0148257917884065}
    pd_gains:
      upper_body: {kp: 36.749950266362376, kd: 1.1271843648870756}
      inter_leg: {kp: 28.171932998625664, kd: 0.25512278400719757}
      stance_knee: {kp: 39.63088205628181, kd: 1.1122918493826761}
      swing_knee: {kp: 2.615422120150996, kd: 0.04921326266175437}
      stance_ankle: {kp: 34.336806179971255, kd: 0.4187614161325039}
      swing_ankle: {kp: 6.659818705201681, kd: 0.40618994848591394}
      hip_adduction: {kp: 15.577999100735964, kd: 1.162409586631146}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0969468376042987, phi_a_st: 0.05903567992198075, dphi_b: -0.15289400093268624, dphi_k_st: 0.15772167813098636, dphi_k_sw: 0.08139951191062256, dphi_a_st: 0.03597232128098753, bias: -0.24906761082861098}
      inter_leg: {phi_t_st: 0.20167920042777282, phi_il: -0.08625189188650756, phi_k_st: 0.033256968517519477, phi_k_sw: -0.1346350164749504, phi_a_st: 0.14829820078474315, dphi_il: -0.42895093422112324, bias: 0.7904995408574005}
      stance_knee: {phi_k_st: -0.03581705941219181, dphi_k_st: -0.02618158286312914, bias: 0.0467966732733841}
      swing_knee: {phi_k_sw: 0.12227980933197295, dphi_k_sw: 0.0024122313160241026, bias: -0.17914194957949323}
      stance_ankle: {phi_b: 0.07868057764453013, phi_k_st: 0.011327505233944098, phi_a_st: 0.14484844874116926, phi_a_sw: 0.15201089924329847, dphi_t_st: 0.07602372715156336, dphi_il: 0.08760073652495884, dphi_k_st: -0.08165434068040688, dphi_a_st: 0.03542891070045269, dphi_a_sw: 0.024692149207464948, bias: -0.4048043922697541}
      swing_ankle: {phi_a_sw: 0.019132161438611205, dphi_a_sw: 0.14529300161174893, bias: 0.04041432278373862}
      hip_adduction: {phi_a_st: 0.0736410225137285, dphi_a_st: 0.06029988862511854, phi_roll: 0.05817011872570507, phi_yaw: -0.08262886327823032, phi_add: 0.15602340269505538, dphi_roll: 0.40433919518524664, dphi_yaw: 0.0849975923964868, dphi_add: -0.03382290157289456, bias: 0.1658060558856118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328984535403289, inter_leg: 1.0491351112000489, stance_knee: 1.034247180520566, swing_knee: 1.078047407020035, stance_ankle: 0.9916939600025573, swing_ankle: 0.9310517760951835, hip_adduction: 1.0208931748878085}
    pd_gains:
      upper_body: {kp: 36.74963838553928, kd: 1.109233214161452}
      inter_leg: {kp: 28.140686207232392, kd: 0.23993023709091957}
      stance_knee: {kp: 39.62078179694366, kd: 1.054054177398665}
      swing_knee: {kp: 2.5784018135303266, kd: 0.04599610712493853}
      stance_ankle: {kp: 34.35420815849925, kd: 0.42984094919745053}
      swing_ankle: {kp: 6.6299165625997185, kd: 0.4006173753100003}
      hip_adduction: {kp: 15.601873095662581, kd: 1.155935872838041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12990231664838126, phi_a_st: 0.06050171240869602, dphi_b: -0.19238004108385615, dphi_k_st: 0.18283031348631695, dphi_k_sw: 0.08443520787744027, dphi_a_st: 0.04918421106706033, bias: -0.2842720705954494}
      inter_leg: {phi_t_st: 0.17002883745660538, phi_il: -0.08812743796004294, phi_k_st: 0.03222297285329071, phi_k_sw: -0.11219212653447531, phi_a_st: 0.1271944163106986, dphi_il: -0.43703619733596005, bias: 0.8061613671706493}
      stance_knee: {phi_k_st: -0.03392864081342317, dphi_k_st: -0.02154967703894717, bias: 0.053599971006755405}
      swing_knee: {phi_k_sw: 0.11000155125184884, dphi_k_sw: 0.005710448737086716, bias: -0.24507856696004923}
      stance_ankle: {phi_b: 0.09263643656286673, phi_k_st: 0.0066679464728691806, phi_a_st: 0.16588195757241755, phi_a_sw: 0.13662712322017342, dphi_t_st: 0.055518179019667005, dphi_il: 0.09791976211091795, dphi_k_st: -0.11112553698349983, dphi_a_st: 0.013685446163012248, dphi_a_sw: 0.036116670404058145, bias: -0.3988115206774472}
      swing_ankle: {phi_a_sw: 0.033012822600957656, dphi_a_sw: 0.1716626372388454, bias: 0.035872177031339623}
      hip_adduction: {phi_a_st: 0.08508534010077436, dphi_a_st: 0.04848828505725172, phi_roll: 0.05756465932682688, phi_yaw: -0.05072937064970464, phi_add: 0.15749794185217347, dphi_roll: 0.3689259288913751, dphi_yaw: 0.06652011902888218, dphi_add: -0.03163739774063366, bias: 0.1662321219080237}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491322320444634, inter_leg: 1.0812889010424414, stance_knee: 1.0315583676518638, swing_knee: 1.0565657577167156, stance_ankle: 0.9952191873304217, swing_ankle: 0.9221536439112079, hip_adduction: 1.017909294141017}
    pd_gains:
      upper_body: {kp: 36.76698563107343, kd: 1.0974798497420886}
      inter_leg: {kp: 28.11390785662952, kd: 0.2562778600093142}
      stance_knee: {kp: 39.61501041823228, kd: 1.072877524480022}
      swing_knee: {kp: 2.5533360062058645, kd: 0.061388989325474166}
      stance_ankle: {kp: 34.31526497641836, kd: 0.43013749583367905}
      swing_ankle: {kp: 6.625011468521311, kd: 0.4317849310166679}
      hip_adduction: {kp: 15.618526579061413, kd: 1.1452132827551984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.06588991954695834, dphi_b: -0.16388428122616766, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.0808292584170125, dphi_a_st: 0.028587736459146612, bias: -0.29324809232652577}
      inter_leg: {phi_t_st: 0.18767489181019734, phi_il: -0.06666838593162207, phi_k_st: 0.033828101150765025, phi_k_sw: -0.12254472175037806, phi_a_st: 0.14738989212546744, dphi_il: -0.43420992123580493, bias: 0.7872858778644086}
      stance_knee: {phi_k_st: -0.03918852472782629, dphi_k_st: 0.04022786945445772, bias: 0.02548182526782723}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.005239862591606266, bias: -0.1881836520394468}
      stance_ankle: {phi_b: 0.09032846637315876, phi_k_st: -0.020216215654772645, phi_a_st: 0.14152348530337597, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.04213365975372853, dphi_il: 0.1046847670552394, dphi_k_st: -0.09653413454087721, dphi_a_st: 0.028319771040351913, dphi_a_sw: 0.008612553771383546, bias: -0.394831509475289}
      swing_ankle: {phi_a_sw: 0.0714766324938061, dphi_a_sw: 0.15036845652058198, bias: 0.013888151375391695}
      hip_adduction: {phi_a_st: 0.030119163004762695, dphi_a_st: 0.08352703639585261, phi_roll: 0.04370613489931587, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.40681069331494835, dphi_yaw: 0.06016238295595981, dphi_add: -0.02989518701647221, bias: 0.17111359073815482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9540554578143154, inter_leg: 1.0140167214395954, stance_knee: 1.0278290728700474, swing_knee: 1.0603599750788097, stance_ankle: 0.9732487240311896, swing_ankle: 0.8765470377439478, hip_adduction: 1.0476117947600427}
    pd_gains:
      upper_body: {kp: 36.77481669506269, kd: 1.0737024963767274}
      inter_leg: {kp: 28.17669047593635, kd: 0.24615151155973386}
      stance_knee: {kp: 39.62002856824164, kd: 1.0847080552026698}
      swing_knee: {kp: 2.5530440324276107, kd: 0.05677841723953283}
      stance_ankle: {kp: 34.33820506625872, kd: 0.42068342073918374}
      swing_ankle: {kp: 6.629037074100323, kd: 0.34946802524495496}
      hip_adduction: {kp: 15.591213213841822, kd: 1.1680969937049561}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11319982854319953, phi_a_st: 0.05802887111731519, dphi_b: -0.1503497244159987, dphi_k_st: 0.16447811144228677, dphi_k_sw: 0.0986520900998461, dphi_a_st: 0.039432712738732764, bias: -0.2510630528029365}
      inter_leg: {phi_t_st: 0.2013928552791153, phi_il: -0.09231453610919564, phi_k_st: 0.0639298089715994, phi_k_sw: -0.10509427692641539, phi_a_st: 0.12071704110235684, dphi_il: -0.3948889767487416, bias: 0.7978685880607718}
      stance_knee: {phi_k_st: -0.04237468461630524, dphi_k_st: -5.408222567238226e-06, bias: 0.05071441902859946}
      swing_knee: {phi_k_sw: 0.15436054750033795, dphi_k_sw: 0.016460768305597163, bias: -0.2528799665160213}
      stance_ankle: {phi_b: 0.11585999035348557, phi_k_st: 0.015218598749237634, phi_a_st: 0.15717756455892537, phi_a_sw: 0.15391911768307126, dphi_t_st: 0.04795511870231575, dphi_il: 0.11152185216320051, dphi_k_st: -0.07768008516207989, dphi_a_st: 0.04112375843237921, dphi_a_sw: 0.03588582891808146, bias: -0.4013761102615242}
      swing_ankle: {phi_a_sw: 0.02228120403820013, dphi_a_sw: 0.1579889234622163, bias: 0.0289312068334574}
      hip_adduction: {phi_a_st: 0.095936292821653, dphi_a_st: 0.055049285021905044, phi_roll: 0.06493612866123735, phi_yaw: -0.07614416726110024, phi_add: 0.14046059330881208, dphi_roll: 0.37306884408115254, dphi_yaw: 0.06163545405364991, dphi_add: -0.02420253178884231, bias: 0.14909823680072176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9720915949127045, inter_leg: 1.0755163077071581, stance_knee: 1.0386662272981608, swing_knee: 1.0572845043563956, stance_ankle: 0.9895028989646784, swing_ankle: 0.8984299166013302, hip_adduction: 1.0477140757652095}
    pd_gains:
      upper_body: {kp: 36.77077908499124, kd: 1.118053378634778}
      inter_leg: {kp: 28.173610617672946, kd: 0.24240336363530057}
      stance_knee: {kp: 39.62981657670465, kd: 1.1056184363635897}
      swing_knee: {kp: 2.581127953043394, kd: 0.0313345642806495}
      stance_ankle: {kp: 34.33035831044191, kd: 0.4222343096886582}
      swing_ankle: {kp: 6.611301313326681, kd: 0.40118403227988786}
      hip_adduction: {kp: 15.576328885542948, kd: 1.1078800574514989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10815798338641174, phi_a_st: 0.06360166612174123, dphi_b: -0.16966412126910319, dphi_k_st: 0.1496951562761871, dphi_k_sw: 0.0759724314467433, dphi_a_st: 0.01793388801242631, bias: -0.29589650481438845}
      inter_leg: {phi_t_st: 0.19835874259518324, phi_il: -0.08828095496025284, phi_k_st: 0.06633955431823872, phi_k_sw: -0.11870642251055222, phi_a_st: 0.14352286573717438, dphi_il: -0.43444683345850393, bias: 0.7888177652907729}
      stance_knee: {phi_k_st: -0.06330458674972589, dphi_k_st: -0.03796841736095993, bias: 0.05849650221508893}
      swing_knee: {phi_k_sw: 0.1335909503472205, dphi_k_sw: 0.03462762654524607, bias: -0.18441901524342016}
      stance_ankle: {phi_b: 0.08624916686278791, phi_k_st: 0.004040933052508254, phi_a_st: 0.13177736640344118, phi_a_sw: 0.15702257086676707, dphi_t_st: 0.06789307332607457, dphi_il: 0.08643445003815721, dphi_k_st: -0.0954972942006686, dphi_a_st: 0.03257040516048562, dphi_a_sw: 0.029053790089881577, bias: -0.4056785373273531}
      swing_ankle: {phi_a_sw: 0.05220605594629395, dphi_a_sw: 0.18118441574406588, bias: 0.01378853723343853}
      hip_adduction: {phi_a_st: 0.03988246432238429, dphi_a_st: 0.04756654781737314, phi_roll: 0.05635821635225191, phi_yaw: -0.07847352799347965, phi_add: 0.1785490288112842, dphi_roll: 0.3904256189083278, dphi_yaw: 0.07968533360548104, dphi_add: -0.011221299927616602, bias: 0.15893781432837678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364470630073525, inter_leg: 1.0615667867271037, stance_knee: 0.9915861288621869, swing_knee: 1.043033654093952, stance_ankle: 0.9729068473440758, swing_ankle: 0.913519780915946, hip_adduction: 1.028400676474641}
    pd_gains:
      upper_body: {kp: 36.7597178867352, kd: 1.0831750185044058}
      inter_leg: {kp: 28.10839397170543, kd: 0.24762319615825945}
      stance_knee: {kp: 39.6127010738429, kd: 1.0778002859363363}
      swing_knee: {kp: 2.6278354287780594, kd: 0.033817830867850535}
      stance_ankle: {kp: 34.31896447128254, kd: 0.4386965042909337}
      swing_ankle: {kp: 6.6262365561699825, kd: 0.38901823797310636}
      hip_adduction: {kp: 15.665764523017746, kd: 1.1435155679143687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10492770572234045, phi_a_st: 0.08226346401612364, dphi_b: -0.15639418846621517, dphi_k_st: 0.15800151692734488, dphi_k_sw: 0.08956149417677588, dphi_a_st: 0.049659242089339944, bias: -0.2835760115622786}
      inter_leg: {phi_t_st: 0.19588166308473545, phi_il: -0.0931113112325887, phi_k_st: 0.05023005208350383, phi_k_sw: -0.12655336726644864, phi_a_st: 0.13912688947792687, dphi_il: -0.44457474437184236, bias: 0.8080996984700789}
      stance_knee: {phi_k_st: -0.02787088586788128, dphi_k_st: 0.0001305798029515428, bias: 0.04418135721866542}
      swing_knee: {phi_k_sw: 0.13721223283500808, dphi_k_sw: 0.03918893338442135, bias: -0.18207161034684086}
      stance_ankle: {phi_b: 0.09002576930853713, phi_k_st: -0.014623581650939436, phi_a_st: 0.15214376199617416, phi_a_sw: 0.14418623761109114, dphi_t_st: 0.06926754846528038, dphi_il: 0.10990279521360066, dphi_k_st: -0.09936890332386326, dphi_a_st: 0.028979244744042815, dphi_a_sw: 0.01293243045443581, bias: -0.39830081925493627}
      swing_ankle: {phi_a_sw: 0.06779062491277046, dphi_a_sw: 0.13122673040463032, bias: 0.04143530389411662}
      hip_adduction: {phi_a_st: 0.03576244395740638, dphi_a_st: 0.043754268545830546, phi_roll: 0.05319992098784733, phi_yaw: -0.07880321405018378, phi_add: 0.183286323327446, dphi_roll: 0.3792527610587188, dphi_yaw: 0.07706048627180492, dphi_add: -0.03229001332067069, bias: 0.15875049573535968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9367231098098925, inter_leg: 1.060866908172224, stance_knee: 0.9881962972234336, swing_knee: 1.0727166387907656, stance_ankle: 0.9820797668908606, swing_ankle: 0.909922781266335, hip_adduction: 1.0436045714139883}
    pd_gains:
      upper_body: {kp: 36.77602437866333, kd: 1.115280776209322}
      inter_leg: {kp: 28.167692664377345, kd: 0.26126262784449594}
      stance_knee: {kp: 39.61464110572895, kd: 1.0438024489693989}
      swing_knee: {kp: 2.58218468682781, kd: 0.0428439053480147}
      stance_ankle: {kp: 34.330070220349015, kd: 0.4168350906870131}
      swing_ankle: {kp: 6.628528553155921, kd: 0.3816929816558883}
      hip_adduction: {kp: 15.652519677817647, kd: 1.106293591397819}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11702730672743321, phi_a_st: 0.06215180169162895, dphi_b: -0.18631528862861538, dphi_k_st: 0.17530186938151626, dphi_k_sw: 0.07705677930188337, dphi_a_st: 0.042872757017220965, bias: -0.27922735217937944}
      inter_leg: {phi_t_st: 0.19105547789001512, phi_il: -0.09011171989921911, phi_k_st: 0.045022094059527486, phi_k_sw: -0.08099733053684922, phi_a_st: 0.12484098887583349, dphi_il: -0.4324263823752335, bias: 0.7981624093802365}
      stance_knee: {phi_k_st: -0.0375222362678745, dphi_k_st: -0.016464403854487976, bias: 0.05837352701061289}
      swing_knee: {phi_k_sw: 0.11433807511696278, dphi_k_sw: 0.01872175651599639, bias: -0.1731504078382237}
      stance_ankle: {phi_b: 0.07019164063819189, phi_k_st: -0.016642058067183673, phi_a_st: 0.15832158045669412, phi_a_sw: 0.16439197445149986, dphi_t_st: 0.05292892282770458, dphi_il: 0.1049370582357304, dphi_k_st: -0.11912712790371408, dphi_a_st: 0.023683472124783028, dphi_a_sw: 0.04163074864566684, bias: -0.41303982892592445}
      swing_ankle: {phi_a_sw: 0.025321079852389527, dphi_a_sw: 0.19161383865520418, bias: 0.018749747222346163}
      hip_adduction: {phi_a_st: 0.07790419573717247, dphi_a_st: 0.0405383035252771, phi_roll: 0.09341236035775664, phi_yaw: -0.09444998755120564, phi_add: 0.16006666976489056, dphi_roll: 0.35914753297377, dphi_yaw: 0.068111633075959, dphi_add: -0.035058217681959464, bias: 0.165184701880366}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446416814913084, inter_leg: 1.0677292375625276, stance_knee: 1.0170696348248445, swing_knee: 1.0465027807099996, stance_ankle: 0.969962562781729, swing_ankle: 0.9382964693048181, hip_adduction: 1.0557728238707866}
    pd_gains:
      upper_body: {kp: 36.740202914916324, kd: 1.128752039241175}
      inter_leg: {kp: 28.13230154678512, kd: 0.2486976184262309}
      stance_knee: {kp: 39.58823540490086, kd: 1.084018865183334}
      swing_knee: {kp: 2.5808667214749863, kd: 0.04599622091372312}
      stance_ankle: {kp: 34.30813064554611, kd: 0.428630599702138}
      swing_ankle: {kp: 6.681864087393836, kd: 0.42009930928447115}
      hip_adduction: {kp: 15.573409625908663, kd: 1.1539715488085691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09981355015141627, phi_a_st: 0.06324041086967763, dphi_b: -0.1930919190428536, dphi_k_st: 0.16182921214175972, dphi_k_sw: 0.09177912386064258, dphi_a_st: 0.02799435555437487, bias: -0.2843483074617705}
      inter_leg: {phi_t_st: 0.19264377431773883, phi_il: -0.08236133717979205, phi_k_st: 0.04317974588938693, phi_k_sw: -0.11818808276750166, phi_a_st: 0.13840356233298332, dphi_il: -0.4296441499521724, bias: 0.8107167426599395}
      stance_knee: {phi_k_st: -0.037247514875802114, dphi_k_st: -0.004388370660141484, bias: 0.04177697907251308}
      swing_knee: {phi_k_sw: 0.1329461136338237, dphi_k_sw: -0.0018129357027378765, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.09678004394662795, phi_k_st: 0.008593348428927427, phi_a_st: 0.17186771188861097, phi_a_sw: 0.13546698296766913, dphi_t_st: 0.05976144996869619, dphi_il: 0.09188837331377024, dphi_k_st: -0.07761384508150233, dphi_a_st: 0.029074932914990786, dphi_a_sw: 0.0197676726173352, bias: -0.404540305884683}
      swing_ankle: {phi_a_sw: 0.025444528474267283, dphi_a_sw: 0.1548984144737804, bias: 0.03635722418346672}
      hip_adduction: {phi_a_st: 0.07283848843861546, dphi_a_st: 0.046310531367385395, phi_roll: 0.05475693477800536, phi_yaw: -0.08119361796960849, phi_add: 0.14154564206787795, dphi_roll: 0.40503961271431227, dphi_yaw: 0.11558587426206735, dphi_add: -0.000712357559014833, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712115862807033, inter_leg: 1.0700385548545226, stance_knee: 1.009247914778833, swing_knee: 1.0540703308468509, stance_ankle: 1.018388229857269, swing_ankle: 0.9370563889386849, hip_adduction: 1.0271755168002088}
    pd_gains:
      upper_body: {kp: 36.73975028230975, kd: 1.0754738950564418}
      inter_leg: {kp: 28.167266928762867, kd: 0.26410156481541586}
      stance_knee: {kp: 39.62595728319367, kd: 1.0860360490320546}
      swing_knee: {kp: 2.623208191691486, kd: 0.044311240460008956}
      stance_ankle: {kp: 34.335550999261045, kd: 0.4134950906392967}
      swing_ankle: {kp: 6.614319361387888, kd: 0.39127208487018833}
      hip_adduction: {kp: 15.656729280548854, kd: 1.1413027347872045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13334766174180548, phi_a_st: 0.06833250408088017, dphi_b: -0.15942311535228668, dphi_k_st: 0.14659162498765138, dphi_k_sw: 0.07960844022811585, dphi_a_st: 0.019730543225385692, bias: -0.26837316832934266}
      inter_leg: {phi_t_st: 0.21443619531934607, phi_il: -0.08848325456844668, phi_k_st: 0.06100232218054789, phi_k_sw: -0.1209528899782959, phi_a_st: 0.128508246420798, dphi_il: -0.38452653382191926, bias: 0.812705762897055}
      stance_knee: {phi_k_st: -0.04906322254285079, dphi_k_st: -0.029386523025326874, bias: 0.03414080360980116}
      swing_knee: {phi_k_sw: 0.12729643240292177, dphi_k_sw: 0.012491452673601924, bias: -0.18632505001706928}
      stance_ankle: {phi_b: 0.10862520156846694, phi_k_st: -0.006317564291027164, phi_a_st: 0.16262076019050026, phi_a_sw: 0.14836609681719404, dphi_t_st: 0.05106320943572228, dphi_il: 0.09068138220149807, dphi_k_st: -0.09799371649284479, dphi_a_st: 0.036036755072914, dphi_a_sw: 0.02673729957766751, bias: -0.40254806510480123}
      swing_ankle: {phi_a_sw: 0.05494057294802777, dphi_a_sw: 0.15129662114193076, bias: 0.031182424903905805}
      hip_adduction: {phi_a_st: 0.03892866672039237, dphi_a_st: 0.037289889975206436, phi_roll: 0.05306882282185097, phi_yaw: -0.06774229743144525, phi_add: 0.16338827706648712, dphi_roll: 0.3531803021017649, dphi_yaw: 0.05459057409215856, dphi_add: 0.00026027435464495447, bias: 0.1736511185516547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400555503739617, inter_leg: 1.021003115368558, stance_knee: 0.9848504266136329, swing_knee: 1.0411376419795932, stance_ankle: 1.0048714408067956, swing_ankle: 0.9299851321373602, hip_adduction: 1.0276811511346917}
    pd_gains:
      upper_body: {kp: 36.725287361229626, kd: 1.1136783614435872}
      inter_leg: {kp: 28.152250728186875, kd: 0.25275482768191054}
      stance_knee: {kp: 39.598440122970665, kd: 1.0755219874852613}
      swing_knee: {kp: 2.6190307864052285, kd: 0.03854717215264992}
      stance_ankle: {kp: 34.31998179094487, kd: 0.42248586262792204}
      swing_ankle: {kp: 6.615441880641447, kd: 0.4097407840634865}
      hip_adduction: {kp: 15.571986756741058, kd: 1.1031973973363305}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14134121871246183, phi_a_st: 0.05108310461370623, dphi_b: -0.19016408210980495, dphi_k_st: 0.15999882570477839, dphi_k_sw: 0.0622146877189933, dphi_a_st: 0.03350010125369427, bias: -0.28190924233678566}
      inter_leg: {phi_t_st: 0.1951954955654419, phi_il: -0.07033543047437303, phi_k_st: 0.044212853911318815, phi_k_sw: -0.09506761101800007, phi_a_st: 0.15321595589289635, dphi_il: -0.40779874340716554, bias: 0.802203838701509}
      stance_knee: {phi_k_st: -0.051447272426787996, dphi_k_st: -0.02625806679129398, bias: 0.042730944827988275}
      swing_knee: {phi_k_sw: 0.1381799046776219, dphi_k_sw: 0.025462457153762517, bias: -0.18444608366327947}
      stance_ankle: {phi_b: 0.07676999114397011, phi_k_st: -0.004733217619980867, phi_a_st: 0.1494476851021674, phi_a_sw: 0.16671176657807107, dphi_t_st: 0.06661908815051305, dphi_il: 0.11162556522242909, dphi_k_st: -0.07682727623186252, dphi_a_st: 0.022618921168476865, dphi_a_sw: 0.02000211864128314, bias: -0.39961222277213415}
      swing_ankle: {phi_a_sw: 0.03320010468078045, dphi_a_sw: 0.1607345740931454, bias: 0.029777448298452285}
      hip_adduction: {phi_a_st: 0.01017586689796103, dphi_a_st: 0.06321719037573124, phi_roll: 0.04855564983414775, phi_yaw: -0.07819453000298687, phi_add: 0.1505355467092236, dphi_roll: 0.3674680967182825, dphi_yaw: 0.06199268853362917, dphi_add: -0.024822534171107493, bias: 0.1634111195116065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465360771447516, inter_leg: 1.0783946251720122, stance_knee: 1.0373992495886208, swing_knee: 1.0665342610028068, stance_ankle: 1.0020559278612993, swing_ankle: 0.9066687841363731, hip_adduction: 1.0122699154399344}
    pd_gains:
      upper_body: {kp: 36.72868198478784, kd: 1.1232562822504433}
      inter_leg: {kp: 28.118556792102254, kd: 0.25367644876489714}
      stance_knee: {kp: 39.63559699343838, kd: 1.1166295999845324}
      swing_knee: {kp: 2.629155570061904, kd: 0.04615761440984173}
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
      upper_body: {phi_b: 0.11145332101628784, phi_a_st: 0.05904408430145303, dphi_b: -0.15376801897430745, dphi_k_st: 0.1600418784965079, dphi_k_sw: 0.08124696268415683, dphi_a_st: 0.02482314924902019, bias: -0.28902693293927123}
      inter_leg: {phi_t_st: 0.17206475743484478, phi_il: -0.08397810790110821, phi_k_st: 0.03241599473008209, phi_k_sw: -0.11888206854826847, phi_a_st: 0.1452152345146624, dphi_il: -0.43305023566576245, bias: 0.7999695832754679}
      stance_knee: {phi_k_st: -0.04959111992388098, dphi_k_st: 0.03250488941024841, bias: 0.04301640297147806}
      swing_knee: {phi_k_sw: 0.18454211947893992, dphi_k_sw: -0.0032764055230964824, bias: -0.1784616264843424}
      stance_ankle: {phi_b: 0.08869159141648367, phi_k_st: -0.01998666523414132, phi_a_st: 0.164390525677907, phi_a_sw: 0.1449818085205622, dphi_t_st: 0.03780106309737824, dphi_il: 0.10451807454759615, dphi_k_st: -0.09240347616195944, dphi_a_st: 0.041739637852702044, dphi_a_sw: 0.007660953674622431, bias: -0.41533532309693455}
      swing_ankle: {phi_a_sw: 0.018694247886437372, dphi_a_sw: 0.15000729988073744, bias: 0.04054058417989721}
      hip_adduction: {phi_a_st: 0.024124318315928844, dphi_a_st: 0.059642397493417494, phi_roll: 0.04204896948069742, phi_yaw: -0.0808994720926367, phi_add: 0.16071454286202663, dphi_roll: 0.3989026494826328, dphi_yaw: 0.07909284664303246, dphi_add: -0.03912040942061228, bias: 0.16526440148020693}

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
    learning_rates: {upper_body: 0.9736989642066313, inter_leg: 1.019006279706573, stance_knee: 1.0361430469081552, swing_knee: 1.050261790135855, stance_ankle: 0.9852387144419233, swing_ankle: 0.9395620294330664, hip_adduction: 1.053897011988325}
    pd_gains:
      upper_body: {kp: 36.770661773764125, kd: 1.1142567751609695}
      inter_leg: {kp: 28.170392134394373, kd: 0.25173434032241676}
      stance_knee: {kp: 39.63034474164123, kd: 1.1039257762291912}
      swing_knee: {kp: 2.588151634323148, kd: 0.0546826940975992}
      stance_ankle: {kp: 34.30444077584091, kd: 0.4435353392742012}
      swing_ankle: {kp: 6.611068789927298, kd: 0.42305567253985954}
      hip_adduction: {kp: 15.568568486641547, kd: 1.0939991132752949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09217112323994417, phi_a_st: 0.06304367325939475, dphi_b: -0.17065384111262197, dphi_k_st: 0.15445965876932302, dphi_k_sw: 0.071286418881312, dphi_a_st: 0.011130579037432626, bias: -0.2896892132117544}
      inter_leg: {phi_t_st: 0.19485351971239528, phi_il: -0.0740858048892529, phi_k_st: 0.0634849303751306, phi_k_sw: -0.13292949387248787, phi_a_st: 0.15004482251239273, dphi_il: -0.43152129717387677, bias: 0.784417698896909}
      stance_knee: {phi_k_st: -0.05648994829659035, dphi_k_st: -0.042026286342174576, bias: 0.05599802368953179}
      swing_knee: {phi_k_sw: 0.13497149721039078, dphi_k_sw: 0.033201455307602545, bias: -0.1834145315954512}
      stance_ankle: {phi_b: 0.09119690867190432, phi_k_st: 0.007836645398043273, phi_a_st: 0.17373778225505154, phi_a_sw: 0.13032711185138643, dphi_t_st: 0.07359401393614108, dphi_il: 0.10123289286097636, dphi_k_st: -0.09009725236918911, dphi_a_st: 0.02796443937842874, dphi_a_sw: 0.029400997890771104, bias: -0.39946768083838885}
      swing_ankle: {phi_a_sw: 0.02909157346902196, dphi_a_sw: 0.15655526808670606, bias: 0.0350885396890895}
      hip_adduction: {phi_a_st: 0.0698524576149982, dphi_a_st: 0.05099566172898424, phi_roll: 0.06343134531245014, phi_yaw: -0.07241829491648824, phi_add: 0.1608975649967865, dphi_roll: 0.38277466962492435, dphi_yaw: 0.08572633157041022, dphi_add: -0.0004959627893989835, bias: 0.17577170275902743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233995065255169, inter_leg: 1.068713087380369, stance_knee: 1.0147458716118196, swing_knee: 1.0506015415087717, stance_ankle: 0.9687482053080644, swing_ankle: 0.9143201003941799, hip_adduction: 1.0414074771222477}
    pd_gains:
      upper_body: {kp: 36.7437762679231, kd: 1.087358429760546}
      inter_leg: {kp: 28.13587208968019, kd: 0.24652591569373783}
      stance_knee: {kp: 39.60504312796926, kd: 1.0852522522942314}
      swing_knee: {kp: 2.640387300254766, kd: 0.04249884875346842}
      stance_ankle: {kp: 34.31881767474587, kd: 0.4281068039629691}
      swing_ankle: {kp: 6.628419621215635, kd: 0.39932401706585957}
      hip_adduction: {kp: 15.665041222754168, kd: 1.1535046149998762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10349078057435229, phi_a_st: 0.0726019749127822, dphi_b: -0.16538301903662755, dphi_k_st: 0.15474606879906552, dphi_k_sw: 0.08539654686466171, dphi_a_st: 0.050441159767158246, bias: -0.28415804233886593}
      inter_leg: {phi_t_st: 0.19105976746525657, phi_il: -0.08655381491039726, phi_k_st: 0.05773671992634805, phi_k_sw: -0.11844274070176072, phi_a_st: 0.13481451097147779, dphi_il: -0.44442549979836515, bias: 0.8136966954699696}
      stance_knee: {phi_k_st: -0.044741795814235936, dphi_k_st: -0.003445668447282839, bias: 0.0455228901492062}
      swing_knee: {phi_k_sw: 0.1464065924579614, dphi_k_sw: 0.015906611216975848, bias: -0.17687753619994087}
      stance_ankle: {phi_b: 0.09240146687863683, phi_k_st: 0.007421368794235593, phi_a_st: 0.1520795684609847, phi_a_sw: 0.15574596254863365, dphi_t_st: 0.06526099185398988, dphi_il: 0.08853228781503193, dphi_k_st: -0.10282416870956494, dphi_a_st: 0.037737802941303404, dphi_a_sw: 0.040609607638131685, bias: -0.3967156154350864}
      swing_ankle: {phi_a_sw: 0.04741084230830106, dphi_a_sw: 0.1396531634409906, bias: 0.027597189305668256}
      hip_adduction: {phi_a_st: 0.04013475984536101, dphi_a_st: 0.04116939386081366, phi_roll: 0.04974063952869549, phi_yaw: -0.09030644093849567, phi_add: 0.18178034889644878, dphi_roll: 0.37793622302660557, dphi_yaw: 0.08065350437666571, dphi_add: -0.04024953314104712, bias: 0.1556615739157833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324388676655057, inter_leg: 1.0677292375625276, stance_knee: 1.0170675176232746, swing_knee: 1.0522624178292774, stance_ankle: 0.969962562781729, swing_ankle: 0.9617815058172451, hip_adduction: 1.0391388129104724}
    pd_gains:
      upper_body: {kp: 36.73952698131756, kd: 1.128752039241175}
      inter_leg: {kp: 28.13230154678512, kd: 0.2486976184262309}
      stance_knee: {kp: 39.62760442390757, kd: 1.084018865183334}
      swing_knee: {kp: 2.5808667214749863, kd: 0.05324190483165615}
      stance_ankle: {kp: 34.32748635661128, kd: 0.428630599702138}
      swing_ankle: {kp: 6.62342767152244, kd: 0.4005884640365631}
      hip_adduction: {kp: 15.65002845715498, kd: 1.157889389920696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12404896071985436, phi_a_st: 0.051540681387315296, dphi_b: -0.1930919190428536, dphi_k_st: 0.16896674835314673, dphi_k_sw: 0.07980335747945763, dphi_a_st: 0.02799435555437487, bias: -0.25947260129002536}
      inter_leg: {phi_t_st: 0.19264377431773883, phi_il: -0.08490567302242863, phi_k_st: 0.050665179578453554, phi_k_sw: -0.11818808276750166, phi_a_st: 0.13840356233298332, dphi_il: -0.3946183449710625, bias: 0.8107167426599395}
      stance_knee: {phi_k_st: -0.04653028375157808, dphi_k_st: -0.004388370660141484, bias: 0.04177697907251308}
      swing_knee: {phi_k_sw: 0.14716267761650215, dphi_k_sw: 0.012442007936305595, bias: -0.19201996473148528}
      stance_ankle: {phi_b: 0.08361468961268671, phi_k_st: 0.008593348428927427, phi_a_st: 0.15837560634889736, phi_a_sw: 0.14663201022512856, dphi_t_st: 0.05976144996869619, dphi_il: 0.07900062350977563, dphi_k_st: -0.07189538752853712, dphi_a_st: 0.029074932914990786, dphi_a_sw: 0.03722014687058524, bias: -0.40219731516487767}
      swing_ankle: {phi_a_sw: 0.052300117625049915, dphi_a_sw: 0.1870275145699157, bias: 0.022221249726037937}
      hip_adduction: {phi_a_st: 0.024357212677325095, dphi_a_st: 0.037866141887912444, phi_roll: 0.06024686807720508, phi_yaw: -0.08593373450471073, phi_add: 0.14154564206787795, dphi_roll: 0.3549706743695902, dphi_yaw: 0.11558587426206735, dphi_add: -0.006082695331475119, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9423349843455261, inter_leg: 1.015261511312073, stance_knee: 1.0262356554793164, swing_knee: 1.0554458558160387, stance_ankle: 0.9604065540384797, swing_ankle: 0.9327324942782598, hip_adduction: 1.0519969614681823}
    pd_gains:
      upper_body: {kp: 36.729789302525255, kd: 1.1135498352628368}
      inter_leg: {kp: 28.157167684921752, kd: 0.2593522352221476}
      stance_knee: {kp: 39.58856105008714, kd: 1.1045722897864174}
      swing_knee: {kp: 2.638697157499655, kd: 0.053743959643882844}
      stance_ankle: {kp: 34.305865910414724, kd: 0.4500083046884198}
      swing_ankle: {kp: 6.66899542130509, kd: 0.4187489249933977}
      hip_adduction: {kp: 15.576109378487901, kd: 1.168012108336222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09786081028015851, phi_a_st: 0.06697985079783286, dphi_b: -0.15886469466596664, dphi_k_st: 0.18562976074983176, dphi_k_sw: 0.05763753239653076, dphi_a_st: 0.01921469205303146, bias: -0.2906700720114781}
      inter_leg: {phi_t_st: 0.1933317625331898, phi_il: -0.07575912338289631, phi_k_st: 0.0457172291239086, phi_k_sw: -0.12750661409195999, phi_a_st: 0.153874778335715, dphi_il: -0.39476800415572666, bias: 0.8170100156109745}
      stance_knee: {phi_k_st: -0.04299419411019586, dphi_k_st: -0.016578484210249683, bias: 0.05210976125360467}
      swing_knee: {phi_k_sw: 0.13127588984239946, dphi_k_sw: -0.0009589536143640102, bias: -0.17789436927374022}
      stance_ankle: {phi_b: 0.08513422224369037, phi_k_st: 0.010150092830110705, phi_a_st: 0.17097448345643382, phi_a_sw: 0.14095769166848873, dphi_t_st: 0.05962667142078109, dphi_il: 0.09306888046084319, dphi_k_st: -0.08186862350411052, dphi_a_st: 0.012904419360359779, dphi_a_sw: 0.01814632365611852, bias: -0.39304797832376237}
      swing_ankle: {phi_a_sw: 0.02476495157525558, dphi_a_sw: 0.15684655774174078, bias: 0.032662064068221065}
      hip_adduction: {phi_a_st: 0.07738200073601352, dphi_a_st: 0.07596126059639577, phi_roll: 0.06435308930112729, phi_yaw: -0.08184076704862744, phi_add: 0.14681616582086926, dphi_roll: 0.4005676852582444, dphi_yaw: 0.07108392829899914, dphi_add: -0.0031777909082565114, bias: 0.17492306291662418}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950660071664378, inter_leg: 1.0810502857921367, stance_knee: 1.032695538638942, swing_knee: 1.049402991946164, stance_ankle: 0.9760831228988397, swing_ankle: 0.8727844440723407, hip_adduction: 1.0423486893851182}
    pd_gains:
      upper_body: {kp: 36.785955268689634, kd: 1.1166407667545417}
      inter_leg: {kp: 28.15732343181106, kd: 0.23919023141691753}
      stance_knee: {kp: 39.5798754181169, kd: 1.116160590315705}
      swing_knee: {kp: 2.567151420375971, kd: 0.05684535956164948}
      stance_ankle: {kp: 34.31080325592351, kd: 0.4095074798391407}
      swing_ankle: {kp: 6.682203206557654, kd: 0.4132873078078985}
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
      upper_body: {phi_b: 0.10161527071337827, phi_a_st: 0.06875639454787254, dphi_b: -0.16383398442629926, dphi_k_st: 0.1682049462655083, dphi_k_sw: 0.08186582420397107, dphi_a_st: 0.025068821712752733, bias: -0.30025606904236113}
      inter_leg: {phi_t_st: 0.19343134946359045, phi_il: -0.06816796431243644, phi_k_st: 0.025747784380576167, phi_k_sw: -0.11243524917041119, phi_a_st: 0.1416682693685251, dphi_il: -0.38827514702640153, bias: 0.8146190900145028}
      stance_knee: {phi_k_st: -0.04746905620644246, dphi_k_st: 0.031467556003230625, bias: 0.046273136741385806}
      swing_knee: {phi_k_sw: 0.13863704128339444, dphi_k_sw: 0.015285283375995964, bias: -0.17777164534155504}
      stance_ankle: {phi_b: 0.09564369699552175, phi_k_st: 0.007170781363173203, phi_a_st: 0.16819153515190993, phi_a_sw: 0.1370775321581674, dphi_t_st: 0.045679858871537256, dphi_il: 0.1012595324155495, dphi_k_st: -0.08979319243019046, dphi_a_st: 0.0323920051421191, dphi_a_sw: 0.023425988933473297, bias: -0.40837382149281115}
      swing_ankle: {phi_a_sw: 0.05218011124640068, dphi_a_sw: 0.15228195702490066, bias: 0.035191755907094245}
      hip_adduction: {phi_a_st: 0.04439597811869204, dphi_a_st: 0.05378671989696876, phi_roll: 0.06430719951978058, phi_yaw: -0.07654036375582154, phi_add: 0.1587191187033269, dphi_roll: 0.3594891474492033, dphi_yaw: 0.06598513313485264, dphi_add: -0.0035293189304647834, bias: 0.17308614727485064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9409205823868741, inter_leg: 1.0688281948161422, stance_knee: 1.0311602546729481, swing_knee: 1.0565657577167156, stance_ankle: 0.9795340977794084, swing_ankle: 0.9221536439112079, hip_adduction: 1.0229839476346163}
    pd_gains:
      upper_body: {kp: 36.73537220117594, kd: 1.0974798497420886}
      inter_leg: {kp: 28.121609217864123, kd: 0.2525664282800047}
      stance_knee: {kp: 39.611668505388074, kd: 1.072877524480022}
      swing_knee: {kp: 2.6222879996829307, kd: 0.05425152198422843}
      stance_ankle: {kp: 34.33670916251329, kd: 0.4336479968360681}
      swing_ankle: {kp: 6.687184349538863, kd: 0.4210069379935626}
      hip_adduction: {kp: 15.618526579061413, kd: 1.1452132827551984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12235220662055533, phi_a_st: 0.059941881037968686, dphi_b: -0.16388428122616766, dphi_k_st: 0.1300398062364642, dphi_k_sw: 0.0808292584170125, dphi_a_st: 0.04294377115055083, bias: -0.2773419345212056}
      inter_leg: {phi_t_st: 0.17845542727910502, phi_il: -0.07477899294182436, phi_k_st: 0.03044894689436536, phi_k_sw: -0.12191932175495965, phi_a_st: 0.13924232103706094, dphi_il: -0.43420992123580493, bias: 0.7872858778644086}
      stance_knee: {phi_k_st: -0.05008814208025054, dphi_k_st: -0.021667601163578066, bias: 0.02548182526782723}
      swing_knee: {phi_k_sw: 0.15365629510144724, dphi_k_sw: 0.022619120780361882, bias: -0.19699777414594924}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: -0.0038254229910600467, phi_a_st: 0.14152348530337597, phi_a_sw: 0.13372188889208933, dphi_t_st: 0.06135905609078365, dphi_il: 0.11116562637287324, dphi_k_st: -0.09819007273464675, dphi_a_st: 0.015520399489607366, dphi_a_sw: 0.019598765744977348, bias: -0.394831509475289}
      swing_ankle: {phi_a_sw: 0.020184992226561338, dphi_a_sw: 0.15788103597005326, bias: 0.004130398567971607}
      hip_adduction: {phi_a_st: 0.027400194269423698, dphi_a_st: 0.0518298741486769, phi_roll: 0.04145644474432165, phi_yaw: -0.08662017941587855, phi_add: 0.17449749605041692, dphi_roll: 0.3930279727673103, dphi_yaw: 0.06016238295595981, dphi_add: -0.02989518701647221, bias: 0.16876374377209943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9750673533461759, inter_leg: 1.0522108745280838, stance_knee: 1.0410706284435378, swing_knee: 1.0923284221958134, stance_ankle: 0.9863714201774153, swing_ankle: 0.8921183429817008, hip_adduction: 1.037257199545204}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.1210661643962343}
      inter_leg: {kp: 28.159194774172995, kd: 0.24267506763074653}
      stance_knee: {kp: 39.62153426656047, kd: 1.101410997771514}
      swing_knee: {kp: 2.586633843558605, kd: 0.038279595085262706}
      stance_ankle: {kp: 34.332061552158436, kd: 0.40514103711594085}
      swing_ankle: {kp: 6.608667270234911, kd: 0.40274051263679966}
      hip_adduction: {kp: 15.603520335632252, kd: 1.0864499687032556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.05852475130297633, dphi_b: -0.16791324887204798, dphi_k_st: 0.14067094813117412, dphi_k_sw: 0.06493461572062367, dphi_a_st: 0.011431720625513602, bias: -0.290783161209741}
      inter_leg: {phi_t_st: 0.18768272788943252, phi_il: -0.07342457728301452, phi_k_st: 0.06114010802757035, phi_k_sw: -0.12179687934979073, phi_a_st: 0.15189530787140879, dphi_il: -0.42925539803698926, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.033360492423083095, dphi_k_st: -0.04354106671910041, bias: 0.06122452473245387}
      swing_knee: {phi_k_sw: 0.12495115866866348, dphi_k_sw: 0.03746859107263879, bias: -0.23629338247435058}
      stance_ankle: {phi_b: 0.09787123139251629, phi_k_st: -0.003932692786729191, phi_a_st: 0.14870194271907353, phi_a_sw: 0.15654520680830683, dphi_t_st: 0.06667560639615788, dphi_il: 0.08054821361887454, dphi_k_st: -0.09043382040788368, dphi_a_st: 0.03277967102815724, dphi_a_sw: 0.017468316871737583, bias: -0.40538260663426107}
      swing_ankle: {phi_a_sw: 0.08577532193832617, dphi_a_sw: 0.17889872586915387, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.04353050068568039, dphi_a_st: 0.01277126384872379, phi_roll: 0.05097670278315069, phi_yaw: -0.06220335854408131, phi_add: 0.17673732398844882, dphi_roll: 0.3869954984967475, dphi_yaw: 0.07001582360817159, dphi_add: -0.023440536444358416, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9484379087382959, inter_leg: 1.0202629621782082, stance_knee: 1.0298584591163844, swing_knee: 1.056341978859348, stance_ankle: 0.9810557885294952, swing_ankle: 0.8686636547332645, hip_adduction: 1.0480393689323027}
    pd_gains:
      upper_body: {kp: 36.783952629192335, kd: 1.0707617974709813}
      inter_leg: {kp: 28.174262080246237, kd: 0.24824214825072732}
      stance_knee: {kp: 39.619700869529204, kd: 1.080893759916007}
      swing_knee: {kp: 2.558119825039012, kd: 0.05296987410281648}
      stance_ankle: {kp: 34.346158530541594, kd: 0.41512413668853404}
      swing_ankle: {kp: 6.632862088714512, kd: 0.3524649263576984}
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
      upper_body: {phi_b: 0.10265015981371794, phi_a_st: 0.06481421320399156, dphi_b: -0.15256580592308927, dphi_k_st: 0.17227770001746914, dphi_k_sw: 0.09450370214053669, dphi_a_st: 0.032282843099506464, bias: -0.25333742786296337}
      inter_leg: {phi_t_st: 0.20052707542083514, phi_il: -0.08825866336914645, phi_k_st: 0.06979047387650063, phi_k_sw: -0.11126618347429479, phi_a_st: 0.13339944565498327, dphi_il: -0.39510237067153015, bias: 0.8098855636754897}
      stance_knee: {phi_k_st: -0.04514888240065806, dphi_k_st: -0.00939966993148346, bias: 0.058534455796631885}
      swing_knee: {phi_k_sw: 0.16667368621803544, dphi_k_sw: 0.029085397940771952, bias: -0.2496467428754923}
      stance_ankle: {phi_b: 0.11625462199226017, phi_k_st: 0.011048627607752671, phi_a_st: 0.15829091311572704, phi_a_sw: 0.14000069652117078, dphi_t_st: 0.06207345024436184, dphi_il: 0.10376421016902973, dphi_k_st: -0.08480775777394473, dphi_a_st: 0.031562374940871205, dphi_a_sw: 0.034530753403710326, bias: -0.40788048739412697}
      swing_ankle: {phi_a_sw: 0.02048433564829058, dphi_a_sw: 0.15532372734993244, bias: 0.040502810999909045}
      hip_adduction: {phi_a_st: 0.10976379981315532, dphi_a_st: 0.05368815854643705, phi_roll: 0.06112140680433194, phi_yaw: -0.06542937012133214, phi_add: 0.13799556362854906, dphi_roll: 0.3667352196305525, dphi_yaw: 0.0524626648176957, dphi_add: -0.0328207622157308, bias: 0.15842155183487996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9571952387254591, inter_leg: 1.076988674166416, stance_knee: 1.0331401220249226, swing_knee: 1.0658418840211417, stance_ankle: 1.012222537198218, swing_ankle: 0.9519865121464812, hip_adduction: 1.047879958288845}
    pd_gains:
      upper_body: {kp: 36.73453196403738, kd: 1.1221954192891257}
      inter_leg: {kp: 28.13549249303009, kd: 0.25686671282907964}
      stance_knee: {kp: 39.63926485263289, kd: 1.1071793293587833}
      swing_knee: {kp: 2.5638134458106747, kd: 0.044949847140760356}
      stance_ankle: {kp: 34.32258800131403, kd: 0.4148644036645605}
      swing_ankle: {kp: 6.624312976737652, kd: 0.39814595188428764}
      hip_adduction: {kp: 15.574544344236514, kd: 1.1645456004946628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12539032858480456, phi_a_st: 0.0694495049402118, dphi_b: -0.16081835188442964, dphi_k_st: 0.17151072747872323, dphi_k_sw: 0.08408823261986845, dphi_a_st: 0.03249347526941722, bias: -0.2941503387108897}
      inter_leg: {phi_t_st: 0.17655296484500452, phi_il: -0.08728600150607395, phi_k_st: 0.059976622436317066, phi_k_sw: -0.13316986250183455, phi_a_st: 0.12414075262007766, dphi_il: -0.40396970323515763, bias: 0.7781428132108252}
      stance_knee: {phi_k_st: -0.05527763830361638, dphi_k_st: 0.035641326332093, bias: 0.05734370635706273}
      swing_knee: {phi_k_sw: 0.16571962572804316, dphi_k_sw: 0.014324518674339377, bias: -0.18472755276502045}
      stance_ankle: {phi_b: 0.09239318612302488, phi_k_st: 0.005619417211875342, phi_a_st: 0.14315611578529486, phi_a_sw: 0.14554790823958214, dphi_t_st: 0.040528393462865665, dphi_il: 0.10788602203703301, dphi_k_st: -0.11722915356413738, dphi_a_st: 0.020641099595530996, dphi_a_sw: 0.01837534467313165, bias: -0.4130533536487046}
      swing_ankle: {phi_a_sw: 0.019657867412912568, dphi_a_sw: 0.18736398898990805, bias: 0.029091448107615877}
      hip_adduction: {phi_a_st: 0.030463262307538857, dphi_a_st: 0.040869539373164225, phi_roll: 0.06041034872591749, phi_yaw: -0.06696511721413506, phi_add: 0.16174528695548676, dphi_roll: 0.37060463390807824, dphi_yaw: 0.07570554880667059, dphi_add: -0.03876578625507958, bias: 0.16490702197427606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405636505323619, inter_leg: 1.0841169025348654, stance_knee: 0.9842534076626622, swing_knee: 1.0890091455332793, stance_ankle: 1.003825980287106, swing_ankle: 0.9381487743945552, hip_adduction: 1.0379668005411575}
    pd_gains:
      upper_body: {kp: 36.713558967259104, kd: 1.1213076993017965}
      inter_leg: {kp: 28.159902093844153, kd: 0.2597544027043593}
      stance_knee: {kp: 39.62503601878024, kd: 1.1118470368783997}
      swing_knee: {kp: 2.590324353744336, kd: 0.05252062524005065}
      stance_ankle: {kp: 34.33812344219842, kd: 0.4263258644369966}
      swing_ankle: {kp: 6.661138626049986, kd: 0.3974630604301844}
      hip_adduction: {kp: 15.601186684874955, kd: 1.1524421663411202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10023170295467619, phi_a_st: 0.03154021447147376, dphi_b: -0.19250080588194013, dphi_k_st: 0.1553276157425384, dphi_k_sw: 0.0729730276703947, dphi_a_st: 0.0245942185701111, bias: -0.26925890093149074}
      inter_leg: {phi_t_st: 0.19916248123475028, phi_il: -0.07426982738396724, phi_k_st: 0.058714509902403934, phi_k_sw: -0.11589375891670761, phi_a_st: 0.14796251062137578, dphi_il: -0.42968262825083764, bias: 0.7863955733621197}
      stance_knee: {phi_k_st: -0.04264402800642405, dphi_k_st: -0.036771106752215676, bias: 0.054771876835220355}
      swing_knee: {phi_k_sw: 0.17804407696402846, dphi_k_sw: 0.024892547510788225, bias: -0.24497883129564274}
      stance_ankle: {phi_b: 0.07132210638151251, phi_k_st: -0.005066683635403791, phi_a_st: 0.16122173979535434, phi_a_sw: 0.16617945594440353, dphi_t_st: 0.07717561563817099, dphi_il: 0.10560521616613455, dphi_k_st: -0.11047540605842623, dphi_a_st: 0.02077482583774019, dphi_a_sw: 0.033794316040231524, bias: -0.4145340102727491}
      swing_ankle: {phi_a_sw: 0.06925452744620185, dphi_a_sw: 0.1800514247750997, bias: 0.03129824579904827}
      hip_adduction: {phi_a_st: 0.03529573784503603, dphi_a_st: 0.05239388937321684, phi_roll: 0.056536251856544664, phi_yaw: -0.07713205892274226, phi_add: 0.16692030569392344, dphi_roll: 0.40162541024306453, dphi_yaw: 0.05463855392971348, dphi_add: 0.0023326402141652484, bias: 0.1647225455469778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324388676655057, inter_leg: 1.0677292375625276, stance_knee: 1.0170696348248445, swing_knee: 1.0923284221958134, stance_ankle: 0.969962562781729, swing_ankle: 0.9617815058172451, hip_adduction: 1.037257199545204}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.128752039241175}
      inter_leg: {kp: 28.13230154678512, kd: 0.24838562107644946}
      stance_knee: {kp: 39.62153426656047, kd: 1.1175431761338834}
      swing_knee: {kp: 2.6265536403695116, kd: 0.0745097301039316}
      stance_ankle: {kp: 34.32235011795145, kd: 0.40514103711594085}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40365330441145103}
      hip_adduction: {kp: 15.664312880158077, kd: 1.1539715488085691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.051540681387315296, dphi_b: -0.1930919190428536, dphi_k_st: 0.16182921214175972, dphi_k_sw: 0.06493461572062367, dphi_a_st: 0.02799435555437487, bias: -0.29946315994444644}
      inter_leg: {phi_t_st: 0.19264377431773883, phi_il: -0.07342457728301452, phi_k_st: 0.06679289828096151, phi_k_sw: -0.12179687934979073, phi_a_st: 0.13840356233298332, dphi_il: -0.42925539803698926, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.033360492423083095, dphi_k_st: -0.004388370660141484, bias: 0.04177697907251308}
      swing_knee: {phi_k_sw: 0.14716267761650215, dphi_k_sw: 0.012442007936305595, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.09787123139251629, phi_k_st: -0.003932692786729191, phi_a_st: 0.15837560634889736, phi_a_sw: 0.14663201022512856, dphi_t_st: 0.06037341024009853, dphi_il: 0.09188837331377024, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.017468316871737583, bias: -0.3961578549090938}
      swing_ankle: {phi_a_sw: 0.08577532193832617, dphi_a_sw: 0.17889872586915387, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.04353050068568039, dphi_a_st: 0.01277126384872379, phi_roll: 0.05130128654412387, phi_yaw: -0.08593373450471073, phi_add: 0.14154564206787795, dphi_roll: 0.3549706743695902, dphi_yaw: 0.11558587426206735, dphi_add: -0.023440536444358416, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412699873880289, inter_leg: 1.0136781340116954, stance_knee: 1.0397351777701636, swing_knee: 1.0661635203621247, stance_ankle: 0.9990112887718167, swing_ankle: 0.9268305313966495, hip_adduction: 1.0104929045527125}
    pd_gains:
      upper_body: {kp: 36.72436181638775, kd: 1.1284372516849912}
      inter_leg: {kp: 28.13828725566198, kd: 0.254339619535633}
      stance_knee: {kp: 39.604923660272554, kd: 1.0708925703701122}
      swing_knee: {kp: 2.6279138556543287, kd: 0.06816345007527623}
      stance_ankle: {kp: 34.31868784184299, kd: 0.4233890513853641}
      swing_ankle: {kp: 6.627361960729959, kd: 0.39078086393770856}
      hip_adduction: {kp: 15.583738450596458, kd: 1.10649361558885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10211437465846168, phi_a_st: 0.05375369223756844, dphi_b: -0.14833173212184694, dphi_k_st: 0.16345313478036066, dphi_k_sw: 0.05780897026343657, dphi_a_st: 0.050658034445144925, bias: -0.2963690727283985}
      inter_leg: {phi_t_st: 0.20118225905078294, phi_il: -0.0689439695073972, phi_k_st: 0.03240119599192712, phi_k_sw: -0.09516036912587605, phi_a_st: 0.14182912234424633, dphi_il: -0.4244074551120249, bias: 0.8046839103625998}
      stance_knee: {phi_k_st: -0.0416702046563868, dphi_k_st: 0.043594664859345024, bias: 0.045629924358889684}
      swing_knee: {phi_k_sw: 0.13599637046414156, dphi_k_sw: -0.01829996495856731, bias: -0.17433931589013002}
      stance_ankle: {phi_b: 0.07236527599629189, phi_k_st: -0.020721061357553954, phi_a_st: 0.1496010509981297, phi_a_sw: 0.14993728959241118, dphi_t_st: 0.06726591920757079, dphi_il: 0.10455083708376302, dphi_k_st: -0.10873718486219441, dphi_a_st: 0.03486483238758098, dphi_a_sw: 0.022156508971762832, bias: -0.42520850158867307}
      swing_ankle: {phi_a_sw: 0.019543281161883388, dphi_a_sw: 0.16893769816343668, bias: 0.04306150136464338}
      hip_adduction: {phi_a_st: 0.08111994882333577, dphi_a_st: 0.06350140493820972, phi_roll: 0.042750191038552904, phi_yaw: -0.07652363353680093, phi_add: 0.15362026942108442, dphi_roll: 0.3547182577082873, dphi_yaw: 0.07668008706044484, dphi_add: -0.00021705125411969665, bias: 0.16722989175320166}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9750673533461759, inter_leg: 1.0688281948161422, stance_knee: 1.041820972376879, swing_knee: 1.0578572237321258, stance_ankle: 0.9863714201774153, swing_ankle: 0.9151949602434926, hip_adduction: 1.0231253627150447}
    pd_gains:
      upper_body: {kp: 36.73537220117594, kd: 1.1201226881635462}
      inter_leg: {kp: 28.110781891715632, kd: 0.24267506763074653}
      stance_knee: {kp: 39.63461059894811, kd: 1.1046176808119987}
      swing_knee: {kp: 2.586633843558605, kd: 0.05425152198422843}
      stance_ankle: {kp: 34.33670916251329, kd: 0.42266060311347736}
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
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.06576858792621337, dphi_b: -0.16708115329246537, dphi_k_st: 0.15982450120483574, dphi_k_sw: 0.07931741961815672, dphi_a_st: 0.011431720625513602, bias: -0.2869700135025878}
      inter_leg: {phi_t_st: 0.18768272788943252, phi_il: -0.08572767486972478, phi_k_st: 0.06114010802757035, phi_k_sw: -0.12443248716495409, phi_a_st: 0.1477467257806574, dphi_il: -0.43437322193196226, bias: 0.7844010893182102}
      stance_knee: {phi_k_st: -0.05008814208025054, dphi_k_st: -0.021667601163578066, bias: 0.035922499535100925}
      swing_knee: {phi_k_sw: 0.15365629510144724, dphi_k_sw: 0.03746859107263879, bias: -0.18579997332361048}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: 0.0015941191821940114, phi_a_st: 0.1391849329052621, phi_a_sw: 0.12187540382168667, dphi_t_st: 0.06667560639615788, dphi_il: 0.11116562637287324, dphi_k_st: -0.09043382040788368, dphi_a_st: 0.015520399489607366, dphi_a_sw: 0.019598765744977348, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.020184992226561338, dphi_a_sw: 0.15788103597005326, bias: 0.016351387100566897}
      hip_adduction: {phi_a_st: 0.027400194269423698, dphi_a_st: 0.045985575627674795, phi_roll: 0.05097670278315069, phi_yaw: -0.08662017941587855, phi_add: 0.15911967961334866, dphi_roll: 0.3869954984967475, dphi_yaw: 0.08998928184994391, dphi_add: -0.00996381978466555, bias: 0.1702677199757228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.078256407194229, stance_knee: 1.0124233996289722, swing_knee: 1.0545933940505288, stance_ankle: 0.9648594516159328, swing_ankle: 0.8801641962687947, hip_adduction: 1.0390893850777079}
    pd_gains:
      upper_body: {kp: 36.72524279957382, kd: 1.1269452933816566}
      inter_leg: {kp: 28.1343749137921, kd: 0.27546615022268894}
      stance_knee: {kp: 39.63088205628181, kd: 1.0964472960499172}
      swing_knee: {kp: 2.5469595791765105, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.33891373648234, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.6127261619236695, kd: 0.3963096489751177}
      hip_adduction: {kp: 15.577999100735964, kd: 1.1644968845430672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1302512465444616, phi_a_st: 0.05903567992198075, dphi_b: -0.1524217565728681, dphi_k_st: 0.15772167813098636, dphi_k_sw: 0.06587550267547027, dphi_a_st: 0.028460801464881693, bias: -0.2928325093571509}
      inter_leg: {phi_t_st: 0.18622162001313697, phi_il: -0.08638392671005027, phi_k_st: 0.033256968517519477, phi_k_sw: -0.1128876320883939, phi_a_st: 0.13358422415060237, dphi_il: -0.42769636759204627, bias: 0.8003342078405961}
      stance_knee: {phi_k_st: -0.052479559287159847, dphi_k_st: 0.03348401428199353, bias: 0.046338743510285246}
      swing_knee: {phi_k_sw: 0.12227980933197295, dphi_k_sw: 0.018689215591496666, bias: -0.17914194957949323}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: 0.0007218440976680777, phi_a_st: 0.14484844874116926, phi_a_sw: 0.1472020773445555, dphi_t_st: 0.05870313675376375, dphi_il: 0.09296975297340064, dphi_k_st: -0.10845273581616101, dphi_a_st: 0.02796001938741564, dphi_a_sw: 0.024692149207464948, bias: -0.40786374901613703}
      swing_ankle: {phi_a_sw: 0.019132161438611205, dphi_a_sw: 0.1512169156651026, bias: 0.03300316901639562}
      hip_adduction: {phi_a_st: 0.025271669458152866, dphi_a_st: 0.06029988862511854, phi_roll: 0.04165054287365173, phi_yaw: -0.07660101230016061, phi_add: 0.16044414923157585, dphi_roll: 0.3651696208824088, dphi_yaw: 0.0716993270833577, dphi_add: -0.02054121795943674, bias: 0.15739902503041503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9589423947569561, inter_leg: 1.0698498923932152, stance_knee: 1.0119280343678618, swing_knee: 1.0508531121656115, stance_ankle: 0.9785025738132548, swing_ankle: 0.9289760358438872, hip_adduction: 1.0433391519257542}
    pd_gains:
      upper_body: {kp: 36.73754877692766, kd: 1.1199628636804682}
      inter_leg: {kp: 28.16098620580949, kd: 0.23129043193074209}
      stance_knee: {kp: 39.6152202314924, kd: 1.078571071926721}
      swing_knee: {kp: 2.5643479722533757, kd: 0.054577735867216655}
      stance_ankle: {kp: 34.32374933496615, kd: 0.4345391747350701}
      swing_ankle: {kp: 6.63268675705897, kd: 0.3588154537059318}
      hip_adduction: {kp: 15.606980272525895, kd: 1.1384951895580961}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12580669089695842, phi_a_st: 0.04784799654357142, dphi_b: -0.16024224552491775, dphi_k_st: 0.1415784219198972, dphi_k_sw: 0.09106161883463525, dphi_a_st: 0.051403230424567244, bias: -0.2532320987818482}
      inter_leg: {phi_t_st: 0.18204231628168094, phi_il: -0.0874973993262001, phi_k_st: 0.03585862317286263, phi_k_sw: -0.12192523706096182, phi_a_st: 0.14815806304941714, dphi_il: -0.42280535174816486, bias: 0.7909983685160973}
      stance_knee: {phi_k_st: -0.05893040741487789, dphi_k_st: -0.03836862521005731, bias: 0.05367440054858012}
      swing_knee: {phi_k_sw: 0.14300757447112697, dphi_k_sw: 0.01950687563631742, bias: -0.20085274859605895}
      stance_ankle: {phi_b: 0.09775732058913764, phi_k_st: -0.018731611035274057, phi_a_st: 0.14732964133189255, phi_a_sw: 0.13054098997058214, dphi_t_st: 0.054202647009997384, dphi_il: 0.07711637604217894, dphi_k_st: -0.09582944817970174, dphi_a_st: 0.021307339396835087, dphi_a_sw: 0.013361918365670335, bias: -0.39731866369739777}
      swing_ankle: {phi_a_sw: 0.06305081048937047, dphi_a_sw: 0.13601365462544038, bias: 0.009727802738101586}
      hip_adduction: {phi_a_st: 0.110355373054054, dphi_a_st: 0.08792980495623226, phi_roll: 0.03941257225054697, phi_yaw: -0.06265170587313759, phi_add: 0.17179061068405274, dphi_roll: 0.3874675265043007, dphi_yaw: 0.07227537770522409, dphi_add: -0.024209051949292716, bias: 0.1785795898844035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930034304137086, inter_leg: 1.067952418612294, stance_knee: 0.9860539415257334, swing_knee: 1.0542415089855857, stance_ankle: 1.007345386180852, swing_ankle: 0.9328724961880579, hip_adduction: 1.0200909032949155}
    pd_gains:
      upper_body: {kp: 36.75332515320863, kd: 1.0801127706733917}
      inter_leg: {kp: 28.162157007363735, kd: 0.2554692102998872}
      stance_knee: {kp: 39.65586550651112, kd: 1.1141968325681606}
      swing_knee: {kp: 2.5973028188874463, kd: 0.04815281049766388}
      stance_ankle: {kp: 34.326801233479074, kd: 0.45884908235351035}
      swing_ankle: {kp: 6.65702725922201, kd: 0.3893721454507088}
      hip_adduction: {kp: 15.60515222021484, kd: 1.1120020980020593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11891814697222458, phi_a_st: 0.06824836238863853, dphi_b: -0.1825075682207133, dphi_k_st: 0.17290508760488812, dphi_k_sw: 0.0679681410058426, dphi_a_st: 0.04220022879717625, bias: -0.28154106862501754}
      inter_leg: {phi_t_st: 0.21195039082755582, phi_il: -0.09046604711439837, phi_k_st: 0.05824234804246395, phi_k_sw: -0.12949245401931805, phi_a_st: 0.15294571106910598, dphi_il: -0.43342493774442464, bias: 0.7822138852776451}
      stance_knee: {phi_k_st: -0.046576979273318685, dphi_k_st: -0.02234167443076119, bias: 0.050922109295978485}
      swing_knee: {phi_k_sw: 0.1230268257385194, dphi_k_sw: 0.017479761969524027, bias: -0.17240250717058428}
      stance_ankle: {phi_b: 0.07585992897047789, phi_k_st: -0.003911834205753041, phi_a_st: 0.16001161026341282, phi_a_sw: 0.164896353986394, dphi_t_st: 0.048487053659069745, dphi_il: 0.09500191397495465, dphi_k_st: -0.12029340585493127, dphi_a_st: 0.024576223151763468, dphi_a_sw: 0.03581925898684796, bias: -0.4195035422061586}
      swing_ankle: {phi_a_sw: 0.02821450930810379, dphi_a_sw: 0.17872881234940746, bias: 0.019345463877358134}
      hip_adduction: {phi_a_st: 0.06917687666048507, dphi_a_st: 0.04980311682200375, phi_roll: 0.09086173590521485, phi_yaw: -0.08787349292930861, phi_add: 0.16443788685727728, dphi_roll: 0.3578515910327486, dphi_yaw: 0.08256939635873078, dphi_add: -0.031384132003176635, bias: 0.17268835289203727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347800807343588, inter_leg: 1.0680027753041896, stance_knee: 1.010313504511915, swing_knee: 1.0545341277158364, stance_ankle: 0.9735819838464661, swing_ankle: 0.8700995789950701, hip_adduction: 1.034430377969375}
    pd_gains:
      upper_body: {kp: 36.7332733715744, kd: 1.1248024360117943}
      inter_leg: {kp: 28.171075415416855, kd: 0.2566859504230913}
      stance_knee: {kp: 39.62012924672179, kd: 1.0985953436665021}
      swing_knee: {kp: 2.56125941382476, kd: 0.0658844040888298}
      stance_ankle: {kp: 34.34578945333297, kd: 0.40936991410171786}
      swing_ankle: {kp: 6.676938907528366, kd: 0.35207405738001907}
      hip_adduction: {kp: 15.648949161242559, kd: 1.1574254174331995}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10333950239712841, phi_a_st: 0.047259190210819924, dphi_b: -0.1693765457201412, dphi_k_st: 0.16302681994724966, dphi_k_sw: 0.08623266551536621, dphi_a_st: 0.034150466522436196, bias: -0.2928673822898879}
      inter_leg: {phi_t_st: 0.19584851804305523, phi_il: -0.07738295530699964, phi_k_st: 0.03879537240483006, phi_k_sw: -0.11557191942190681, phi_a_st: 0.11786146920188922, dphi_il: -0.3917175304468049, bias: 0.7932765630223054}
      stance_knee: {phi_k_st: -0.05415332450348605, dphi_k_st: 0.03532324604470517, bias: 0.06749439275974604}
      swing_knee: {phi_k_sw: 0.1322096873716252, dphi_k_sw: 0.02254068219667315, bias: -0.19379690209842718}
      stance_ankle: {phi_b: 0.096446714668829, phi_k_st: 0.003965014235651753, phi_a_st: 0.1467632297690273, phi_a_sw: 0.15070600315433227, dphi_t_st: 0.07127065686604657, dphi_il: 0.10969204593224428, dphi_k_st: -0.08980343855124884, dphi_a_st: 0.020926241855483526, dphi_a_sw: 0.010370362182071616, bias: -0.4144396626313769}
      swing_ankle: {phi_a_sw: 0.006742047605659917, dphi_a_sw: 0.14964385932563265, bias: 0.03513163299512708}
      hip_adduction: {phi_a_st: 0.050281822552364575, dphi_a_st: 0.034363086881590316, phi_roll: 0.0479199822192322, phi_yaw: -0.06551045659021082, phi_add: 0.17045046350284104, dphi_roll: 0.3606518491933847, dphi_yaw: 0.08442259841358743, dphi_add: -0.011289632934854776, bias: 0.18082972467983593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307994161998069, inter_leg: 1.0659838379615818, stance_knee: 1.0183139911699621, swing_knee: 1.0498916661002697, stance_ankle: 0.970565221032104, swing_ankle: 0.962221694459592, hip_adduction: 1.0403611828578323}
    pd_gains:
      upper_body: {kp: 36.735944325181165, kd: 1.12898786740485}
      inter_leg: {kp: 28.125193737752628, kd: 0.2377479331300934}
      stance_knee: {kp: 39.61607309249792, kd: 1.0789633469792332}
      swing_knee: {kp: 2.5792433782322854, kd: 0.03671374861212712}
      stance_ankle: {kp: 34.33415337325845, kd: 0.43287717483215854}
      swing_ankle: {kp: 6.6314122091446785, kd: 0.4035567337803817}
      hip_adduction: {kp: 15.661099003865544, kd: 1.1543245278732701}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11838274887313312, phi_a_st: 0.05053230148455165, dphi_b: -0.1965889439919836, dphi_k_st: 0.16287601387482312, dphi_k_sw: 0.0909806350495793, dphi_a_st: 0.03317602588781192, bias: -0.28824577409579755}
      inter_leg: {phi_t_st: 0.19326770892267964, phi_il: -0.07960824332681093, phi_k_st: 0.056127512519847905, phi_k_sw: -0.10907932673465166, phi_a_st: 0.13423950899225962, dphi_il: -0.4245533270139527, bias: 0.8175348196206866}
      stance_knee: {phi_k_st: -0.04061744277142748, dphi_k_st: 0.0024680819902944, bias: 0.04273400901736977}
      swing_knee: {phi_k_sw: 0.1482387464987154, dphi_k_sw: 0.0012657651198027253, bias: -0.24026946208399375}
      stance_ankle: {phi_b: 0.09495166105058074, phi_k_st: 0.0023356975348955283, phi_a_st: 0.1603490983302076, phi_a_sw: 0.14749728659395367, dphi_t_st: 0.05884669794478873, dphi_il: 0.09228980435842563, dphi_k_st: -0.08311158179309602, dphi_a_st: 0.02961792353026442, dphi_a_sw: 0.03780550807674409, bias: -0.39965198026783433}
      swing_ankle: {phi_a_sw: 0.052664057182430855, dphi_a_sw: 0.14489674994743496, bias: 0.027067353306177766}
      hip_adduction: {phi_a_st: 0.039671339154417624, dphi_a_st: 0.046225939861909184, phi_roll: 0.05670774008575035, phi_yaw: -0.0809980744907686, phi_add: 0.1390275630018857, dphi_roll: 0.36031359312366573, dphi_yaw: 0.11369869575307122, dphi_add: -0.008251296517338119, bias: 0.1504269896004303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9574473150069844, inter_leg: 1.0288804773586977, stance_knee: 1.045784117143913, swing_knee: 1.0619866851197604, stance_ankle: 0.9929957469042913, swing_ankle: 0.9418073470712082, hip_adduction: 1.0229417117882647}
    pd_gains:
      upper_body: {kp: 36.72826093833375, kd: 1.092302050725618}
      inter_leg: {kp: 28.150601728190644, kd: 0.2592330629254853}
      stance_knee: {kp: 39.63989459967873, kd: 1.0704594097402942}
      swing_knee: {kp: 2.560640253921559, kd: 0.06739963674425054}
      stance_ankle: {kp: 34.32412296439635, kd: 0.4321938497839893}
      swing_ankle: {kp: 6.619334196324107, kd: 0.3777677035385249}
      hip_adduction: {kp: 15.618664019594755, kd: 1.139450648370019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12292841773527274, phi_a_st: 0.059443960801649876, dphi_b: -0.1848848976441135, dphi_k_st: 0.17661826607775763, dphi_k_sw: 0.08241096150033722, dphi_a_st: -0.004019435530442532, bias: -0.29641548137065465}
      inter_leg: {phi_t_st: 0.18511200479907708, phi_il: -0.07042653449281205, phi_k_st: 0.03934692263531982, phi_k_sw: -0.13512559753251155, phi_a_st: 0.1406562452006439, dphi_il: -0.42192960766919513, bias: 0.7878752490518145}
      stance_knee: {phi_k_st: -0.037707530125799235, dphi_k_st: 0.03742014248878528, bias: 0.030267056202353183}
      swing_knee: {phi_k_sw: 0.14565173820264887, dphi_k_sw: 0.02428439485418671, bias: -0.23250111331742676}
      stance_ankle: {phi_b: 0.06801777115367182, phi_k_st: 0.003759306285511944, phi_a_st: 0.16618804967885575, phi_a_sw: 0.14268308533965238, dphi_t_st: 0.06719388516357493, dphi_il: 0.10417821262856948, dphi_k_st: -0.08978110986334556, dphi_a_st: 0.02133392077578987, dphi_a_sw: 0.009617551034675011, bias: -0.4244902497325452}
      swing_ankle: {phi_a_sw: 0.07486683049633315, dphi_a_sw: 0.13273595692068288, bias: 0.011586090695733924}
      hip_adduction: {phi_a_st: 0.039694350417195434, dphi_a_st: 0.011367025782698608, phi_roll: 0.08656959325401516, phi_yaw: -0.0713386982469344, phi_add: 0.17269151375285235, dphi_roll: 0.3808638802984364, dphi_yaw: 0.07294570897318046, dphi_add: -0.04111562880833807, bias: 0.14871205787369374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9522504616048038, inter_leg: 1.0808511251615047, stance_knee: 1.042933781708534, swing_knee: 1.0589160988900956, stance_ankle: 0.9983161965598869, swing_ankle: 0.9039009666734015, hip_adduction: 1.0172013269963973}
    pd_gains:
      upper_body: {kp: 36.76962033084643, kd: 1.1267762262865293}
      inter_leg: {kp: 28.117000681422308, kd: 0.24879713888249744}
      stance_knee: {kp: 39.629496450438545, kd: 1.074377347789331}
      swing_knee: {kp: 2.6096753667537884, kd: 0.06595544201677443}
      stance_ankle: {kp: 34.33501450993924, kd: 0.4235191537646243}
      swing_ankle: {kp: 6.620048940559198, kd: 0.39641133229364495}
      hip_adduction: {kp: 15.565924609902131, kd: 1.150811187452807}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12511342612459703, phi_a_st: 0.05660784860090815, dphi_b: -0.17025557385991882, dphi_k_st: 0.16145017032078535, dphi_k_sw: 0.07936922790026112, dphi_a_st: 0.028804721582169367, bias: -0.29804993199805013}
      inter_leg: {phi_t_st: 0.19076906393537582, phi_il: -0.08474567293494115, phi_k_st: 0.017775166320998476, phi_k_sw: -0.12165760041873207, phi_a_st: 0.14503778332549336, dphi_il: -0.43077190724648656, bias: 0.808800745517791}
      stance_knee: {phi_k_st: -0.04092622735772272, dphi_k_st: 0.029400875307542554, bias: 0.05347170157210206}
      swing_knee: {phi_k_sw: 0.11867346263292124, dphi_k_sw: 0.033156758339639776, bias: -0.18331954760905295}
      stance_ankle: {phi_b: 0.10805746090586484, phi_k_st: -0.022189503124056608, phi_a_st: 0.1491167207283415, phi_a_sw: 0.11895572605897427, dphi_t_st: 0.06369242490702826, dphi_il: 0.09943768046300527, dphi_k_st: -0.11342348181031195, dphi_a_st: 0.02068232524560342, dphi_a_sw: 0.022845999450559772, bias: -0.39799320524307075}
      swing_ankle: {phi_a_sw: 0.07847714496676017, dphi_a_sw: 0.16262322217491, bias: 0.04122635208677039}
      hip_adduction: {phi_a_st: 0.09696632090148413, dphi_a_st: 0.0765896417491095, phi_roll: 0.03862341607005394, phi_yaw: -0.07209538760842266, phi_add: 0.14308865714839597, dphi_roll: 0.4073769380061703, dphi_yaw: 0.063246472147698, dphi_add: -0.03448189506860248, bias: 0.16583549948492587}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413921893076355, inter_leg: 1.0770627213201938, stance_knee: 0.9977211189610741, swing_knee: 1.049703046699239, stance_ankle: 0.9753098026332202, swing_ankle: 0.918821256504884, hip_adduction: 1.0231486853406229}
    pd_gains:
      upper_body: {kp: 36.76814907685072, kd: 1.1264517390406878}
      inter_leg: {kp: 28.169707140697625, kd: 0.2536481664514478}
      stance_knee: {kp: 39.593305887262225, kd: 1.1133268083124213}
      swing_knee: {kp: 2.62205275029107, kd: 0.04173578442334713}
      stance_ankle: {kp: 34.32035024275382, kd: 0.4263417373353923}
      swing_ankle: {kp: 6.689320599859476, kd: 0.4106813445790097}
      hip_adduction: {kp: 15.630734998257745, kd: 1.1195173091134376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09071759928131902, phi_a_st: 0.0694411486693397, dphi_b: -0.16053687989223428, dphi_k_st: 0.16921767774364865, dphi_k_sw: 0.07631621489165522, dphi_a_st: 0.006866261045467751, bias: -0.24888107935900228}
      inter_leg: {phi_t_st: 0.20491377927726942, phi_il: -0.09205306476981918, phi_k_st: 0.06179354982186617, phi_k_sw: -0.1283582333374389, phi_a_st: 0.1277223280972528, dphi_il: -0.3849827396905305, bias: 0.8188181260650514}
      stance_knee: {phi_k_st: -0.03372376360498664, dphi_k_st: -0.02385277286695691, bias: 0.04886779778565853}
      swing_knee: {phi_k_sw: 0.11773397370445718, dphi_k_sw: 0.036007178705817135, bias: -0.24398179655116783}
      stance_ankle: {phi_b: 0.10096453738135949, phi_k_st: 0.010359185638325745, phi_a_st: 0.15440918745582338, phi_a_sw: 0.1476414232304512, dphi_t_st: 0.048469829255589916, dphi_il: 0.09690988437437104, dphi_k_st: -0.09803633224834395, dphi_a_st: 0.042651542438549815, dphi_a_sw: 0.015274298356699053, bias: -0.40391271094191866}
      swing_ankle: {phi_a_sw: 0.06302800520913741, dphi_a_sw: 0.17550158804256855, bias: 0.03558748884184866}
      hip_adduction: {phi_a_st: 0.025593240568923592, dphi_a_st: 0.05726091141341904, phi_roll: 0.06450924200114819, phi_yaw: -0.08399300928188337, phi_add: 0.16310747235023157, dphi_roll: 0.3969745920123653, dphi_yaw: 0.0792827817116857, dphi_add: -0.007777727671967156, bias: 0.16952339316042742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9782581440145494, inter_leg: 1.0744135382624753, stance_knee: 1.0427573675074726, swing_knee: 1.0546118362175545, stance_ankle: 0.9820950067949011, swing_ankle: 0.935695109404486, hip_adduction: 1.0197701570970126}
    pd_gains:
      upper_body: {kp: 36.77910393380914, kd: 1.091300043919304}
      inter_leg: {kp: 28.152335295076984, kd: 0.2554952735592139}
      stance_knee: {kp: 39.59870658468764, kd: 1.0809152212978674}
      swing_knee: {kp: 2.623084149766086, kd: 0.054802309450162914}
      stance_ankle: {kp: 34.30646662293056, kd: 0.42989076485871364}
      swing_ankle: {kp: 6.613659364585635, kd: 0.40383487769999876}
      hip_adduction: {kp: 15.592828353579458, kd: 1.1463168362400915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12054205275021383, phi_a_st: 0.06719241986010188, dphi_b: -0.18474612389685494, dphi_k_st: 0.16391021997807179, dphi_k_sw: 0.08850300987378452, dphi_a_st: 0.05867812808369898, bias: -0.26949534666559927}
      inter_leg: {phi_t_st: 0.2043426237621228, phi_il: -0.07290828202616303, phi_k_st: 0.030895264096592687, phi_k_sw: -0.11263330678796594, phi_a_st: 0.13492009154820467, dphi_il: -0.4232636578097406, bias: 0.7861221208344232}
      stance_knee: {phi_k_st: -0.03343866083011387, dphi_k_st: 0.02875145866842528, bias: 0.021378302434702595}
      swing_knee: {phi_k_sw: 0.12635779619407847, dphi_k_sw: 0.03863010380316313, bias: -0.20292233651419098}
      stance_ankle: {phi_b: 0.09060710367480614, phi_k_st: -0.011159251624229656, phi_a_st: 0.150094884003484, phi_a_sw: 0.1605799368084379, dphi_t_st: 0.05037363439325039, dphi_il: 0.09473636762336865, dphi_k_st: -0.1029451707405679, dphi_a_st: 0.03220509698222265, dphi_a_sw: 0.014022340786290648, bias: -0.39464917997302074}
      swing_ankle: {phi_a_sw: 0.07259840573102386, dphi_a_sw: 0.13612545220205374, bias: 0.010465224606510028}
      hip_adduction: {phi_a_st: 0.02283526408006256, dphi_a_st: 0.08143330312088605, phi_roll: 0.053600159262437344, phi_yaw: -0.06763473466292844, phi_add: 0.16633804240152372, dphi_roll: 0.38545070626685635, dphi_yaw: 0.042787293124001785, dphi_add: -0.029915827673873074, bias: 0.16131896482940383}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9363794323839482, inter_leg: 1.0522108745280838, stance_knee: 1.0410706284435378, swing_knee: 1.0923284221958134, stance_ankle: 0.9720458555270604, swing_ankle: 0.885965052407537, hip_adduction: 1.037257199545204}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.1210661643962343}
      inter_leg: {kp: 28.159194774172995, kd: 0.24838562107644946}
      stance_knee: {kp: 39.62153426656047, kd: 1.1175431761338834}
      swing_knee: {kp: 2.6265536403695116, kd: 0.0745097301039316}
      stance_ankle: {kp: 34.32235011795145, kd: 0.40514103711594085}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40365330441145103}
      hip_adduction: {kp: 15.603520335632252, kd: 1.0864499687032556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.06667916601775487, dphi_b: -0.14924050848599968, dphi_k_st: 0.14067094813117412, dphi_k_sw: 0.06493461572062367, dphi_a_st: -0.008453979130129253, bias: -0.29946315994444644}
      inter_leg: {phi_t_st: 0.1990195469170777, phi_il: -0.07342457728301452, phi_k_st: 0.06679289828096151, phi_k_sw: -0.12179687934979073, phi_a_st: 0.15189530787140879, dphi_il: -0.42925539803698926, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.033360492423083095, dphi_k_st: -0.0292744039072461, bias: 0.04891073542510009}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.06106500847282936, bias: -0.23629338247435058}
      stance_ankle: {phi_b: 0.09787123139251629, phi_k_st: -0.003932692786729191, phi_a_st: 0.14870194271907353, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.06037341024009853, dphi_il: 0.10598361568723885, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.017468316871737583, bias: -0.40538260663426107}
      swing_ankle: {phi_a_sw: 0.08577532193832617, dphi_a_sw: 0.17889872586915387, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.04353050068568039, dphi_a_st: 0.01277126384872379, phi_roll: 0.05130128654412387, phi_yaw: -0.06220335854408131, phi_add: 0.17673732398844882, dphi_roll: 0.41387487216693314, dphi_yaw: 0.07001582360817159, dphi_add: -0.023440536444358416, bias: 0.16044079830485466}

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
    learning_rates: {upper_body: 0.951711503867516, inter_leg: 1.0310116431373881, stance_knee: 1.022859258047915, swing_knee: 1.0399970713140494, stance_ankle: 0.9805500982060198, swing_ankle: 0.90358769310451, hip_adduction: 1.0548343845243373}
    pd_gains:
      upper_body: {kp: 36.7440331347333, kd: 1.090541580682934}
      inter_leg: {kp: 28.150557573636846, kd: 0.23247877414364945}
      stance_knee: {kp: 39.64596230928011, kd: 1.0873768971883226}
      swing_knee: {kp: 2.6263205836191243, kd: 0.06757483905522982}
      stance_ankle: {kp: 34.34376452474834, kd: 0.4256226341231639}
      swing_ankle: {kp: 6.60611722803685, kd: 0.39100054383330357}
      hip_adduction: {kp: 15.622769369317393, kd: 1.1104915003460696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1159810846661518, phi_a_st: 0.07097326567445493, dphi_b: -0.18629681533148365, dphi_k_st: 0.1746533741452374, dphi_k_sw: 0.06539359499094936, dphi_a_st: 0.003054318232868623, bias: -0.2901454758066174}
      inter_leg: {phi_t_st: 0.18338987319903446, phi_il: -0.06524283057310673, phi_k_st: 0.06298099478311002, phi_k_sw: -0.1478274785618208, phi_a_st: 0.09967985603271877, dphi_il: -0.44472601962054, bias: 0.7879319097158193}
      stance_knee: {phi_k_st: -0.0510654652541531, dphi_k_st: 0.00618888899787221, bias: 0.05009263355546478}
      swing_knee: {phi_k_sw: 0.11987550803138225, dphi_k_sw: 0.032987353059704926, bias: -0.2292621275071527}
      stance_ankle: {phi_b: 0.06882989353968226, phi_k_st: 0.0008099145626039531, phi_a_st: 0.16072670544085138, phi_a_sw: 0.14277074896018546, dphi_t_st: 0.06318423098379136, dphi_il: 0.06971640897925145, dphi_k_st: -0.08673434958204106, dphi_a_st: 0.033689010244617894, dphi_a_sw: 0.04365761135430844, bias: -0.4156837889296726}
      swing_ankle: {phi_a_sw: 0.024623037124520762, dphi_a_sw: 0.1503959824801383, bias: 0.03008065330731043}
      hip_adduction: {phi_a_st: 0.052868657974696406, dphi_a_st: 0.0043643360915445835, phi_roll: 0.08789525120282218, phi_yaw: -0.0758643610242135, phi_add: 0.182619690975341, dphi_roll: 0.32516877916299364, dphi_yaw: 0.06546856560323558, dphi_add: -0.007380861946568794, bias: 0.1476364684296847}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931747234694115, inter_leg: 1.058398469156666, stance_knee: 1.0359562485867322, swing_knee: 1.062254738007524, stance_ankle: 0.9864873168791666, swing_ankle: 0.9370921300640435, hip_adduction: 1.017816621406229}
    pd_gains:
      upper_body: {kp: 36.74630156020436, kd: 1.111379501189253}
      inter_leg: {kp: 28.155612949614827, kd: 0.24389057649954549}
      stance_knee: {kp: 39.620283765172005, kd: 1.0601877413141367}
      swing_knee: {kp: 2.583857484925515, kd: 0.045406646920278015}
      stance_ankle: {kp: 34.321951690553, kd: 0.4243832470162932}
      swing_ankle: {kp: 6.663418613249497, kd: 0.3947831290710027}
      hip_adduction: {kp: 15.598223015648172, kd: 1.1223925040043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1259361581412294, phi_a_st: 0.06643626706163115, dphi_b: -0.2006776490234194, dphi_k_st: 0.1696219608479494, dphi_k_sw: 0.06761023665857299, dphi_a_st: 0.053395331086535415, bias: -0.28131831685941605}
      inter_leg: {phi_t_st: 0.20408938638973861, phi_il: -0.053598308412059696, phi_k_st: 0.030745682599546548, phi_k_sw: -0.09880740591763393, phi_a_st: 0.1325945516700771, dphi_il: -0.4141045843451462, bias: 0.8083837539469914}
      stance_knee: {phi_k_st: -0.05332496697498091, dphi_k_st: -0.020049667614665583, bias: 0.04703664410672668}
      swing_knee: {phi_k_sw: 0.12197418452017723, dphi_k_sw: 0.022718505281570687, bias: -0.177163069173784}
      stance_ankle: {phi_b: 0.07218347055581249, phi_k_st: -0.020597039652208844, phi_a_st: 0.14303110162191043, phi_a_sw: 0.17711555629066955, dphi_t_st: 0.0710575638333828, dphi_il: 0.1068820968246087, dphi_k_st: -0.12322355017444094, dphi_a_st: 0.013786971341096344, dphi_a_sw: 0.02980251026549021, bias: -0.41437308646417015}
      swing_ankle: {phi_a_sw: 0.042160357632137324, dphi_a_sw: 0.17407401094665828, bias: 0.02859913561354359}
      hip_adduction: {phi_a_st: 0.07541925925395208, dphi_a_st: 0.04689421627884122, phi_roll: 0.06610668426993856, phi_yaw: -0.08135447408815684, phi_add: 0.15022775822435547, dphi_roll: 0.3672364377819281, dphi_yaw: 0.08605735183063264, dphi_add: -0.034055757060723224, bias: 0.17081963330701647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9805233433506891, inter_leg: 1.0535888380338754, stance_knee: 0.9924892474193178, swing_knee: 1.059988345230925, stance_ankle: 0.964626362043797, swing_ankle: 0.9226265786389786, hip_adduction: 1.0557127318239443}
    pd_gains:
      upper_body: {kp: 36.74530282098119, kd: 1.1302947701928905}
      inter_leg: {kp: 28.1691343892291, kd: 0.2738654019612854}
      stance_knee: {kp: 39.58904650098199, kd: 1.112498673890972}
      swing_knee: {kp: 2.567647996275598, kd: 0.06028622358111662}
      stance_ankle: {kp: 34.32321403956182, kd: 0.43542114445039537}
      swing_ankle: {kp: 6.663023275204903, kd: 0.4051469956681642}
      hip_adduction: {kp: 15.636560201379394, kd: 1.1633131296162138}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0932653678830544, phi_a_st: 0.06805570838820985, dphi_b: -0.2120245401223228, dphi_k_st: 0.14401753219032265, dphi_k_sw: 0.05562793300249537, dphi_a_st: 0.03275572159826644, bias: -0.2500811694500666}
      inter_leg: {phi_t_st: 0.19908768537664007, phi_il: -0.08449858260270013, phi_k_st: 0.05470283174904326, phi_k_sw: -0.09567182243948981, phi_a_st: 0.1161515682948362, dphi_il: -0.38399621525804895, bias: 0.7886785923479143}
      stance_knee: {phi_k_st: -0.03242380189474492, dphi_k_st: -0.034947018337624494, bias: 0.04765485351749391}
      swing_knee: {phi_k_sw: 0.1379126312921189, dphi_k_sw: 0.015471150695800092, bias: -0.23839003894512484}
      stance_ankle: {phi_b: 0.0796553375898245, phi_k_st: 0.0043500243201627245, phi_a_st: 0.1567711095917512, phi_a_sw: 0.15704854152954859, dphi_t_st: 0.04998196465956153, dphi_il: 0.08684644670113063, dphi_k_st: -0.107386768146853, dphi_a_st: 0.027780567218836476, dphi_a_sw: 0.01900324207009693, bias: -0.4177532584064732}
      swing_ankle: {phi_a_sw: 0.0668692443194415, dphi_a_sw: 0.19575590420564806, bias: 0.027464169296718514}
      hip_adduction: {phi_a_st: 0.055191199335292644, dphi_a_st: 0.06336205007297607, phi_roll: 0.05758490302802817, phi_yaw: -0.090617265492896, phi_add: 0.16812585771444763, dphi_roll: 0.4048643235264619, dphi_yaw: 0.08618888138166224, dphi_add: 0.0017810779329424436, bias: 0.1518660913791046}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324388676655057, inter_leg: 1.0677292375625276, stance_knee: 1.0170696348248445, swing_knee: 1.050518250982891, stance_ankle: 0.969962562781729, swing_ankle: 0.9338104809174332, hip_adduction: 1.0262027961030642}
    pd_gains:
      upper_body: {kp: 36.76498614264436, kd: 1.0791178652064983}
      inter_leg: {kp: 28.13230154678512, kd: 0.2486976184262309}
      stance_knee: {kp: 39.62777909065745, kd: 1.084018865183334}
      swing_knee: {kp: 2.5808667214749863, kd: 0.04599622091372312}
      stance_ankle: {kp: 34.325099567779304, kd: 0.428630599702138}
      swing_ankle: {kp: 6.692125940929835, kd: 0.3954410314379253}
      hip_adduction: {kp: 15.66557696604489, kd: 1.1539715488085691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11740815072219066, phi_a_st: 0.051540681387315296, dphi_b: -0.1930919190428536, dphi_k_st: 0.16182921214175972, dphi_k_sw: 0.0663044515827, dphi_a_st: 0.007224004604361983, bias: -0.2535372936747805}
      inter_leg: {phi_t_st: 0.20481430168189202, phi_il: -0.08236133717979205, phi_k_st: 0.060461741244893105, phi_k_sw: -0.11818808276750166, phi_a_st: 0.15052067397328478, dphi_il: -0.4363585841527231, bias: 0.8263596873422617}
      stance_knee: {phi_k_st: -0.031192859394322286, dphi_k_st: -0.004388370660141484, bias: 0.048637659176587855}
      swing_knee: {phi_k_sw: 0.14716267761650215, dphi_k_sw: 0.012442007936305595, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.10071789743982064, phi_k_st: 0.0016370038045726495, phi_a_st: 0.15837560634889736, phi_a_sw: 0.14680840274998533, dphi_t_st: 0.05327593545622342, dphi_il: 0.09580486244404324, dphi_k_st: -0.07189538752853712, dphi_a_st: 0.04864661545068882, dphi_a_sw: 0.016266964906170148, bias: -0.3961578549090938}
      swing_ankle: {phi_a_sw: 0.061062700907849696, dphi_a_sw: 0.18251981161960867, bias: 0.038345405150964185}
      hip_adduction: {phi_a_st: 0.025573477710515515, dphi_a_st: 0.046310531367385395, phi_roll: 0.05475693477800536, phi_yaw: -0.08012306049288347, phi_add: 0.18538334457555988, dphi_roll: 0.38990458130377836, dphi_yaw: 0.11558587426206735, dphi_add: -0.012696110847407866, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393092639253171, inter_leg: 1.0195831398529958, stance_knee: 0.9885214445794105, swing_knee: 1.061412750015872, stance_ankle: 0.9672329404372645, swing_ankle: 0.936040924058156, hip_adduction: 1.0268525638376063}
    pd_gains:
      upper_body: {kp: 36.72904965638652, kd: 1.088342814159633}
      inter_leg: {kp: 28.154802614500475, kd: 0.2510721401225045}
      stance_knee: {kp: 39.59768592560964, kd: 1.0927409392345238}
      swing_knee: {kp: 2.6403852168438933, kd: 0.03857387002534178}
      stance_ankle: {kp: 34.30921057781452, kd: 0.42294425637027294}
      swing_ankle: {kp: 6.630671701852595, kd: 0.4074098045921819}
      hip_adduction: {kp: 15.586291309998014, kd: 1.1133980284797051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10037165329185341, phi_a_st: 0.07470259440803032, dphi_b: -0.19109114896684085, dphi_k_st: 0.16002518624501633, dphi_k_sw: 0.06241939644658365, dphi_a_st: 0.041616433865755906, bias: -0.2771814908993155}
      inter_leg: {phi_t_st: 0.18975427333004571, phi_il: -0.08340128901499455, phi_k_st: 0.03347366891886775, phi_k_sw: -0.14704928321545396, phi_a_st: 0.13843803676991376, dphi_il: -0.43407686455113065, bias: 0.7904843349985514}
      stance_knee: {phi_k_st: -0.0370905673811064, dphi_k_st: -0.025630457034994808, bias: 0.03861290713027583}
      swing_knee: {phi_k_sw: 0.14092173123759028, dphi_k_sw: -0.007066735961508188, bias: -0.18392604479290622}
      stance_ankle: {phi_b: 0.07848761701327688, phi_k_st: -0.00687475446297732, phi_a_st: 0.15196987934712844, phi_a_sw: 0.1606021461272868, dphi_t_st: 0.06545741026076586, dphi_il: 0.10131599629941096, dphi_k_st: -0.07781486994867585, dphi_a_st: 0.03089218183513313, dphi_a_sw: 0.01196829608455611, bias: -0.41864030355067455}
      swing_ankle: {phi_a_sw: 0.07356315923974585, dphi_a_sw: 0.13637291535140236, bias: 0.044831293023012954}
      hip_adduction: {phi_a_st: 0.07987537992857063, dphi_a_st: 0.041263559966289956, phi_roll: 0.05380511953455394, phi_yaw: -0.07448395126820145, phi_add: 0.17474235698742255, dphi_roll: 0.38535864393787445, dphi_yaw: 0.07105191611865325, dphi_add: -0.039868482493780825, bias: 0.15827618431128296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371937974886994, inter_leg: 1.0539334418496586, stance_knee: 1.0170783898748654, swing_knee: 1.0931311061322302, stance_ankle: 1.0110567263161223, swing_ankle: 0.9426553418053608, hip_adduction: 1.026829995231001}
    pd_gains:
      upper_body: {kp: 36.78079527102601, kd: 1.1227954652609045}
      inter_leg: {kp: 28.156426441273048, kd: 0.24428365327633808}
      stance_knee: {kp: 39.62943681913205, kd: 1.0823203307600555}
      swing_knee: {kp: 2.6258022059893236, kd: 0.0762769103405177}
      stance_ankle: {kp: 34.327493715316095, kd: 0.4192007232548775}
      swing_ankle: {kp: 6.617306330551782, kd: 0.35064483715809525}
      hip_adduction: {kp: 15.646423935724778, kd: 1.1648629346592143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13032681849486016, phi_a_st: 0.04887293305156503, dphi_b: -0.16757710388910224, dphi_k_st: 0.14555824929070127, dphi_k_sw: 0.07576658886567668, dphi_a_st: 0.033772502939682814, bias: -0.2998283765425065}
      inter_leg: {phi_t_st: 0.19310383469149814, phi_il: -0.07182841275573908, phi_k_st: 0.06140972396335313, phi_k_sw: -0.1252865141058228, phi_a_st: 0.15054181948638523, dphi_il: -0.4232075054956978, bias: 0.7894683235130608}
      stance_knee: {phi_k_st: -0.05026805022215482, dphi_k_st: -0.04145610721579381, bias: 0.05042824755649172}
      swing_knee: {phi_k_sw: 0.17173868277750254, dphi_k_sw: 0.00925635150295407, bias: -0.24354496844537807}
      stance_ankle: {phi_b: 0.10205539664720542, phi_k_st: 0.009190125526361552, phi_a_st: 0.1585261986688891, phi_a_sw: 0.1502671448368936, dphi_t_st: 0.06865182869910749, dphi_il: 0.08112849466743033, dphi_k_st: -0.08085731848153194, dphi_a_st: 0.024416687629029238, dphi_a_sw: 0.018648739648271812, bias: -0.39773464645718754}
      swing_ankle: {phi_a_sw: 0.08838711952559687, dphi_a_sw: 0.17574950952373894, bias: 0.028148261774465264}
      hip_adduction: {phi_a_st: 0.04431601514736532, dphi_a_st: 0.01388234049515855, phi_roll: 0.06503087131827562, phi_yaw: -0.08060391710138479, phi_add: 0.16550362043517514, dphi_roll: 0.4118608753948121, dphi_yaw: 0.07099658403087226, dphi_add: -0.023746332602268827, bias: 0.17446036266552836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9409205823868741, inter_leg: 1.0677292375625276, stance_knee: 1.0170696348248445, swing_knee: 1.048094415194256, stance_ankle: 0.9795340977794084, swing_ankle: 0.9151949602434926, hip_adduction: 1.0231253627150447}
    pd_gains:
      upper_body: {kp: 36.73537220117594, kd: 1.1201226881635462}
      inter_leg: {kp: 28.13230154678512, kd: 0.2486976184262309}
      stance_knee: {kp: 39.613908876391214, kd: 1.1046176808119987}
      swing_knee: {kp: 2.5808667214749863, kd: 0.04599622091372312}
      stance_ankle: {kp: 34.32748635661128, kd: 0.41476619450967206}
      swing_ankle: {kp: 6.687184349538863, kd: 0.4005884640365631}
      hip_adduction: {kp: 15.664312880158077, kd: 1.1617956844792932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09624407858200486, phi_a_st: 0.06576858792621337, dphi_b: -0.1930919190428536, dphi_k_st: 0.16182921214175972, dphi_k_sw: 0.07931741961815672, dphi_a_st: 0.02799435555437487, bias: -0.2843483074617705}
      inter_leg: {phi_t_st: 0.19264377431773883, phi_il: -0.08236133717979205, phi_k_st: 0.038337475227455814, phi_k_sw: -0.12191932175495965, phi_a_st: 0.13840356233298332, dphi_il: -0.39540992879042175, bias: 0.8092792825477069}
      stance_knee: {phi_k_st: -0.05008814208025054, dphi_k_st: -0.021667601163578066, bias: 0.04177697907251308}
      swing_knee: {phi_k_sw: 0.15365629510144724, dphi_k_sw: 0.012442007936305595, bias: -0.19699777414594924}
      stance_ankle: {phi_b: 0.09517714035336938, phi_k_st: -0.0038254229910600467, phi_a_st: 0.15837560634889736, phi_a_sw: 0.14663201022512856, dphi_t_st: 0.05976144996869619, dphi_il: 0.09188837331377024, dphi_k_st: -0.07189538752853712, dphi_a_st: 0.015520399489607366, dphi_a_sw: 0.03722014687058524, bias: -0.4117865069150245}
      swing_ankle: {phi_a_sw: 0.052300117625049915, dphi_a_sw: 0.15788103597005326, bias: 0.004130398567971607}
      hip_adduction: {phi_a_st: 0.04450123999118076, dphi_a_st: 0.0518298741486769, phi_roll: 0.044530493014145266, phi_yaw: -0.08662017941587855, phi_add: 0.14154564206787795, dphi_roll: 0.3549706743695902, dphi_yaw: 0.08998928184994391, dphi_add: -0.00996381978466555, bias: 0.16876374377209943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9556162234882304, inter_leg: 1.0599013668649506, stance_knee: 1.0345013300430426, swing_knee: 1.0546463304182634, stance_ankle: 0.9641923376130395, swing_ankle: 0.9211047238498471, hip_adduction: 1.015783533219619}
    pd_gains:
      upper_body: {kp: 36.76257666649621, kd: 1.0912350346676147}
      inter_leg: {kp: 28.117813993974938, kd: 0.2526162441813359}
      stance_knee: {kp: 39.61322106971084, kd: 1.073374542804954}
      swing_knee: {kp: 2.5536688307882005, kd: 0.06767905037255058}
      stance_ankle: {kp: 34.31883369820816, kd: 0.43634868808155175}
      swing_ankle: {kp: 6.622102709356586, kd: 0.40686131891070304}
      hip_adduction: {kp: 15.61074165714359, kd: 1.144498847304139}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12670709103457073, phi_a_st: 0.0651269394649486, dphi_b: -0.16343308186323946, dphi_k_st: 0.13283301150428303, dphi_k_sw: 0.07916090659869003, dphi_a_st: 0.04209080310511648, bias: -0.27149041852652805}
      inter_leg: {phi_t_st: 0.18477216096175944, phi_il: -0.07117693182440281, phi_k_st: 0.027019195169725563, phi_k_sw: -0.1314416200316676, phi_a_st: 0.14847802756169962, dphi_il: -0.4226730672575173, bias: 0.789266589673966}
      stance_knee: {phi_k_st: -0.0370667999086666, dphi_k_st: 0.015465237566241552, bias: 0.016609012669241086}
      swing_knee: {phi_k_sw: 0.15049732485010361, dphi_k_sw: 0.039795243893742546, bias: -0.18386788706760268}
      stance_ankle: {phi_b: 0.10669348001067565, phi_k_st: -0.011737011602831615, phi_a_st: 0.1382636445115509, phi_a_sw: 0.14080866501009073, dphi_t_st: 0.06496637001185096, dphi_il: 0.10993091035450575, dphi_k_st: -0.08625093913163966, dphi_a_st: 0.02148038430146653, dphi_a_sw: 0.009247352669768977, bias: -0.3975755346435621}
      swing_ankle: {phi_a_sw: 0.06858529814538185, dphi_a_sw: 0.15551837969605106, bias: 0.023180396138138135}
      hip_adduction: {phi_a_st: 0.10233580468926655, dphi_a_st: 0.08880870663491691, phi_roll: 0.042760797993727326, phi_yaw: -0.0651670621823603, phi_add: 0.1677919327617802, dphi_roll: 0.40348238398057285, dphi_yaw: 0.06362645214517293, dphi_add: -0.026871750576212577, bias: 0.17068210621376367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9678190310579193, inter_leg: 1.0620097771816377, stance_knee: 0.9792692994380024, swing_knee: 1.0503057406440321, stance_ankle: 1.0109600032161121, swing_ankle: 0.917395250178988, hip_adduction: 1.0508767023046095}
    pd_gains:
      upper_body: {kp: 36.73858616676823, kd: 1.0766596284969958}
      inter_leg: {kp: 28.1608056137925, kd: 0.2573770880848479}
      stance_knee: {kp: 39.61783316876973, kd: 1.0523162010625005}
      swing_knee: {kp: 2.5764876924209035, kd: 0.04457294851326491}
      stance_ankle: {kp: 34.301561019108874, kd: 0.4221163872022608}
      swing_ankle: {kp: 6.626975107507388, kd: 0.38694899365558727}
      hip_adduction: {kp: 15.653993725391022, kd: 1.1434214545817802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12279240146002277, phi_a_st: 0.06466308882426904, dphi_b: -0.1810713017622641, dphi_k_st: 0.15868927761698504, dphi_k_sw: 0.07892750684242314, dphi_a_st: 0.021080344243987886, bias: -0.28648608192661185}
      inter_leg: {phi_t_st: 0.18963189546278578, phi_il: -0.07259823376576253, phi_k_st: 0.05292456111515343, phi_k_sw: -0.08672595377487283, phi_a_st: 0.12883257025126346, dphi_il: -0.3907377297919874, bias: 0.7853452160595469}
      stance_knee: {phi_k_st: -0.04324814090554414, dphi_k_st: -0.029887641773719276, bias: 0.035880643750445224}
      swing_knee: {phi_k_sw: 0.12203327224315855, dphi_k_sw: 0.036619673021749545, bias: -0.19161699525936604}
      stance_ankle: {phi_b: 0.08478035651968081, phi_k_st: -0.006466474749641021, phi_a_st: 0.16746577428350615, phi_a_sw: 0.1652958933305625, dphi_t_st: 0.06540989584493694, dphi_il: 0.09274730668497154, dphi_k_st: -0.11802824332479472, dphi_a_st: 0.020931122840167612, dphi_a_sw: 0.02877634573175168, bias: -0.41100280593354177}
      swing_ankle: {phi_a_sw: 0.027374981573090575, dphi_a_sw: 0.15458622713660705, bias: 0.025564877711734702}
      hip_adduction: {phi_a_st: 0.07724950313651006, dphi_a_st: 0.04202661991096297, phi_roll: 0.09297132529239296, phi_yaw: -0.07151219714216096, phi_add: 0.1656541620299942, dphi_roll: 0.36077623087863187, dphi_yaw: 0.07063778602011726, dphi_add: -0.04183563017640391, bias: 0.1759539889239875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9455786241457227, inter_leg: 1.0713602480268185, stance_knee: 1.021770013927421, swing_knee: 1.0523154346185355, stance_ankle: 0.9622304517550819, swing_ankle: 0.8744152362469583, hip_adduction: 1.037451781761048}
    pd_gains:
      upper_body: {kp: 36.75415070625332, kd: 1.1293070559241376}
      inter_leg: {kp: 28.15179669059185, kd: 0.27639746932989767}
      stance_knee: {kp: 39.62515893405083, kd: 1.0998979550308452}
      swing_knee: {kp: 2.5421424084834654, kd: 0.04777789693555251}
      stance_ankle: {kp: 34.32880494718974, kd: 0.4222039757579364}
      swing_ankle: {kp: 6.609704538894401, kd: 0.4061671050155882}
      hip_adduction: {kp: 15.6569553325567, kd: 1.1640271041912291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1291753765563194, phi_a_st: 0.06955612097064913, dphi_b: -0.16140479274115574, dphi_k_st: 0.1628191977486757, dphi_k_sw: 0.06533146363627922, dphi_a_st: 0.028036058527139824, bias: -0.2569662702057966}
      inter_leg: {phi_t_st: 0.2205398603223218, phi_il: -0.07780928876894036, phi_k_st: 0.061894566949995976, phi_k_sw: -0.11544080901910744, phi_a_st: 0.1522015143773971, dphi_il: -0.4273574539692338, bias: 0.8155096877499193}
      stance_knee: {phi_k_st: -0.0557630138197497, dphi_k_st: -0.01160678742563622, bias: 0.045155063282274054}
      swing_knee: {phi_k_sw: 0.16758336867310383, dphi_k_sw: 0.008626034817300557, bias: -0.18541250129439388}
      stance_ankle: {phi_b: 0.0877066085142224, phi_k_st: -0.0004671903592623574, phi_a_st: 0.14830753995078683, phi_a_sw: 0.15172526285144303, dphi_t_st: 0.06800158722848225, dphi_il: 0.09088672479791528, dphi_k_st: -0.11518214350628304, dphi_a_st: 0.021265526179839317, dphi_a_sw: 0.038233746270932456, bias: -0.4144528648881226}
      swing_ankle: {phi_a_sw: 0.05723635883221678, dphi_a_sw: 0.15531537606222756, bias: 0.03345933013062812}
      hip_adduction: {phi_a_st: 0.04630831671545194, dphi_a_st: 0.04420806289975492, phi_roll: 0.050404490909469475, phi_yaw: -0.07667505677458089, phi_add: 0.16128099166128296, dphi_roll: 0.3517486181729677, dphi_yaw: 0.11092333720659203, dphi_add: -0.021373542997336018, bias: 0.1552339470860547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9542374954087599, inter_leg: 1.0645847483390252, stance_knee: 1.0097172897927955, swing_knee: 1.0541195934633263, stance_ankle: 1.0103714166957145, swing_ankle: 0.9373886257851171, hip_adduction: 1.0371510200754797}
    pd_gains:
      upper_body: {kp: 36.734166128507354, kd: 1.1099290832428763}
      inter_leg: {kp: 28.1618468350833, kd: 0.23814694631144473}
      stance_knee: {kp: 39.631249766893234, kd: 1.0764416625160371}
      swing_knee: {kp: 2.567825813588534, kd: 0.048779918422759284}
      stance_ankle: {kp: 34.314613548447, kd: 0.423363230504762}
      swing_ankle: {kp: 6.623396961051138, kd: 0.35760221776934775}
      hip_adduction: {kp: 15.651740684468788, kd: 1.1600470807027414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13037777190561506, phi_a_st: 0.04529593644765535, dphi_b: -0.16272018065235522, dphi_k_st: 0.17624593720345516, dphi_k_sw: 0.0784451546386144, dphi_a_st: 0.029587846276731562, bias: -0.261255743588681}
      inter_leg: {phi_t_st: 0.20158149442680912, phi_il: -0.08439223280391228, phi_k_st: 0.062168584990997366, phi_k_sw: -0.14003414154018257, phi_a_st: 0.12243715654193035, dphi_il: -0.39565301959092525, bias: 0.7814276350392669}
      stance_knee: {phi_k_st: -0.05369294243506063, dphi_k_st: -0.03988966786699846, bias: 0.07213519633901744}
      swing_knee: {phi_k_sw: 0.16759598640681903, dphi_k_sw: 0.021866028515249193, bias: -0.19631370045937466}
      stance_ankle: {phi_b: 0.08599434977901552, phi_k_st: 0.01579660474732595, phi_a_st: 0.1604548332644426, phi_a_sw: 0.15133947131639727, dphi_t_st: 0.06790902751176789, dphi_il: 0.0785654782929487, dphi_k_st: -0.09031232694770627, dphi_a_st: 0.020244430625060164, dphi_a_sw: 0.03120515321465571, bias: -0.40956902213830415}
      swing_ankle: {phi_a_sw: 0.015480430405421079, dphi_a_sw: 0.19235398057619774, bias: 0.027620346449333574}
      hip_adduction: {phi_a_st: 0.02512105331265633, dphi_a_st: 0.027995308933107706, phi_roll: 0.0569768384460085, phi_yaw: -0.06927036858066961, phi_add: 0.15704449111723387, dphi_roll: 0.40625103685951475, dphi_yaw: 0.06787894444226743, dphi_add: -0.021774323599402047, bias: 0.17766680099610047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9740197880592126, inter_leg: 1.0733596281094215, stance_knee: 0.9814002028063636, swing_knee: 1.0466940153235118, stance_ankle: 0.9953088376928254, swing_ankle: 0.93467465637377, hip_adduction: 1.019032128049614}
    pd_gains:
      upper_body: {kp: 36.730314253511075, kd: 1.0753459176055342}
      inter_leg: {kp: 28.16150008070278, kd: 0.257849588252839}
      stance_knee: {kp: 39.65096264629332, kd: 1.1011521745758712}
      swing_knee: {kp: 2.6324309603749336, kd: 0.04410090676431551}
      stance_ankle: {kp: 34.29871651207949, kd: 0.42353415361675795}
      swing_ankle: {kp: 6.614880024070476, kd: 0.4107000737790608}
      hip_adduction: {kp: 15.599331029836334, kd: 1.1421536499697251}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10446809231422717, phi_a_st: 0.05217135303517891, dphi_b: -0.19610682835931875, dphi_k_st: 0.16255162304890722, dphi_k_sw: 0.08256121106488816, dphi_a_st: 0.02218643687183528, bias: -0.267393921050729}
      inter_leg: {phi_t_st: 0.20257405065059086, phi_il: -0.07398484107096592, phi_k_st: 0.04746749926583393, phi_k_sw: -0.12402304542218187, phi_a_st: 0.1282998720438272, dphi_il: -0.3920347687758481, bias: 0.7942743230600663}
      stance_knee: {phi_k_st: -0.019828032562881445, dphi_k_st: -0.027418522753675588, bias: 0.04331688601625671}
      swing_knee: {phi_k_sw: 0.12264835571504809, dphi_k_sw: 0.018699176844261825, bias: -0.19749386873383076}
      stance_ankle: {phi_b: 0.07894325532942445, phi_k_st: -0.0032252993168489673, phi_a_st: 0.14620361930393144, phi_a_sw: 0.16465608401779744, dphi_t_st: 0.06443805961118108, dphi_il: 0.11314006070294302, dphi_k_st: -0.10024977466485867, dphi_a_st: 0.026599178023062227, dphi_a_sw: 0.01589279328210436, bias: -0.4101596229118724}
      swing_ankle: {phi_a_sw: 0.06698749694554088, dphi_a_sw: 0.15922203747436373, bias: 0.013759295302439441}
      hip_adduction: {phi_a_st: 0.019374785066131387, dphi_a_st: 0.05923180018361113, phi_roll: 0.05664934709920396, phi_yaw: -0.0743111870563678, phi_add: 0.16719281789669077, dphi_roll: 0.38307202692825176, dphi_yaw: 0.05144051845218383, dphi_add: -0.02470947294366678, bias: 0.16327527755953172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9648606539820697, inter_leg: 1.0600525316081717, stance_knee: 1.0422978413864554, swing_knee: 1.056469100690216, stance_ankle: 0.9728928479686778, swing_ankle: 0.9198441257476277, hip_adduction: 1.0315890460044472}
    pd_gains:
      upper_body: {kp: 36.76490974006647, kd: 1.0968743773221028}
      inter_leg: {kp: 28.118170127998848, kd: 0.2632035798808136}
      stance_knee: {kp: 39.607899265128765, kd: 1.0691107102857615}
      swing_knee: {kp: 2.550103070879677, kd: 0.060143042307193646}
      stance_ankle: {kp: 34.31742262299594, kd: 0.43028240896573805}
      swing_ankle: {kp: 6.640344261583456, kd: 0.3987117662914663}
      hip_adduction: {kp: 15.611540305920576, kd: 1.1451794295763327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1314284009600595, phi_a_st: 0.06154844153367571, dphi_b: -0.16347596383265103, dphi_k_st: 0.1282595465023273, dphi_k_sw: 0.08310294342511362, dphi_a_st: 0.04148076693484971, bias: -0.2710602305316719}
      inter_leg: {phi_t_st: 0.18189906983109583, phi_il: -0.07595833545633468, phi_k_st: 0.02892660195964731, phi_k_sw: -0.13766791357271402, phi_a_st: 0.14095465435148427, dphi_il: -0.4357314442689945, bias: 0.7884306825070992}
      stance_knee: {phi_k_st: -0.03865743916085215, dphi_k_st: 0.020378803651207162, bias: 0.03119015981363789}
      swing_knee: {phi_k_sw: 0.1523075711011232, dphi_k_sw: 0.03110608077689667, bias: -0.19141891504642158}
      stance_ankle: {phi_b: 0.0965913893486985, phi_k_st: -0.031055292319532763, phi_a_st: 0.14365237963465313, phi_a_sw: 0.13204933177517672, dphi_t_st: 0.06201853171321776, dphi_il: 0.10121433472916863, dphi_k_st: -0.10219708259429088, dphi_a_st: 0.024408864470638014, dphi_a_sw: 0.007262355342484881, bias: -0.3967232881025844}
      swing_ankle: {phi_a_sw: 0.07205815872697018, dphi_a_sw: 0.15555948686879933, bias: 0.024279043445324375}
      hip_adduction: {phi_a_st: 0.10272321265737971, dphi_a_st: 0.07312352132479882, phi_roll: 0.053695035859431764, phi_yaw: -0.06413820669377872, phi_add: 0.1663363291338286, dphi_roll: 0.3991747225569894, dphi_yaw: 0.05514620211534439, dphi_add: -0.030127393415924752, bias: 0.16669824694753763}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.946515482186361, inter_leg: 1.0475738387418603, stance_knee: 1.030671415682709, swing_knee: 1.060667502412587, stance_ankle: 0.9903001197478843, swing_ankle: 0.9012311276499785, hip_adduction: 1.0160643153419264}
    pd_gains:
      upper_body: {kp: 36.77429489360643, kd: 1.1234172711010546}
      inter_leg: {kp: 28.14156480050783, kd: 0.2546179560605921}
      stance_knee: {kp: 39.6295051326062, kd: 1.1169547154370711}
      swing_knee: {kp: 2.6116888676234766, kd: 0.05714308575521021}
      stance_ankle: {kp: 34.34597217915564, kd: 0.41419413470251093}
      swing_ankle: {kp: 6.616824955607622, kd: 0.4045599113038812}
      hip_adduction: {kp: 15.598383693585337, kd: 1.1534466159194723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10936683940315549, phi_a_st: 0.05214138554849139, dphi_b: -0.1681577041945005, dphi_k_st: 0.16775706157322842, dphi_k_sw: 0.09086678983698923, dphi_a_st: 0.03843564411429818, bias: -0.2952930983634619}
      inter_leg: {phi_t_st: 0.17955284699141785, phi_il: -0.09155416286605411, phi_k_st: 0.03069711868920021, phi_k_sw: -0.1173615968186025, phi_a_st: 0.15575937378535426, dphi_il: -0.4283408520054202, bias: 0.8083180134251109}
      stance_knee: {phi_k_st: -0.04769079043037018, dphi_k_st: -0.024003782737964146, bias: 0.04639146706177607}
      swing_knee: {phi_k_sw: 0.12922266648122804, dphi_k_sw: -0.0015904614302693172, bias: -0.17799728606692986}
      stance_ankle: {phi_b: 0.08323865650939853, phi_k_st: -0.036670786193650995, phi_a_st: 0.16545937933805752, phi_a_sw: 0.1616127145794942, dphi_t_st: 0.04249113721219492, dphi_il: 0.09616514393273022, dphi_k_st: -0.10982783406336481, dphi_a_st: 0.045948625630711705, dphi_a_sw: 0.03257108101558729, bias: -0.4126380937815534}
      swing_ankle: {phi_a_sw: 0.026868544542123507, dphi_a_sw: 0.1888858392359723, bias: 0.024379759273995036}
      hip_adduction: {phi_a_st: 0.02559769155849459, dphi_a_st: 0.06592397337831359, phi_roll: 0.04497941342665141, phi_yaw: -0.08247796000604123, phi_add: 0.16303992937976333, dphi_roll: 0.3728530499064394, dphi_yaw: 0.07276134458450435, dphi_add: -0.004178910267565008, bias: 0.16526922756069506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931549514366249, inter_leg: 1.050777373079187, stance_knee: 1.0338288717025954, swing_knee: 1.0956985586947674, stance_ankle: 0.9718217364505546, swing_ankle: 0.888801093965358, hip_adduction: 1.0362029260695982}
    pd_gains:
      upper_body: {kp: 36.783427869077244, kd: 1.1207914974293318}
      inter_leg: {kp: 28.16880594964966, kd: 0.24415985498889767}
      stance_knee: {kp: 39.62128241587349, kd: 1.1232255876038806}
      swing_knee: {kp: 2.6345016875649185, kd: 0.06992988517252616}
      stance_ankle: {kp: 34.32281088192548, kd: 0.40200870567881886}
      swing_ankle: {kp: 6.614478370538738, kd: 0.39848642760825803}
      hip_adduction: {kp: 15.610584461519673, kd: 1.0810818483573272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11473140516928418, phi_a_st: 0.06564295994877971, dphi_b: -0.15093598777505174, dphi_k_st: 0.14133243868294398, dphi_k_sw: 0.0625705007368395, dphi_a_st: -0.005404097822185377, bias: -0.30290956766901955}
      inter_leg: {phi_t_st: 0.20468601484402993, phi_il: -0.08052707232605716, phi_k_st: 0.06535125026137506, phi_k_sw: -0.12453977901843755, phi_a_st: 0.1548059665166506, dphi_il: -0.4283141347941923, bias: 0.800084352428914}
      stance_knee: {phi_k_st: -0.031992399832712334, dphi_k_st: -0.010495164081815708, bias: 0.0524809732632129}
      swing_knee: {phi_k_sw: 0.12853063037254664, dphi_k_sw: 0.04798652314804451, bias: -0.23221615787332198}
      stance_ankle: {phi_b: 0.10602923107441971, phi_k_st: -0.0010954206679076408, phi_a_st: 0.15014131298207029, phi_a_sw: 0.16055852664488243, dphi_t_st: 0.06045873467837307, dphi_il: 0.10385052879616906, dphi_k_st: -0.09608939813059691, dphi_a_st: 0.01868525065867828, dphi_a_sw: 0.025001707319409573, bias: -0.4015469107296318}
      swing_ankle: {phi_a_sw: 0.08344292523232033, dphi_a_sw: 0.18324012673694984, bias: 0.01027932593980408}
      hip_adduction: {phi_a_st: 0.0411205240797355, dphi_a_st: 0.0164674157897208, phi_roll: 0.04414997105391432, phi_yaw: -0.06671471569554921, phi_add: 0.17473015692304386, dphi_roll: 0.41426284863539614, dphi_yaw: 0.06987969073921478, dphi_add: -0.021165477247754628, bias: 0.1585794793982867}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331076754814749, inter_leg: 1.0810502857921367, stance_knee: 1.032695538638942, swing_knee: 1.0702730210455582, stance_ankle: 0.9760831228988397, swing_ankle: 0.9328724961880579, hip_adduction: 1.0423486893851182}
    pd_gains:
      upper_body: {kp: 36.75332515320863, kd: 1.1120318312258133}
      inter_leg: {kp: 28.133526917608645, kd: 0.2551605145788057}
      stance_knee: {kp: 39.65586550651112, kd: 1.0603210232691906}
      swing_knee: {kp: 2.5809374831287992, kd: 0.05684535956164948}
      stance_ankle: {kp: 34.341027616832065, kd: 0.4279725749268843}
      swing_ankle: {kp: 6.65702725922201, kd: 0.4062819084713814}
      hip_adduction: {kp: 15.580452735065286, kd: 1.1120020980020593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11891814697222458, phi_a_st: 0.06829936744879496, dphi_b: -0.16383398442629926, dphi_k_st: 0.1682049462655083, dphi_k_sw: 0.0679681410058426, dphi_a_st: 0.030550421175395644, bias: -0.28154106862501754}
      inter_leg: {phi_t_st: 0.198855745701027, phi_il: -0.08373034637458193, phi_k_st: 0.039675943353537683, phi_k_sw: -0.11243524917041119, phi_a_st: 0.12313561611718343, dphi_il: -0.3919304070920374, bias: 0.8046760335914578}
      stance_knee: {phi_k_st: -0.05400623663291795, dphi_k_st: 0.031467556003230625, bias: 0.0529581966882405}
      swing_knee: {phi_k_sw: 0.13863704128339444, dphi_k_sw: 0.0110223267925772, bias: -0.17240250717058428}
      stance_ankle: {phi_b: 0.08224413868205643, phi_k_st: 0.007170781363173203, phi_a_st: 0.1529152109311888, phi_a_sw: 0.1370775321581674, dphi_t_st: 0.048487053659069745, dphi_il: 0.10066897176324968, dphi_k_st: -0.12029340585493127, dphi_a_st: 0.0323920051421191, dphi_a_sw: 0.036337269446345924, bias: -0.4146270548738966}
      swing_ankle: {phi_a_sw: 0.05218011124640068, dphi_a_sw: 0.15228195702490066, bias: 0.019345463877358134}
      hip_adduction: {phi_a_st: 0.06917687666048507, dphi_a_st: 0.040284764903183695, phi_roll: 0.051086931118487416, phi_yaw: -0.06736749763005558, phi_add: 0.1587191187033269, dphi_roll: 0.3578515910327486, dphi_yaw: 0.08256939635873078, dphi_add: -0.011163859859368661, bias: 0.17570819580239552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627232226654316, inter_leg: 1.0633492159624234, stance_knee: 1.0372701058620597, swing_knee: 1.0597769229701368, stance_ankle: 0.990621837952588, swing_ankle: 0.930030624941769, hip_adduction: 1.0118957125012151}
    pd_gains:
      upper_body: {kp: 36.78336327871591, kd: 1.0906316045121556}
      inter_leg: {kp: 28.12537231615928, kd: 0.2604215702137483}
      stance_knee: {kp: 39.60651176245789, kd: 1.0723266030058416}
      swing_knee: {kp: 2.5618432569371965, kd: 0.04340929539219683}
      stance_ankle: {kp: 34.32691819445164, kd: 0.42666657865226026}
      swing_ankle: {kp: 6.61468074992442, kd: 0.38178093485091114}
      hip_adduction: {kp: 15.608611889103475, kd: 1.1484554540352132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11804509021846336, phi_a_st: 0.055536356993487544, dphi_b: -0.17256796819383968, dphi_k_st: 0.15032604305705372, dphi_k_sw: 0.08641978792574596, dphi_a_st: 0.06831009815933008, bias: -0.2655353316798981}
      inter_leg: {phi_t_st: 0.19545129872070563, phi_il: -0.06481915480414598, phi_k_st: 0.02802755473066632, phi_k_sw: -0.11753428834482683, phi_a_st: 0.14692785532628302, dphi_il: -0.42227770668064557, bias: 0.8072425121726519}
      stance_knee: {phi_k_st: -0.023011855994741495, dphi_k_st: 0.02762707046162933, bias: 0.02404814252912435}
      swing_knee: {phi_k_sw: 0.14710967510317602, dphi_k_sw: 0.031111517410086994, bias: -0.20406287904324547}
      stance_ankle: {phi_b: 0.0932531637370529, phi_k_st: -0.00868923551241699, phi_a_st: 0.1406372320038185, phi_a_sw: 0.1343716789742428, dphi_t_st: 0.0486449263485932, dphi_il: 0.10098083995424378, dphi_k_st: -0.09461470984654057, dphi_a_st: 0.02906057094935832, dphi_a_sw: 0.017792953882891555, bias: -0.3974739368957319}
      swing_ankle: {phi_a_sw: 0.07533186707261863, dphi_a_sw: 0.12476138619727875, bias: 0.014686111947329312}
      hip_adduction: {phi_a_st: 0.10780784577908908, dphi_a_st: 0.07301635579317603, phi_roll: 0.04150767644729883, phi_yaw: -0.08038869083723817, phi_add: 0.18331341313888277, dphi_roll: 0.38889585700111445, dphi_yaw: 0.05565756537940257, dphi_add: -0.04164279667319244, bias: 0.16895864921374068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468957081150629, inter_leg: 1.0199871289320215, stance_knee: 1.0170757282281573, swing_knee: 1.0584179060171135, stance_ankle: 0.9843432771960269, swing_ankle: 0.8786462294279, hip_adduction: 1.045331591687056}
    pd_gains:
      upper_body: {kp: 36.77823147016818, kd: 1.067138442124301}
      inter_leg: {kp: 28.17544714665834, kd: 0.23115029756537853}
      stance_knee: {kp: 39.62390291436745, kd: 1.073850106797334}
      swing_knee: {kp: 2.558678587880846, kd: 0.04653844736103409}
      stance_ankle: {kp: 34.346086004763634, kd: 0.4200197809117631}
      swing_ankle: {kp: 6.6269489866594515, kd: 0.35205156813491956}
      hip_adduction: {kp: 15.602868213544749, kd: 1.171084958469272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11759409696781598, phi_a_st: 0.055760254062657236, dphi_b: -0.1481591734722669, dphi_k_st: 0.17369442587098224, dphi_k_sw: 0.09106778929474627, dphi_a_st: 0.03577707866770258, bias: -0.25827456579373986}
      inter_leg: {phi_t_st: 0.19521526508398276, phi_il: -0.09111435228155126, phi_k_st: 0.06375407483812026, phi_k_sw: -0.11017888328683244, phi_a_st: 0.13099259481998732, dphi_il: -0.3883608097572312, bias: 0.7997054230821057}
      stance_knee: {phi_k_st: -0.04020927928842841, dphi_k_st: 0.00309638173437592, bias: 0.05921909260781808}
      swing_knee: {phi_k_sw: 0.17266382454688306, dphi_k_sw: 0.025551861676934347, bias: -0.24967435629523999}
      stance_ankle: {phi_b: 0.10915782100483686, phi_k_st: 0.01496297055676013, phi_a_st: 0.1592734642918053, phi_a_sw: 0.15094054994527156, dphi_t_st: 0.058051902601417675, dphi_il: 0.11109670112068294, dphi_k_st: -0.08142763772186419, dphi_a_st: 0.024573813007050686, dphi_a_sw: 0.034430820627285495, bias: -0.41459538451641414}
      swing_ankle: {phi_a_sw: 0.024603522975679748, dphi_a_sw: 0.15939085245903648, bias: 0.03633989749445547}
      hip_adduction: {phi_a_st: 0.11051355740171964, dphi_a_st: 0.05329457495902388, phi_roll: 0.05548753234748209, phi_yaw: -0.06781514066733826, phi_add: 0.14421508250585613, dphi_roll: 0.3614988756314557, dphi_yaw: 0.05155566351924946, dphi_add: -0.031557346912923626, bias: 0.15099116928815146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438521707221923, inter_leg: 1.0812889010424414, stance_knee: 1.0315583676518638, swing_knee: 1.0722507255196636, stance_ankle: 0.9962867695787089, swing_ankle: 0.9079566142482332, hip_adduction: 1.0148257917884065}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.1269452933816566}
      inter_leg: {kp: 28.11390785662952, kd: 0.2553885516899976}
      stance_knee: {kp: 39.63088205628181, kd: 1.1122918493826761}
      swing_knee: {kp: 2.615422120150996, kd: 0.0567140324578979}
      stance_ankle: {kp: 34.336806179971255, kd: 0.41625628851837904}
      swing_ankle: {kp: 6.678623015037514, kd: 0.3963096489751177}
      hip_adduction: {kp: 15.574018463744155, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09463071162962734, phi_a_st: 0.06588991954695834, dphi_b: -0.14524486287764898, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.07513662766208377, dphi_a_st: 0.028587736459146612, bias: -0.2928325093571509}
      inter_leg: {phi_t_st: 0.18767489181019734, phi_il: -0.08625189188650756, phi_k_st: 0.033256968517519477, phi_k_sw: -0.12254472175037806, phi_a_st: 0.14829820078474315, dphi_il: -0.42895093422112324, bias: 0.8003342078405961}
      stance_knee: {phi_k_st: -0.05063452068455309, dphi_k_st: 0.03348401428199353, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.12227980933197295, dphi_k_sw: 0.0024122313160241026, bias: -0.1881836520394468}
      stance_ankle: {phi_b: 0.09653784522492175, phi_k_st: -0.021227151735372107, phi_a_st: 0.16867666023489336, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.04213365975372853, dphi_il: 0.1046847670552394, dphi_k_st: -0.11214165626250505, dphi_a_st: 0.010275588737651276, dphi_a_sw: 0.024692149207464948, bias: -0.41250375658569943}
      swing_ankle: {phi_a_sw: 0.05064368723862541, dphi_a_sw: 0.15457119644956607, bias: 0.04041432278373862}
      hip_adduction: {phi_a_st: 0.030119163004762695, dphi_a_st: 0.0559458229227002, phi_roll: 0.04370613489931587, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.39987362792879233, dphi_yaw: 0.05580137483066137, dphi_add: -0.01111965451747585, bias: 0.1658060558856118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943760650405704, inter_leg: 1.0522108745280838, stance_knee: 1.0124233996289722, swing_knee: 1.0545933940505288, stance_ankle: 0.9720458555270604, swing_ankle: 0.8801641962687947, hip_adduction: 1.0390893850777079}
    pd_gains:
      upper_body: {kp: 36.78647755907711, kd: 1.1250543344905324}
      inter_leg: {kp: 28.141288329553966, kd: 0.27546615022268894}
      stance_knee: {kp: 39.62153426656047, kd: 1.0964472960499172}
      swing_knee: {kp: 2.5469595791765105, kd: 0.05066814217440366}
      stance_ankle: {kp: 34.32235011795145, kd: 0.41858883619426257}
      swing_ankle: {kp: 6.613500640934817, kd: 0.40117330648077953}
      hip_adduction: {kp: 15.603520335632252, kd: 1.1621456363587026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11292458912916103, phi_a_st: 0.06667916601775487, dphi_b: -0.14924050848599968, dphi_k_st: 0.14067094813117412, dphi_k_sw: 0.06493461572062367, dphi_a_st: 0.03485933487262693, bias: -0.25162012037039716}
      inter_leg: {phi_t_st: 0.21454799071689498, phi_il: -0.07342457728301452, phi_k_st: 0.06679289828096151, phi_k_sw: -0.11403825748883518, phi_a_st: 0.15189530787140879, dphi_il: -0.42925539803698926, bias: 0.8014529466377647}
      stance_knee: {phi_k_st: -0.033360492423083095, dphi_k_st: -0.0292744039072461, bias: 0.04891073542510009}
      swing_knee: {phi_k_sw: 0.1258838736601664, dphi_k_sw: 0.06106500847282936, bias: -0.23629338247435058}
      stance_ankle: {phi_b: 0.09714180735120818, phi_k_st: -0.003932692786729191, phi_a_st: 0.15527092157611067, phi_a_sw: 0.16386106914090806, dphi_t_st: 0.05870313675376375, dphi_il: 0.10598361568723885, dphi_k_st: -0.083181812325432, dphi_a_st: 0.02290472572901585, dphi_a_sw: 0.04185842214453878, bias: -0.40538260663426107}
      swing_ankle: {phi_a_sw: 0.05236750669419599, dphi_a_sw: 0.1512169156651026, bias: 0.0156816809971656}
      hip_adduction: {phi_a_st: 0.04486560914264045, dphi_a_st: 0.03654733909283836, phi_roll: 0.05094029477097515, phi_yaw: -0.06220335854408131, phi_add: 0.16044414923157585, dphi_roll: 0.41387487216693314, dphi_yaw: 0.11594370545057645, dphi_add: -0.023440536444358416, bias: 0.16044079830485466}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9608895667080606, inter_leg: 1.0459735724987993, stance_knee: 1.0325453288355368, swing_knee: 1.0345680871633305, stance_ankle: 0.9939675267939954, swing_ankle: 0.878791341141598, hip_adduction: 1.064929595693877}
    pd_gains:
      upper_body: {kp: 36.77567938193391, kd: 1.0725969739430063}
      inter_leg: {kp: 28.167114949331165, kd: 0.26454421475840534}
      stance_knee: {kp: 39.613643819736446, kd: 1.1028159044206922}
      swing_knee: {kp: 2.564051272799878, kd: 0.056184704364258875}
      stance_ankle: {kp: 34.34467245896262, kd: 0.43074113984702767}
      swing_ankle: {kp: 6.628656604907355, kd: 0.35246769992891286}
      hip_adduction: {kp: 15.59715443397988, kd: 1.1547710437733434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11408522837650537, phi_a_st: 0.061026635393440366, dphi_b: -0.14791075020952463, dphi_k_st: 0.169364384834127, dphi_k_sw: 0.09592275181186738, dphi_a_st: 0.044099969190134335, bias: -0.2929598928810457}
      inter_leg: {phi_t_st: 0.193564370614906, phi_il: -0.0878804460686599, phi_k_st: 0.06455470435714014, phi_k_sw: -0.12982620247940216, phi_a_st: 0.12629194266865332, dphi_il: -0.4210588135958205, bias: 0.7930432810464925}
      stance_knee: {phi_k_st: -0.048917247845450484, dphi_k_st: -0.005854079784042298, bias: 0.05885717701147344}
      swing_knee: {phi_k_sw: 0.16592155193163632, dphi_k_sw: 0.018081496443840633, bias: -0.25680769944558274}
      stance_ankle: {phi_b: 0.0864431149362799, phi_k_st: 0.00717954027894931, phi_a_st: 0.15382439613877444, phi_a_sw: 0.16074402357543843, dphi_t_st: 0.05366372874597437, dphi_il: 0.11368648897974423, dphi_k_st: -0.08235019754588857, dphi_a_st: 0.021498992955614527, dphi_a_sw: 0.0331317881102257, bias: -0.40549833743160546}
      swing_ankle: {phi_a_sw: 0.046928413808758784, dphi_a_sw: 0.18693194382815834, bias: 0.03503762335918546}
      hip_adduction: {phi_a_st: 0.048315995425556715, dphi_a_st: 0.047370416911817315, phi_roll: 0.054146773353034354, phi_yaw: -0.08015537175939495, phi_add: 0.15509219698299465, dphi_roll: 0.3628159521542904, dphi_yaw: 0.05244521251649644, dphi_add: -0.024816474574947178, bias: 0.1497772506425627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524365560943282, inter_leg: 1.0296473903572825, stance_knee: 1.0283988684452892, swing_knee: 1.0424771666740982, stance_ankle: 0.9827618517475843, swing_ankle: 0.9040285048972885, hip_adduction: 1.0553149480176485}
    pd_gains:
      upper_body: {kp: 36.740922224328436, kd: 1.0869974505335198}
      inter_leg: {kp: 28.149330292384263, kd: 0.23736650305780543}
      stance_knee: {kp: 39.652024638829054, kd: 1.089453292495179}
      swing_knee: {kp: 2.629081938084001, kd: 0.07340081771054334}
      stance_ankle: {kp: 34.33425516401669, kd: 0.4334237314163909}
      swing_ankle: {kp: 6.602862207376541, kd: 0.3836299198982236}
      hip_adduction: {kp: 15.633230960556322, kd: 1.1120639994512183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1075991456740755, phi_a_st: 0.06423180450134608, dphi_b: -0.1799658099072674, dphi_k_st: 0.15815381695152098, dphi_k_sw: 0.06689865177885741, dphi_a_st: -0.002572860710233941, bias: -0.28523946786855564}
      inter_leg: {phi_t_st: 0.1864914416536959, phi_il: -0.06794251067135998, phi_k_st: 0.06994250166747504, phi_k_sw: -0.1380892623841626, phi_a_st: 0.10220007798764179, dphi_il: -0.44306396177707436, bias: 0.7929415216610152}
      stance_knee: {phi_k_st: -0.059549500979390844, dphi_k_st: -0.0011293229957970224, bias: 0.05088979646860602}
      swing_knee: {phi_k_sw: 0.12658071905944396, dphi_k_sw: 0.03185731232800704, bias: -0.22954835318321312}
      stance_ankle: {phi_b: 0.07228290901365526, phi_k_st: -0.0016583152083302988, phi_a_st: 0.16950371669609393, phi_a_sw: 0.14971567300319769, dphi_t_st: 0.05728664787662865, dphi_il: 0.06444128506055949, dphi_k_st: -0.09693658976304638, dphi_a_st: 0.03645805388501496, dphi_a_sw: 0.03964866792442178, bias: -0.41780891588107766}
      swing_ankle: {phi_a_sw: 0.032840585879050095, dphi_a_sw: 0.1535422035334212, bias: 0.031168624983318027}
      hip_adduction: {phi_a_st: 0.03719004293303228, dphi_a_st: 0.004956417523067002, phi_roll: 0.08071636827053164, phi_yaw: -0.07190264367928807, phi_add: 0.1783755437711414, dphi_roll: 0.3324195192403409, dphi_yaw: 0.07383791289890036, dphi_add: -0.004671301117644846, bias: 0.15533996575683978}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943558827112846, inter_leg: 1.0296907530935255, stance_knee: 0.9855803175818616, swing_knee: 1.0774875458394055, stance_ankle: 1.0069276767918534, swing_ankle: 0.9385181849268036, hip_adduction: 1.0276041576048152}
    pd_gains:
      upper_body: {kp: 36.74184029402616, kd: 1.088983220995923}
      inter_leg: {kp: 28.173892662037648, kd: 0.2507215834864536}
      stance_knee: {kp: 39.64511594568322, kd: 1.090480030055793}
      swing_knee: {kp: 2.6245988188405636, kd: 0.044143116649102296}
      stance_ankle: {kp: 34.337544082985566, kd: 0.415730719474335}
      swing_ankle: {kp: 6.616072743808482, kd: 0.41571629828693807}
      hip_adduction: {kp: 15.575513870160867, kd: 1.0925431725343675}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13023609359187377, phi_a_st: 0.021925464669517118, dphi_b: -0.18728211917492116, dphi_k_st: 0.15548940942236253, dphi_k_sw: 0.06823500540896744, dphi_a_st: 0.040089143508518645, bias: -0.250237168052487}
      inter_leg: {phi_t_st: 0.2267196843528453, phi_il: -0.08913678458066183, phi_k_st: 0.04684198191198174, phi_k_sw: -0.12368870255936759, phi_a_st: 0.1400911293169589, dphi_il: -0.42287376139783606, bias: 0.8101752456185202}
      stance_knee: {phi_k_st: -0.04475086950400497, dphi_k_st: -0.02849754451711582, bias: 0.03758993806219131}
      swing_knee: {phi_k_sw: 0.16472617686341234, dphi_k_sw: 0.03318104761101451, bias: -0.19116135332551354}
      stance_ankle: {phi_b: 0.10757020184455311, phi_k_st: -0.01129511551445475, phi_a_st: 0.16158317178700915, phi_a_sw: 0.14501228276499473, dphi_t_st: 0.06281744001890896, dphi_il: 0.09829683951674405, dphi_k_st: -0.13080628582443032, dphi_a_st: 0.02499655479244216, dphi_a_sw: 0.023149845027899095, bias: -0.39169554914945176}
      swing_ankle: {phi_a_sw: 0.07285756072724485, dphi_a_sw: 0.17582418318649795, bias: 0.02923532644620893}
      hip_adduction: {phi_a_st: 0.0018552673577779365, dphi_a_st: 0.004419226615490131, phi_roll: 0.05796629821795593, phi_yaw: -0.07911128977656673, phi_add: 0.1733596025600239, dphi_roll: 0.3664206440569314, dphi_yaw: 0.06176390889941548, dphi_add: -0.02862177213880027, bias: 0.16551185025669973}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372148458432664, inter_leg: 1.078983581843284, stance_knee: 1.020865443057185, swing_knee: 1.0514722185041936, stance_ankle: 0.9783764510946286, swing_ankle: 0.9083342627115821, hip_adduction: 1.0152155274057233}
    pd_gains:
      upper_body: {kp: 36.718193431226304, kd: 1.1122175814704147}
      inter_leg: {kp: 28.112754209219784, kd: 0.2507824821301321}
      stance_knee: {kp: 39.627509706095395, kd: 1.1109939855506656}
      swing_knee: {kp: 2.6110289432025224, kd: 0.05628297230563804}
      stance_ankle: {kp: 34.33451637873628, kd: 0.4122936898098557}
      swing_ankle: {kp: 6.626486035395123, kd: 0.41007481752766595}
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
      upper_body: {phi_b: 0.09127767864745884, phi_a_st: 0.06430697314454617, dphi_b: -0.14396833259078362, dphi_k_st: 0.1490473622449089, dphi_k_sw: 0.08251461407287548, dphi_a_st: 0.023171967774535868, bias: -0.2922562968321429}
      inter_leg: {phi_t_st: 0.20894430732952196, phi_il: -0.07379946685497218, phi_k_st: 0.02988710059882732, phi_k_sw: -0.11734513540446546, phi_a_st: 0.1515417987944037, dphi_il: -0.39572571817768826, bias: 0.8038340051803761}
      stance_knee: {phi_k_st: -0.050299384793538834, dphi_k_st: 0.03658832343845793, bias: 0.0408996932630432}
      swing_knee: {phi_k_sw: 0.12304995600803514, dphi_k_sw: -0.006006305493071697, bias: -0.1976504783974827}
      stance_ankle: {phi_b: 0.09479457031557176, phi_k_st: -0.016536148440381496, phi_a_st: 0.150427992272218, phi_a_sw: 0.1498752529451347, dphi_t_st: 0.03549454324877663, dphi_il: 0.0965677552908548, dphi_k_st: -0.11228019072688226, dphi_a_st: 0.022399523852433583, dphi_a_sw: 0.024075579426350524, bias: -0.40727762963258424}
      swing_ankle: {phi_a_sw: 0.014474767388010979, dphi_a_sw: 0.16276574747821376, bias: 0.007046637295666134}
      hip_adduction: {phi_a_st: 0.016477368543291293, dphi_a_st: 0.05542013002052548, phi_roll: 0.04569331298990746, phi_yaw: -0.08819030881035336, phi_add: 0.15663796782270983, dphi_roll: 0.3645459900469623, dphi_yaw: 0.08905588771821028, dphi_add: -0.00932456088082113, bias: 0.16053804413606135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446416814913084, inter_leg: 1.0582520043691224, stance_knee: 1.0384622207729475, swing_knee: 1.0465027807099996, stance_ankle: 0.982013444706204, swing_ankle: 0.9382964693048181, hip_adduction: 1.0557728238707866}
    pd_gains:
      upper_body: {kp: 36.77827966348358, kd: 1.1190039518669035}
      inter_leg: {kp: 28.123954005285, kd: 0.2591843067609028}
      stance_knee: {kp: 39.58823540490086, kd: 1.0716730728660442}
      swing_knee: {kp: 2.555685476287446, kd: 0.04632828594858527}
      stance_ankle: {kp: 34.327719204919106, kd: 0.4358904143279833}
      swing_ankle: {kp: 6.681864087393836, kd: 0.42009930928447115}
      hip_adduction: {kp: 15.605538426364284, kd: 1.1699532053673896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09981355015141627, phi_a_st: 0.06324041086967763, dphi_b: -0.1629617336044472, dphi_k_st: 0.18447596813449094, dphi_k_sw: 0.08644650039035033, dphi_a_st: 0.05758053915702095, bias: -0.26522231427116644}
      inter_leg: {phi_t_st: 0.187979044844758, phi_il: -0.07383231919614618, phi_k_st: 0.03850307209303654, phi_k_sw: -0.12197013303726362, phi_a_st: 0.15117231353320432, dphi_il: -0.39593648668790243, bias: 0.8010125364584743}
      stance_knee: {phi_k_st: -0.037247514875802114, dphi_k_st: 0.02425638861457905, bias: 0.02452266080716966}
      swing_knee: {phi_k_sw: 0.14158846044655243, dphi_k_sw: -0.0018129357027378765, bias: -0.18653369272651688}
      stance_ankle: {phi_b: 0.0968783190387083, phi_k_st: 0.005992938913028188, phi_a_st: 0.17186771188861097, phi_a_sw: 0.13546698296766913, dphi_t_st: 0.06319565462885844, dphi_il: 0.10329590521850619, dphi_k_st: -0.07761384508150233, dphi_a_st: 0.026536649173290624, dphi_a_sw: 0.0197676726173352, bias: -0.404540305884683}
      swing_ankle: {phi_a_sw: 0.025444528474267283, dphi_a_sw: 0.13324375030075755, bias: 0.03635722418346672}
      hip_adduction: {phi_a_st: 0.10364308748477177, dphi_a_st: 0.08170214585333002, phi_roll: 0.04209642950148886, phi_yaw: -0.08119361796960849, phi_add: 0.17606751265737372, dphi_roll: 0.40503961271431227, dphi_yaw: 0.0738483054253, dphi_add: -0.000712357559014833, bias: 0.17788879910558023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9403160420732404, inter_leg: 1.0802383175971029, stance_knee: 1.044148565884908, swing_knee: 1.0516936729925042, stance_ankle: 0.9811161100249038, swing_ankle: 0.8682366347580862, hip_adduction: 1.0295532601423816}
    pd_gains:
      upper_body: {kp: 36.77970979739981, kd: 1.1230392476403386}
      inter_leg: {kp: 28.13699228114723, kd: 0.26195681078351696}
      stance_knee: {kp: 39.61182551128579, kd: 1.0731760037491125}
      swing_knee: {kp: 2.558983174708158, kd: 0.06193649324976115}
      stance_ankle: {kp: 34.32493348418476, kd: 0.4381905314771324}
      swing_ankle: {kp: 6.624956846935598, kd: 0.3933519588927139}
      hip_adduction: {kp: 15.603804430875272, kd: 1.1631145256703024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12384899192378267, phi_a_st: 0.06549046276772177, dphi_b: -0.17476506148080245, dphi_k_st: 0.15056641559338005, dphi_k_sw: 0.0915234321662507, dphi_a_st: 0.059152662625855806, bias: -0.259679522523247}
      inter_leg: {phi_t_st: 0.19773792267769613, phi_il: -0.0745311359435927, phi_k_st: 0.03338573834067151, phi_k_sw: -0.12352342850947122, phi_a_st: 0.11769577689429783, dphi_il: -0.4143027021605561, bias: 0.8059755266370063}
      stance_knee: {phi_k_st: -0.04129228496095704, dphi_k_st: 0.03160523121871614, bias: 0.030587667724759418}
      swing_knee: {phi_k_sw: 0.13970532031681654, dphi_k_sw: 0.03345435299223372, bias: -0.19462753294991852}
      stance_ankle: {phi_b: 0.10660360603171237, phi_k_st: -0.022754823049229145, phi_a_st: 0.15960241515408022, phi_a_sw: 0.14015923696961555, dphi_t_st: 0.05252911658515004, dphi_il: 0.1053788152663087, dphi_k_st: -0.09818979502133254, dphi_a_st: 0.033872198523352263, dphi_a_sw: 0.010181983696466123, bias: -0.4125138788071802}
      swing_ankle: {phi_a_sw: 0.06726018164939947, dphi_a_sw: 0.13232999489667543, bias: 0.013505047142200131}
      hip_adduction: {phi_a_st: 0.10082156553896121, dphi_a_st: 0.04996217863661934, phi_roll: 0.05174351363607196, phi_yaw: -0.07331779976505137, phi_add: 0.16113721144909934, dphi_roll: 0.350106414419487, dphi_yaw: 0.049232901343013766, dphi_add: -0.01688676173056847, bias: 0.17073058886975614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9603228317846455, inter_leg: 1.0600989097203637, stance_knee: 0.9825697229463041, swing_knee: 1.0504668127631727, stance_ankle: 0.9535848215877115, swing_ankle: 0.9389943727883664, hip_adduction: 1.0378959329709596}
    pd_gains:
      upper_body: {kp: 36.723262745358426, kd: 1.1168385162075845}
      inter_leg: {kp: 28.146128644304518, kd: 0.23022562043890427}
      stance_knee: {kp: 39.61250492797379, kd: 1.0552257966412621}
      swing_knee: {kp: 2.587978421138205, kd: 0.039046331489924604}
      stance_ankle: {kp: 34.34617054420168, kd: 0.42047135902918353}
      swing_ankle: {kp: 6.6272826367742095, kd: 0.3981472398979051}
      hip_adduction: {kp: 15.613244085105258, kd: 1.1510357602432786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11361312441329387, phi_a_st: 0.05581688500139176, dphi_b: -0.1857362740394703, dphi_k_st: 0.16710694426765194, dphi_k_sw: 0.07318971796920508, dphi_a_st: 0.04895254244710407, bias: -0.28226667269553013}
      inter_leg: {phi_t_st: 0.16905941095006938, phi_il: -0.08715816579924415, phi_k_st: 0.030540316535432252, phi_k_sw: -0.12299168751694872, phi_a_st: 0.11806592500737868, dphi_il: -0.4471796806216074, bias: 0.8125351791068339}
      stance_knee: {phi_k_st: -0.038623010725211016, dphi_k_st: -0.013864660839803242, bias: 0.05874907322246489}
      swing_knee: {phi_k_sw: 0.132925982725191, dphi_k_sw: 0.0011898540806459601, bias: -0.23588478205982433}
      stance_ankle: {phi_b: 0.08049889938917272, phi_k_st: 0.011907453726108614, phi_a_st: 0.15707468942455893, phi_a_sw: 0.18140716989241734, dphi_t_st: 0.05929756780961242, dphi_il: 0.09153468946688549, dphi_k_st: -0.11971429596506154, dphi_a_st: 0.025700815733528764, dphi_a_sw: 0.03930513947838609, bias: -0.40314617083781157}
      swing_ankle: {phi_a_sw: 0.021834458023455783, dphi_a_sw: 0.1582658051061042, bias: 0.04009931563717629}
      hip_adduction: {phi_a_st: 0.024964786110634567, dphi_a_st: 0.045486374701631666, phi_roll: 0.05344439870458949, phi_yaw: -0.07166949982495864, phi_add: 0.16998629777460988, dphi_roll: 0.3872103824664315, dphi_yaw: 0.06347299383688003, dphi_add: -0.043966614757868144, bias: 0.1720183797532836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9591352202325736, inter_leg: 1.0677292375625276, stance_knee: 0.983495234568284, swing_knee: 1.0576757639389083, stance_ankle: 0.969962562781729, swing_ankle: 0.933638875219141, hip_adduction: 1.0583548766813349}
    pd_gains:
      upper_body: {kp: 36.73127219252302, kd: 1.077114654519356}
      inter_leg: {kp: 28.17237841209189, kd: 0.25823347519245893}
      stance_knee: {kp: 39.61436750207604, kd: 1.0549224781706577}
      swing_knee: {kp: 2.5808667214749863, kd: 0.04599622091372312}
      stance_ankle: {kp: 34.32748635661128, kd: 0.428630599702138}
      swing_ankle: {kp: 6.625140262232919, kd: 0.39430956877089374}
      hip_adduction: {kp: 15.664312880158077, kd: 1.1509203125128722}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10083441599481442, phi_a_st: 0.05887001751423938, dphi_b: -0.1930919190428536, dphi_k_st: 0.16632044896295406, dphi_k_sw: 0.09177912386064258, dphi_a_st: 0.053464799236812216, bias: -0.2843483074617705}
      inter_leg: {phi_t_st: 0.19178340025316393, phi_il: -0.08236133717979205, phi_k_st: 0.036543530243124636, phi_k_sw: -0.11818808276750166, phi_a_st: 0.13840356233298332, dphi_il: -0.39174831557228673, bias: 0.8107412046889685}
      stance_knee: {phi_k_st: -0.03750391645993185, dphi_k_st: -0.03413981733171506, bias: 0.05721877255125228}
      swing_knee: {phi_k_sw: 0.14716267761650215, dphi_k_sw: 0.012442007936305595, bias: -0.24610815181664256}
      stance_ankle: {phi_b: 0.08591394246440104, phi_k_st: 0.008593348428927427, phi_a_st: 0.15780092681698196, phi_a_sw: 0.14663201022512856, dphi_t_st: 0.05160059624062435, dphi_il: 0.0979580174624368, dphi_k_st: -0.1141776755342998, dphi_a_st: 0.029074932914990786, dphi_a_sw: 0.03722014687058524, bias: -0.3961578549090938}
      swing_ankle: {phi_a_sw: 0.023126793477706686, dphi_a_sw: 0.14875710876803558, bias: 0.03133824192376935}
      hip_adduction: {phi_a_st: 0.04450123999118076, dphi_a_st: 0.05195066390770685, phi_roll: 0.05475693477800536, phi_yaw: -0.08593373450471073, phi_add: 0.1711549589008077, dphi_roll: 0.3816764147056938, dphi_yaw: 0.11558587426206735, dphi_add: -0.03565449400114497, bias: 0.14881632460374392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568654427975615, inter_leg: 1.0187225631514558, stance_knee: 1.0210048555572377, swing_knee: 1.0465294828627654, stance_ankle: 0.9797333482283863, swing_ankle: 0.8753698739523409, hip_adduction: 1.0397643657577829}
    pd_gains:
      upper_body: {kp: 36.77593454912269, kd: 1.073355100974116}
      inter_leg: {kp: 28.18626523813845, kd: 0.23965504813019806}
      stance_knee: {kp: 39.621535945081, kd: 1.0891568729537038}
      swing_knee: {kp: 2.561941818338772, kd: 0.0541857628844588}
      stance_ankle: {kp: 34.3389444084319, kd: 0.42132999308299823}
      swing_ankle: {kp: 6.632557514429486, kd: 0.35186864401480167}
      hip_adduction: {kp: 15.601788279183962, kd: 1.1777773914277745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11796300320811876, phi_a_st: 0.056380758598179856, dphi_b: -0.15519093276412504, dphi_k_st: 0.17037358647252215, dphi_k_sw: 0.08536412747549797, dphi_a_st: 0.029030929118100693, bias: -0.2445789630312581}
      inter_leg: {phi_t_st: 0.21074003788777998, phi_il: -0.08545793811567728, phi_k_st: 0.07127477456060113, phi_k_sw: -0.10605587649903551, phi_a_st: 0.13438589122197594, dphi_il: -0.40238408677602, bias: 0.8037981612969008}
      stance_knee: {phi_k_st: -0.03909156440082538, dphi_k_st: -0.010420701974077747, bias: 0.05704901927443483}
      swing_knee: {phi_k_sw: 0.16393288598826078, dphi_k_sw: 0.030911936083142445, bias: -0.24563322034211899}
      stance_ankle: {phi_b: 0.10460445729446498, phi_k_st: 0.009240626506869363, phi_a_st: 0.15551308273552006, phi_a_sw: 0.15422987519636158, dphi_t_st: 0.05969842553458982, dphi_il: 0.10729340396493114, dphi_k_st: -0.08491995455158867, dphi_a_st: 0.031010132305211477, dphi_a_sw: 0.03264681342902678, bias: -0.40438590053637824}
      swing_ankle: {phi_a_sw: 0.019960196528647823, dphi_a_sw: 0.15318378679150574, bias: 0.039009005977159415}
      hip_adduction: {phi_a_st: 0.10624270214167683, dphi_a_st: 0.05126622690868668, phi_roll: 0.062230117252967385, phi_yaw: -0.06395294984254779, phi_add: 0.14392891783839304, dphi_roll: 0.36377975994839834, dphi_yaw: 0.059820813042255415, dphi_add: -0.03851558259491836, bias: 0.1490395758531361}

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
checksum: 24bd095f4236bad9
