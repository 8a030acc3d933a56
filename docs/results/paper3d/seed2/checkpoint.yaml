lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 29
generation: 529
evaluations: 79350
generation_rows: 529
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594, 76.79395797708295, 76.71227497617825, 76.26248111503318, 75.75043936435485, 78.46803459865669, 77.16826373249474, 76.41850993832864, 76.46986026294327, 76.40251596138414, 76.8743561573685, 76.87924711672665, 76.48039568467246, 76.44869238664826, 75.9219228344134, 77.61032351598719, 77.07616797324978, 76.52889789479354, 77.403443166427, 75.95328022848585, 76.01979220222985]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528]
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
    learning_rates: {upper_body: 0.9403580097135352, inter_leg: 1.063540084473505, stance_knee: 0.9928380426004881, swing_knee: 1.0852713146044013, stance_ankle: 0.9531484529374158, swing_ankle: 0.9420621149945534, hip_adduction: 1.0540432468057856}
    pd_gains:
      upper_body: {kp: 36.7529382365655, kd: 1.1116800644549878}
      inter_leg: {kp: 28.167252975247116, kd: 0.26353738130792126}
      stance_knee: {kp: 39.65152213892435, kd: 1.0772261043467855}
      swing_knee: {kp: 2.6037677769619325, kd: 0.04288649219700861}
      stance_ankle: {kp: 34.30635477228936, kd: 0.4284271765928898}
      swing_ankle: {kp: 6.64869198356297, kd: 0.3620481520332254}
      hip_adduction: {kp: 15.595545025383892, kd: 1.1060633691118926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14165447121058483, phi_a_st: 0.04810451335293677, dphi_b: -0.17392126250348405, dphi_k_st: 0.1320609344977357, dphi_k_sw: 0.07168767047138691, dphi_a_st: 0.029911290547604812, bias: -0.23947067926789478}
      inter_leg: {phi_t_st: 0.19091586397887292, phi_il: -0.07144446594911391, phi_k_st: 0.04703142512216556, phi_k_sw: -0.12686703354193413, phi_a_st: 0.15446337688917464, dphi_il: -0.390672855457063, bias: 0.8102249439674895}
      stance_knee: {phi_k_st: -0.054484575206939403, dphi_k_st: -0.013056097999910449, bias: 0.08158575548254236}
      swing_knee: {phi_k_sw: 0.15601051813356304, dphi_k_sw: -0.004884690160470608, bias: -0.17614217151597028}
      stance_ankle: {phi_b: 0.07990997830348454, phi_k_st: 0.005098955437151685, phi_a_st: 0.16198013408645712, phi_a_sw: 0.1724259737243735, dphi_t_st: 0.07560714310364677, dphi_il: 0.07687165071522302, dphi_k_st: -0.10195760469690257, dphi_a_st: 0.047289389379776926, dphi_a_sw: 0.018566820102635762, bias: -0.4100175716025043}
      swing_ankle: {phi_a_sw: 0.05019531428207007, dphi_a_sw: 0.15771674058041305, bias: 0.03195002953619512}
      hip_adduction: {phi_a_st: 0.060998116037810614, dphi_a_st: 0.023883891457818957, phi_roll: 0.03150858552819344, phi_yaw: -0.06526582671480131, phi_add: 0.15518124824533222, dphi_roll: 0.3789218879192018, dphi_yaw: 0.06813339419320935, dphi_add: -0.039240105832625986, bias: 0.1630843125338581}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9504241583174746, inter_leg: 1.0581086073394965, stance_knee: 1.0132090900999635, swing_knee: 1.0548037450151344, stance_ankle: 0.9902688897578289, swing_ankle: 0.9099789386440102, hip_adduction: 1.0476704256546148}
    pd_gains:
      upper_body: {kp: 36.74065440786028, kd: 1.0809053706738703}
      inter_leg: {kp: 28.105477869700177, kd: 0.24323729939079883}
      stance_knee: {kp: 39.659233635002536, kd: 1.0810594816699906}
      swing_knee: {kp: 2.5592892408281815, kd: 0.05862645936985883}
      stance_ankle: {kp: 34.28330302008769, kd: 0.42733847511841416}
      swing_ankle: {kp: 6.625891565110394, kd: 0.40277095286889686}
      hip_adduction: {kp: 15.588758164568464, kd: 1.1549427947877584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13577008348754188, phi_a_st: 0.0629746809600953, dphi_b: -0.15063557021942903, dphi_k_st: 0.16764828579630942, dphi_k_sw: 0.08576440367536345, dphi_a_st: 0.04488880270322718, bias: -0.2833390376180365}
      inter_leg: {phi_t_st: 0.19773582180718413, phi_il: -0.07618199742769495, phi_k_st: 0.06217998695311305, phi_k_sw: -0.1331210594035199, phi_a_st: 0.15951629460516945, dphi_il: -0.4011108842848915, bias: 0.8028762449567968}
      stance_knee: {phi_k_st: -0.028368518507406796, dphi_k_st: -0.002220585561934286, bias: 0.046491673054189615}
      swing_knee: {phi_k_sw: 0.1325634488150794, dphi_k_sw: 0.04385160542546648, bias: -0.21831938627409106}
      stance_ankle: {phi_b: 0.0882698556303144, phi_k_st: 0.007759595891332375, phi_a_st: 0.1625074371793758, phi_a_sw: 0.1575797650909248, dphi_t_st: 0.059554328742525385, dphi_il: 0.07639484592258014, dphi_k_st: -0.1053971176333567, dphi_a_st: 0.024739608438706193, dphi_a_sw: 0.043514508584636076, bias: -0.4114146539588735}
      swing_ankle: {phi_a_sw: 0.07032275832079675, dphi_a_sw: 0.17307273710796928, bias: 0.012560110499047001}
      hip_adduction: {phi_a_st: 0.0618225208379592, dphi_a_st: 0.059598730233843204, phi_roll: 0.0548698201940037, phi_yaw: -0.08200804570620221, phi_add: 0.1570295781068285, dphi_roll: 0.3627864258574084, dphi_yaw: 0.12003118612194563, dphi_add: -0.01114452729488317, bias: 0.15830985472592482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9566633757485933, inter_leg: 1.0656017137045466, stance_knee: 1.0511179337367178, swing_knee: 1.0541080433587928, stance_ankle: 0.9561037740528805, swing_ankle: 0.9120977213658648, hip_adduction: 1.0326012230823909}
    pd_gains:
      upper_body: {kp: 36.75585018228979, kd: 1.1223155336440662}
      inter_leg: {kp: 28.15681593137304, kd: 0.24141221292059808}
      stance_knee: {kp: 39.61567166262149, kd: 1.0679397047261419}
      swing_knee: {kp: 2.547940047899809, kd: 0.0456286496084415}
      stance_ankle: {kp: 34.315041965234194, kd: 0.446511113141356}
      swing_ankle: {kp: 6.62106916477586, kd: 0.3868331970122411}
      hip_adduction: {kp: 15.585390095548254, kd: 1.1532658629674304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1396731484793277, phi_a_st: 0.05126640991888067, dphi_b: -0.1606830978233346, dphi_k_st: 0.17592854870629257, dphi_k_sw: 0.06775309389586759, dphi_a_st: 0.052929969376917435, bias: -0.27237396299215766}
      inter_leg: {phi_t_st: 0.19324724402117155, phi_il: -0.07309618247029416, phi_k_st: 0.02866096587988985, phi_k_sw: -0.12194890500523388, phi_a_st: 0.14119751918023318, dphi_il: -0.42406398907428156, bias: 0.8088904322098709}
      stance_knee: {phi_k_st: -0.05203092982658479, dphi_k_st: 0.016721940444375746, bias: 0.041502234664372376}
      swing_knee: {phi_k_sw: 0.147655895656271, dphi_k_sw: 0.033634157963097905, bias: -0.20048113127431863}
      stance_ankle: {phi_b: 0.09627522051933804, phi_k_st: 0.008076382745274885, phi_a_st: 0.15998046886252798, phi_a_sw: 0.13902988394842564, dphi_t_st: 0.0505456510365064, dphi_il: 0.08535452561133508, dphi_k_st: -0.0976819221678456, dphi_a_st: 0.01640396397304295, dphi_a_sw: 0.015349151091162359, bias: -0.40043494040493244}
      swing_ankle: {phi_a_sw: 0.087364123976036, dphi_a_sw: 0.18530576263358517, bias: 0.038247085540525944}
      hip_adduction: {phi_a_st: 0.09139410553398279, dphi_a_st: 0.07616542213576638, phi_roll: 0.05282601156289866, phi_yaw: -0.05781614488455261, phi_add: 0.17106494010577902, dphi_roll: 0.39664404534699693, dphi_yaw: 0.06401118591934252, dphi_add: -0.02039592963756646, bias: 0.1722942433969645}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457886638968718, inter_leg: 1.0483265043108336, stance_knee: 1.0382165317640117, swing_knee: 1.0745496592891697, stance_ankle: 0.9579052653392751, swing_ankle: 0.8960426833069874, hip_adduction: 1.052312669026163}
    pd_gains:
      upper_body: {kp: 36.72877570420711, kd: 1.084741975854661}
      inter_leg: {kp: 28.13925187577734, kd: 0.2397077619578881}
      stance_knee: {kp: 39.60624038560877, kd: 1.0994125803603274}
      swing_knee: {kp: 2.6137952664673683, kd: 0.05879040133001447}
      stance_ankle: {kp: 34.34054863161501, kd: 0.4372529593990347}
      swing_ankle: {kp: 6.634635995336224, kd: 0.41233981122588387}
      hip_adduction: {kp: 15.642184808491148, kd: 1.1306947767538207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10459234327531639, phi_a_st: 0.054474603840865415, dphi_b: -0.1473569172112526, dphi_k_st: 0.1663505445666983, dphi_k_sw: 0.09670087059322321, dphi_a_st: 0.02275103044757537, bias: -0.2840031312779773}
      inter_leg: {phi_t_st: 0.19756231340493657, phi_il: -0.1103546423647064, phi_k_st: 0.05752293675547094, phi_k_sw: -0.13970092020281386, phi_a_st: 0.1652126061447241, dphi_il: -0.40522586916234393, bias: 0.800404970177397}
      stance_knee: {phi_k_st: -0.06430254912904106, dphi_k_st: 0.00406042144360256, bias: 0.04450671720366978}
      swing_knee: {phi_k_sw: 0.136877237434475, dphi_k_sw: 0.029764290715990918, bias: -0.18963344530314738}
      stance_ankle: {phi_b: 0.0810518810091408, phi_k_st: -0.007380251148224074, phi_a_st: 0.14391045536910765, phi_a_sw: 0.12351797895917356, dphi_t_st: 0.06485060194429777, dphi_il: 0.09777896890186034, dphi_k_st: -0.09539060789537426, dphi_a_st: 0.013004100524239046, dphi_a_sw: 0.012546002875792052, bias: -0.3880906308216423}
      swing_ankle: {phi_a_sw: 0.04306326076915677, dphi_a_sw: 0.15609105267101114, bias: 0.03135809828007159}
      hip_adduction: {phi_a_st: 0.10076458534641262, dphi_a_st: 0.04232405116081319, phi_roll: 0.054637730862313, phi_yaw: -0.10352163477007786, phi_add: 0.1655176564453558, dphi_roll: 0.38784322059736737, dphi_yaw: 0.11686667331197423, dphi_add: -0.014869191414067706, bias: 0.20060459076066725}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382704713251355, inter_leg: 1.042103873869351, stance_knee: 0.9940310651886732, swing_knee: 1.0782497791658852, stance_ankle: 0.9941496662034313, swing_ankle: 0.9163628962825286, hip_adduction: 1.0777263207281025}
    pd_gains:
      upper_body: {kp: 36.73755670913519, kd: 1.1064079582338362}
      inter_leg: {kp: 28.147800468740954, kd: 0.24477759355894974}
      stance_knee: {kp: 39.6631250225552, kd: 1.0841018963844022}
      swing_knee: {kp: 2.5798822521378604, kd: 0.03921849316547913}
      stance_ankle: {kp: 34.32983790466645, kd: 0.43351568376693705}
      swing_ankle: {kp: 6.617865335601091, kd: 0.4094005662888482}
      hip_adduction: {kp: 15.635627184646442, kd: 1.1120250344206957}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11987782007683542, phi_a_st: 0.06604074218464637, dphi_b: -0.21614964850171647, dphi_k_st: 0.17413920316356024, dphi_k_sw: 0.07083932554127795, dphi_a_st: 0.03419208790344388, bias: -0.2519807485432006}
      inter_leg: {phi_t_st: 0.20984539246996012, phi_il: -0.09878449439173709, phi_k_st: 0.05613652857515687, phi_k_sw: -0.0966205502774066, phi_a_st: 0.14235672851337772, dphi_il: -0.42152405732279064, bias: 0.8037490055918743}
      stance_knee: {phi_k_st: -0.05301215970200388, dphi_k_st: -0.023162536507590918, bias: 0.04655366727799111}
      swing_knee: {phi_k_sw: 0.1285369375702106, dphi_k_sw: 0.002087101904893484, bias: -0.1736312627862044}
      stance_ankle: {phi_b: 0.08740603052213852, phi_k_st: -0.014662490957662668, phi_a_st: 0.1554002294166167, phi_a_sw: 0.1730738946020979, dphi_t_st: 0.05435340419806431, dphi_il: 0.09704251486192807, dphi_k_st: -0.10818289198152371, dphi_a_st: 0.0395308796372055, dphi_a_sw: 0.02924311081134869, bias: -0.42288690280610464}
      swing_ankle: {phi_a_sw: 0.0321094196819278, dphi_a_sw: 0.20286546562412278, bias: 0.023020724639395487}
      hip_adduction: {phi_a_st: 0.07377535706177654, dphi_a_st: 0.05603394504925039, phi_roll: 0.08123273048802683, phi_yaw: -0.07776743378954697, phi_add: 0.14855357714364914, dphi_roll: 0.3767397868127548, dphi_yaw: 0.08968047775376557, dphi_add: -0.017356952535884533, bias: 0.1800761980707481}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9530404004500405, inter_leg: 1.0317647744975338, stance_knee: 1.0097985177426811, swing_knee: 1.0603821038041998, stance_ankle: 1.008448363751704, swing_ankle: 0.9315797181941843, hip_adduction: 1.042079413756777}
    pd_gains:
      upper_body: {kp: 36.742602192568036, kd: 1.1277917791072636}
      inter_leg: {kp: 28.17695416680441, kd: 0.24737774972772603}
      stance_knee: {kp: 39.60332709991709, kd: 1.0900378051815462}
      swing_knee: {kp: 2.5561526633263307, kd: 0.04862091697308287}
      stance_ankle: {kp: 34.3351292429764, kd: 0.4195009862223683}
      swing_ankle: {kp: 6.617442694609772, kd: 0.3524956429247142}
      hip_adduction: {kp: 15.638858120593907, kd: 1.165047981452489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1309989806026131, phi_a_st: 0.06433419924734833, dphi_b: -0.15565158872100318, dphi_k_st: 0.16749788773080393, dphi_k_sw: 0.074203456270305, dphi_a_st: 0.03605324818676636, bias: -0.25087690610346003}
      inter_leg: {phi_t_st: 0.2064235439727307, phi_il: -0.07981106752562303, phi_k_st: 0.043332185818273604, phi_k_sw: -0.11984200494752953, phi_a_st: 0.13169740010250383, dphi_il: -0.3931195413860515, bias: 0.8129206126050185}
      stance_knee: {phi_k_st: -0.04749029816299962, dphi_k_st: -0.005634772752834728, bias: 0.049761532778601146}
      swing_knee: {phi_k_sw: 0.1684192179624688, dphi_k_sw: 0.015224190652127528, bias: -0.1720413780171062}
      stance_ankle: {phi_b: 0.10275140423350206, phi_k_st: 0.010237195342799385, phi_a_st: 0.15476999140100556, phi_a_sw: 0.15729588640924877, dphi_t_st: 0.06841551999693682, dphi_il: 0.09218757711409052, dphi_k_st: -0.08307851942099725, dphi_a_st: 0.03521811734655659, dphi_a_sw: 0.026085973110937948, bias: -0.4036565149661703}
      swing_ankle: {phi_a_sw: 0.02247821910745767, dphi_a_sw: 0.15259703648592796, bias: 0.036936617762945795}
      hip_adduction: {phi_a_st: 0.10117533283102893, dphi_a_st: 0.0351176167408703, phi_roll: 0.05760634508701123, phi_yaw: -0.08214400622647844, phi_add: 0.13957667655507788, dphi_roll: 0.39976425238740326, dphi_yaw: 0.055748835494215575, dphi_add: -0.022885941306398924, bias: 0.15282594085001444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9366190920798789, inter_leg: 1.0461058355172164, stance_knee: 1.0378472594922747, swing_knee: 1.0369184522536166, stance_ankle: 0.9851394743025622, swing_ankle: 0.9153844975560805, hip_adduction: 1.0708947626958176}
    pd_gains:
      upper_body: {kp: 36.731693793550896, kd: 1.1194424207676585}
      inter_leg: {kp: 28.164095959374208, kd: 0.243570533712496}
      stance_knee: {kp: 39.65588755116925, kd: 1.076287606329823}
      swing_knee: {kp: 2.626903132721876, kd: 0.06320982669186044}
      stance_ankle: {kp: 34.32941091106043, kd: 0.43432796194286577}
      swing_ankle: {kp: 6.621465844537051, kd: 0.4117031771811933}
      hip_adduction: {kp: 15.625516842177573, kd: 1.11090463769935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10799791800617918, phi_a_st: 0.055656927795369154, dphi_b: -0.15669091887922243, dphi_k_st: 0.18292190254073767, dphi_k_sw: 0.06561896588742445, dphi_a_st: -0.0030252207592305017, bias: -0.2776982410810869}
      inter_leg: {phi_t_st: 0.2151115687252566, phi_il: -0.08469408632306615, phi_k_st: 0.05342440629152559, phi_k_sw: -0.1364299436198546, phi_a_st: 0.13541041069378815, dphi_il: -0.42892430765196277, bias: 0.795669517137733}
      stance_knee: {phi_k_st: -0.052642085762076456, dphi_k_st: -0.03108729444152381, bias: 0.038554528210914984}
      swing_knee: {phi_k_sw: 0.13693187899916878, dphi_k_sw: -0.0037557389313512806, bias: -0.17259886057678886}
      stance_ankle: {phi_b: 0.07590211254715497, phi_k_st: -0.014597242695113791, phi_a_st: 0.13907501302481573, phi_a_sw: 0.1566392306694296, dphi_t_st: 0.06049918271802935, dphi_il: 0.09523664212029785, dphi_k_st: -0.09121823194122206, dphi_a_st: 0.03035832628533163, dphi_a_sw: 0.04398132882130464, bias: -0.41288050295849554}
      swing_ankle: {phi_a_sw: 0.03948702963697312, dphi_a_sw: 0.19035069050289546, bias: 0.019626293141967923}
      hip_adduction: {phi_a_st: 0.0706381599944556, dphi_a_st: 0.05063859828711404, phi_roll: 0.08710714576392672, phi_yaw: -0.07596692532347216, phi_add: 0.15275133176048747, dphi_roll: 0.3425729680086886, dphi_yaw: 0.07933830520383925, dphi_add: 0.001391694324263274, bias: 0.1644859031436601}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9628211212681762, inter_leg: 1.044967580152064, stance_knee: 1.0518748022796123, swing_knee: 1.0410341333870905, stance_ankle: 0.9963289634118756, swing_ankle: 0.9228855487944997, hip_adduction: 1.028590889759927}
    pd_gains:
      upper_body: {kp: 36.77254082034202, kd: 1.1192391285188006}
      inter_leg: {kp: 28.119973959033683, kd: 0.25003862881474315}
      stance_knee: {kp: 39.600049640848155, kd: 1.094900316648694}
      swing_knee: {kp: 2.572925650908426, kd: 0.044071226547309876}
      stance_ankle: {kp: 34.32804127921928, kd: 0.4243974931437455}
      swing_ankle: {kp: 6.6080466495365275, kd: 0.408761049194045}
      hip_adduction: {kp: 15.63927338738681, kd: 1.1212864955312463}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12083768984053958, phi_a_st: 0.07429323561070196, dphi_b: -0.20654722749764737, dphi_k_st: 0.1439170226506992, dphi_k_sw: 0.08470779319510077, dphi_a_st: 0.044452942973323244, bias: -0.28309449993023883}
      inter_leg: {phi_t_st: 0.2102008565562519, phi_il: -0.09819354814973942, phi_k_st: 0.03946519443836923, phi_k_sw: -0.10548248832476918, phi_a_st: 0.14635720745712835, dphi_il: -0.4218306824401569, bias: 0.8127025927377302}
      stance_knee: {phi_k_st: -0.061056435127280116, dphi_k_st: -0.022966278560284333, bias: 0.029005746985952374}
      swing_knee: {phi_k_sw: 0.13782017660784254, dphi_k_sw: -0.002459327786308745, bias: -0.20136549810978893}
      stance_ankle: {phi_b: 0.07810174839040428, phi_k_st: 0.00609627810507349, phi_a_st: 0.15561899597717016, phi_a_sw: 0.1774442743901276, dphi_t_st: 0.06189024218227434, dphi_il: 0.09892691615760765, dphi_k_st: -0.1123662163614841, dphi_a_st: 0.024518646158885722, dphi_a_sw: 0.03565645221676602, bias: -0.41763494743195906}
      swing_ankle: {phi_a_sw: 0.0513010262738294, dphi_a_sw: 0.13321559615552594, bias: 0.027813036376965538}
      hip_adduction: {phi_a_st: 0.07179867370042894, dphi_a_st: 0.01762786987264571, phi_roll: 0.04821706288031572, phi_yaw: -0.06951074158563048, phi_add: 0.14837137653622115, dphi_roll: 0.3503332942857603, dphi_yaw: 0.07709416200569612, dphi_add: -0.021738844339870295, bias: 0.169689119661343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356739500593391, inter_leg: 1.0361361523581778, stance_knee: 1.017403963638159, swing_knee: 1.0834789474296762, stance_ankle: 0.9468840863391216, swing_ankle: 0.9144928649732665, hip_adduction: 1.0615083772610292}
    pd_gains:
      upper_body: {kp: 36.74762168482747, kd: 1.0902820128658355}
      inter_leg: {kp: 28.138925160564543, kd: 0.26625301705103527}
      stance_knee: {kp: 39.626189067001214, kd: 1.1262936183430932}
      swing_knee: {kp: 2.6213499811537813, kd: 0.06256064361415214}
      stance_ankle: {kp: 34.329688315840166, kd: 0.4125119158886741}
      swing_ankle: {kp: 6.62201369746816, kd: 0.4099133727962494}
      hip_adduction: {kp: 15.64176998274313, kd: 1.1035234932482667}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12228579537254294, phi_a_st: 0.06111383565397065, dphi_b: -0.1480050890732209, dphi_k_st: 0.17134203310634394, dphi_k_sw: 0.07491551693188175, dphi_a_st: -0.0024535083852649576, bias: -0.25628066518108256}
      inter_leg: {phi_t_st: 0.2202370646283425, phi_il: -0.08762921701257342, phi_k_st: 0.047787576918734566, phi_k_sw: -0.0944872170747755, phi_a_st: 0.10497937951672467, dphi_il: -0.36590532867783576, bias: 0.7899816193852015}
      stance_knee: {phi_k_st: -0.05121914990709606, dphi_k_st: -0.020988226805113933, bias: 0.05342498420179402}
      swing_knee: {phi_k_sw: 0.15032120274427316, dphi_k_sw: 0.053988204780007445, bias: -0.24161031848375142}
      stance_ankle: {phi_b: 0.08494985860647958, phi_k_st: 0.000666310954144449, phi_a_st: 0.12883471124562076, phi_a_sw: 0.13674182051822856, dphi_t_st: 0.06278548164545272, dphi_il: 0.09544873959246448, dphi_k_st: -0.08177100914405816, dphi_a_st: 0.03160056604942113, dphi_a_sw: 0.020292684206844665, bias: -0.44176209639571445}
      swing_ankle: {phi_a_sw: 0.05788888498964762, dphi_a_sw: 0.18138270774729648, bias: 0.012013566005159597}
      hip_adduction: {phi_a_st: 0.0779354048219741, dphi_a_st: 0.013489647360245032, phi_roll: 0.05629132842865202, phi_yaw: -0.06890345007013927, phi_add: 0.18006861589376494, dphi_roll: 0.3869164969982793, dphi_yaw: 0.0774678000759145, dphi_add: -0.027316848275434298, bias: 0.16580256566386453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938634328242118, inter_leg: 1.047539477255996, stance_knee: 0.9988466339233785, swing_knee: 1.0741209647833594, stance_ankle: 0.9738653639303866, swing_ankle: 0.9148602590730651, hip_adduction: 1.0329027257849885}
    pd_gains:
      upper_body: {kp: 36.73431961729662, kd: 1.071806746945405}
      inter_leg: {kp: 28.133920989810562, kd: 0.2487553831677545}
      stance_knee: {kp: 39.639481185050755, kd: 1.0845661896532979}
      swing_knee: {kp: 2.6218585211369665, kd: 0.05477116150534946}
      stance_ankle: {kp: 34.32497508682893, kd: 0.4260586992657281}
      swing_ankle: {kp: 6.628966245619097, kd: 0.38076511329140095}
      hip_adduction: {kp: 15.645729186691451, kd: 1.1081726802129184}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12112946483415676, phi_a_st: 0.046522834065556566, dphi_b: -0.14660124395925045, dphi_k_st: 0.17057361195983892, dphi_k_sw: 0.06917865115615784, dphi_a_st: 0.0017712451598852733, bias: -0.2604960000865496}
      inter_leg: {phi_t_st: 0.2083252949592524, phi_il: -0.09026004532077722, phi_k_st: 0.05080375618821306, phi_k_sw: -0.13340720138003384, phi_a_st: 0.1474830592910701, dphi_il: -0.42990941238097596, bias: 0.7990454864942357}
      stance_knee: {phi_k_st: -0.055988206664718175, dphi_k_st: -0.025301736014932477, bias: 0.0594453041035032}
      swing_knee: {phi_k_sw: 0.14350256119459665, dphi_k_sw: 0.003116259166748029, bias: -0.17853351674645138}
      stance_ankle: {phi_b: 0.08227579376404426, phi_k_st: -0.01926470180411903, phi_a_st: 0.16029000330000398, phi_a_sw: 0.13382266363026063, dphi_t_st: 0.056511683911279885, dphi_il: 0.09314656694743295, dphi_k_st: -0.1164829573394027, dphi_a_st: 0.043707030072205166, dphi_a_sw: 0.033865375907407125, bias: -0.41517870808478957}
      swing_ankle: {phi_a_sw: 0.022655020361836177, dphi_a_sw: 0.19863907191299143, bias: 0.018751391933230725}
      hip_adduction: {phi_a_st: 0.07651666910919269, dphi_a_st: 0.048749125382537825, phi_roll: 0.07875743019162962, phi_yaw: -0.08865165967872043, phi_add: 0.17142437697935223, dphi_roll: 0.38143884482175566, dphi_yaw: 0.07938876087695056, dphi_add: -0.01952812110774648, bias: 0.17351088107838145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546933060857942, inter_leg: 1.0560375304074516, stance_knee: 1.0046734527543504, swing_knee: 1.0559903349682858, stance_ankle: 0.9905006808387377, swing_ankle: 0.9250312618237512, hip_adduction: 1.0150259481174504}
    pd_gains:
      upper_body: {kp: 36.736741681263176, kd: 1.1075010090498298}
      inter_leg: {kp: 28.155834352816445, kd: 0.2495132203205784}
      stance_knee: {kp: 39.59321780590414, kd: 1.0920521765921984}
      swing_knee: {kp: 2.612830355345713, kd: 0.05772922983850616}
      stance_ankle: {kp: 34.332621667030494, kd: 0.4307087479067938}
      swing_ankle: {kp: 6.616163854631065, kd: 0.37393533286270525}
      hip_adduction: {kp: 15.616870113328146, kd: 1.1518847336888047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.099182299374895, phi_a_st: 0.05518269143940638, dphi_b: -0.17374841227132404, dphi_k_st: 0.1575219130713827, dphi_k_sw: 0.0638796326646227, dphi_a_st: 0.03417737236812901, bias: -0.26849499639438995}
      inter_leg: {phi_t_st: 0.20227016143544654, phi_il: -0.08811487115409858, phi_k_st: 0.05062745293497713, phi_k_sw: -0.12113351426348679, phi_a_st: 0.13923300716943557, dphi_il: -0.3895258213949141, bias: 0.7995037571726533}
      stance_knee: {phi_k_st: -0.04042649344808215, dphi_k_st: -0.02365325147004048, bias: 0.03656220149565937}
      swing_knee: {phi_k_sw: 0.1597291034795068, dphi_k_sw: 0.019569127382425597, bias: -0.1881787727131165}
      stance_ankle: {phi_b: 0.08878036277819341, phi_k_st: 0.017980560499297357, phi_a_st: 0.17039048691356368, phi_a_sw: 0.16428581096369274, dphi_t_st: 0.05697742450129199, dphi_il: 0.07757297391711201, dphi_k_st: -0.1061118426785246, dphi_a_st: 0.0376278081365394, dphi_a_sw: 0.03842007992643641, bias: -0.4190312862696194}
      swing_ankle: {phi_a_sw: 0.009283436288737125, dphi_a_sw: 0.18252455787495986, bias: 0.020912747236811406}
      hip_adduction: {phi_a_st: 0.06382281705714274, dphi_a_st: 0.054649432963401044, phi_roll: 0.05036549798838065, phi_yaw: -0.08444043609012619, phi_add: 0.16061585892623378, dphi_roll: 0.38308180319319035, dphi_yaw: 0.06682403204826413, dphi_add: -0.01307794612503441, bias: 0.18865595889758024}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9492903217550551, inter_leg: 1.0553847074598532, stance_knee: 0.985857968063338, swing_knee: 1.0641291579668306, stance_ankle: 0.9785168193116326, swing_ankle: 0.9231468498798435, hip_adduction: 1.0150237194589071}
    pd_gains:
      upper_body: {kp: 36.76713778955433, kd: 1.0981525090927597}
      inter_leg: {kp: 28.121972966882858, kd: 0.25659286079180044}
      stance_knee: {kp: 39.620458498227535, kd: 1.0690681590370001}
      swing_knee: {kp: 2.618744496401076, kd: 0.0615884332151396}
      stance_ankle: {kp: 34.30483858630847, kd: 0.44273098825243823}
      swing_ankle: {kp: 6.614218074025374, kd: 0.3736168713018333}
      hip_adduction: {kp: 15.64844136967657, kd: 1.1516456393694816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0999378154428579, phi_a_st: 0.054580758094727885, dphi_b: -0.15565711392416393, dphi_k_st: 0.1339943340308131, dphi_k_sw: 0.08695344055290999, dphi_a_st: 0.004119131835599183, bias: -0.25338838296035365}
      inter_leg: {phi_t_st: 0.21174331793153947, phi_il: -0.06539282615140572, phi_k_st: 0.046668427453592724, phi_k_sw: -0.14376975904343434, phi_a_st: 0.15823095415503735, dphi_il: -0.4330072355356263, bias: 0.7783898045105648}
      stance_knee: {phi_k_st: -0.049866111613455714, dphi_k_st: -0.04272006132138762, bias: 0.029313806814046175}
      swing_knee: {phi_k_sw: 0.14522701677015645, dphi_k_sw: 0.03166358294279192, bias: -0.2053179993991561}
      stance_ankle: {phi_b: 0.08662934763915249, phi_k_st: 0.002700766285285877, phi_a_st: 0.145433557510835, phi_a_sw: 0.12544637734908168, dphi_t_st: 0.06082234517300449, dphi_il: 0.10529928634622633, dphi_k_st: -0.08666667301522223, dphi_a_st: 0.022571764916943595, dphi_a_sw: 0.029311787547257724, bias: -0.38905508629630625}
      swing_ankle: {phi_a_sw: 0.04457024826399053, dphi_a_sw: 0.1364097297196131, bias: -0.0041196516884620445}
      hip_adduction: {phi_a_st: 0.043575749531894685, dphi_a_st: 0.027470870880751307, phi_roll: 0.04283480798014645, phi_yaw: -0.09753672030844114, phi_add: 0.17700495793750326, dphi_roll: 0.3650945875687045, dphi_yaw: 0.0781150948734983, dphi_add: 0.007427852429058207, bias: 0.15043172673609873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9755353478219133, inter_leg: 1.0336192331169045, stance_knee: 1.0406886360456349, swing_knee: 1.034720944375365, stance_ankle: 0.9828791931180728, swing_ankle: 0.916579153546604, hip_adduction: 1.0374741026690975}
    pd_gains:
      upper_body: {kp: 36.730643702932504, kd: 1.0907010131039565}
      inter_leg: {kp: 28.142951118599015, kd: 0.26029323866134507}
      stance_knee: {kp: 39.646232212620156, kd: 1.0899179800827188}
      swing_knee: {kp: 2.6169139527557235, kd: 0.04688644721242694}
      stance_ankle: {kp: 34.341149679952174, kd: 0.4182000511432501}
      swing_ankle: {kp: 6.610790786483219, kd: 0.3898624094609148}
      hip_adduction: {kp: 15.620440028836493, kd: 1.106032758479535}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1143688786719068, phi_a_st: 0.06826272846242394, dphi_b: -0.16625866332760794, dphi_k_st: 0.15584066535940547, dphi_k_sw: 0.08410582627316805, dphi_a_st: -0.00482829521866597, bias: -0.28655002700975}
      inter_leg: {phi_t_st: 0.20312505999423933, phi_il: -0.08229714314175446, phi_k_st: 0.04657450125850611, phi_k_sw: -0.12703825046426084, phi_a_st: 0.11248328539829139, dphi_il: -0.3761689341164442, bias: 0.7958330887950906}
      stance_knee: {phi_k_st: -0.05805701329809666, dphi_k_st: -0.04938759878493621, bias: 0.05721476427254283}
      swing_knee: {phi_k_sw: 0.1333323981191629, dphi_k_sw: 0.05470800154472976, bias: -0.23591195313181795}
      stance_ankle: {phi_b: 0.07635294449659419, phi_k_st: 0.013830870955405299, phi_a_st: 0.15467351310757071, phi_a_sw: 0.1601891731205014, dphi_t_st: 0.06047683023260974, dphi_il: 0.09946635422561419, dphi_k_st: -0.12353110311880455, dphi_a_st: 0.03497508875696817, dphi_a_sw: 0.03115652449719653, bias: -0.41683382695719945}
      swing_ankle: {phi_a_sw: 0.060493790067228596, dphi_a_sw: 0.1907671609250613, bias: 0.028076568987170557}
      hip_adduction: {phi_a_st: 0.04645623021288645, dphi_a_st: 0.023855009181247395, phi_roll: 0.043044343905070656, phi_yaw: -0.08684664013330465, phi_add: 0.174442374241321, dphi_roll: 0.35809680130615307, dphi_yaw: 0.07149152906399896, dphi_add: 0.025210317554938994, bias: 0.16486645883348358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9508377654188811, inter_leg: 1.0551746383299327, stance_knee: 1.0320517382461865, swing_knee: 1.0454824276899866, stance_ankle: 0.9527102161985994, swing_ankle: 0.9040728371132379, hip_adduction: 1.0231037168802075}
    pd_gains:
      upper_body: {kp: 36.75776162829405, kd: 1.1219893968331027}
      inter_leg: {kp: 28.152239025793016, kd: 0.26279148962262444}
      stance_knee: {kp: 39.632873773205105, kd: 1.1026783473067054}
      swing_knee: {kp: 2.622058184900378, kd: 0.05753386263322146}
      stance_ankle: {kp: 34.321811295567734, kd: 0.4277998419613719}
      swing_ankle: {kp: 6.63354955920954, kd: 0.4080080628308964}
      hip_adduction: {kp: 15.666561787373945, kd: 1.1247068443353254}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10130665044031398, phi_a_st: 0.06449380635785602, dphi_b: -0.17365774690438537, dphi_k_st: 0.1477060167265396, dphi_k_sw: 0.0731206555578199, dphi_a_st: 0.03755238162235998, bias: -0.27688224223152375}
      inter_leg: {phi_t_st: 0.18781550994352986, phi_il: -0.11127466392474973, phi_k_st: 0.05090364348927215, phi_k_sw: -0.13116218519133466, phi_a_st: 0.1462468723864974, dphi_il: -0.41194406098582853, bias: 0.8291678690322433}
      stance_knee: {phi_k_st: -0.060381434515983094, dphi_k_st: -0.007975676257507076, bias: 0.03378113686343299}
      swing_knee: {phi_k_sw: 0.1285948314178454, dphi_k_sw: 0.025857858197069296, bias: -0.23664086758717637}
      stance_ankle: {phi_b: 0.09814578072978909, phi_k_st: 0.000555034862914144, phi_a_st: 0.1375029447044147, phi_a_sw: 0.14430431234296714, dphi_t_st: 0.0615996192352648, dphi_il: 0.09098377860578485, dphi_k_st: -0.08589693668499628, dphi_a_st: 0.0323340851507644, dphi_a_sw: 0.03162309570999523, bias: -0.40105860930813336}
      swing_ankle: {phi_a_sw: 0.0773197259333836, dphi_a_sw: 0.1735933934446095, bias: -0.0035141353575046073}
      hip_adduction: {phi_a_st: 0.10285255469047966, dphi_a_st: 0.044888696882723, phi_roll: 0.06688279878291001, phi_yaw: -0.09782144619248127, phi_add: 0.15378705632921932, dphi_roll: 0.3892632303455007, dphi_yaw: 0.0930326872624631, dphi_add: -0.019278127458011912, bias: 0.20839270042592878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9555405595320393, inter_leg: 1.045602895475348, stance_knee: 1.0465166594994144, swing_knee: 1.0669788511026856, stance_ankle: 0.986789343838457, swing_ankle: 0.9345158878683799, hip_adduction: 1.0371931196897226}
    pd_gains:
      upper_body: {kp: 36.769011237380596, kd: 1.121500810983305}
      inter_leg: {kp: 28.157001894085106, kd: 0.24918326367721602}
      stance_knee: {kp: 39.61606038851178, kd: 1.074095118248409}
      swing_knee: {kp: 2.5593823519540075, kd: 0.03216408588248182}
      stance_ankle: {kp: 34.32783871999473, kd: 0.4357462481029975}
      swing_ankle: {kp: 6.625888863682907, kd: 0.41086294901269754}
      hip_adduction: {kp: 15.664615966340005, kd: 1.1163439925171181}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10073157144545182, phi_a_st: 0.07020079035582574, dphi_b: -0.1760424386405245, dphi_k_st: 0.13264238516191432, dphi_k_sw: 0.07753794933699415, dphi_a_st: 0.04105295677293856, bias: -0.2805957783574036}
      inter_leg: {phi_t_st: 0.17851492875283873, phi_il: -0.11186337367277921, phi_k_st: 0.037853027875859965, phi_k_sw: -0.11947891587204928, phi_a_st: 0.14587019146476465, dphi_il: -0.42473548429206853, bias: 0.7848030090001559}
      stance_knee: {phi_k_st: -0.04558431528845274, dphi_k_st: 0.0153650144907943, bias: 0.03181239536637368}
      swing_knee: {phi_k_sw: 0.14344013283123627, dphi_k_sw: 0.03662390645849923, bias: -0.18936556707241195}
      stance_ankle: {phi_b: 0.09368252962704401, phi_k_st: 0.014538993237884691, phi_a_st: 0.1429395535115785, phi_a_sw: 0.14349218624498075, dphi_t_st: 0.07205843220319387, dphi_il: 0.09890949037824738, dphi_k_st: -0.10064299272504108, dphi_a_st: 0.02671339509167404, dphi_a_sw: 0.0273009112371029, bias: -0.4073055193691955}
      swing_ankle: {phi_a_sw: 0.07653278910999457, dphi_a_sw: 0.17724741937425598, bias: 0.004572147114320059}
      hip_adduction: {phi_a_st: 0.1009249096562794, dphi_a_st: 0.03448022007449304, phi_roll: 0.04360355751116364, phi_yaw: -0.047551950848559406, phi_add: 0.17115816498021622, dphi_roll: 0.40114088660268316, dphi_yaw: 0.07610032610489828, dphi_add: -0.015943283388371143, bias: 0.1704167036017594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515662027434856, inter_leg: 1.038228993106225, stance_knee: 1.0488425347656694, swing_knee: 1.0368353524768537, stance_ankle: 0.9924012933171714, swing_ankle: 0.9222060941509426, hip_adduction: 1.0443254489512632}
    pd_gains:
      upper_body: {kp: 36.73640750198527, kd: 1.1162833074126999}
      inter_leg: {kp: 28.147223213323365, kd: 0.26867122496872786}
      stance_knee: {kp: 39.64824561910009, kd: 1.1015949008645853}
      swing_knee: {kp: 2.6174357898686886, kd: 0.05687832860587669}
      stance_ankle: {kp: 34.326056931284334, kd: 0.4142747720980309}
      swing_ankle: {kp: 6.618212891397272, kd: 0.39131643516743075}
      hip_adduction: {kp: 15.647992909889075, kd: 1.1051128125155572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10599520811856318, phi_a_st: 0.050404969397194826, dphi_b: -0.1473361012932534, dphi_k_st: 0.17049092481105968, dphi_k_sw: 0.07240939910567214, dphi_a_st: -0.003741427472528984, bias: -0.2832654344826636}
      inter_leg: {phi_t_st: 0.18992666182746826, phi_il: -0.10350559809496883, phi_k_st: 0.0426715910316406, phi_k_sw: -0.1376753160120195, phi_a_st: 0.1465718937289413, dphi_il: -0.4272569062570371, bias: 0.7975455500193305}
      stance_knee: {phi_k_st: -0.061314725596550164, dphi_k_st: 0.002463446621725013, bias: 0.0429868380679045}
      swing_knee: {phi_k_sw: 0.16637206958120057, dphi_k_sw: 0.05535673585605345, bias: -0.2195391567463124}
      stance_ankle: {phi_b: 0.09947321040634435, phi_k_st: 0.0071189082101035875, phi_a_st: 0.13699956101006788, phi_a_sw: 0.1731387159378841, dphi_t_st: 0.06321206709857263, dphi_il: 0.09371770809149416, dphi_k_st: -0.08115991212556525, dphi_a_st: 0.025524157760840084, dphi_a_sw: 0.045395658058368815, bias: -0.41536772999957006}
      swing_ankle: {phi_a_sw: 0.08104863002700192, dphi_a_sw: 0.1822552286458374, bias: 0.026125821716990315}
      hip_adduction: {phi_a_st: 0.04894801632104098, dphi_a_st: 0.02034518122571545, phi_roll: 0.0615913698052153, phi_yaw: -0.08602385387678343, phi_add: 0.17975199689858826, dphi_roll: 0.38952565233260106, dphi_yaw: 0.07957742460359062, dphi_add: -0.01824294661054826, bias: 0.16314160498015692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426747096976287, inter_leg: 1.0694581169868393, stance_knee: 1.0498907411922327, swing_knee: 1.0635690227147592, stance_ankle: 0.987497581976424, swing_ankle: 0.9199274049427768, hip_adduction: 1.0395700151018237}
    pd_gains:
      upper_body: {kp: 36.730643702932504, kd: 1.0907010131039565}
      inter_leg: {kp: 28.142951118599015, kd: 0.22471294359046196}
      stance_knee: {kp: 39.60341513523029, kd: 1.0876682068379486}
      swing_knee: {kp: 2.547897402624664, kd: 0.06168682566503891}
      stance_ankle: {kp: 34.32344515027366, kd: 0.4368372261087949}
      swing_ankle: {kp: 6.613602470280811, kd: 0.40797545480386105}
      hip_adduction: {kp: 15.620440028836493, kd: 1.1366638868230796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14085197912533617, phi_a_st: 0.05277973303720655, dphi_b: -0.16592099957884196, dphi_k_st: 0.1963108815645566, dphi_k_sw: 0.07570975646680501, dphi_a_st: 0.027049883198111475, bias: -0.28655002700975}
      inter_leg: {phi_t_st: 0.19248985941008145, phi_il: -0.08295909117233033, phi_k_st: 0.030389507332961207, phi_k_sw: -0.12381767146175982, phi_a_st: 0.11248328539829139, dphi_il: -0.42929711887102123, bias: 0.8184078106685957}
      stance_knee: {phi_k_st: -0.04369336870085907, dphi_k_st: 0.009138866683271676, bias: 0.048357115120575826}
      swing_knee: {phi_k_sw: 0.12300257020876448, dphi_k_sw: 0.027434042688434072, bias: -0.23591195313181795}
      stance_ankle: {phi_b: 0.10196638371858786, phi_k_st: 0.007951860299519933, phi_a_st: 0.14846297752763365, phi_a_sw: 0.17308994909369965, dphi_t_st: 0.06047683023260974, dphi_il: 0.08493496181427697, dphi_k_st: -0.09207565073159073, dphi_a_st: 0.024598803717679127, dphi_a_sw: 0.0197481946013478, bias: -0.3985799241170258}
      swing_ankle: {phi_a_sw: 0.02444120027115719, dphi_a_sw: 0.18970713238402123, bias: 0.032003869643511484}
      hip_adduction: {phi_a_st: 0.09916386534328367, dphi_a_st: 0.018676254763760013, phi_roll: 0.06534149889540793, phi_yaw: -0.06010856260190136, phi_add: 0.16334823019863942, dphi_roll: 0.34185220015757717, dphi_yaw: 0.09051018692558954, dphi_add: -0.020966849713989485, bias: 0.1642343443164081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406647346145037, inter_leg: 1.0805396528380462, stance_knee: 1.0171363228922852, swing_knee: 1.0262647220407546, stance_ankle: 0.9844838536635622, swing_ankle: 0.9257507082740422, hip_adduction: 1.048374174756821}
    pd_gains:
      upper_body: {kp: 36.782716500793306, kd: 1.0837906749251809}
      inter_leg: {kp: 28.137397561922523, kd: 0.2343399009461268}
      stance_knee: {kp: 39.65087211200073, kd: 1.094136257644804}
      swing_knee: {kp: 2.5838726773588823, kd: 0.0591871362265013}
      stance_ankle: {kp: 34.318129110485394, kd: 0.4203251623316656}
      swing_ankle: {kp: 6.61096121037906, kd: 0.3830165611134404}
      hip_adduction: {kp: 15.617044983091786, kd: 1.113712482449103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10589590184520602, phi_a_st: 0.06236978659287799, dphi_b: -0.17443836491181858, dphi_k_st: 0.15338258542207267, dphi_k_sw: 0.087087209780101, dphi_a_st: 0.03407958419527443, bias: -0.2622456762562153}
      inter_leg: {phi_t_st: 0.20176159930200244, phi_il: -0.0902505161634652, phi_k_st: 0.04769838805844786, phi_k_sw: -0.11148641521977454, phi_a_st: 0.15068315296429668, dphi_il: -0.4342925091945809, bias: 0.8027242898920416}
      stance_knee: {phi_k_st: -0.02836378560593498, dphi_k_st: -0.02837052524040859, bias: 0.04631172912433426}
      swing_knee: {phi_k_sw: 0.1274998316447424, dphi_k_sw: 0.005400931777220998, bias: -0.24787322240367773}
      stance_ankle: {phi_b: 0.08357174850019498, phi_k_st: 0.00960308214683293, phi_a_st: 0.16470982567882014, phi_a_sw: 0.15243303581564507, dphi_t_st: 0.06322629373818343, dphi_il: 0.10294862120301652, dphi_k_st: -0.09552165422244895, dphi_a_st: 0.02532003943708215, dphi_a_sw: 0.04055531279533085, bias: -0.41558021925567007}
      swing_ankle: {phi_a_sw: 0.040405982265271125, dphi_a_sw: 0.1659792174536453, bias: 0.02178302203214391}
      hip_adduction: {phi_a_st: 0.03918732197978764, dphi_a_st: 0.010308167934646548, phi_roll: 0.05555611756119929, phi_yaw: -0.06968619281859818, phi_add: 0.17995184687913973, dphi_roll: 0.3676932249474931, dphi_yaw: 0.08784515189729342, dphi_add: -0.015010847436280401, bias: 0.16860688551140604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372059029600717, inter_leg: 1.0561661870393109, stance_knee: 0.9990307994701412, swing_knee: 1.059786282796588, stance_ankle: 0.9858483260678198, swing_ankle: 0.8814791562474827, hip_adduction: 1.019031859245182}
    pd_gains:
      upper_body: {kp: 36.736199794866835, kd: 1.082401793501185}
      inter_leg: {kp: 28.14021949484129, kd: 0.2443998268013996}
      stance_knee: {kp: 39.61180373292556, kd: 1.0800679538655868}
      swing_knee: {kp: 2.6189054293658107, kd: 0.055058504533872586}
      stance_ankle: {kp: 34.33901701167386, kd: 0.42912233488207824}
      swing_ankle: {kp: 6.620211880323347, kd: 0.365924874890086}
      hip_adduction: {kp: 15.571972890451365, kd: 1.106885424107816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13346545837625715, phi_a_st: 0.045116055291534944, dphi_b: -0.17312687643600472, dphi_k_st: 0.15643857086226567, dphi_k_sw: 0.08368556384585245, dphi_a_st: 0.03522078363063756, bias: -0.28347490811705517}
      inter_leg: {phi_t_st: 0.20401657622046324, phi_il: -0.07553862765351543, phi_k_st: 0.06445901706338618, phi_k_sw: -0.12054582448879839, phi_a_st: 0.15148284976731502, dphi_il: -0.4274292777250732, bias: 0.7919660713976219}
      stance_knee: {phi_k_st: -0.050227886126336684, dphi_k_st: -0.015347579850653636, bias: 0.07489912739280365}
      swing_knee: {phi_k_sw: 0.1676978282876667, dphi_k_sw: -0.002486366034882808, bias: -0.18689802193221638}
      stance_ankle: {phi_b: 0.1193251992656252, phi_k_st: 0.01921075926256674, phi_a_st: 0.1663910460179689, phi_a_sw: 0.1677814123455597, dphi_t_st: 0.06015562541502094, dphi_il: 0.09505370856585368, dphi_k_st: -0.07377932762282106, dphi_a_st: 0.021006570860606023, dphi_a_sw: 0.03261050540515211, bias: -0.4134163359340661}
      swing_ankle: {phi_a_sw: 0.04575931523610281, dphi_a_sw: 0.18336349430502813, bias: 0.03511464980491891}
      hip_adduction: {phi_a_st: 0.06504355787453484, dphi_a_st: 0.051846154089461645, phi_roll: 0.06392384846448326, phi_yaw: -0.08531387620315922, phi_add: 0.17420516353549037, dphi_roll: 0.38789704299069366, dphi_yaw: 0.06950522184098605, dphi_add: 0.0015291972059506536, bias: 0.17126911163260986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9448752878564309, inter_leg: 1.0315746764545675, stance_knee: 1.0106508509705556, swing_knee: 1.0621055644692887, stance_ankle: 1.0102512222370748, swing_ankle: 0.9291293464391377, hip_adduction: 1.0410010196492065}
    pd_gains:
      upper_body: {kp: 36.75162826587593, kd: 1.1225661422050817}
      inter_leg: {kp: 28.164954056487268, kd: 0.26802424590066737}
      stance_knee: {kp: 39.607976702493815, kd: 1.1005069388958735}
      swing_knee: {kp: 2.548391655369712, kd: 0.048957320206625604}
      stance_ankle: {kp: 34.333471431534086, kd: 0.43008797870452037}
      swing_ankle: {kp: 6.619596582284286, kd: 0.3641221673495865}
      hip_adduction: {kp: 15.647627780979931, kd: 1.1562951568438733}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13075991411995105, phi_a_st: 0.061530165585192975, dphi_b: -0.16145831815210793, dphi_k_st: 0.15144872425321707, dphi_k_sw: 0.07475242116204564, dphi_a_st: 0.012141414942848365, bias: -0.2776127829990987}
      inter_leg: {phi_t_st: 0.20578660792511314, phi_il: -0.10350644014036643, phi_k_st: 0.050255200111705145, phi_k_sw: -0.12816546506413737, phi_a_st: 0.1344819244791041, dphi_il: -0.3891451949867466, bias: 0.8209825943581701}
      stance_knee: {phi_k_st: -0.04962735064701217, dphi_k_st: -0.035377728525311805, bias: 0.04457540797346837}
      swing_knee: {phi_k_sw: 0.1704986707752613, dphi_k_sw: 0.015270173117767316, bias: -0.1993525111234321}
      stance_ankle: {phi_b: 0.09521623459660668, phi_k_st: 0.006084708366189322, phi_a_st: 0.14454621747666707, phi_a_sw: 0.15721889496151117, dphi_t_st: 0.0746564465800307, dphi_il: 0.09378193520694794, dphi_k_st: -0.08670492656413725, dphi_a_st: 0.029833739309242435, dphi_a_sw: 0.028002786696684705, bias: -0.4052009073766108}
      swing_ankle: {phi_a_sw: 0.017908970862004738, dphi_a_sw: 0.15480527234635044, bias: 0.02535382547453982}
      hip_adduction: {phi_a_st: 0.09953231931358865, dphi_a_st: 0.04658470968250898, phi_roll: 0.05553380060962956, phi_yaw: -0.07603529112180364, phi_add: 0.15277280198376952, dphi_roll: 0.3888651946341405, dphi_yaw: 0.09104568369394204, dphi_add: -0.029549246833465007, bias: 0.16226189265553254}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9334866956171578, inter_leg: 1.060196062956559, stance_knee: 1.0145196002953325, swing_knee: 1.0687609594445555, stance_ankle: 0.9609003948540511, swing_ankle: 0.9227335773477288, hip_adduction: 1.0487441726412916}
    pd_gains:
      upper_body: {kp: 36.73397477751141, kd: 1.0912164625668928}
      inter_leg: {kp: 28.145055992386958, kd: 0.2359349624574179}
      stance_knee: {kp: 39.62210671848936, kd: 1.0921012228088027}
      swing_knee: {kp: 2.622157760851988, kd: 0.06538236926371138}
      stance_ankle: {kp: 34.32960398628304, kd: 0.4340055440858451}
      swing_ankle: {kp: 6.61652902647888, kd: 0.40202431289912127}
      hip_adduction: {kp: 15.651344748045638, kd: 1.1199585694345}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10304319871594751, phi_a_st: 0.06210752785800408, dphi_b: -0.20199734142919057, dphi_k_st: 0.17353281669176204, dphi_k_sw: 0.09007192606380207, dphi_a_st: 0.02990555064454358, bias: -0.287725156426761}
      inter_leg: {phi_t_st: 0.19527953949546212, phi_il: -0.09135111672335566, phi_k_st: 0.054332056427934025, phi_k_sw: -0.13679402189907955, phi_a_st: 0.16276566091219805, dphi_il: -0.4313453327926058, bias: 0.7995624065527845}
      stance_knee: {phi_k_st: -0.05284165481337473, dphi_k_st: 0.005027577219738603, bias: 0.04976833543005964}
      swing_knee: {phi_k_sw: 0.13695414836150058, dphi_k_sw: 0.04092983466203103, bias: -0.1714155706784198}
      stance_ankle: {phi_b: 0.0841901238624128, phi_k_st: -0.001347060435776882, phi_a_st: 0.16024633047900247, phi_a_sw: 0.11972021550259351, dphi_t_st: 0.05700882835545443, dphi_il: 0.1019660626234856, dphi_k_st: -0.10230778189636036, dphi_a_st: 0.020474564434455063, dphi_a_sw: 0.0287657290490326, bias: -0.38883428193516584}
      swing_ankle: {phi_a_sw: 0.04410671262926424, dphi_a_sw: 0.15330068857586593, bias: 0.025340310840148983}
      hip_adduction: {phi_a_st: 0.043304744129245475, dphi_a_st: 0.04409832426033076, phi_roll: 0.050148407085361744, phi_yaw: -0.0965708862804031, phi_add: 0.17117312220796435, dphi_roll: 0.35852506868466333, dphi_yaw: 0.12236852470938168, dphi_add: 0.009578567836478421, bias: 0.15239452094188233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9676096342918379, inter_leg: 1.0553543744975158, stance_knee: 0.9960631682813127, swing_knee: 1.0478659468630462, stance_ankle: 1.0035935967772176, swing_ankle: 0.9282551582713078, hip_adduction: 1.04196562913817}
    pd_gains:
      upper_body: {kp: 36.731352620879015, kd: 1.0863958238143772}
      inter_leg: {kp: 28.154560746787276, kd: 0.2646648777037684}
      stance_knee: {kp: 39.61705316862708, kd: 1.1153010473643277}
      swing_knee: {kp: 2.623139094425414, kd: 0.03674295649520469}
      stance_ankle: {kp: 34.32754212123818, kd: 0.4467225832635809}
      swing_ankle: {kp: 6.692297158690344, kd: 0.4160752183373214}
      hip_adduction: {kp: 15.677839230573849, kd: 1.0992664249095887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08704517307272476, phi_a_st: 0.06657595644104138, dphi_b: -0.19115171486672858, dphi_k_st: 0.1591463097557604, dphi_k_sw: 0.0792529441480218, dphi_a_st: 0.009533073019369497, bias: -0.26248579314398973}
      inter_leg: {phi_t_st: 0.21918734575666357, phi_il: -0.08009842239638619, phi_k_st: 0.04598858111023273, phi_k_sw: -0.11389301601039185, phi_a_st: 0.11991910722136039, dphi_il: -0.4060299005626117, bias: 0.7933742971207575}
      stance_knee: {phi_k_st: -0.03957898523548166, dphi_k_st: -0.0027311798507226328, bias: 0.04676505445691966}
      swing_knee: {phi_k_sw: 0.12394030438642467, dphi_k_sw: 0.022797618281425392, bias: -0.16902037931777517}
      stance_ankle: {phi_b: 0.10283277418767436, phi_k_st: -0.005248028935545195, phi_a_st: 0.14945854728359156, phi_a_sw: 0.1550604093159005, dphi_t_st: 0.06761885891607888, dphi_il: 0.10126793212459761, dphi_k_st: -0.1355888807963693, dphi_a_st: 0.04028691004436615, dphi_a_sw: 0.031217205530030174, bias: -0.4019012386041248}
      swing_ankle: {phi_a_sw: 0.06419387025137668, dphi_a_sw: 0.17345379361938412, bias: 0.01845100390296498}
      hip_adduction: {phi_a_st: 0.021086386722566405, dphi_a_st: 0.06996244529173075, phi_roll: 0.054187659063641536, phi_yaw: -0.059959265996209224, phi_add: 0.14970167250870622, dphi_roll: 0.368626778405874, dphi_yaw: 0.05598949648424769, dphi_add: 0.021429624538194976, bias: 0.17994335110586077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9571590165078939, inter_leg: 1.0674616406635455, stance_knee: 1.022242665012337, swing_knee: 1.050493842339756, stance_ankle: 0.9808748216006973, swing_ankle: 0.8966352604164254, hip_adduction: 1.0372672996731835}
    pd_gains:
      upper_body: {kp: 36.74885184461664, kd: 1.118489077891422}
      inter_leg: {kp: 28.167476926264303, kd: 0.2648818219960908}
      stance_knee: {kp: 39.60396626405, kd: 1.071725556244804}
      swing_knee: {kp: 2.5698200549246986, kd: 0.0600430206245626}
      stance_ankle: {kp: 34.33993291805206, kd: 0.4442041451155932}
      swing_ankle: {kp: 6.63858581270798, kd: 0.39899243204144086}
      hip_adduction: {kp: 15.609361483243081, kd: 1.1288885859865707}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10215825619550367, phi_a_st: 0.053503849368838396, dphi_b: -0.170506632367659, dphi_k_st: 0.14300901509761704, dphi_k_sw: 0.07900606151493005, dphi_a_st: 0.008260937670000003, bias: -0.27164541830112643}
      inter_leg: {phi_t_st: 0.1842042914032585, phi_il: -0.11121978400104865, phi_k_st: 0.058769305986296635, phi_k_sw: -0.1271801448881714, phi_a_st: 0.14398528218400114, dphi_il: -0.42956608102717164, bias: 0.8201186497551459}
      stance_knee: {phi_k_st: -0.0425044301450543, dphi_k_st: -0.04025026833865261, bias: 0.04432085605527187}
      swing_knee: {phi_k_sw: 0.14153737040585138, dphi_k_sw: 0.03226238265619352, bias: -0.2038342683696699}
      stance_ankle: {phi_b: 0.08157860125508702, phi_k_st: 0.0009947740719156665, phi_a_st: 0.14280624927766722, phi_a_sw: 0.12643126723978035, dphi_t_st: 0.07640302620969952, dphi_il: 0.09317429375121615, dphi_k_st: -0.10114492633668089, dphi_a_st: 0.023491462212956726, dphi_a_sw: 0.0242345675702067, bias: -0.3918634610148732}
      swing_ankle: {phi_a_sw: 0.016766464209561318, dphi_a_sw: 0.14723169928724744, bias: 0.004976012207697481}
      hip_adduction: {phi_a_st: 0.09237818018616199, dphi_a_st: 0.07162663061136745, phi_roll: 0.06190746228361833, phi_yaw: -0.05989761356389324, phi_add: 0.1811335298848099, dphi_roll: 0.39243071991531353, dphi_yaw: 0.058798080899933734, dphi_add: -0.022319503925071402, bias: 0.2022911007252535}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9609587197883603, inter_leg: 1.0615437007236947, stance_knee: 1.0529078197859578, swing_knee: 1.0454414718025338, stance_ankle: 0.9636988265055516, swing_ankle: 0.918707373198043, hip_adduction: 1.036242214287282}
    pd_gains:
      upper_body: {kp: 36.752094408538824, kd: 1.0997286019072605}
      inter_leg: {kp: 28.158595899583034, kd: 0.2542725693499863}
      stance_knee: {kp: 39.596294185614184, kd: 1.0868272302012787}
      swing_knee: {kp: 2.5458339650475366, kd: 0.04209031835721558}
      stance_ankle: {kp: 34.33346429043083, kd: 0.4427662665759018}
      swing_ankle: {kp: 6.612984214760408, kd: 0.4061166408721919}
      hip_adduction: {kp: 15.581532564274768, kd: 1.1394420900958848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11314845128389624, phi_a_st: 0.061728366527465224, dphi_b: -0.1617850937238087, dphi_k_st: 0.17556760464204785, dphi_k_sw: 0.08208302394591822, dphi_a_st: 0.04885051223056108, bias: -0.29020243948593727}
      inter_leg: {phi_t_st: 0.19306749413864016, phi_il: -0.07604311560491886, phi_k_st: 0.026469219651093556, phi_k_sw: -0.12347798361033419, phi_a_st: 0.14631519792270145, dphi_il: -0.4373205297884519, bias: 0.8200039189200127}
      stance_knee: {phi_k_st: -0.05438611998318869, dphi_k_st: 0.006344778948857521, bias: 0.07651466339443591}
      swing_knee: {phi_k_sw: 0.17534941473195514, dphi_k_sw: 0.03463775313965095, bias: -0.20212388993723676}
      stance_ankle: {phi_b: 0.10106152148966929, phi_k_st: 0.01175009218772733, phi_a_st: 0.16007483495750316, phi_a_sw: 0.17070644478541466, dphi_t_st: 0.05355296801543297, dphi_il: 0.11560396622742876, dphi_k_st: -0.08969809307926861, dphi_a_st: 0.024576138498523754, dphi_a_sw: 0.021560283405331067, bias: -0.39789520906026854}
      swing_ankle: {phi_a_sw: 0.04401084786395675, dphi_a_sw: 0.13341038909973613, bias: 0.001484230530155479}
      hip_adduction: {phi_a_st: 0.10574539292783276, dphi_a_st: 0.04359773106906404, phi_roll: 0.05370132836736368, phi_yaw: -0.0562433263280705, phi_add: 0.1795154424468256, dphi_roll: 0.3889421028133729, dphi_yaw: 0.09392502719569142, dphi_add: -0.004735325415969946, bias: 0.17448963032970963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430310188425859, inter_leg: 1.058057116364652, stance_knee: 1.0140150769320881, swing_knee: 1.053608625510502, stance_ankle: 0.9940760317126976, swing_ankle: 0.9572261165412808, hip_adduction: 1.0070025563788887}
    pd_gains:
      upper_body: {kp: 36.785421746965504, kd: 1.0764325650621103}
      inter_leg: {kp: 28.148056152634293, kd: 0.2549421554670631}
      stance_knee: {kp: 39.62290220849202, kd: 1.0848932699680307}
      swing_knee: {kp: 2.6106831619122466, kd: 0.06471500403898242}
      stance_ankle: {kp: 34.294378341071955, kd: 0.4259086397543636}
      swing_ankle: {kp: 6.711451416655211, kd: 0.3970417552915635}
      hip_adduction: {kp: 15.641998956070776, kd: 1.1619897285896201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09457169582305164, phi_a_st: 0.0593786224991554, dphi_b: -0.19222283268334803, dphi_k_st: 0.1591248218065475, dphi_k_sw: 0.0717656680727632, dphi_a_st: -0.00548885412528428, bias: -0.24951265927451968}
      inter_leg: {phi_t_st: 0.21108472092510908, phi_il: -0.08263354520577214, phi_k_st: 0.04928941745794452, phi_k_sw: -0.11782142145060716, phi_a_st: 0.13105395486580843, dphi_il: -0.4266739776529498, bias: 0.7773876335956538}
      stance_knee: {phi_k_st: -0.03543251851334733, dphi_k_st: -0.0016281062399626537, bias: 0.04756028982039142}
      swing_knee: {phi_k_sw: 0.11993568921777963, dphi_k_sw: 0.0507494984306453, bias: -0.24395438932557817}
      stance_ankle: {phi_b: 0.07996554382408737, phi_k_st: 0.0052039148580674665, phi_a_st: 0.1572057890530549, phi_a_sw: 0.13665032562525678, dphi_t_st: 0.06200411024580493, dphi_il: 0.09646527668527245, dphi_k_st: -0.07362805245530063, dphi_a_st: 0.021850027181089412, dphi_a_sw: 0.03003725034413694, bias: -0.39591490016733416}
      swing_ankle: {phi_a_sw: 0.07614563135600011, dphi_a_sw: 0.16168996705213173, bias: 0.015032356759200286}
      hip_adduction: {phi_a_st: 0.04730563990665293, dphi_a_st: 0.05079671907770396, phi_roll: 0.038541297888843834, phi_yaw: -0.0764734245501048, phi_add: 0.14179656891218265, dphi_roll: 0.3683336834390074, dphi_yaw: 0.07004479409641452, dphi_add: 0.011195971024131505, bias: 0.1649863258306282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353987609314921, inter_leg: 1.0597500686404677, stance_knee: 1.0013078134360196, swing_knee: 1.0481545499943845, stance_ankle: 0.984971451076596, swing_ankle: 0.9269385092615737, hip_adduction: 1.0238027413674027}
    pd_gains:
      upper_body: {kp: 36.74253829230107, kd: 1.080958189833517}
      inter_leg: {kp: 28.101969977261195, kd: 0.24937217080542598}
      stance_knee: {kp: 39.66516070638315, kd: 1.0891715649743061}
      swing_knee: {kp: 2.563522205748397, kd: 0.05396216329797075}
      stance_ankle: {kp: 34.280558985192386, kd: 0.4253525908641189}
      swing_ankle: {kp: 6.649514525069701, kd: 0.36475248594550636}
      hip_adduction: {kp: 15.58509175649547, kd: 1.143469897563667}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10943185516792814, phi_a_st: 0.07348622901005855, dphi_b: -0.15881296265688388, dphi_k_st: 0.159382049808578, dphi_k_sw: 0.09107245991965539, dphi_a_st: 0.05106285594723009, bias: -0.2814624344642532}
      inter_leg: {phi_t_st: 0.19790084521945125, phi_il: -0.07749171149648378, phi_k_st: 0.06259303200479778, phi_k_sw: -0.12451334993905537, phi_a_st: 0.1046245184912622, dphi_il: -0.411609702961404, bias: 0.8137257765988065}
      stance_knee: {phi_k_st: -0.04344900911677552, dphi_k_st: -0.014197919554984412, bias: 0.04536503263679209}
      swing_knee: {phi_k_sw: 0.15420521209567004, dphi_k_sw: 0.014119498831581107, bias: -0.18401098774214816}
      stance_ankle: {phi_b: 0.08739160540429451, phi_k_st: 0.01367267200998782, phi_a_st: 0.1703295606315113, phi_a_sw: 0.1463378659774258, dphi_t_st: 0.06058019512427299, dphi_il: 0.07110079922038973, dphi_k_st: -0.10431721127265811, dphi_a_st: 0.03620893152035303, dphi_a_sw: 0.04827091676948085, bias: -0.4039318591841332}
      swing_ankle: {phi_a_sw: 0.06643555770741137, dphi_a_sw: 0.17701701253953175, bias: 0.02697055832914523}
      hip_adduction: {phi_a_st: 0.057747228252694155, dphi_a_st: 0.06761006069066841, phi_roll: 0.0513597551318753, phi_yaw: -0.07332277579916505, phi_add: 0.15775758094608414, dphi_roll: 0.36659520010347924, dphi_yaw: 0.07291580276649288, dphi_add: -0.0024034611582191417, bias: 0.18129788047887668}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482337901488058, inter_leg: 1.0507228464820006, stance_knee: 1.049843852372915, swing_knee: 1.0411501655809603, stance_ankle: 0.9762464985479938, swing_ankle: 0.9269383245096244, hip_adduction: 1.05618515700654}
    pd_gains:
      upper_body: {kp: 36.736584481889, kd: 1.1080896457504426}
      inter_leg: {kp: 28.166042987015352, kd: 0.26871446879245897}
      stance_knee: {kp: 39.60742669159082, kd: 1.102596792195668}
      swing_knee: {kp: 2.62765908685304, kd: 0.051605682531025786}
      stance_ankle: {kp: 34.33826777380722, kd: 0.4096148294345687}
      swing_ankle: {kp: 6.622865940437099, kd: 0.41531394842139335}
      hip_adduction: {kp: 15.641103191174714, kd: 1.1353798974591012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10926175529418619, phi_a_st: 0.048841630264138854, dphi_b: -0.14683831037023048, dphi_k_st: 0.17045716694784138, dphi_k_sw: 0.07792563484793844, dphi_a_st: -0.0009303467666783947, bias: -0.26900481456657}
      inter_leg: {phi_t_st: 0.20388399514971167, phi_il: -0.0979542719623661, phi_k_st: 0.039853423408043404, phi_k_sw: -0.12494432306953716, phi_a_st: 0.1370931175442299, dphi_il: -0.42941829901304385, bias: 0.800211453528354}
      stance_knee: {phi_k_st: -0.07264183858734947, dphi_k_st: -0.030122838074079804, bias: 0.044594347269833946}
      swing_knee: {phi_k_sw: 0.15843607421219966, dphi_k_sw: 0.04421681373938954, bias: -0.2236766569069487}
      stance_ankle: {phi_b: 0.10312412867090079, phi_k_st: 0.009892818536696112, phi_a_st: 0.14801099747037852, phi_a_sw: 0.17321042169961423, dphi_t_st: 0.052966169007276694, dphi_il: 0.09801483573748945, dphi_k_st: -0.07873447799129876, dphi_a_st: 0.02633003206336753, dphi_a_sw: 0.0390943305127571, bias: -0.4152525857985831}
      swing_ankle: {phi_a_sw: 0.08612660293657615, dphi_a_sw: 0.1806078363425482, bias: 0.026057742945759375}
      hip_adduction: {phi_a_st: 0.06435174597665362, dphi_a_st: 0.016739900720359174, phi_roll: 0.03387148814185021, phi_yaw: -0.08586558972253272, phi_add: 0.1813102736873666, dphi_roll: 0.39139329501504183, dphi_yaw: 0.07293474327627947, dphi_add: -0.02444326111027436, bias: 0.15042593708763496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9679671153434446, inter_leg: 1.0659931339565245, stance_knee: 0.9818073588475126, swing_knee: 1.0552579707158847, stance_ankle: 1.0041529982060493, swing_ankle: 0.9388198088297917, hip_adduction: 1.0453633517536665}
    pd_gains:
      upper_body: {kp: 36.727043343522276, kd: 1.079143815056592}
      inter_leg: {kp: 28.169605378250434, kd: 0.2569681028510502}
      stance_knee: {kp: 39.62109561143491, kd: 1.1017156191116042}
      swing_knee: {kp: 2.626500171707871, kd: 0.05727376231213398}
      stance_ankle: {kp: 34.33313938616727, kd: 0.4178080391276764}
      swing_ankle: {kp: 6.610135966014565, kd: 0.3983770954073257}
      hip_adduction: {kp: 15.607282605063432, kd: 1.1544435530968642}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09929011262378096, phi_a_st: 0.060615060092815296, dphi_b: -0.1853283806629108, dphi_k_st: 0.16029490012932499, dphi_k_sw: 0.08443057874788842, dphi_a_st: 0.030709654307715672, bias: -0.2669003532358656}
      inter_leg: {phi_t_st: 0.1859673650039704, phi_il: -0.07540153716402004, phi_k_st: 0.05923729491930398, phi_k_sw: -0.11753052230279204, phi_a_st: 0.1252355673709285, dphi_il: -0.3904503126774747, bias: 0.7819774158892224}
      stance_knee: {phi_k_st: -0.04955811572249559, dphi_k_st: -0.03228203193057881, bias: 0.04055935904001836}
      swing_knee: {phi_k_sw: 0.13340310736050492, dphi_k_sw: 0.029979202411870905, bias: -0.24160574517075384}
      stance_ankle: {phi_b: 0.08573158487033108, phi_k_st: -0.000982149485807232, phi_a_st: 0.15825758015910324, phi_a_sw: 0.15554551405189868, dphi_t_st: 0.060408620468675324, dphi_il: 0.10710972034090838, dphi_k_st: -0.10903315664437048, dphi_a_st: 0.03038407180325488, dphi_a_sw: 0.02883688167017956, bias: -0.4093874889160455}
      swing_ankle: {phi_a_sw: 0.04971013045790259, dphi_a_sw: 0.18388766316125432, bias: 0.017974680292154818}
      hip_adduction: {phi_a_st: 0.021943142096508925, dphi_a_st: 0.04834389216857646, phi_roll: 0.054693803305322274, phi_yaw: -0.07386710711263975, phi_add: 0.1654404816172538, dphi_roll: 0.37849902585700507, dphi_yaw: 0.07219922175310459, dphi_add: -0.012416193345787953, bias: 0.17954054289210714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358756614844032, inter_leg: 1.0646506927647528, stance_knee: 1.0290796591771771, swing_knee: 1.0662372379610017, stance_ankle: 0.9936374303960802, swing_ankle: 0.9178085405255464, hip_adduction: 1.041046932288497}
    pd_gains:
      upper_body: {kp: 36.72808261081705, kd: 1.0806742214813738}
      inter_leg: {kp: 28.145021614944696, kd: 0.251662443160485}
      stance_knee: {kp: 39.64961553923965, kd: 1.0777961627241697}
      swing_knee: {kp: 2.616522421437614, kd: 0.0597106277278353}
      stance_ankle: {kp: 34.30806820300987, kd: 0.44388493655473765}
      swing_ankle: {kp: 6.610860603611734, kd: 0.3848346932092221}
      hip_adduction: {kp: 15.620832702996116, kd: 1.10143542066631}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1064046234748188, phi_a_st: 0.05963024756116744, dphi_b: -0.1564392388408691, dphi_k_st: 0.18091622365092266, dphi_k_sw: 0.07055026741475574, dphi_a_st: -0.0022462663755438905, bias: -0.2791177730943962}
      inter_leg: {phi_t_st: 0.18434261515208827, phi_il: -0.07692633664444122, phi_k_st: 0.050438671666814226, phi_k_sw: -0.12293947454067711, phi_a_st: 0.14245897955277512, dphi_il: -0.42746680400133474, bias: 0.7938719848397476}
      stance_knee: {phi_k_st: -0.04769509282919732, dphi_k_st: 0.003048623398429445, bias: 0.03699605820564938}
      swing_knee: {phi_k_sw: 0.1396152013252577, dphi_k_sw: 0.0395322846922261, bias: -0.23326378223204344}
      stance_ankle: {phi_b: 0.09662173471090303, phi_k_st: 0.005642274590312644, phi_a_st: 0.1533837727959745, phi_a_sw: 0.14323020528349972, dphi_t_st: 0.06579299093608947, dphi_il: 0.0980804617891397, dphi_k_st: -0.0977823933841878, dphi_a_st: 0.013786026586418747, dphi_a_sw: 0.029571980933238273, bias: -0.41996393897826567}
      swing_ankle: {phi_a_sw: 0.04112336812647822, dphi_a_sw: 0.15863787754640185, bias: 0.03835798690142368}
      hip_adduction: {phi_a_st: 0.10135901572252318, dphi_a_st: 0.07649360709738476, phi_roll: 0.03827932159509469, phi_yaw: -0.05988805455515947, phi_add: 0.17447060137920964, dphi_roll: 0.4009888695604437, dphi_yaw: 0.058205508517162545, dphi_add: -0.02690407738991027, bias: 0.17717792813924835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937290513711063, inter_leg: 1.0803955999567443, stance_knee: 1.0132090900999635, swing_knee: 1.0552579707158847, stance_ankle: 0.9901641587431151, swing_ankle: 0.8775583939125062, hip_adduction: 1.0453633517536665}
    pd_gains:
      upper_body: {kp: 36.781259888838925, kd: 1.0760677828327785}
      inter_leg: {kp: 28.13855573159529, kd: 0.24906739665744912}
      stance_knee: {kp: 39.62109561143491, kd: 1.1017156191116042}
      swing_knee: {kp: 2.5800342578991664, kd: 0.05862645936985883}
      stance_ankle: {kp: 34.33313938616727, kd: 0.4165762360305769}
      swing_ankle: {kp: 6.625891565110394, kd: 0.3983770954073257}
      hip_adduction: {kp: 15.607282605063432, kd: 1.1580817743517706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10505476066074326, phi_a_st: 0.0629746809600953, dphi_b: -0.15063557021942903, dphi_k_st: 0.16764828579630942, dphi_k_sw: 0.08576440367536345, dphi_a_st: 0.03212688631011197, bias: -0.2833390376180365}
      inter_leg: {phi_t_st: 0.1882209981489475, phi_il: -0.0862752044371608, phi_k_st: 0.06217998695311305, phi_k_sw: -0.11466213793712025, phi_a_st: 0.12600133989395956, dphi_il: -0.4250391001259598, bias: 0.8028762449567968}
      stance_knee: {phi_k_st: -0.05244872871825071, dphi_k_st: -0.002220585561934286, bias: 0.052608268219501854}
      swing_knee: {phi_k_sw: 0.1325634488150794, dphi_k_sw: 0.0038896184793275716, bias: -0.24160574517075384}
      stance_ankle: {phi_b: 0.08573158487033108, phi_k_st: 0.007759595891332375, phi_a_st: 0.16356379228672846, phi_a_sw: 0.15554551405189868, dphi_t_st: 0.060408620468675324, dphi_il: 0.1016180576361598, dphi_k_st: -0.10903315664437048, dphi_a_st: 0.024739608438706193, dphi_a_sw: 0.02883688167017956, bias: -0.40006218368944807}
      swing_ankle: {phi_a_sw: 0.04971013045790259, dphi_a_sw: 0.16002176559970208, bias: 0.017974680292154818}
      hip_adduction: {phi_a_st: 0.0415777616682012, dphi_a_st: 0.057272014635244714, phi_roll: 0.04877695527787438, phi_yaw: -0.07386710711263975, phi_add: 0.1495759197521329, dphi_roll: 0.3627864258574084, dphi_yaw: 0.12003118612194563, dphi_add: -0.01114452729488317, bias: 0.15830985472592482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9228227313171812, inter_leg: 1.060644848919259, stance_knee: 1.0290608305588684, swing_knee: 1.076442411863812, stance_ankle: 0.9908728348720125, swing_ankle: 0.9163497353659563, hip_adduction: 1.0247994076639315}
    pd_gains:
      upper_body: {kp: 36.73226625196077, kd: 1.0733693085247655}
      inter_leg: {kp: 28.14534706672627, kd: 0.23892704611137242}
      stance_knee: {kp: 39.654364569948186, kd: 1.0857333941230585}
      swing_knee: {kp: 2.613052862735656, kd: 0.057426434885568936}
      stance_ankle: {kp: 34.30292423170137, kd: 0.42272080457852623}
      swing_ankle: {kp: 6.61328889319004, kd: 0.3634609331811141}
      hip_adduction: {kp: 15.596137286916779, kd: 1.1116804149044845}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09901275021297921, phi_a_st: 0.06366204933724098, dphi_b: -0.19550557843552507, dphi_k_st: 0.14084727073091816, dphi_k_sw: 0.08193059641046095, dphi_a_st: -0.004500258961152798, bias: -0.2845078813964933}
      inter_leg: {phi_t_st: 0.18534820956771217, phi_il: -0.0718396145124957, phi_k_st: 0.0500229388441855, phi_k_sw: -0.13575570267535625, phi_a_st: 0.1490287686051903, dphi_il: -0.3746946112422897, bias: 0.7955318327557381}
      stance_knee: {phi_k_st: -0.04910762928561422, dphi_k_st: -0.004194311466053851, bias: 0.04633985491422818}
      swing_knee: {phi_k_sw: 0.15913135556148822, dphi_k_sw: 0.013066027639427174, bias: -0.17581882402277643}
      stance_ankle: {phi_b: 0.07689919242886933, phi_k_st: 0.015939422791889635, phi_a_st: 0.13383802993602031, phi_a_sw: 0.1457882370138367, dphi_t_st: 0.06553142834413998, dphi_il: 0.09275469562347409, dphi_k_st: -0.09203467078644223, dphi_a_st: 0.04890871656216136, dphi_a_sw: 0.0251325581264372, bias: -0.40398898700791286}
      swing_ankle: {phi_a_sw: 0.03603082408553385, dphi_a_sw: 0.15915290521767006, bias: 0.029392730676359807}
      hip_adduction: {phi_a_st: 0.05530853582199604, dphi_a_st: 0.02558858830859037, phi_roll: 0.024965161951246064, phi_yaw: -0.08478553097832868, phi_add: 0.14327176886734685, dphi_roll: 0.3458587036886666, dphi_yaw: 0.07316920037014686, dphi_add: -0.002076711946127521, bias: 0.16664136916601635}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9583337448253901, inter_leg: 1.0672660098504667, stance_knee: 0.9771278288085419, swing_knee: 1.0472531573475445, stance_ankle: 1.0150974557735408, swing_ankle: 0.9470888009528498, hip_adduction: 1.0600668847195702}
    pd_gains:
      upper_body: {kp: 36.72543875260054, kd: 1.087842051187198}
      inter_leg: {kp: 28.152372273312114, kd: 0.25539005779412915}
      stance_knee: {kp: 39.63554907351407, kd: 1.1055898065960241}
      swing_knee: {kp: 2.626572440214471, kd: 0.04232866758721882}
      stance_ankle: {kp: 34.312184262745056, kd: 0.4340035644392012}
      swing_ankle: {kp: 6.6865514114993285, kd: 0.4085403829752087}
      hip_adduction: {kp: 15.674469276043055, kd: 1.099334554189261}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10036532022424728, phi_a_st: 0.07682334345331543, dphi_b: -0.18436539827080983, dphi_k_st: 0.1671607773426198, dphi_k_sw: 0.0866441580973432, dphi_a_st: 0.03070334029123567, bias: -0.26447272746033046}
      inter_leg: {phi_t_st: 0.2190431887367974, phi_il: -0.07555589455529602, phi_k_st: 0.03766259444846045, phi_k_sw: -0.117642298513296, phi_a_st: 0.1245970219798837, dphi_il: -0.3963494662239738, bias: 0.7769887040205228}
      stance_knee: {phi_k_st: -0.027737376050128607, dphi_k_st: -0.018836878817630184, bias: 0.03388161517184928}
      swing_knee: {phi_k_sw: 0.13277373407400864, dphi_k_sw: 0.03886561965179607, bias: -0.18708063238298184}
      stance_ankle: {phi_b: 0.09814144869282138, phi_k_st: 0.006544740269322767, phi_a_st: 0.16203318409217002, phi_a_sw: 0.13879357748382679, dphi_t_st: 0.06682666642594953, dphi_il: 0.10174009139728092, dphi_k_st: -0.1228251127664222, dphi_a_st: 0.02556154404229468, dphi_a_sw: 0.021896908417622752, bias: -0.397849065249481}
      swing_ankle: {phi_a_sw: 0.07006951071391405, dphi_a_sw: 0.16043398271415948, bias: 0.011647940732733474}
      hip_adduction: {phi_a_st: 0.024143038542056964, dphi_a_st: 0.05193751133252697, phi_roll: 0.057061924447486694, phi_yaw: -0.07622549690716038, phi_add: 0.1632752107779397, dphi_roll: 0.37534846486455264, dphi_yaw: 0.05234695997835216, dphi_add: 0.01635688573861544, bias: 0.18259843579629817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9384754568789228, inter_leg: 1.0606069241955614, stance_knee: 0.9858604742063704, swing_knee: 1.0577378697467328, stance_ankle: 0.971823042277047, swing_ankle: 0.9598777464784627, hip_adduction: 1.00749315508548}
    pd_gains:
      upper_body: {kp: 36.76273907931302, kd: 1.1185890181123463}
      inter_leg: {kp: 28.177324161564744, kd: 0.24233702321678577}
      stance_knee: {kp: 39.65386227076805, kd: 1.0816999647714076}
      swing_knee: {kp: 2.577720905742414, kd: 0.04337078434255472}
      stance_ankle: {kp: 34.328503958272464, kd: 0.42475667129203587}
      swing_ankle: {kp: 6.717526742304956, kd: 0.4061701400776787}
      hip_adduction: {kp: 15.64813305163341, kd: 1.1137083009730881}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12237169443388032, phi_a_st: 0.06615979065223113, dphi_b: -0.20502155150605336, dphi_k_st: 0.1717253893292839, dphi_k_sw: 0.06949836278454238, dphi_a_st: 0.039135645099678214, bias: -0.24763706880403683}
      inter_leg: {phi_t_st: 0.2124847298803406, phi_il: -0.10672543520019483, phi_k_st: 0.05869507606919386, phi_k_sw: -0.0995763317886078, phi_a_st: 0.1403278521356128, dphi_il: -0.4301079752223002, bias: 0.7768248406379945}
      stance_knee: {phi_k_st: -0.049656797273558574, dphi_k_st: -0.027680368747672608, bias: 0.04498968793573283}
      swing_knee: {phi_k_sw: 0.1301275068676509, dphi_k_sw: 0.02607815639406874, bias: -0.17297111121305847}
      stance_ankle: {phi_b: 0.07689384727208066, phi_k_st: -0.014361011130167804, phi_a_st: 0.1571957034158612, phi_a_sw: 0.142944240770604, dphi_t_st: 0.057313257129917784, dphi_il: 0.08243515676238727, dphi_k_st: -0.07631719429371914, dphi_a_st: 0.03477635848582941, dphi_a_sw: 0.03506562652290885, bias: -0.3898189732576972}
      swing_ankle: {phi_a_sw: 0.019240353607003085, dphi_a_sw: 0.19103119901723553, bias: 0.029184120875356913}
      hip_adduction: {phi_a_st: 0.06685136610369333, dphi_a_st: 0.05424559897614503, phi_roll: 0.07853373847275154, phi_yaw: -0.07117241119005671, phi_add: 0.153598594644588, dphi_roll: 0.3702104172295183, dphi_yaw: 0.07078341303265068, dphi_add: -0.01749762799724771, bias: 0.17484605387909374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287024228853593, inter_leg: 1.0638114593633152, stance_knee: 0.9832215133775222, swing_knee: 1.0612441150667167, stance_ankle: 0.9639019072773102, swing_ankle: 0.9522911282485167, hip_adduction: 1.007656129388003}
    pd_gains:
      upper_body: {kp: 36.72756493047102, kd: 1.0926378792817075}
      inter_leg: {kp: 28.145967004148947, kd: 0.2548711990175173}
      stance_knee: {kp: 39.65069325341321, kd: 1.1119619984733695}
      swing_knee: {kp: 2.6199997992369775, kd: 0.022197887484257404}
      stance_ankle: {kp: 34.30478086192276, kd: 0.42715735954368117}
      swing_ankle: {kp: 6.690463078573323, kd: 0.4046172470587396}
      hip_adduction: {kp: 15.648987326177682, kd: 1.097025068021049}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1048668896944783, phi_a_st: 0.06501225026872631, dphi_b: -0.18519604065461456, dphi_k_st: 0.15138550335546191, dphi_k_sw: 0.07744716741622863, dphi_a_st: 0.03345778706557813, bias: -0.2639857125145375}
      inter_leg: {phi_t_st: 0.2161127558272852, phi_il: -0.08121124469698514, phi_k_st: 0.04589620149081256, phi_k_sw: -0.14121100063983158, phi_a_st: 0.12703191729059915, dphi_il: -0.43072075418920813, bias: 0.7739972685568524}
      stance_knee: {phi_k_st: -0.03992138240453727, dphi_k_st: -0.03124398189135369, bias: 0.04256869646603797}
      swing_knee: {phi_k_sw: 0.12531873478247857, dphi_k_sw: 0.03568797692299617, bias: -0.16984445808718215}
      stance_ankle: {phi_b: 0.09071693381691848, phi_k_st: 0.0009942719182292111, phi_a_st: 0.16018716891691007, phi_a_sw: 0.14948908507408815, dphi_t_st: 0.07013155937345512, dphi_il: 0.08871959093763375, dphi_k_st: -0.08181848231215826, dphi_a_st: 0.03010943426125831, dphi_a_sw: 0.02597345003588249, bias: -0.4110973829087391}
      swing_ankle: {phi_a_sw: 0.060135897568794304, dphi_a_sw: 0.18239071211640961, bias: 0.031725634827353716}
      hip_adduction: {phi_a_st: 0.021973046829339638, dphi_a_st: 0.06126278839995176, phi_roll: 0.06241484885218223, phi_yaw: -0.09776884848982899, phi_add: 0.16926436352207097, dphi_roll: 0.36349930325098545, dphi_yaw: 0.07285206327283529, dphi_add: 0.014390647533102562, bias: 0.14651741390150327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420671565644168, inter_leg: 1.0662705960109173, stance_knee: 0.9816303887664545, swing_knee: 1.0722590882092689, stance_ankle: 0.9905572693864254, swing_ankle: 0.9359264975793338, hip_adduction: 1.0382718840563139}
    pd_gains:
      upper_body: {kp: 36.727923458553285, kd: 1.0750270987270136}
      inter_leg: {kp: 28.16343689778054, kd: 0.2761847231412092}
      stance_knee: {kp: 39.64723772536908, kd: 1.111509028957729}
      swing_knee: {kp: 2.635777521242192, kd: 0.04043023903911175}
      stance_ankle: {kp: 34.32348568021063, kd: 0.43198026192616307}
      swing_ankle: {kp: 6.622185802679418, kd: 0.40978655558131466}
      hip_adduction: {kp: 15.684923027129427, kd: 1.1072723838439378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12579737727467566, phi_a_st: 0.07802208038834604, dphi_b: -0.2169772219031653, dphi_k_st: 0.15974640334906584, dphi_k_sw: 0.07414957690546145, dphi_a_st: 0.017599271244452108, bias: -0.24948830741287956}
      inter_leg: {phi_t_st: 0.22129415689639143, phi_il: -0.08176284575931259, phi_k_st: 0.05605571226704952, phi_k_sw: -0.11320021831260298, phi_a_st: 0.11726851260782523, dphi_il: -0.40200408005166216, bias: 0.7835655309724184}
      stance_knee: {phi_k_st: -0.05909482740401615, dphi_k_st: -0.006882792883003225, bias: 0.04675460030382641}
      swing_knee: {phi_k_sw: 0.12911149454064666, dphi_k_sw: 0.02136904531343398, bias: -0.17603735677361265}
      stance_ankle: {phi_b: 0.0732427640159794, phi_k_st: -0.010637328075731409, phi_a_st: 0.14785022160541494, phi_a_sw: 0.17427140918403913, dphi_t_st: 0.06779987158534839, dphi_il: 0.09670311481235484, dphi_k_st: -0.09962036658155646, dphi_a_st: 0.040791557042624944, dphi_a_sw: 0.028203584053542317, bias: -0.4120381312200256}
      swing_ankle: {phi_a_sw: 0.021755051414472773, dphi_a_sw: 0.2007485433290455, bias: 0.030473263981196125}
      hip_adduction: {phi_a_st: 0.03652564573904014, dphi_a_st: 0.0439568353564878, phi_roll: 0.08592991066145951, phi_yaw: -0.0785110385637857, phi_add: 0.14846744208462118, dphi_roll: 0.38612559294482873, dphi_yaw: 0.057856141878898794, dphi_add: 0.028602196682218722, bias: 0.1774436129838615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9435569147935293, inter_leg: 1.0451412531439992, stance_knee: 1.043651274079485, swing_knee: 1.051169323311203, stance_ankle: 0.9844552162849487, swing_ankle: 0.8978791280742915, hip_adduction: 1.046759229166476}
    pd_gains:
      upper_body: {kp: 36.76337531366262, kd: 1.118977336066595}
      inter_leg: {kp: 28.140419176242652, kd: 0.25047584883791363}
      stance_knee: {kp: 39.62463088841733, kd: 1.1023212382641951}
      swing_knee: {kp: 2.5613915634291926, kd: 0.0626693378290663}
      stance_ankle: {kp: 34.335406022774045, kd: 0.41443304231641515}
      swing_ankle: {kp: 6.637875924930927, kd: 0.3992589065780775}
      hip_adduction: {kp: 15.650725672089967, kd: 1.1609786736627705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11072422895753836, phi_a_st: 0.06104106088679701, dphi_b: -0.17173027649415437, dphi_k_st: 0.166690919224107, dphi_k_sw: 0.07717073083163008, dphi_a_st: 0.013403220617192403, bias: -0.28007242520597264}
      inter_leg: {phi_t_st: 0.20404484188470734, phi_il: -0.08864600963537085, phi_k_st: 0.06368452983261251, phi_k_sw: -0.11680670772355009, phi_a_st: 0.14810977049440244, dphi_il: -0.4016428706468801, bias: 0.8023453189932906}
      stance_knee: {phi_k_st: -0.04952817540068742, dphi_k_st: -0.022806354577139934, bias: 0.041464460396497226}
      swing_knee: {phi_k_sw: 0.1327058100636442, dphi_k_sw: 0.021364045240123086, bias: -0.24831521327430367}
      stance_ankle: {phi_b: 0.0991806480911803, phi_k_st: 0.003310979163906648, phi_a_st: 0.15851266274741713, phi_a_sw: 0.12402343852114273, dphi_t_st: 0.06339232273506105, dphi_il: 0.10607599993315839, dphi_k_st: -0.09364415300534633, dphi_a_st: 0.022203706994901307, dphi_a_sw: 0.028680557474250665, bias: -0.3870192564686394}
      swing_ankle: {phi_a_sw: 0.014449591835870683, dphi_a_sw: 0.15856563470264579, bias: 0.008244914043359065}
      hip_adduction: {phi_a_st: 0.10585223881163908, dphi_a_st: 0.043717931446896216, phi_roll: 0.04590747422606552, phi_yaw: -0.09341997000729775, phi_add: 0.14467958471778927, dphi_roll: 0.3598256267030447, dphi_yaw: 0.08329742407731885, dphi_add: -0.03441014985943356, bias: 0.19739722255062003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9334866956171578, inter_leg: 1.060196062956559, stance_knee: 1.039954288571588, swing_knee: 1.0451461515106097, stance_ankle: 0.9678070772691741, swing_ankle: 0.9469992297572651, hip_adduction: 1.009326409739774}
    pd_gains:
      upper_body: {kp: 36.75162826587593, kd: 1.1170008608927522}
      inter_leg: {kp: 28.164954056487268, kd: 0.25455860651027384}
      stance_knee: {kp: 39.61066841493512, kd: 1.1022509640500147}
      swing_knee: {kp: 2.617117174658918, kd: 0.03615992084063895}
      stance_ankle: {kp: 34.30284589807694, kd: 0.4276633706419289}
      swing_ankle: {kp: 6.639194684643262, kd: 0.4040407059370401}
      hip_adduction: {kp: 15.651344748045638, kd: 1.1303459371461373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09419589798113538, phi_a_st: 0.05720060672625892, dphi_b: -0.17095851629060344, dphi_k_st: 0.15702985679896084, dphi_k_sw: 0.07240559867951936, dphi_a_st: 0.012141414942848365, bias: -0.2642314220534911}
      inter_leg: {phi_t_st: 0.21398854412422683, phi_il: -0.10350644014036643, phi_k_st: 0.054332056427934025, phi_k_sw: -0.12816546506413737, phi_a_st: 0.16294839733595415, dphi_il: -0.4313453327926058, bias: 0.8209825943581701}
      stance_knee: {phi_k_st: -0.05284165481337473, dphi_k_st: -0.040486955648443124, bias: 0.04976833543005964}
      swing_knee: {phi_k_sw: 0.1291108847130676, dphi_k_sw: 0.02701666988536084, bias: -0.1993525111234321}
      stance_ankle: {phi_b: 0.10960204755323015, phi_k_st: 0.006084708366189322, phi_a_st: 0.14454621747666707, phi_a_sw: 0.11972021550259351, dphi_t_st: 0.05700882835545443, dphi_il: 0.08664519792016466, dphi_k_st: -0.08670492656413725, dphi_a_st: 0.020474564434455063, dphi_a_sw: 0.0287657290490326, bias: -0.3974496974919234}
      swing_ankle: {phi_a_sw: 0.0674773356379899, dphi_a_sw: 0.18731842387015307, bias: 0.025340310840148983}
      hip_adduction: {phi_a_st: 0.09868750821383811, dphi_a_st: 0.04409832426033076, phi_roll: 0.04057449958758291, phi_yaw: -0.09532436125892567, phi_add: 0.1529218980044929, dphi_roll: 0.3888651946341405, dphi_yaw: 0.07213731086770774, dphi_add: -0.029549246833465007, bias: 0.1965392190467979}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9759276352380949, inter_leg: 1.0593940750899062, stance_knee: 1.0389707360333968, swing_knee: 1.0591957140739359, stance_ankle: 0.9788945979619179, swing_ankle: 0.9188696225563958, hip_adduction: 1.0120167479990876}
    pd_gains:
      upper_body: {kp: 36.748873774718426, kd: 1.0750659142347663}
      inter_leg: {kp: 28.09999848427606, kd: 0.2634683843816927}
      stance_knee: {kp: 39.65178271120582, kd: 1.095497667594518}
      swing_knee: {kp: 2.555885040514612, kd: 0.054755877586310266}
      stance_ankle: {kp: 34.34038896217482, kd: 0.4383288497625372}
      swing_ankle: {kp: 6.6531208917758065, kd: 0.4136251600539741}
      hip_adduction: {kp: 15.609552031015742, kd: 1.1121677848522038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11082206763149217, phi_a_st: 0.056779105933592006, dphi_b: -0.20288400212390967, dphi_k_st: 0.1556833954804068, dphi_k_sw: 0.08416012312116997, dphi_a_st: 0.050475573533704306, bias: -0.2619040056205811}
      inter_leg: {phi_t_st: 0.20738212719389731, phi_il: -0.0890414849997898, phi_k_st: 0.07081805205796043, phi_k_sw: -0.13249134715077635, phi_a_st: 0.15236312923507642, dphi_il: -0.37353787481133893, bias: 0.8009800590787856}
      stance_knee: {phi_k_st: -0.06501482308595735, dphi_k_st: -0.05331680369257143, bias: 0.05635582015999068}
      swing_knee: {phi_k_sw: 0.12959698266666483, dphi_k_sw: 0.0499226670000097, bias: -0.1854484802041576}
      stance_ankle: {phi_b: 0.09523052882231721, phi_k_st: 0.006988621358507433, phi_a_st: 0.15503073668206416, phi_a_sw: 0.1604705883220235, dphi_t_st: 0.04784969812035, dphi_il: 0.10297737399877836, dphi_k_st: -0.11868545187012006, dphi_a_st: 0.032890255026834084, dphi_a_sw: 0.032479285067938624, bias: -0.4242947436607636}
      swing_ankle: {phi_a_sw: 0.05749703921855105, dphi_a_sw: 0.1867466760256864, bias: 0.021397325038939548}
      hip_adduction: {phi_a_st: 0.04151032671010161, dphi_a_st: 0.018918319028215554, phi_roll: 0.031021461183844287, phi_yaw: -0.08342667286488867, phi_add: 0.16798969119110102, dphi_roll: 0.35787554744121697, dphi_yaw: 0.07279103690122209, dphi_add: 0.026370795031422443, bias: 0.16547460754953433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570014291020867, inter_leg: 1.0311549199465635, stance_knee: 1.0131241131053121, swing_knee: 1.0293509151777782, stance_ankle: 0.9833986525559245, swing_ankle: 0.9190405590450759, hip_adduction: 1.0502137858213583}
    pd_gains:
      upper_body: {kp: 36.727881708654785, kd: 1.0816655040465823}
      inter_leg: {kp: 28.14482583067408, kd: 0.25013196457658443}
      stance_knee: {kp: 39.63988570913987, kd: 1.0850211014014577}
      swing_knee: {kp: 2.6175497657566305, kd: 0.0747808972620012}
      stance_ankle: {kp: 34.33374720159996, kd: 0.427160248105666}
      swing_ankle: {kp: 6.611501878261311, kd: 0.38968774530900013}
      hip_adduction: {kp: 15.63530052071148, kd: 1.1596768255934455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10556963261224635, phi_a_st: 0.05528071016007805, dphi_b: -0.14894651336654396, dphi_k_st: 0.18044869778406084, dphi_k_sw: 0.09829697755170719, dphi_a_st: -0.007049523749725345, bias: -0.30118099870497206}
      inter_leg: {phi_t_st: 0.19723387734709877, phi_il: -0.07885680998971697, phi_k_st: 0.057985724022761004, phi_k_sw: -0.1350570812085729, phi_a_st: 0.16913204656256348, dphi_il: -0.4264365207178503, bias: 0.7965130496590013}
      stance_knee: {phi_k_st: -0.04838320038025019, dphi_k_st: -0.0016384476844747984, bias: 0.04851393399299406}
      swing_knee: {phi_k_sw: 0.1353004571590761, dphi_k_sw: 0.03898952018374404, bias: -0.23089422654565656}
      stance_ankle: {phi_b: 0.08511460831966229, phi_k_st: 0.011128845417383623, phi_a_st: 0.13712873732351108, phi_a_sw: 0.15283449512687902, dphi_t_st: 0.06718051407121178, dphi_il: 0.08432843240099623, dphi_k_st: -0.09262514991619417, dphi_a_st: 0.013006431146710108, dphi_a_sw: 0.020972918730886452, bias: -0.4119895921272768}
      swing_ankle: {phi_a_sw: 0.04886129870623448, dphi_a_sw: 0.14804132381602866, bias: 0.029814582733046935}
      hip_adduction: {phi_a_st: 0.04453719670074904, dphi_a_st: 0.058241524985600514, phi_roll: 0.04345140467091908, phi_yaw: -0.08637764628902625, phi_add: 0.17497163330107254, dphi_roll: 0.34959509915299253, dphi_yaw: 0.08606770343358386, dphi_add: -0.02200968734178586, bias: 0.17031545312906463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9834007192721852, inter_leg: 1.0674576215197602, stance_knee: 1.0361316161225167, swing_knee: 1.0652498618309951, stance_ankle: 0.9798600361445053, swing_ankle: 0.9183410355556948, hip_adduction: 1.0549844530423031}
    pd_gains:
      upper_body: {kp: 36.752958436553214, kd: 1.0605686212192207}
      inter_leg: {kp: 28.09147803431351, kd: 0.24494213841524684}
      stance_knee: {kp: 39.61088448569684, kd: 1.071741254274438}
      swing_knee: {kp: 2.556140722457823, kd: 0.04448221777459087}
      stance_ankle: {kp: 34.332226319594156, kd: 0.4353172697616481}
      swing_ankle: {kp: 6.613034954199725, kd: 0.41646323921123185}
      hip_adduction: {kp: 15.586320053252562, kd: 1.1133044431401327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14119657392615223, phi_a_st: 0.04717338196877395, dphi_b: -0.19710158348112952, dphi_k_st: 0.1527768094841876, dphi_k_sw: 0.06832692472725917, dphi_a_st: 0.04323114771070366, bias: -0.2577227927028735}
      inter_leg: {phi_t_st: 0.17269751960596413, phi_il: -0.06807507743128785, phi_k_st: 0.07954935795717111, phi_k_sw: -0.12140806283137018, phi_a_st: 0.14837560957082185, dphi_il: -0.40830217893746384, bias: 0.8066970199654773}
      stance_knee: {phi_k_st: -0.04002930522056519, dphi_k_st: -0.02011302100919907, bias: 0.08205915267506739}
      swing_knee: {phi_k_sw: 0.15926080138578888, dphi_k_sw: 0.054077758201883576, bias: -0.16657341643825138}
      stance_ankle: {phi_b: 0.10805221401253087, phi_k_st: 0.011193031824407007, phi_a_st: 0.17122361851586615, phi_a_sw: 0.16605290045039545, dphi_t_st: 0.05261246884799328, dphi_il: 0.1006283072570427, dphi_k_st: -0.1272143325606724, dphi_a_st: 0.01842505029907504, dphi_a_sw: 0.022840847792998862, bias: -0.41735827228460304}
      swing_ankle: {phi_a_sw: 0.021492277397565793, dphi_a_sw: 0.1890593259049151, bias: 0.0410907292403114}
      hip_adduction: {phi_a_st: 0.045287168438334434, dphi_a_st: 0.027063401727817873, phi_roll: 0.06397832434108447, phi_yaw: -0.06531661037569433, phi_add: 0.16720020260563462, dphi_roll: 0.35931358730632923, dphi_yaw: 0.07473252295793988, dphi_add: -0.04085263007148838, bias: 0.1829186893028576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9642893047774942, inter_leg: 1.0572524622591182, stance_knee: 0.9907926682254413, swing_knee: 1.0480780249957886, stance_ankle: 0.973974809674671, swing_ankle: 0.9197649365538632, hip_adduction: 1.0406078413133362}
    pd_gains:
      upper_body: {kp: 36.71633460313849, kd: 1.1259010535342109}
      inter_leg: {kp: 28.16342183349098, kd: 0.26866261203007813}
      stance_knee: {kp: 39.62788610223798, kd: 1.0934137661802816}
      swing_knee: {kp: 2.6353186199376695, kd: 0.04422419407987501}
      stance_ankle: {kp: 34.32149673630405, kd: 0.4165403323801416}
      swing_ankle: {kp: 6.619075767849048, kd: 0.41308813660918}
      hip_adduction: {kp: 15.671141569331436, kd: 1.096719180886799}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1138612009517348, phi_a_st: 0.08540957040057548, dphi_b: -0.15104072800433352, dphi_k_st: 0.15576355460972782, dphi_k_sw: 0.07831438846523169, dphi_a_st: 0.0168103095175631, bias: -0.262272898956391}
      inter_leg: {phi_t_st: 0.21732651552993326, phi_il: -0.09611821508494374, phi_k_st: 0.046856766643633606, phi_k_sw: -0.11753515788256698, phi_a_st: 0.14078152573630684, dphi_il: -0.4310125737640604, bias: 0.7898185551183569}
      stance_knee: {phi_k_st: -0.05742424498239203, dphi_k_st: -0.03232235342412066, bias: 0.034174250752831224}
      swing_knee: {phi_k_sw: 0.13141549825191606, dphi_k_sw: 0.05422289928283681, bias: -0.22339311051116326}
      stance_ankle: {phi_b: 0.11077780384024255, phi_k_st: 0.0037665557361480527, phi_a_st: 0.15010166064879094, phi_a_sw: 0.1713672544388745, dphi_t_st: 0.054221446275149084, dphi_il: 0.09987190024755631, dphi_k_st: -0.13778596001890822, dphi_a_st: 0.03074392322954446, dphi_a_sw: 0.03279079869046168, bias: -0.41480023096514373}
      swing_ankle: {phi_a_sw: 0.07561129444321421, dphi_a_sw: 0.16024332628621282, bias: 0.033225918219624076}
      hip_adduction: {phi_a_st: 0.03224776070500628, dphi_a_st: 0.07363018671367028, phi_roll: 0.050259769252569676, phi_yaw: -0.08808074722434157, phi_add: 0.15657458831507307, dphi_roll: 0.388999754166798, dphi_yaw: 0.07130598627384178, dphi_add: -0.025267398463761016, bias: 0.15954773331038213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438113824126635, inter_leg: 1.0776873907592497, stance_knee: 1.0432861143922039, swing_knee: 1.0431560814664607, stance_ankle: 0.9736296479007092, swing_ankle: 0.9234691385090219, hip_adduction: 1.061505920645606}
    pd_gains:
      upper_body: {kp: 36.7510296249761, kd: 1.1064972819273375}
      inter_leg: {kp: 28.163263101333264, kd: 0.24497181043160618}
      stance_knee: {kp: 39.59914091752107, kd: 1.0888627812102358}
      swing_knee: {kp: 2.5977356243834158, kd: 0.029347194886167015}
      stance_ankle: {kp: 34.3300519920194, kd: 0.4430941565136492}
      swing_ankle: {kp: 6.613426626767921, kd: 0.40679995789685247}
      hip_adduction: {kp: 15.652258969042766, kd: 1.131429735084589}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10775000599077969, phi_a_st: 0.051008946393783464, dphi_b: -0.1458614023995537, dphi_k_st: 0.16315237500201685, dphi_k_sw: 0.07030049119481586, dphi_a_st: -0.009020030028860395, bias: -0.2566527326142099}
      inter_leg: {phi_t_st: 0.1763593604396146, phi_il: -0.10007554046612445, phi_k_st: 0.05399292038799311, phi_k_sw: -0.12383737550267694, phi_a_st: 0.14185056559455178, dphi_il: -0.4089152582479162, bias: 0.7976503010013043}
      stance_knee: {phi_k_st: -0.046267519225782976, dphi_k_st: -0.02880250016681991, bias: 0.042495505601868856}
      swing_knee: {phi_k_sw: 0.1701160577725345, dphi_k_sw: 0.0037277232545377837, bias: -0.2221584726131849}
      stance_ankle: {phi_b: 0.0948277264671487, phi_k_st: 0.011506070974077912, phi_a_st: 0.17301172730303682, phi_a_sw: 0.18467602759192644, dphi_t_st: 0.05708802771997159, dphi_il: 0.09545397049659811, dphi_k_st: -0.08528458552967536, dphi_a_st: 0.021466413975314475, dphi_a_sw: 0.016181942230103982, bias: -0.40625576940997954}
      swing_ankle: {phi_a_sw: 0.08151614847154298, dphi_a_sw: 0.19025783067053684, bias: 0.016375373886832283}
      hip_adduction: {phi_a_st: 0.06380232626723326, dphi_a_st: 0.03634189617915205, phi_roll: 0.04483649752927213, phi_yaw: -0.05243508756390378, phi_add: 0.1746837849274495, dphi_roll: 0.3543350745668083, dphi_yaw: 0.07237178315369534, dphi_add: -0.027072443912780582, bias: 0.16354828486504835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9605004975269914, inter_leg: 1.0611429144758235, stance_knee: 1.0412986926386185, swing_knee: 1.0469585308143023, stance_ankle: 1.009834355906384, swing_ankle: 0.9302204915702428, hip_adduction: 1.0394210224168463}
    pd_gains:
      upper_body: {kp: 36.725230468037026, kd: 1.1055408780742946}
      inter_leg: {kp: 28.15177847261805, kd: 0.27262116950280435}
      stance_knee: {kp: 39.58909095673234, kd: 1.1129165031911887}
      swing_knee: {kp: 2.5577218979060867, kd: 0.06261282965917848}
      stance_ankle: {kp: 34.32465625438702, kd: 0.4465548059563417}
      swing_ankle: {kp: 6.6943102997089525, kd: 0.42512698159592704}
      hip_adduction: {kp: 15.602415057944645, kd: 1.168264331511976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09418509060613266, phi_a_st: 0.070950285151022, dphi_b: -0.20084847700385705, dphi_k_st: 0.1394302181304653, dphi_k_sw: 0.08368277165493529, dphi_a_st: 0.00948703323916029, bias: -0.25800528450236127}
      inter_leg: {phi_t_st: 0.22500026618821273, phi_il: -0.08306794969055073, phi_k_st: 0.05474494885404621, phi_k_sw: -0.12309237138914401, phi_a_st: 0.150412828586223, dphi_il: -0.39709047297203565, bias: 0.7831147475476686}
      stance_knee: {phi_k_st: -0.05051892517394771, dphi_k_st: -0.016580900015100722, bias: 0.048214531677504766}
      swing_knee: {phi_k_sw: 0.14243831028292872, dphi_k_sw: 0.053719708801759254, bias: -0.1954006466213738}
      stance_ankle: {phi_b: 0.09321045643796444, phi_k_st: 0.003218869948933144, phi_a_st: 0.13359506254219575, phi_a_sw: 0.12108863139991016, dphi_t_st: 0.07225457098654939, dphi_il: 0.10987592214854844, dphi_k_st: -0.14218198708468363, dphi_a_st: 0.048330606316161595, dphi_a_sw: 0.02488611981295348, bias: -0.4093698357588646}
      swing_ankle: {phi_a_sw: 0.041800528092517525, dphi_a_sw: 0.16524520104704515, bias: 0.03474393671227257}
      hip_adduction: {phi_a_st: 0.03283034619306445, dphi_a_st: 0.058127541166108534, phi_roll: 0.05071918411444308, phi_yaw: -0.055316498319513845, phi_add: 0.18476296894380495, dphi_roll: 0.3842401644694962, dphi_yaw: 0.06258599585206517, dphi_add: -0.0034224316906235337, bias: 0.17795884484623456}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489064052091917, inter_leg: 1.0416165882725392, stance_knee: 1.0254655279088882, swing_knee: 1.0669734620011955, stance_ankle: 0.9621868326455689, swing_ankle: 0.9197762196928483, hip_adduction: 1.0520725088630016}
    pd_gains:
      upper_body: {kp: 36.74377826339501, kd: 1.1127173706298177}
      inter_leg: {kp: 28.162629727919793, kd: 0.23652743175356847}
      stance_knee: {kp: 39.60653741169381, kd: 1.072128430219797}
      swing_knee: {kp: 2.5764879615632754, kd: 0.04158268776034048}
      stance_ankle: {kp: 34.327007795498275, kd: 0.4415980637542372}
      swing_ankle: {kp: 6.614163345586921, kd: 0.4048372897243226}
      hip_adduction: {kp: 15.638696976852264, kd: 1.1129010214467407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1290953527159311, phi_a_st: 0.05967771519876306, dphi_b: -0.18576871259885197, dphi_k_st: 0.18034940894024246, dphi_k_sw: 0.06561174304634891, dphi_a_st: 0.03258602975798334, bias: -0.26819064938393283}
      inter_leg: {phi_t_st: 0.19971900878684745, phi_il: -0.08465614948314683, phi_k_st: 0.0485934718021456, phi_k_sw: -0.09588566767836496, phi_a_st: 0.13709740753094646, dphi_il: -0.4190208036005744, bias: 0.7873510850912231}
      stance_knee: {phi_k_st: -0.053156675908607454, dphi_k_st: -0.031389488111514804, bias: 0.059808400689930534}
      swing_knee: {phi_k_sw: 0.12924270250980316, dphi_k_sw: -0.006910242720707075, bias: -0.1776362062063459}
      stance_ankle: {phi_b: 0.07445177431532941, phi_k_st: 0.00021531464218886662, phi_a_st: 0.15434851721463733, phi_a_sw: 0.1693026554532348, dphi_t_st: 0.058072787125543396, dphi_il: 0.10383348430266319, dphi_k_st: -0.11164137332672003, dphi_a_st: 0.017691331967123997, dphi_a_sw: 0.0339113373067811, bias: -0.4237542261757239}
      swing_ankle: {phi_a_sw: 0.025244699590816648, dphi_a_sw: 0.1926777665163042, bias: 0.023966427464336602}
      hip_adduction: {phi_a_st: 0.07760644848621585, dphi_a_st: 0.03398126533618422, phi_roll: 0.08936006326285066, phi_yaw: -0.06779026266976514, phi_add: 0.15685959871659028, dphi_roll: 0.34927818552568923, dphi_yaw: 0.07014774359514882, dphi_add: -0.0344128203259516, bias: 0.18084458656691565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9759365533727633, inter_leg: 1.0675684628607374, stance_knee: 0.991043758156404, swing_knee: 1.0554508013041266, stance_ankle: 1.001978259621459, swing_ankle: 0.943315034495563, hip_adduction: 1.0305135749859746}
    pd_gains:
      upper_body: {kp: 36.728925264957205, kd: 1.0840619536857055}
      inter_leg: {kp: 28.159065553659975, kd: 0.27391860612405583}
      stance_knee: {kp: 39.62088995160555, kd: 1.1092066463872194}
      swing_knee: {kp: 2.623953351135662, kd: 0.024655940216190015}
      stance_ankle: {kp: 34.31836989181199, kd: 0.44799699516287467}
      swing_ankle: {kp: 6.693531007123055, kd: 0.41584061637197967}
      hip_adduction: {kp: 15.672507510789018, kd: 1.0971782769324079}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09737682550624738, phi_a_st: 0.07875911863832012, dphi_b: -0.19175314238888638, dphi_k_st: 0.15662758320898365, dphi_k_sw: 0.07688444211094644, dphi_a_st: 0.01168604568078387, bias: -0.2639710134838427}
      inter_leg: {phi_t_st: 0.21847925851356195, phi_il: -0.08345543682448218, phi_k_st: 0.0504667218034643, phi_k_sw: -0.11363782588283301, phi_a_st: 0.11336624654439632, dphi_il: -0.40327383752472157, bias: 0.7902258743031608}
      stance_knee: {phi_k_st: -0.02074994166573039, dphi_k_st: -0.004756643423065275, bias: 0.04891902665536574}
      swing_knee: {phi_k_sw: 0.12290563667978972, dphi_k_sw: 0.018474109274216385, bias: -0.1843690917651702}
      stance_ankle: {phi_b: 0.10120538103783296, phi_k_st: -0.003374832606443125, phi_a_st: 0.1431193216591456, phi_a_sw: 0.15703507685166546, dphi_t_st: 0.05339722469460838, dphi_il: 0.10495833644467475, dphi_k_st: -0.13512564203472618, dphi_a_st: 0.03565415831428296, dphi_a_sw: 0.0316221993637595, bias: -0.40373436132572427}
      swing_ankle: {phi_a_sw: 0.058327098581909244, dphi_a_sw: 0.15430525009780752, bias: 0.032521415436387244}
      hip_adduction: {phi_a_st: 0.029060707715761386, dphi_a_st: 0.05746703977867885, phi_roll: 0.054799189893336625, phi_yaw: -0.07176545739191866, phi_add: 0.15911974788096891, dphi_roll: 0.38771363834462685, dphi_yaw: 0.06078472525436451, dphi_add: 0.02754021107015823, bias: 0.17172529172851475}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482239391325401, inter_leg: 1.0694581169868393, stance_knee: 1.0498907411922327, swing_knee: 1.0635690227147592, stance_ankle: 0.956455844863627, swing_ankle: 0.9199274049427768, hip_adduction: 1.0573380656926852}
    pd_gains:
      upper_body: {kp: 36.75295908661215, kd: 1.118252494201401}
      inter_leg: {kp: 28.15848440236435, kd: 0.2517817947679898}
      stance_knee: {kp: 39.60341513523029, kd: 1.0798945958692374}
      swing_knee: {kp: 2.5975892964595215, kd: 0.03511603987461256}
      stance_ankle: {kp: 34.33162652941759, kd: 0.4368372261087949}
      swing_ankle: {kp: 6.613602470280811, kd: 0.40797545480386105}
      hip_adduction: {kp: 15.582119885006534, kd: 1.1134312355897393}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14085197912533617, phi_a_st: 0.05012629201387896, dphi_b: -0.16592099957884196, dphi_k_st: 0.17481980054624946, dphi_k_sw: 0.0714279368370427, dphi_a_st: 0.027049883198111475, bias: -0.24379643959292008}
      inter_leg: {phi_t_st: 0.19337222533312126, phi_il: -0.08295909117233033, phi_k_st: 0.04645998696991348, phi_k_sw: -0.12381767146175982, phi_a_st: 0.15061290879281547, dphi_il: -0.40385253348548394, bias: 0.8184078106685957}
      stance_knee: {phi_k_st: -0.045662760749498904, dphi_k_st: 0.009138866683271676, bias: 0.08068821313235963}
      swing_knee: {phi_k_sw: 0.16943289582925036, dphi_k_sw: 0.0040540628121034546, bias: -0.1967920646283032}
      stance_ankle: {phi_b: 0.10196638371858786, phi_k_st: 0.007951860299519933, phi_a_st: 0.16952849649576046, phi_a_sw: 0.17308994909369965, dphi_t_st: 0.052723521789898586, dphi_il: 0.08258408480355678, dphi_k_st: -0.09207565073159073, dphi_a_st: 0.024598803717679127, dphi_a_sw: 0.0197481946013478, bias: -0.4079221619364432}
      swing_ankle: {phi_a_sw: 0.02444120027115719, dphi_a_sw: 0.18970713238402123, bias: 0.032003869643511484}
      hip_adduction: {phi_a_st: 0.09916386534328367, dphi_a_st: 0.042852692490905515, phi_roll: 0.06534149889540793, phi_yaw: -0.06010856260190136, phi_add: 0.16334823019863942, dphi_roll: 0.3891367428715028, dphi_yaw: 0.06881259099668911, dphi_add: -0.04058448697087718, bias: 0.17341429692817434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546563953486467, inter_leg: 1.0540898446419757, stance_knee: 1.0504271874483688, swing_knee: 1.0475411540858832, stance_ankle: 0.94611082271954, swing_ankle: 0.9223167376664534, hip_adduction: 1.030471581731832}
    pd_gains:
      upper_body: {kp: 36.75291148714934, kd: 1.119839525396724}
      inter_leg: {kp: 28.157796877409417, kd: 0.2491611806806136}
      stance_knee: {kp: 39.609341991891505, kd: 1.0662923712952053}
      swing_knee: {kp: 2.614588202299946, kd: 0.03793836672454677}
      stance_ankle: {kp: 34.33840581357991, kd: 0.44205756203276536}
      swing_ankle: {kp: 6.611819060605074, kd: 0.36652927505087607}
      hip_adduction: {kp: 15.60203328030904, kd: 1.1144545540108048}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10106054934696157, phi_a_st: 0.06188653296019923, dphi_b: -0.17943260117149468, dphi_k_st: 0.1781142309795819, dphi_k_sw: 0.06135860317814558, dphi_a_st: 0.027260642418317597, bias: -0.26439738834450605}
      inter_leg: {phi_t_st: 0.19181604144522071, phi_il: -0.07373948431823377, phi_k_st: 0.055095845203140974, phi_k_sw: -0.10822202945420349, phi_a_st: 0.1357440549747112, dphi_il: -0.436674699155026, bias: 0.7847817417278267}
      stance_knee: {phi_k_st: -0.045598511358967767, dphi_k_st: -0.02481091915713378, bias: 0.06045122490548695}
      swing_knee: {phi_k_sw: 0.1605190828745424, dphi_k_sw: 0.008974715696633733, bias: -0.19132056609542877}
      stance_ankle: {phi_b: 0.0784515381872849, phi_k_st: 0.010260318607289726, phi_a_st: 0.14511767296326683, phi_a_sw: 0.1686552064405976, dphi_t_st: 0.05281561718677978, dphi_il: 0.09331755332660081, dphi_k_st: -0.1017959772443252, dphi_a_st: 0.03995996934092881, dphi_a_sw: 0.037224985579898284, bias: -0.41062898846387885}
      swing_ankle: {phi_a_sw: 0.00919720711281244, dphi_a_sw: 0.17871504122626575, bias: 0.02511374134523768}
      hip_adduction: {phi_a_st: 0.05845739747040597, dphi_a_st: 0.027221623531479104, phi_roll: 0.0840652798147105, phi_yaw: -0.07357281585958399, phi_add: 0.14025962279147466, dphi_roll: 0.36329738513971505, dphi_yaw: 0.06624680435154337, dphi_add: -0.019647982046024602, bias: 0.18556204645871854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9492345873681378, inter_leg: 1.0315746764545675, stance_knee: 1.0106508509705556, swing_knee: 1.0621055644692887, stance_ankle: 1.0102512222370748, swing_ankle: 0.9291293464391377, hip_adduction: 1.0356103923792561}
    pd_gains:
      upper_body: {kp: 36.747728659773934, kd: 1.1225661422050817}
      inter_leg: {kp: 28.09024073014546, kd: 0.2367356364018225}
      stance_knee: {kp: 39.65803164500976, kd: 1.1005069388958735}
      swing_knee: {kp: 2.623374366354929, kd: 0.05002545440434297}
      stance_ankle: {kp: 34.333471431534086, kd: 0.43659811017414507}
      swing_ankle: {kp: 6.647099029754803, kd: 0.36219421415174236}
      hip_adduction: {kp: 15.634716435640769, kd: 1.1028957897281082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13075991411995105, phi_a_st: 0.061530165585192975, dphi_b: -0.20219609243697295, dphi_k_st: 0.13575128790797525, dphi_k_sw: 0.07475242116204564, dphi_a_st: 0.03460922837535027, bias: -0.25156815071028343}
      inter_leg: {phi_t_st: 0.19108600274872425, phi_il: -0.07418078040030203, phi_k_st: 0.044706716323470355, phi_k_sw: -0.12192455153002597, phi_a_st: 0.1344819244791041, dphi_il: -0.3891451949867466, bias: 0.7838859037206315}
      stance_knee: {phi_k_st: -0.04962735064701217, dphi_k_st: -0.010187424481623087, bias: 0.04146969974824987}
      swing_knee: {phi_k_sw: 0.15562545601903086, dphi_k_sw: 0.021335738124356633, bias: -0.1771997446796823}
      stance_ankle: {phi_b: 0.07977690124998973, phi_k_st: 0.006532257956396708, phi_a_st: 0.1497272820467946, phi_a_sw: 0.15721889496151117, dphi_t_st: 0.07421271409223057, dphi_il: 0.09378193520694794, dphi_k_st: -0.08700803692707496, dphi_a_st: 0.048473599177221015, dphi_a_sw: 0.02765396994773653, bias: -0.40520989151624287}
      swing_ankle: {phi_a_sw: 0.029312642529273923, dphi_a_sw: 0.15922350608288202, bias: 0.030099602234643023}
      hip_adduction: {phi_a_st: 0.09953231931358865, dphi_a_st: 0.02462095280788084, phi_roll: 0.05553380060962956, phi_yaw: -0.07197651406729992, phi_add: 0.15277280198376952, dphi_roll: 0.3822295743856443, dphi_yaw: 0.09653218959335619, dphi_add: -0.0110048726671222, bias: 0.16730055004532762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9756348631870666, inter_leg: 1.0319003612714064, stance_knee: 0.9903718559381567, swing_knee: 1.0490479467839362, stance_ankle: 0.997127809465943, swing_ankle: 0.9192474537508828, hip_adduction: 1.0419508398504083}
    pd_gains:
      upper_body: {kp: 36.73223222866963, kd: 1.0832117312131162}
      inter_leg: {kp: 28.150652087800346, kd: 0.22635801587548326}
      stance_knee: {kp: 39.64880521285221, kd: 1.091835107175191}
      swing_knee: {kp: 2.63350977229774, kd: 0.043995257075332535}
      stance_ankle: {kp: 34.32159614416621, kd: 0.4074905606798528}
      swing_ankle: {kp: 6.688886872588794, kd: 0.3866874289818092}
      hip_adduction: {kp: 15.631032048995623, kd: 1.0966260883450274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12506496259254588, phi_a_st: 0.06130021494214459, dphi_b: -0.1979306265895528, dphi_k_st: 0.19764937187227066, dphi_k_sw: 0.0737691701214011, dphi_a_st: 0.008588143557873254, bias: -0.290485182437782}
      inter_leg: {phi_t_st: 0.2214098362966338, phi_il: -0.07632251434232362, phi_k_st: 0.05373377412723065, phi_k_sw: -0.12473056017790872, phi_a_st: 0.1191147667979414, dphi_il: -0.3917499313119008, bias: 0.7888161663642326}
      stance_knee: {phi_k_st: -0.04983696123236912, dphi_k_st: -0.01523092369411346, bias: 0.04506060712854628}
      swing_knee: {phi_k_sw: 0.11377859432046655, dphi_k_sw: 0.025705372303827658, bias: -0.2259580603701553}
      stance_ankle: {phi_b: 0.10804363500853073, phi_k_st: 0.012166881368311896, phi_a_st: 0.1494246598366518, phi_a_sw: 0.15455516843375888, dphi_t_st: 0.0633489726518013, dphi_il: 0.10290659440671188, dphi_k_st: -0.13681916589616, dphi_a_st: 0.03914467233616741, dphi_a_sw: 0.03604789418263205, bias: -0.40875839902117167}
      swing_ankle: {phi_a_sw: 0.035598865419063694, dphi_a_sw: 0.15185038805524798, bias: 0.03756372172919925}
      hip_adduction: {phi_a_st: 0.04006766178152648, dphi_a_st: 0.0667503393901363, phi_roll: 0.04926057242713241, phi_yaw: -0.07111621929270803, phi_add: 0.1486580349117447, dphi_roll: 0.37646299715191084, dphi_yaw: 0.07544769278104639, dphi_add: -0.021340267916029155, bias: 0.18348919407404876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9572491699238557, inter_leg: 1.0389595294578413, stance_knee: 1.0207127031315046, swing_knee: 1.0506064580808565, stance_ankle: 0.9746715426699968, swing_ankle: 0.910437588608955, hip_adduction: 1.0263310622451076}
    pd_gains:
      upper_body: {kp: 36.73822787607337, kd: 1.0728377096368347}
      inter_leg: {kp: 28.132600309194324, kd: 0.24174722911065635}
      stance_knee: {kp: 39.62962368314575, kd: 1.0913906882930826}
      swing_knee: {kp: 2.6259754288938324, kd: 0.05228796584043393}
      stance_ankle: {kp: 34.323774190117874, kd: 0.3999463204297787}
      swing_ankle: {kp: 6.632523474586137, kd: 0.3872505023307693}
      hip_adduction: {kp: 15.63080340748678, kd: 1.1098984498000442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10332495635584109, phi_a_st: 0.06758613619394878, dphi_b: -0.15657214292341465, dphi_k_st: 0.17798788584880273, dphi_k_sw: 0.08431389134941535, dphi_a_st: 0.002533904528293672, bias: -0.2693066598679941}
      inter_leg: {phi_t_st: 0.19299216834560734, phi_il: -0.08458129386440497, phi_k_st: 0.0482014444397598, phi_k_sw: -0.13454312370085764, phi_a_st: 0.15926569836552204, dphi_il: -0.43192936970322776, bias: 0.8093509766895814}
      stance_knee: {phi_k_st: -0.034845332622799485, dphi_k_st: -0.01508804787287948, bias: 0.04650113134572682}
      swing_knee: {phi_k_sw: 0.13763205705788611, dphi_k_sw: 0.04263736325268553, bias: -0.2412345056213906}
      stance_ankle: {phi_b: 0.06942143031033128, phi_k_st: 0.0026525919383086584, phi_a_st: 0.14544865708380342, phi_a_sw: 0.14441462281173661, dphi_t_st: 0.06674942481781333, dphi_il: 0.08303307489484339, dphi_k_st: -0.08831173862200752, dphi_a_st: 0.03309417808955453, dphi_a_sw: 0.032448734464439064, bias: -0.4134982852614183}
      swing_ankle: {phi_a_sw: 0.04546100062567518, dphi_a_sw: 0.17144576275278356, bias: 0.022746080735867896}
      hip_adduction: {phi_a_st: 0.05273902918949999, dphi_a_st: 0.015042386927331886, phi_roll: 0.07048029405815714, phi_yaw: -0.08815010525274275, phi_add: 0.17446221268584158, dphi_roll: 0.3453772680304982, dphi_yaw: 0.07550360098989031, dphi_add: -0.015812952280748305, bias: 0.164823274894918}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9516808033638419, inter_leg: 1.049753905397036, stance_knee: 1.0245702892255981, swing_knee: 1.0687122715016455, stance_ankle: 0.9552870503983453, swing_ankle: 0.9229891767989923, hip_adduction: 1.0561948364617089}
    pd_gains:
      upper_body: {kp: 36.74033930917465, kd: 1.111244842307102}
      inter_leg: {kp: 28.16482106494082, kd: 0.23715925890522582}
      stance_knee: {kp: 39.60545821766214, kd: 1.065946361919637}
      swing_knee: {kp: 2.5739296789957753, kd: 0.040456124057448924}
      stance_ankle: {kp: 34.32279219404956, kd: 0.4327087194620992}
      swing_ankle: {kp: 6.616916446250198, kd: 0.4034294809791505}
      hip_adduction: {kp: 15.649194684363433, kd: 1.1091557548497266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11958759113757877, phi_a_st: 0.05864264155119719, dphi_b: -0.18495539345953618, dphi_k_st: 0.16781192770500208, dphi_k_sw: 0.06392970195891165, dphi_a_st: 0.036861133392796265, bias: -0.2817643548219026}
      inter_leg: {phi_t_st: 0.19539270843168388, phi_il: -0.09355187221179478, phi_k_st: 0.04248940278175262, phi_k_sw: -0.09537585910632533, phi_a_st: 0.1492399372153646, dphi_il: -0.42001425278736504, bias: 0.8120652758705855}
      stance_knee: {phi_k_st: -0.04790312157713087, dphi_k_st: -0.020432243379186768, bias: 0.048443557447301375}
      swing_knee: {phi_k_sw: 0.1246801944644244, dphi_k_sw: 0.010857051960525083, bias: -0.17633672280354004}
      stance_ankle: {phi_b: 0.08333880759854309, phi_k_st: -0.007485510988442936, phi_a_st: 0.15270388749465663, phi_a_sw: 0.17365658466150855, dphi_t_st: 0.04849058765981174, dphi_il: 0.09541780742820072, dphi_k_st: -0.11577345184692556, dphi_a_st: 0.030277348146313207, dphi_a_sw: 0.03171617377553387, bias: -0.4101554699093823}
      swing_ankle: {phi_a_sw: 0.02552522892904864, dphi_a_sw: 0.1966490239563077, bias: 0.02596459584363399}
      hip_adduction: {phi_a_st: 0.07589250520753692, dphi_a_st: 0.03893621407433593, phi_roll: 0.09589309824491771, phi_yaw: -0.0693476825342802, phi_add: 0.16075959176955573, dphi_roll: 0.35110890537397127, dphi_yaw: 0.07097077668618727, dphi_add: -0.03292623198876397, bias: 0.16905861796265442}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320295641223986, inter_leg: 1.0375322925286152, stance_knee: 1.0298086712466124, swing_knee: 1.0308547745336647, stance_ankle: 0.9931766656215606, swing_ankle: 0.9170905766764499, hip_adduction: 1.0355450009585698}
    pd_gains:
      upper_body: {kp: 36.73161291098942, kd: 1.0806838600252686}
      inter_leg: {kp: 28.146508412163804, kd: 0.24851059973873368}
      stance_knee: {kp: 39.6492391694966, kd: 1.0803896308675123}
      swing_knee: {kp: 2.6138293096501375, kd: 0.052104413721271635}
      stance_ankle: {kp: 34.323070187831796, kd: 0.42012695027239716}
      swing_ankle: {kp: 6.6107480789528354, kd: 0.3970563073734352}
      hip_adduction: {kp: 15.628544473698101, kd: 1.1011267708352037}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1004027741329585, phi_a_st: 0.05899163249906185, dphi_b: -0.16252551682916225, dphi_k_st: 0.18671236659175858, dphi_k_sw: 0.08103076481711707, dphi_a_st: 0.00489525095289012, bias: -0.29257278223827793}
      inter_leg: {phi_t_st: 0.19094190780604275, phi_il: -0.08244537837537322, phi_k_st: 0.04248999803892151, phi_k_sw: -0.1336176680317888, phi_a_st: 0.11636484970839323, dphi_il: -0.4280279463270204, bias: 0.7991751900893143}
      stance_knee: {phi_k_st: -0.04690370160236919, dphi_k_st: 0.0035746821582035397, bias: 0.04070767091028911}
      swing_knee: {phi_k_sw: 0.12557323585365635, dphi_k_sw: 0.01578298250776468, bias: -0.23603615627783045}
      stance_ankle: {phi_b: 0.0652566561835241, phi_k_st: -1.4998540073946076e-06, phi_a_st: 0.14862225127995193, phi_a_sw: 0.14985039676365433, dphi_t_st: 0.06253365426837898, dphi_il: 0.08757164992102079, dphi_k_st: -0.10390458499015207, dphi_a_st: 0.024434792535888653, dphi_a_sw: 0.04335918718924443, bias: -0.40940631656836707}
      swing_ankle: {phi_a_sw: 0.04576945310973106, dphi_a_sw: 0.15720989288452925, bias: 0.026419394190680876}
      hip_adduction: {phi_a_st: 0.04925458531290028, dphi_a_st: 0.004840654373008764, phi_roll: 0.06464302785030313, phi_yaw: -0.0787185686669026, phi_add: 0.1867421091387439, dphi_roll: 0.33555454622597713, dphi_yaw: 0.08208183183020291, dphi_add: -0.002247199349395569, bias: 0.15640551783782938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9530692936815308, inter_leg: 1.0521056780115026, stance_knee: 1.0412967316740451, swing_knee: 1.0372885827407161, stance_ankle: 0.9728425798638661, swing_ankle: 0.9256768582742605, hip_adduction: 1.0544072780752558}
    pd_gains:
      upper_body: {kp: 36.73971723200274, kd: 1.113220028536353}
      inter_leg: {kp: 28.16679878179457, kd: 0.2708029859141823}
      stance_knee: {kp: 39.5991740847493, kd: 1.1066085698184454}
      swing_knee: {kp: 2.6213221707505947, kd: 0.046976868634929905}
      stance_ankle: {kp: 34.33471598874556, kd: 0.4143479862110998}
      swing_ankle: {kp: 6.609928845356952, kd: 0.4154001235183763}
      hip_adduction: {kp: 15.639781340958294, kd: 1.1276295115777422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11690736475741184, phi_a_st: 0.055885756347536196, dphi_b: -0.1468501526085669, dphi_k_st: 0.17980660569527304, dphi_k_sw: 0.07285377321162048, dphi_a_st: -0.00606267541343792, bias: -0.2691777876841204}
      inter_leg: {phi_t_st: 0.19735692620840536, phi_il: -0.11085062460935775, phi_k_st: 0.03908931239946621, phi_k_sw: -0.12883461708513663, phi_a_st: 0.15223456295727225, dphi_il: -0.4143845433814378, bias: 0.7917730974906965}
      stance_knee: {phi_k_st: -0.06327547664548314, dphi_k_st: -0.023927334933123195, bias: 0.04349886378626625}
      swing_knee: {phi_k_sw: 0.1645881373357145, dphi_k_sw: 0.060129290456747864, bias: -0.22042252573633703}
      stance_ankle: {phi_b: 0.09058412002772145, phi_k_st: 0.002851795898111076, phi_a_st: 0.15009763000181894, phi_a_sw: 0.1746584110933851, dphi_t_st: 0.05776661690484593, dphi_il: 0.0891386841747288, dphi_k_st: -0.07894526675433956, dphi_a_st: 0.03256825358984708, dphi_a_sw: 0.035592374286543715, bias: -0.41179575954348496}
      swing_ankle: {phi_a_sw: 0.07379625565938139, dphi_a_sw: 0.18475975534770758, bias: 0.022597909999658685}
      hip_adduction: {phi_a_st: 0.06089067923980743, dphi_a_st: 0.0065409378984259015, phi_roll: 0.043631677678735686, phi_yaw: -0.08504930645687163, phi_add: 0.1835401907793708, dphi_roll: 0.3964340585618559, dphi_yaw: 0.06420139298176801, dphi_add: -0.017265856068057292, bias: 0.1678876917015812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0713491072664827, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9960436625439599, swing_ankle: 0.9099789386440102, hip_adduction: 1.0699744606343913}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.11706839645009}
      inter_leg: {kp: 28.105477869700177, kd: 0.24323729939079883}
      stance_knee: {kp: 39.65552383284644, kd: 1.0810594816699906}
      swing_knee: {kp: 2.5592892408281815, kd: 0.03977320683116496}
      stance_ankle: {kp: 34.32677695040882, kd: 0.42733847511841416}
      swing_ankle: {kp: 6.644093716832797, kd: 0.40886239015915204}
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
      upper_body: {phi_b: 0.13577008348754188, phi_a_st: 0.07977247624835407, dphi_b: -0.20899712359902584, dphi_k_st: 0.15888928896326826, dphi_k_sw: 0.052443921606888745, dphi_a_st: 0.035118099417521524, bias: -0.25509290743428326}
      inter_leg: {phi_t_st: 0.21563124908947362, phi_il: -0.1005507282205769, phi_k_st: 0.04990736286678376, phi_k_sw: -0.10372645635219137, phi_a_st: 0.13924486228323835, dphi_il: -0.4011108842848915, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.028368518507406796, dphi_k_st: -0.009831668142695647, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.15531740268053307, dphi_k_sw: 0.0011789071002091265, bias: -0.17640546437120133}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: 0.008305388670829266, phi_a_st: 0.15487096939276926, phi_a_sw: 0.1575797650909248, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.1053971176333567, dphi_a_st: 0.03465542762417089, dphi_a_sw: 0.043514508584636076, bias: -0.4114146539588735}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.19975879238854272, bias: 0.023811287830318495}
      hip_adduction: {phi_a_st: 0.06953376962175316, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.07335606588856947, phi_add: 0.1570295781068285, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07461255670908032, dphi_add: 0.01769692446735978, bias: 0.17846195821215946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9195222556025067, inter_leg: 1.045803580661335, stance_knee: 1.0157719252793942, swing_knee: 1.0512572746089048, stance_ankle: 0.9581351889036362, swing_ankle: 0.9214292189269254, hip_adduction: 1.0536051168475813}
    pd_gains:
      upper_body: {kp: 36.75344785311173, kd: 1.1125641725214352}
      inter_leg: {kp: 28.160830381564043, kd: 0.22906826925130203}
      stance_knee: {kp: 39.60902300724474, kd: 1.0853917490720713}
      swing_knee: {kp: 2.5741623822349537, kd: 0.04320022482675018}
      stance_ankle: {kp: 34.32401689607016, kd: 0.43430575676942734}
      swing_ankle: {kp: 6.605982523062186, kd: 0.4125959861801425}
      hip_adduction: {kp: 15.64127784872705, kd: 1.1282878503310887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12185852869224396, phi_a_st: 0.050305696635372626, dphi_b: -0.15723285452628344, dphi_k_st: 0.17227918860400301, dphi_k_sw: 0.06643864447801676, dphi_a_st: 0.03230761468973663, bias: -0.26715199757183106}
      inter_leg: {phi_t_st: 0.20927248686236818, phi_il: -0.09090411360189245, phi_k_st: 0.04800646481594643, phi_k_sw: -0.09703223233202264, phi_a_st: 0.1324314508492452, dphi_il: -0.4315636986424858, bias: 0.7773219593584392}
      stance_knee: {phi_k_st: -0.06015106991135014, dphi_k_st: -0.029922535495033323, bias: 0.05461460141760981}
      swing_knee: {phi_k_sw: 0.1229383142882566, dphi_k_sw: 0.006680373670370269, bias: -0.18041722656797507}
      stance_ankle: {phi_b: 0.07989953478024495, phi_k_st: -0.01203929128116591, phi_a_st: 0.14968150641139188, phi_a_sw: 0.18427664988255935, dphi_t_st: 0.06928834347391069, dphi_il: 0.093092518611259, dphi_k_st: -0.11005931124470276, dphi_a_st: 0.009764032777353186, dphi_a_sw: 0.038192834610633365, bias: -0.4081195597450933}
      swing_ankle: {phi_a_sw: 0.01628913937880297, dphi_a_sw: 0.19231538145028154, bias: 0.02395252031906102}
      hip_adduction: {phi_a_st: 0.07185041383240821, dphi_a_st: 0.039103592543159885, phi_roll: 0.08316813376976911, phi_yaw: -0.06589066991512096, phi_add: 0.14883748110873526, dphi_roll: 0.34696985387020424, dphi_yaw: 0.06525676720168012, dphi_add: -0.03999525394860433, bias: 0.1664922182817968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.966550336551548, inter_leg: 1.0690273937009627, stance_knee: 0.9772152656302929, swing_knee: 1.0508315846103446, stance_ankle: 1.0054421670211802, swing_ankle: 0.9695974554168361, hip_adduction: 1.0009472552617609}
    pd_gains:
      upper_body: {kp: 36.76130586021853, kd: 1.084360581852933}
      inter_leg: {kp: 28.149696931929636, kd: 0.25300751586808706}
      stance_knee: {kp: 39.60466865382802, kd: 1.090460092943865}
      swing_knee: {kp: 2.62656380393472, kd: 0.050026071137497144}
      stance_ankle: {kp: 34.311316744620406, kd: 0.43888099779367185}
      swing_ankle: {kp: 6.692413930055986, kd: 0.40000503964933265}
      hip_adduction: {kp: 15.66545385297589, kd: 1.1261397202436776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10513307013719776, phi_a_st: 0.05019452919565551, dphi_b: -0.20358468688635914, dphi_k_st: 0.16087666879504925, dphi_k_sw: 0.07396048097945795, dphi_a_st: -0.003530862526835328, bias: -0.27893891052057096}
      inter_leg: {phi_t_st: 0.2127286108905578, phi_il: -0.08755478610354388, phi_k_st: 0.0644980061365499, phi_k_sw: -0.12292475947061414, phi_a_st: 0.11831280657083451, dphi_il: -0.42775321347936196, bias: 0.7769099021147424}
      stance_knee: {phi_k_st: -0.03960531112435171, dphi_k_st: -0.0002814392245640146, bias: 0.04331918271130773}
      swing_knee: {phi_k_sw: 0.12487209710656798, dphi_k_sw: 0.028668230981086073, bias: -0.18920164451393576}
      stance_ankle: {phi_b: 0.1048913816395997, phi_k_st: -0.0064721876999461305, phi_a_st: 0.15549685169764743, phi_a_sw: 0.14924196581504265, dphi_t_st: 0.054472303718360565, dphi_il: 0.10150170647021724, dphi_k_st: -0.08554449469882802, dphi_a_st: 0.04074868480241857, dphi_a_sw: 0.02051992500056337, bias: -0.41626145779191365}
      swing_ankle: {phi_a_sw: 0.0838538054124701, dphi_a_sw: 0.19044180522260265, bias: 0.015399730366987996}
      hip_adduction: {phi_a_st: 0.05039570640412199, dphi_a_st: 0.057672272932215524, phi_roll: 0.03601929749572839, phi_yaw: -0.09115994835909604, phi_add: 0.16655136340293258, dphi_roll: 0.3856113905330186, dphi_yaw: 0.07571529078857499, dphi_add: 0.014043760914048726, bias: 0.16264015097004397}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9544049116417508, inter_leg: 1.0667747923155573, stance_knee: 1.0231163047899259, swing_knee: 1.040277860315881, stance_ankle: 1.01667276151433, swing_ankle: 0.9393264331747141, hip_adduction: 1.0434447205647752}
    pd_gains:
      upper_body: {kp: 36.73303281593301, kd: 1.1009955703963035}
      inter_leg: {kp: 28.114646699229148, kd: 0.24634898691535245}
      stance_knee: {kp: 39.61015922571785, kd: 1.0673557414323067}
      swing_knee: {kp: 2.6243132210047997, kd: 0.04023408819909185}
      stance_ankle: {kp: 34.30415071435864, kd: 0.4357949332207322}
      swing_ankle: {kp: 6.686976580638546, kd: 0.40484967402939925}
      hip_adduction: {kp: 15.61199362338315, kd: 1.150127039931365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10044891806732277, phi_a_st: 0.06801882909463182, dphi_b: -0.18871714223831107, dphi_k_st: 0.14680121792715808, dphi_k_sw: 0.0836366598308129, dphi_a_st: 0.047187372778325, bias: -0.2689640135515652}
      inter_leg: {phi_t_st: 0.2079072274307828, phi_il: -0.07206443930496108, phi_k_st: 0.035266472156929386, phi_k_sw: -0.11537914705249808, phi_a_st: 0.14183559487137065, dphi_il: -0.39121941524691717, bias: 0.8033079082588073}
      stance_knee: {phi_k_st: -0.035207969645869336, dphi_k_st: 0.0014006126309881075, bias: 0.04596585902643061}
      swing_knee: {phi_k_sw: 0.14532577789239937, dphi_k_sw: 0.025659481060744282, bias: -0.20654068573113737}
      stance_ankle: {phi_b: 0.08625512921441746, phi_k_st: -0.00017924849938206555, phi_a_st: 0.1503101382906444, phi_a_sw: 0.15142324925714049, dphi_t_st: 0.06311896481755017, dphi_il: 0.09513490910945083, dphi_k_st: -0.13194172810557955, dphi_a_st: 0.01605400185877479, dphi_a_sw: 0.025547873301931943, bias: -0.39983807598491816}
      swing_ankle: {phi_a_sw: 0.061779455043661606, dphi_a_sw: 0.1438436077054248, bias: 0.022594733611057898}
      hip_adduction: {phi_a_st: 0.10498672807106478, dphi_a_st: 0.07612606010006241, phi_roll: 0.039490677069071264, phi_yaw: -0.057200135488812164, phi_add: 0.186006721277081, dphi_roll: 0.37264226557205976, dphi_yaw: 0.051883591036044244, dphi_add: 0.016763492607309263, bias: 0.18106403470205967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9435805600750066, inter_leg: 1.0275899416669407, stance_knee: 0.9922124971650575, swing_knee: 1.0567460126200214, stance_ankle: 0.9635804638730583, swing_ankle: 0.9354120832567441, hip_adduction: 1.051071980893986}
    pd_gains:
      upper_body: {kp: 36.74615461565759, kd: 1.1167770163367934}
      inter_leg: {kp: 28.15835273013498, kd: 0.2500297877197084}
      stance_knee: {kp: 39.593053991240104, kd: 1.1047317653630153}
      swing_knee: {kp: 2.601348137453656, kd: 0.04156144996365661}
      stance_ankle: {kp: 34.32936037900887, kd: 0.4398582422115045}
      swing_ankle: {kp: 6.625707490234847, kd: 0.4050469268787755}
      hip_adduction: {kp: 15.577839113324606, kd: 1.166196077960076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13175705829232306, phi_a_st: 0.05802647221702138, dphi_b: -0.15886112080101503, dphi_k_st: 0.18067456808534202, dphi_k_sw: 0.06790861571186328, dphi_a_st: 0.026273022081349788, bias: -0.24557502788669813}
      inter_leg: {phi_t_st: 0.19915949933116844, phi_il: -0.0610340689783146, phi_k_st: 0.04567389543693988, phi_k_sw: -0.12032310683217355, phi_a_st: 0.1523800102996365, dphi_il: -0.3927819271158367, bias: 0.8070540345472195}
      stance_knee: {phi_k_st: -0.04660372214210686, dphi_k_st: -0.02473199522591952, bias: 0.05067058106719548}
      swing_knee: {phi_k_sw: 0.16276275078303834, dphi_k_sw: 0.00916395138936842, bias: -0.1765814306102335}
      stance_ankle: {phi_b: 0.10161056402179233, phi_k_st: 0.007199790261086523, phi_a_st: 0.1643801163326649, phi_a_sw: 0.15954728329293416, dphi_t_st: 0.0671874905858234, dphi_il: 0.10426592295676906, dphi_k_st: -0.08789006244456853, dphi_a_st: 0.029950838715976792, dphi_a_sw: 0.024257879323281804, bias: -0.401028973867006}
      swing_ankle: {phi_a_sw: 0.025768015265289396, dphi_a_sw: 0.1962980097975337, bias: 0.03223126211160745}
      hip_adduction: {phi_a_st: 0.07651787140747747, dphi_a_st: 0.022739538997350095, phi_roll: 0.06250945556864862, phi_yaw: -0.07993223796661812, phi_add: 0.16191268565612746, dphi_roll: 0.35397008213727127, dphi_yaw: 0.07062140864361446, dphi_add: -0.0047560664344434254, bias: 0.15901797068762852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300305154134688, inter_leg: 1.0513911350408964, stance_knee: 1.0494203482828564, swing_knee: 1.055079598340837, stance_ankle: 0.948049207573336, swing_ankle: 0.9267458952962224, hip_adduction: 1.0261356014883225}
    pd_gains:
      upper_body: {kp: 36.75671038280696, kd: 1.1068754516032184}
      inter_leg: {kp: 28.154820250015412, kd: 0.2505112211428936}
      stance_knee: {kp: 39.59459066422829, kd: 1.0603532711440706}
      swing_knee: {kp: 2.611814027377686, kd: 0.029444306110356453}
      stance_ankle: {kp: 34.33812290959885, kd: 0.44518761688457853}
      swing_ankle: {kp: 6.615011923019438, kd: 0.37146753609566757}
      hip_adduction: {kp: 15.617231446834325, kd: 1.1150460707883163}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10509406215634137, phi_a_st: 0.06482622334328694, dphi_b: -0.17322744718061697, dphi_k_st: 0.16055504901701226, dphi_k_sw: 0.057481469631445736, dphi_a_st: 0.031190533856144467, bias: -0.26538646836192564}
      inter_leg: {phi_t_st: 0.21169387018217267, phi_il: -0.08618876702836448, phi_k_st: 0.04587993411263966, phi_k_sw: -0.11730192654660725, phi_a_st: 0.14337687835840887, dphi_il: -0.4395293689854313, bias: 0.7720789726182233}
      stance_knee: {phi_k_st: -0.04933884942684065, dphi_k_st: -0.02325535906059198, bias: 0.0656910035197112}
      swing_knee: {phi_k_sw: 0.1584826710022591, dphi_k_sw: 0.017814640774435356, bias: -0.1852231975429902}
      stance_ankle: {phi_b: 0.09132807609177733, phi_k_st: 0.008463096571809747, phi_a_st: 0.1571382718556092, phi_a_sw: 0.1733013972181971, dphi_t_st: 0.05239714814697197, dphi_il: 0.09784469244485679, dphi_k_st: -0.09721280384621259, dphi_a_st: 0.036437897563921864, dphi_a_sw: 0.03225537498205621, bias: -0.4188763499204827}
      swing_ankle: {phi_a_sw: 0.01346612287567803, dphi_a_sw: 0.1791050188367636, bias: 0.028511934690168897}
      hip_adduction: {phi_a_st: 0.057542053462107536, dphi_a_st: 0.03689127135322236, phi_roll: 0.09324753010991477, phi_yaw: -0.07903134932312894, phi_add: 0.1443801269015708, dphi_roll: 0.350045986451642, dphi_yaw: 0.06257422648997646, dphi_add: -0.011076233006122215, bias: 0.18062407793439816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9425739666851449, inter_leg: 1.0609075088761537, stance_knee: 1.0177298709552363, swing_knee: 1.0308413524615079, stance_ankle: 0.9637139103745587, swing_ankle: 0.9257376422699425, hip_adduction: 1.023599068432157}
    pd_gains:
      upper_body: {kp: 36.74815526802922, kd: 1.1177332304776386}
      inter_leg: {kp: 28.142265766328155, kd: 0.2350953370077104}
      stance_knee: {kp: 39.63978943635334, kd: 1.0587344458514116}
      swing_knee: {kp: 2.5718407695122383, kd: 0.03733084167884508}
      stance_ankle: {kp: 34.325841464659156, kd: 0.43612866169147935}
      swing_ankle: {kp: 6.623264012506793, kd: 0.40838980259149477}
      hip_adduction: {kp: 15.63892550170591, kd: 1.11135164404044}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1121012832506163, phi_a_st: 0.043817046100201366, dphi_b: -0.16717166766335376, dphi_k_st: 0.17743060157493357, dphi_k_sw: 0.08290564171665821, dphi_a_st: 0.03953229709261039, bias: -0.2767867516888349}
      inter_leg: {phi_t_st: 0.20111227456066014, phi_il: -0.10190238867082387, phi_k_st: 0.046060206597959716, phi_k_sw: -0.10068143532578827, phi_a_st: 0.13839292786619659, dphi_il: -0.42382465596653146, bias: 0.7882660195198775}
      stance_knee: {phi_k_st: -0.05571086384634955, dphi_k_st: 0.0012179850104013317, bias: 0.0454712516760947}
      swing_knee: {phi_k_sw: 0.13243169995020027, dphi_k_sw: 0.0017971412203359718, bias: -0.1719864341228587}
      stance_ankle: {phi_b: 0.07910971020567777, phi_k_st: 0.014653245555152841, phi_a_st: 0.1459613431869486, phi_a_sw: 0.13895882967284712, dphi_t_st: 0.06605811996657532, dphi_il: 0.10068813384648027, dphi_k_st: -0.11311827929296811, dphi_a_st: 0.02104918975175062, dphi_a_sw: 0.031829491486447634, bias: -0.40426705231778537}
      swing_ankle: {phi_a_sw: 0.07983178387488163, dphi_a_sw: 0.1830505789689477, bias: 0.0025712377413387383}
      hip_adduction: {phi_a_st: 0.09135429586039673, dphi_a_st: 0.03624056040645668, phi_roll: 0.07208828807147212, phi_yaw: -0.07718595093249724, phi_add: 0.14952771972242043, dphi_roll: 0.391196632386976, dphi_yaw: 0.0786061374733231, dphi_add: -0.019178300308740813, bias: 0.16369525703608595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935809805595061, inter_leg: 1.057006071878583, stance_knee: 0.9880095125991281, swing_knee: 1.0580011596995698, stance_ankle: 0.9683434942588252, swing_ankle: 0.9555828273886976, hip_adduction: 0.9967724569672411}
    pd_gains:
      upper_body: {kp: 36.76365620606586, kd: 1.0855783462497872}
      inter_leg: {kp: 28.18134115448763, kd: 0.26772838671560467}
      stance_knee: {kp: 39.61125441599662, kd: 1.082570808174041}
      swing_knee: {kp: 2.6240693739518433, kd: 0.05466969078524407}
      stance_ankle: {kp: 34.29827798218972, kd: 0.4306836471441291}
      swing_ankle: {kp: 6.713257201869206, kd: 0.40967940179394446}
      hip_adduction: {kp: 15.655703066246142, kd: 1.1138210061075393}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09856349933103248, phi_a_st: 0.04900856229963012, dphi_b: -0.19955426635564316, dphi_k_st: 0.15812983724197838, dphi_k_sw: 0.06987840879805621, dphi_a_st: -0.004383095379125604, bias: -0.25017015461471415}
      inter_leg: {phi_t_st: 0.2173887839156347, phi_il: -0.08692140427304083, phi_k_st: 0.058327881354485814, phi_k_sw: -0.14575766704815699, phi_a_st: 0.1522491629933943, dphi_il: -0.423899602828044, bias: 0.77934496576299}
      stance_knee: {phi_k_st: -0.040950681327355014, dphi_k_st: -0.054057757261360105, bias: 0.05371707782733607}
      swing_knee: {phi_k_sw: 0.12231462266436226, dphi_k_sw: 0.031828417976231815, bias: -0.1738127474200118}
      stance_ankle: {phi_b: 0.10671004083984288, phi_k_st: -0.004445878618087594, phi_a_st: 0.15311916791352959, phi_a_sw: 0.12968697716319957, dphi_t_st: 0.06138278878658779, dphi_il: 0.08769164898024331, dphi_k_st: -0.07565258638192199, dphi_a_st: 0.036823535809864534, dphi_a_sw: 0.016937291433105846, bias: -0.40579362598118734}
      swing_ankle: {phi_a_sw: 0.07698143714774647, dphi_a_sw: 0.1932054231319689, bias: 0.017491246817524665}
      hip_adduction: {phi_a_st: 0.05083578525944015, dphi_a_st: 0.04442544082390428, phi_roll: 0.04342518358634355, phi_yaw: -0.085520865891301, phi_add: 0.14966908211728153, dphi_roll: 0.3652911819961667, dphi_yaw: 0.07599736079464754, dphi_add: 0.004469073219557803, bias: 0.159296043973031}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9470654548360634, inter_leg: 1.071454300480279, stance_knee: 1.0400818314214857, swing_knee: 1.0658947575767672, stance_ankle: 0.961332105651078, swing_ankle: 0.920831325902763, hip_adduction: 1.0285509790745786}
    pd_gains:
      upper_body: {kp: 36.74983196186897, kd: 1.1191331791466554}
      inter_leg: {kp: 28.16203582974603, kd: 0.2467541971298927}
      stance_knee: {kp: 39.60240281871404, kd: 1.0664013145337223}
      swing_knee: {kp: 2.5432624114081483, kd: 0.03231856945389074}
      stance_ankle: {kp: 34.32361989590258, kd: 0.4412010347101699}
      swing_ankle: {kp: 6.6121382181252, kd: 0.408758137018003}
      hip_adduction: {kp: 15.586052428332405, kd: 1.1340066370008866}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14381698655007996, phi_a_st: 0.054501486503521844, dphi_b: -0.16876566700275109, dphi_k_st: 0.17869250125852212, dphi_k_sw: 0.07635729667728235, dphi_a_st: 0.023861125253566328, bias: -0.2497085233328818}
      inter_leg: {phi_t_st: 0.1970085658641656, phi_il: -0.0799235469494507, phi_k_st: 0.03583215810313338, phi_k_sw: -0.12435300432550409, phi_a_st: 0.14288248200977882, dphi_il: -0.4124556260453418, bias: 0.8182242687540492}
      stance_knee: {phi_k_st: -0.048700528918955245, dphi_k_st: 0.015350206811470129, bias: 0.07518668999243704}
      swing_knee: {phi_k_sw: 0.16950176003848713, dphi_k_sw: 0.027333540135646824, bias: -0.19417153707297216}
      stance_ankle: {phi_b: 0.10476737221960311, phi_k_st: 0.009953262950906644, phi_a_st: 0.17939959897226224, phi_a_sw: 0.16985742600723364, dphi_t_st: 0.05180018470316554, dphi_il: 0.08177274995903482, dphi_k_st: -0.09080793257152338, dphi_a_st: 0.02569758506547029, dphi_a_sw: 0.023591534212281478, bias: -0.40175380956668394}
      swing_ankle: {phi_a_sw: 0.023697004394800943, dphi_a_sw: 0.19371794854179375, bias: 0.02579143097819321}
      hip_adduction: {phi_a_st: 0.10058357743994874, dphi_a_st: 0.04827888668640227, phi_roll: 0.06256650096389281, phi_yaw: -0.06480982848902528, phi_add: 0.1761874758231628, dphi_roll: 0.38449735981646843, dphi_yaw: 0.08880086188573874, dphi_add: -0.01776525047504035, bias: 0.17009355565038012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482239391325401, inter_leg: 1.040485155113596, stance_knee: 1.0195494821281472, swing_knee: 1.0483521907596973, stance_ankle: 0.972565438085529, swing_ankle: 0.9127688918916613, hip_adduction: 1.0573380656926852}
    pd_gains:
      upper_body: {kp: 36.75295908661215, kd: 1.119902460091192}
      inter_leg: {kp: 28.15848440236435, kd: 0.2517817947679898}
      stance_knee: {kp: 39.59839840237319, kd: 1.0941469618686823}
      swing_knee: {kp: 2.620670278709419, kd: 0.03511603987461256}
      stance_ankle: {kp: 34.32788140616685, kd: 0.40506828626224023}
      swing_ankle: {kp: 6.613602470280811, kd: 0.38925345024312225}
      hip_adduction: {kp: 15.582119885006534, kd: 1.1134312355897393}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14085197912533617, phi_a_st: 0.061552107801086, dphi_b: -0.16592099957884196, dphi_k_st: 0.17559942778119722, dphi_k_sw: 0.0809896637646141, dphi_a_st: 0.027049883198111475, bias: -0.24379643959292008}
      inter_leg: {phi_t_st: 0.18014655719436912, phi_il: -0.08433707127503744, phi_k_st: 0.04645998696991348, phi_k_sw: -0.1325834065761998, phi_a_st: 0.15061290879281547, dphi_il: -0.4302993067064383, bias: 0.8022174009811599}
      stance_knee: {phi_k_st: -0.03867375359868691, dphi_k_st: -0.022458155066932578, bias: 0.055292118474380675}
      swing_knee: {phi_k_sw: 0.1385411878699577, dphi_k_sw: 0.037144506557752366, bias: -0.17249446215102282}
      stance_ankle: {phi_b: 0.11652120477019481, phi_k_st: 0.007298624994021192, phi_a_st: 0.16952849649576046, phi_a_sw: 0.1423817377765921, dphi_t_st: 0.052723521789898586, dphi_il: 0.10259555985338076, dphi_k_st: -0.08896455289047672, dphi_a_st: 0.02987390813539401, dphi_a_sw: 0.026881122581683164, bias: -0.4079221619364432}
      swing_ankle: {phi_a_sw: 0.04256546878286128, dphi_a_sw: 0.1769246961206278, bias: 0.03396240760541937}
      hip_adduction: {phi_a_st: 0.07120504225346132, dphi_a_st: 0.026042923197495405, phi_roll: 0.06534149889540793, phi_yaw: -0.0879774936140908, phi_add: 0.17383468574159816, dphi_roll: 0.3536404812056373, dphi_yaw: 0.0800221598104064, dphi_add: -0.015291483730529598, bias: 0.15845758263011406}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935755759166713, inter_leg: 1.075679433030755, stance_knee: 1.007731609911165, swing_knee: 1.05290902515623, stance_ankle: 0.9758284048406867, swing_ankle: 0.9122127463970213, hip_adduction: 1.0467634899663432}
    pd_gains:
      upper_body: {kp: 36.729145496072604, kd: 1.08424747460728}
      inter_leg: {kp: 28.106629871812345, kd: 0.24685002891020677}
      stance_knee: {kp: 39.66154782546447, kd: 1.0823036306566418}
      swing_knee: {kp: 2.558727498597014, kd: 0.05226614136998371}
      stance_ankle: {kp: 34.284145862386644, kd: 0.42608511000017235}
      swing_ankle: {kp: 6.649140598424306, kd: 0.37430291232251517}
      hip_adduction: {kp: 15.615313857802999, kd: 1.1648355091832372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11804281019787041, phi_a_st: 0.06779817488299608, dphi_b: -0.16346626118427718, dphi_k_st: 0.15424511216870448, dphi_k_sw: 0.08842877552791042, dphi_a_st: 0.03867427190018168, bias: -0.25713024534500717}
      inter_leg: {phi_t_st: 0.21003930669400267, phi_il: -0.06995044334114199, phi_k_st: 0.06333906843863793, phi_k_sw: -0.1296969030630708, phi_a_st: 0.1133583570748586, dphi_il: -0.4031048648161961, bias: 0.8142441004543617}
      stance_knee: {phi_k_st: -0.047916308842495856, dphi_k_st: -0.006651513348103221, bias: 0.029200109138998887}
      swing_knee: {phi_k_sw: 0.1721016322275498, dphi_k_sw: 0.012135933958512144, bias: -0.22043587830006073}
      stance_ankle: {phi_b: 0.0875037919745219, phi_k_st: 0.019908825994940645, phi_a_st: 0.17032890479233911, phi_a_sw: 0.15328941074919722, dphi_t_st: 0.045387515440015846, dphi_il: 0.08646214491283818, dphi_k_st: -0.09906771564677753, dphi_a_st: 0.02986049385111319, dphi_a_sw: 0.043055869742516496, bias: -0.4101858655537718}
      swing_ankle: {phi_a_sw: 0.07129135289680515, dphi_a_sw: 0.1715476357770088, bias: 0.019390589722861087}
      hip_adduction: {phi_a_st: 0.06717346640291309, dphi_a_st: 0.06464109627900712, phi_roll: 0.047320486580880214, phi_yaw: -0.08105549090505233, phi_add: 0.15970757825194665, dphi_roll: 0.3672824021536268, dphi_yaw: 0.06556441629644363, dphi_add: 0.0021035921856253563, bias: 0.17831828738581404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428566959578881, inter_leg: 1.0652738130573245, stance_knee: 1.0109433883129437, swing_knee: 1.0570949392950029, stance_ankle: 0.9832464519013203, swing_ankle: 0.8766858831233915, hip_adduction: 1.050786791990143}
    pd_gains:
      upper_body: {kp: 36.774854232653645, kd: 1.0775238418882618}
      inter_leg: {kp: 28.143990459475393, kd: 0.25861160541629863}
      stance_knee: {kp: 39.62796988930063, kd: 1.1069645746479626}
      swing_knee: {kp: 2.620669127585498, kd: 0.05828815327109331}
      stance_ankle: {kp: 34.29887744917347, kd: 0.4162647112522501}
      swing_ankle: {kp: 6.63142917164589, kd: 0.3993422004856189}
      hip_adduction: {kp: 15.602904541074373, kd: 1.1491878525220363}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10731825675526979, phi_a_st: 0.0652731348572551, dphi_b: -0.14863813091376119, dphi_k_st: 0.16556788912807255, dphi_k_sw: 0.08946868377282714, dphi_a_st: 0.026049111019142097, bias: -0.2802960479479265}
      inter_leg: {phi_t_st: 0.1831838552849466, phi_il: -0.0900828833620506, phi_k_st: 0.05950479106144943, phi_k_sw: -0.11951673452610367, phi_a_st: 0.12495643973702968, dphi_il: -0.4199712535766492, bias: 0.8140187777441238}
      stance_knee: {phi_k_st: -0.04676736441096428, dphi_k_st: -0.009394887478834903, bias: 0.05287226433849115}
      swing_knee: {phi_k_sw: 0.13033054671456584, dphi_k_sw: 0.033350735926505726, bias: -0.24263716772272065}
      stance_ankle: {phi_b: 0.0888579259259669, phi_k_st: 0.015421004019024902, phi_a_st: 0.16367976920985627, phi_a_sw: 0.14527712237762935, dphi_t_st: 0.0517176875791346, dphi_il: 0.10210877703306094, dphi_k_st: -0.06132921039255016, dphi_a_st: 0.024279645542418536, dphi_a_sw: 0.04073576333301543, bias: -0.40663130363090766}
      swing_ankle: {phi_a_sw: 0.04195768256971612, dphi_a_sw: 0.15755512202712033, bias: 0.012283835870773788}
      hip_adduction: {phi_a_st: 0.03662386960342955, dphi_a_st: 0.05385790536102331, phi_roll: 0.057722733780857044, phi_yaw: -0.0838436738366438, phi_add: 0.18181854571519793, dphi_roll: 0.3634328768179262, dphi_yaw: 0.12804638216179556, dphi_add: -0.001956528924932102, bias: 0.16007442370262018}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9544870718622214, inter_leg: 1.0435812927610357, stance_knee: 1.0098230956770087, swing_knee: 1.037495650560173, stance_ankle: 0.9665420675018167, swing_ankle: 0.9355183569799983, hip_adduction: 1.0548038760834832}
    pd_gains:
      upper_body: {kp: 36.73211126156582, kd: 1.074119596828111}
      inter_leg: {kp: 28.156908077873084, kd: 0.23848460653782064}
      stance_knee: {kp: 39.61696571090356, kd: 1.0902238847407721}
      swing_knee: {kp: 2.624185178565983, kd: 0.035189338950603596}
      stance_ankle: {kp: 34.32647348986236, kd: 0.4409155725843477}
      swing_ankle: {kp: 6.6145276678769624, kd: 0.40765184809565663}
      hip_adduction: {kp: 15.668300451174927, kd: 1.1140934228207269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11086834155009473, phi_a_st: 0.07231576460295332, dphi_b: -0.16784310962672921, dphi_k_st: 0.18494444982762046, dphi_k_sw: 0.08605378885921307, dphi_a_st: 0.025578342569558266, bias: -0.2716785281976675}
      inter_leg: {phi_t_st: 0.1901004180437254, phi_il: -0.10568054845135769, phi_k_st: 0.0391796402407524, phi_k_sw: -0.13156198498884464, phi_a_st: 0.1616720667029333, dphi_il: -0.42895218560906384, bias: 0.7894289943303626}
      stance_knee: {phi_k_st: -0.04842036248191877, dphi_k_st: -0.001712875960329709, bias: 0.05244209082768718}
      swing_knee: {phi_k_sw: 0.13799943802977083, dphi_k_sw: -0.026618528642503646, bias: -0.19001570755606664}
      stance_ankle: {phi_b: 0.09108636510397032, phi_k_st: -0.01139813096596573, phi_a_st: 0.14826244400345004, phi_a_sw: 0.14005258594040684, dphi_t_st: 0.07276297681257357, dphi_il: 0.10171411586821708, dphi_k_st: -0.08223815950476243, dphi_a_st: 0.015232766758406706, dphi_a_sw: 0.0135802972457364, bias: -0.38253061436373714}
      swing_ankle: {phi_a_sw: 0.0781110773568526, dphi_a_sw: 0.1744371731752856, bias: 0.006581725389951627}
      hip_adduction: {phi_a_st: 0.06931187756763278, dphi_a_st: 0.03478798705681744, phi_roll: 0.055555149422661536, phi_yaw: -0.08665423083354346, phi_add: 0.16713160009201322, dphi_roll: 0.39136881267315315, dphi_yaw: 0.11938705018885933, dphi_add: -0.013238647463013477, bias: 0.1578488266052267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9387075905662454, inter_leg: 1.0371884187862492, stance_knee: 0.983269231218323, swing_knee: 1.0726022282937784, stance_ankle: 0.9863239136183843, swing_ankle: 0.9462673882860793, hip_adduction: 0.9959489598048658}
    pd_gains:
      upper_body: {kp: 36.7609627881564, kd: 1.0878872421053758}
      inter_leg: {kp: 28.17562176959746, kd: 0.24674253220770637}
      stance_knee: {kp: 39.618372775492894, kd: 1.119137477319156}
      swing_knee: {kp: 2.623828461818658, kd: 0.05751819273188602}
      stance_ankle: {kp: 34.30418433041818, kd: 0.4305039297672408}
      swing_ankle: {kp: 6.651362269787681, kd: 0.42309760451537676}
      hip_adduction: {kp: 15.645737992735912, kd: 1.1027674127202298}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1053257383039662, phi_a_st: 0.026889657670296618, dphi_b: -0.1786714147687352, dphi_k_st: 0.14709344671828833, dphi_k_sw: 0.06581067596639131, dphi_a_st: 0.0034566415784180694, bias: -0.26159438145763336}
      inter_leg: {phi_t_st: 0.22595545185622684, phi_il: -0.0778981438702069, phi_k_st: 0.05559453591381508, phi_k_sw: -0.13054063584220327, phi_a_st: 0.16189741746744898, dphi_il: -0.44264978363931806, bias: 0.7971144885412427}
      stance_knee: {phi_k_st: -0.05613259287261742, dphi_k_st: -0.029426326928571202, bias: 0.04648920054590088}
      swing_knee: {phi_k_sw: 0.12625235893041103, dphi_k_sw: 0.049162484843533895, bias: -0.22251155994125638}
      stance_ankle: {phi_b: 0.09614892561177472, phi_k_st: 0.01766761843925808, phi_a_st: 0.17005139430962007, phi_a_sw: 0.1504395655613749, dphi_t_st: 0.05266098866643094, dphi_il: 0.08192743997575529, dphi_k_st: -0.0859453154952916, dphi_a_st: 0.03244672078287099, dphi_a_sw: 0.022968824961447105, bias: -0.41717477913269907}
      swing_ankle: {phi_a_sw: 0.07158808523747734, dphi_a_sw: 0.16788656931191745, bias: 0.014979066543592236}
      hip_adduction: {phi_a_st: 0.060221213109075855, dphi_a_st: 0.01335233584163597, phi_roll: 0.04596790228091766, phi_yaw: -0.07507840493963173, phi_add: 0.13997050892643131, dphi_roll: 0.4037621176183539, dphi_yaw: 0.06476573874037703, dphi_add: -0.018287223924405023, bias: 0.17003427969101753}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9478872564159946, inter_leg: 1.031769864323523, stance_knee: 1.0338141406791908, swing_knee: 1.0320822051105571, stance_ankle: 0.9929384764171315, swing_ankle: 0.9178234477015883, hip_adduction: 1.0345794322181892}
    pd_gains:
      upper_body: {kp: 36.74160836062987, kd: 1.0867897120015155}
      inter_leg: {kp: 28.14010596970506, kd: 0.22200779444331767}
      stance_knee: {kp: 39.645056447117256, kd: 1.0818826646658408}
      swing_knee: {kp: 2.6126677984115836, kd: 0.06345858051597277}
      stance_ankle: {kp: 34.326629787999764, kd: 0.4260959204605672}
      swing_ankle: {kp: 6.604944025461941, kd: 0.4007063389406712}
      hip_adduction: {kp: 15.62477565588062, kd: 1.1167856624970485}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1227316708575097, phi_a_st: 0.07113769537773829, dphi_b: -0.16446043333724786, dphi_k_st: 0.19347524521711018, dphi_k_sw: 0.07955550804035923, dphi_a_st: -0.005012541050849887, bias: -0.2852936867118675}
      inter_leg: {phi_t_st: 0.19299688026270506, phi_il: -0.06522309929491187, phi_k_st: 0.04651398308258821, phi_k_sw: -0.12783633336904457, phi_a_st: 0.1081297614303068, dphi_il: -0.42893820785788456, bias: 0.7934893464044515}
      stance_knee: {phi_k_st: -0.0475478193612562, dphi_k_st: -0.015420559323725247, bias: 0.0515654666684393}
      swing_knee: {phi_k_sw: 0.130971891351093, dphi_k_sw: 0.035505561277125196, bias: -0.23570725942878148}
      stance_ankle: {phi_b: 0.0720896973866707, phi_k_st: 0.020793391416999693, phi_a_st: 0.1461152340652139, phi_a_sw: 0.15747483587561176, dphi_t_st: 0.05832396774517196, dphi_il: 0.09093068111645927, dphi_k_st: -0.08827714246257529, dphi_a_st: 0.026921431004222663, dphi_a_sw: 0.0532663502469361, bias: -0.3955250633061035}
      swing_ankle: {phi_a_sw: 0.039797876580434606, dphi_a_sw: 0.16533320378813002, bias: 0.02739298650997865}
      hip_adduction: {phi_a_st: 0.04270929124371047, dphi_a_st: 0.022014786779682445, phi_roll: 0.059337977227941485, phi_yaw: -0.09259770758069855, phi_add: 0.17057178234919704, dphi_roll: 0.3487191012384845, dphi_yaw: 0.08460230872294919, dphi_add: -0.014389171953698269, bias: 0.16769366401364458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330529787139991, inter_leg: 1.041735894835421, stance_knee: 0.9841602603639292, swing_knee: 1.0873092706572176, stance_ankle: 1.000463929176623, swing_ankle: 0.9498938875660182, hip_adduction: 1.021460444109575}
    pd_gains:
      upper_body: {kp: 36.7635005637509, kd: 1.091725202976217}
      inter_leg: {kp: 28.167689178066972, kd: 0.25306513641503536}
      stance_knee: {kp: 39.61796152080942, kd: 1.121204955962571}
      swing_knee: {kp: 2.6255885183535983, kd: 0.053521635466339486}
      stance_ankle: {kp: 34.299604879988145, kd: 0.42586057396743193}
      swing_ankle: {kp: 6.658593076970931, kd: 0.41679815837164075}
      hip_adduction: {kp: 15.642998635623258, kd: 1.1075885845918478}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10810019331213941, phi_a_st: 0.02302555770724067, dphi_b: -0.17873381972801688, dphi_k_st: 0.14223631962576364, dphi_k_sw: 0.06555693847782039, dphi_a_st: -0.0038305669048850485, bias: -0.25987516305278274}
      inter_leg: {phi_t_st: 0.22562231847857483, phi_il: -0.07786174576936923, phi_k_st: 0.054290834437851716, phi_k_sw: -0.1304006604402095, phi_a_st: 0.16695692560636266, dphi_il: -0.43452370232672066, bias: 0.7900130710171409}
      stance_knee: {phi_k_st: -0.05004233244480608, dphi_k_st: -0.037396352246913865, bias: 0.05878346676619147}
      swing_knee: {phi_k_sw: 0.13465723507232136, dphi_k_sw: 0.04813039570471136, bias: -0.22043430366490466}
      stance_ankle: {phi_b: 0.10576829796678792, phi_k_st: 0.010735991555247697, phi_a_st: 0.17088629288322532, phi_a_sw: 0.14830952722916704, dphi_t_st: 0.04588940615140413, dphi_il: 0.08243287151645576, dphi_k_st: -0.08154394792237234, dphi_a_st: 0.033687759571906624, dphi_a_sw: 0.03800497863518776, bias: -0.4186037664272833}
      swing_ankle: {phi_a_sw: 0.06644278012956815, dphi_a_sw: 0.18377654024349582, bias: 0.016532931196105466}
      hip_adduction: {phi_a_st: 0.07044844131590786, dphi_a_st: 0.018419317280178572, phi_roll: 0.03289827622404099, phi_yaw: -0.07179571210334292, phi_add: 0.13567230884061304, dphi_roll: 0.4016048497379377, dphi_yaw: 0.06662458081285075, dphi_add: -0.024046684791359216, bias: 0.16169472317435152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9520676370774817, inter_leg: 1.0754167950721523, stance_knee: 0.9951765017406666, swing_knee: 1.0530721777152523, stance_ankle: 0.9832062577439282, swing_ankle: 0.9128438637297361, hip_adduction: 1.0362327999990442}
    pd_gains:
      upper_body: {kp: 36.74329921268126, kd: 1.084007062469292}
      inter_leg: {kp: 28.10959998278777, kd: 0.23820087808512516}
      stance_knee: {kp: 39.6591460662922, kd: 1.0846412718311436}
      swing_knee: {kp: 2.5656003553036175, kd: 0.053520811424661904}
      stance_ankle: {kp: 34.27819884863661, kd: 0.42538413516175266}
      swing_ankle: {kp: 6.645561915463744, kd: 0.38279185919514513}
      hip_adduction: {kp: 15.591335300024769, kd: 1.1541333719439937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13937753853536006, phi_a_st: 0.08125492200650807, dphi_b: -0.15877693666861115, dphi_k_st: 0.15908154407081074, dphi_k_sw: 0.05326139881499088, dphi_a_st: 0.04621794138311013, bias: -0.25914670598618067}
      inter_leg: {phi_t_st: 0.20338933825745648, phi_il: -0.0775351489090422, phi_k_st: 0.05526675077104924, phi_k_sw: -0.1349325210697015, phi_a_st: 0.15611295587170332, dphi_il: -0.4091839675427683, bias: 0.8122278178719077}
      stance_knee: {phi_k_st: -0.02807877979676931, dphi_k_st: -0.01614546838909594, bias: 0.029651281318517558}
      swing_knee: {phi_k_sw: 0.159534436249201, dphi_k_sw: -0.003997556314474605, bias: -0.20965442074724747}
      stance_ankle: {phi_b: 0.08478161285175646, phi_k_st: 0.010902768520241643, phi_a_st: 0.16674836894250453, phi_a_sw: 0.1555473352612187, dphi_t_st: 0.0659833292239376, dphi_il: 0.08232766118583149, dphi_k_st: -0.09926900894040833, dphi_a_st: 0.037556570838847905, dphi_a_sw: 0.04100595734197851, bias: -0.40926492182677165}
      swing_ankle: {phi_a_sw: 0.07115559018898293, dphi_a_sw: 0.17980310110167566, bias: 0.030210061988205455}
      hip_adduction: {phi_a_st: 0.06541207273738837, dphi_a_st: 0.06553285038708953, phi_roll: 0.06014608579840061, phi_yaw: -0.07993063891382143, phi_add: 0.15312306093154243, dphi_roll: 0.37773803353324054, dphi_yaw: 0.09299723934452248, dphi_add: 0.01429897697410118, bias: 0.17855838827977336}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627082977482494, inter_leg: 1.0609056292666519, stance_knee: 1.0275948369079564, swing_knee: 1.0643029848065917, stance_ankle: 0.9870467589843076, swing_ankle: 0.9243199747475511, hip_adduction: 1.026759441968539}
    pd_gains:
      upper_body: {kp: 36.76499572567229, kd: 1.0980099938882455}
      inter_leg: {kp: 28.118666784429553, kd: 0.25289898845230696}
      stance_knee: {kp: 39.60992265969285, kd: 1.0706326060275462}
      swing_knee: {kp: 2.5570479527699224, kd: 0.04585457495827229}
      stance_ankle: {kp: 34.31383570798892, kd: 0.434236735829745}
      swing_ankle: {kp: 6.625076804673352, kd: 0.38795257491390234}
      hip_adduction: {kp: 15.618109717161536, kd: 1.1515313609179505}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11936137759476138, phi_a_st: 0.05949783715257236, dphi_b: -0.16822792758882765, dphi_k_st: 0.13826292105360585, dphi_k_sw: 0.08669016985288312, dphi_a_st: 0.04798213624403794, bias: -0.2735692184290681}
      inter_leg: {phi_t_st: 0.18486335616906838, phi_il: -0.07185710958989784, phi_k_st: 0.03796085452906914, phi_k_sw: -0.12336523576553318, phi_a_st: 0.14690944122028887, dphi_il: -0.4366146389193018, bias: 0.7977484351128811}
      stance_knee: {phi_k_st: -0.04391693704970586, dphi_k_st: 0.015917170085658867, bias: 0.03367990458094817}
      swing_knee: {phi_k_sw: 0.15114610566100592, dphi_k_sw: 0.032677332783357486, bias: -0.1953269027967259}
      stance_ankle: {phi_b: 0.0937771527691184, phi_k_st: -0.0094404465331807, phi_a_st: 0.14603661016853334, phi_a_sw: 0.13560791619194232, dphi_t_st: 0.06399475319330611, dphi_il: 0.09975002880374131, dphi_k_st: -0.09944165604971542, dphi_a_st: 0.026876997837637633, dphi_a_sw: 0.02230712506168151, bias: -0.39508159998885983}
      swing_ankle: {phi_a_sw: 0.07413894983277246, dphi_a_sw: 0.13534399818629783, bias: 0.0062254635789915245}
      hip_adduction: {phi_a_st: 0.1008469868593063, dphi_a_st: 0.08166776548223707, phi_roll: 0.04734870372201896, phi_yaw: -0.06254402069823023, phi_add: 0.17927873097910813, dphi_roll: 0.4000071955423374, dphi_yaw: 0.0594718204889086, dphi_add: -0.0264049717437424, bias: 0.17313143012354967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9419179467383141, inter_leg: 1.0566112275593418, stance_knee: 0.9784684766473735, swing_knee: 1.0808274971191425, stance_ankle: 0.9726735158144967, swing_ankle: 0.9347113852724591, hip_adduction: 1.0349663683336137}
    pd_gains:
      upper_body: {kp: 36.73603188071336, kd: 1.0711181698322183}
      inter_leg: {kp: 28.081435738181668, kd: 0.2425043841580105}
      stance_knee: {kp: 39.65594423425512, kd: 1.1309115889339356}
      swing_knee: {kp: 2.627919925711001, kd: 0.04690605657428799}
      stance_ankle: {kp: 34.292475237283774, kd: 0.4216306515440588}
      swing_ankle: {kp: 6.643971482338787, kd: 0.361496286698905}
      hip_adduction: {kp: 15.60719508540015, kd: 1.0996504573461572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13398235612277523, phi_a_st: 0.06434160300170523, dphi_b: -0.20240127237404937, dphi_k_st: 0.1303041190147593, dphi_k_sw: 0.08256475980628154, dphi_a_st: 0.03871099128370071, bias: -0.24840292408561132}
      inter_leg: {phi_t_st: 0.18637335919153025, phi_il: -0.060519628035369935, phi_k_st: 0.051486963224200495, phi_k_sw: -0.1388560756466842, phi_a_st: 0.15572285453488616, dphi_il: -0.37957588298341116, bias: 0.7890782822327289}
      stance_knee: {phi_k_st: -0.028459394397856025, dphi_k_st: -0.014596601039091151, bias: 0.04353188748948866}
      swing_knee: {phi_k_sw: 0.14928737852777468, dphi_k_sw: 0.027759059295796897, bias: -0.1719659751395377}
      stance_ankle: {phi_b: 0.07796338398720958, phi_k_st: 0.007680938090692393, phi_a_st: 0.1623527458635936, phi_a_sw: 0.17069327071008625, dphi_t_st: 0.08235509152547385, dphi_il: 0.08044707080287916, dphi_k_st: -0.09911724858118424, dphi_a_st: 0.04562844369845081, dphi_a_sw: 0.016430579541153185, bias: -0.4091501176859226}
      swing_ankle: {phi_a_sw: 0.048215672383717684, dphi_a_sw: 0.16677009296341821, bias: 0.039764359711086265}
      hip_adduction: {phi_a_st: 0.051370411137479616, dphi_a_st: 0.024092065672072473, phi_roll: 0.028908711630950937, phi_yaw: -0.07361810404875055, phi_add: 0.1502452762116268, dphi_roll: 0.3771936389065606, dphi_yaw: 0.1080085488241048, dphi_add: -0.010993336926342688, bias: 0.1650680057204468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9381376905681877, inter_leg: 1.0564074289826388, stance_knee: 0.9786151423317669, swing_knee: 1.0607344253606317, stance_ankle: 0.9669223821108823, swing_ankle: 0.9644041818106698, hip_adduction: 1.0034123645464534}
    pd_gains:
      upper_body: {kp: 36.767010078485484, kd: 1.080097952290567}
      inter_leg: {kp: 28.184650178184, kd: 0.2653359282010969}
      stance_knee: {kp: 39.60285616417316, kd: 1.078149214706393}
      swing_knee: {kp: 2.6068159492358682, kd: 0.05879665337892395}
      stance_ankle: {kp: 34.294576505732024, kd: 0.42247734135209186}
      swing_ankle: {kp: 6.704979641803547, kd: 0.4075374346683581}
      hip_adduction: {kp: 15.646946611814036, kd: 1.1242657226143657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1003684599271652, phi_a_st: 0.06402968149123947, dphi_b: -0.20992522317853488, dphi_k_st: 0.15293139026237446, dphi_k_sw: 0.06792088237569077, dphi_a_st: -0.003244959236345195, bias: -0.24164016214331846}
      inter_leg: {phi_t_st: 0.20483573368471628, phi_il: -0.084628909265811, phi_k_st: 0.05729396898961817, phi_k_sw: -0.1404446892457076, phi_a_st: 0.15540712312768198, dphi_il: -0.4327531119963113, bias: 0.7830535592527835}
      stance_knee: {phi_k_st: -0.0373243655926719, dphi_k_st: -0.047661762426715805, bias: 0.04514821168093908}
      swing_knee: {phi_k_sw: 0.11734041382391644, dphi_k_sw: 0.033230819345292636, bias: -0.1671501855126843}
      stance_ankle: {phi_b: 0.10678324122024249, phi_k_st: -0.003120303743661082, phi_a_st: 0.15782645835948875, phi_a_sw: 0.12291515151163954, dphi_t_st: 0.05691832410138598, dphi_il: 0.08679661572378296, dphi_k_st: -0.08235686744627418, dphi_a_st: 0.03238699787311859, dphi_a_sw: 0.030771914232899836, bias: -0.3984614808660237}
      swing_ankle: {phi_a_sw: 0.08306116297248389, dphi_a_sw: 0.18531639954295331, bias: 0.01710319681423437}
      hip_adduction: {phi_a_st: 0.058977052483307, dphi_a_st: 0.042800655140511276, phi_roll: 0.03881647381714846, phi_yaw: -0.08721575793543668, phi_add: 0.14701962122604353, dphi_roll: 0.35469241409353147, dphi_yaw: 0.07398444968123358, dphi_add: -0.00016552696072358666, bias: 0.16645860999640383}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9701682032050053, inter_leg: 1.0640750099925016, stance_knee: 0.9870240623363492, swing_knee: 1.0429508357097763, stance_ankle: 1.0032839878275284, swing_ankle: 0.9295965226357222, hip_adduction: 1.0517255053977541}
    pd_gains:
      upper_body: {kp: 36.72424208675586, kd: 1.0827118205255954}
      inter_leg: {kp: 28.144476049160748, kd: 0.2563842273134257}
      stance_knee: {kp: 39.649179620347006, kd: 1.1008185479322483}
      swing_knee: {kp: 2.620489362909007, kd: 0.0345053194705174}
      stance_ankle: {kp: 34.31148395502808, kd: 0.436652817978214}
      swing_ankle: {kp: 6.685725459897495, kd: 0.408629776153379}
      hip_adduction: {kp: 15.666622318796838, kd: 1.1087223494698948}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10311422871324964, phi_a_st: 0.06598630137188943, dphi_b: -0.18204276123417457, dphi_k_st: 0.16097619970836136, dphi_k_sw: 0.08205847763787444, dphi_a_st: 0.031059449625002202, bias: -0.27117496240325734}
      inter_leg: {phi_t_st: 0.2177524654732928, phi_il: -0.0774323564313593, phi_k_st: 0.052525208064769055, phi_k_sw: -0.1257140466012695, phi_a_st: 0.12731459523083918, dphi_il: -0.3954940897022026, bias: 0.7899488830251018}
      stance_knee: {phi_k_st: -0.04595181513693022, dphi_k_st: 0.0009626091947896906, bias: 0.036689267948967826}
      swing_knee: {phi_k_sw: 0.12580740439237506, dphi_k_sw: 0.02392027465704242, bias: -0.18541586852819025}
      stance_ankle: {phi_b: 0.09048150131142595, phi_k_st: -0.0003661473062006805, phi_a_st: 0.16282329944015625, phi_a_sw: 0.14883555835640905, dphi_t_st: 0.06692368403449918, dphi_il: 0.10802743853448123, dphi_k_st: -0.13218214134024575, dphi_a_st: 0.02377768395088671, dphi_a_sw: 0.029559250837991217, bias: -0.40925033135864924}
      swing_ankle: {phi_a_sw: 0.06448458319476845, dphi_a_sw: 0.15913989123040953, bias: 0.0103589496194831}
      hip_adduction: {phi_a_st: 0.01812602458801711, dphi_a_st: 0.05442770548525662, phi_roll: 0.04957497376077669, phi_yaw: -0.07706724224051206, phi_add: 0.16320519628960709, dphi_roll: 0.37403947205898685, dphi_yaw: 0.04444212718185446, dphi_add: 0.0223887954208151, bias: 0.16827740520724607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.0635690227147592, stance_ankle: 0.9960436625439599, swing_ankle: 0.9205749419213589, hip_adduction: 1.0573380656926852}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.119902460091192}
      inter_leg: {kp: 28.154607905790428, kd: 0.2517817947679898}
      stance_knee: {kp: 39.65552383284644, kd: 1.0798945958692374}
      swing_knee: {kp: 2.5779927888333956, kd: 0.03977320683116496}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40797545480386105}
      hip_adduction: {kp: 15.582119885006534, kd: 1.1143309652638373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.05012629201387896, dphi_b: -0.16592099957884196, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.0714279368370427, dphi_a_st: 0.027049883198111475, bias: -0.2535892026806845}
      inter_leg: {phi_t_st: 0.18014655719436912, phi_il: -0.1005507282205769, phi_k_st: 0.04645998696991348, phi_k_sw: -0.12381767146175982, phi_a_st: 0.13924486228323835, dphi_il: -0.4223115682802537, bias: 0.8056648656564515}
      stance_knee: {phi_k_st: -0.04886301250170251, dphi_k_st: -0.022458155066932578, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0040540628121034546, bias: -0.17249446215102282}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: 0.007951860299519933, phi_a_st: 0.16952849649576046, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.10518318788375057, dphi_a_st: 0.021174974790051454, dphi_a_sw: 0.0197481946013478, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02444120027115719, dphi_a_sw: 0.19975879238854272, bias: 0.03396240760541937}
      hip_adduction: {phi_a_st: 0.07120504225346132, dphi_a_st: 0.026042923197495405, phi_roll: 0.08958367652795737, phi_yaw: -0.06010856260190136, phi_add: 0.16334823019863942, dphi_roll: 0.3536404812056373, dphi_yaw: 0.06881259099668911, dphi_add: -0.04058448697087718, bias: 0.1703014974758182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413337301591, inter_leg: 1.0394466524873351, stance_knee: 1.020451000546573, swing_knee: 1.053802509323671, stance_ankle: 0.9806107539397032, swing_ankle: 0.9324530307669182, hip_adduction: 1.0573721164498484}
    pd_gains:
      upper_body: {kp: 36.7450550880089, kd: 1.0950033786825983}
      inter_leg: {kp: 28.166744635433606, kd: 0.22817270338682516}
      stance_knee: {kp: 39.63989139754953, kd: 1.0712442137838811}
      swing_knee: {kp: 2.5741032794205916, kd: 0.062251792501530644}
      stance_ankle: {kp: 34.322848412572775, kd: 0.4321012509206932}
      swing_ankle: {kp: 6.601876357351041, kd: 0.409833652157461}
      hip_adduction: {kp: 15.61924116777667, kd: 1.1166018023629976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12229716498417485, phi_a_st: 0.048175914088012375, dphi_b: -0.16243722254565457, dphi_k_st: 0.1955508256042152, dphi_k_sw: 0.06925740838951458, dphi_a_st: 0.03046292067608508, bias: -0.26374777914332276}
      inter_leg: {phi_t_st: 0.19739277967026958, phi_il: -0.0767899550056246, phi_k_st: 0.034719029292161134, phi_k_sw: -0.09899491245907241, phi_a_st: 0.13586584674867289, dphi_il: -0.4322755351917278, bias: 0.7809261382907446}
      stance_knee: {phi_k_st: -0.054379407006059796, dphi_k_st: -0.027069701441909733, bias: 0.04942373514092531}
      swing_knee: {phi_k_sw: 0.11477171277461395, dphi_k_sw: 0.0016312118181792045, bias: -0.17239791218261044}
      stance_ankle: {phi_b: 0.07240400159078254, phi_k_st: -0.005023405756542872, phi_a_st: 0.14430996053218303, phi_a_sw: 0.14580290520409828, dphi_t_st: 0.05226060550973712, dphi_il: 0.08408366025554878, dphi_k_st: -0.10968072344015525, dphi_a_st: 0.022563427066865472, dphi_a_sw: 0.04158231877972924, bias: -0.3903907608950015}
      swing_ankle: {phi_a_sw: 0.016933844294060425, dphi_a_sw: 0.17448962883190816, bias: 0.014716409886307635}
      hip_adduction: {phi_a_st: 0.0806263270147796, dphi_a_st: 0.016268819041689656, phi_roll: 0.07171704755648978, phi_yaw: -0.06089881473402496, phi_add: 0.17102446204093696, dphi_roll: 0.33867431239977774, dphi_yaw: 0.06344266547834009, dphi_add: -0.02889346465813672, bias: 0.1617229925288076}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9504241583174746, inter_leg: 1.0713491072664827, stance_knee: 0.9988149089550727, swing_knee: 1.052604778634068, stance_ankle: 0.9792702488390773, swing_ankle: 0.9321451911770402, hip_adduction: 1.0404791516595095}
    pd_gains:
      upper_body: {kp: 36.724269552544634, kd: 1.0818098660826863}
      inter_leg: {kp: 28.105477869700177, kd: 0.2714439434705362}
      stance_knee: {kp: 39.659233635002536, kd: 1.1141991470407198}
      swing_knee: {kp: 2.629705128925642, kd: 0.056495111291323126}
      stance_ankle: {kp: 34.32111130242682, kd: 0.42733847511841416}
      swing_ankle: {kp: 6.690103697094541, kd: 0.37676180435698203}
      hip_adduction: {kp: 15.588758164568464, kd: 1.1549427947877584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13577008348754188, phi_a_st: 0.07977247624835407, dphi_b: -0.1919183274332546, dphi_k_st: 0.15645706028829862, dphi_k_sw: 0.052443921606888745, dphi_a_st: 0.012585731296021115, bias: -0.25509290743428326}
      inter_leg: {phi_t_st: 0.22062040306717973, phi_il: -0.07618199742769495, phi_k_st: 0.06035037707489484, phi_k_sw: -0.1331210594035199, phi_a_st: 0.11925758874438565, dphi_il: -0.4011108842848915, bias: 0.8195938306015792}
      stance_knee: {phi_k_st: -0.032301128446701924, dphi_k_st: -0.009831668142695647, bias: 0.03292099924796243}
      swing_knee: {phi_k_sw: 0.12374588816531472, dphi_k_sw: -0.001832078736448214, bias: -0.21831938627409106}
      stance_ankle: {phi_b: 0.08705141121639552, phi_k_st: -0.0009819422238088573, phi_a_st: 0.16476231632100616, phi_a_sw: 0.15070301078527681, dphi_t_st: 0.062247075800822595, dphi_il: 0.07639484592258014, dphi_k_st: -0.13826403388251926, dphi_a_st: 0.03860621207819207, dphi_a_sw: 0.043514508584636076, bias: -0.4081736088424194}
      swing_ankle: {phi_a_sw: 0.07032275832079675, dphi_a_sw: 0.16373849919359199, bias: 0.03076611105846427}
      hip_adduction: {phi_a_st: 0.033991822559938475, dphi_a_st: 0.06287584436036225, phi_roll: 0.05465479110153708, phi_yaw: -0.08200804570620221, phi_add: 0.1570295781068285, dphi_roll: 0.3687592066141523, dphi_yaw: 0.05983991201752651, dphi_add: 0.02793558550005084, bias: 0.17846195821215946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9557182573100982, inter_leg: 1.0615096369960184, stance_knee: 0.9826965161064058, swing_knee: 1.0687609594445555, stance_ankle: 0.9744741640359157, swing_ankle: 0.9227335773477288, hip_adduction: 1.0487441726412916}
    pd_gains:
      upper_body: {kp: 36.73397477751141, kd: 1.0790910099817026}
      inter_leg: {kp: 28.181372480985306, kd: 0.2657395670610136}
      stance_knee: {kp: 39.60664115265482, kd: 1.0842556408911654}
      swing_knee: {kp: 2.6137138390398906, kd: 0.06538236926371138}
      stance_ankle: {kp: 34.30040723992486, kd: 0.4340055440858451}
      swing_ankle: {kp: 6.708422847035945, kd: 0.4068745363804548}
      hip_adduction: {kp: 15.649278887489993, kd: 1.1608896074281234}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10304319871594751, phi_a_st: 0.06210752785800408, dphi_b: -0.20078141683943404, dphi_k_st: 0.15797902313800627, dphi_k_sw: 0.07089625643712598, dphi_a_st: 0.02990555064454358, bias: -0.287725156426761}
      inter_leg: {phi_t_st: 0.20988785297513834, phi_il: -0.07584183667111115, phi_k_st: 0.057471758574907425, phi_k_sw: -0.13888865432604783, phi_a_st: 0.1538212686723049, dphi_il: -0.43241107577953525, bias: 0.7995624065527845}
      stance_knee: {phi_k_st: -0.03606055604978152, dphi_k_st: 0.005027577219738603, bias: 0.04636942771870951}
      swing_knee: {phi_k_sw: 0.13695414836150058, dphi_k_sw: 0.04092983466203103, bias: -0.17281840094063033}
      stance_ankle: {phi_b: 0.10340645401390337, phi_k_st: -0.007268193825349122, phi_a_st: 0.16024633047900247, phi_a_sw: 0.15332158973952978, dphi_t_st: 0.05665467944530331, dphi_il: 0.08908382284597324, dphi_k_st: -0.10230778189636036, dphi_a_st: 0.014951185085924284, dphi_a_sw: 0.020404775668782713, bias: -0.3982554847516339}
      swing_ankle: {phi_a_sw: 0.04410671262926424, dphi_a_sw: 0.15330068857586593, bias: 0.007624780438243758}
      hip_adduction: {phi_a_st: 0.050867753140555444, dphi_a_st: 0.05091646286687424, phi_roll: 0.050148407085361744, phi_yaw: -0.08678240074554497, phi_add: 0.17117312220796435, dphi_roll: 0.3624372874768384, dphi_yaw: 0.07113649191965271, dphi_add: -0.015829839713988096, bias: 0.1700451768807484}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9507553426327092, inter_leg: 1.0303199712158055, stance_knee: 1.0456070430003774, swing_knee: 1.0305891329125545, stance_ankle: 0.972084023234952, swing_ankle: 0.9183937572584534, hip_adduction: 1.0429436118548363}
    pd_gains:
      upper_body: {kp: 36.73803671213277, kd: 1.120603204483805}
      inter_leg: {kp: 28.154682363990855, kd: 0.22386261332985952}
      stance_knee: {kp: 39.64406307357738, kd: 1.0677642369923064}
      swing_knee: {kp: 2.6172578492479084, kd: 0.0652383688668931}
      stance_ankle: {kp: 34.32186478605464, kd: 0.44007523750650757}
      swing_ankle: {kp: 6.619999497571102, kd: 0.38733425911028596}
      hip_adduction: {kp: 15.612918378664961, kd: 1.1202826577312188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11878037307231548, phi_a_st: 0.0399829660979844, dphi_b: -0.16795412674732382, dphi_k_st: 0.17543858684008487, dphi_k_sw: 0.06763156541019791, dphi_a_st: 0.04189421774924207, bias: -0.27221073775156274}
      inter_leg: {phi_t_st: 0.19110307076593894, phi_il: -0.10958095268896248, phi_k_st: 0.048680216547087346, phi_k_sw: -0.12927921177489554, phi_a_st: 0.11100850888868448, dphi_il: -0.422320671248974, bias: 0.7916121040150745}
      stance_knee: {phi_k_st: -0.03252066273807665, dphi_k_st: -0.017765186323089828, bias: 0.046835708221568434}
      swing_knee: {phi_k_sw: 0.12091530954318117, dphi_k_sw: 0.024676924600008674, bias: -0.24030622854531572}
      stance_ankle: {phi_b: 0.06653351077878884, phi_k_st: 0.020023021383325353, phi_a_st: 0.14651681083222123, phi_a_sw: 0.14727693686139845, dphi_t_st: 0.05088821424855824, dphi_il: 0.0919989757932654, dphi_k_st: -0.08911783321493368, dphi_a_st: 0.028356197571067346, dphi_a_sw: 0.027455708894063006, bias: -0.39804868912141816}
      swing_ankle: {phi_a_sw: 0.03152099848390188, dphi_a_sw: 0.1810272883803953, bias: 0.003801708422212312}
      hip_adduction: {phi_a_st: 0.04174770448094912, dphi_a_st: 0.03893372319136864, phi_roll: 0.06245665414216151, phi_yaw: -0.09476233055851953, phi_add: 0.16386986436519976, dphi_roll: 0.3397861912600142, dphi_yaw: 0.08342710929693496, dphi_add: -0.005811503957427918, bias: 0.16861229123331345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9496071728539305, inter_leg: 1.0452403008816644, stance_knee: 1.0135475886194345, swing_knee: 1.0701678147626439, stance_ankle: 0.9554168536403144, swing_ankle: 0.9198116908571453, hip_adduction: 1.0373655446838688}
    pd_gains:
      upper_body: {kp: 36.75356899231805, kd: 1.1182147459237315}
      inter_leg: {kp: 28.15803646253241, kd: 0.2544605758652206}
      stance_knee: {kp: 39.605298691740984, kd: 1.0837567744106698}
      swing_knee: {kp: 2.550034921875652, kd: 0.044642729196651146}
      stance_ankle: {kp: 34.33105762849375, kd: 0.44247394747514474}
      swing_ankle: {kp: 6.608480682054055, kd: 0.4091016544706903}
      hip_adduction: {kp: 15.639626924688503, kd: 1.1349945520855387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14820558191035546, phi_a_st: 0.06212718358397763, dphi_b: -0.16068896762906393, dphi_k_st: 0.18259078369844495, dphi_k_sw: 0.06200419538646276, dphi_a_st: 0.02949975573456882, bias: -0.24476378176161473}
      inter_leg: {phi_t_st: 0.19666401620263133, phi_il: -0.07802275834391996, phi_k_st: 0.03537240076304178, phi_k_sw: -0.0953478361556328, phi_a_st: 0.13342597956943328, dphi_il: -0.43153465983859696, bias: 0.7843652613524266}
      stance_knee: {phi_k_st: -0.06032749490239636, dphi_k_st: -0.024227763328678282, bias: 0.04620474006742256}
      swing_knee: {phi_k_sw: 0.1303301902700112, dphi_k_sw: 0.033096024774238786, bias: -0.1907219587558819}
      stance_ankle: {phi_b: 0.09942785519914907, phi_k_st: -0.006056179330458921, phi_a_st: 0.17093331378357088, phi_a_sw: 0.17633284445114358, dphi_t_st: 0.046764348019619026, dphi_il: 0.0796133680115442, dphi_k_st: -0.10881156527113797, dphi_a_st: 0.012628071893552018, dphi_a_sw: 0.02389856873598163, bias: -0.41339608748499385}
      swing_ankle: {phi_a_sw: 0.01915379117617269, dphi_a_sw: 0.18772062853413068, bias: 0.035979989253132755}
      hip_adduction: {phi_a_st: 0.09894480010737036, dphi_a_st: 0.035098288418161816, phi_roll: 0.06913756699353918, phi_yaw: -0.05277211699065043, phi_add: 0.15920197419593082, dphi_roll: 0.3474361127181645, dphi_yaw: 0.08826751617467025, dphi_add: -0.03725720386183963, bias: 0.1800832621173347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299310302246871, inter_leg: 1.051433572992885, stance_knee: 0.9888332949534826, swing_knee: 1.08152393434736, stance_ankle: 0.9733293589771146, swing_ankle: 0.9222060941509426, hip_adduction: 1.0071435082138755}
    pd_gains:
      upper_body: {kp: 36.755460582792324, kd: 1.1162833074126999}
      inter_leg: {kp: 28.163799794146094, kd: 0.26867122496872786}
      stance_knee: {kp: 39.6172111369458, kd: 1.1184743561925454}
      swing_knee: {kp: 2.6245039559858276, kd: 0.06139568282626322}
      stance_ankle: {kp: 34.33282711174495, kd: 0.4142747720980309}
      swing_ankle: {kp: 6.650589880382126, kd: 0.40944134012382366}
      hip_adduction: {kp: 15.646053974928451, kd: 1.1277494276428432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11276061397798033, phi_a_st: 0.02911306487606761, dphi_b: -0.17701163710659998, dphi_k_st: 0.14055226436949922, dphi_k_sw: 0.06796370169893223, dphi_a_st: -0.005108836806211031, bias: -0.26160336551420815}
      inter_leg: {phi_t_st: 0.19946021288163085, phi_il: -0.10350559809496883, phi_k_st: 0.059165843873206905, phi_k_sw: -0.12507491711933164, phi_a_st: 0.1465718937289413, dphi_il: -0.4250391001259598, bias: 0.7965684747620206}
      stance_knee: {phi_k_st: -0.05067783640432838, dphi_k_st: -0.03202061164263553, bias: 0.05392790931067647}
      swing_knee: {phi_k_sw: 0.16637206958120057, dphi_k_sw: 0.05535673585605345, bias: -0.2258359432142522}
      stance_ankle: {phi_b: 0.09947321040634435, phi_k_st: 0.0070095143925246505, phi_a_st: 0.14964901043944642, phi_a_sw: 0.14601385885319842, dphi_t_st: 0.0526737657129182, dphi_il: 0.09371770809149416, dphi_k_st: -0.08869660100401293, dphi_a_st: 0.025524157760840084, dphi_a_sw: 0.036666154563504444, bias: -0.4190446798533262}
      swing_ankle: {phi_a_sw: 0.08104863002700192, dphi_a_sw: 0.17091721745202781, bias: 0.01742263720078221}
      hip_adduction: {phi_a_st: 0.05670676743787446, dphi_a_st: 0.01805067344313456, phi_roll: 0.03499604330674673, phi_yaw: -0.07463420165235475, phi_add: 0.17975199689858826, dphi_roll: 0.4036972405387365, dphi_yaw: 0.06837820586029472, dphi_add: -0.01824294661054826, bias: 0.16363696541507605}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454966246439956, inter_leg: 1.0516424900213168, stance_knee: 0.9927176452606269, swing_knee: 1.0643810615853404, stance_ankle: 0.9950795157182908, swing_ankle: 0.9134473742129132, hip_adduction: 1.0712903608863589}
    pd_gains:
      upper_body: {kp: 36.737798046691864, kd: 1.12354468008562}
      inter_leg: {kp: 28.154634706302076, kd: 0.248736908000709}
      stance_knee: {kp: 39.66235803514151, kd: 1.0825466256976575}
      swing_knee: {kp: 2.585768552360308, kd: 0.04366631746733605}
      stance_ankle: {kp: 34.32678848946911, kd: 0.4312933772779258}
      swing_ankle: {kp: 6.622344199345815, kd: 0.40398769059803397}
      hip_adduction: {kp: 15.645056886314919, kd: 1.1191903335663922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12186340259899905, phi_a_st: 0.07255557633683604, dphi_b: -0.20847916692308288, dphi_k_st: 0.18155014115668974, dphi_k_sw: 0.06592425056279094, dphi_a_st: 0.037218258235228514, bias: -0.25903225997853646}
      inter_leg: {phi_t_st: 0.22014672354227643, phi_il: -0.10619187514543416, phi_k_st: 0.04210969038682585, phi_k_sw: -0.101686589539502, phi_a_st: 0.13532957255136382, dphi_il: -0.4237284234439475, bias: 0.7984595360299048}
      stance_knee: {phi_k_st: -0.054377677431707225, dphi_k_st: -0.028241741748197293, bias: 0.056784577134447796}
      swing_knee: {phi_k_sw: 0.13576991117230258, dphi_k_sw: 0.0017457678916456957, bias: -0.1777505065250041}
      stance_ankle: {phi_b: 0.083662936511725, phi_k_st: -0.007925780316740384, phi_a_st: 0.14969055313456442, phi_a_sw: 0.165111516536519, dphi_t_st: 0.06186786003762582, dphi_il: 0.0986049565951173, dphi_k_st: -0.11932595293172976, dphi_a_st: 0.04069928142829402, dphi_a_sw: 0.03713826363572204, bias: -0.4192477585294195}
      swing_ankle: {phi_a_sw: 0.030970081696153135, dphi_a_sw: 0.20290661254547987, bias: 0.027460928351606694}
      hip_adduction: {phi_a_st: 0.06973494247491566, dphi_a_st: 0.043083257496291154, phi_roll: 0.08888528019511359, phi_yaw: -0.07324489985807517, phi_add: 0.157583302743535, dphi_roll: 0.36984230321210015, dphi_yaw: 0.07020670998857192, dphi_add: -0.022273430507856844, bias: 0.17126826385568772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372059029600717, inter_leg: 1.0539324035202593, stance_knee: 0.9990307994701412, swing_knee: 1.0538779918913523, stance_ankle: 0.9854470235650383, swing_ankle: 0.9203154945981185, hip_adduction: 1.0280416213944659}
    pd_gains:
      upper_body: {kp: 36.77221730900808, kd: 1.082401793501185}
      inter_leg: {kp: 28.124668753262807, kd: 0.2443998268013996}
      stance_knee: {kp: 39.5981631659286, kd: 1.0876539069180278}
      swing_knee: {kp: 2.5549171617941564, kd: 0.062449010443788144}
      stance_ankle: {kp: 34.3385617675322, kd: 0.439258188128025}
      swing_ankle: {kp: 6.655859927906655, kd: 0.3734348220042907}
      hip_adduction: {kp: 15.603752637773116, kd: 1.159515819518067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12037791067661383, phi_a_st: 0.06937425478078996, dphi_b: -0.16129046254171922, dphi_k_st: 0.15643857086226567, dphi_k_sw: 0.08555764726936878, dphi_a_st: 0.03387861475453898, bias: -0.28347490811705517}
      inter_leg: {phi_t_st: 0.20401657622046324, phi_il: -0.07553862765351543, phi_k_st: 0.044417648756966514, phi_k_sw: -0.12054582448879839, phi_a_st: 0.14959936093098597, dphi_il: -0.3955248946141072, bias: 0.811083426704763}
      stance_knee: {phi_k_st: -0.05260105663154336, dphi_k_st: -0.011017634698098782, bias: 0.03629630626365221}
      swing_knee: {phi_k_sw: 0.1676978282876667, dphi_k_sw: 0.044767479660138575, bias: -0.19852379138158113}
      stance_ankle: {phi_b: 0.09282866945064559, phi_k_st: 0.01921075926256674, phi_a_st: 0.14791329677311707, phi_a_sw: 0.15275097846786503, dphi_t_st: 0.06015562541502094, dphi_il: 0.089499209396409, dphi_k_st: -0.09528116410082492, dphi_a_st: 0.033625563170434664, dphi_a_sw: 0.03261050540515211, bias: -0.40967016697187764}
      swing_ankle: {phi_a_sw: 0.07034461253543313, dphi_a_sw: 0.13262219153313642, bias: 0.0018944038292807424}
      hip_adduction: {phi_a_st: 0.06504355787453484, dphi_a_st: 0.022344284184782934, phi_roll: 0.04658073037975679, phi_yaw: -0.06285422769668693, phi_add: 0.16129877706490775, dphi_roll: 0.34989658624285547, dphi_yaw: 0.06950522184098605, dphi_add: 0.0015291972059506536, bias: 0.17383913158499584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9597467870516515, inter_leg: 1.060939182070121, stance_knee: 1.0487601268823084, swing_knee: 1.0508457783085725, stance_ankle: 0.982400186474144, swing_ankle: 0.914418878062927, hip_adduction: 1.0297950125969124}
    pd_gains:
      upper_body: {kp: 36.776361226876, kd: 1.099801158637169}
      inter_leg: {kp: 28.123875438511014, kd: 0.24338007889105687}
      stance_knee: {kp: 39.60198338923536, kd: 1.106187890700737}
      swing_knee: {kp: 2.550019302729626, kd: 0.05940379579941462}
      stance_ankle: {kp: 34.34880791681263, kd: 0.44850883206062875}
      swing_ankle: {kp: 6.610940790835732, kd: 0.36409093592540476}
      hip_adduction: {kp: 15.603735062130779, kd: 1.165187617959158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12256178087905288, phi_a_st: 0.06850825243917757, dphi_b: -0.1541709246200878, dphi_k_st: 0.1359963920550032, dphi_k_sw: 0.09180805171966673, dphi_a_st: 0.039906110343554714, bias: -0.2865415174575933}
      inter_leg: {phi_t_st: 0.18474658635816665, phi_il: -0.06854945608561776, phi_k_st: 0.034300958122089394, phi_k_sw: -0.10681716442585118, phi_a_st: 0.14245235428479439, dphi_il: -0.43742307182874696, bias: 0.810040130466351}
      stance_knee: {phi_k_st: -0.05716971271780081, dphi_k_st: -0.005963631507251928, bias: 0.03136195637607327}
      swing_knee: {phi_k_sw: 0.14883988600325115, dphi_k_sw: 0.04838764131109933, bias: -0.20506755102776644}
      stance_ankle: {phi_b: 0.09588348859642076, phi_k_st: -0.003528171146355859, phi_a_st: 0.14764955988829725, phi_a_sw: 0.1307033623590361, dphi_t_st: 0.06477709824984476, dphi_il: 0.10205082307507256, dphi_k_st: -0.1001971079525426, dphi_a_st: 0.013891887491242535, dphi_a_sw: 0.03173816979382084, bias: -0.3954623428955602}
      swing_ankle: {phi_a_sw: 0.04223850114345004, dphi_a_sw: 0.13465907402075275, bias: 0.004261406094536341}
      hip_adduction: {phi_a_st: 0.11208025980230288, dphi_a_st: 0.024747661892367788, phi_roll: 0.042208562996522765, phi_yaw: -0.06262503303362267, phi_add: 0.17638671080989232, dphi_roll: 0.34474004179535916, dphi_yaw: 0.1262396369841191, dphi_add: -0.008122077567895299, bias: 0.17560774180221134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482239391325401, inter_leg: 1.0694581169868393, stance_knee: 1.0488425347656694, swing_knee: 1.0368353524768537, stance_ankle: 0.9733293589771146, swing_ankle: 0.9222060941509426, hip_adduction: 1.0535358335289307}
    pd_gains:
      upper_body: {kp: 36.75295908661215, kd: 1.1162833074126999}
      inter_leg: {kp: 28.163799794146094, kd: 0.26867122496872786}
      stance_knee: {kp: 39.59839840237319, kd: 1.1015949008645853}
      swing_knee: {kp: 2.6245039559858276, kd: 0.05727376231213398}
      stance_ankle: {kp: 34.33282711174495, kd: 0.4368372261087949}
      swing_ankle: {kp: 6.613602470280811, kd: 0.40944134012382366}
      hip_adduction: {kp: 15.647992909889075, kd: 1.1277494276428432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11276061397798033, phi_a_st: 0.05012629201387896, dphi_b: -0.16592099957884196, dphi_k_st: 0.17481980054624946, dphi_k_sw: 0.07172637364803018, dphi_a_st: 0.027049883198111475, bias: -0.27318790659544906}
      inter_leg: {phi_t_st: 0.19946021288163085, phi_il: -0.06752053826379273, phi_k_st: 0.04507252377639587, phi_k_sw: -0.12507491711933164, phi_a_st: 0.15061290879281547, dphi_il: -0.4250391001259598, bias: 0.7940988711736685}
      stance_knee: {phi_k_st: -0.04886301250170251, dphi_k_st: -0.03202061164263553, bias: 0.0429868380679045}
      swing_knee: {phi_k_sw: 0.15641686945697597, dphi_k_sw: 0.05535673585605345, bias: -0.17249446215102282}
      stance_ankle: {phi_b: 0.09947321040634435, phi_k_st: 0.004822941051295742, phi_a_st: 0.14964901043944642, phi_a_sw: 0.17308994909369965, dphi_t_st: 0.052723521789898586, dphi_il: 0.09371770809149416, dphi_k_st: -0.10518318788375057, dphi_a_st: 0.021174974790051454, dphi_a_sw: 0.036666154563504444, bias: -0.4079221619364432}
      swing_ankle: {phi_a_sw: 0.02444120027115719, dphi_a_sw: 0.1822552286458374, bias: 0.026125821716990315}
      hip_adduction: {phi_a_st: 0.07120504225346132, dphi_a_st: 0.016084779230938633, phi_roll: 0.04807040077797911, phi_yaw: -0.06010856260190136, phi_add: 0.17975199689858826, dphi_roll: 0.38952565233260106, dphi_yaw: 0.06881259099668911, dphi_add: -0.01824294661054826, bias: 0.16314160498015692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937920533247319, inter_leg: 1.0486236596091671, stance_knee: 1.0118795759470247, swing_knee: 1.0736329434243683, stance_ankle: 0.9582454814954362, swing_ankle: 0.9202908400585127, hip_adduction: 1.061743639791323}
    pd_gains:
      upper_body: {kp: 36.7556247449465, kd: 1.118335587559101}
      inter_leg: {kp: 28.148918339220266, kd: 0.2640365697233786}
      stance_knee: {kp: 39.595238462495054, kd: 1.120318760627463}
      swing_knee: {kp: 2.6364558269270995, kd: 0.028726557080259778}
      stance_ankle: {kp: 34.31902234384505, kd: 0.41792415943528005}
      swing_ankle: {kp: 6.615756743453714, kd: 0.41812800065357086}
      hip_adduction: {kp: 15.640016877120146, kd: 1.117041744112163}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13369220040674662, phi_a_st: 0.07072927277954905, dphi_b: -0.16620162476844938, dphi_k_st: 0.1751453731444498, dphi_k_sw: 0.0763764043454874, dphi_a_st: -0.00122853791219212, bias: -0.2362169925515851}
      inter_leg: {phi_t_st: 0.21889893058158952, phi_il: -0.07362867061205762, phi_k_st: 0.05545675542494351, phi_k_sw: -0.08583302305510108, phi_a_st: 0.1202789287547366, dphi_il: -0.41270450278584536, bias: 0.7978546082688796}
      stance_knee: {phi_k_st: -0.04322788630661774, dphi_k_st: -0.017396980097354298, bias: 0.08467832633249568}
      swing_knee: {phi_k_sw: 0.14217656898325595, dphi_k_sw: 0.059343116704855495, bias: -0.16465294156026417}
      stance_ankle: {phi_b: 0.10745259233402868, phi_k_st: 0.002150875028546836, phi_a_st: 0.1709135887401478, phi_a_sw: 0.16914493021844387, dphi_t_st: 0.06326154893118835, dphi_il: 0.09842414575458551, dphi_k_st: -0.07561329212702153, dphi_a_st: 0.030981036124666635, dphi_a_sw: 0.018375061097477774, bias: -0.4116298468333723}
      swing_ankle: {phi_a_sw: 0.029410785192327635, dphi_a_sw: 0.18177797351508226, bias: 0.03570075804642383}
      hip_adduction: {phi_a_st: 0.07402655062380534, dphi_a_st: 0.02266225667669813, phi_roll: 0.055629116002141266, phi_yaw: -0.07527816020334377, phi_add: 0.16623679286795467, dphi_roll: 0.3840271526435761, dphi_yaw: 0.05898978335438894, dphi_add: -0.02290432511893583, bias: 0.17874706953840944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9501425506598103, inter_leg: 1.0250827499065267, stance_knee: 1.013094479185478, swing_knee: 1.0631487206952634, stance_ankle: 1.0189836357646425, swing_ankle: 0.9282571697575214, hip_adduction: 1.0347180015441135}
    pd_gains:
      upper_body: {kp: 36.744555108982254, kd: 1.1177103483756154}
      inter_leg: {kp: 28.182254068361974, kd: 0.24819161860348832}
      stance_knee: {kp: 39.61223246017022, kd: 1.1025089648874797}
      swing_knee: {kp: 2.560339154842879, kd: 0.047908083522904446}
      stance_ankle: {kp: 34.33437233752385, kd: 0.43978704157225895}
      swing_ankle: {kp: 6.621902202390332, kd: 0.3762333151380686}
      hip_adduction: {kp: 15.626136329085377, kd: 1.1612985579409076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1373150149150449, phi_a_st: 0.060763711325601606, dphi_b: -0.1638665643779004, dphi_k_st: 0.16577705602924264, dphi_k_sw: 0.07992750392365713, dphi_a_st: 0.027099247281469604, bias: -0.2630002504365356}
      inter_leg: {phi_t_st: 0.207787501462034, phi_il: -0.06707128719852204, phi_k_st: 0.04249320014275, phi_k_sw: -0.12010232360625969, phi_a_st: 0.13991007496000912, dphi_il: -0.39017080512382324, bias: 0.8149114216655089}
      stance_knee: {phi_k_st: -0.044483883258971936, dphi_k_st: -0.007443567018251619, bias: 0.04932859344670624}
      swing_knee: {phi_k_sw: 0.17337552552429517, dphi_k_sw: 0.020298740451987745, bias: -0.18263873986107296}
      stance_ankle: {phi_b: 0.09384875480161918, phi_k_st: -0.0045509620619079896, phi_a_st: 0.1451930289861578, phi_a_sw: 0.1568097446346019, dphi_t_st: 0.06209199808450855, dphi_il: 0.09737946044167964, dphi_k_st: -0.08840907471392967, dphi_a_st: 0.033597845145146465, dphi_a_sw: 0.0319322266878184, bias: -0.4004386631221931}
      swing_ankle: {phi_a_sw: 0.032794245609914646, dphi_a_sw: 0.1576365185458151, bias: 0.028616288833511284}
      hip_adduction: {phi_a_st: 0.10075528924494265, dphi_a_st: 0.05242585258656582, phi_roll: 0.05034739125946116, phi_yaw: -0.06829582336013543, phi_add: 0.1505248196533833, dphi_roll: 0.397035954786686, dphi_yaw: 0.04701508730407173, dphi_add: -0.025522298141497847, bias: 0.1464057107818857}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9484984930325832, inter_leg: 1.0303040561807126, stance_knee: 1.0357460922447264, swing_knee: 1.0414754562767916, stance_ankle: 0.9488185914577125, swing_ankle: 0.9073209985237637, hip_adduction: 1.0422193506702753}
    pd_gains:
      upper_body: {kp: 36.745114963109124, kd: 1.1176530988404516}
      inter_leg: {kp: 28.168483653911427, kd: 0.2693789278801484}
      stance_knee: {kp: 39.60799269550724, kd: 1.0979852526617515}
      swing_knee: {kp: 2.5467387218636888, kd: 0.047884441265106596}
      stance_ankle: {kp: 34.34550791351639, kd: 0.433707259315029}
      swing_ankle: {kp: 6.63465629000485, kd: 0.41129177566351566}
      hip_adduction: {kp: 15.662803642965168, kd: 1.1344641967100624}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10227569496022866, phi_a_st: 0.060854586512933725, dphi_b: -0.17447195113545796, dphi_k_st: 0.15331132159789046, dphi_k_sw: 0.0697363244289033, dphi_a_st: 0.008871127639045693, bias: -0.2830158929777254}
      inter_leg: {phi_t_st: 0.20368222298622443, phi_il: -0.09761700370651251, phi_k_st: 0.054212873188501785, phi_k_sw: -0.12829520709364275, phi_a_st: 0.1458117105963642, dphi_il: -0.4063684101391294, bias: 0.8151310174406194}
      stance_knee: {phi_k_st: -0.04187881264105501, dphi_k_st: -0.0351228969232431, bias: 0.05054201760463625}
      swing_knee: {phi_k_sw: 0.1589168918578476, dphi_k_sw: 0.023677197638005604, bias: -0.2091393895569441}
      stance_ankle: {phi_b: 0.09898218781599027, phi_k_st: 0.00276051505943968, phi_a_st: 0.14742758531352873, phi_a_sw: 0.13186230217760084, dphi_t_st: 0.0750502970174408, dphi_il: 0.09577494751632494, dphi_k_st: -0.08025504081550575, dphi_a_st: 0.022818532386582796, dphi_a_sw: 0.029941846946690547, bias: -0.3986227998199385}
      swing_ankle: {phi_a_sw: 0.024774968423608688, dphi_a_sw: 0.18572808324643658, bias: 0.018764923663884374}
      hip_adduction: {phi_a_st: 0.10434350921505635, dphi_a_st: 0.04585957484429477, phi_roll: 0.06951257769498366, phi_yaw: -0.09662496409091677, phi_add: 0.14619873736571787, dphi_roll: 0.3947153002878485, dphi_yaw: 0.09362934390828608, dphi_add: -0.029392478952887623, bias: 0.1899661237605444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9709627652411608, inter_leg: 1.0708979224311905, stance_knee: 0.9922331687042772, swing_knee: 1.0568745840353682, stance_ankle: 0.9607559023264493, swing_ankle: 0.92389118737001, hip_adduction: 1.03967754337728}
    pd_gains:
      upper_body: {kp: 36.72742229076673, kd: 1.0806423826967058}
      inter_leg: {kp: 28.157008329847155, kd: 0.24662649660924574}
      stance_knee: {kp: 39.62685942182912, kd: 1.1249040495411335}
      swing_knee: {kp: 2.633715771057455, kd: 0.03671198557985696}
      stance_ankle: {kp: 34.325202974651525, kd: 0.4357040177280941}
      swing_ankle: {kp: 6.6888431279217215, kd: 0.4194687850163206}
      hip_adduction: {kp: 15.674936343420356, kd: 1.100507979429348}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14030114149705647, phi_a_st: 0.05050566628385976, dphi_b: -0.16929946247846822, dphi_k_st: 0.1812832110457801, dphi_k_sw: 0.06720036657413674, dphi_a_st: 0.025087032993876855, bias: -0.2716582560003772}
      inter_leg: {phi_t_st: 0.21854128642203882, phi_il: -0.060631450603051806, phi_k_st: 0.06754671809859979, phi_k_sw: -0.11980113656305702, phi_a_st: 0.12134066489783156, dphi_il: -0.3979088668943467, bias: 0.7989653109186943}
      stance_knee: {phi_k_st: -0.0365411436603171, dphi_k_st: -0.00466674594198181, bias: 0.08417292786670337}
      swing_knee: {phi_k_sw: 0.14707984661467122, dphi_k_sw: 0.006810778565297297, bias: -0.17226487631291046}
      stance_ankle: {phi_b: 0.1010005543255819, phi_k_st: 0.009303350687291441, phi_a_st: 0.14625273488521248, phi_a_sw: 0.17960350832961908, dphi_t_st: 0.053732425028662795, dphi_il: 0.10872574537242788, dphi_k_st: -0.09564863879309744, dphi_a_st: 0.02542062023208955, dphi_a_sw: 0.02471823396368379, bias: -0.4115841253819441}
      swing_ankle: {phi_a_sw: 0.02135056213647718, dphi_a_sw: 0.19305090160824356, bias: 0.036348630024202036}
      hip_adduction: {phi_a_st: 0.02979249523235178, dphi_a_st: 0.027673175499750798, phi_roll: 0.05770635383998353, phi_yaw: -0.05714183320249809, phi_add: 0.14707309383621553, dphi_roll: 0.34931440454292384, dphi_yaw: 0.06214020135841326, dphi_add: 0.03282917811860444, bias: 0.17199461348954737}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338022909450309, inter_leg: 1.0441889573076557, stance_knee: 1.0090641582472473, swing_knee: 1.0502556809775605, stance_ankle: 0.9618476906536414, swing_ankle: 0.915209130009383, hip_adduction: 1.0624860351572354}
    pd_gains:
      upper_body: {kp: 36.75202763680145, kd: 1.115604141973531}
      inter_leg: {kp: 28.157675971919716, kd: 0.22918566726410175}
      stance_knee: {kp: 39.61118469597548, kd: 1.078882972264704}
      swing_knee: {kp: 2.571671596369385, kd: 0.029089493123184984}
      stance_ankle: {kp: 34.34517339644288, kd: 0.4384053368669303}
      swing_ankle: {kp: 6.605856562934352, kd: 0.4177423056249544}
      hip_adduction: {kp: 15.645359497796889, kd: 1.1384512857204132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12181529375212155, phi_a_st: 0.053425181976260276, dphi_b: -0.16601115396635208, dphi_k_st: 0.17092553329785973, dphi_k_sw: 0.06754551610324683, dphi_a_st: 0.03301749873519205, bias: -0.2610181599880997}
      inter_leg: {phi_t_st: 0.20709886742987849, phi_il: -0.09336138350760362, phi_k_st: 0.0507416077959125, phi_k_sw: -0.09399421098192369, phi_a_st: 0.130240007537176, dphi_il: -0.42996387414213255, bias: 0.7905583302914065}
      stance_knee: {phi_k_st: -0.05431270718229271, dphi_k_st: -0.02195101771038142, bias: 0.05025841568831635}
      swing_knee: {phi_k_sw: 0.13663304208036892, dphi_k_sw: 0.011391806297592509, bias: -0.17387716468085945}
      stance_ankle: {phi_b: 0.07711000176781234, phi_k_st: -0.008405701253312532, phi_a_st: 0.1465886548175389, phi_a_sw: 0.17908206691660306, dphi_t_st: 0.07564359383920936, dphi_il: 0.10745657808320917, dphi_k_st: -0.10389108716829587, dphi_a_st: 0.021759970289017983, dphi_a_sw: 0.03894622702545478, bias: -0.41172691593054545}
      swing_ankle: {phi_a_sw: 0.007138605576077733, dphi_a_sw: 0.1921125971684185, bias: 0.026828460388232497}
      hip_adduction: {phi_a_st: 0.07540217763792206, dphi_a_st: 0.035761554028400686, phi_roll: 0.08139740919811447, phi_yaw: -0.07341290507900286, phi_add: 0.15164743912582548, dphi_roll: 0.3529125102458241, dphi_yaw: 0.06912091096968048, dphi_add: -0.02811731164396104, bias: 0.17318992240597963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9510849448021315, inter_leg: 1.0613252836008351, stance_knee: 1.0132750366798102, swing_knee: 1.058349726872281, stance_ankle: 0.9919850675308146, swing_ankle: 0.8862540332344685, hip_adduction: 1.0467765326155296}
    pd_gains:
      upper_body: {kp: 36.78553421737294, kd: 1.0808299154981014}
      inter_leg: {kp: 28.137955047826217, kd: 0.24954879227557694}
      stance_knee: {kp: 39.62605848974289, kd: 1.0985046431928682}
      swing_knee: {kp: 2.6188109634244996, kd: 0.06114511866632937}
      stance_ankle: {kp: 34.301928028507476, kd: 0.41522942729121143}
      swing_ankle: {kp: 6.624218542446532, kd: 0.4191259995852448}
      hip_adduction: {kp: 15.603449624012944, kd: 1.1540090696890892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10293323937356924, phi_a_st: 0.06911113603913722, dphi_b: -0.14579442827066041, dphi_k_st: 0.1735969103122645, dphi_k_sw: 0.08777484031301827, dphi_a_st: 0.03250796008565275, bias: -0.2856085048946902}
      inter_leg: {phi_t_st: 0.19197857591309958, phi_il: -0.08868267838293306, phi_k_st: 0.06706191623515073, phi_k_sw: -0.11476689074959831, phi_a_st: 0.1256807580804293, dphi_il: -0.42929794327774184, bias: 0.8012550885490005}
      stance_knee: {phi_k_st: -0.058354931589044805, dphi_k_st: 0.00032561082820904046, bias: 0.045460897874555616}
      swing_knee: {phi_k_sw: 0.1335916342424222, dphi_k_sw: 0.047942596796723684, bias: -0.23818658300478243}
      stance_ankle: {phi_b: 0.08090514543069813, phi_k_st: 0.01061314613856092, phi_a_st: 0.1641297861133129, phi_a_sw: 0.14585039630606103, dphi_t_st: 0.060797032403761275, dphi_il: 0.10258136890298893, dphi_k_st: -0.07571591281042007, dphi_a_st: 0.028037031495652204, dphi_a_sw: 0.026953458853545744, bias: -0.40596283325814486}
      swing_ankle: {phi_a_sw: 0.04931419411483575, dphi_a_sw: 0.16068955395574228, bias: 0.0153567175193976}
      hip_adduction: {phi_a_st: 0.05259587817228086, dphi_a_st: 0.061505901993622505, phi_roll: 0.04809002748600855, phi_yaw: -0.0798443921641109, phi_add: 0.18547006886113446, dphi_roll: 0.36059872916946023, dphi_yaw: 0.11693810648205877, dphi_add: -0.007066103699109241, bias: 0.16024283348965154}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9776648247782055, inter_leg: 1.0685083063742977, stance_knee: 0.9927712608615158, swing_knee: 1.0465456585769757, stance_ankle: 1.0045296586677879, swing_ankle: 0.9355240414310689, hip_adduction: 1.0438380979939486}
    pd_gains:
      upper_body: {kp: 36.7177368093763, kd: 1.07980431810254}
      inter_leg: {kp: 28.141659158059074, kd: 0.2868040517457276}
      stance_knee: {kp: 39.62631492443421, kd: 1.1211959555001396}
      swing_knee: {kp: 2.6293703171553036, kd: 0.03528561821958082}
      stance_ankle: {kp: 34.32041480091209, kd: 0.4338039552363726}
      swing_ankle: {kp: 6.681937024461946, kd: 0.4244691447176955}
      hip_adduction: {kp: 15.677818902584553, kd: 1.1004052435952696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09911802461188109, phi_a_st: 0.07563658716639353, dphi_b: -0.1924944177501498, dphi_k_st: 0.1572046580899135, dphi_k_sw: 0.07516471663183029, dphi_a_st: 0.009237549323440713, bias: -0.2647108760717044}
      inter_leg: {phi_t_st: 0.21956881503809406, phi_il: -0.09122572502399573, phi_k_st: 0.05438735676365197, phi_k_sw: -0.10513103617203923, phi_a_st: 0.12742110362427175, dphi_il: -0.40196249758316044, bias: 0.7862694679489001}
      stance_knee: {phi_k_st: -0.03849149401970514, dphi_k_st: -0.003512276463573092, bias: 0.04562860159398273}
      swing_knee: {phi_k_sw: 0.12686993850933137, dphi_k_sw: 0.020127848941617343, bias: -0.1861532293053413}
      stance_ankle: {phi_b: 0.10377020301574079, phi_k_st: -0.006687778756935232, phi_a_st: 0.14292056917801868, phi_a_sw: 0.154342422878879, dphi_t_st: 0.054183558358835635, dphi_il: 0.1067889853524788, dphi_k_st: -0.13304911005186168, dphi_a_st: 0.034934634269474206, dphi_a_sw: 0.03694853335679425, bias: -0.41121775042303926}
      swing_ankle: {phi_a_sw: 0.05543618345918502, dphi_a_sw: 0.1643586924926567, bias: 0.024605912754265727}
      hip_adduction: {phi_a_st: 0.034372521439199895, dphi_a_st: 0.07035564100866405, phi_roll: 0.04527647087101234, phi_yaw: -0.06252245478178374, phi_add: 0.15596620281906964, dphi_roll: 0.3759936153652416, dphi_yaw: 0.04923897214519567, dphi_add: 0.029316791815585566, bias: 0.18543934868279915}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.974548226395812, inter_leg: 1.0638715775235654, stance_knee: 1.0499812932000272, swing_knee: 1.0668027683252226, stance_ankle: 0.9819752117847075, swing_ankle: 0.9085523397923106, hip_adduction: 1.0084514385362577}
    pd_gains:
      upper_body: {kp: 36.752922073143566, kd: 1.061010519903363}
      inter_leg: {kp: 28.09246790174686, kd: 0.26988420530372303}
      stance_knee: {kp: 39.652753092123255, kd: 1.098870686586611}
      swing_knee: {kp: 2.556399293545405, kd: 0.045237432473020533}
      stance_ankle: {kp: 34.335709066216076, kd: 0.43812598627380095}
      swing_ankle: {kp: 6.6526318937718445, kd: 0.4083083410462131}
      hip_adduction: {kp: 15.608096163695807, kd: 1.1043478204440873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11092859432259204, phi_a_st: 0.06288792486548138, dphi_b: -0.20528251615617668, dphi_k_st: 0.15319383160363698, dphi_k_sw: 0.08957706771739812, dphi_a_st: 0.03898021157579154, bias: -0.24544724131987622}
      inter_leg: {phi_t_st: 0.20531095009775904, phi_il: -0.07445444476595536, phi_k_st: 0.0873411136612128, phi_k_sw: -0.1355188882628384, phi_a_st: 0.14761837083263502, dphi_il: -0.3645693580940207, bias: 0.7959330459039426}
      stance_knee: {phi_k_st: -0.06961070969713405, dphi_k_st: -0.04715345499030282, bias: 0.058369844105308905}
      swing_knee: {phi_k_sw: 0.13762136921022644, dphi_k_sw: 0.05721608101547833, bias: -0.19028431064021978}
      stance_ankle: {phi_b: 0.09160235055206156, phi_k_st: 0.015537935752250813, phi_a_st: 0.15661305164997674, phi_a_sw: 0.15829170738100123, dphi_t_st: 0.05740265059215631, dphi_il: 0.09806061777176199, dphi_k_st: -0.12687706768637053, dphi_a_st: 0.04214110637960253, dphi_a_sw: 0.029188716523546463, bias: -0.42285008272422353}
      swing_ankle: {phi_a_sw: 0.06029875013674351, dphi_a_sw: 0.1874931384812695, bias: 0.018322130494516257}
      hip_adduction: {phi_a_st: 0.041266518478682214, dphi_a_st: 0.029394035443472737, phi_roll: 0.03159477183057498, phi_yaw: -0.07685406003208066, phi_add: 0.16324105966575306, dphi_roll: 0.36508370292769793, dphi_yaw: 0.06773079080936784, dphi_add: 0.024421429262311514, bias: 0.17299496030605802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9588310794065692, inter_leg: 1.0378944393427763, stance_knee: 1.0324122197568748, swing_knee: 1.0571827985284055, stance_ankle: 0.9824347024091673, swing_ankle: 0.9205468537400334, hip_adduction: 1.0488345291701933}
    pd_gains:
      upper_body: {kp: 36.77600675353908, kd: 1.120113507472143}
      inter_leg: {kp: 28.158910779680156, kd: 0.25503024235612703}
      stance_knee: {kp: 39.61275763207266, kd: 1.0730740406627084}
      swing_knee: {kp: 2.5486977555465518, kd: 0.05392823728927251}
      stance_ankle: {kp: 34.33208027016119, kd: 0.4413188462108873}
      swing_ankle: {kp: 6.636419975698659, kd: 0.40042234162997065}
      hip_adduction: {kp: 15.604482696416367, kd: 1.1523108972803138}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.104339938349048, phi_a_st: 0.06207055846928248, dphi_b: -0.163714417055442, dphi_k_st: 0.15348078459720976, dphi_k_sw: 0.07010022753063244, dphi_a_st: 0.0400561858217725, bias: -0.2882672747073871}
      inter_leg: {phi_t_st: 0.20241622836594866, phi_il: -0.08099483413759305, phi_k_st: 0.05501031123831037, phi_k_sw: -0.12565708891800537, phi_a_st: 0.14691342642759284, dphi_il: -0.43548851454483606, bias: 0.8228804435791088}
      stance_knee: {phi_k_st: -0.048723957102347684, dphi_k_st: 0.027250680469065328, bias: 0.03570604489631651}
      swing_knee: {phi_k_sw: 0.16910324041943053, dphi_k_sw: 0.031446175638432966, bias: -0.19937851760518246}
      stance_ankle: {phi_b: 0.09885578625282575, phi_k_st: 0.0077836420669304485, phi_a_st: 0.14178941375647902, phi_a_sw: 0.13274131251090068, dphi_t_st: 0.077648771927235, dphi_il: 0.09710954054417634, dphi_k_st: -0.09737162226183951, dphi_a_st: 0.017661639535803467, dphi_a_sw: 0.02678863319802844, bias: -0.3969793473821961}
      swing_ankle: {phi_a_sw: 0.08677691041104771, dphi_a_sw: 0.13396503889678749, bias: -0.002292081940400232}
      hip_adduction: {phi_a_st: 0.09705804798518541, dphi_a_st: 0.04411447896082834, phi_roll: 0.04658353709099967, phi_yaw: -0.06360133879233473, phi_add: 0.17374356089812013, dphi_roll: 0.38600642307027033, dphi_yaw: 0.06094169279585665, dphi_add: -0.026252950855644074, bias: 0.1765270972369762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390762630840914, inter_leg: 1.0293072632634126, stance_knee: 1.0196475645981073, swing_knee: 1.0697631243540953, stance_ankle: 0.9587526699364931, swing_ankle: 0.9220255648191596, hip_adduction: 1.0290153300479612}
    pd_gains:
      upper_body: {kp: 36.72192652083783, kd: 1.0905364495996324}
      inter_leg: {kp: 28.15806645406867, kd: 0.2568082765168572}
      stance_knee: {kp: 39.625898835507826, kd: 1.087999714615867}
      swing_knee: {kp: 2.61629932023716, kd: 0.0619688413878301}
      stance_ankle: {kp: 34.32405114630734, kd: 0.41957302441703553}
      swing_ankle: {kp: 6.632107908772889, kd: 0.3910023185488097}
      hip_adduction: {kp: 15.638725808491973, kd: 1.115105417897515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12099045955357252, phi_a_st: 0.07365734579776641, dphi_b: -0.1492888443726412, dphi_k_st: 0.16872554907812343, dphi_k_sw: 0.07246996639658108, dphi_a_st: -0.00328121033377766, bias: -0.25960510377443113}
      inter_leg: {phi_t_st: 0.1878355932694421, phi_il: -0.06898681179431865, phi_k_st: 0.046713628609001114, phi_k_sw: -0.08143565460179979, phi_a_st: 0.10696824592468641, dphi_il: -0.42428701090510385, bias: 0.7934437195485375}
      stance_knee: {phi_k_st: -0.04698458633647153, dphi_k_st: -0.021571169487373948, bias: 0.04538582541675192}
      swing_knee: {phi_k_sw: 0.1278280865791512, dphi_k_sw: 0.04026230850098269, bias: -0.2579729472301469}
      stance_ankle: {phi_b: 0.07618157184939212, phi_k_st: 0.013512633034053088, phi_a_st: 0.11667218798985896, phi_a_sw: 0.1540425687464461, dphi_t_st: 0.05633032229258676, dphi_il: 0.09318548320031554, dphi_k_st: -0.10056337825564104, dphi_a_st: 0.025743248211098593, dphi_a_sw: 0.04693725232457482, bias: -0.39541680558635733}
      swing_ankle: {phi_a_sw: 0.03154613745608278, dphi_a_sw: 0.1835587850016316, bias: 0.011563839017042329}
      hip_adduction: {phi_a_st: 0.08340387866791184, dphi_a_st: 0.018600601682910292, phi_roll: 0.03777691483691673, phi_yaw: -0.06742698842471055, phi_add: 0.17781665857115755, dphi_roll: 0.3833916201574874, dphi_yaw: 0.08060850689469416, dphi_add: -0.03150205521870407, bias: 0.15940254995619077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390428115554751, inter_leg: 1.0534347571379317, stance_knee: 0.9909255252719764, swing_knee: 1.06254354286318, stance_ankle: 0.9478260661413075, swing_ankle: 0.9275521921781342, hip_adduction: 1.0653472518347455}
    pd_gains:
      upper_body: {kp: 36.749741983041496, kd: 1.1154582491495706}
      inter_leg: {kp: 28.1538650004503, kd: 0.2535832729004539}
      stance_knee: {kp: 39.65332679576111, kd: 1.086039715292078}
      swing_knee: {kp: 2.578002764221365, kd: 0.02872520357672881}
      stance_ankle: {kp: 34.32756922480003, kd: 0.437223545558257}
      swing_ankle: {kp: 6.620880991789006, kd: 0.3699360194870885}
      hip_adduction: {kp: 15.644318795616684, kd: 1.122920290808893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12628407858808718, phi_a_st: 0.07028414268866656, dphi_b: -0.16876114012314086, dphi_k_st: 0.16019114445999721, dphi_k_sw: 0.06661866266854537, dphi_a_st: 0.025628945027265832, bias: -0.25340318880466256}
      inter_leg: {phi_t_st: 0.19184599643530537, phi_il: -0.10220122175691725, phi_k_st: 0.05096469355607246, phi_k_sw: -0.11640916264293054, phi_a_st: 0.14325817295990523, dphi_il: -0.4298463375763074, bias: 0.7995308829214121}
      stance_knee: {phi_k_st: -0.05924940161250143, dphi_k_st: -0.02165173265897436, bias: 0.052173676301854224}
      swing_knee: {phi_k_sw: 0.16396793586782624, dphi_k_sw: -0.008213273920641164, bias: -0.18176945198077332}
      stance_ankle: {phi_b: 0.07764777049137596, phi_k_st: -0.0024841006676912507, phi_a_st: 0.15547546537693363, phi_a_sw: 0.1659793202380287, dphi_t_st: 0.05654867457063722, dphi_il: 0.10378245998885038, dphi_k_st: -0.11122631866858645, dphi_a_st: 0.03648150203953515, dphi_a_sw: 0.03637507163985664, bias: -0.41381867285911544}
      swing_ankle: {phi_a_sw: 0.009047050812656193, dphi_a_sw: 0.18696147328038293, bias: 0.014553027655371238}
      hip_adduction: {phi_a_st: 0.07355489117926894, dphi_a_st: 0.0265059398813907, phi_roll: 0.09469148353474177, phi_yaw: -0.07511781794555043, phi_add: 0.1546263009681587, dphi_roll: 0.38402463137110227, dphi_yaw: 0.05778157254419608, dphi_add: -0.01830703141002134, bias: 0.16822177235976554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9407910810422383, inter_leg: 1.0486587042917193, stance_knee: 0.988760038002234, swing_knee: 1.0620665611467142, stance_ankle: 1.001756953704241, swing_ankle: 0.9252831109562552, hip_adduction: 1.0570890617515143}
    pd_gains:
      upper_body: {kp: 36.73086949220961, kd: 1.1087774934413221}
      inter_leg: {kp: 28.166430348806422, kd: 0.2525745867509944}
      stance_knee: {kp: 39.595918914583514, kd: 1.1048619240286734}
      swing_knee: {kp: 2.582436771596133, kd: 0.0613084264022796}
      stance_ankle: {kp: 34.32783916581853, kd: 0.42850336428619695}
      swing_ankle: {kp: 6.617448732909861, kd: 0.41363311343543957}
      hip_adduction: {kp: 15.653639572273477, kd: 1.1143869556938366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10886019284534734, phi_a_st: 0.07669818213902273, dphi_b: -0.14004145765775078, dphi_k_st: 0.17716829002912915, dphi_k_sw: 0.05949939485464492, dphi_a_st: -0.0037559234945816413, bias: -0.2552378632085452}
      inter_leg: {phi_t_st: 0.20941255342313547, phi_il: -0.09989270328214461, phi_k_st: 0.042949169952501726, phi_k_sw: -0.13014414682486192, phi_a_st: 0.15040277494299653, dphi_il: -0.4300450731998491, bias: 0.7967915981623827}
      stance_knee: {phi_k_st: -0.07213537291517302, dphi_k_st: -0.03664779409906572, bias: 0.03852774694138073}
      swing_knee: {phi_k_sw: 0.17101273906416425, dphi_k_sw: 0.055562538795464966, bias: -0.22176108194843536}
      stance_ankle: {phi_b: 0.09997089511852157, phi_k_st: -0.01761623269634284, phi_a_st: 0.1579424578482212, phi_a_sw: 0.16856617697673776, dphi_t_st: 0.05518546706140241, dphi_il: 0.09315272552190666, dphi_k_st: -0.11243318126889208, dphi_a_st: 0.034205671266737826, dphi_a_sw: 0.03164689374033248, bias: -0.4015809150183868}
      swing_ankle: {phi_a_sw: 0.08827210130095256, dphi_a_sw: 0.20384344242031466, bias: 0.023003520306757702}
      hip_adduction: {phi_a_st: 0.06775694215994686, dphi_a_st: 0.021303462569182377, phi_roll: 0.08638372711023909, phi_yaw: -0.07208177470527634, phi_add: 0.14945564972859457, dphi_roll: 0.38550661788596824, dphi_yaw: 0.06744223430499696, dphi_add: -0.015783546430737747, bias: 0.17378321888790524}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372001494896213, inter_leg: 1.077280995016703, stance_knee: 1.0487180153261535, swing_knee: 1.0676096772485522, stance_ankle: 1.000337121874095, swing_ankle: 0.9187218662265266, hip_adduction: 1.0383531834763782}
    pd_gains:
      upper_body: {kp: 36.75088259785552, kd: 1.1200209176579587}
      inter_leg: {kp: 28.16126032572425, kd: 0.2511760879159181}
      stance_knee: {kp: 39.62592000106511, kd: 1.0742095271646226}
      swing_knee: {kp: 2.5827044979651586, kd: 0.0479011414791539}
      stance_ankle: {kp: 34.33683324504306, kd: 0.420021143113811}
      swing_ankle: {kp: 6.615822743220922, kd: 0.3976240150111593}
      hip_adduction: {kp: 15.575792335988028, kd: 1.1623434199172697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12996972453737635, phi_a_st: 0.057735813137552744, dphi_b: -0.15929824275060353, dphi_k_st: 0.15625738527370703, dphi_k_sw: 0.07879227149650837, dphi_a_st: 0.026978266413462886, bias: -0.26747753530127827}
      inter_leg: {phi_t_st: 0.19056888903801797, phi_il: -0.08178659434377794, phi_k_st: 0.03212723480406792, phi_k_sw: -0.12180376023255618, phi_a_st: 0.1489229069156108, dphi_il: -0.38929425818669827, bias: 0.8154083411479734}
      stance_knee: {phi_k_st: -0.05141418840609306, dphi_k_st: -0.0420638017508648, bias: 0.055365369789099}
      swing_knee: {phi_k_sw: 0.1610615910390873, dphi_k_sw: 0.010466812265856277, bias: -0.19237468997097384}
      stance_ankle: {phi_b: 0.0989068283613201, phi_k_st: 0.006293615964360351, phi_a_st: 0.1676075357608499, phi_a_sw: 0.17791210704810734, dphi_t_st: 0.05260628314116663, dphi_il: 0.07965296257657475, dphi_k_st: -0.09124983208905067, dphi_a_st: 0.026829105450028024, dphi_a_sw: 0.023658965878077268, bias: -0.41643599265238435}
      swing_ankle: {phi_a_sw: 0.053028222127661895, dphi_a_sw: 0.18540133452385846, bias: 0.03319775134915948}
      hip_adduction: {phi_a_st: 0.050342631408142116, dphi_a_st: 0.04913919851358665, phi_roll: 0.04900735213865788, phi_yaw: -0.06328831946627649, phi_add: 0.1653469941826746, dphi_roll: 0.39468705399037474, dphi_yaw: 0.0741459597876135, dphi_add: -0.004466950946642269, bias: 0.17241830127582003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283041768172547, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9924012933171714, swing_ankle: 0.9205749419213589, hip_adduction: 1.0699744606343913}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.085594612574538}
      inter_leg: {kp: 28.154607905790428, kd: 0.2472470515946766}
      stance_knee: {kp: 39.64824561910009, kd: 1.082466896629111}
      swing_knee: {kp: 2.5779927888333956, kd: 0.05687832860587669}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.39131643516743075}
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
      upper_body: {phi_b: 0.10599520811856318, phi_a_st: 0.06796993629198111, dphi_b: -0.1604870047325417, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.07240939910567214, dphi_a_st: -0.003741427472528984, bias: -0.2535892026806845}
      inter_leg: {phi_t_st: 0.18992666182746826, phi_il: -0.07973996895070451, phi_k_st: 0.0426715910316406, phi_k_sw: -0.10372645635219137, phi_a_st: 0.12001305546475606, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.047038053856035524, dphi_k_st: -0.026635833737893314, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.2369427503147474}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: -0.012453073415813441, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.08578958477972731, dphi_k_st: -0.1104626099570593, dphi_a_st: 0.03801054761174987, dphi_a_sw: 0.045395658058368815, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.15901705025720947, bias: 0.02637060862527252}
      hip_adduction: {phi_a_st: 0.04894801632104098, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.08603603178454458, phi_add: 0.17969875455837783, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07957742460359062, dphi_add: -0.01909724760817662, bias: 0.16191981963501914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9629780687631462, inter_leg: 1.070508985127511, stance_knee: 0.9804763383050265, swing_knee: 1.0472781123606199, stance_ankle: 1.0047111564790732, swing_ankle: 0.9400100326508841, hip_adduction: 1.0415707729993506}
    pd_gains:
      upper_body: {kp: 36.73013682127681, kd: 1.0816219486808394}
      inter_leg: {kp: 28.151566018868476, kd: 0.2556600751053706}
      stance_knee: {kp: 39.646921278110824, kd: 1.109590652877907}
      swing_knee: {kp: 2.6291852541584944, kd: 0.039481055384746194}
      stance_ankle: {kp: 34.30716347720154, kd: 0.4336241467137839}
      swing_ankle: {kp: 6.685566783466196, kd: 0.41387836862654404}
      hip_adduction: {kp: 15.661251362422526, kd: 1.1025331572917545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10633502650422694, phi_a_st: 0.07491384404267, dphi_b: -0.1855943574973394, dphi_k_st: 0.15596216631482382, dphi_k_sw: 0.08364480861711945, dphi_a_st: 0.017166561773018653, bias: -0.26299023704630414}
      inter_leg: {phi_t_st: 0.20888184704904372, phi_il: -0.06424942811508774, phi_k_st: 0.053714240097943476, phi_k_sw: -0.11388808449353226, phi_a_st: 0.1260578643211023, dphi_il: -0.3898685908522802, bias: 0.7856579917725245}
      stance_knee: {phi_k_st: -0.02968444184978892, dphi_k_st: -0.0007977552734998172, bias: 0.03913992115338653}
      swing_knee: {phi_k_sw: 0.1275303957231458, dphi_k_sw: 0.03239808404447629, bias: -0.18350540318703276}
      stance_ankle: {phi_b: 0.08769307557963771, phi_k_st: -0.007175422331791591, phi_a_st: 0.1587386621125066, phi_a_sw: 0.1578523685764158, dphi_t_st: 0.07001731470031054, dphi_il: 0.10174586791782238, dphi_k_st: -0.13045168992181563, dphi_a_st: 0.02791205118850729, dphi_a_sw: 0.023204011838966337, bias: -0.4033595394078995}
      swing_ankle: {phi_a_sw: 0.06255615462648653, dphi_a_sw: 0.15665353174089655, bias: 0.017645582669422018}
      hip_adduction: {phi_a_st: 0.01777388405731037, dphi_a_st: 0.05460560835225008, phi_roll: 0.05586312017445309, phi_yaw: -0.06917851453440384, phi_add: 0.1737217742494039, dphi_roll: 0.37434873753361964, dphi_yaw: 0.057402347885736185, dphi_add: 0.018511920698998232, bias: 0.17558211064729604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374277050577747, inter_leg: 1.0667154542673838, stance_knee: 1.0068815821959498, swing_knee: 1.0538877477870352, stance_ankle: 0.9865953130894403, swing_ankle: 0.9200949616852849, hip_adduction: 1.0508555971981823}
    pd_gains:
      upper_body: {kp: 36.75223060597356, kd: 1.1144437277035744}
      inter_leg: {kp: 28.139501267992028, kd: 0.2615109902468927}
      stance_knee: {kp: 39.59943708586977, kd: 1.0989688411998246}
      swing_knee: {kp: 2.6247072252483528, kd: 0.05854970744653957}
      stance_ankle: {kp: 34.329542224266916, kd: 0.43840324177507445}
      swing_ankle: {kp: 6.6177643153599455, kd: 0.40080516854766685}
      hip_adduction: {kp: 15.601428149011296, kd: 1.115321712581741}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.100018542897162, phi_a_st: 0.06553274368740646, dphi_b: -0.14827818684605054, dphi_k_st: 0.16778874608117125, dphi_k_sw: 0.059603622015965065, dphi_a_st: 0.03588495212949576, bias: -0.24485480778696606}
      inter_leg: {phi_t_st: 0.18564448677629625, phi_il: -0.09837889911847823, phi_k_st: 0.04289292896393674, phi_k_sw: -0.11420222694896669, phi_a_st: 0.15152409550486987, dphi_il: -0.42436932879451855, bias: 0.8054485932789408}
      stance_knee: {phi_k_st: -0.055354590737899015, dphi_k_st: -0.011491051475534482, bias: 0.08074565981010652}
      swing_knee: {phi_k_sw: 0.16709993405945903, dphi_k_sw: 0.0015632266035586649, bias: -0.24178140054535915}
      stance_ankle: {phi_b: 0.11761128002220586, phi_k_st: -0.004763184992215718, phi_a_st: 0.1707533014005454, phi_a_sw: 0.16966682023283347, dphi_t_st: 0.05447833910552141, dphi_il: 0.10269138276300674, dphi_k_st: -0.07433904660223407, dphi_a_st: 0.030463081163862378, dphi_a_sw: 0.030429476567108687, bias: -0.40649647915414244}
      swing_ankle: {phi_a_sw: 0.02324140603726656, dphi_a_sw: 0.1969826536316974, bias: 0.03656053107165472}
      hip_adduction: {phi_a_st: 0.03958236959323442, dphi_a_st: 0.03305754224018349, phi_roll: 0.06953446839628996, phi_yaw: -0.061208424810257456, phi_add: 0.1723609761228921, dphi_roll: 0.37030372838931247, dphi_yaw: 0.1294174021963237, dphi_add: -0.03937504190905531, bias: 0.15486662958111552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9415622366543117, inter_leg: 1.034814142278756, stance_knee: 1.031815523634789, swing_knee: 1.0368025965058338, stance_ankle: 0.9757837976166334, swing_ankle: 0.9224456720745182, hip_adduction: 1.0362800418650127}
    pd_gains:
      upper_body: {kp: 36.728077009915296, kd: 1.0903558765875283}
      inter_leg: {kp: 28.147501864417286, kd: 0.2304113889400461}
      stance_knee: {kp: 39.640984202580945, kd: 1.0810425507215422}
      swing_knee: {kp: 2.6119816357879033, kd: 0.0482388059502664}
      stance_ankle: {kp: 34.32040975545837, kd: 0.4164039799499737}
      swing_ankle: {kp: 6.614082318125725, kd: 0.3955486807011482}
      hip_adduction: {kp: 15.611494962110712, kd: 1.1221857921865712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12525274587119747, phi_a_st: 0.07579796155223034, dphi_b: -0.1650951483035069, dphi_k_st: 0.19063282242663968, dphi_k_sw: 0.0775254926276147, dphi_a_st: -0.010354649089812866, bias: -0.2810823373458336}
      inter_leg: {phi_t_st: 0.18783047413376658, phi_il: -0.07105651984317293, phi_k_st: 0.03756502314342311, phi_k_sw: -0.1300368108502937, phi_a_st: 0.11117927308411547, dphi_il: -0.4361747724070357, bias: 0.786540031520306}
      stance_knee: {phi_k_st: -0.05169383328846703, dphi_k_st: -0.015293099799729905, bias: 0.047864976440118424}
      swing_knee: {phi_k_sw: 0.12700378028222514, dphi_k_sw: 0.033381827668057584, bias: -0.24570274918453142}
      stance_ankle: {phi_b: 0.07284533577077615, phi_k_st: 0.014536338671653437, phi_a_st: 0.14929498790512222, phi_a_sw: 0.14626996902083375, dphi_t_st: 0.062194399901858516, dphi_il: 0.07711971634000801, dphi_k_st: -0.09453737994332459, dphi_a_st: 0.022580874949614766, dphi_a_sw: 0.03739140996784233, bias: -0.39227371622851065}
      swing_ankle: {phi_a_sw: 0.03256397015745636, dphi_a_sw: 0.16384955161184334, bias: 0.029281610389679563}
      hip_adduction: {phi_a_st: 0.04412060960195091, dphi_a_st: 0.011153266919673919, phi_roll: 0.06243049207487119, phi_yaw: -0.08707158409161815, phi_add: 0.16570742842603967, dphi_roll: 0.3335525917746154, dphi_yaw: 0.07357191995485728, dphi_add: -0.009045185845182354, bias: 0.16434462941587347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9526346741595654, inter_leg: 1.0792905573056835, stance_knee: 1.042326485326242, swing_knee: 1.0665906331747435, stance_ankle: 0.950472440950194, swing_ankle: 0.9403702786936725, hip_adduction: 1.0131621200328442}
    pd_gains:
      upper_body: {kp: 36.74390330883673, kd: 1.1203247649898338}
      inter_leg: {kp: 28.164530574838775, kd: 0.2390253381472095}
      stance_knee: {kp: 39.62906539735219, kd: 1.0682567349682788}
      swing_knee: {kp: 2.6236663083895055, kd: 0.02825460976292482}
      stance_ankle: {kp: 34.33208515653355, kd: 0.43507195374175806}
      swing_ankle: {kp: 6.61589615466167, kd: 0.4096749232667167}
      hip_adduction: {kp: 15.663023095594971, kd: 1.1361205756413861}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10643386715852352, phi_a_st: 0.04689239810993272, dphi_b: -0.17452105691669914, dphi_k_st: 0.1717923863154706, dphi_k_sw: 0.07865337856878542, dphi_a_st: 0.031379400272006384, bias: -0.2795852702228536}
      inter_leg: {phi_t_st: 0.19213573109978505, phi_il: -0.10433678529334418, phi_k_st: 0.048738005803435736, phi_k_sw: -0.13052631883135637, phi_a_st: 0.13321307131815485, dphi_il: -0.42456549158272205, bias: 0.8206778217167343}
      stance_knee: {phi_k_st: -0.04401672770425505, dphi_k_st: 0.01188444046712054, bias: 0.040372802700056346}
      swing_knee: {phi_k_sw: 0.12584975188010353, dphi_k_sw: 0.03919348860668165, bias: -0.20186038223380792}
      stance_ankle: {phi_b: 0.10863119525659999, phi_k_st: 0.00872670697124046, phi_a_st: 0.15195677864985987, phi_a_sw: 0.14318616234483295, dphi_t_st: 0.06428076224613151, dphi_il: 0.08605537409829059, dphi_k_st: -0.09433514452056038, dphi_a_st: 0.019406559035024806, dphi_a_sw: 0.03638574869513521, bias: -0.41501227680656294}
      swing_ankle: {phi_a_sw: 0.08458292739268586, dphi_a_sw: 0.19510885176331835, bias: 0.024316765839571687}
      hip_adduction: {phi_a_st: 0.09964574728342195, dphi_a_st: 0.03141085870380798, phi_roll: 0.0564300410987724, phi_yaw: -0.0681625775746843, phi_add: 0.16308596967676786, dphi_roll: 0.4005131646346761, dphi_yaw: 0.07831291831482202, dphi_add: -0.010847106970247763, bias: 0.17199958684787145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9435448092573694, inter_leg: 1.0463243371678101, stance_knee: 1.0100328763639848, swing_knee: 1.0640774401311524, stance_ankle: 0.954760275614078, swing_ankle: 0.9143990027610366, hip_adduction: 1.0442773558411316}
    pd_gains:
      upper_body: {kp: 36.756233441130426, kd: 1.111520730364808}
      inter_leg: {kp: 28.15318116627145, kd: 0.26118356052790287}
      stance_knee: {kp: 39.63685133485612, kd: 1.1234893154245986}
      swing_knee: {kp: 2.577828595896421, kd: 0.0651608222903018}
      stance_ankle: {kp: 34.324825591955765, kd: 0.4194127796460519}
      swing_ankle: {kp: 6.6193824284714715, kd: 0.410586854192033}
      hip_adduction: {kp: 15.64152576384318, kd: 1.1019619639221419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1204723542595508, phi_a_st: 0.06467311940801482, dphi_b: -0.15403137039530665, dphi_k_st: 0.16644695950773872, dphi_k_sw: 0.06651909523687381, dphi_a_st: 0.025618300595837966, bias: -0.2752726929117428}
      inter_leg: {phi_t_st: 0.18840315986534045, phi_il: -0.08004486158756835, phi_k_st: 0.060030192132459775, phi_k_sw: -0.08745799193143725, phi_a_st: 0.1405774607205537, dphi_il: -0.3772045114414888, bias: 0.7918869877314563}
      stance_knee: {phi_k_st: -0.0417823337075168, dphi_k_st: -0.012699357987693657, bias: 0.049371997134723566}
      swing_knee: {phi_k_sw: 0.1478733052382804, dphi_k_sw: 0.06756408876223877, bias: -0.24241520348082998}
      stance_ankle: {phi_b: 0.0848222617356637, phi_k_st: 0.00936292321142794, phi_a_st: 0.15189251886895677, phi_a_sw: 0.17440502480078843, dphi_t_st: 0.06653940461825333, dphi_il: 0.09574362901087853, dphi_k_st: -0.07912920180086204, dphi_a_st: 0.020144316245300657, dphi_a_sw: 0.024638319754315838, bias: -0.43801466410149914}
      swing_ankle: {phi_a_sw: 0.06894581647552092, dphi_a_sw: 0.17816844194990383, bias: 0.013434021866217855}
      hip_adduction: {phi_a_st: 0.0656920613119659, dphi_a_st: 0.03140553044787072, phi_roll: 0.05195565951614904, phi_yaw: -0.07764986333414589, phi_add: 0.17225200894634662, dphi_roll: 0.3480356774530282, dphi_yaw: 0.07271231690134289, dphi_add: -0.028333871482713113, bias: 0.15897649794588678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9305812437154879, inter_leg: 1.0357643194234083, stance_knee: 1.0338899393657324, swing_knee: 1.044184099850172, stance_ankle: 0.9934288175579342, swing_ankle: 0.919881944773382, hip_adduction: 1.041068529266558}
    pd_gains:
      upper_body: {kp: 36.73610188112961, kd: 1.079042098666583}
      inter_leg: {kp: 28.150165711907825, kd: 0.2452723819835252}
      stance_knee: {kp: 39.641986221640956, kd: 1.0898996605255806}
      swing_knee: {kp: 2.618987663020649, kd: 0.053092271212402065}
      stance_ankle: {kp: 34.327186696132294, kd: 0.4197377977925265}
      swing_ankle: {kp: 6.605760954157558, kd: 0.39062312902981894}
      hip_adduction: {kp: 15.625194790340132, kd: 1.1132817769632386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10713498173471261, phi_a_st: 0.05860585588685473, dphi_b: -0.16773550884683527, dphi_k_st: 0.18344796210205078, dphi_k_sw: 0.06455710369286377, dphi_a_st: -0.015444544561556844, bias: -0.2803619629534712}
      inter_leg: {phi_t_st: 0.19151286034553724, phi_il: -0.08195571024875113, phi_k_st: 0.05042745333669348, phi_k_sw: -0.13052569611187675, phi_a_st: 0.11303642718207321, dphi_il: -0.4315897628813986, bias: 0.7930635386239633}
      stance_knee: {phi_k_st: -0.04527696054439876, dphi_k_st: 0.0004098686187872223, bias: 0.049185435217748714}
      swing_knee: {phi_k_sw: 0.12230620564445063, dphi_k_sw: 0.027839524876091315, bias: -0.2390552825482084}
      stance_ankle: {phi_b: 0.06885426572393485, phi_k_st: 0.008078825702000506, phi_a_st: 0.1571318232155293, phi_a_sw: 0.1496593182676137, dphi_t_st: 0.059781766215217566, dphi_il: 0.08401599891924531, dphi_k_st: -0.09606241074967707, dphi_a_st: 0.023230637350740106, dphi_a_sw: 0.04468877367571943, bias: -0.4160772934738622}
      swing_ankle: {phi_a_sw: 0.035796167275929755, dphi_a_sw: 0.152583699102701, bias: 0.02552757837171269}
      hip_adduction: {phi_a_st: 0.041708046920310125, dphi_a_st: 0.020385690728617973, phi_roll: 0.0678677995920513, phi_yaw: -0.08067088748746319, phi_add: 0.18074236252315903, dphi_roll: 0.32898437880994524, dphi_yaw: 0.07858137179994551, dphi_add: -0.007482151714414069, bias: 0.15818566010728166}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9535079242930194, inter_leg: 1.0417465872254073, stance_knee: 1.0369605717223704, swing_knee: 1.0834432097370996, stance_ankle: 0.9487724439470224, swing_ankle: 0.9189449033246171, hip_adduction: 1.052181047339865}
    pd_gains:
      upper_body: {kp: 36.75669619200875, kd: 1.0869070391652174}
      inter_leg: {kp: 28.13781498923402, kd: 0.25824262016583344}
      stance_knee: {kp: 39.603568547400045, kd: 1.125019338853238}
      swing_knee: {kp: 2.629691891639874, kd: 0.030721660500276284}
      stance_ankle: {kp: 34.33725927281194, kd: 0.43995951556921814}
      swing_ankle: {kp: 6.617386824911103, kd: 0.369083561752296}
      hip_adduction: {kp: 15.650599984698758, kd: 1.0948662793373598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1073017318976437, phi_a_st: 0.07150106037965086, dphi_b: -0.17614305606868708, dphi_k_st: 0.17508524475133472, dphi_k_sw: 0.06420650488964366, dphi_a_st: -0.011511547195103028, bias: -0.26617836038743353}
      inter_leg: {phi_t_st: 0.2089258298893248, phi_il: -0.0844810416261518, phi_k_st: 0.05455753459466922, phi_k_sw: -0.09494880305272202, phi_a_st: 0.11676717268748266, dphi_il: -0.375031024400559, bias: 0.7792386658287843}
      stance_knee: {phi_k_st: -0.05403924804347336, dphi_k_st: -0.026434285751764652, bias: 0.06292336193149473}
      swing_knee: {phi_k_sw: 0.16053304743992095, dphi_k_sw: 0.05892306203530912, bias: -0.18882847114695275}
      stance_ankle: {phi_b: 0.07265475564183105, phi_k_st: 0.0012052669381089377, phi_a_st: 0.1201997531351375, phi_a_sw: 0.17122639422403602, dphi_t_st: 0.056880076562247917, dphi_il: 0.08243935514338264, dphi_k_st: -0.07710593690769675, dphi_a_st: 0.03316026111025686, dphi_a_sw: 0.021561744521224554, bias: -0.44042350115125994}
      swing_ankle: {phi_a_sw: 0.0636163064153932, dphi_a_sw: 0.184386105533817, bias: 0.01522596382864974}
      hip_adduction: {phi_a_st: 0.06285228120186806, dphi_a_st: 0.02724823899076736, phi_roll: 0.08888959334740924, phi_yaw: -0.07719370557102874, phi_add: 0.18045731763920858, dphi_roll: 0.3921307461129695, dphi_yaw: 0.08024296604224489, dphi_add: -0.034427444725907516, bias: 0.16165277853055898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9362707687981136, inter_leg: 1.040742987639708, stance_knee: 0.9968481493577678, swing_knee: 1.0509080057178155, stance_ankle: 0.9898212381841169, swing_ankle: 0.9177986074458725, hip_adduction: 1.0246056737629499}
    pd_gains:
      upper_body: {kp: 36.736015931418606, kd: 1.0871645066730058}
      inter_leg: {kp: 28.10761521087279, kd: 0.23894035812807218}
      stance_knee: {kp: 39.629083420046264, kd: 1.0828870228849452}
      swing_knee: {kp: 2.6224860719633347, kd: 0.05511839581066211}
      stance_ankle: {kp: 34.282894535653725, kd: 0.4247051244412092}
      swing_ankle: {kp: 6.6607712371694205, kd: 0.35786435412200673}
      hip_adduction: {kp: 15.620430986051685, kd: 1.147741965170977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09570961320651372, phi_a_st: 0.060459590921420295, dphi_b: -0.17208992976191848, dphi_k_st: 0.17380003367992994, dphi_k_sw: 0.08365685114323318, dphi_a_st: 0.033522642743944786, bias: -0.27938591668484347}
      inter_leg: {phi_t_st: 0.20551438193097996, phi_il: -0.06903978902818107, phi_k_st: 0.0505767449059574, phi_k_sw: -0.1325963585302594, phi_a_st: 0.16443815340457088, dphi_il: -0.42419471604543185, bias: 0.796874910164526}
      stance_knee: {phi_k_st: -0.03540689764413009, dphi_k_st: -0.01381326438474467, bias: 0.052184786481508934}
      swing_knee: {phi_k_sw: 0.1725816133198647, dphi_k_sw: 0.020871541445876954, bias: -0.2433794357642564}
      stance_ankle: {phi_b: 0.08749345723719235, phi_k_st: 0.018165634347302954, phi_a_st: 0.14834334097034585, phi_a_sw: 0.1448182689192536, dphi_t_st: 0.06760305431810013, dphi_il: 0.08675081466698645, dphi_k_st: -0.07732851433755455, dphi_a_st: 0.02335444706325806, dphi_a_sw: 0.03768442303473056, bias: -0.41742121157842216}
      swing_ankle: {phi_a_sw: 0.05840814505916294, dphi_a_sw: 0.1819625343091534, bias: 0.022149431665555018}
      hip_adduction: {phi_a_st: 0.064257139663847, dphi_a_st: 0.0488857314854702, phi_roll: 0.061347113570320765, phi_yaw: -0.08652440454041173, phi_add: 0.17425889159010555, dphi_roll: 0.3992702731465668, dphi_yaw: 0.0796567182851913, dphi_add: -0.01857845987715223, bias: 0.15343916510928268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432606399847404, inter_leg: 1.070930796688414, stance_knee: 0.9923169371601586, swing_knee: 1.0623603351037445, stance_ankle: 0.954786536180518, swing_ankle: 0.9244538100458123, hip_adduction: 1.0660027873480116}
    pd_gains:
      upper_body: {kp: 36.75158565776631, kd: 1.1229000749552354}
      inter_leg: {kp: 28.161775874326032, kd: 0.2540623192242559}
      stance_knee: {kp: 39.59877099796207, kd: 1.073772913704931}
      swing_knee: {kp: 2.5990663436878116, kd: 0.03569512190881084}
      stance_ankle: {kp: 34.32485075616801, kd: 0.4313636862464638}
      swing_ankle: {kp: 6.611080143928491, kd: 0.41381307421156954}
      hip_adduction: {kp: 15.582729322407618, kd: 1.107771317914324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14310484575757948, phi_a_st: 0.0526793085381053, dphi_b: -0.16896331406118614, dphi_k_st: 0.17885640349941684, dphi_k_sw: 0.07673959999496606, dphi_a_st: 0.03001121450382708, bias: -0.24103915793143568}
      inter_leg: {phi_t_st: 0.18611897768030886, phi_il: -0.06955027243020724, phi_k_st: 0.04225946472910567, phi_k_sw: -0.1267067376125616, phi_a_st: 0.1453619949162655, dphi_il: -0.4084869500442047, bias: 0.8056065152570663}
      stance_knee: {phi_k_st: -0.04395583421383625, dphi_k_st: -0.023204113693800738, bias: 0.07803423782908943}
      swing_knee: {phi_k_sw: 0.16602171473525196, dphi_k_sw: -0.011030623230778578, bias: -0.170326895982982}
      stance_ankle: {phi_b: 0.10657530956257644, phi_k_st: 0.0036997297666326503, phi_a_st: 0.17018253843941022, phi_a_sw: 0.16978105767596313, dphi_t_st: 0.05478782641438869, dphi_il: 0.09843495300651581, dphi_k_st: -0.10213609108926056, dphi_a_st: 0.02266052338784234, dphi_a_sw: 0.02063985448322715, bias: -0.4111063576017717}
      swing_ankle: {phi_a_sw: 0.02250365046222899, dphi_a_sw: 0.1933796225730635, bias: 0.027939953480438692}
      hip_adduction: {phi_a_st: 0.0758383296825409, dphi_a_st: 0.02880255986597583, phi_roll: 0.0662329007536299, phi_yaw: -0.06650317074292969, phi_add: 0.1572213472619221, dphi_roll: 0.3640944367413128, dphi_yaw: 0.06722860233677921, dphi_add: -0.04074938095649058, bias: 0.17393291483926274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372059029600717, inter_leg: 1.0627032317225613, stance_knee: 0.9883392017933162, swing_knee: 1.0518316574075368, stance_ankle: 1.0054924454979202, swing_ankle: 0.9203154945981185, hip_adduction: 1.019031859245182}
    pd_gains:
      upper_body: {kp: 36.736199794866835, kd: 1.0818098660826863}
      inter_leg: {kp: 28.15613721826875, kd: 0.2443998268013996}
      stance_knee: {kp: 39.66088816337275, kd: 1.0876539069180278}
      swing_knee: {kp: 2.5549171617941564, kd: 0.055058504533872586}
      stance_ankle: {kp: 34.27993861642555, kd: 0.42912233488207824}
      swing_ankle: {kp: 6.655859927906655, kd: 0.365924874890086}
      hip_adduction: {kp: 15.6702774792347, kd: 1.152313584384355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11162935020151726, phi_a_st: 0.06937425478078996, dphi_b: -0.17312687643600472, dphi_k_st: 0.15643857086226567, dphi_k_sw: 0.07720668305450469, dphi_a_st: 0.03387861475453898, bias: -0.28347490811705517}
      inter_leg: {phi_t_st: 0.22062040306717973, phi_il: -0.07553862765351543, phi_k_st: 0.05430917719401235, phi_k_sw: -0.12054582448879839, phi_a_st: 0.110984815777552, dphi_il: -0.3970034249587652, bias: 0.7919660713976219}
      stance_knee: {phi_k_st: -0.042505594603093916, dphi_k_st: -0.015347579850653636, bias: 0.03629630626365221}
      swing_knee: {phi_k_sw: 0.12374588816531472, dphi_k_sw: 0.01861714458542275, bias: -0.1771870654856674}
      stance_ankle: {phi_b: 0.1069944909546877, phi_k_st: -0.0009819422238088573, phi_a_st: 0.1680855367943034, phi_a_sw: 0.15070301078527681, dphi_t_st: 0.06015562541502094, dphi_il: 0.089499209396409, dphi_k_st: -0.09528116410082492, dphi_a_st: 0.033625563170434664, dphi_a_sw: 0.03261050540515211, bias: -0.4081736088424194}
      swing_ankle: {phi_a_sw: 0.07034461253543313, dphi_a_sw: 0.18336349430502813, bias: 0.02390849463151314}
      hip_adduction: {phi_a_st: 0.06504355787453484, dphi_a_st: 0.051846154089461645, phi_roll: 0.05465479110153708, phi_yaw: -0.07244822316881955, phi_add: 0.15441343049783604, dphi_roll: 0.38789704299069366, dphi_yaw: 0.05983991201752651, dphi_add: 0.02793558550005084, bias: 0.18062790784770633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430666311832829, inter_leg: 1.0565858464015565, stance_knee: 1.037193987506324, swing_knee: 1.0378713084720623, stance_ankle: 0.9750773366636324, swing_ankle: 0.9307493539138189, hip_adduction: 1.0243959365432063}
    pd_gains:
      upper_body: {kp: 36.7367235569424, kd: 1.118573941567354}
      inter_leg: {kp: 28.15817627314551, kd: 0.24151955944414294}
      stance_knee: {kp: 39.62855874882034, kd: 1.063370981519055}
      swing_knee: {kp: 2.6310759167634283, kd: 0.05082441406245629}
      stance_ankle: {kp: 34.32793022089084, kd: 0.44032217110461985}
      swing_ankle: {kp: 6.6121735933261, kd: 0.4100724405032733}
      hip_adduction: {kp: 15.659174847843989, kd: 1.1017677125872174}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10192628648668309, phi_a_st: 0.04201598678232786, dphi_b: -0.1771224386084897, dphi_k_st: 0.18214118900224327, dphi_k_sw: 0.07577071202670596, dphi_a_st: 0.03654677475765394, bias: -0.27220436506562984}
      inter_leg: {phi_t_st: 0.18775422248209694, phi_il: -0.10439088311525437, phi_k_st: 0.04924177264885275, phi_k_sw: -0.12372078666785775, phi_a_st: 0.12577958376964973, dphi_il: -0.4220224856726254, bias: 0.7765582604391666}
      stance_knee: {phi_k_st: -0.05940619828136892, dphi_k_st: 0.007964790615130658, bias: 0.04033226924828551}
      swing_knee: {phi_k_sw: 0.11750703179874276, dphi_k_sw: -0.018068077994478453, bias: -0.2336113662919037}
      stance_ankle: {phi_b: 0.10526471393352206, phi_k_st: 0.008353976261583008, phi_a_st: 0.15152780661633708, phi_a_sw: 0.1446499777579502, dphi_t_st: 0.06226537997681461, dphi_il: 0.08574052750129771, dphi_k_st: -0.09856866364698083, dphi_a_st: 0.013161208330636977, dphi_a_sw: 0.03287724956478548, bias: -0.4110828068065407}
      swing_ankle: {phi_a_sw: 0.08269701366440248, dphi_a_sw: 0.1916548210998674, bias: 0.005527266995056873}
      hip_adduction: {phi_a_st: 0.07645205802304782, dphi_a_st: 0.021663397945933475, phi_roll: 0.070470955622545, phi_yaw: -0.09511181890445415, phi_add: 0.16660729289505463, dphi_roll: 0.39039076547884843, dphi_yaw: 0.07796771253917484, dphi_add: -0.019015050422532032, bias: 0.16390297899683512}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9578503941664703, inter_leg: 1.075377698751281, stance_knee: 1.0259314549214762, swing_knee: 1.0612663431412932, stance_ankle: 0.9867381431907501, swing_ankle: 0.9288339211482876, hip_adduction: 1.0183174680691875}
    pd_gains:
      upper_body: {kp: 36.77550854341749, kd: 1.0962611296837526}
      inter_leg: {kp: 28.145856341284276, kd: 0.25335994334651374}
      stance_knee: {kp: 39.61272896614725, kd: 1.0759108902909733}
      swing_knee: {kp: 2.6158949537303897, kd: 0.03031927416967563}
      stance_ankle: {kp: 34.31696425261084, kd: 0.4430725391380345}
      swing_ankle: {kp: 6.617478892127543, kd: 0.3975969731262819}
      hip_adduction: {kp: 15.57737584868188, kd: 1.1545093679130853}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13722838541721763, phi_a_st: 0.06106473767237705, dphi_b: -0.16721237996063978, dphi_k_st: 0.17591785739948307, dphi_k_sw: 0.07259514967652757, dphi_a_st: 0.04483183195000203, bias: -0.28364738549625984}
      inter_leg: {phi_t_st: 0.19201217943004917, phi_il: -0.07344830703007513, phi_k_st: 0.052111076230343646, phi_k_sw: -0.12305256272319605, phi_a_st: 0.15188909012096813, dphi_il: -0.43670191187056434, bias: 0.8065992655858396}
      stance_knee: {phi_k_st: -0.05603336778098333, dphi_k_st: 0.00015997383959060092, bias: 0.04637598467728645}
      swing_knee: {phi_k_sw: 0.14396957191580287, dphi_k_sw: 0.030411382766844748, bias: -0.17262005211704523}
      stance_ankle: {phi_b: 0.08362041122956132, phi_k_st: -0.0005323800115442567, phi_a_st: 0.1635667969256855, phi_a_sw: 0.16704255641881682, dphi_t_st: 0.07439747056546614, dphi_il: 0.09486987565210257, dphi_k_st: -0.09850722712900664, dphi_a_st: 0.01838144631847369, dphi_a_sw: 0.03068007400539896, bias: -0.4075496980271388}
      swing_ankle: {phi_a_sw: 0.04340533377546761, dphi_a_sw: 0.20252718183539617, bias: 0.03329860746867123}
      hip_adduction: {phi_a_st: 0.040979267329799805, dphi_a_st: 0.07834521155946023, phi_roll: 0.06818811130723684, phi_yaw: -0.05841591056478389, phi_add: 0.168232421634664, dphi_roll: 0.3514644038700783, dphi_yaw: 0.06054496478785688, dphi_add: -0.020801837760225178, bias: 0.17025824523735283}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440018279381912, inter_leg: 1.0728441763222627, stance_knee: 0.9769591791306711, swing_knee: 1.076628190292242, stance_ankle: 0.9802672956501958, swing_ankle: 0.9374064650095774, hip_adduction: 1.0184747329132169}
    pd_gains:
      upper_body: {kp: 36.77990643391108, kd: 1.0930187953730137}
      inter_leg: {kp: 28.08696382606737, kd: 0.23781774105387435}
      stance_knee: {kp: 39.66592523830838, kd: 1.1200882114214155}
      swing_knee: {kp: 2.6268934005087266, kd: 0.04886149099111133}
      stance_ankle: {kp: 34.30043909603851, kd: 0.41523896679432803}
      swing_ankle: {kp: 6.6473834295283805, kd: 0.38949410241445503}
      hip_adduction: {kp: 15.600719105771761, kd: 1.1042848455578462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1269578042689964, phi_a_st: 0.07551074424068716, dphi_b: -0.16600498961978308, dphi_k_st: 0.1488919091834133, dphi_k_sw: 0.07361723903774924, dphi_a_st: 0.05681970587072324, bias: -0.24491552364844835}
      inter_leg: {phi_t_st: 0.1774185774144577, phi_il: -0.0724050569696474, phi_k_st: 0.04181946624057373, phi_k_sw: -0.1278375263025418, phi_a_st: 0.14395156672282933, dphi_il: -0.4284095408749617, bias: 0.7816260723492418}
      stance_knee: {phi_k_st: -0.039464546484770616, dphi_k_st: 0.023205425871135214, bias: 0.041883561111051876}
      swing_knee: {phi_k_sw: 0.16550016180426164, dphi_k_sw: 0.03064717841509949, bias: -0.16872386446768456}
      stance_ankle: {phi_b: 0.08913877214871353, phi_k_st: 0.018021665902742047, phi_a_st: 0.17239787784215765, phi_a_sw: 0.15494236804790584, dphi_t_st: 0.07893728117621343, dphi_il: 0.07838260324924802, dphi_k_st: -0.09609216084887061, dphi_a_st: 0.01615669277589235, dphi_a_sw: 0.022343584282235825, bias: -0.41164445965369156}
      swing_ankle: {phi_a_sw: 0.07546689519894662, dphi_a_sw: 0.13693217973830338, bias: 0.02558866068653874}
      hip_adduction: {phi_a_st: 0.10677099357977107, dphi_a_st: 0.01804265645304679, phi_roll: 0.03857585796377237, phi_yaw: -0.053906291269029225, phi_add: 0.14952245970632005, dphi_roll: 0.4033015833090441, dphi_yaw: 0.06144509884489328, dphi_add: -0.031496854148610594, bias: 0.1767710974353218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333540777342133, inter_leg: 1.0571861661419855, stance_knee: 0.9905203039500665, swing_knee: 1.0726997445720574, stance_ankle: 0.9842401402045312, swing_ankle: 0.9271293178486537, hip_adduction: 1.0147930949577546}
    pd_gains:
      upper_body: {kp: 36.734904164512656, kd: 1.0796187575961733}
      inter_leg: {kp: 28.10537757784591, kd: 0.23449273557457137}
      stance_knee: {kp: 39.66650340246512, kd: 1.0817044229465949}
      swing_knee: {kp: 2.612979753254927, kd: 0.06253350373804786}
      stance_ankle: {kp: 34.331968891784264, kd: 0.42415034845990607}
      swing_ankle: {kp: 6.615491304146676, kd: 0.3645391857854782}
      hip_adduction: {kp: 15.607143637842547, kd: 1.1553284218148263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10330597635090075, phi_a_st: 0.07485963264999543, dphi_b: -0.15085011487211186, dphi_k_st: 0.17657907219308785, dphi_k_sw: 0.08563593473334663, dphi_a_st: 0.026771773489129996, bias: -0.2878787362988197}
      inter_leg: {phi_t_st: 0.19173958187561943, phi_il: -0.08408616634993797, phi_k_st: 0.05772467901551876, phi_k_sw: -0.13984534388131334, phi_a_st: 0.15835024331137554, dphi_il: -0.3951979453207465, bias: 0.8013857572110674}
      stance_knee: {phi_k_st: -0.04812034049416376, dphi_k_st: -0.003739298891026561, bias: 0.031517983625168694}
      swing_knee: {phi_k_sw: 0.13547645359241647, dphi_k_sw: 0.02785462632133008, bias: -0.19930719432537422}
      stance_ankle: {phi_b: 0.08753415644753526, phi_k_st: 0.012045803545070437, phi_a_st: 0.15899961934439444, phi_a_sw: 0.15058780653976897, dphi_t_st: 0.05327413165738657, dphi_il: 0.10070132823462798, dphi_k_st: -0.09649251089798588, dphi_a_st: 0.018503987845727217, dphi_a_sw: 0.026020453985593467, bias: -0.4116397163405764}
      swing_ankle: {phi_a_sw: 0.04316439543903195, dphi_a_sw: 0.18893600179613088, bias: 0.010965416492140298}
      hip_adduction: {phi_a_st: 0.04240979478116504, dphi_a_st: 0.057676512748288875, phi_roll: 0.05296908398932057, phi_yaw: -0.09193219301436661, phi_add: 0.16156868098732102, dphi_roll: 0.3769223670513197, dphi_yaw: 0.06656653804046463, dphi_add: 0.00969492694135139, bias: 0.16608060481585313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9176079406404609, inter_leg: 1.0474517620964805, stance_knee: 1.0190346110838864, swing_knee: 1.0543087851621915, stance_ankle: 0.9605328067170003, swing_ankle: 0.9270631979498105, hip_adduction: 1.043261364714014}
    pd_gains:
      upper_body: {kp: 36.738945332644136, kd: 1.115960673618681}
      inter_leg: {kp: 28.148681257854548, kd: 0.23107949885975504}
      stance_knee: {kp: 39.61327552307223, kd: 1.0768374895856454}
      swing_knee: {kp: 2.5722628634755242, kd: 0.03824649328735734}
      stance_ankle: {kp: 34.314616917111124, kd: 0.44168592754371716}
      swing_ankle: {kp: 6.606672387074402, kd: 0.4110325147385397}
      hip_adduction: {kp: 15.645608725872284, kd: 1.108797925219028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11850802190854559, phi_a_st: 0.04896011036135972, dphi_b: -0.16219473762372766, dphi_k_st: 0.16845120865605923, dphi_k_sw: 0.08051082520353539, dphi_a_st: 0.04138813920582832, bias: -0.2669880176124413}
      inter_leg: {phi_t_st: 0.1993264983016501, phi_il: -0.09539744083536948, phi_k_st: 0.05805441827709784, phi_k_sw: -0.10775047480905964, phi_a_st: 0.13265413836141784, dphi_il: -0.4327570324337089, bias: 0.7994844432406932}
      stance_knee: {phi_k_st: -0.06547073470380017, dphi_k_st: -0.028921817340515847, bias: 0.05038828537986744}
      swing_knee: {phi_k_sw: 0.1368404401248469, dphi_k_sw: 0.01084590035268299, bias: -0.17201590878295747}
      stance_ankle: {phi_b: 0.08442282324514355, phi_k_st: -0.010858434621314502, phi_a_st: 0.1591073193838078, phi_a_sw: 0.16730443234964684, dphi_t_st: 0.06386237556070679, dphi_il: 0.10131762301111906, dphi_k_st: -0.10554733913366583, dphi_a_st: 0.010152653741992416, dphi_a_sw: 0.04279155666555364, bias: -0.4036389401457565}
      swing_ankle: {phi_a_sw: 0.022884758487865826, dphi_a_sw: 0.18752626915053935, bias: 0.028424376589454587}
      hip_adduction: {phi_a_st: 0.08098265666255576, dphi_a_st: 0.03873951437437972, phi_roll: 0.08164694232657012, phi_yaw: -0.06433439376530219, phi_add: 0.1509556846866652, dphi_roll: 0.3508470179243492, dphi_yaw: 0.07162991745100998, dphi_add: -0.04506832291375416, bias: 0.17022310040203653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9739384414932821, inter_leg: 1.0651722368527616, stance_knee: 0.9776982725690727, swing_knee: 1.0565651570502559, stance_ankle: 1.0163552963675626, swing_ankle: 0.9446232520063615, hip_adduction: 1.045789782442673}
    pd_gains:
      upper_body: {kp: 36.72541304785825, kd: 1.0856576647031442}
      inter_leg: {kp: 28.15468833858284, kd: 0.2711041659446113}
      stance_knee: {kp: 39.63950583183091, kd: 1.1117980156889016}
      swing_knee: {kp: 2.6278209138754414, kd: 0.04346264971519902}
      stance_ankle: {kp: 34.32360253168394, kd: 0.44041979302486073}
      swing_ankle: {kp: 6.6894600865694, kd: 0.4132314837385017}
      hip_adduction: {kp: 15.671041792266564, kd: 1.1070523827930445}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0915940391726923, phi_a_st: 0.08275836022799786, dphi_b: -0.19943162229192068, dphi_k_st: 0.15796196006346885, dphi_k_sw: 0.08118259086879155, dphi_a_st: 0.014575054200864941, bias: -0.27024404799174156}
      inter_leg: {phi_t_st: 0.2124585399560369, phi_il: -0.1021960866874782, phi_k_st: 0.061909291964242864, phi_k_sw: -0.11497284358449718, phi_a_st: 0.10315869783271318, dphi_il: -0.3948986468843523, bias: 0.7943666792747792}
      stance_knee: {phi_k_st: -0.03405752924497119, dphi_k_st: -0.01124988800633043, bias: 0.04990967319905546}
      swing_knee: {phi_k_sw: 0.12326321194685817, dphi_k_sw: 0.018343404261129424, bias: -0.17964518158965098}
      stance_ankle: {phi_b: 0.10738901292025212, phi_k_st: -0.0007442308148473487, phi_a_st: 0.14868305325488826, phi_a_sw: 0.15131154617020054, dphi_t_st: 0.061354723310890605, dphi_il: 0.106176753472007, dphi_k_st: -0.1339754786840762, dphi_a_st: 0.030250117427658086, dphi_a_sw: 0.030592096148785573, bias: -0.4062333561208086}
      swing_ankle: {phi_a_sw: 0.06553163811109942, dphi_a_sw: 0.16939379185519157, bias: 0.03264775179602878}
      hip_adduction: {phi_a_st: 0.036546685979648566, dphi_a_st: 0.05979104976028932, phi_roll: 0.05112002743737561, phi_yaw: -0.07539803922282458, phi_add: 0.1599096987110813, dphi_roll: 0.37628689977306246, dphi_yaw: 0.06423513588333962, dphi_add: 0.03535285608572183, bias: 0.1777996161960663}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426471414879647, inter_leg: 1.0659931339565245, stance_knee: 1.0122387341131063, swing_knee: 1.04514887642929, stance_ankle: 0.9515871525038933, swing_ankle: 0.9388198088297917, hip_adduction: 1.0462912010827938}
    pd_gains:
      upper_body: {kp: 36.727043343522276, kd: 1.088907094014781}
      inter_leg: {kp: 28.147288722212846, kd: 0.2569681028510502}
      stance_knee: {kp: 39.62523944655943, kd: 1.1211119167015868}
      swing_knee: {kp: 2.626500171707871, kd: 0.03651107647068763}
      stance_ankle: {kp: 34.31019569090813, kd: 0.43677819550676306}
      swing_ankle: {kp: 6.689021983231609, kd: 0.41057376919930055}
      hip_adduction: {kp: 15.64514682678853, kd: 1.1010555947208647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09929011262378096, phi_a_st: 0.06858090142771492, dphi_b: -0.1853283806629108, dphi_k_st: 0.16029490012932499, dphi_k_sw: 0.07835766061934492, dphi_a_st: -0.0033421717720091013, bias: -0.2694150204334247}
      inter_leg: {phi_t_st: 0.2144140150027946, phi_il: -0.07540153716402004, phi_k_st: 0.05253377703556804, phi_k_sw: -0.0863774087127249, phi_a_st: 0.1252355673709285, dphi_il: -0.3904503126774747, bias: 0.7819774158892224}
      stance_knee: {phi_k_st: -0.04679928707956511, dphi_k_st: -0.0033948830111135285, bias: 0.04055935904001836}
      swing_knee: {phi_k_sw: 0.14324705986841016, dphi_k_sw: 0.029979202411870905, bias: -0.246552322010169}
      stance_ankle: {phi_b: 0.09234481923365057, phi_k_st: 0.010424504126194379, phi_a_st: 0.12000132153439275, phi_a_sw: 0.1426288186076977, dphi_t_st: 0.06700671542008108, dphi_il: 0.10060010432419166, dphi_k_st: -0.07714814679948064, dphi_a_st: 0.023016746783849597, dphi_a_sw: 0.01999081160186639, bias: -0.4093874889160455}
      swing_ankle: {phi_a_sw: 0.057551991259794336, dphi_a_sw: 0.15630522152583867, bias: 0.018152955791717135}
      hip_adduction: {phi_a_st: 0.07357884438632818, dphi_a_st: 0.05882620478498521, phi_roll: 0.046270329527777876, phi_yaw: -0.06983322616012486, phi_add: 0.1654404816172538, dphi_roll: 0.3911577874036821, dphi_yaw: 0.058128821269036166, dphi_add: 0.018837670351154814, bias: 0.16264352159680046}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936071837704827, inter_leg: 1.0575736979015755, stance_knee: 0.989181731794578, swing_knee: 1.07062068886856, stance_ankle: 0.9628852355926717, swing_ankle: 0.9459999754689197, hip_adduction: 1.010787459930737}
    pd_gains:
      upper_body: {kp: 36.762374476996825, kd: 1.0906614392979292}
      inter_leg: {kp: 28.180549241648237, kd: 0.2633970563279225}
      stance_knee: {kp: 39.60200174856185, kd: 1.0790794018260361}
      swing_knee: {kp: 2.6213843776683885, kd: 0.03584810154386534}
      stance_ankle: {kp: 34.300928044573425, kd: 0.4191474663888291}
      swing_ankle: {kp: 6.699717212410001, kd: 0.40773622932942316}
      hip_adduction: {kp: 15.663265265330388, kd: 1.1175679978503357}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09715458184481482, phi_a_st: 0.0581978300659214, dphi_b: -0.21009725792900477, dphi_k_st: 0.15977851765829926, dphi_k_sw: 0.06174512159036344, dphi_a_st: 0.0033070860359883975, bias: -0.26110804629653434}
      inter_leg: {phi_t_st: 0.22484446685757223, phi_il: -0.11030166724614272, phi_k_st: 0.05051063840794343, phi_k_sw: -0.1292530559251424, phi_a_st: 0.1626709544375893, dphi_il: -0.4276200656251388, bias: 0.778774723009447}
      stance_knee: {phi_k_st: -0.05820499603952582, dphi_k_st: -0.04228424924854712, bias: 0.06013234115610216}
      swing_knee: {phi_k_sw: 0.1267055986612113, dphi_k_sw: 0.023912461103316705, bias: -0.16168985635252003}
      stance_ankle: {phi_b: 0.11465473625262336, phi_k_st: -0.0017350467207693048, phi_a_st: 0.1488770497993301, phi_a_sw: 0.11861518172600899, dphi_t_st: 0.05848451566876758, dphi_il: 0.08855816255810318, dphi_k_st: -0.0872048191701452, dphi_a_st: 0.019060061709215877, dphi_a_sw: 0.03581819400074143, bias: -0.3836035667033431}
      swing_ankle: {phi_a_sw: 0.06885763464776562, dphi_a_sw: 0.18966936138313728, bias: 0.029091800770144623}
      hip_adduction: {phi_a_st: 0.04155153467192398, dphi_a_st: 0.04612683880809259, phi_roll: 0.05284777104480397, phi_yaw: -0.09211422107662719, phi_add: 0.14236531281952514, dphi_roll: 0.3568763124904782, dphi_yaw: 0.0722983754091723, dphi_add: 0.020984624830580813, bias: 0.14124883099035584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.945657311680931, inter_leg: 1.042739365008094, stance_knee: 1.043781316806788, swing_knee: 1.0802540026644352, stance_ankle: 0.9511739651435656, swing_ankle: 0.9185792953269958, hip_adduction: 1.0511052838487966}
    pd_gains:
      upper_body: {kp: 36.760428044897225, kd: 1.0946866080739546}
      inter_leg: {kp: 28.15573506106386, kd: 0.2511515662384654}
      stance_knee: {kp: 39.61712873674505, kd: 1.0694733016530935}
      swing_knee: {kp: 2.6291281136715177, kd: 0.03267227957589163}
      stance_ankle: {kp: 34.31333201273294, kd: 0.4088068347092851}
      swing_ankle: {kp: 6.626115867756645, kd: 0.3670566928545909}
      hip_adduction: {kp: 15.60893792888246, kd: 1.1223685758583937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12205432194485348, phi_a_st: 0.06550185089210554, dphi_b: -0.16112463761109405, dphi_k_st: 0.16144136820182559, dphi_k_sw: 0.07239288032073778, dphi_a_st: 0.03415828241365275, bias: -0.26550109956782075}
      inter_leg: {phi_t_st: 0.21522335549180716, phi_il: -0.08677765471588003, phi_k_st: 0.047844232024988734, phi_k_sw: -0.12347401114169815, phi_a_st: 0.14803496887482265, dphi_il: -0.43827933317165024, bias: 0.7795944204939222}
      stance_knee: {phi_k_st: -0.05872848876895643, dphi_k_st: -0.03058596531190863, bias: 0.07024728039402507}
      swing_knee: {phi_k_sw: 0.1527072898428135, dphi_k_sw: 0.0645679582007161, bias: -0.2549249377750007}
      stance_ankle: {phi_b: 0.08084922551192132, phi_k_st: -0.0003903527161777335, phi_a_st: 0.11919580440147338, phi_a_sw: 0.14317986140143313, dphi_t_st: 0.05724785573583863, dphi_il: 0.09229553636541327, dphi_k_st: -0.07242959380897142, dphi_a_st: 0.04529299812135203, dphi_a_sw: 0.02220230147087909, bias: -0.4185230832430897}
      swing_ankle: {phi_a_sw: 0.006527671100240204, dphi_a_sw: 0.18357606489625386, bias: 0.027414934218420596}
      hip_adduction: {phi_a_st: 0.06492404854477901, dphi_a_st: 0.027921591439141063, phi_roll: 0.04165804981960069, phi_yaw: -0.07989265806149919, phi_add: 0.1827698236189359, dphi_roll: 0.39274398796477666, dphi_yaw: 0.0761583232020353, dphi_add: -0.031232235974809043, bias: 0.165676791887809}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.958318507870838, inter_leg: 1.0479125401948726, stance_knee: 1.015810494869783, swing_knee: 1.054780417723726, stance_ankle: 0.9597126014924231, swing_ankle: 0.9230580377170469, hip_adduction: 1.0556805282125985}
    pd_gains:
      upper_body: {kp: 36.769677973706, kd: 1.1151917082479257}
      inter_leg: {kp: 28.16133394675084, kd: 0.22939474967439966}
      stance_knee: {kp: 39.60928672528199, kd: 1.0693533656559064}
      swing_knee: {kp: 2.5572707943502286, kd: 0.04893438191824094}
      stance_ankle: {kp: 34.33435115552598, kd: 0.4379014538179158}
      swing_ankle: {kp: 6.606886367381936, kd: 0.4106513841967125}
      hip_adduction: {kp: 15.608047384712002, kd: 1.1524222260951753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11557050774874354, phi_a_st: 0.06302723715969098, dphi_b: -0.16381985182821204, dphi_k_st: 0.14007058411911577, dphi_k_sw: 0.07733034013233181, dphi_a_st: 0.046074018657300195, bias: -0.2645244304446213}
      inter_leg: {phi_t_st: 0.20526810834046796, phi_il: -0.0748690892265354, phi_k_st: 0.04639074411486889, phi_k_sw: -0.09568215048573361, phi_a_st: 0.12974316890618817, dphi_il: -0.4302483262356763, bias: 0.8007854005760509}
      stance_knee: {phi_k_st: -0.047777940046712666, dphi_k_st: 0.01875285401537017, bias: 0.039774481111461035}
      swing_knee: {phi_k_sw: 0.14599886308526663, dphi_k_sw: 0.03474077156055627, bias: -0.17612985521547814}
      stance_ankle: {phi_b: 0.07594367960447933, phi_k_st: -0.005866859399866491, phi_a_st: 0.1519880043794676, phi_a_sw: 0.13338203548585806, dphi_t_st: 0.06614910296227126, dphi_il: 0.10065245579323988, dphi_k_st: -0.10015129053938968, dphi_a_st: 0.016492931512666714, dphi_a_sw: 0.024540396819050264, bias: -0.41298113507431505}
      swing_ankle: {phi_a_sw: 0.0797403418586933, dphi_a_sw: 0.1413633235370368, bias: 0.0014580148674143457}
      hip_adduction: {phi_a_st: 0.10286522138068617, dphi_a_st: 0.08283772301541578, phi_roll: 0.0462383892883374, phi_yaw: -0.06691794292516251, phi_add: 0.17465298768805232, dphi_roll: 0.4032689927583221, dphi_yaw: 0.06740178986250794, dphi_add: -0.035071583928227006, bias: 0.17455485707608295}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9470915908209215, inter_leg: 1.0689853996273426, stance_knee: 1.0497941609908896, swing_knee: 1.0553204973858672, stance_ankle: 0.9966486900550907, swing_ankle: 0.9294743077034837, hip_adduction: 1.0276659717861236}
    pd_gains:
      upper_body: {kp: 36.727847786643686, kd: 1.0869362270630836}
      inter_leg: {kp: 28.14532581712624, kd: 0.24202449867248396}
      stance_knee: {kp: 39.64600814059113, kd: 1.102630720744837}
      swing_knee: {kp: 2.553330890894057, kd: 0.05124461167410379}
      stance_ankle: {kp: 34.314090333674024, kd: 0.44082257019831733}
      swing_ankle: {kp: 6.685314619678517, kd: 0.3766843436877287}
      hip_adduction: {kp: 15.596507236572576, kd: 1.159463583371828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11671944727878325, phi_a_st: 0.05975951176036845, dphi_b: -0.16673581587016278, dphi_k_st: 0.16276325624998614, dphi_k_sw: 0.07666765974050278, dphi_a_st: 0.0517133849228301, bias: -0.28304029973454636}
      inter_leg: {phi_t_st: 0.21956768639696836, phi_il: -0.07456108059560046, phi_k_st: 0.05166148732652251, phi_k_sw: -0.11661689488223048, phi_a_st: 0.13123223049791874, dphi_il: -0.43430667574433723, bias: 0.8087679171718906}
      stance_knee: {phi_k_st: -0.03926696115221579, dphi_k_st: -0.012188636565071662, bias: 0.03940411268766671}
      swing_knee: {phi_k_sw: 0.1346870818681356, dphi_k_sw: 0.0325596103804703, bias: -0.19656490761998455}
      stance_ankle: {phi_b: 0.083845492480285, phi_k_st: -0.004794473830755694, phi_a_st: 0.15309067765075443, phi_a_sw: 0.1298096360372121, dphi_t_st: 0.055516640840752064, dphi_il: 0.10303178545088834, dphi_k_st: -0.14104653009209267, dphi_a_st: 0.03584595188776664, dphi_a_sw: 0.03101135839237646, bias: -0.39693976071524784}
      swing_ankle: {phi_a_sw: 0.045427439809583955, dphi_a_sw: 0.13732963474545856, bias: 0.021834416580702953}
      hip_adduction: {phi_a_st: 0.021393748879404387, dphi_a_st: 0.06488812791755491, phi_roll: 0.040238794737979464, phi_yaw: -0.06477238338851268, phi_add: 0.1939212705594547, dphi_roll: 0.3473439180200126, dphi_yaw: 0.13646602024227114, dphi_add: 0.008881326051597173, bias: 0.17422283963279073}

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
    learning_rates: {upper_body: 0.959236902891218, inter_leg: 1.0568644272035068, stance_knee: 1.0376756055990528, swing_knee: 1.0400711475600815, stance_ankle: 1.0008427289659916, swing_ankle: 0.9301208660257227, hip_adduction: 1.0289483826684365}
    pd_gains:
      upper_body: {kp: 36.76647332544544, kd: 1.1125663852139407}
      inter_leg: {kp: 28.117089490865883, kd: 0.24678049616263747}
      stance_knee: {kp: 39.6253183297739, kd: 1.1008754085916335}
      swing_knee: {kp: 2.6363221756226873, kd: 0.05571433788189917}
      stance_ankle: {kp: 34.332122925577075, kd: 0.4448263481326167}
      swing_ankle: {kp: 6.61026243007384, kd: 0.36956859399787484}
      hip_adduction: {kp: 15.610158550015035, kd: 1.1643218980045162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10422430791850869, phi_a_st: 0.06567547589658206, dphi_b: -0.1664689358285304, dphi_k_st: 0.13750976974955562, dphi_k_sw: 0.08979611728938255, dphi_a_st: 0.04414661247175312, bias: -0.2847297339388872}
      inter_leg: {phi_t_st: 0.20376763537035422, phi_il: -0.0910733146430484, phi_k_st: 0.04659711235757126, phi_k_sw: -0.12057462135395253, phi_a_st: 0.11995187162781688, dphi_il: -0.44044673153561353, bias: 0.7792457041980257}
      stance_knee: {phi_k_st: -0.05439949487929649, dphi_k_st: -0.003046134157991048, bias: 0.03315484557618867}
      swing_knee: {phi_k_sw: 0.13044886935380232, dphi_k_sw: 0.04790063118451646, bias: -0.18491845877100488}
      stance_ankle: {phi_b: 0.10266435857816714, phi_k_st: -0.002867414344539419, phi_a_st: 0.14519488918585613, phi_a_sw: 0.1478099084042851, dphi_t_st: 0.062029910645683556, dphi_il: 0.10050176409152622, dphi_k_st: -0.08067944559671504, dphi_a_st: 0.02604772490664003, dphi_a_sw: 0.028679452678455907, bias: -0.4098193120112085}
      swing_ankle: {phi_a_sw: 0.07860900838384652, dphi_a_sw: 0.17895669572751033, bias: 0.01189700060689209}
      hip_adduction: {phi_a_st: 0.10581879946591352, dphi_a_st: 0.019889386358535013, phi_roll: 0.06302886458937233, phi_yaw: -0.060061878985249804, phi_add: 0.1542469548714942, dphi_roll: 0.3485168456745088, dphi_yaw: 0.128564166610724, dphi_add: -0.01580778324987678, bias: 0.1569076019097088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9557182573100982, inter_leg: 1.0468623086077984, stance_knee: 1.0145196002953325, swing_knee: 1.0687609594445555, stance_ankle: 0.9508508633587852, swing_ankle: 0.9255572965149426, hip_adduction: 1.0487441726412916}
    pd_gains:
      upper_body: {kp: 36.73397477751141, kd: 1.0790910099817026}
      inter_leg: {kp: 28.15595388553441, kd: 0.2359349624574179}
      stance_knee: {kp: 39.62210671848936, kd: 1.065566148619482}
      swing_knee: {kp: 2.6126602957173555, kd: 0.06538236926371138}
      stance_ankle: {kp: 34.33699582413378, kd: 0.4410720295766057}
      swing_ankle: {kp: 6.6139268507512785, kd: 0.40202431289912127}
      hip_adduction: {kp: 15.60960604928252, kd: 1.1179661588388674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10304319871594751, phi_a_st: 0.06210752785800408, dphi_b: -0.17116704448085024, dphi_k_st: 0.17353281669176204, dphi_k_sw: 0.09007192606380207, dphi_a_st: 0.02990555064454358, bias: -0.2651244278305184}
      inter_leg: {phi_t_st: 0.19527953949546212, phi_il: -0.07584183667111115, phi_k_st: 0.055524816221683905, phi_k_sw: -0.13679402189907955, phi_a_st: 0.14226784200736228, dphi_il: -0.4278289422309826, bias: 0.7995624065527845}
      stance_knee: {phi_k_st: -0.04913835846669254, dphi_k_st: 0.005027577219738603, bias: 0.06266757650346272}
      swing_knee: {phi_k_sw: 0.13695414836150058, dphi_k_sw: 0.01356084887269069, bias: -0.18619018560402897}
      stance_ankle: {phi_b: 0.08753429175424324, phi_k_st: 0.005575052338859681, phi_a_st: 0.14416083502022442, phi_a_sw: 0.1712265754895998, dphi_t_st: 0.05841778540092365, dphi_il: 0.1019660626234856, dphi_k_st: -0.10530004061812595, dphi_a_st: 0.014951185085924284, dphi_a_sw: 0.020404775668782713, bias: -0.41178741819752485}
      swing_ankle: {phi_a_sw: 0.01121622209617397, dphi_a_sw: 0.18561836616680558, bias: 0.007624780438243758}
      hip_adduction: {phi_a_st: 0.043117875822447214, dphi_a_st: 0.05091646286687424, phi_roll: 0.050148407085361744, phi_yaw: -0.08678240074554497, phi_add: 0.17117312220796435, dphi_roll: 0.351693373975067, dphi_yaw: 0.12236852470938168, dphi_add: -0.015829839713988096, bias: 0.18712088077515748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9618256197738501, inter_leg: 1.0503072578535784, stance_knee: 1.0181155570529279, swing_knee: 1.0391947411486449, stance_ankle: 0.9911647494520671, swing_ankle: 0.869699818211307, hip_adduction: 1.039891583523261}
    pd_gains:
      upper_body: {kp: 36.783085177191914, kd: 1.0880906928151974}
      inter_leg: {kp: 28.146930145475427, kd: 0.25470189305741603}
      stance_knee: {kp: 39.62243737473307, kd: 1.1022334225947419}
      swing_knee: {kp: 2.623847037165152, kd: 0.053882504213624616}
      stance_ankle: {kp: 34.3044410110807, kd: 0.4296965530528949}
      swing_ankle: {kp: 6.691847120918969, kd: 0.4090004363824551}
      hip_adduction: {kp: 15.669756081217121, kd: 1.161916748731351}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10597922561185202, phi_a_st: 0.07405488378284716, dphi_b: -0.19037351984885387, dphi_k_st: 0.16174130505228324, dphi_k_sw: 0.08997520341794532, dphi_a_st: 0.026048385431094445, bias: -0.28181353119320124}
      inter_leg: {phi_t_st: 0.2096743718705449, phi_il: -0.08575427820369246, phi_k_st: 0.0668517656856061, phi_k_sw: -0.11028069294673046, phi_a_st: 0.12776152043136121, dphi_il: -0.42383220663664667, bias: 0.7726227138458263}
      stance_knee: {phi_k_st: -0.03457171398430041, dphi_k_st: -0.00438771209770901, bias: 0.041357563576530934}
      swing_knee: {phi_k_sw: 0.12909230579261394, dphi_k_sw: 0.03755229103205512, bias: -0.18516513766028478}
      stance_ankle: {phi_b: 0.08857725575277134, phi_k_st: 0.01563215989737887, phi_a_st: 0.17205388723766263, phi_a_sw: 0.1478272717984227, dphi_t_st: 0.07468244760106472, dphi_il: 0.11364182255626223, dphi_k_st: -0.13885523311449863, dphi_a_st: 0.02941112500976351, dphi_a_sw: 0.027107076547873015, bias: -0.4154934298380653}
      swing_ankle: {phi_a_sw: 0.04131613260184288, dphi_a_sw: 0.1575612273398396, bias: 0.020969839626362122}
      hip_adduction: {phi_a_st: 0.02142981573805353, dphi_a_st: 0.05382576312779247, phi_roll: 0.05031097635002345, phi_yaw: -0.0675605850334811, phi_add: 0.16297099284525507, dphi_roll: 0.3787316931297684, dphi_yaw: 0.1227044719582449, dphi_add: -0.018675774006990276, bias: 0.1539782694178207}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.958318507870838, inter_leg: 1.0713491072664827, stance_knee: 0.9988149089550727, swing_knee: 1.052604778634068, stance_ankle: 0.9792702488390773, swing_ankle: 0.9099789386440102, hip_adduction: 1.0255718778104883}
    pd_gains:
      upper_body: {kp: 36.74065440786028, kd: 1.0809053706738703}
      inter_leg: {kp: 28.105477869700177, kd: 0.2523088286351296}
      stance_knee: {kp: 39.60928672528199, kd: 1.0810594816699906}
      swing_knee: {kp: 2.5592892408281815, kd: 0.056495111291323126}
      stance_ankle: {kp: 34.318708665250306, kd: 0.44287454635505924}
      swing_ankle: {kp: 6.644093716832797, kd: 0.388177934436319}
      hip_adduction: {kp: 15.608047384712002, kd: 1.1524222260951753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11557050774874354, phi_a_st: 0.06302723715969098, dphi_b: -0.16085890489556562, dphi_k_st: 0.14007058411911577, dphi_k_sw: 0.052443921606888745, dphi_a_st: 0.046074018657300195, bias: -0.25509290743428326}
      inter_leg: {phi_t_st: 0.19773582180718413, phi_il: -0.07618199742769495, phi_k_st: 0.04639074411486889, phi_k_sw: -0.1253336730764387, phi_a_st: 0.1437169484921697, dphi_il: -0.4011108842848915, bias: 0.8195938306015792}
      stance_knee: {phi_k_st: -0.028368518507406796, dphi_k_st: 0.01875285401537017, bias: 0.03292099924796243}
      swing_knee: {phi_k_sw: 0.14599886308526663, dphi_k_sw: -0.001832078736448214, bias: -0.21831938627409106}
      stance_ankle: {phi_b: 0.08919154247460083, phi_k_st: 0.008305388670829266, phi_a_st: 0.16476231632100616, phi_a_sw: 0.13338203548585806, dphi_t_st: 0.059554328742525385, dphi_il: 0.09684461013026018, dphi_k_st: -0.1053971176333567, dphi_a_st: 0.016492931512666714, dphi_a_sw: 0.024540396819050264, bias: -0.4114146539588735}
      swing_ankle: {phi_a_sw: 0.0797403418586933, dphi_a_sw: 0.1413633235370368, bias: 0.03076611105846427}
      hip_adduction: {phi_a_st: 0.10286522138068617, dphi_a_st: 0.059598730233843204, phi_roll: 0.0548698201940037, phi_yaw: -0.059028455627180676, phi_add: 0.1570295781068285, dphi_roll: 0.4032689927583221, dphi_yaw: 0.0869111865031199, dphi_add: -0.023672457332795722, bias: 0.17846195821215946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450077349150129, inter_leg: 1.035488068712234, stance_knee: 1.0310368879930676, swing_knee: 1.0377895692729515, stance_ankle: 0.9568880189651404, swing_ankle: 0.8976182384617148, hip_adduction: 1.0289479161641462}
    pd_gains:
      upper_body: {kp: 36.750620990286365, kd: 1.113543534765228}
      inter_leg: {kp: 28.162137455431342, kd: 0.2648547934061301}
      stance_knee: {kp: 39.64857596014198, kd: 1.110538800896895}
      swing_knee: {kp: 2.628299125336715, kd: 0.05519901176817756}
      stance_ankle: {kp: 34.31513872928298, kd: 0.43520231459879305}
      swing_ankle: {kp: 6.695120778235167, kd: 0.4026818264409327}
      hip_adduction: {kp: 15.647681441096632, kd: 1.1268738989754454}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0929553055712676, phi_a_st: 0.06881191010629004, dphi_b: -0.19287365364262957, dphi_k_st: 0.159418754717873, dphi_k_sw: 0.08398977896617596, dphi_a_st: 0.045289575651448866, bias: -0.2714378959087102}
      inter_leg: {phi_t_st: 0.21465893841045747, phi_il: -0.09944387660080217, phi_k_st: 0.052569418667838305, phi_k_sw: -0.11268458085201179, phi_a_st: 0.12739231896181996, dphi_il: -0.3910082581148021, bias: 0.8227993611970658}
      stance_knee: {phi_k_st: -0.03694223396597093, dphi_k_st: -0.008458795514564108, bias: 0.03810102572827195}
      swing_knee: {phi_k_sw: 0.1656216680051902, dphi_k_sw: 0.023634627123008192, bias: -0.1823614425647581}
      stance_ankle: {phi_b: 0.09505666970854648, phi_k_st: 0.012140836517583095, phi_a_st: 0.14885984630658977, phi_a_sw: 0.1303484134949335, dphi_t_st: 0.06521405062097566, dphi_il: 0.08791684458189222, dphi_k_st: -0.08206450343346769, dphi_a_st: 0.022330069206774043, dphi_a_sw: 0.025910561352426933, bias: -0.4032283921873906}
      swing_ankle: {phi_a_sw: 0.06633329212164471, dphi_a_sw: 0.18199684517130357, bias: 0.023301081101642786}
      hip_adduction: {phi_a_st: 0.09146400062059251, dphi_a_st: 0.06430232366702973, phi_roll: 0.05796354946857153, phi_yaw: -0.09515574840578431, phi_add: 0.1584350608820288, dphi_roll: 0.38206644611866974, dphi_yaw: 0.09227971399095564, dphi_add: 0.024320540177107233, bias: 0.1935617688403055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312141341150824, inter_leg: 1.060840050694236, stance_knee: 0.987915676278308, swing_knee: 1.0564265468689773, stance_ankle: 0.9802882092383953, swing_ankle: 0.9569079432576423, hip_adduction: 1.0463003527224357}
    pd_gains:
      upper_body: {kp: 36.76493264181479, kd: 1.0852322178252585}
      inter_leg: {kp: 28.18858307688495, kd: 0.2680358206899845}
      stance_knee: {kp: 39.61501393259331, kd: 1.0795101548453256}
      swing_knee: {kp: 2.5575124981100945, kd: 0.04587747133213473}
      stance_ankle: {kp: 34.30008979144079, kd: 0.4296693851987549}
      swing_ankle: {kp: 6.714637662839112, kd: 0.364674951852845}
      hip_adduction: {kp: 15.636217448022647, kd: 1.1628267949999438}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1371377146937274, phi_a_st: 0.05598202763133001, dphi_b: -0.19808144359738006, dphi_k_st: 0.1701639669984062, dphi_k_sw: 0.06587766503113725, dphi_a_st: -0.009140960690706893, bias: -0.25357483920660795}
      inter_leg: {phi_t_st: 0.2071321103860847, phi_il: -0.07355640672448055, phi_k_st: 0.06536072539843399, phi_k_sw: -0.14793442212085936, phi_a_st: 0.13262953972125635, dphi_il: -0.43432910922866674, bias: 0.8195469563644632}
      stance_knee: {phi_k_st: -0.04686631604965079, dphi_k_st: -0.013672768696395724, bias: 0.042236694311146177}
      swing_knee: {phi_k_sw: 0.16969484381066793, dphi_k_sw: 0.026500311211568803, bias: -0.17520666985283173}
      stance_ankle: {phi_b: 0.09711673346354169, phi_k_st: 0.002074158472796582, phi_a_st: 0.15459863166297735, phi_a_sw: 0.16210512875510813, dphi_t_st: 0.06816886188302748, dphi_il: 0.08386187243591628, dphi_k_st: -0.07924047820742182, dphi_a_st: 0.04156247776798357, dphi_a_sw: 0.020687778495112222, bias: -0.39573985400631245}
      swing_ankle: {phi_a_sw: 0.03816149966261306, dphi_a_sw: 0.15547790885572618, bias: 0.018162307454901834}
      hip_adduction: {phi_a_st: 0.04358109271119645, dphi_a_st: 0.03437811048355871, phi_roll: 0.04128049818734663, phi_yaw: -0.0917618128163679, phi_add: 0.1592046312632408, dphi_roll: 0.4088534253181222, dphi_yaw: 0.058163333166608086, dphi_add: 0.004391818437224247, bias: 0.1581844373933791}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937400513997074, inter_leg: 1.0407550439902937, stance_knee: 1.026855158804731, swing_knee: 1.0337675490138392, stance_ankle: 0.9867065769850213, swing_ankle: 0.9203538682603917, hip_adduction: 1.036207103841357}
    pd_gains:
      upper_body: {kp: 36.72868135423384, kd: 1.0846259833859324}
      inter_leg: {kp: 28.156302720196074, kd: 0.24846054319223987}
      stance_knee: {kp: 39.65049061855983, kd: 1.092867526812465}
      swing_knee: {kp: 2.6211340062742625, kd: 0.0616725092225114}
      stance_ankle: {kp: 34.326305634891746, kd: 0.4144156579941241}
      swing_ankle: {kp: 6.611091672834684, kd: 0.393712573153325}
      hip_adduction: {kp: 15.6307022354527, kd: 1.1057019317374108}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11732004312061117, phi_a_st: 0.059212890400667, dphi_b: -0.16098714232404338, dphi_k_st: 0.18828595021725686, dphi_k_sw: 0.06280722368394263, dphi_a_st: -0.006501808102710744, bias: -0.2858317212829419}
      inter_leg: {phi_t_st: 0.19192885942219534, phi_il: -0.0835437153276777, phi_k_st: 0.05336577973783311, phi_k_sw: -0.13868012927985154, phi_a_st: 0.11139221175375134, dphi_il: -0.4156125839045939, bias: 0.8028322913125192}
      stance_knee: {phi_k_st: -0.04122856403532118, dphi_k_st: 0.005986378858466913, bias: 0.04546586084588939}
      swing_knee: {phi_k_sw: 0.1263978503608735, dphi_k_sw: 0.037248173601212436, bias: -0.24741891900580193}
      stance_ankle: {phi_b: 0.07229470735458361, phi_k_st: 0.015988661710785057, phi_a_st: 0.14104412735798733, phi_a_sw: 0.15268969494379211, dphi_t_st: 0.0579746230157203, dphi_il: 0.08784468795427851, dphi_k_st: -0.09222551107287529, dphi_a_st: 0.03377166915514702, dphi_a_sw: 0.04727513625767403, bias: -0.4133750153144069}
      swing_ankle: {phi_a_sw: 0.04066035140571064, dphi_a_sw: 0.1643893096771203, bias: 0.02735927892212381}
      hip_adduction: {phi_a_st: 0.05670486016909785, dphi_a_st: 0.025672392259766683, phi_roll: 0.057630153027844494, phi_yaw: -0.08917270124248458, phi_add: 0.18065656087800097, dphi_roll: 0.3401358778161789, dphi_yaw: 0.0770369396344665, dphi_add: -0.004441131718057911, bias: 0.1580936303399453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9483446633264759, inter_leg: 1.0572411375702937, stance_knee: 1.0245991796282543, swing_knee: 1.062520944269502, stance_ankle: 0.9639128672630006, swing_ankle: 0.9271745872610031, hip_adduction: 1.0138728400230905}
    pd_gains:
      upper_body: {kp: 36.74287351336106, kd: 1.1210354187692204}
      inter_leg: {kp: 28.158241114601683, kd: 0.24585815528041843}
      stance_knee: {kp: 39.61417430594499, kd: 1.0734033550826478}
      swing_knee: {kp: 2.6126124084639337, kd: 0.045978573786673346}
      stance_ankle: {kp: 34.32706983065255, kd: 0.4265724652016321}
      swing_ankle: {kp: 6.618573454638863, kd: 0.411248973008113}
      hip_adduction: {kp: 15.643117663420606, kd: 1.1108389321658407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09094023943971791, phi_a_st: 0.05248779796067203, dphi_b: -0.20861923153419967, dphi_k_st: 0.18246921189272003, dphi_k_sw: 0.07000233040162446, dphi_a_st: 0.002812936920606925, bias: -0.2763066394842119}
      inter_leg: {phi_t_st: 0.22173461540981426, phi_il: -0.09109391553306409, phi_k_st: 0.05331016541977698, phi_k_sw: -0.0933064347113281, phi_a_st: 0.1673384502500248, dphi_il: -0.42337554029030733, bias: 0.7764406774638419}
      stance_knee: {phi_k_st: -0.05220286386352803, dphi_k_st: -0.04213515369431988, bias: 0.059022696605629914}
      swing_knee: {phi_k_sw: 0.13641084653469268, dphi_k_sw: -0.006227148416422179, bias: -0.1783777613383543}
      stance_ankle: {phi_b: 0.10891585047088469, phi_k_st: 0.0029863226626291465, phi_a_st: 0.16042534515578247, phi_a_sw: 0.16425329936574526, dphi_t_st: 0.053415423480039345, dphi_il: 0.1099549131594473, dphi_k_st: -0.09091404799053793, dphi_a_st: 0.019825274860966812, dphi_a_sw: 0.0351997195872307, bias: -0.4201120188184081}
      swing_ankle: {phi_a_sw: 0.025698092388892813, dphi_a_sw: 0.19469112483872822, bias: 0.023270506101007143}
      hip_adduction: {phi_a_st: 0.06950993415313117, dphi_a_st: 0.045875355271736695, phi_roll: 0.031764629771126096, phi_yaw: -0.07790597450933105, phi_add: 0.14429957374831062, dphi_roll: 0.3582723975475249, dphi_yaw: 0.07478230983060193, dphi_add: -0.024731058505948394, bias: 0.16151023360870007}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371535681289471, inter_leg: 1.0825902114205985, stance_knee: 1.037917749059162, swing_knee: 1.057737921470705, stance_ankle: 0.9890852574882039, swing_ankle: 0.9210177447861396, hip_adduction: 1.0465020535562375}
    pd_gains:
      upper_body: {kp: 36.73501075571133, kd: 1.096150044428738}
      inter_leg: {kp: 28.165992384885598, kd: 0.25106621649586724}
      stance_knee: {kp: 39.61955918497707, kd: 1.1015687843344617}
      swing_knee: {kp: 2.6268856944386774, kd: 0.062451179660556536}
      stance_ankle: {kp: 34.32630856505011, kd: 0.4105096510201083}
      swing_ankle: {kp: 6.607156711479115, kd: 0.38099286253321735}
      hip_adduction: {kp: 15.614108647089129, kd: 1.1492010586602037}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10286175176196906, phi_a_st: 0.07118191944704536, dphi_b: -0.16295475464715012, dphi_k_st: 0.14414198555354438, dphi_k_sw: 0.0791051917684544, dphi_a_st: 0.03130888247591029, bias: -0.28388645886294955}
      inter_leg: {phi_t_st: 0.18857052544817807, phi_il: -0.07751852769635814, phi_k_st: 0.05621924229238994, phi_k_sw: -0.11258676864445362, phi_a_st: 0.1636300560027038, dphi_il: -0.42560460072257045, bias: 0.7898858052778935}
      stance_knee: {phi_k_st: -0.05318134038932977, dphi_k_st: -0.026579653512970387, bias: 0.05041311722555923}
      swing_knee: {phi_k_sw: 0.13035164838373, dphi_k_sw: 0.03297495477285669, bias: -0.23633875889370776}
      stance_ankle: {phi_b: 0.07050879668044005, phi_k_st: 0.013772808277745343, phi_a_st: 0.13813166711796582, phi_a_sw: 0.16484363444649092, dphi_t_st: 0.06573802797939408, dphi_il: 0.10435638654989458, dphi_k_st: -0.10306074153990284, dphi_a_st: 0.02200907941164167, dphi_a_sw: 0.024310071513726484, bias: -0.4042590622741189}
      swing_ankle: {phi_a_sw: 0.04502434330904488, dphi_a_sw: 0.18596267776135536, bias: 0.017087207116046586}
      hip_adduction: {phi_a_st: 0.037815029722463485, dphi_a_st: 0.047200141754410084, phi_roll: 0.06328365826859333, phi_yaw: -0.07849643443667692, phi_add: 0.16578320111494435, dphi_roll: 0.3732437877376023, dphi_yaw: 0.06176980103973643, dphi_add: -0.010424768599890328, bias: 0.16223197987868893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942942456042916, inter_leg: 1.0546303986531342, stance_knee: 0.9845327352801264, swing_knee: 1.0783889489032623, stance_ankle: 0.9734957363988069, swing_ankle: 0.9142331816248997, hip_adduction: 1.0319134701041341}
    pd_gains:
      upper_body: {kp: 36.74183117613182, kd: 1.0722084245144452}
      inter_leg: {kp: 28.113264990769945, kd: 0.24418212753490132}
      stance_knee: {kp: 39.66004807470326, kd: 1.1294499334687633}
      swing_knee: {kp: 2.5543354736237838, kd: 0.052650208381382485}
      stance_ankle: {kp: 34.27453648037874, kd: 0.42417097606614645}
      swing_ankle: {kp: 6.642563581660525, kd: 0.35541132822566024}
      hip_adduction: {kp: 15.62046115163981, kd: 1.140285806725674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12971323107259636, phi_a_st: 0.0723246693908689, dphi_b: -0.17582598208067332, dphi_k_st: 0.13929439694430698, dphi_k_sw: 0.08942870762099697, dphi_a_st: 0.02698786281309945, bias: -0.25655052445460663}
      inter_leg: {phi_t_st: 0.2049381510597716, phi_il: -0.07576793653923837, phi_k_st: 0.07756751267161074, phi_k_sw: -0.12834321458605008, phi_a_st: 0.11461799916964793, dphi_il: -0.39945972659290385, bias: 0.7928207842493503}
      stance_knee: {phi_k_st: -0.04793295824072902, dphi_k_st: -0.004707409325012672, bias: 0.04670294464549871}
      swing_knee: {phi_k_sw: 0.16347099214638766, dphi_k_sw: 0.021944786107296773, bias: -0.18412000219143815}
      stance_ankle: {phi_b: 0.0873270895879058, phi_k_st: 0.018322568148632486, phi_a_st: 0.16432554357361437, phi_a_sw: 0.14935211515451316, dphi_t_st: 0.07610252572341178, dphi_il: 0.08470913719748158, dphi_k_st: -0.10034195425113508, dphi_a_st: 0.04843998382215084, dphi_a_sw: 0.02960756993906891, bias: -0.4114738505112262}
      swing_ankle: {phi_a_sw: 0.06571357233419525, dphi_a_sw: 0.1879936468211438, bias: 0.024777391135983408}
      hip_adduction: {phi_a_st: 0.07310056901889811, dphi_a_st: 0.052978622212004056, phi_roll: 0.04365597159286069, phi_yaw: -0.08095944794876148, phi_add: 0.14682809885871084, dphi_roll: 0.38544915500742866, dphi_yaw: 0.0958187508643621, dphi_add: -0.01076997161171156, bias: 0.16824536982027768}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372805851113812, inter_leg: 1.0439098944898861, stance_knee: 1.0287209676520686, swing_knee: 1.051836600268851, stance_ankle: 0.9834474381812836, swing_ankle: 0.8864647673855948, hip_adduction: 1.0358979384111477}
    pd_gains:
      upper_body: {kp: 36.78162607899921, kd: 1.096582491892075}
      inter_leg: {kp: 28.167426185449177, kd: 0.2443494050958651}
      stance_knee: {kp: 39.62784866516191, kd: 1.0784892510631838}
      swing_knee: {kp: 2.5806521610574342, kd: 0.06398103040883868}
      stance_ankle: {kp: 34.3272589877895, kd: 0.4143372055936611}
      swing_ankle: {kp: 6.612718347104547, kd: 0.39627283421008236}
      hip_adduction: {kp: 15.612237542261663, kd: 1.1045371359587617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10841780654914779, phi_a_st: 0.06794234115363489, dphi_b: -0.15439354902977934, dphi_k_st: 0.19901871967679075, dphi_k_sw: 0.07509852270300835, dphi_a_st: 8.09654591824114e-05, bias: -0.29302829457997165}
      inter_leg: {phi_t_st: 0.1835103526471846, phi_il: -0.07657680493200522, phi_k_st: 0.057214863095091745, phi_k_sw: -0.11681569548726457, phi_a_st: 0.1614158007680462, dphi_il: -0.42773822105896914, bias: 0.8168958630628171}
      stance_knee: {phi_k_st: -0.03804067601821602, dphi_k_st: -0.024713336139350832, bias: 0.05352725236186004}
      swing_knee: {phi_k_sw: 0.12574932113067072, dphi_k_sw: 0.04459578495761567, bias: -0.2383924931651611}
      stance_ankle: {phi_b: 0.08860756185415364, phi_k_st: 0.0049448290061096445, phi_a_st: 0.14843890742645924, phi_a_sw: 0.1623726298753339, dphi_t_st: 0.06634209767564986, dphi_il: 0.0954188469852244, dphi_k_st: -0.09753218842013532, dphi_a_st: 0.0322269259758699, dphi_a_sw: 0.02418831455499162, bias: -0.40798285979531773}
      swing_ankle: {phi_a_sw: 0.05242668904249747, dphi_a_sw: 0.18675138377776943, bias: 0.012490549076776464}
      hip_adduction: {phi_a_st: 0.040668773312514415, dphi_a_st: 0.02017743404431341, phi_roll: 0.05011904460512681, phi_yaw: -0.07180348951620594, phi_add: 0.18437520336723562, dphi_roll: 0.37933602875866246, dphi_yaw: 0.07958770017628605, dphi_add: -0.01336283039380192, bias: 0.16850455970864175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9381957640622887, inter_leg: 1.0627032317225613, stance_knee: 0.9883392017933162, swing_knee: 1.0518316574075368, stance_ankle: 0.9744741640359157, swing_ankle: 0.9321451911770402, hip_adduction: 1.0021707966458326}
    pd_gains:
      upper_body: {kp: 36.76282912008656, kd: 1.0818098660826863}
      inter_leg: {kp: 28.15613721826875, kd: 0.2657395670610136}
      stance_knee: {kp: 39.60664115265482, kd: 1.0842556408911654}
      swing_knee: {kp: 2.629705128925642, kd: 0.0437203217649331}
      stance_ankle: {kp: 34.32111130242682, kd: 0.4387914848822629}
      swing_ankle: {kp: 6.690103697094541, kd: 0.4068745363804548}
      hip_adduction: {kp: 15.6702774792347, kd: 1.120032375642052}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09407041452391152, phi_a_st: 0.07497460759769949, dphi_b: -0.1919183274332546, dphi_k_st: 0.15797902313800627, dphi_k_sw: 0.07089625643712598, dphi_a_st: 0.012585731296021115, bias: -0.2517253416035605}
      inter_leg: {phi_t_st: 0.20988785297513834, phi_il: -0.08866718864887467, phi_k_st: 0.057471758574907425, phi_k_sw: -0.13888865432604783, phi_a_st: 0.1538212686723049, dphi_il: -0.43241107577953525, bias: 0.7895337793811813}
      stance_knee: {phi_k_st: -0.032301128446701924, dphi_k_st: -0.0022365973197271505, bias: 0.04627397885830211}
      swing_knee: {phi_k_sw: 0.12645873589842818, dphi_k_sw: 0.02850414261798178, bias: -0.1771870654856674}
      stance_ankle: {phi_b: 0.1069944909546877, phi_k_st: -0.0009819422238088573, phi_a_st: 0.15190623300189712, phi_a_sw: 0.15070301078527681, dphi_t_st: 0.05832179815264436, dphi_il: 0.10639762574826231, dphi_k_st: -0.08322373943735438, dphi_a_st: 0.03844965655641634, dphi_a_sw: 0.02324425599240625, bias: -0.4081736088424194}
      swing_ankle: {phi_a_sw: 0.05974830613612583, dphi_a_sw: 0.18891454062282448, bias: 0.028300037786019153}
      hip_adduction: {phi_a_st: 0.033991822559938475, dphi_a_st: 0.04129021893578673, phi_roll: 0.05465479110153708, phi_yaw: -0.07244822316881955, phi_add: 0.15441343049783604, dphi_roll: 0.37699596014389153, dphi_yaw: 0.07113649191965271, dphi_add: 0.007098252553627281, bias: 0.16158823818326667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9351782102508674, inter_leg: 1.0489619550691676, stance_knee: 0.9890043942336066, swing_knee: 1.0696623493115698, stance_ankle: 1.0019855060369751, swing_ankle: 0.917446195063982, hip_adduction: 1.0735767944278773}
    pd_gains:
      upper_body: {kp: 36.73462926338662, kd: 1.1208999611252741}
      inter_leg: {kp: 28.156450181547722, kd: 0.2431180167709296}
      stance_knee: {kp: 39.654925546722154, kd: 1.0835509002461616}
      swing_knee: {kp: 2.579417604963961, kd: 0.039730624667434475}
      stance_ankle: {kp: 34.317169478204754, kd: 0.4323852860511197}
      swing_ankle: {kp: 6.616452329539034, kd: 0.4009506313702282}
      hip_adduction: {kp: 15.637953300801236, kd: 1.1155993593616698}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12550881351579668, phi_a_st: 0.06708878558627793, dphi_b: -0.2084602734775275, dphi_k_st: 0.18451077283626932, dphi_k_sw: 0.06228521681123716, dphi_a_st: 0.026877170914611958, bias: -0.25644929892137314}
      inter_leg: {phi_t_st: 0.21906511300401, phi_il: -0.09864844866743251, phi_k_st: 0.05334084570265958, phi_k_sw: -0.10237255048392001, phi_a_st: 0.14300435593172683, dphi_il: -0.42185610162028764, bias: 0.7924864468051622}
      stance_knee: {phi_k_st: -0.05433994763115049, dphi_k_st: -0.02896206534798541, bias: 0.0513586054180899}
      swing_knee: {phi_k_sw: 0.13902770630727412, dphi_k_sw: 0.00012305925220666876, bias: -0.1693554217561753}
      stance_ankle: {phi_b: 0.08249637914555233, phi_k_st: -0.004956024331373308, phi_a_st: 0.159516533636948, phi_a_sw: 0.16738643051792695, dphi_t_st: 0.05459735134208058, dphi_il: 0.10336841227988162, dphi_k_st: -0.10056524694336491, dphi_a_st: 0.04396607635120901, dphi_a_sw: 0.033522835273909604, bias: -0.41494242516704427}
      swing_ankle: {phi_a_sw: 0.02575072538820493, dphi_a_sw: 0.20280067193921525, bias: 0.03250454748746461}
      hip_adduction: {phi_a_st: 0.07116641768974344, dphi_a_st: 0.04766535099303446, phi_roll: 0.09722172866352559, phi_yaw: -0.06852360115421148, phi_add: 0.15413004469558841, dphi_roll: 0.3882826991385795, dphi_yaw: 0.07003499602834067, dphi_add: -0.02309711116969538, bias: 0.17312904510509433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9679671153434446, inter_leg: 1.0627032317225613, stance_knee: 0.9818073588475126, swing_knee: 1.04514887642929, stance_ankle: 1.0054924454979202, swing_ankle: 0.9321451911770402, hip_adduction: 1.0462912010827938}
    pd_gains:
      upper_body: {kp: 36.727043343522276, kd: 1.0867545705738666}
      inter_leg: {kp: 28.151336018192616, kd: 0.2569681028510502}
      stance_knee: {kp: 39.64070527933778, kd: 1.1074114960723638}
      swing_knee: {kp: 2.626500171707871, kd: 0.0437203217649331}
      stance_ankle: {kp: 34.32111130242682, kd: 0.43677819550676306}
      swing_ankle: {kp: 6.690103697094541, kd: 0.41057376919930055}
      hip_adduction: {kp: 15.6702774792347, kd: 1.1010555947208647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09407041452391152, phi_a_st: 0.06858090142771492, dphi_b: -0.1853283806629108, dphi_k_st: 0.15645706028829862, dphi_k_sw: 0.07720668305450469, dphi_a_st: 0.012585731296021115, bias: -0.26802916623842354}
      inter_leg: {phi_t_st: 0.22062040306717973, phi_il: -0.07540153716402004, phi_k_st: 0.05430917719401235, phi_k_sw: -0.11753052230279204, phi_a_st: 0.1252355673709285, dphi_il: -0.3970034249587652, bias: 0.7819774158892224}
      stance_knee: {phi_k_st: -0.03386199220572473, dphi_k_st: -0.0033948830111135285, bias: 0.04055935904001836}
      swing_knee: {phi_k_sw: 0.12571349334200044, dphi_k_sw: 0.019888443368142376, bias: -0.1771870654856674}
      stance_ankle: {phi_b: 0.09234481923365057, phi_k_st: -0.0009819422238088573, phi_a_st: 0.1454776119115744, phi_a_sw: 0.15070301078527681, dphi_t_st: 0.06700671542008108, dphi_il: 0.10710972034090838, dphi_k_st: -0.13826403388251926, dphi_a_st: 0.03860621207819207, dphi_a_sw: 0.03186944295884802, bias: -0.4081736088424194}
      swing_ankle: {phi_a_sw: 0.05974830613612583, dphi_a_sw: 0.15630522152583867, bias: 0.028300037786019153}
      hip_adduction: {phi_a_st: 0.033991822559938475, dphi_a_st: 0.06287584436036225, phi_roll: 0.05465479110153708, phi_yaw: -0.07306659357437147, phi_add: 0.15441343049783604, dphi_roll: 0.37699596014389153, dphi_yaw: 0.05983991201752651, dphi_add: 0.018837670351154814, bias: 0.17954054289210714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957901048153094, inter_leg: 1.0539324035202593, stance_knee: 1.042602528351386, swing_knee: 1.052604778634068, stance_ankle: 0.9861398953518798, swing_ankle: 0.9228119942432957, hip_adduction: 1.0280416213944659}
    pd_gains:
      upper_body: {kp: 36.77221730900808, kd: 1.0809053706738703}
      inter_leg: {kp: 28.124668753262807, kd: 0.24495134600515306}
      stance_knee: {kp: 39.5981631659286, kd: 1.1017519781371699}
      swing_knee: {kp: 2.557482492795263, kd: 0.062449010443788144}
      stance_ankle: {kp: 34.3385617675322, kd: 0.42733847511841416}
      swing_ankle: {kp: 6.644093716832797, kd: 0.3734348220042907}
      hip_adduction: {kp: 15.603752637773116, kd: 1.159515819518067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13577008348754188, phi_a_st: 0.07977247624835407, dphi_b: -0.16129046254171922, dphi_k_st: 0.15888928896326826, dphi_k_sw: 0.052443921606888745, dphi_a_st: 0.04488880270322718, bias: -0.25509290743428326}
      inter_leg: {phi_t_st: 0.19093373742416023, phi_il: -0.07618199742769495, phi_k_st: 0.044417648756966514, phi_k_sw: -0.1331210594035199, phi_a_st: 0.14959936093098597, dphi_il: -0.4342741761562542, bias: 0.8195938306015792}
      stance_knee: {phi_k_st: -0.05260105663154336, dphi_k_st: -0.011017634698098782, bias: 0.03292099924796243}
      swing_knee: {phi_k_sw: 0.13758772311301531, dphi_k_sw: 0.044767479660138575, bias: -0.21831938627409106}
      stance_ankle: {phi_b: 0.09282866945064559, phi_k_st: -0.0023028891052406784, phi_a_st: 0.16476231632100616, phi_a_sw: 0.13036586142293205, dphi_t_st: 0.058436299745844966, dphi_il: 0.1074218895046028, dphi_k_st: -0.1053971176333567, dphi_a_st: 0.03465542762417089, dphi_a_sw: 0.043514508584636076, bias: -0.3979837011076404}
      swing_ankle: {phi_a_sw: 0.07032275832079675, dphi_a_sw: 0.17307273710796928, bias: 0.0018944038292807424}
      hip_adduction: {phi_a_st: 0.0618225208379592, dphi_a_st: 0.059598730233843204, phi_roll: 0.0548698201940037, phi_yaw: -0.06285422769668693, phi_add: 0.1570295781068285, dphi_roll: 0.34989658624285547, dphi_yaw: 0.1337020519070898, dphi_add: 0.01769692446735978, bias: 0.17846195821215946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630754853752603, inter_leg: 1.062894834431813, stance_knee: 1.0295515182266535, swing_knee: 1.0509369114337048, stance_ankle: 1.0044508938500785, swing_ankle: 0.9175712507864139, hip_adduction: 1.0287684835047985}
    pd_gains:
      upper_body: {kp: 36.73615167218646, kd: 1.0879294639395296}
      inter_leg: {kp: 28.1133235683738, kd: 0.25117561187242254}
      stance_knee: {kp: 39.61548865823442, kd: 1.109680082179633}
      swing_knee: {kp: 2.630970603457975, kd: 0.04366289385712608}
      stance_ankle: {kp: 34.314319696136536, kd: 0.44709619954710594}
      swing_ankle: {kp: 6.684958665515157, kd: 0.4137991645668074}
      hip_adduction: {kp: 15.609448545503334, kd: 1.1486123401688433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09823513898656398, phi_a_st: 0.0668791152567048, dphi_b: -0.18112003542284688, dphi_k_st: 0.16800178322082987, dphi_k_sw: 0.08125912492018622, dphi_a_st: 0.02839145251201449, bias: -0.2900165863339401}
      inter_leg: {phi_t_st: 0.21563026664886056, phi_il: -0.0717134429103582, phi_k_st: 0.038461434532064694, phi_k_sw: -0.12234786057976031, phi_a_st: 0.14713363304204716, dphi_il: -0.38470607979875454, bias: 0.8047556339442584}
      stance_knee: {phi_k_st: -0.045794977330920694, dphi_k_st: 0.024495272694067483, bias: 0.04647340843773886}
      swing_knee: {phi_k_sw: 0.14197225388483417, dphi_k_sw: 0.03794562557301057, bias: -0.19647955677730566}
      stance_ankle: {phi_b: 0.08782698020578811, phi_k_st: 0.000323176633181114, phi_a_st: 0.15435819998550698, phi_a_sw: 0.13738706201205422, dphi_t_st: 0.06832742623549294, dphi_il: 0.10090562512671825, dphi_k_st: -0.10167717408844006, dphi_a_st: 0.006571215705427194, dphi_a_sw: 0.020496741426638845, bias: -0.41052248083529536}
      swing_ankle: {phi_a_sw: 0.06379282641503027, dphi_a_sw: 0.16241242782191903, bias: -0.002495329221155875}
      hip_adduction: {phi_a_st: 0.025130760915951973, dphi_a_st: 0.061540380784394465, phi_roll: 0.059617348049226554, phi_yaw: -0.08290511306355865, phi_add: 0.17657269602574213, dphi_roll: 0.3994824856606436, dphi_yaw: 0.05432019541907717, dphi_add: -0.01637284152656442, bias: 0.1724799525173533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410363482891912, inter_leg: 1.0365262620777353, stance_knee: 1.032391958580945, swing_knee: 1.0696755743820496, stance_ankle: 0.9927165378834838, swing_ankle: 0.8808472849605171, hip_adduction: 1.0494109872435715}
    pd_gains:
      upper_body: {kp: 36.722505692842674, kd: 1.0820361370788862}
      inter_leg: {kp: 28.147546041335037, kd: 0.24946522158603862}
      stance_knee: {kp: 39.621691618946834, kd: 1.1006328997933519}
      swing_knee: {kp: 2.607763336155875, kd: 0.05781230791406281}
      stance_ankle: {kp: 34.32859491488294, kd: 0.41758832254990946}
      swing_ankle: {kp: 6.609821808080634, kd: 0.409456507730905}
      hip_adduction: {kp: 15.6139904825265, kd: 1.1076358166152431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11451904427422922, phi_a_st: 0.05687697299218529, dphi_b: -0.14688571759566338, dphi_k_st: 0.20184794428676348, dphi_k_sw: 0.07633452674681264, dphi_a_st: 0.028833337632259093, bias: -0.2898669172377839}
      inter_leg: {phi_t_st: 0.19535204260247577, phi_il: -0.08512092010724508, phi_k_st: 0.06243742638302099, phi_k_sw: -0.11141719493962399, phi_a_st: 0.10655886082760935, dphi_il: -0.43646839258421666, bias: 0.80007733638839}
      stance_knee: {phi_k_st: -0.035259931697206204, dphi_k_st: -3.15235351992329e-05, bias: 0.0528401474936363}
      swing_knee: {phi_k_sw: 0.12859317245866966, dphi_k_sw: 0.04384774349570888, bias: -0.24612702573405734}
      stance_ankle: {phi_b: 0.08761252720576733, phi_k_st: 0.017055154189428, phi_a_st: 0.14950571087101927, phi_a_sw: 0.14254143324422242, dphi_t_st: 0.06126970590995089, dphi_il: 0.09838179946961016, dphi_k_st: -0.06411198603589678, dphi_a_st: 0.02901907567087402, dphi_a_sw: 0.034576613000009686, bias: -0.3948220849621997}
      swing_ankle: {phi_a_sw: 0.037078853811558524, dphi_a_sw: 0.1624112193726229, bias: 0.009974317158843685}
      hip_adduction: {phi_a_st: 0.046451406135230605, dphi_a_st: 0.05823527953183662, phi_roll: 0.05841105939924997, phi_yaw: -0.0894722454545416, phi_add: 0.17934547761329692, dphi_roll: 0.3400662386681835, dphi_yaw: 0.12133235100672285, dphi_add: -0.010007578379401364, bias: 0.1539144286868971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426747096976287, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.987497581976424, swing_ankle: 0.9232853355461493, hip_adduction: 1.0374741026690975}
    pd_gains:
      upper_body: {kp: 36.730643702932504, kd: 1.0907010131039565}
      inter_leg: {kp: 28.154607905790428, kd: 0.22471294359046196}
      stance_knee: {kp: 39.65552383284644, kd: 1.082466896629111}
      swing_knee: {kp: 2.6169139527557235, kd: 0.06168682566503891}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4182000511432501}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40886239015915204}
      hip_adduction: {kp: 15.641405888020477, kd: 1.1117234702198031}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.06826272846242394, dphi_b: -0.20899712359902584, dphi_k_st: 0.1963108815645566, dphi_k_sw: 0.06517945171713792, dphi_a_st: 0.035118099417521524, bias: -0.28655002700975}
      inter_leg: {phi_t_st: 0.21563124908947362, phi_il: -0.1005507282205769, phi_k_st: 0.04990736286678376, phi_k_sw: -0.10372645635219137, phi_a_st: 0.11248328539829139, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.04369336870085907, dphi_k_st: -0.015225965164713537, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.17640546437120133}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: 0.013830870955405299, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.09406131893492707, dphi_a_st: 0.023857304318060716, dphi_a_sw: 0.04315159559441354, bias: -0.3985799241170258}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.19975879238854272, bias: 0.028076568987170557}
      hip_adduction: {phi_a_st: 0.04321380335390702, dphi_a_st: 0.018676254763760013, phi_roll: 0.06093754170923506, phi_yaw: -0.07335606588856947, phi_add: 0.1542523676925194, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07839320342478906, dphi_add: -0.012551172560646199, bias: 0.1642343443164081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446059558186339, inter_leg: 1.0302354768763233, stance_knee: 1.00827832160434, swing_knee: 1.0616758272145417, stance_ankle: 1.0197366851464356, swing_ankle: 0.9286885803504364, hip_adduction: 1.0317838828424317}
    pd_gains:
      upper_body: {kp: 36.74475722308983, kd: 1.11876339823502}
      inter_leg: {kp: 28.17438890148582, kd: 0.2502951413930319}
      stance_knee: {kp: 39.611533565244606, kd: 1.10117780108686}
      swing_knee: {kp: 2.5591754647327294, kd: 0.050982544840129075}
      stance_ankle: {kp: 34.335524311224844, kd: 0.4392784135554261}
      swing_ankle: {kp: 6.617965360939618, kd: 0.36775060362129497}
      hip_adduction: {kp: 15.627614538117026, kd: 1.1567554930598654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1309624613177773, phi_a_st: 0.061032529249245945, dphi_b: -0.16283672445040698, dphi_k_st: 0.1722442999212656, dphi_k_sw: 0.07011352347762785, dphi_a_st: 0.038445833768388664, bias: -0.25327207208844393}
      inter_leg: {phi_t_st: 0.2033433742114353, phi_il: -0.06653873547031779, phi_k_st: 0.03689928177032519, phi_k_sw: -0.12565668320937667, phi_a_st: 0.1309954495255733, dphi_il: -0.3898085421675192, bias: 0.8117003939398957}
      stance_knee: {phi_k_st: -0.0434470529648464, dphi_k_st: -0.007698110859269333, bias: 0.04689426326850376}
      swing_knee: {phi_k_sw: 0.17263441295262058, dphi_k_sw: 0.02096921908971512, bias: -0.17494955485821626}
      stance_ankle: {phi_b: 0.10442628676814991, phi_k_st: 0.00017656448749547773, phi_a_st: 0.15134309802858947, phi_a_sw: 0.1576309059674254, dphi_t_st: 0.07808902419830004, dphi_il: 0.0938092408004559, dphi_k_st: -0.0928204467592731, dphi_a_st: 0.025875604250975945, dphi_a_sw: 0.022472509326412607, bias: -0.40515532538600657}
      swing_ankle: {phi_a_sw: 0.025344785620408074, dphi_a_sw: 0.15531165343664471, bias: 0.02492888394172394}
      hip_adduction: {phi_a_st: 0.09602619210458295, dphi_a_st: 0.03687677105682212, phi_roll: 0.053242438572774664, phi_yaw: -0.0719827562163651, phi_add: 0.1533121949775512, dphi_roll: 0.4036939982919458, dphi_yaw: 0.05807051474278045, dphi_add: -0.022431354677481318, bias: 0.16473031605390506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933753743596122, inter_leg: 1.0531639953327974, stance_knee: 1.0122108638225735, swing_knee: 1.0476358734042361, stance_ankle: 0.9489367504591621, swing_ankle: 0.9301183549238656, hip_adduction: 1.0326606742439184}
    pd_gains:
      upper_body: {kp: 36.753032722236114, kd: 1.1238908356502713}
      inter_leg: {kp: 28.16810207784025, kd: 0.23292756097265535}
      stance_knee: {kp: 39.600322675806424, kd: 1.065700767598574}
      swing_knee: {kp: 2.5667468831930553, kd: 0.039614466560737714}
      stance_ankle: {kp: 34.332502350841494, kd: 0.44162262658104656}
      swing_ankle: {kp: 6.609290328231083, kd: 0.40935152646553424}
      hip_adduction: {kp: 15.613864467037965, kd: 1.1272673761592131}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10627131924031029, phi_a_st: 0.056832830766867036, dphi_b: -0.1574191654791381, dphi_k_st: 0.16736583078387027, dphi_k_sw: 0.06302693210071197, dphi_a_st: 0.023952494680249344, bias: -0.2642551951540417}
      inter_leg: {phi_t_st: 0.1928211985046992, phi_il: -0.08811284427294469, phi_k_st: 0.050550578289874214, phi_k_sw: -0.09585429563150602, phi_a_st: 0.12573625186006956, dphi_il: -0.4272263853096231, bias: 0.7913130298997709}
      stance_knee: {phi_k_st: -0.053574594436887536, dphi_k_st: -0.031973440162117596, bias: 0.06768277956700754}
      swing_knee: {phi_k_sw: 0.12746388384463955, dphi_k_sw: 0.02227244470245903, bias: -0.17606797480821176}
      stance_ankle: {phi_b: 0.09137734309755681, phi_k_st: 0.002435089897744013, phi_a_st: 0.15456517524655522, phi_a_sw: 0.16749536194091594, dphi_t_st: 0.07047794234499406, dphi_il: 0.08758453864108126, dphi_k_st: -0.11081228158142566, dphi_a_st: 0.04097814537145663, dphi_a_sw: 0.03424420032905368, bias: -0.42363272218387465}
      swing_ankle: {phi_a_sw: 0.002948863131448126, dphi_a_sw: 0.18440869407652294, bias: 0.023225770039716133}
      hip_adduction: {phi_a_st: 0.07098754757997748, dphi_a_st: 0.03134630980597681, phi_roll: 0.07395964641173645, phi_yaw: -0.07025662266163461, phi_add: 0.14982448878400875, dphi_roll: 0.3536389645607947, dphi_yaw: 0.06764781687443952, dphi_add: -0.02105084719225999, bias: 0.1906820526012552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9476998682414068, inter_leg: 1.056757674678672, stance_knee: 1.0134390847397985, swing_knee: 1.0610186267003967, stance_ankle: 0.9992697845363313, swing_ankle: 0.8685783420146311, hip_adduction: 1.044765000373601}
    pd_gains:
      upper_body: {kp: 36.7767021440609, kd: 1.0752334501185028}
      inter_leg: {kp: 28.139150175797297, kd: 0.2535948189676322}
      stance_knee: {kp: 39.63236235087974, kd: 1.106328808736622}
      swing_knee: {kp: 2.616951686441386, kd: 0.05810315585826528}
      stance_ankle: {kp: 34.29711764775888, kd: 0.41912641305329484}
      swing_ankle: {kp: 6.628557010123495, kd: 0.40541353136081354}
      hip_adduction: {kp: 15.604341618116173, kd: 1.151562586564849}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1093369290234817, phi_a_st: 0.06331360690561094, dphi_b: -0.15369098405087742, dphi_k_st: 0.17258805179723602, dphi_k_sw: 0.08605376027860072, dphi_a_st: 0.026264688783848175, bias: -0.2884671138109896}
      inter_leg: {phi_t_st: 0.19152596015326834, phi_il: -0.08246886568328594, phi_k_st: 0.06251798306675958, phi_k_sw: -0.11209832994706455, phi_a_st: 0.13344573162552112, dphi_il: -0.435873777419998, bias: 0.7992345309062685}
      stance_knee: {phi_k_st: -0.04782817512609101, dphi_k_st: -0.004270506273466333, bias: 0.045687038544082355}
      swing_knee: {phi_k_sw: 0.13507965322498205, dphi_k_sw: 0.05367442867855491, bias: -0.2423022108858808}
      stance_ankle: {phi_b: 0.08347059043401124, phi_k_st: 0.0017423374122292655, phi_a_st: 0.15716937553095628, phi_a_sw: 0.14382563839752077, dphi_t_st: 0.05349701491283148, dphi_il: 0.09417367734436217, dphi_k_st: -0.07164951011322747, dphi_a_st: 0.021732037831714023, dphi_a_sw: 0.03255020600444221, bias: -0.41268295199818733}
      swing_ankle: {phi_a_sw: 0.05079410117539727, dphi_a_sw: 0.16411063916168944, bias: 0.01163345650786711}
      hip_adduction: {phi_a_st: 0.03926380548115395, dphi_a_st: 0.05532006401168877, phi_roll: 0.05510115036671283, phi_yaw: -0.07705782847954946, phi_add: 0.18509871224946495, dphi_roll: 0.37234980438684734, dphi_yaw: 0.11632267565529358, dphi_add: -0.01146251610811188, bias: 0.1566215677791599}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356059677724409, inter_leg: 1.0476178426645102, stance_knee: 1.0174838876274475, swing_knee: 1.0811195198298957, stance_ankle: 0.9807380049881083, swing_ankle: 0.9266777911861974, hip_adduction: 1.0395320322780737}
    pd_gains:
      upper_body: {kp: 36.73529167601059, kd: 1.1162833074126999}
      inter_leg: {kp: 28.09024073014546, kd: 0.2943324289478041}
      stance_knee: {kp: 39.65803164500976, kd: 1.1232851649883777}
      swing_knee: {kp: 2.623374366354929, kd: 0.05727376231213398}
      stance_ankle: {kp: 34.29984548940852, kd: 0.4142747720980309}
      swing_ankle: {kp: 6.647099029754803, kd: 0.36219421415174236}
      hip_adduction: {kp: 15.605054991597395, kd: 1.1028957897281082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1128449019319914, phi_a_st: 0.06409390879446392, dphi_b: -0.178929959030172, dphi_k_st: 0.13575128790797525, dphi_k_sw: 0.07172637364803018, dphi_a_st: 0.03321829316465367, bias: -0.27318790659544906}
      inter_leg: {phi_t_st: 0.19108600274872425, phi_il: -0.07418078040030203, phi_k_st: 0.05819731420788244, phi_k_sw: -0.13376522669376523, phi_a_st: 0.14881668201201673, dphi_il: -0.38481626442354494, bias: 0.8190952298225549}
      stance_knee: {phi_k_st: -0.04776294366213088, dphi_k_st: 0.011752997728890505, bias: 0.052608268219501854}
      swing_knee: {phi_k_sw: 0.11862236734572819, dphi_k_sw: 0.021335738124356633, bias: -0.24508120050142979}
      stance_ankle: {phi_b: 0.07908183356408258, phi_k_st: 0.004394511420524195, phi_a_st: 0.1678757644529686, phi_a_sw: 0.1731387159378841, dphi_t_st: 0.07421271409223057, dphi_il: 0.08360632045126844, dphi_k_st: -0.09756901307644751, dphi_a_st: 0.02543712961398885, dphi_a_sw: 0.025973992081073646, bias: -0.40520989151624287}
      swing_ankle: {phi_a_sw: 0.0460418689603884, dphi_a_sw: 0.15922350608288202, bias: 0.018849986865151047}
      hip_adduction: {phi_a_st: 0.06597608857333473, dphi_a_st: 0.02462095280788084, phi_roll: 0.03616343272328801, phi_yaw: -0.07197651406729992, phi_add: 0.17975199689858826, dphi_roll: 0.3822295743856443, dphi_yaw: 0.0723669371545938, dphi_add: -0.028448137379260007, bias: 0.16730055004532762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9424956872060944, inter_leg: 1.0506511139010324, stance_knee: 0.9923300978988273, swing_knee: 1.08776916996767, stance_ankle: 0.9519159899461372, swing_ankle: 0.9175361502241925, hip_adduction: 1.0513946781538845}
    pd_gains:
      upper_body: {kp: 36.75762827048688, kd: 1.1135496012254291}
      inter_leg: {kp: 28.146412811225666, kd: 0.2649527007190952}
      stance_knee: {kp: 39.60253965985828, kd: 1.0824895730589983}
      swing_knee: {kp: 2.627503391116228, kd: 0.039516299945093716}
      stance_ankle: {kp: 34.33118334807249, kd: 0.41559773474693007}
      swing_ankle: {kp: 6.61087889823409, kd: 0.40396172253952917}
      hip_adduction: {kp: 15.584108094098903, kd: 1.1102120912530615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11918452176448431, phi_a_st: 0.049031618903360975, dphi_b: -0.14644995178409295, dphi_k_st: 0.16813687503317917, dphi_k_sw: 0.07856851700625092, dphi_a_st: -0.00543064302732078, bias: -0.24951524877693979}
      inter_leg: {phi_t_st: 0.21401757065976057, phi_il: -0.06550766478123257, phi_k_st: 0.06366318938383744, phi_k_sw: -0.1207215603487768, phi_a_st: 0.15348589605740398, dphi_il: -0.41492677134791284, bias: 0.8006445224828865}
      stance_knee: {phi_k_st: -0.04724025459205268, dphi_k_st: -0.014303861390376328, bias: 0.05503997623915843}
      swing_knee: {phi_k_sw: 0.1504397863583236, dphi_k_sw: 0.06032752400764095, bias: -0.1772467130419218}
      stance_ankle: {phi_b: 0.09087843637618437, phi_k_st: 0.013436814602080762, phi_a_st: 0.17111640193431257, phi_a_sw: 0.17003302492138508, dphi_t_st: 0.05276978657889192, dphi_il: 0.1057287361939522, dphi_k_st: -0.09858974190864628, dphi_a_st: 0.025063948413063735, dphi_a_sw: 0.02133185034036977, bias: -0.43519119357568303}
      swing_ankle: {phi_a_sw: 0.01724188847469128, dphi_a_sw: 0.18981841801278293, bias: 0.029931446080024314}
      hip_adduction: {phi_a_st: 0.0602905119950642, dphi_a_st: 0.005255499316985816, phi_roll: 0.06499596298273146, phi_yaw: -0.05754687148056144, phi_add: 0.159817309188879, dphi_roll: 0.3895033158856013, dphi_yaw: 0.07672288335174118, dphi_add: -0.027345473009750227, bias: 0.18041148652446476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9615159108194692, inter_leg: 1.0711016913243039, stance_knee: 1.0390389848662818, swing_knee: 1.051107574464506, stance_ankle: 1.006847283575124, swing_ankle: 0.9486393156310113, hip_adduction: 1.0478952763598168}
    pd_gains:
      upper_body: {kp: 36.74791204697427, kd: 1.0674377232540606}
      inter_leg: {kp: 28.159087840125505, kd: 0.26140586447374053}
      stance_knee: {kp: 39.642614865470264, kd: 1.101593202125117}
      swing_knee: {kp: 2.5438095527261027, kd: 0.04134944435927421}
      stance_ankle: {kp: 34.3472231323445, kd: 0.4378232080952926}
      swing_ankle: {kp: 6.68355101993957, kd: 0.41652812915020937}
      hip_adduction: {kp: 15.617974520138985, kd: 1.1080226282709755}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0977947939797067, phi_a_st: 0.06831911329387959, dphi_b: -0.18173958927622577, dphi_k_st: 0.14794308501452502, dphi_k_sw: 0.08928959521773737, dphi_a_st: 0.041686183817353464, bias: -0.2535884680219309}
      inter_leg: {phi_t_st: 0.2116953978441214, phi_il: -0.07905389133327928, phi_k_st: 0.07446933064894858, phi_k_sw: -0.12990574326394416, phi_a_st: 0.12103817934159011, dphi_il: -0.3807214491679701, bias: 0.7921794092660219}
      stance_knee: {phi_k_st: -0.03075317410200302, dphi_k_st: 0.00010881043559260494, bias: 0.04750572786659708}
      swing_knee: {phi_k_sw: 0.1301847978793483, dphi_k_sw: 0.028100757408534346, bias: -0.18302077545388173}
      stance_ankle: {phi_b: 0.0969179438227387, phi_k_st: -0.0037597992412929846, phi_a_st: 0.15708974616777427, phi_a_sw: 0.1608880120950659, dphi_t_st: 0.0594700315243466, dphi_il: 0.10757450252504913, dphi_k_st: -0.1345430989800331, dphi_a_st: 0.03818488237325935, dphi_a_sw: 0.03342114225098281, bias: -0.4119197043594934}
      swing_ankle: {phi_a_sw: 0.06585226819482627, dphi_a_sw: 0.18717743393820935, bias: 0.012249826732287254}
      hip_adduction: {phi_a_st: 0.015305931265935789, dphi_a_st: 0.059986585073749696, phi_roll: 0.0409136212697206, phi_yaw: -0.07045207936151895, phi_add: 0.15900717622164076, dphi_roll: 0.3581074039901533, dphi_yaw: 0.07736363422826223, dphi_add: 0.02121322120042589, bias: 0.17012708723142347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9528484417808263, inter_leg: 1.0510671817191284, stance_knee: 1.0000454785649815, swing_knee: 1.0653135155067504, stance_ankle: 0.9534991618386764, swing_ankle: 0.9165315200542868, hip_adduction: 1.0290580425546136}
    pd_gains:
      upper_body: {kp: 36.75216985491267, kd: 1.1163378001816118}
      inter_leg: {kp: 28.149518070475285, kd: 0.25312830796786223}
      stance_knee: {kp: 39.65954226192796, kd: 1.0798507898317493}
      swing_knee: {kp: 2.5783170200733143, kd: 0.02833823088159422}
      stance_ankle: {kp: 34.33815611153024, kd: 0.44031870695638947}
      swing_ankle: {kp: 6.616239692504576, kd: 0.364590582952851}
      hip_adduction: {kp: 15.646629921812181, kd: 1.1109376698024447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1076409724575434, phi_a_st: 0.05688795001841558, dphi_b: -0.1727170647872106, dphi_k_st: 0.1754994909286615, dphi_k_sw: 0.06534886572929942, dphi_a_st: 0.03500891608775583, bias: -0.25751058500731205}
      inter_leg: {phi_t_st: 0.19696426114824483, phi_il: -0.10049822868500662, phi_k_st: 0.05328653729792472, phi_k_sw: -0.11501560573808896, phi_a_st: 0.14584349051626913, dphi_il: -0.45454563761749966, bias: 0.7756699591709983}
      stance_knee: {phi_k_st: -0.0592450245342083, dphi_k_st: -0.03489146317675403, bias: 0.06807737461201925}
      swing_knee: {phi_k_sw: 0.17233521408210495, dphi_k_sw: 0.008763203723888932, bias: -0.18222673159474295}
      stance_ankle: {phi_b: 0.07238211568956993, phi_k_st: 0.008995454045701491, phi_a_st: 0.1474258363880731, phi_a_sw: 0.17206702613712577, dphi_t_st: 0.061111077624934555, dphi_il: 0.09513879165275135, dphi_k_st: -0.10469346641791627, dphi_a_st: 0.03898109937483128, dphi_a_sw: 0.03338606562555816, bias: -0.4131726349387385}
      swing_ankle: {phi_a_sw: 0.01466971709342968, dphi_a_sw: 0.1939894423275191, bias: 0.020221330930413308}
      hip_adduction: {phi_a_st: 0.054434657637176295, dphi_a_st: 0.031995454437737, phi_roll: 0.09077706560386276, phi_yaw: -0.07665991513994354, phi_add: 0.14902929904447418, dphi_roll: 0.34643012457778916, dphi_yaw: 0.06863705581560187, dphi_add: -0.019669177001379913, bias: 0.16279211601715596}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222475067590918, inter_leg: 1.038228993106225, stance_knee: 1.015810494869783, swing_knee: 1.0316492000020656, stance_ankle: 0.9924012933171714, swing_ankle: 0.9185247975399131, hip_adduction: 1.0443254489512632}
    pd_gains:
      upper_body: {kp: 36.75155667958186, kd: 1.085594612574538}
      inter_leg: {kp: 28.147223213323365, kd: 0.2472470515946766}
      stance_knee: {kp: 39.60813266717861, kd: 1.07998895298143}
      swing_knee: {kp: 2.5706070695090446, kd: 0.03420243752579693}
      stance_ankle: {kp: 34.33435115552598, kd: 0.41122485690553534}
      swing_ankle: {kp: 6.606886367381936, kd: 0.39131643516743075}
      hip_adduction: {kp: 15.625920045814965, kd: 1.1286601109213878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10599520811856318, phi_a_st: 0.051678266546620485, dphi_b: -0.16381985182821204, dphi_k_st: 0.17305750547341014, dphi_k_sw: 0.07240939910567214, dphi_a_st: 0.029691568527017775, bias: -0.2645244304446213}
      inter_leg: {phi_t_st: 0.20526810834046796, phi_il: -0.07973996895070451, phi_k_st: 0.043951298842082605, phi_k_sw: -0.1376753160120195, phi_a_st: 0.12001305546475606, dphi_il: -0.4272569062570371, bias: 0.7975455500193305}
      stance_knee: {phi_k_st: -0.047038053856035524, dphi_k_st: -0.024859153284578793, bias: 0.05001325873170886}
      swing_knee: {phi_k_sw: 0.12642836510424224, dphi_k_sw: 0.00759206740751054, bias: -0.2369427503147474}
      stance_ankle: {phi_b: 0.07594367960447933, phi_k_st: 0.0071189082101035875, phi_a_st: 0.13699956101006788, phi_a_sw: 0.1768591669659906, dphi_t_st: 0.07013129062198649, dphi_il: 0.08578958477972731, dphi_k_st: -0.11250743099662111, dphi_a_st: 0.030738494978737912, dphi_a_sw: 0.03647435754134474, bias: -0.41298113507431505}
      swing_ankle: {phi_a_sw: 0.04126076874307502, dphi_a_sw: 0.15901705025720947, bias: 0.02179985552860079}
      hip_adduction: {phi_a_st: 0.07666509298443212, dphi_a_st: 0.03312416383284768, phi_roll: 0.07844066841804842, phi_yaw: -0.08603603178454458, phi_add: 0.1501592768845704, dphi_roll: 0.34190541541136016, dphi_yaw: 0.07957742460359062, dphi_add: -0.035071583928227006, bias: 0.16191981963501914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9536034877256298, inter_leg: 1.0331559759574112, stance_knee: 1.0466228952436825, swing_knee: 1.0392585247794288, stance_ankle: 0.9793771600891448, swing_ankle: 0.9282827703797584, hip_adduction: 1.038555154431666}
    pd_gains:
      upper_body: {kp: 36.73044171655478, kd: 1.097927605626997}
      inter_leg: {kp: 28.145176579805497, kd: 0.2719253798015203}
      stance_knee: {kp: 39.6037898978797, kd: 1.0944418379701621}
      swing_knee: {kp: 2.620653974398859, kd: 0.05872158410008404}
      stance_ankle: {kp: 34.33038744348325, kd: 0.4272354442441546}
      swing_ankle: {kp: 6.611411663246629, kd: 0.39426244894028145}
      hip_adduction: {kp: 15.639904615058537, kd: 1.1200111166042126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12408598915068526, phi_a_st: 0.04600100973096858, dphi_b: -0.17087214651849772, dphi_k_st: 0.1956600467406754, dphi_k_sw: 0.07920763328602276, dphi_a_st: -0.00387382457876047, bias: -0.30126364332374833}
      inter_leg: {phi_t_st: 0.1975587406413259, phi_il: -0.07038351970367546, phi_k_st: 0.04957600144664925, phi_k_sw: -0.12254546668556676, phi_a_st: 0.11068460110848054, dphi_il: -0.4226698637642625, bias: 0.7987989444617329}
      stance_knee: {phi_k_st: -0.039320986908057756, dphi_k_st: -0.015471553056364459, bias: 0.0641343392913954}
      swing_knee: {phi_k_sw: 0.16024974248790846, dphi_k_sw: 0.05151101257703119, bias: -0.24133058977910524}
      stance_ankle: {phi_b: 0.07816539948044018, phi_k_st: 0.017229377425232336, phi_a_st: 0.1431004431605523, phi_a_sw: 0.17418181106199168, dphi_t_st: 0.053770732978391925, dphi_il: 0.09491228170915338, dphi_k_st: -0.0824859734572276, dphi_a_st: 0.029656356824411045, dphi_a_sw: 0.03793873236993369, bias: -0.4051801614407496}
      swing_ankle: {phi_a_sw: 0.03556753875911734, dphi_a_sw: 0.1786986546806674, bias: 0.026488960499689823}
      hip_adduction: {phi_a_st: 0.07332851656994469, dphi_a_st: 0.02198203583815634, phi_roll: 0.05360052398218113, phi_yaw: -0.08849884392618515, phi_add: 0.17474490134985424, dphi_roll: 0.351743787449935, dphi_yaw: 0.0768513536926902, dphi_add: -0.012247915129966737, bias: 0.17317462442693698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360483007681994, inter_leg: 1.039327073265613, stance_knee: 0.9770015204249936, swing_knee: 1.027144806264946, stance_ankle: 0.9928450027784264, swing_ankle: 0.9315809965484777, hip_adduction: 1.0271505090511963}
    pd_gains:
      upper_body: {kp: 36.739738983168635, kd: 1.0808613458537526}
      inter_leg: {kp: 28.140246813273098, kd: 0.23490919013057066}
      stance_knee: {kp: 39.6642323570883, kd: 1.0954946854110108}
      swing_knee: {kp: 2.6270406460015816, kd: 0.05694455883401742}
      stance_ankle: {kp: 34.324571469575204, kd: 0.4286553827331189}
      swing_ankle: {kp: 6.604500218625075, kd: 0.39506580168783423}
      hip_adduction: {kp: 15.60555429786859, kd: 1.1020764505069496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1257231879954667, phi_a_st: 0.0709573825838658, dphi_b: -0.1554805025545675, dphi_k_st: 0.1342485832402004, dphi_k_sw: 0.07882034057119536, dphi_a_st: 0.033863616227276336, bias: -0.24677707182266806}
      inter_leg: {phi_t_st: 0.1934047859486508, phi_il: -0.08056737907826196, phi_k_st: 0.05018293264873419, phi_k_sw: -0.14589658478279413, phi_a_st: 0.11855775903705318, dphi_il: -0.38347896123103187, bias: 0.7860420289000254}
      stance_knee: {phi_k_st: -0.03405781355378975, dphi_k_st: 0.0036990801556154107, bias: 0.049651257956533815}
      swing_knee: {phi_k_sw: 0.12575774473553414, dphi_k_sw: 0.03036660427242438, bias: -0.23057377048155064}
      stance_ankle: {phi_b: 0.06942440604810315, phi_k_st: 0.003345291829867285, phi_a_st: 0.1379601386291226, phi_a_sw: 0.14476250058101314, dphi_t_st: 0.0748345185535884, dphi_il: 0.08129401084568448, dphi_k_st: -0.094363467358874, dphi_a_st: 0.04574232153847667, dphi_a_sw: 0.045694817387264795, bias: -0.39988972630208447}
      swing_ankle: {phi_a_sw: 0.0411934518646927, dphi_a_sw: 0.16020851276762843, bias: 0.026709581006383355}
      hip_adduction: {phi_a_st: 0.06244773786556687, dphi_a_st: 0.020307216352018636, phi_roll: 0.06455115957573897, phi_yaw: -0.09740573228031144, phi_add: 0.17763926086263712, dphi_roll: 0.37921989120477884, dphi_yaw: 0.0873336222476396, dphi_add: -0.015473320716898512, bias: 0.1680892841685245}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9795014500402339, inter_leg: 1.0559854603212997, stance_knee: 0.9896579051878663, swing_knee: 1.047198910463696, stance_ankle: 1.0032544198882987, swing_ankle: 0.9347405135954445, hip_adduction: 1.0373807851149832}
    pd_gains:
      upper_body: {kp: 36.721112152632564, kd: 1.0777514824295549}
      inter_leg: {kp: 28.15135368068676, kd: 0.2709819793230416}
      stance_knee: {kp: 39.63048314550307, kd: 1.1085864289384448}
      swing_knee: {kp: 2.6321258917029415, kd: 0.03709572052494847}
      stance_ankle: {kp: 34.32188229568442, kd: 0.44632672517616667}
      swing_ankle: {kp: 6.691138981023107, kd: 0.4280411126095893}
      hip_adduction: {kp: 15.67016597460299, kd: 1.0971836955151648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09650182508025314, phi_a_st: 0.08577113452169444, dphi_b: -0.19873261711072146, dphi_k_st: 0.16210220160669636, dphi_k_sw: 0.07080649635107952, dphi_a_st: 0.01639585929538244, bias: -0.2687814437606558}
      inter_leg: {phi_t_st: 0.21106605213395818, phi_il: -0.08548601221603815, phi_k_st: 0.04972300868271992, phi_k_sw: -0.11279567017823919, phi_a_st: 0.12094529080202088, dphi_il: -0.4055053422648478, bias: 0.792267444354881}
      stance_knee: {phi_k_st: -0.03206690963930125, dphi_k_st: -0.009459336074172766, bias: 0.04258786255110782}
      swing_knee: {phi_k_sw: 0.129106182905923, dphi_k_sw: 0.018122291690255882, bias: -0.18254696876100862}
      stance_ankle: {phi_b: 0.11005736431299347, phi_k_st: -0.0038369104268329837, phi_a_st: 0.1504738013584204, phi_a_sw: 0.15159148937160347, dphi_t_st: 0.06456073433771486, dphi_il: 0.10814178491862157, dphi_k_st: -0.14264852386265864, dphi_a_st: 0.04112936068417573, dphi_a_sw: 0.03326135252192129, bias: -0.40968607380721783}
      swing_ankle: {phi_a_sw: 0.061570289325623494, dphi_a_sw: 0.16975568352676124, bias: 0.03518716303246366}
      hip_adduction: {phi_a_st: 0.0368618903074962, dphi_a_st: 0.06752452377987976, phi_roll: 0.0629287450678303, phi_yaw: -0.07405709396406139, phi_add: 0.15831554262433611, dphi_roll: 0.3794173121475554, dphi_yaw: 0.059674413283211054, dphi_add: 0.029450034408896295, bias: 0.17707960455276076}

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
checksum: 677c77774c412af6
